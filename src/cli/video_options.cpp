#include "cli/video_options.hpp"

#include <cstdio>

#include "cli/options.hpp"
#include "cli/printable.hpp"
#include "io/image_sequence.hpp"

namespace analogies::cli {

void stopOnFullOutput(VideoWriter& writer, const std::string& why, const std::string& left_out) {
    writer.close();
    const int kept = writer.framesWritten();
    throw IoError(why + (kept == 0 ? std::string("; nothing was written")
                                   : "; stopped after " + std::to_string(kept) + " frame" + (kept == 1 ? "" : "s") +
                                         ", which the output keeps" +
                                         (left_out.empty() ? "" : " (without " + left_out + ")")));
}

void noteOlderSequenceFrames(const std::string& output, int frames_written) {
    if (sinkKind(output) != SinkKind::ImageSequence) return;
    std::vector<SequenceFrame> older;
    for (const SequenceFrame& frame : sequenceFrames(output))
        if (frame.number < 1 || frame.number > frames_written) older.push_back(frame);
    if (older.empty()) return;
    std::fprintf(stderr,
                 "%s: %zu older files match the pattern beside the %d frames written (%s%s): they are left as "
                 "they were; remove them before reading the sequence back\n",
                 printable(output).c_str(), older.size(), frames_written, printable(older.front().path).c_str(),
                 older.size() > 1 ? (" to " + older.back().path).c_str() : "");
}

std::vector<cv::Mat> readClip(const std::string& path, int max_frames, cv::Size size) {
    VideoReader reader(path);
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (static_cast<int>(frames.size()) < max_frames && reader.read(frame)) {
        for (const std::string& note : reader.takeNotes()) std::fprintf(stderr, "%s\n", printable(note).c_str());
        frames.push_back(size.area() > 0 ? fitFrame(frame, size) : frame.clone());
    }
    return frames;
}

}  // namespace analogies::cli
