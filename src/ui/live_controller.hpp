// What the live window does, without the window: the pipeline's controls, the style gallery,
// settings and their saving, recording, keyframes and styles made from dropped paintings. No GL
// and no GLFW here, so it runs and is tested without a display; the window (live_window.hpp)
// draws its state and forwards the user's input to it, on one thread.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "ui/painting_style.hpp"
#include "ui/ui_state.hpp"
#include "video/latency_histogram.hpp"
#include "video/live_pipeline.hpp"

namespace analogies::ui {

class KeyframeWorker;

struct ControllerOptions {
    std::string source_path;           // the file or device the pipeline reads ("-": a pipe)
    std::string a_path, a_prime_path;  // the pair it starts with
    std::string styles_root;           // the gallery: the style folders under it, then under made_styles_root
    std::string style_dir;             // the style folder it starts with; empty for --a/--ap
    std::string made_styles_root = kMadeStylesRoot;  // where dropped paintings' styles are written
    std::string keyframes_dir;                       // where "keyframe" writes a frame and its copy to paint
    int working_width = 320;                         // the size the working-size control starts at
};

class LiveController {
public:
    // `pipeline`: the face's, started or not; the controller sends it controls and never stops it.
    LiveController(LivePipeline& pipeline, const ControllerOptions& options);
    ~LiveController();
    LiveController(const LiveController&) = delete;
    LiveController& operator=(const LiveController&) = delete;

    // What the panels show and edit. Cards whose `texture` is 0 have a new `thumbnail` for the
    // view to upload.
    UiState& state() { return state_; }
    // The newest output taken, with its input.
    const LiveFrame& shown() const { return shown_; }

    // Takes the pipeline's newest output where there is one since the last call (true), and
    // counts its latency.
    bool takeFrame();
    // Once a frame of the window: the pipeline's figures, and what the workers finished since
    // the last call (keyframes and their styles, a dropped painting's style).
    void sync();
    const LiveStats& stats() const { return live_; }  // as of the last sync()
    void apply(const UiActions& actions);
    // Files dropped on the window: one painting becomes a style; two are A and A', a pair.
    void drop(const std::vector<std::string>& paths);

    long framesShown() const { return frames_shown_; }
    const LatencyHistogram& displayLatency() const { return display_latency_; }

private:
    void openGallery(const std::string& styles_root, const std::string& style_dir);
    void noteProblem(const std::string& problem);
    int findCard(const std::string& dir) const;
    int addCard(const StyleFolder& style);
    void printSettings() const;
    void chooseStyle(int index);
    void loadPair();
    void startPaintingStyle(const std::string& painting);
    void syncPaintingStyle();
    void leaveKeyframe();
    void syncKeyframes();
    void saveSettingsToStyle();
    void stepEps2(int steps);
    void toggleRecording();
    void addKeyframe();
    void useFrameAsA();

    LivePipeline& pipeline_;
    const ControllerOptions options_;
    UiState state_;
    TemporalParams launch_params_;  // the command line's, for what a style's style.ini does not set
    std::unique_ptr<KeyframeWorker> keyframes_;
    std::unique_ptr<PaintingStyleJob> painting_job_;
    long frames_while_painting_ = 0;
    bool paused_ = false;
    LiveStats live_;
    LiveFrame shown_;
    long frames_shown_ = 0;
    long announced_serial_ = 0;
    LatencyHistogram display_latency_;  // capture to display, over the whole run
};

}  // namespace analogies::ui
