#include "io/video_io.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstdlib>
#include <unistd.h>

#include "io/image_io.hpp"

namespace analogies {
namespace fs = std::filesystem;
namespace {

IoError fileError(const std::string& path, const std::string& problem) { return IoError(path + ": " + problem); }

// FFmpeg's own log lines ("moov atom not found") would follow our one-line errors and say
// nothing that the error does not: OpenCV's FFmpeg backend logs only panics unless the user
// sets OPENCV_FFMPEG_LOGLEVEL (read when the backend first opens a file).
void quietFfmpeg() { setenv("OPENCV_FFMPEG_LOGLEVEL", "0", 0); }

bool isPattern(const std::string& path) { return path.find('%') != std::string::npos; }

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

int fourccFor(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".mp4") return cv::VideoWriter::fourcc('a', 'v', 'c', '1');
    if (ext == ".mkv" || ext == ".avi") return cv::VideoWriter::fourcc('F', 'F', 'V', '1');
    return 0;
}

}  // namespace

VideoReader::VideoReader(const std::string& path) : path_(path) {
    quietFfmpeg();
    std::error_code ec;
    if (!isPattern(path)) {
        if (!fs::exists(path, ec)) throw fileError(path, "no such file");
        if (fs::is_directory(path, ec)) throw fileError(path, "is a folder, not a video");
        if (fs::file_size(path, ec) == 0) throw fileError(path, "the file is empty");
        if (access(path.c_str(), R_OK) != 0) throw fileError(path, "cannot be read (permission denied)");
        if (cv::haveImageReader(path) && lowerExtension(path) != ".gif")
            throw fileError(path, "is a still image, not a video (use analogies image, or a pattern like frames/%04d.png)");
    }
    try {
        capture_.open(path, isPattern(path) ? cv::CAP_IMAGES : cv::CAP_FFMPEG);
    } catch (const cv::Exception&) {
        capture_.release();
    }
    if (!capture_.isOpened())
        throw fileError(path, isPattern(path) ? "no image matches this sequence pattern" : "not a video that can be decoded");
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    if (fps > 0.5 && fps < 1000.0) fps_ = fps;
    if (!decode(first_)) throw fileError(path, "holds no decodable frame");
    size_ = first_.size();
}

bool VideoReader::read(cv::Mat& frame) {
    if (!first_.empty()) {
        frame = first_;
        first_.release();
    } else if (!decode(frame)) {
        return false;
    }
    ++frames_read_;
    return true;
}

bool VideoReader::decode(cv::Mat& frame) {
    cv::Mat raw;
    bool ok = false;
    try {
        ok = capture_.read(raw) && !raw.empty();
    } catch (const cv::Exception&) {
        ok = false;
    }
    if (!ok) return false;
    if (raw.type() == CV_8UC1) cv::cvtColor(raw, frame, cv::COLOR_GRAY2BGR);
    else if (raw.type() == CV_8UC4) cv::cvtColor(raw, frame, cv::COLOR_BGRA2BGR);
    else frame = raw;
    return true;
}

void checkVideoWritable(const std::string& path) {
    if (!fourccFor(path)) throw fileError(path, "unknown video container (use .mp4 for H.264, .mkv or .avi for lossless FFV1)");
    checkFolderWritable(path);
}

VideoWriter::VideoWriter(const std::string& path, cv::Size size, double fps) : path_(path), size_(size) {
    quietFfmpeg();
    checkVideoWritable(path);
    const fs::path target(path);
    partial_ = (target.parent_path() / ("." + target.stem().string() + ".partial" + target.extension().string())).string();
    // H.264 in 4:2:0 needs even sides; odd frames get one replicated column or row.
    const cv::Size even(size.width + size.width % 2, size.height + size.height % 2);
    if (!writer_.open(partial_, cv::CAP_FFMPEG, fourccFor(path), fps, even, true))
        throw fileError(path, "the encoder could not be opened");
}

VideoWriter::~VideoWriter() {
    if (closed_) return;
    writer_.release();
    std::error_code ec;
    fs::remove(partial_, ec);
}

void VideoWriter::write(const cv::Mat& frame) {
    CV_Assert(frame.size() == size_);
    cv::Mat bgr = frame;
    if (frame.type() == CV_8UC1) cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
    if (size_.width % 2 || size_.height % 2)
        cv::copyMakeBorder(bgr, bgr, 0, size_.height % 2, 0, size_.width % 2, cv::BORDER_REPLICATE);
    writer_.write(bgr);
    ++frames_;
}

void VideoWriter::close() {
    if (closed_) return;
    writer_.release();
    closed_ = true;
    std::error_code ec;
    fs::rename(partial_, path_, ec);
    if (ec) {
        fs::remove(partial_, ec);
        throw fileError(path_, "could not be written: " + ec.message());
    }
}

}  // namespace analogies
