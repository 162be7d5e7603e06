#include "io/video_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "io/partial_file.hpp"
#include "io/y4m.hpp"

namespace analogies {
namespace fs = std::filesystem;
VideoReader::VideoReader(const std::string& path, std::function<bool()> stop) : path_(path) {
    std::error_code ec;
    if (path == "-" || lowerExtension(path) == ".y4m") {
        if (path == "-" && isatty(STDIN_FILENO))
            throw IoError("-i -: stdin is a terminal; send a y4m stream into it (ffmpeg -i IN -f yuv4mpegpipe - | ...)");
        if (path != "-") {
            requireRegularFile(path, "a y4m file");
            y4m_fd_ = open(path.c_str(), O_RDONLY | O_CLOEXEC);
            if (y4m_fd_ < 0) throw fileError(path, std::string("cannot be read: ") + std::strerror(errno));
        }
        try {
            y4m_ = std::make_unique<Y4mReader>(path == "-" ? STDIN_FILENO : y4m_fd_, path == "-" ? "stdin" : path,
                                               std::move(stop));
            fps_ = y4m_->header().fps();
            VideoTags& tags = y4m_file_.tags;
            tags.sar_num = y4m_->header().sar_num;
            tags.sar_den = std::max(1, y4m_->header().sar_den);
            tags.rate_num = y4m_->header().fps_num;
            tags.rate_den = y4m_->header().fps_den;
            tags.siting = y4m_->header().siting;
            if (!decode(first_)) throw fileError(path == "-" ? "stdin" : path, "holds no frame");
        } catch (...) {
            if (y4m_fd_ >= 0) close(y4m_fd_);
            throw;
        }
        size_ = first_.size();
        return;
    }
    if (!isSequencePattern(path)) {
        requireRegularFile(path, "a video file; a camera: --camera");
        if (fs::file_size(path, ec) == 0) throw fileError(path, "the file is empty");
        if (access(path.c_str(), R_OK) != 0) throw fileError(path, "cannot be read (permission denied)");
        if (cv::haveImageReader(path) && lowerExtension(path) != ".gif")
            throw fileError(path, "is a still image, not a video (use analogies image, or a pattern like frames/%04d.png)");
    }
    if (isSequencePattern(path)) {
        sequence_ = sequenceFrames(path);
        if (sequence_.empty()) throw fileError(path, "no image matches this sequence pattern");
        claimed_frames_ = static_cast<int>(sequence_.size());
        if (!decode(first_)) throw fileError(path, "holds no decodable frame");
        size_ = first_.size();
        return;
    }
    decoder_ = std::make_unique<VideoDecoder>(path);
    const double fps = decoder_->fps();
    if (fps > 0.0 && fps < 1e5) fps_ = fps;  // 0.25 fps time-lapses and 1200 fps high-speed clips too
    claimed_frames_ = decoder_->claimedFrames();
    if (!decode(first_)) throw fileError(path, "holds no decodable frame");
    first_timestamp_ms_ = decoder_->timestampMs();
    size_ = first_.size();
}

VideoReader::~VideoReader() {
    if (y4m_fd_ >= 0) close(y4m_fd_);
}

bool VideoReader::read(cv::Mat& frame) {
    double timestamp_ms = 0.0;
    if (!first_.empty()) {
        frame = first_;
        first_.release();
    } else if (decode(frame)) {
        timestamp_ms = decodedTimestampMs();
    } else {
        return false;
    }
    const double gap_ms = timestamp_ms - timestamp_ms_, nominal_ms = 1000.0 / fps_;
    irregular_gap_ms_ = frames_read_ > 0 && std::abs(gap_ms - nominal_ms) > 0.5 * nominal_ms ? gap_ms : 0.0;
    timestamp_ms_ = timestamp_ms;
    ++frames_read_;
    return true;
}

double VideoReader::decodedTimestampMs() {
    // Image sequences and streams without timestamps are regular by definition.
    const double ms = decoder_ ? decoder_->timestampMs() - first_timestamp_ms_ : 0.0;
    return ms > 0.0 || frames_read_ == 0 ? std::max(ms, 0.0) : timestamp_ms_ + 1000.0 / fps_;
}

std::vector<std::string> VideoReader::takeNotes() {
    std::vector<std::string> notes;
    notes.swap(notes_);
    return notes;
}

bool VideoReader::decode(cv::Mat& frame) {
    if (y4m_) {
        try {
            return y4m_->read(frame);
        } catch (const IoError& e) {
            // Upstream gone mid-frame: the stream has ended, after every whole frame.
            if (size_.area() == 0) throw;  // the first frame: no stream at all
            notes_.push_back(std::string(e.what()) + ": the stream ends there");
            return false;
        }
    }
    if (!sequence_.empty()) {
        while (next_in_sequence_ < sequence_.size()) {
            const SequenceFrame& file = sequence_[next_in_sequence_++];
            if (next_in_sequence_ > 1 && file.number > sequence_[next_in_sequence_ - 2].number + 1)
                notes_.push_back(path_ + ": no frame numbered " + std::to_string(sequence_[next_in_sequence_ - 2].number + 1) +
                                 (file.number > sequence_[next_in_sequence_ - 2].number + 2
                                      ? " to " + std::to_string(file.number - 1) : std::string()) +
                                 ": the sequence goes on from " + file.path);
            try {
                frame = readImage(file.path);
                return true;
            } catch (const IoError& e) {
                notes_.push_back(std::string(e.what()) + ": left out of the sequence");
            }
        }
        return false;
    }
    if (!decoder_->read(frame)) return false;
    const int undecoded = decoder_->takeUndecodedPackets();
    if (undecoded > 0 && frames_read_ > 0)
        notes_.push_back(path_ + ": damaged after frame " + std::to_string(frames_read_ - 1) + " (" +
                         std::to_string(undecoded) + " packets do not decode): decoding goes on after it");
    return true;
}

VideoWriter::VideoWriter(const std::string& path, cv::Size size, double fps, const VideoTags& tags,
                         std::function<bool()> stop)
    : path_(path), size_(size) {
    checkVideoWritable(path);
    sink_ = openFrameSink(path, size, fps, tags, std::move(stop));
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const cv::Mat& frame) {
    CV_Assert(frame.size() == size_);
    cv::Mat bgr = frame;
    if (frame.type() == CV_8UC1) cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
    sink_->write(bgr);
    ++frames_;
}

void VideoWriter::close() {
    if (closed_) return;
    closed_ = true;
    frames_ = sink_->finish();
}

}  // namespace analogies
