// What the live window shows and what its user asked for: plain structs, no GL, shared by the
// controller (live_controller.hpp), which changes them, and the panels (panels.hpp), which draw them.
#pragma once
#include <deque>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/temporal_synthesizer.hpp"
#include "style/style_folder.hpp"

namespace analogies::ui {

struct PanelRect {
    int x, y, width, height;  // window pixels, origin top left
};

// One style of the gallery: its folder, its thumbnail and the thumbnail's texture (Thumbnails;
// 0 until the window uploads it).
struct StyleCard {
    StyleFolder folder;
    cv::Mat thumbnail;
    unsigned texture = 0;
    float aspect = 1.0f;  // the thumbnail's width / height
};

// One keyframe of the Keyframes panel (live_keyframes.hpp): its thumbnail and the thumbnail's
// texture (0 until the window uploads it).
struct KeyframeCard {
    int number = 0;
    bool painted = false;
    int painting_version = 0;  // the painting the thumbnail shows
    cv::Mat thumbnail;
    unsigned texture = 0;
    float aspect = 1.0f;
};

struct UiState {
    TemporalParams params;     // what the sliders show; sent to the pipeline on change
    int size_index = 1;        // into kWorkingSizes
    bool side_by_side = true;  // input beside output, or output alone
    float overlay = 0.0f;      // mode colours over the output, 0-1
    std::string a_path, a_prime_path, record_path = "recordings/live.mkv";
    std::string message;                      // the last action's outcome, shown in the controls
    std::vector<StyleCard> styles;            // the gallery, in the order keys 1-9 pick
    int style_index = -1;                     // into styles; -1: a pair that is no style folder
    std::vector<std::string> style_problems;  // folders left out of the gallery, one line each
    std::string keyframes_folder;             // absolute: the user opens it in a paint program
    std::vector<KeyframeCard> keyframes;
    int keyframe_in_use = -1;                  // into keyframes; -1: a gallery style or a pair
    int keyframe_preparing = -1;               // the keyframe whose style is being built
    double preparing_s = 0.0;                  // for how long
    std::string keyframe_note;                 // the keyframes' last line: a file written, a painting refused
    std::deque<float> output_fps, latency_ms;  // short histories for PlotLines
    double display_latency_ms = 0.0;
    PanelRect save_settings_button{};  // where the Styles panel drew it last (a screenshot says)
};

constexpr int kWorkingSizeCount = 3;
extern const int kWorkingSizes[kWorkingSizeCount][2];  // the working-size control's choices

// What the user asked for this frame.
struct UiActions {
    bool params_changed = false, size_changed = false, reset = false, toggle_pause = false, step = false;
    bool toggle_record = false, load_style = false, use_frame_as_a = false, reopen = false;
    bool screenshot = false;  // the window's to take: the frame as drawn
    bool save_style_settings = false, add_keyframe = false, back_to_style = false;
    int copy_threshold_steps = 0;  // the copy path's threshold up (or down) this many steps
    int choose_style = -1;         // into UiState::styles
    int choose_keyframe = -1;      // into UiState::keyframes
    std::string painting;          // dropped: make a style of it
};

}  // namespace analogies::ui
