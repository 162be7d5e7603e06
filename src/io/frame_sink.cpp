#include "io/frame_sink.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <numeric>
#include <opencv2/videoio.hpp>
#include <unistd.h>
#include <vector>

#include "io/audio_mux.hpp"
#include "io/image_io.hpp"
#include "io/image_sequence.hpp"
#include "io/partial_file.hpp"
#include "io/video_encoder.hpp"
#include "io/y4m.hpp"

namespace analogies {
namespace fs = std::filesystem;
namespace {

// Renames a finished partial file onto its output; removes it where that fails.
void renameInto(const std::string& partial, const std::string& path) {
    std::error_code ec;
    fs::rename(partial, path, ec);
    if (!ec) return;
    const std::string reason = ec.message();
    fs::remove(partial, ec);
    throw fileError(path, "could not be written: " + reason);
}

// Why an image could not be written where the encoder does not say.
std::string writeFailureCause(const std::string& path, const cv::Mat& image) {
    const std::uintmax_t raw_bytes = image.total() * image.elemSize();
    if (availableBytes(path) < raw_bytes + (64u << 10)) return "the disk is full";
    if (fileSizeLimitBytes() < raw_bytes) return "the file size limit is reached (ulimit -f)";
    return "the image could not be written";
}

// The frame rate as y4m's ratio: NTSC's 30000:1001 family exactly, others to a thousandth.
Y4mHeader y4mHeaderFor(cv::Size size, double fps, const VideoTags& tags) {
    Y4mHeader header;
    header.size = size;
    header.sar_num = tags.sar_num;
    header.sar_den = tags.sar_num > 0 ? tags.sar_den : 0;
    header.siting = tags.siting;
    if (tags.rate_num > 0 && tags.rate_den > 0 &&
        std::abs(static_cast<double>(tags.rate_num) / tags.rate_den - fps) < 1e-9) {
        header.fps_num = tags.rate_num;
        header.fps_den = tags.rate_den;
        return header;
    }
    const long ntsc = std::lround(fps * 1001.0);
    if (ntsc % 1000 == 0 && std::abs(ntsc / 1001.0 - fps) < 1e-6) {
        header.fps_num = static_cast<int>(ntsc);
        header.fps_den = 1001;
    } else {
        const long milli = std::max(1L, std::lround(fps * 1000.0));
        const long common = std::gcd(milli, 1000L);
        header.fps_num = static_cast<int>(milli / common);
        header.fps_den = static_cast<int>(1000 / common);
    }
    return header;
}

class ContainerSink : public FrameSink {
public:
    ContainerSink(const std::string& path, cv::Size size, double fps, const VideoTags& tags)
        : path_(path), partial_(createPartialFile(path)), fps_(fps) {
        try {
            if (size.width % 2 || size.height % 2)
                throw fileError(path, std::to_string(size.width) + "x" + std::to_string(size.height) +
                                          ": video files take even sides only");
            encoder_ = std::make_unique<VideoEncoder>(partial_, path, size, fps, tags);
        } catch (...) {
            removePartial();
            throw;
        }
    }
    ~ContainerSink() override {
        if (finished_) return;
        encoder_.reset();
        removePartial();
    }
    void write(const cv::Mat& bgr) override { encoder_->write(bgr); }
    int finish() override {
        finished_ = true;
        const int frames_written = static_cast<int>(encoder_->frames());
        try {
            encoder_->finish();
        } catch (const IoError& e) {
            // A write failed outright: what reached the file may still play in part.
            throw IoError(std::string(e.what()) + "; what was written is kept in " + partial_);
        }
        encoder_.reset();
        const std::string audio_problem = audio_source_.empty() ? std::string() : addAudio(frames_written);
        renameInto(partial_, path_);
        if (!audio_problem.empty()) throw IoError(audio_problem + ": the file holds the video without it");
        return frames_written;
    }
    void keepAudioOf(const std::string& source) override { audio_source_ = source; }
    std::vector<std::string> takeNotes() override {
        std::vector<std::string> notes;
        notes.swap(notes_);
        return notes;
    }

private:
    void removePartial() {
        std::error_code ec;
        fs::remove(partial_, ec);
    }

    // The video written again with the audio, into a second partial file that takes the first's
    // place. The problem, where the audio could not be added; the video is kept as it was then.
    std::string addAudio(int frames) {
        std::error_code ec;
        constexpr std::uintmax_t kMarginBytes = 1u << 20;
        const std::uintmax_t video_bytes = fs::file_size(partial_, ec);
        if (ec) return fileError(path_, "the audio could not be added: " + ec.message()).what();
        const std::uintmax_t needed = video_bytes + kMarginBytes, available = availableBytes(partial_);
        if (available < needed) {
            char problem[160];
            std::snprintf(problem, sizeof problem, "no room to add the audio (%.1f MiB left, %.1f MiB needed)",
                          mib(available), mib(needed));
            return fileError(path_, problem).what();
        }
        try {
            MuxedAudio muxed = muxAudio(partial_, audio_source_, frames / fps_, path_);
            notes_ = std::move(muxed.notes);
            if (muxed.path.empty()) return {};
            removePartial();
            partial_ = muxed.path;
        } catch (const IoError& e) {
            return e.what();
        }
        return {};
    }

    std::string path_, partial_, audio_source_;
    double fps_;
    std::vector<std::string> notes_;
    std::unique_ptr<VideoEncoder> encoder_;
    bool finished_ = false;
};

class Y4mSink : public FrameSink {
public:
    // A file: through a partial file; stdout: straight into the stream.
    Y4mSink(const std::string& path, cv::Size size, double fps, const VideoTags& tags, std::function<bool()> stop)
        : path_(path),
          partial_(path == "-" ? "" : createPartialFile(path)),
          fd_(path == "-" ? stdoutForFrames() : open(partial_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC)),
          writer_(fd_, path == "-" ? "stdout" : path, y4mHeaderFor(size, fps, tags), std::move(stop)) {
        if (fd_ < 0) {
            const std::string reason = std::strerror(errno);
            std::error_code ec;
            fs::remove(partial_, ec);
            throw fileError(path, "could not be created: " + reason);
        }
    }
    ~Y4mSink() override {
        if (partial_.empty()) return;
        if (fd_ >= 0) close(fd_);
        std::error_code ec;
        if (!finished_) fs::remove(partial_, ec);
    }
    // A frame the disk cannot take is cut off again: the file ends with the last whole frame.
    void write(const cv::Mat& bgr) override {
        try {
            writer_.write(bgr);
        } catch (const DiskFullError&) {
            if (!partial_.empty() && ftruncate(fd_, whole_bytes_) != 0)
                throw fileError(path_, "could not be cut to its last whole frame");
            throw;
        }
        if (!partial_.empty()) whole_bytes_ = lseek(fd_, 0, SEEK_CUR);
    }
    int finish() override {
        finished_ = true;
        const int frames = static_cast<int>(writer_.framesWritten());
        if (partial_.empty()) return frames;
        const int closed = close(fd_);
        fd_ = -1;
        if (frames == 0) {  // the disk took no whole frame: a header alone plays nowhere
            std::error_code ec;
            fs::remove(partial_, ec);
            return 0;
        }
        if (closed != 0) {
            const std::string reason = std::strerror(errno);
            std::error_code ec;
            fs::remove(partial_, ec);
            throw fileError(path_, "could not be written: " + reason);
        }
        renameInto(partial_, path_);
        return frames;
    }

private:
    std::string path_, partial_;
    int fd_;
    off_t whole_bytes_ = 0;  // the header and the frames written whole
    Y4mWriter writer_;
    bool finished_ = false;
};

// The frames are written into a partial folder beside the sequence and moved into place by
// finish(): a run that is killed leaves a folder whose name says what it is, never a sequence
// that looks finished but is cut short.
class SequenceSink : public FrameSink {
public:
    explicit SequenceSink(const std::string& pattern) : pattern_(pattern), staging_(createPartialFolder(pattern)) {}
    ~SequenceSink() override {
        std::error_code ec;
        if (!keep_staging_) fs::remove_all(staging_, ec);
    }
    void write(const cv::Mat& bgr) override {
        const std::string name = sequenceFileName(fs::path(pattern_).filename().string(), ++number_);
        const std::string staged = (fs::path(staging_) / name).string();
        if (!writeEncodedImage(staged, bgr)) {
            std::error_code ec;
            fs::remove(staged, ec);
            // The frames before stay: finish() puts them in place.
            throw DiskFullError(
                fileError(pattern_, writeFailureCause(staged, bgr) + " at frame " + std::to_string(number_)).what());
        }
        names_.push_back(name);
    }
    int finish() override {
        const fs::path folder = fs::path(pattern_).parent_path();
        for (size_t i = 0; i < names_.size(); ++i) {
            std::error_code ec;
            fs::rename(fs::path(staging_) / names_[i], folder / names_[i], ec);
            if (!ec) continue;
            keep_staging_ = true;  // the frames not moved stay where they are, under a name that says so
            throw fileError((folder / names_[i]).string(),
                            "could not be written: " + ec.message() + "; frames " + std::to_string(i + 1) + " to " +
                                std::to_string(names_.size()) + " are kept in " + staging_);
        }
        return static_cast<int>(names_.size());
    }

private:
    std::string pattern_, staging_;
    long number_ = 0;
    std::vector<std::string> names_;
    bool keep_staging_ = false;
};

}  // namespace

std::unique_ptr<FrameSink> openFrameSink(const std::string& path, cv::Size size, double fps, const VideoTags& tags,
                                         std::function<bool()> stop) {
    switch (sinkKind(path)) {
        case SinkKind::Stdout:
        case SinkKind::Y4mFile:
            return std::make_unique<Y4mSink>(path, size, fps, tags, std::move(stop));
        case SinkKind::ImageSequence:
            return std::make_unique<SequenceSink>(path);
        case SinkKind::Container:
            break;
    }
    return std::make_unique<ContainerSink>(path, size, fps, tags);
}

}  // namespace analogies
