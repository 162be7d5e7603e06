// analogies live: a camera or a file stylized live, in a window or headless.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <thread>

#include "cli/commands.hpp"
#include "cli/install_paths.hpp"
#include "cli/interrupt.hpp"
#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "cli/progress_report.hpp"
#include "cli/summary.hpp"
#include "io/file_roles.hpp"
#include "io/image_io.hpp"
#include "io/video_io.hpp"
#include "ui/live_window.hpp"
#include "video/live_pipeline.hpp"

namespace analogies::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxCameraIndex = 63;  // V4L2's /dev/video0-63

void printStats(double seconds, const LiveStats& s, const FrameStats& frame) {
    std::printf(
        "t=%5.1fs  in %5.1f fps  out %5.1f fps  latency %4.0f ms (p95 %4.0f)  dropped %ld  "
        "copy %3.0f%% shortcut %3.0f%% full %3.0f%%",
        seconds, s.input_fps, s.output_fps, s.latency_median_ms, s.latency_p95_ms, s.dropped,
        100 * frame.modeShare(PixelMode::Copy), 100 * frame.modeShare(PixelMode::Shortcut),
        100 * (frame.modeShare(PixelMode::Full) + frame.modeShare(PixelMode::FirstFrame)));
    if (s.recording)
        std::printf("  rec %s %d frames (queue %d)", printable(s.record_path).c_str(), s.record_written,
                    s.record_queued);
    if (!s.virtual_camera_path.empty())
        std::printf("  vcam %s %ld frames (%ld dropped)", printable(s.virtual_camera_path).c_str(),
                    s.virtual_camera_written, s.virtual_camera_dropped);
    std::printf("  size %dx%d%s  synthesised %ld  rss %.0f MiB\n", s.working_size.width, s.working_size.height,
                s.working_size_adapts ? " (auto)" : "", s.synthesised, currentRssMiB());
    std::fflush(stdout);
}

void printSummary(const LiveStats& s, double seconds) {
    std::printf(
        "live: %ld frames captured, %ld synthesised (%.2f fps over %.1f s), %ld dropped (%.0f %%), "
        "capture to synthesis %.0f ms median, %.0f ms p95, peak RSS %.0f MiB%s\n",
        s.captured, s.synthesised, s.synthesised / seconds, seconds, s.dropped,
        s.captured ? 100.0 * s.dropped / s.captured : 0.0, s.latency_median_ms, s.latency_p95_ms, peakRssMiB(),
        interrupted() ? " (interrupted)" : "");
    if (s.working_size_adapts)
        std::printf("working size %dx%d at the end (%s; --size fixes it)\n", s.working_size.width,
                    s.working_size.height,
                    s.working_size_keeps_rate ? "chosen to keep the source's rate"
                                              : "the smallest it takes, and this machine is too slow for the "
                                                "source's rate there");
    if (s.cuts > 0) std::printf("shot cuts: %ld, the last at frame %ld\n", s.cuts, s.last_cut_frame);
    if (!s.virtual_camera_path.empty())
        std::printf("virtual camera %s: %ld frames, %ld dropped\n", printable(s.virtual_camera_path).c_str(),
                    s.virtual_camera_written, s.virtual_camera_dropped);
    std::fflush(stdout);
}

ProgressFields liveFields(const LiveStats& s, const FrameStats& frame) {
    auto number = [](double value) {
        char text[24];
        std::snprintf(text, sizeof text, "%.2f", value);
        return std::string(text);
    };
    return {{"frame", std::to_string(s.synthesised)},
            {"captured", std::to_string(s.captured)},
            {"dropped", std::to_string(s.dropped)},
            {"input_fps", number(s.input_fps)},
            {"fps", number(s.output_fps)},
            {"latency_ms", number(s.latency_median_ms)},
            {"latency_p95_ms", number(s.latency_p95_ms)},
            {"copy", number(frame.modeShare(PixelMode::Copy))},
            {"shortcut", number(frame.modeShare(PixelMode::Shortcut))},
            {"full", number(frame.modeShare(PixelMode::Full) + frame.modeShare(PixelMode::FirstFrame))},
            {"cuts", std::to_string(s.cuts)}};
}

// --camera-size, --camera-fps, --camera-format; only with --camera.
CameraRequest readCameraRequest(const ArgParser& parser) {
    CameraRequest mode;
    for (const char* option : {"--camera-size", "--camera-fps", "--camera-format"})
        if (parser.has(option) && !parser.has("--camera"))
            throw UsageError(std::string(option) + " sets how a camera captures: give --camera DEVICE too");
    if (parser.has("--camera-size"))
        parseSize("--camera-size", parser.text("--camera-size"), mode.size.width, mode.size.height);
    if (parser.has("--camera-fps")) mode.fps = parser.number("--camera-fps", 0.0, 1.0, 240.0);
    if (parser.has("--camera-format")) mode.format = parser.choice("--camera-format", {"MJPG", "YUYV"});
    return mode;
}

// analogies-keyframes/20261217-101500: a folder of its own for each run.
std::string defaultKeyframesDir() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    char name[32];
    std::strftime(name, sizeof name, "%Y%m%d-%H%M%S", &local);
    return std::string("analogies-keyframes/") + name;
}

void printNotes(LivePipeline& pipeline) {
    for (const std::string& note : pipeline.takeNotes()) std::fprintf(stderr, "%s\n", printable(note).c_str());
}

int runHeadless(LivePipeline& pipeline, double max_seconds, ProgressReport& report) {
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    double next_report = 1.0;
    LiveFrame frame;
    while (!interrupted() && !pipeline.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        pipeline.latest(frame, frame.index);
        printNotes(pipeline);
        const LiveStats s = pipeline.stats();
        if (!s.error.empty()) break;
        report.write(liveFields(s, frame.result.stats));
        if (elapsed() >= next_report) {
            printStats(elapsed(), s, frame.result.stats);
            next_report += 1.0;
        }
        if (elapsed() >= max_seconds) break;
    }
    pipeline.stop();  // closes any recording, playable, before an error is said
    printNotes(pipeline);
    const LiveStats s = pipeline.stats();
    report.write(liveFields(s, frame.result.stats), true);
    if (s.record_reader_gone) {
        std::fprintf(stderr, "%s: stopped\n", printable(s.error).c_str());
        printSummary(s, elapsed());
        return kBrokenPipeExitCode;
    }
    if (!s.error.empty()) throw std::runtime_error(s.error);
    printStats(elapsed(), s, frame.result.stats);
    printSummary(s, elapsed());
    return interrupted() ? kInterruptedExitCode : 0;
}

}  // namespace

int runLive(const std::vector<std::string>& args) {
    ArgParser parser("analogies live [-i CLIP | --camera DEVICE] [--style NAME | --a A --ap Ap] [options]",
                     "Stylizes a camera or a file live: a window with input and output side by side, live\n"
                     "figures and the method's thresholds to tune while it runs; --headless for no window.\n"
                     "Without -i or --camera it replays the bundled demo clip, looping.");
    parser
        .file("-i", "CLIP",
              "a video file, replayed at its own frame rate (looping); - reads y4m from stdin, "
              "taking the newest frame as from a camera",
              Dash::Stdio)
        .file("--camera", "DEVICE", "a camera by index (0) or device path (/dev/video2), through V4L2", Dash::Refused)
        .option("--camera-size", "WxH", "capture the camera at this size (default: its own; see --list-cameras)")
        .option("--camera-fps", "N", "capture the camera at this rate, 1-240")
        .option("--camera-format", "MJPG|YUYV", "the camera's pixel format (MJPG takes 640x480 at 30 fps on USB 2)")
        .flag("--list-cameras", "list the V4L2 cameras that open with the modes each lists, and exit")
        .flag("--no-loop", "stop at the end of the file instead of starting again");
    addStyleOptions(parser);
    addStyleCacheOption(parser);
    parser
        .option("--size", "WxH",
                "working size (default: from 320x240, the largest up to the source's that keeps its frame rate; "
                "for -i - or --lock-step, the stream's or 320x240)")
        .option("--output-size", "WxH",
                "recordings' size (default: the working size); above it, the painting's detail fills it")
        .file("--record", "OUT",
              "record every stylized frame from the start (.mkv lossless, .mp4 H.264, .y4m, "
              "out/%05d.png, or - for y4m to stdout)",
              Dash::Stdio)
        .file("-o", "OUT", "the same as --record (- writes y4m to stdout; the figures then go to stderr)", Dash::Stdio)
        .option(
            "--virtual-camera", "DEVICE",
            "send the stylized frames to a v4l2loopback device (/dev/video10), or a FIFO or file that exists, as YUYV "
            "(a file that is not empty must be named .yuyv or .yuv: it is replaced)")
        .flag("--headless", "no window: print the figures once a second")
        .option("--frames", "N", "stop after N synthesised frames")
        .option("--seconds", "S", "stop after S seconds")
        .flag("--lock-step", "replay every frame of the file, none dropped, as fast as it goes (tests)")
        .option("--screenshot-after", "K", "window: save a screenshot once K frames have been shown")
        .file("--screenshot", "shot.png",
              "where --screenshot-after saves (and shot-output.png, the output as the panel shows it)", Dash::Refused)
        .file("--keyframes-dir", "DIR",
              "window: where \"keyframe\" (K) writes a frame and its copy to paint "
              "(default analogies-keyframes/DATE-TIME)",
              Dash::Refused);
    addTemporalOptions(parser);
    addProgressOption(parser);
    if (!parser.parse(args)) return 0;
    if (parser.has("--list-cameras")) {
        const std::vector<std::string> cameras = listCameras();
        if (cameras.empty()) std::printf("no V4L2 camera found\n");
        for (const std::string& c : cameras) std::printf("%s\n", printable(c).c_str());
        return 0;
    }
    if (parser.has("-i") && parser.has("--camera"))
        throw UsageError("give either -i CLIP or --camera DEVICE, not both");
    if (parser.has("-o") && parser.has("--record"))
        throw UsageError("-o and --record are one option: give one of them");
    const std::string record_path = parser.text("-o", parser.text("--record"));
    if (record_path == "-") stdoutForFrames();
    const bool headless = parser.has("--headless");
    if (parser.has("--progress") && !headless)
        throw UsageError("--progress reports headless runs (--headless); the window shows its figures");
    const std::string keyframes_dir = parser.text("--keyframes-dir", defaultKeyframesDir());
    if (parser.has("--keyframes-dir") && headless)
        throw UsageError("--keyframes-dir is for the window's keyframes: leave out --headless");
    std::error_code ec;
    if (fs::exists(keyframes_dir, ec) && !fs::is_directory(keyframes_dir, ec))
        throw UsageError("--keyframes-dir " + keyframes_dir + ": is a file, not a folder");
    if (!headless && !ui::LiveWindow::displayAvailable())
        throw UsageError("no display found (DISPLAY is not set or cannot be opened); use --headless");
    SourceSpec spec;
    spec.camera = parser.text("--camera");
    std::string camera_path;  // the device it reads, for the check that no output is it
    if (parser.has("--camera")) {
        const std::string& c = spec.camera;
        const bool index = !c.empty() && c.size() <= 2 && c.find_first_not_of("0123456789") == std::string::npos &&
                           std::stoi(c) <= kMaxCameraIndex;
        if (!index && c.find('/') == std::string::npos)
            throw UsageError("--camera takes a camera's index, 0-" + std::to_string(kMaxCameraIndex) +
                             ", or its device path (/dev/video2), got '" + c + "' (see --list-cameras)");
        camera_path = index ? "/dev/video" + std::to_string(std::stoi(c)) : c;
    }
    spec.camera_mode = readCameraRequest(parser);
    const std::string virtual_camera = parser.text("--virtual-camera");
    if (parser.has("--virtual-camera") && virtual_camera.empty())
        throw UsageError("--virtual-camera takes a device path (/dev/video10: see README), got ''");
    spec.file = parser.has("-i") || !spec.camera.empty() ? parser.text("-i") : demoClip();
    spec.loop = !parser.has("--no-loop") && spec.file != "-";
    spec.paced = !parser.has("--lock-step") && spec.file != "-";  // a pipe comes at its own pace
    PipelineOptions options;
    // A pipe's frames keep their size (what comes in is what goes out); files and cameras are
    // scaled to a size that runs live.
    options.size =
        spec.file == "-" && !parser.has("--size") ? cv::Size() : readVideoSize(parser, "--size", {320, 240}, "");
    if (parser.has("--output-size")) options.record_size = readVideoSize(parser, "--output-size", {}, "");
    options.lock_step = parser.has("--lock-step");
    // At the source's own pace, the working size follows the machine unless --size fixes it.
    options.adapt_size = spec.paced && !parser.has("--size");
    const long max_frames = parser.integer("--frames", 1 << 30, 1, 1 << 30);
    if (parser.has("--frames")) options.max_frames = max_frames;
    const double max_seconds = parser.number("--seconds", 1e9, 0.1, 1e9);
    const StylePair style = loadStyle(parser);
    const TemporalParams params = readTemporalParams(parser, style.settings);
    FileRoles()
        .input("-i", spec.file)
        .input("--camera", camera_path)
        .style(style.dir, style.a_path, style.a_prime_path)
        .output(parser.has("-o") ? "-o" : "--record", record_path, OutputKind::Video)
        .output("--progress", progressFile(parser), OutputKind::Stream)
        .output("--virtual-camera", virtual_camera, OutputKind::Device)
        .output("--style-cache", styleCacheFolder(parser), OutputKind::Inside)
        .output("--keyframes-dir", headless ? "" : keyframes_dir, OutputKind::Inside)
        .output("--screenshot", parser.text("--screenshot"), OutputKind::Image)
        .output("--screenshot", parser.has("--screenshot") ? ui::screenshotOutputPath(parser.text("--screenshot")) : "",
                OutputKind::Image)
        .check();

    ProgressReport report(parser);
    const std::unique_ptr<StyleCache> style_cache = openStyleCache(parser);
    options.style_store = style_cache.get();
    LivePipeline pipeline(spec, style.a, style.a_prime, params, options);
    installInterruptHandler();
    // The camera first: a device that refuses leaves no recording behind.
    if (!virtual_camera.empty()) pipeline.startVirtualCamera(virtual_camera);
    if (!record_path.empty()) {
        // A recording holds the frames as they were synthesised, live: no audio to keep in step.
        if (!spec.file.empty() && spec.file != "-" && !isSequencePattern(spec.file))
            for (const std::string& line :
                 streamsLeftOut(spec.file, probeVideoFile(spec.file), "a live recording holds no audio"))
                std::fprintf(stderr, "%s\n", printable(line).c_str());
        pipeline.startRecording(record_path);
    }
    if (headless) {
        pipeline.start();
        return runHeadless(pipeline, max_seconds, report);
    }
    ui::WindowOptions window_options;
    window_options.max_frames = max_frames;
    window_options.max_seconds = max_seconds;
    window_options.controller.source_path = spec.camera.empty() ? spec.file : camera_path;
    window_options.controller.a_path = style.a_path;
    window_options.controller.a_prime_path = style.a_prime_path;
    window_options.controller.styles_root = stylesRoot();
    window_options.controller.style_dir = style.dir;
    window_options.controller.keyframes_dir = keyframes_dir;
    window_options.controller.working_width = options.size.width;
    window_options.shaders_dir = shadersDir();
    if (parser.has("--screenshot-after")) {
        window_options.screenshot_after = parser.integer("--screenshot-after", 1, 1, 1 << 30);
        window_options.screenshot_path = parser.text("--screenshot", "analogies-screenshot.png");
    }
    ui::LiveWindow window(pipeline, window_options);
    pipeline.start();
    const auto start = std::chrono::steady_clock::now();
    const bool completed = window.run(interrupted);
    pipeline.stop();
    printNotes(pipeline);
    printSummary(pipeline.stats(), std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return completed ? 0 : kInterruptedExitCode;
}

}  // namespace analogies::cli
