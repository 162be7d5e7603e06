#include "io/frame_reader.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "io/image_io.hpp"
#include "io/image_sequence.hpp"
#include "io/video_decoder.hpp"
#include "io/y4m.hpp"

namespace analogies {
namespace {

class DecodedFrames : public FrameReader {
public:
    explicit DecodedFrames(const std::string& path) : path_(path), decoder_(path) {}
    bool read(cv::Mat& frame) override {
        if (!decoder_.read(frame)) return false;
        const int undecoded = decoder_.takeUndecodedPackets();
        if (undecoded > 0 && decoded_ > 0)
            notes_.push_back(path_ + ": damaged after frame " + std::to_string(decoded_ - 1) + " (" +
                             std::to_string(undecoded) + " packets do not decode): decoding goes on after it");
        ++decoded_;
        return true;
    }
    std::optional<double> timestampMs() const override { return decoder_.timestampMs(); }
    double fps() const override { return decoder_.fps(); }
    int claimedFrames() const override { return decoder_.claimedFrames(); }
    const VideoFile& file() const override { return decoder_.file(); }

private:
    std::string path_;
    VideoDecoder decoder_;
    int decoded_ = 0;
};

class SequenceFrames : public FrameReader {
public:
    explicit SequenceFrames(const std::string& pattern) : pattern_(pattern), files_(sequenceFrames(pattern)) {
        if (files_.empty()) throw fileError(pattern, "no image matches this sequence pattern");
    }
    bool read(cv::Mat& frame) override {
        while (next_ < files_.size()) {
            const SequenceFrame& file = files_[next_++];
            const int expected = next_ > 1 ? files_[next_ - 2].number + 1 : file.number;
            if (file.number > expected)
                notes_.push_back(
                    pattern_ + ": no frame numbered " + std::to_string(expected) +
                    (file.number > expected + 1 ? " to " + std::to_string(file.number - 1) : std::string()) +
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
    double fps() const override { return 0.0; }
    int claimedFrames() const override { return static_cast<int>(files_.size()); }

private:
    std::string pattern_;
    std::vector<SequenceFrame> files_;
    size_t next_ = 0;
};

class Y4mFrames : public FrameReader {
public:
    Y4mFrames(const std::string& path, std::function<bool()> stop) {
        if (path == "-" && isatty(STDIN_FILENO))
            throw IoError(
                "-i -: stdin is a terminal; send a y4m stream into it (ffmpeg -i IN -f yuv4mpegpipe - | ...)");
        if (path != "-") {
            requireRegularFile(path, "a y4m file");
            fd_ = open(path.c_str(), O_RDONLY | O_CLOEXEC);
            if (fd_ < 0) throw fileError(path, std::string("cannot be read: ") + std::strerror(errno));
        }
        try {
            reader_ = std::make_unique<Y4mReader>(path == "-" ? STDIN_FILENO : fd_, path == "-" ? "stdin" : path,
                                                  std::move(stop));
        } catch (...) {
            if (fd_ >= 0) close(fd_);
            throw;
        }
        const Y4mHeader& header = reader_->header();
        VideoTags& tags = file_.tags;
        tags.sar_num = header.sar_num;
        tags.sar_den = std::max(1, header.sar_den);
        tags.rate_num = header.fps_num;
        tags.rate_den = header.fps_den;
        tags.siting = header.siting;
    }
    ~Y4mFrames() override {
        if (fd_ >= 0) close(fd_);  // stdin is not closed
    }
    bool read(cv::Mat& frame) override {
        try {
            if (!reader_->read(frame)) return false;
            ++frames_;
            return true;
        } catch (const IoError& e) {
            // Upstream gone mid-frame: the stream has ended, after every whole frame.
            if (frames_ == 0) throw;  // the first frame: no stream at all
            notes_.push_back(std::string(e.what()) + ": the stream ends there");
            return false;
        }
    }
    double fps() const override { return reader_->header().fps(); }
    const VideoFile& file() const override { return file_; }

private:
    int fd_ = -1;  // a .y4m file's
    std::unique_ptr<Y4mReader> reader_;
    VideoFile file_;  // the stream's pixel shape and rate
    int frames_ = 0;
};

}  // namespace

std::vector<std::string> FrameReader::takeNotes() {
    std::vector<std::string> notes;
    notes.swap(notes_);
    return notes;
}

bool isStillImage(const std::string& path) {
    return !isSequencePattern(path) && lowerExtension(path) != ".gif" && cv::haveImageReader(path);
}

std::unique_ptr<FrameReader> openFrameReader(const std::string& path, std::function<bool()> stop) {
    if (path == "-" || lowerExtension(path) == ".y4m") return std::make_unique<Y4mFrames>(path, std::move(stop));
    if (isSequencePattern(path)) return std::make_unique<SequenceFrames>(path);
    requireRegularFile(path, "a video file; a camera: --camera");
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == 0) throw fileError(path, "the file is empty");
    if (access(path.c_str(), R_OK) != 0) throw fileError(path, "cannot be read (permission denied)");
    if (isStillImage(path))
        throw fileError(path, "is a still image, not a video (use analogies image, or a pattern like frames/%04d.png)");
    return std::make_unique<DecodedFrames>(path);
}

}  // namespace analogies
