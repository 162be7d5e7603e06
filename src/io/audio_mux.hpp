// The audio of a stylized video's source, added once the video is written (OpenCV's writer has
// no audio): a new file with the video stream copied as it is and every audio stream of the
// source, cut to the frames kept.
#pragma once
#include <string>
#include <vector>

namespace analogies {

struct MuxedAudio {
    std::string path;                // the new file (a partial file beside the output); empty: none written
    std::vector<std::string> notes;  // audio left out, a line each naming the source
};

// Writes the video stream of `video` and the audio streams of `source` to a new partial file for
// `output` (partial_file.hpp). The audio keeps its place against the start of the source's video
// stream, the frames' clock, and stops at `duration_s` (of the frames kept). A stream whose codec
// `output`'s container holds is copied, cut at the packet boundary nearest the end; raw PCM is
// encoded again as itself, and a codec the container cannot hold as AAC (FFmpeg's own encoder),
// both cut at the sample; where the muxer refuses a codec as experimental (FLAC in .mp4), every
// stream is AAC. A source without audio writes nothing and says nothing; audio that cannot be
// read or decoded is left out with a note. Throws IoError naming `output` where the new file
// cannot be written (nothing of it is left then).
MuxedAudio muxAudio(const std::string& video, const std::string& source, double duration_s, const std::string& output);

}  // namespace analogies
