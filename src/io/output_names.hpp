// What an output's name says it is, for the checks made before any work: the kind of frame
// output, and whether one can be written there. Names only: no video library is loaded for
// them (the `analogies` executable checks its outputs with these, src/cli/hand_off.hpp).
#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace analogies {

// The kind of output `path` names, for the checks made before any work.
enum class SinkKind { Stdout, Y4mFile, ImageSequence, Container };
SinkKind sinkKind(const std::string& path);

// .mp4, .mkv or .avi: the containers VideoWriter writes through FFmpeg.
bool knownContainer(const std::string& path);

// Throws IoError unless `path` names a writable place and a format VideoWriter writes: "-"
// (y4m to stdout), .y4m, an image sequence pattern of a still format (out/%05d.png), or a
// container (.mp4 for H.264, .mkv or .avi for lossless FFV1).
void checkVideoWritable(const std::string& path);

// `size` scaled to `long_side_px` on its long side, keeping its aspect, with even sides (as video
// files take them), each at least 2.
cv::Size evenSizeWithLongSide(cv::Size size, int long_side_px);

// Frames to stdout must be the only bytes there: the first call moves stdout to a descriptor of
// its own, which it returns (on every call), and points descriptor 1 at stderr, so that a
// message printed anywhere cannot reach the stream. Call it before anything is printed. Throws
// IoError where stdout is a terminal (frames are no text).
int stdoutForFrames();

}  // namespace analogies
