#include "io/video_io.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace analogies {

VideoReader::VideoReader(const std::string& path, std::function<bool()> stop)
    : path_(path), frames_(openFrameReader(path, std::move(stop))) {
    const double fps = frames_->fps();
    if (fps > 0.0 && fps < 1e5) fps_ = fps;  // 0.25 fps time-lapses and 1200 fps high-speed clips too
    claimed_frames_ = frames_->claimedFrames();
    if (!frames_->read(first_)) {
        const bool stream = path == "-" || lowerExtension(path) == ".y4m";
        throw fileError(path == "-" ? "stdin" : path, stream ? "holds no frame" : "holds no decodable frame");
    }
    first_timestamp_ms_ = frames_->timestampMs().value_or(0.0);
    size_ = first_.size();
}

VideoReader::~VideoReader() = default;

bool VideoReader::read(cv::Mat& frame) {
    double timestamp_ms = 0.0;
    if (!first_.empty()) {
        frame = first_;
        first_.release();
    } else if (frames_->read(frame)) {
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
    const double ms = frames_->timestampMs().value_or(first_timestamp_ms_) - first_timestamp_ms_;
    return ms > 0.0 || frames_read_ == 0 ? std::max(ms, 0.0) : timestamp_ms_ + 1000.0 / fps_;
}

std::vector<std::string> VideoReader::takeNotes() { return frames_->takeNotes(); }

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
