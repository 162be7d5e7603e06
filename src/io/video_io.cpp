#include "io/video_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <unistd.h>

#include "io/audio_mux.hpp"
#include "io/partial_file.hpp"

namespace analogies {
namespace fs = std::filesystem;
namespace {

IoError fileError(const std::string& path, const std::string& problem) { return IoError(path + ": " + problem); }

// FFmpeg's own log lines ("moov atom not found") would follow our one-line errors and say
// nothing that the error does not: OpenCV's FFmpeg backend logs only panics unless the user
// sets OPENCV_FFMPEG_LOGLEVEL (read when the backend first opens a file).
void quietFfmpeg() { setenv("OPENCV_FFMPEG_LOGLEVEL", "0", 0); }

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

double mib(std::uintmax_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

std::uintmax_t availableBytes(const fs::path& file) {
    std::error_code ec;
    const fs::space_info space = fs::space(file.parent_path().empty() ? fs::path(".") : file.parent_path(), ec);
    return ec ? std::numeric_limits<std::uintmax_t>::max() : space.available;
}

// Frames of either codec that the encoder still holds (x264's lookahead, FFmpeg's I/O buffer)
// and the container's index take far less than four raw frames and a MiB.
std::uintmax_t reserveFor(cv::Size size) { return (1u << 20) + 4u * 3u * static_cast<std::uintmax_t>(size.area()); }

int countFrames(const std::string& path) {
    cv::VideoCapture capture;
    try {
        if (!capture.open(path, cv::CAP_FFMPEG)) return 0;
        int frames = 0;
        while (capture.grab()) ++frames;
        return frames;
    } catch (const cv::Exception&) {
        return 0;
    }
}

}  // namespace

VideoReader::VideoReader(const std::string& path) : path_(path) {
    quietFfmpeg();
    std::error_code ec;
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
    try {
        capture_.open(path, cv::CAP_FFMPEG);
    } catch (const cv::Exception&) {
        capture_.release();
    }
    if (!capture_.isOpened()) throw fileError(path, "not a video that can be decoded");
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    if (fps > 0.0 && fps < 1e5) fps_ = fps;  // 0.25 fps time-lapses and 1200 fps high-speed clips too
    const double claimed = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    if (claimed > 0 && claimed < 1e9) claimed_frames_ = static_cast<int>(claimed);
    if (!decode(first_)) throw fileError(path, "holds no decodable frame");
    first_timestamp_ms_ = decodedTimestampMs();
    size_ = first_.size();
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
    const double ms = !sequence_.empty() ? 0.0 : capture_.get(cv::CAP_PROP_POS_MSEC) - first_timestamp_ms_;
    return ms > 0.0 || frames_read_ == 0 ? std::max(ms, 0.0) : timestamp_ms_ + 1000.0 / fps_;
}

std::vector<std::string> VideoReader::takeNotes() {
    std::vector<std::string> notes;
    notes.swap(notes_);
    return notes;
}

bool VideoReader::decode(cv::Mat& frame) {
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
    // A damaged stretch fails a few reads and then decodes again: go on past it (at the real end
    // every read fails, and these tries cost nothing).
    constexpr int kTriesPastDamage = 64;
    cv::Mat raw;
    int failed = 0;
    for (bool ok = false; !ok; ++failed) {
        if (failed == kTriesPastDamage) return false;
        try {
            ok = capture_.read(raw) && !raw.empty();
        } catch (const cv::Exception&) {
            ok = false;
        }
    }
    if (failed > 1 && frames_read_ > 0)
        notes_.push_back(path_ + ": damaged after frame " + std::to_string(frames_read_ - 1) + " (" +
                         std::to_string(failed - 1) + " unreadable packets): decoding goes on after it");
    if (raw.type() == CV_8UC1) cv::cvtColor(raw, frame, cv::COLOR_GRAY2BGR);
    else if (raw.type() == CV_8UC4) cv::cvtColor(raw, frame, cv::COLOR_BGRA2BGR);
    else frame = raw;
    return true;
}

void checkVideoWritable(const std::string& path) {
    if (!fourccFor(path)) throw fileError(path, "unknown video container (use .mp4 for H.264, .mkv or .avi for lossless FFV1)");
    checkFolderWritable(path);
    checkPartialName(path);
}

VideoWriter::VideoWriter(const std::string& path, cv::Size size, double fps) : path_(path), size_(size), fps_(fps) {
    quietFfmpeg();
    checkVideoWritable(path);
    if (size.width % 2 || size.height % 2)
        throw fileError(path, std::to_string(size.width) + "x" + std::to_string(size.height) +
                                  ": video files take even sides only");
    reserve_bytes_ = reserveFor(size);
    requireRoom();
    partial_ = createPartialFile(path);
    if (!writer_.open(partial_, cv::CAP_FFMPEG, fourccFor(path), fps, size, true)) {
        std::error_code ec;
        fs::remove(partial_, ec);
        throw fileError(path, "the encoder could not be opened");
    }
}

VideoWriter::~VideoWriter() {
    if (closed_) return;
    writer_.release();
    std::error_code ec;
    fs::remove(partial_, ec);
}

void VideoWriter::requireRoom() const {
    const std::uintmax_t available = availableBytes(path_);
    if (available >= reserve_bytes_) return;
    char problem[160];
    std::snprintf(problem, sizeof problem, "the disk is nearly full (%.1f MiB left; %.1f MiB is kept to finish the file)",
                  mib(available), mib(reserve_bytes_));
    throw DiskFullError(fileError(path_, problem).what());
}

void VideoWriter::write(const cv::Mat& frame) {
    CV_Assert(frame.size() == size_);
    requireRoom();
    cv::Mat bgr = frame;
    if (frame.type() == CV_8UC1) cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
    writer_.write(bgr);
    ++frames_;
}

void VideoWriter::close() {
    if (closed_) return;
    writer_.release();
    closed_ = true;
    // The encoder does not report failed writes; where the device ran out of room after all,
    // count what the file really holds (only then: decoding it all is slow for long files).
    const int playable = frames_ > 0 && availableBytes(partial_) < (64u << 10) ? countFrames(partial_) : frames_;
    std::error_code ec;
    if (frames_ > 0 && playable == 0) {
        fs::remove(partial_, ec);
        throw fileError(path_, "the disk filled up: the file could not be finished");
    }
    const std::string audio_problem = !audio_source_.empty() && playable > 0 ? addAudio(playable) : std::string();
    fs::rename(partial_, path_, ec);
    if (ec) {
        const std::string reason = ec.message();
        fs::remove(partial_, ec);
        throw fileError(path_, "could not be written: " + reason);
    }
    if (playable < frames_)
        throw fileError(path_, "the disk filled up: the file holds " + std::to_string(playable) + " of the " +
                                   std::to_string(frames_) + " frames written");
    if (!audio_problem.empty()) throw IoError(audio_problem + ": the file holds the video without it");
}

// The problem, where the audio could not be added; the file as it was is kept then.
std::string VideoWriter::addAudio(int frames) {
    std::error_code ec;
    const std::uintmax_t needed = fs::file_size(partial_, ec) + reserve_bytes_, available = availableBytes(partial_);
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
        fs::remove(partial_, ec);
        partial_ = muxed.path;
    } catch (const IoError& e) {
        return e.what();
    }
    return {};
}

std::vector<std::string> VideoWriter::takeNotes() {
    std::vector<std::string> notes;
    notes.swap(notes_);
    return notes;
}

}  // namespace analogies
