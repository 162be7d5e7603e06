// analogies labels: a video (or an image) as a label map, for texture by numbers.
#include <climits>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "cli/video_options.hpp"
#include "cli/progress.hpp"
#include "engine/label_map.hpp"
#include "io/file_roles.hpp"
#include "io/image_io.hpp"
#include "io/video_io.hpp"

namespace analogies::cli {

int runLabels(const std::vector<std::string>& args) {
    ArgParser parser("analogies labels -i INPUT -o OUTPUT [--classes K] [--size WxH] [--frames N]",
                     "Draws every frame as a label map: K luminance classes of equal area (fitted on the first\n"
                     "frame, then kept, so a region keeps its label), each one grey level. The result is a B for\n"
                     "a texture-by-numbers style (one made with analogies style make --labels K). INPUT and\n"
                     "OUTPUT: videos, or two images.");
    parser.file("-i", "INPUT", "the video or image; - reads y4m from stdin", Dash::Stdio)
        .file("-o", "OUTPUT", "the label video (lossless: .mkv, .avi or a .png sequence) or image", Dash::Refused)
        .option("--classes", "K", "label classes, 2-16 (default 4; match the style's)")
        .option("--size", "WxH", "scale frames to this size first (default: the input's)")
        .option("--frames", "N", "stop after N frames (default: all)");
    addProgressOption(parser);
    if (!parser.parse(args)) return 0;
    const std::string input = parser.required("-i"), output = parser.required("-o");
    const int classes = parser.integer("--classes", 4, 2, 16);
    const int max_frames = parser.integer("--frames", INT_MAX, 1, INT_MAX);
    const bool still = cv::haveImageWriter(output) && isStillImage(input);
    FileRoles()
        .input("-i", input)
        .output("-o", output, still ? OutputKind::Image : OutputKind::Video)
        .output("--progress", progressFile(parser), OutputKind::Stream)
        .check();
    requireExactFormat("-o", output, {"a label map's greys", 255, !still});
    if (still) {
        const cv::Mat image = readImage(input);
        const cv::Mat frame = fitFrame(image, readSize(parser, "--size", image.size()));
        writeImage(output, labelMap(frame, fitLabelClasses(frame, classes)));
        std::printf("%s: label map %dx%d, %d classes\n", printable(output).c_str(), frame.cols, frame.rows, classes);
        return 0;
    }
    installInterruptHandler();
    VideoReader reader(input, interrupted);
    requireTargetSize(parser, input, readSize(parser, "--size", reader.frameSize()));  // before its sides are made even
    const cv::Size size = readVideoSize(parser, "--size", reader.frameSize(), input);
    VideoWriter writer(output, size, reader.fps(), scaledTags(reader.tags(), reader.frameSize(), size), interrupted);
    ProgressReport report(parser);
    ProgressLine progress("labels", max_frames == INT_MAX ? -1 : max_frames, &report);
    for (const std::string& line : streamsLeftOut(input, reader.file(), "a label video holds no audio"))
        std::fprintf(stderr, "%s\n", printable(line).c_str());
    LabelClasses fitted;
    cv::Mat frame;
    std::string disk_full;
    while (writer.framesWritten() < max_frames && !interrupted() && reader.read(frame)) {
        for (const std::string& note : reader.takeNotes()) std::fprintf(stderr, "\n%s\n", printable(note).c_str());
        const cv::Mat fitted_frame = fitFrame(frame, size);
        if (writer.framesWritten() == 0) fitted = fitLabelClasses(fitted_frame, classes);
        try {
            writer.write(labelMap(fitted_frame, fitted));
        } catch (const DiskFullError& e) {
            disk_full = e.what();
            break;
        }
        progress.update(writer.framesWritten(), "");
    }
    progress.finish(writer.framesWritten(), "");
    for (const std::string& note : reader.takeNotes()) std::fprintf(stderr, "%s\n", printable(note).c_str());
    if (!disk_full.empty()) stopOnFullOutput(writer, disk_full);
    writer.close();
    std::printf("%s: %d label frames %dx%d, %d classes%s\n", printable(output).c_str(), writer.framesWritten(),
                size.width, size.height, classes, interrupted() ? " (interrupted: every finished frame kept)" : "");
    return interrupted() ? kInterruptedExitCode : 0;
}

}  // namespace analogies::cli
