// The live window: GLFW + OpenGL 3.3 core + Dear ImGui on the main thread, drawing the newest
// output of a LivePipeline, its figures and its controls; never waits on synthesis.
#pragma once
#include <string>

#include "video/live_pipeline.hpp"

struct GLFWwindow;

namespace analogies::ui {

struct WindowOptions {
    long max_frames = 1L << 30;   // close after this many frames shown
    double max_seconds = 1e9;
    std::string a_path, a_prime_path;
    std::string styles_root;      // the gallery: the style folders under it, then under ./analogies-styles
    std::string style_dir;        // the style folder it starts with; empty for --a/--ap
    std::string shaders_dir;      // frame.vert and frame.frag
    std::string keyframes_dir;    // where "keyframe" writes a frame and its copy to paint
    int working_width = 320;      // the size the working-size control starts at
    std::string screenshot_path;  // with screenshot_after: one screenshot, then go on
    long screenshot_after = -1;   // frames shown
    double max_fps = 30.0;        // the frame limiter (vsync does nothing under Xvfb)
};

// Where a screenshot's frame goes beside the screenshot: shot.png -> shot-output.png.
std::string screenshotOutputPath(const std::string& screenshot_path);

class LiveWindow {
public:
    // True where a window can be opened: DISPLAY is set and GLFW initialises.
    static bool displayAvailable();

    // Before pipeline.start(): the window hooks itself to the pipeline's new outputs.
    LiveWindow(LivePipeline& pipeline, const WindowOptions& options);
    ~LiveWindow();
    LiveWindow(const LiveWindow&) = delete;
    LiveWindow& operator=(const LiveWindow&) = delete;

    // Until the window closes (Esc, q, the close button), a limit is reached or `interrupted`
    // says so; stops the pipeline. Returns false when interrupted.
    bool run(bool (*interrupted)());

private:
    struct Impl;
    Impl* impl_;
};

}  // namespace analogies::ui
