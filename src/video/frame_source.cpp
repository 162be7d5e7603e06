#include "video/frame_source.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <set>
#include <thread>

#include "io/image_io.hpp"

namespace analogies {
namespace {

using Clock = std::chrono::steady_clock;

class CameraSource : public FrameSource {
public:
    CameraSource(const std::string& device, const CameraRequest& mode) : device_(device) {
        const bool index = !device.empty() && std::all_of(device.begin(), device.end(), ::isdigit);
        const bool opened =
            index ? capture_.open(std::stoi(device), cv::CAP_V4L2) : capture_.open(device, cv::CAP_V4L2);
        if (!opened || !capture_.isOpened())
            throw IoError("camera " + device + ": not found, busy, or not a V4L2 capture device (see --list-cameras)");
        if (mode.any()) choose(mode);
    }
    bool read(cv::Mat& frame) override { return capture_.read(frame) && !frame.empty(); }
    double fps() const override {
        const double fps = capture_.get(cv::CAP_PROP_FPS);
        return fps > 0.5 ? fps : 30.0;
    }
    cv::Size frameSize() const override {
        return {static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)),
                static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT))};
    }
    std::string describe() const override { return "camera " + device_; }

private:
    // V4L2 takes the format first, then the size, then the rate; a camera that cannot give what
    // was asked picks something else, which is said rather than used.
    void choose(const CameraRequest& mode) {
        const std::string& f = mode.format;
        if (!f.empty()) capture_.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]));
        if (mode.size.area() > 0) {
            capture_.set(cv::CAP_PROP_FRAME_WIDTH, mode.size.width);
            capture_.set(cv::CAP_PROP_FRAME_HEIGHT, mode.size.height);
        }
        if (mode.fps > 0.0) capture_.set(cv::CAP_PROP_FPS, mode.fps);
        const int fourcc = static_cast<int>(capture_.get(cv::CAP_PROP_FOURCC));
        std::string format;
        for (int i = 0; i < 4; ++i) format += static_cast<char>((fourcc >> (8 * i)) & 0xff);
        const std::string mismatch =
            cameraModeMismatch(device_, mode, frameSize(), capture_.get(cv::CAP_PROP_FPS), format);
        if (!mismatch.empty()) throw IoError(mismatch);
    }

    std::string device_;
    mutable cv::VideoCapture capture_;
};

class FileSource : public FrameSource {
public:
    explicit FileSource(const SourceSpec& spec)
        : spec_(spec),
          reader_(open()),
          size_(reader_->frameSize()),
          tags_(reader_->tags()),
          pass_start_(Clock::now()) {}

    // Paced replay follows the file's own timestamps, so a variable-frame-rate file plays as
    // recorded; a reader that falls behind by more than 100 ms starts counting again from now.
    bool read(cv::Mat& frame) override {
        if (!reader_->read(frame)) {
            if (!spec_.loop || reader_->framesRead() == 0) return false;
            const double pass_ms = reader_->timestampMs() + 1000.0 / reader_->fps();
            keepNotes();
            reader_ = open();
            if (!reader_->read(frame)) return false;
            pass_start_ += since(pass_ms);
        }
        if (spec_.paced) {
            const Clock::time_point due = pass_start_ + since(reader_->timestampMs());
            if (Clock::now() - due > std::chrono::milliseconds(100))
                pass_start_ = Clock::now() - since(reader_->timestampMs());
            else
                std::this_thread::sleep_until(due);
        }
        return true;
    }
    double fps() const override { return reader_->fps(); }
    cv::Size frameSize() const override { return size_; }
    VideoTags tags() const override { return tags_; }
    std::string describe() const override { return spec_.file == "-" ? "stdin" : spec_.file; }
    void interrupt() override { interrupted_ = true; }
    std::vector<std::string> takeNotes() override {
        keepNotes();
        std::vector<std::string> notes;
        notes.swap(notes_);
        return notes;
    }

private:
    void keepNotes() {
        for (std::string& note : reader_->takeNotes())
            if (said_.insert(note).second) notes_.push_back(std::move(note));
    }

    std::unique_ptr<VideoReader> open() {
        return std::make_unique<VideoReader>(spec_.file, [this] { return interrupted_.load(); });
    }

    static Clock::duration since(double ms) {
        return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(ms));
    }

    SourceSpec spec_;
    std::atomic<bool> interrupted_{false};
    std::unique_ptr<VideoReader> reader_;
    const cv::Size size_;  // the first pass's, read while reader_ may be replaced
    const VideoTags tags_;
    Clock::time_point pass_start_;    // when the current pass through the file began
    std::vector<std::string> notes_;  // not yet taken
    std::set<std::string> said_;      // every note taken or waiting, for a file that loops
};

}  // namespace

std::unique_ptr<FrameSource> openSource(const SourceSpec& spec) {
    if (!spec.camera.empty()) return std::make_unique<CameraSource>(spec.camera, spec.camera_mode);
    return std::make_unique<FileSource>(spec);
}

std::vector<std::string> listCameras() {
    std::vector<std::string> found;
    std::error_code ec;
    std::vector<std::string> devices;
    for (const auto& entry : std::filesystem::directory_iterator("/dev", ec))
        if (entry.path().filename().string().rfind("video", 0) == 0) devices.push_back(entry.path().string());
    std::sort(devices.begin(), devices.end());
    for (const std::string& device : devices) {
        cv::VideoCapture capture(device, cv::CAP_V4L2);
        if (!capture.isOpened()) continue;
        found.push_back(device + ": " + std::to_string(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH))) + "x" +
                        std::to_string(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT))));
        capture.release();
        for (const std::string& mode : describeCameraModes(listCameraModes(device))) found.push_back("  " + mode);
    }
    return found;
}

}  // namespace analogies
