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
#include <opencv2/imgproc.hpp>
#include <sys/resource.h>
#include <thread>
#include <vector>

#include "io/image_io.hpp"
#include "ui/frame_renderer.hpp"
#include "ui/live_controller.hpp"
#include "ui/panels.hpp"
#include "ui/thumbnails.hpp"

namespace analogies::ui {
namespace {

using Clock = std::chrono::steady_clock;

void silentError(int, const char*) {}

}  // namespace

struct LiveWindow::Impl {
    LivePipeline& pipeline;
    WindowOptions options;
    GLFWwindow* window = nullptr;
    std::unique_ptr<FrameRenderer> renderer;
    std::unique_ptr<Thumbnails> thumbnails;
    std::unique_ptr<LiveController> controller;
    bool screenshot_requested = false;

    Impl(LivePipeline& p, const WindowOptions& o) : pipeline(p), options(o) {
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
        controller = std::make_unique<LiveController>(pipeline, o.controller);
        pipeline.onPublish([] { glfwPostEmptyEvent(); });  // thread-safe: wakes the wait below
    }

    ~Impl() {
        controller.reset();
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
        UiState& state = self.controller->state();
        UiActions actions;
        switch (key) {
            case GLFW_KEY_ESCAPE:
            case GLFW_KEY_Q:
                glfwSetWindowShouldClose(w, GLFW_TRUE);
                return;
            case GLFW_KEY_SPACE:
                actions.toggle_pause = true;
                break;
            case GLFW_KEY_N:
                actions.step = true;
                break;
            case GLFW_KEY_S:
                actions.screenshot = true;
                break;
            case GLFW_KEY_R:
                actions.toggle_record = true;
                break;
            case GLFW_KEY_K:
                actions.add_keyframe = true;
                break;
            case GLFW_KEY_M:
                state.overlay = state.overlay > 0 ? 0.0f : 0.6f;
                return;
            case GLFW_KEY_O:
                state.side_by_side = !state.side_by_side;
                return;
            case GLFW_KEY_LEFT_BRACKET:
            case GLFW_KEY_RIGHT_BRACKET:
                actions.copy_threshold_steps =
                    (key == GLFW_KEY_RIGHT_BRACKET ? 1 : -1) * ((mods & GLFW_MOD_SHIFT) ? 2 : 1);
                break;
            default:
                if (key < GLFW_KEY_1 || key > GLFW_KEY_9) return;
                actions.choose_style = key - GLFW_KEY_1;
        }
        self.apply(actions);
    }

    static void onDrop(GLFWwindow* w, int count, const char** paths) {
        of(w).controller->drop(std::vector<std::string>(paths, paths + count));
    }

    void apply(const UiActions& actions) {
        screenshot_requested |= actions.screenshot;
        controller->apply(actions);
    }

    // New thumbnails as textures: the gallery's and the keyframes'.
    void uploadThumbnails() {
        UiState& state = controller->state();
        for (StyleCard& card : state.styles)
            if (card.texture == 0) card.texture = thumbnails->add(card.thumbnail);
        for (KeyframeCard& card : state.keyframes)
            if (card.texture == 0) card.texture = thumbnails->add(card.thumbnail);
    }

    // Input and output side by side (or the output alone) across the window's top.
    void layout(int width, PanelRect& input, PanelRect& output) const {
        const cv::Mat& shown = controller->shown().result.output;
        const bool side_by_side = controller->state().side_by_side;
        const cv::Size size = shown.empty() ? cv::Size(4, 3) : shown.size();
        const int panel_w = side_by_side ? width / 2 : width;
        const int panel_h = std::min(480, panel_w * size.height / size.width);
        const int fitted_w = panel_h * size.width / size.height;
        input = {0, 0, fitted_w, panel_h};
        output = {side_by_side ? width / 2 : 0, 0, fitted_w, panel_h};
    }

    void saveScreenshot(const std::string& path, int width, int height, const PanelRect& output) {
        cv::Mat rgba(height, width, CV_8UC4);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
        cv::Mat flipped, bgr;
        cv::flip(rgba, flipped, 0);
        cv::cvtColor(flipped, bgr, cv::COLOR_RGBA2BGR);
        writeImage(path, bgr);
        // The output as the panel shows it, made on the CPU (the shader's rule).
        const FrameResult& shown = controller->shown().result;
        const std::string output_path = shown.output.empty() ? "none yet" : screenshotOutputPath(path);
        if (!shown.output.empty()) writeImage(output_path, outputAt(shown, {output.width, output.height}));
        UiState& state = controller->state();
        const PanelRect& button = state.save_settings_button;
        std::printf(
            "screenshot %s: output panel at %d,%d %dx%d, frame %ld; its output frame: %s; "
            "save settings button at %d,%d %dx%d\n",
            path.c_str(), output.x, output.y, output.width, output.height, controller->shown().index,
            output_path.c_str(), button.x, button.y, button.width, button.height);
        std::fflush(stdout);
        state.message = "screenshot: " + path;
    }

    bool run(bool (*interrupted)()) {
        const auto start = Clock::now();
        auto next_frame = start;
        const auto frame_period =
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / options.max_fps));
        while (!glfwWindowShouldClose(window)) {
            if (interrupted()) break;
            // Redraw on input, on a new frame (the pipeline posts an event) and 4 times a second
            // for the figures, never faster than max_fps: a software GL renderer shares the
            // cores with synthesis, so idle redraws would cost it throughput.
            glfwWaitEventsTimeout(0.25);
            const LiveFrame& shown = controller->shown();
            if (controller->takeFrame()) {
                renderer->upload(FrameRenderer::Input, shown.input);
                renderer->upload(FrameRenderer::Output, shown.result.output);
                renderer->upload(FrameRenderer::Modes, shown.result.modes);
                renderer->uploadMatches(shown.result.source_map, shown.result.detail,
                                        shown.result.detail_luminance_gain);
            }
            controller->sync();
            uploadThumbnails();

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            UiState& state = controller->state();
            UiActions actions;
            ShowStatsPanel(state, controller->stats(), shown.result.stats, actions);
            ShowControlsPanel(state, controller->stats(), actions);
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

            const bool scheduled =
                options.screenshot_after >= 0 && controller->framesShown() >= options.screenshot_after;
            if (screenshot_requested || scheduled) {
                saveScreenshot(scheduled ? options.screenshot_path : "analogies-screenshot.png", width, height,
                               output_rect);
                if (scheduled) options.screenshot_after = -1;
                screenshot_requested = false;
            }
            glfwSwapBuffers(window);

            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            // With a frame limit the pipeline stops at it; the window closes once it has shown the last.
            const bool limit_reached =
                options.max_frames < (1L << 30) && pipeline.finished() && shown.index + 1 >= options.max_frames;
            if (controller->framesShown() >= options.max_frames || limit_reached || seconds >= options.max_seconds)
                break;
            next_frame += frame_period;
            const auto now = Clock::now();
            if (next_frame < now) next_frame = now;
            std::this_thread::sleep_until(next_frame);
        }
        rusage usage{};
        getrusage(RUSAGE_THREAD, &usage);
        const double cpu_s =
            usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
        const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
        const LatencyHistogram& latency = controller->displayLatency();
        std::printf(
            "window: %ld frames shown in %.1f s; capture to display %.0f ms median, %.0f ms p95; "
            "UI thread %.2f s of CPU (%.0f %% of one core)\n",
            controller->framesShown(), wall_s, latency.percentile(0.5), latency.percentile(0.95), cpu_s,
            100 * cpu_s / wall_s);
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
