// What a video's pixels mean beyond their values: the shape of a pixel, and the
// colour conversion behind its YUV. Read from an input so that the output can
// say the same, since a player that finds no tags guesses (BT.709 for HD,
// BT.601 for SD).
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "io/y4m.hpp"

struct AVFormatContext;

namespace analogies {

// FFmpeg's AVMediaType, without its headers.
enum class AVMediaTypeCode { Video, Audio, Subtitle, Other };

struct VideoTags {
    // Sample (pixel) aspect ratio; 0/1 where none is given, which players show as
    // square.
    int sar_num = 0, sar_den = 1;
    // FFmpeg's codes (AVColorSpace, AVColorRange, AVColorPrimaries,
    // AVColorTransferCharacteristic); FFmpeg's "unspecified" where none is given.
    // They describe YUV that the decoder turned into BGR without them (OpenCV's
    // takes every YUV as BT.601, studio range unless the pixel format says full
    // range, as yuvj420p does): an RGB input's matrix is RGB, and a range the
    // pixel format gave, which the decoder applied, is not kept.
    int matrix = 2, range = 0, primaries = 2, transfer = 2;
    // What a y4m input says exactly, for a y4m output: its frame rate as a ratio (0/0 where none
    // is known: the rate as a number then), and where its 4:2:0 chroma sits.
    int rate_num = 0, rate_den = 0;
    Y4mSiting siting = Y4mSiting::Jpeg;
};

// What a video file holds beside the frames it is read for.
struct VideoFile {
    VideoTags tags;  // of the stream the frames come from (pictureStream)
    // That stream's frames as the container counts them (MP4, AVI); 0 where it only estimates
    // them from the duration (Matroska, whose duration may be the audio's).
    int counted_frames = 0;
    bool cover_art_only = false;  // no video but a picture attached to audio (an mp3's cover)
    struct Stream {
        AVMediaTypeCode type;     // audio, subtitle, data, attachment, or a further video stream
        std::string description;  // "audio stream 1 (aac)"
    };
    std::vector<Stream> others;
};

// The video stream the frames come from: the one of the largest picture, the first of equal ones;
// a picture attached to audio (an mp3's cover) is none. -1 where there is none.
int pictureStream(const AVFormatContext& file);
// What `file` holds beside the frames of its stream `picture` (pictureStream's).
VideoFile describeVideoFile(AVFormatContext& file, int picture);
// What FFmpeg finds in `path`; empty where it cannot read it.
VideoFile probeVideoFile(const std::string& path);

// A line for each stream of `file` that an output leaves out; `audio_left_out`: why the audio is
// left out too ("this output holds no audio"), or empty where it is kept or left out on purpose.
std::vector<std::string> streamsLeftOut(const std::string& path, const VideoFile& file, const std::string& audio_left_out);

// The pixel shape of frames scaled from `from` to `to`: the picture keeps its
// shape on screen.
VideoTags scaledTags(VideoTags tags, cv::Size from, cv::Size to);

}  // namespace analogies
