// Reading and writing videos: files through FFmpeg's libraries, image sequences such as
// frames/%04d.png, and y4m streams (a .y4m file, or "-": stdin and stdout, for pipes to and from
// ffmpeg). Errors name the file and the problem in one line.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "io/frame_reader.hpp"
#include "io/frame_sink.hpp"

#include "io/image_io.hpp"
#include "io/image_sequence.hpp"

namespace analogies {

class VideoReader {
public:
    // A video file, a printf-style image sequence pattern (frames/%04d.png: its files in the
    // order of their numbers, from the first there is), or a y4m stream (a .y4m file, or "-" for
    // stdin). Throws IoError when the file is missing, empty, or yields no frame. `stop` is asked
    // while a pipe is silent: a stop request then ends the stream instead of waiting on it.
    explicit VideoReader(const std::string& path, std::function<bool()> stop = {});
    ~VideoReader();
    VideoReader(const VideoReader&) = delete;
    VideoReader& operator=(const VideoReader&) = delete;

    // The next frame as BGR 8-bit; false at the end of the stream.
    bool read(cv::Mat& frame);

    const std::string& path() const { return path_; }
    cv::Size frameSize() const { return size_; }  // of the first frame
    double fps() const { return fps_; }           // the container's rate, 25 where it has none
    int framesRead() const { return frames_read_; }
    // The frame count the container's header gives (an estimate for some formats); 0 if none.
    int claimedFrames() const { return claimed_frames_; }
    // When the frame last read is due, from the first frame on: the container's timestamps.
    double timestampMs() const { return timestamp_ms_; }
    // The gap between the two frames last read, where it strays from 1 / fps() by more than half
    // of that (a variable-frame-rate file); 0 while the timing is regular.
    double irregularGapMs() const { return irregular_gap_ms_; }
    // The pixel shape and colour tags of a video file's stream (a y4m stream's pixel shape; none for sequences).
    const VideoTags& tags() const { return frames_->file().tags; }
    // What a video file holds beside the frames (its other streams); nothing for y4m and sequences.
    const VideoFile& file() const { return frames_->file(); }
    // What was left out since the last call, a line each (a gap in a sequence's numbers, a file
    // that does not decode, a damaged stretch of a video), for the caller to say.
    std::vector<std::string> takeNotes();

private:
    double decodedTimestampMs();

    std::string path_;
    std::unique_ptr<FrameReader> frames_;
    cv::Mat first_;  // read ahead at open, to fail early on a file with no decodable frame
    double first_timestamp_ms_ = 0.0;
    cv::Size size_;
    double fps_ = 25.0;
    int frames_read_ = 0, claimed_frames_ = 0;
    double timestamp_ms_ = 0.0, irregular_gap_ms_ = 0.0;
};

class VideoWriter {
public:
    // Frames go to a hidden file (or folder, for a sequence) beside `path`, given its name by
    // close(): a run that fails never leaves a partial output under the final name. Containers
    // take even sides only, and carry `tags` (the input's, video_tags.hpp). "-" streams y4m to
    // stdout. Throws IoError, or DiskFullError where the device has not the room that a
    // container keeps back to be finished (1 MiB and four raw frames).
    // `stop` is asked while a stream's reader takes nothing: a stop request then ends the
    // write (StreamStopped) instead of waiting on a stalled downstream.
    VideoWriter(const std::string& path, cv::Size size, double fps, const VideoTags& tags = {},
                std::function<bool()> stop = {});
    ~VideoWriter();  // without close(): what was written is removed (a stream keeps what it sent)
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    // BGR 8-bit, or 8-bit grey, of the size given. Throws DiskFullError where the output can
    // take no more (the disk filled up, or the file reached ulimit -f; close() still finishes it
    // with every whole frame), BrokenPipeError where a stream's reader has gone, and
    // StreamStopped.
    void write(const cv::Mat& frame);
    // close() adds the audio streams of `source` (a video file), cut to the frames written
    // (audio_mux.hpp): the video is written again with them, into a second partial file. Only
    // containers take audio: for a stream or a sequence this does nothing.
    void keepAudioOf(const std::string& source) { sink_->keepAudioOf(source); }
    // Finishes the container and gives the file its name; it plays with every frame written.
    // Throws IoError where a write failed outright (the partial file is kept then, and the error
    // names it). Where the audio cannot be added (no room for the second copy), the file keeps
    // the video and the error says so.
    void close();
    // The audio close() left out, a line each (a stream that cannot be read), for the caller to say.
    std::vector<std::string> takeNotes() { return sink_->takeNotes(); }
    // Given to write() without an error; after close(), those the output holds.
    int framesWritten() const { return frames_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    cv::Size size_;
    std::unique_ptr<FrameSink> sink_;
    int frames_ = 0;
    bool closed_ = false;
};

}  // namespace analogies
