// What ffprobe says of a media file's streams, for the tests of the audio that outputs keep.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace analogies::test {

struct ProbedStream {
    std::string type, codec;  // "video" or "audio"; FFmpeg's codec name ("aac", "pcm_u8")
    double start_s = 0.0;     // the first packet's time; audio: the first decoded frame's (after an encoder's priming)
    double end_s = 0.0;       // the last packet's time and duration (a frame's, for video: .mkv stores none)
    double frame_s = 0.0;     // video: one frame, from the packets' times
};

// Every stream of the file, in its order; none where ffprobe cannot read it.
std::vector<ProbedStream> probeStreams(const std::string& path);

// The streams of one type.
std::vector<ProbedStream> streamsOf(const std::vector<ProbedStream>& streams, const std::string& type);

// Expects the file's one video stream and its audio streams, one for each of `codecs` (or of the
// names it joins: "mp2|mp3"), starting within a frame of `audio_start_s` after the video and ending within
// `tolerance_s` of it (one frame where none is given). Returns where the first audio stream ends.
double expectAudioInSync(const std::string& file, const std::vector<std::string>& codecs, double audio_start_s = 0.0,
                         std::optional<double> tolerance_s = std::nullopt);

}  // namespace analogies::test
