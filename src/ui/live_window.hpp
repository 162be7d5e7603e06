// The live window: GLFW + OpenGL 3.3 core + Dear ImGui on the main thread, drawing the newest
// output of a LivePipeline, its figures and its controls; never waits on synthesis. What its
// controls and keys do is the LiveController's (live_controller.hpp): the window draws its state
// and forwards input to it.
#pragma once
#include <string>

#include "ui/live_controller.hpp"
#include "video/live_pipeline.hpp"

struct GLFWwindow;

namespace analogies::ui {

struct WindowOptions {
    ControllerOptions controller;  // what the window does
    long max_frames = 1L << 30;   // close after this many frames shown
    double max_seconds = 1e9;
    std::string shaders_dir;      // frame.vert and frame.frag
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
    // says so; the pipeline is the caller's to stop. Returns false when interrupted.
    bool run(bool (*interrupted)());

private:
    struct Impl;
    Impl* impl_;
};

}  // namespace analogies::ui
