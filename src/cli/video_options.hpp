// What the commands that read or write videos share, apart from the options of options.hpp.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "io/video_io.hpp"

namespace analogies::cli {

// An image sequence written over an older, longer one leaves the older frames after the new
// ones: says so on stderr (they are not removed: they are the user's).
void noteOlderSequenceFrames(const std::string& output, int frames_written);

// Closes `writer` after it took no more (DiskFullError `why`) and throws IoError saying what the
// output keeps; `left_out`: what else the output lost with it ("the audio"), or empty.
[[noreturn]] void stopOnFullOutput(VideoWriter& writer, const std::string& why, const std::string& left_out = "");

// Up to `max_frames` frames of a clip, each scaled to `size` (an empty size keeps theirs).
std::vector<cv::Mat> readClip(const std::string& path, int max_frames, cv::Size size);

}  // namespace analogies::cli
