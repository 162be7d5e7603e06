#include "ui/live_controller.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "engine/settings.hpp"
#include "io/file_roles.hpp"
#include "io/image_io.hpp"
#include "io/keyframe_names.hpp"
#include "ui/live_keyframes.hpp"
#include "ui/painting_style.hpp"
#include "ui/style_gallery.hpp"

namespace analogies::ui {

const int kWorkingSizes[kWorkingSizeCount][2] = {{160, 120}, {320, 240}, {640, 480}};

namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kHistory = 120;
constexpr double kEps2Step = 0.05;

void push(std::deque<float>& history, float value) {
    history.push_back(value);
    if (history.size() > kHistory) history.pop_front();
}

void say(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

// A and A', of one size. Throws IoError.
std::pair<cv::Mat, cv::Mat> readPair(const std::string& a_path, const std::string& a_prime_path) {
    cv::Mat a = readImage(a_path), a_prime = readImage(a_prime_path);
    if (a.size() != a_prime.size())
        throw IoError(a_prime_path + ": A' is " + std::to_string(a_prime.cols) + "x" + std::to_string(a_prime.rows) +
                      " but A (" + a_path + ") is " + std::to_string(a.cols) + "x" + std::to_string(a.rows));
    return {a, a_prime};
}

}  // namespace

LiveController::LiveController(LivePipeline& pipeline, const ControllerOptions& options)
    : pipeline_(pipeline), options_(options) {
    launch_params_ = pipeline_.params();
    state_.params = launch_params_;
    state_.a_path = options.a_path;
    state_.a_prime_path = options.a_prime_path;
    for (int i = 0; i < kWorkingSizeCount; ++i)
        if (kWorkingSizes[i][0] == options.working_width) state_.size_index = i;
    openGallery(options.styles_root, options.style_dir);
    // A keyframe is a pair as --a/--ap gives one: the defaults, no style.ini.
    keyframes_ = std::make_unique<KeyframeWorker>(std::filesystem::absolute(options.keyframes_dir).string(),
                                                  styleParams(StyleSettings{}, launch_params_));
    state_.keyframes_folder = keyframes_->folder();
}

LiveController::~LiveController() = default;

bool LiveController::takeFrame() {
    if (!pipeline_.latest(shown_, shown_.index)) return false;
    ++frames_shown_;
    state_.display_latency_ms = std::chrono::duration<double, std::milli>(Clock::now() - shown_.captured).count();
    push(state_.latency_ms, static_cast<float>(state_.display_latency_ms));
    display_latency_.add(state_.display_latency_ms);
    if (shown_.settings_serial != announced_serial_) {
        announced_serial_ = shown_.settings_serial;
        std::printf("frame %ld uses settings %ld (eps2 %.2f)\n", shown_.index, shown_.settings_serial,
                    pipeline_.params().coherence.eps2);
        std::fflush(stdout);
    }
    return true;
}

void LiveController::sync() {
    live_ = pipeline_.stats();
    push(state_.output_fps, static_cast<float>(live_.output_fps));
    syncKeyframes();
    syncPaintingStyle();
}

// The gallery: the style folders under the styles root and the made styles' root, and the
// folder it starts with where that is elsewhere.
void LiveController::openGallery(const std::string& styles_root, const std::string& style_dir) {
    const StyleListing listing = listStyleFolders({styles_root, options_.made_styles_root});
    for (const std::string& problem : listing.problems) noteProblem(problem);
    for (const StyleFolder& style : listing.styles)
        if (findCard(style.dir) < 0) addCard(style);
    if (style_dir.empty()) return;
    state_.style_index = findCard(style_dir);
    try {
        if (state_.style_index < 0) state_.style_index = addCard(openStyleFolder(style_dir));
    } catch (const IoError& e) {
        noteProblem(e.what());
    }
}

void LiveController::noteProblem(const std::string& problem) {
    state_.style_problems.push_back(problem);
    std::fprintf(stderr, "%s\n", problem.c_str());
}

int LiveController::findCard(const std::string& dir) const {
    std::error_code ec;
    for (size_t i = 0; i < state_.styles.size(); ++i)
        if (std::filesystem::equivalent(state_.styles[i].folder.dir, dir, ec)) return static_cast<int>(i);
    return -1;
}

// Returns its index, or -1 (said) where its thumbnail cannot be read.
int LiveController::addCard(const StyleFolder& style) {
    try {
        const cv::Mat thumbnail = readThumbnail(style);
        state_.styles.push_back({style, thumbnail, 0, static_cast<float>(thumbnail.cols) / thumbnail.rows});
        return static_cast<int>(state_.styles.size()) - 1;
    } catch (const IoError& e) {
        noteProblem(e.what());
        return -1;
    }
}

void LiveController::printSettings() const {
    std::string shown;  // every setting the window has a control for
    for (const Setting& setting : settingsTable())
        if (setting.control_max > 0)
            shown += " " + std::string(setting.key) + " " + setting.format(setting.get(state_.params));
    std::printf("settings %ld:%s\n", pipeline_.settingsSerial(), shown.c_str());
    std::fflush(stdout);
}

// The gallery's style `index` with its settings over the defaults. Its folder is read again, so
// that an edited style.ini counts. Throws IoError.
void LiveController::chooseStyle(int index) {
    if (index >= static_cast<int>(state_.styles.size())) {
        state_.message =
            "no style " + std::to_string(index + 1) + ": the gallery has " + std::to_string(state_.styles.size());
        return;
    }
    leaveKeyframe();
    StyleCard& card = state_.styles[index];
    card.folder = openStyleFolder(card.folder.dir);
    auto [a, a_prime] = readPair(card.folder.aPath(), card.folder.aPrimePath());
    state_.params = styleParams(card.folder.settings, launch_params_);
    pipeline_.setParams(state_.params);  // first: the new style starts with them
    pipeline_.setStyle(std::move(a), std::move(a_prime));
    state_.a_path = card.folder.aPath();
    state_.a_prime_path = card.folder.aPrimePath();
    state_.style_index = index;
    printSettings();
    say("style " + std::to_string(index + 1) + ": " + card.folder.name + " (" + card.folder.dir + ")");
    const StyleSettings& settings = card.folder.settings;
    state_.message = "style " + card.folder.name + (settings.description.empty() ? "" : ": " + settings.description);
    if (settings.value("labels")) state_.message += " (texture by numbers: the input is made into label maps)";
}

// The pair the Controls panel names, which is no style folder. Throws IoError.
void LiveController::loadPair() {
    leaveKeyframe();
    auto [a, a_prime] = readPair(state_.a_path, state_.a_prime_path);
    pipeline_.setStyle(std::move(a), std::move(a_prime));
    state_.style_index = -1;
    state_.message = "style: " + state_.a_path + " : " + state_.a_prime_path;
    say(state_.message);
}

void LiveController::startPaintingStyle(const std::string& painting) {
    if (painting_job_) {
        state_.message =
            "still making a style from " + painting_job_->painting() + ": drop " + painting + " again after it";
        return;
    }
    painting_job_ = std::make_unique<PaintingStyleJob>(painting, options_.made_styles_root);
    frames_while_painting_ = 0;
    state_.message = "making a style from " + painting + " ...";
    say(state_.message);
}

// The dropped painting's style, once it is made, added to the gallery and chosen.
void LiveController::syncPaintingStyle() {
    if (!painting_job_) return;
    try {
        const std::optional<std::string> dir = painting_job_->take();
        if (!dir) {
            ++frames_while_painting_;
            return;
        }
        std::printf("style made from %s in %.0f ms, %ld frames drawn meanwhile\n", painting_job_->painting().c_str(),
                    painting_job_->elapsedMs(), frames_while_painting_);
        painting_job_.reset();
        const int index = addCard(openStyleFolder(*dir));
        if (index >= 0) chooseStyle(index);
    } catch (const std::exception& e) {
        painting_job_.reset();
        state_.message = e.what();
        std::fprintf(stderr, "%s\n", e.what());
    }
}

// A gallery style or a pair from now on: a keyframe's style being built is dropped.
void LiveController::leaveKeyframe() {
    keyframes_->stopUsing();
    state_.keyframe_in_use = -1;
}

// What the keyframe worker did since the last call: its lines said, its thumbnails renewed, and
// a keyframe's style that is ready put to use.
void LiveController::syncKeyframes() {
    for (const std::string& line : keyframes_->takeNotes()) {
        say(line);
        state_.keyframe_note = line;
    }
    const std::vector<KeyframeRow> rows = keyframes_->rows();
    for (size_t i = 0; i < rows.size(); ++i) {
        if (i == state_.keyframes.size()) {
            state_.keyframes.emplace_back();
            state_.keyframes.back().number = rows[i].number;
        }
        KeyframeCard& card = state_.keyframes[i];
        if (!card.thumbnail.empty() && card.painting_version == rows[i].painting_version) continue;
        card.painted = rows[i].painted;
        card.painting_version = rows[i].painting_version;
        card.thumbnail = rows[i].thumbnail_source;
        card.texture = 0;
        card.aspect = static_cast<float>(card.thumbnail.cols) / card.thumbnail.rows;
    }
    state_.keyframe_preparing = keyframes_->preparing(state_.preparing_s);
    std::optional<PreparedKeyframe> prepared = keyframes_->takePrepared();
    if (!prepared) return;
    state_.params = prepared->synthesizer->params();
    pipeline_.useSynthesizer(std::move(prepared->synthesizer));
    state_.keyframe_in_use = prepared->index;
    printSettings();
    say("keyframe " + std::to_string(rows[prepared->index].number) + " in use: " + rows[prepared->index].paint_path);
    state_.message = state_.keyframe_note = "keyframe " + std::to_string(rows[prepared->index].number) + " in use";
}

void LiveController::saveSettingsToStyle() {
    if (state_.style_index < 0) {
        state_.message = "this pair is no style folder: nothing to save the settings to";
        return;
    }
    StyleCard& card = state_.styles[state_.style_index];
    const StyleSettings settings = settingsFrom(state_.params, card.folder.settings);
    saveStyleSettings(card.folder, settings);
    card.folder.settings = settings;
    state_.message = "saved these settings to " + card.folder.settingsPath();
    say(state_.message);
}

// eps2, the threshold of the copy path, in steps of kEps2Step (the window's [ and ] keys).
void LiveController::stepEps2(int steps) {
    const Setting& eps2 = setting("eps2");
    eps2.set(state_.params, std::clamp(eps2.get(state_.params) + steps * kEps2Step, eps2.min, eps2.max));
    keepRules(state_.params, eps2.key);
}

void LiveController::toggleRecording() {
    if (pipeline_.stats().recording) {
        pipeline_.stopRecording();
        state_.message = "recording closed: " + state_.record_path;
    } else {
        if (state_.record_path.empty()) {
            state_.message = "recording: no file name given (a .mkv, .mp4, .avi, .y4m or out/%05d.png)";
            return;
        }
        // As the command line checks its outputs: a recording never replaces what the run reads, nor
        // the keyframes it wrote.
        const std::string style_dir = state_.style_index >= 0 ? state_.styles[state_.style_index].folder.dir : "";
        FileRoles roles;
        roles.input("input", options_.source_path).style(style_dir, state_.a_path, state_.a_prime_path);
        for (const KeyframeRow& row : keyframes_->rows())
            roles.input("keyframe", keyframeFramePath(keyframes_->folder(), row.number))
                .input("keyframe", row.paint_path);
        roles.output("recording", state_.record_path, OutputKind::Video).check();
        pipeline_.startRecording(state_.record_path);
        state_.message = "recording to " + state_.record_path;
    }
}

void LiveController::addKeyframe() {
    if (shown_.input.empty()) {
        state_.message = "no input frame yet to keep as a keyframe";
        return;
    }
    keyframes_->add(shown_.input);
    state_.message = "keyframe: writing this frame and a copy to paint to " + state_.keyframes_folder;
}

void LiveController::useFrameAsA() {
    if (shown_.input.empty()) return;
    const std::string path = "analogies-frame-A.png";
    writeImage(path, shown_.input);
    state_.a_path = path;
    state_.message = "wrote " + path + ": paint it, then load the painting as A'";
}

void LiveController::apply(const UiActions& actions) {
    if (actions.copy_threshold_steps != 0) stepEps2(actions.copy_threshold_steps);
    if (actions.params_changed || actions.copy_threshold_steps != 0) {
        pipeline_.setParams(state_.params);
        if (state_.keyframe_in_use >= 0) keyframes_->setParams(state_.params);
        printSettings();
    }
    if (actions.size_changed)
        pipeline_.setSize({kWorkingSizes[state_.size_index][0], kWorkingSizes[state_.size_index][1]});
    if (actions.reset) pipeline_.resetTemporal();
    if (actions.toggle_pause) {
        paused_ = !paused_;
        pipeline_.setPaused(paused_);
    }
    if (actions.step) pipeline_.step();
    try {
        if (actions.toggle_record) toggleRecording();
        if (actions.back_to_style && state_.style_index >= 0) chooseStyle(state_.style_index);
        if (actions.load_style || (actions.back_to_style && state_.style_index < 0)) loadPair();
        if (!actions.painting.empty()) startPaintingStyle(actions.painting);
        if (actions.choose_style >= 0) chooseStyle(actions.choose_style);
        if (actions.save_style_settings) saveSettingsToStyle();
        if (actions.reopen) {
            pipeline_.reopenSource();
            state_.message = "source reopened";
        }
        if (actions.add_keyframe) addKeyframe();
        if (actions.choose_keyframe >= 0) keyframes_->use(actions.choose_keyframe);
        if (actions.use_frame_as_a) useFrameAsA();
    } catch (const std::exception& e) {
        state_.message = e.what();
        std::fprintf(stderr, "%s\n", e.what());
    }
}

void LiveController::drop(const std::vector<std::string>& paths) {
    UiActions actions;
    if (paths.size() == 1) {
        actions.painting = paths[0];
    } else if (paths.size() == 2) {
        state_.a_path = paths[0];
        state_.a_prime_path = paths[1];
        actions.load_style = true;
    } else {
        state_.message = std::to_string(paths.size()) + " files dropped: drop one painting, or A and A' together";
        return;
    }
    apply(actions);
}

}  // namespace analogies::ui
