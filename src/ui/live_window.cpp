#include "ui/live_window.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sys/resource.h>
#include <thread>
#include <vector>

#include "engine/settings.hpp"
#include "io/image_io.hpp"
#include "ui/frame_renderer.hpp"
#include "ui/live_keyframes.hpp"
#include "ui/painting_style.hpp"
#include "ui/panels.hpp"
#include "ui/style_gallery.hpp"
#include "ui/thumbnails.hpp"
#include "video/latency_histogram.hpp"

namespace analogies::ui {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kHistory = 120;

void push(std::deque<float>& history, float value) {
    history.push_back(value);
    if (history.size() > kHistory) history.pop_front();
}

void silentError(int, const char*) {}

}  // namespace

struct LiveWindow::Impl {
    LivePipeline& pipeline;
    WindowOptions options;
    GLFWwindow* window = nullptr;
    std::unique_ptr<FrameRenderer> renderer;
    std::unique_ptr<Thumbnails> thumbnails;
    std::unique_ptr<KeyframeWorker> keyframes;
    std::unique_ptr<PaintingStyleJob> painting_job;  // a dropped painting being made into a style
    long frames_while_painting = 0;
    UiState state;
    TemporalParams launch_params;  // the command line's, for what style.ini does not set
    LiveFrame shown;
    long frames_shown = 0;
    long announced_serial = 0;
    bool screenshot_requested = false, paused = false;
    LatencyHistogram display_latency;  // capture to display, over the whole run

    Impl(LivePipeline& p, const WindowOptions& o) : pipeline(p), options(o) {
        launch_params = pipeline.params();
        state.params = launch_params;
        state.a_path = o.a_path;
        state.a_prime_path = o.a_prime_path;
        for (int i = 0; i < kWorkingSizeCount; ++i)
            if (kWorkingSizes[i][0] == o.working_width) state.size_index = i;
        glfwSetErrorCallback(silentError);
        if (!glfwInit()) throw std::runtime_error("no display: GLFW could not initialise");
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        window = glfwCreateWindow(1280, 720, "analogies live", nullptr, nullptr);
        if (!window) {
            glfwTerminate();
            throw std::runtime_error("no OpenGL 3.3 core context could be created");
        }
        glfwMakeContextCurrent(window);
        glfwSwapInterval(1);
        glfwSetInputMode(window, GLFW_STICKY_KEYS, GLFW_TRUE);
        glfwSetWindowUserPointer(window, this);
        glfwSetKeyCallback(window, onKey);  // before ImGui, which chains to it
        glfwSetDropCallback(window, onDrop);
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330 core");
        renderer = std::make_unique<FrameRenderer>(o.shaders_dir);
        thumbnails = std::make_unique<Thumbnails>();
        openGallery(o.styles_root, o.style_dir);
        // A keyframe is a pair as --a/--ap gives one: the defaults, no style.ini.
        keyframes = std::make_unique<KeyframeWorker>(std::filesystem::absolute(o.keyframes_dir).string(),
                                                     styleParams(StyleSettings{}, launch_params));
        state.keyframes_folder = keyframes->folder();
        pipeline.onPublish([] { glfwPostEmptyEvent(); });  // thread-safe: wakes the wait below
    }

    ~Impl() {
        renderer.reset();
        thumbnails.reset();
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        glfwDestroyWindow(window);
        glfwTerminate();
    }

    static Impl& of(GLFWwindow* w) { return *static_cast<Impl*>(glfwGetWindowUserPointer(w)); }

    static void onKey(GLFWwindow* w, int key, int, int action, int mods) {
        if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
        Impl& self = of(w);
        UiActions actions;
        switch (key) {
            case GLFW_KEY_ESCAPE:
            case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); return;
            case GLFW_KEY_SPACE: actions.toggle_pause = true; break;
            case GLFW_KEY_N: actions.step = true; break;
            case GLFW_KEY_S: actions.screenshot = true; break;
            case GLFW_KEY_R: actions.toggle_record = true; break;
            case GLFW_KEY_K: actions.add_keyframe = true; break;
            case GLFW_KEY_M: self.state.overlay = self.state.overlay > 0 ? 0.0f : 0.6f; return;
            case GLFW_KEY_O: self.state.side_by_side = !self.state.side_by_side; return;
            case GLFW_KEY_LEFT_BRACKET:
            case GLFW_KEY_RIGHT_BRACKET: {
                const Setting& eps2 = setting("eps2");
                const double delta = (key == GLFW_KEY_RIGHT_BRACKET ? 0.05 : -0.05) * ((mods & GLFW_MOD_SHIFT) ? 2 : 1);
                eps2.set(self.state.params, std::clamp(eps2.get(self.state.params) + delta, eps2.min, eps2.max));
                keepRules(self.state.params, eps2.key);
                actions.params_changed = true;
                break;
            }
            default:
                if (key < GLFW_KEY_1 || key > GLFW_KEY_9) return;
                actions.choose_style = key - GLFW_KEY_1;
        }
        self.apply(actions);
    }

    // One painting: a new style made of it; two files: A then A', a pair.
    static void onDrop(GLFWwindow* w, int count, const char** paths) {
        Impl& self = of(w);
        UiActions actions;
        if (count == 1) {
            actions.painting = paths[0];
        } else if (count == 2) {
            self.state.a_path = paths[0];
            self.state.a_prime_path = paths[1];
            actions.load_style = true;
        } else {
            self.state.message = std::to_string(count) + " files dropped: drop one painting, or A and A' together";
            return;
        }
        self.apply(actions);
    }

    // The gallery: the style folders under the styles root and ./analogies-styles, and the
    // folder it starts with where that is elsewhere.
    void openGallery(const std::string& styles_root, const std::string& style_dir) {
        const StyleListing listing = listStyleFolders({styles_root, kMadeStylesRoot});
        for (const std::string& problem : listing.problems) noteProblem(problem);
        for (const StyleFolder& style : listing.styles)
            if (findCard(style.dir) < 0) addCard(style);
        if (style_dir.empty()) return;
        state.style_index = findCard(style_dir);
        try {
            if (state.style_index < 0) state.style_index = addCard(openStyleFolder(style_dir));
        } catch (const IoError& e) {
            noteProblem(e.what());
        }
    }

    void noteProblem(const std::string& problem) {
        state.style_problems.push_back(problem);
        std::fprintf(stderr, "%s\n", problem.c_str());
    }

    int findCard(const std::string& dir) const {
        std::error_code ec;
        for (size_t i = 0; i < state.styles.size(); ++i)
            if (std::filesystem::equivalent(state.styles[i].folder.dir, dir, ec)) return static_cast<int>(i);
        return -1;
    }

    // Returns its index, or -1 (said) where its thumbnail cannot be read.
    int addCard(const StyleFolder& style) {
        try {
            const cv::Mat thumbnail = readThumbnail(style);
            state.styles.push_back({style, thumbnails->add(thumbnail), static_cast<float>(thumbnail.cols) / thumbnail.rows});
            return static_cast<int>(state.styles.size()) - 1;
        } catch (const IoError& e) {
            noteProblem(e.what());
            return -1;
        }
    }

    void printSettings() const {
        std::string shown;  // every setting the window has a control for
        for (const Setting& setting : settingsTable())
            if (setting.control_max > 0)
                shown += " " + std::string(setting.key) + " " + setting.format(setting.get(state.params));
        std::printf("settings %ld:%s\n", pipeline.settingsSerial(), shown.c_str());
        std::fflush(stdout);
    }

    // A and A', of one size. Throws IoError.
    static std::pair<cv::Mat, cv::Mat> readPair(const std::string& a_path, const std::string& a_prime_path) {
        cv::Mat a = readImage(a_path), a_prime = readImage(a_prime_path);
        if (a.size() != a_prime.size())
            throw IoError(a_prime_path + ": A' is " + std::to_string(a_prime.cols) + "x" + std::to_string(a_prime.rows) +
                          " but A (" + a_path + ") is " + std::to_string(a.cols) + "x" + std::to_string(a.rows));
        return {a, a_prime};
    }

    // The gallery's style `index` with its settings over the defaults. Its folder is read again,
    // so that an edited style.ini counts. Throws IoError.
    void chooseStyle(int index) {
        if (index >= static_cast<int>(state.styles.size())) {
            state.message = "no style " + std::to_string(index + 1) + ": the gallery has " +
                            std::to_string(state.styles.size());
            return;
        }
        leaveKeyframe();
        StyleCard& card = state.styles[index];
        card.folder = openStyleFolder(card.folder.dir);
        auto [a, a_prime] = readPair(card.folder.aPath(), card.folder.aPrimePath());
        state.params = styleParams(card.folder.settings, launch_params);
        pipeline.setParams(state.params);  // first: the new style starts with them
        pipeline.setStyle(std::move(a), std::move(a_prime));
        state.a_path = card.folder.aPath();
        state.a_prime_path = card.folder.aPrimePath();
        state.style_index = index;
        printSettings();
        std::printf("style %d: %s (%s)\n", index + 1, card.folder.name.c_str(), card.folder.dir.c_str());
        std::fflush(stdout);
        const StyleSettings& settings = card.folder.settings;
        state.message = "style " + card.folder.name + (settings.description.empty() ? "" : ": " + settings.description);
        if (settings.value("labels")) state.message += " (texture by numbers: the input is made into label maps)";
    }

    void startPaintingStyle(const std::string& painting) {
        if (painting_job) {
            state.message = "still making a style from " + painting_job->painting() + ": drop " + painting + " again after it";
            return;
        }
        painting_job = std::make_unique<PaintingStyleJob>(painting, kMadeStylesRoot);
        frames_while_painting = 0;
        state.message = "making a style from " + painting + " ...";
        std::printf("%s\n", state.message.c_str());
        std::fflush(stdout);
    }

    // The dropped painting's style, once it is made, added to the gallery and chosen.
    void syncPaintingStyle() {
        if (!painting_job) return;
        try {
            const std::optional<std::string> dir = painting_job->take();
            if (!dir) {
                ++frames_while_painting;
                return;
            }
            std::printf("style made from %s in %.0f ms, %ld frames drawn meanwhile\n", painting_job->painting().c_str(),
                        painting_job->elapsedMs(), frames_while_painting);
            painting_job.reset();
            const int index = addCard(openStyleFolder(*dir));
            if (index >= 0) chooseStyle(index);
        } catch (const std::exception& e) {
            painting_job.reset();
            state.message = e.what();
            std::fprintf(stderr, "%s\n", e.what());
        }
    }

    // A gallery style or a pair from now on: a keyframe's style being built is dropped.
    void leaveKeyframe() {
        keyframes->stopUsing();
        state.keyframe_in_use = -1;
    }

    // What the keyframe worker did since the last frame: its lines said, its thumbnails uploaded,
    // and a keyframe's style that is ready put to use.
    void syncKeyframes() {
        for (const std::string& line : keyframes->takeNotes()) {
            std::printf("%s\n", line.c_str());
            state.keyframe_note = line;
        }
        std::fflush(stdout);
        const std::vector<KeyframeRow> rows = keyframes->rows();
        for (size_t i = 0; i < rows.size(); ++i) {
            if (i == state.keyframes.size()) state.keyframes.push_back({rows[i].number});
            KeyframeCard& card = state.keyframes[i];
            if (card.texture != 0 && card.painting_version == rows[i].painting_version) continue;
            card.painted = rows[i].painted;
            card.painting_version = rows[i].painting_version;
            card.texture = thumbnails->add(rows[i].thumbnail_source);
            card.aspect = static_cast<float>(rows[i].thumbnail_source.cols) / rows[i].thumbnail_source.rows;
        }
        state.keyframe_preparing = keyframes->preparing(state.preparing_s);
        std::optional<PreparedKeyframe> prepared = keyframes->takePrepared();
        if (!prepared) return;
        state.params = prepared->synthesizer->params();
        pipeline.useSynthesizer(std::move(prepared->synthesizer));
        state.keyframe_in_use = prepared->index;
        printSettings();
        std::printf("keyframe %d in use: %s\n", rows[prepared->index].number, rows[prepared->index].paint_path.c_str());
        std::fflush(stdout);
        state.message = state.keyframe_note = "keyframe " + std::to_string(rows[prepared->index].number) + " in use";
    }

    void saveSettingsToStyle() {
        if (state.style_index < 0) {
            state.message = "this pair is no style folder: nothing to save the settings to";
            return;
        }
        StyleCard& card = state.styles[state.style_index];
        const StyleSettings settings = settingsFrom(state.params, card.folder.settings);
        saveStyleSettings(card.folder, settings);
        card.folder.settings = settings;
        state.message = "saved these settings to " + card.folder.settingsPath();
        std::printf("%s\n", state.message.c_str());
        std::fflush(stdout);
    }

    void apply(const UiActions& actions) {
        if (actions.params_changed) {
            pipeline.setParams(state.params);
            if (state.keyframe_in_use >= 0) keyframes->setParams(state.params);
            printSettings();
        }
        if (actions.size_changed)
            pipeline.setSize({kWorkingSizes[state.size_index][0], kWorkingSizes[state.size_index][1]});
        if (actions.reset) pipeline.resetTemporal();
        if (actions.toggle_pause) {
            paused = !paused;
            pipeline.setPaused(paused);
        }
        if (actions.step) pipeline.step();
        if (actions.screenshot) screenshot_requested = true;
        try {
            if (actions.toggle_record) {
                if (pipeline.stats().recording) {
                    pipeline.stopRecording();
                    state.message = "recording closed: " + state.record_path;
                } else {
                    pipeline.startRecording(state.record_path);
                    state.message = "recording to " + state.record_path;
                }
            }
            if (actions.back_to_style && state.style_index >= 0) chooseStyle(state.style_index);
            if (actions.load_style || (actions.back_to_style && state.style_index < 0)) {
                leaveKeyframe();
                auto [a, a_prime] = readPair(state.a_path, state.a_prime_path);
                pipeline.setStyle(std::move(a), std::move(a_prime));
                state.style_index = -1;
                state.message = "style: " + state.a_path + " : " + state.a_prime_path;
                std::printf("%s\n", state.message.c_str());
                std::fflush(stdout);
            }
            if (!actions.painting.empty()) startPaintingStyle(actions.painting);
            if (actions.choose_style >= 0) chooseStyle(actions.choose_style);
            if (actions.save_style_settings) saveSettingsToStyle();
            if (actions.reopen) {
                pipeline.reopenSource();
                state.message = "source reopened";
            }
            if (actions.add_keyframe) {
                if (shown.input.empty()) {
                    state.message = "no input frame yet to keep as a keyframe";
                } else {
                    keyframes->add(shown.input);
                    state.message = "keyframe: writing this frame and a copy to paint to " + state.keyframes_folder;
                }
            }
            if (actions.choose_keyframe >= 0) keyframes->use(actions.choose_keyframe);
            if (actions.use_frame_as_a && !shown.input.empty()) {
                const std::string path = "analogies-frame-A.png";
                writeImage(path, shown.input);
                state.a_path = path;
                state.message = "wrote " + path + ": paint it, then load the painting as A'";
            }
        } catch (const std::exception& e) {
            state.message = e.what();
            std::fprintf(stderr, "%s\n", e.what());
        }
    }

    // Input and output side by side (or the output alone) across the window's top.
    void layout(int width, PanelRect& input, PanelRect& output) const {
        const cv::Size size = shown.output.empty() ? cv::Size(4, 3) : shown.output.size();
        const int panel_w = state.side_by_side ? width / 2 : width;
        const int panel_h = std::min(480, panel_w * size.height / size.width);
        const int fitted_w = panel_h * size.width / size.height;
        input = {0, 0, fitted_w, panel_h};
        output = {state.side_by_side ? width / 2 : 0, 0, fitted_w, panel_h};
    }

    void saveScreenshot(const std::string& path, int width, int height, const PanelRect& output) {
        cv::Mat rgba(height, width, CV_8UC4);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
        cv::Mat flipped, bgr;
        cv::flip(rgba, flipped, 0);
        cv::cvtColor(flipped, bgr, cv::COLOR_RGBA2BGR);
        writeImage(path, bgr);
        const std::string output_path = screenshotOutputPath(path);
        writeImage(output_path, shown.output);
        const PanelRect& button = state.save_settings_button;
        std::printf("screenshot %s: output panel at %d,%d %dx%d, frame %ld; its output frame: %s; "
                    "save settings button at %d,%d %dx%d\n",
                    path.c_str(), output.x, output.y, output.width, output.height, shown.index, output_path.c_str(),
                    button.x, button.y, button.width, button.height);
        std::fflush(stdout);
        state.message = "screenshot: " + path;
    }

    bool run(bool (*interrupted)()) {
        const auto start = Clock::now();
        auto next_frame = start;
        const auto frame_period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.max_fps));
        while (!glfwWindowShouldClose(window)) {
            if (interrupted()) break;
            // Redraw on input, on a new frame (the pipeline posts an event) and 4 times a second
            // for the figures, never faster than max_fps: a software GL renderer shares the
            // cores with synthesis, so idle redraws would cost it throughput.
            glfwWaitEventsTimeout(0.25);
            if (pipeline.latest(shown, shown.index)) {
                renderer->upload(FrameRenderer::Input, shown.input);
                renderer->upload(FrameRenderer::Output, shown.output);
                renderer->upload(FrameRenderer::Modes, shown.modes);
                ++frames_shown;
                state.display_latency_ms = std::chrono::duration<double, std::milli>(Clock::now() - shown.captured).count();
                push(state.latency_ms, static_cast<float>(state.display_latency_ms));
                display_latency.add(state.display_latency_ms);
                if (shown.settings_serial != announced_serial) {
                    announced_serial = shown.settings_serial;
                    std::printf("frame %ld uses settings %ld (eps2 %.2f)\n", shown.index, shown.settings_serial,
                                pipeline.params().coherence.eps2);
                    std::fflush(stdout);
                }
            }
            syncKeyframes();
            syncPaintingStyle();
            const LiveStats live = pipeline.stats();
            push(state.output_fps, static_cast<float>(live.output_fps));

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            UiActions actions;
            ShowStatsPanel(state, live, shown.stats, actions);
            ShowControlsPanel(state, live, actions);
            ShowStylesPanel(state, actions);
            ShowKeyframesPanel(state, actions);
            apply(actions);
            ImGui::Render();

            int width = 0, height = 0;
            glfwGetFramebufferSize(window, &width, &height);
            glViewport(0, 0, width, height);
            glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            PanelRect input_rect{}, output_rect{};
            layout(width, input_rect, output_rect);
            if (state.side_by_side) renderer->draw(FrameRenderer::Input, input_rect, width, height, 0.0f);
            renderer->draw(FrameRenderer::Output, output_rect, width, height, state.overlay);
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

            const bool scheduled = options.screenshot_after >= 0 && frames_shown >= options.screenshot_after;
            if (screenshot_requested || scheduled) {
                saveScreenshot(scheduled ? options.screenshot_path : "analogies-screenshot.png", width, height, output_rect);
                if (scheduled) options.screenshot_after = -1;
                screenshot_requested = false;
            }
            glfwSwapBuffers(window);

            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            // With a frame limit the pipeline stops at it; the window closes once it has shown the last.
            const bool limit_reached = options.max_frames < (1L << 30) && pipeline.finished() &&
                                       shown.index + 1 >= options.max_frames;
            if (frames_shown >= options.max_frames || limit_reached || seconds >= options.max_seconds) break;
            next_frame += frame_period;
            const auto now = Clock::now();
            if (next_frame < now) next_frame = now;
            std::this_thread::sleep_until(next_frame);
        }
        pipeline.stop();
        rusage usage{};
        getrusage(RUSAGE_THREAD, &usage);
        const double cpu_s = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                             (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
        const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
        std::printf("window: %ld frames shown in %.1f s; capture to display %.0f ms median, %.0f ms p95; "
                    "UI thread %.2f s of CPU (%.0f %% of one core)\n",
                    frames_shown, wall_s, display_latency.percentile(0.5), display_latency.percentile(0.95), cpu_s, 100 * cpu_s / wall_s);
        return !interrupted();
    }
};

std::string screenshotOutputPath(const std::string& screenshot_path) {
    return screenshot_path.substr(0, screenshot_path.rfind('.')) + "-output.png";
}

bool LiveWindow::displayAvailable() {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) return false;
    glfwSetErrorCallback(silentError);
    const bool ok = glfwInit() == GLFW_TRUE;
    if (ok) glfwTerminate();
    return ok;
}

LiveWindow::LiveWindow(LivePipeline& pipeline, const WindowOptions& options) : impl_(new Impl(pipeline, options)) {}

LiveWindow::~LiveWindow() { delete impl_; }

bool LiveWindow::run(bool (*interrupted)()) { return impl_->run(interrupted); }

}  // namespace analogies::ui
