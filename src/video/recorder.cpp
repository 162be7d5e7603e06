#include "video/recorder.hpp"

#include <chrono>
#include <opencv2/imgproc.hpp>

namespace analogies {

Recorder::Recorder(const std::string& path, cv::Size size, double fps, const VideoTags& tags, int capacity)
    : writer_(path, size, fps, tags, [this] { return abandon_.load(); }),
      size_(size),
      capacity_(capacity),
      thread_([this] { run(); }) {}

Recorder::~Recorder() {
    try {
        stop();
    } catch (const std::exception&) {
        // The destructor must not throw; stop() called explicitly reports the error.
    }
}

void Recorder::push(const cv::Mat& frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto start = std::chrono::steady_clock::now();
    not_full_.wait(lock, [&] { return static_cast<int>(queue_.size()) < capacity_ || stopping_; });
    blocked_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (stopping_) return;
    cv::Mat copy;
    if (frame.size() == size_)
        copy = frame.clone();
    else
        cv::resize(frame, copy, size_, 0, 0, cv::INTER_AREA);
    queue_.push_back(std::move(copy));
    not_empty_.notify_one();
}

void Recorder::run() {
    for (;;) {
        cv::Mat frame;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            not_empty_.wait(lock, [&] { return !queue_.empty() || stopping_; });
            if (queue_.empty()) return;
            frame = std::move(queue_.front());
            queue_.pop_front();
            not_full_.notify_one();
        }
        try {
            writer_.write(frame);
        } catch (const BrokenPipeError& e) {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                reader_gone_ = true;
            }
            fail(e.what());
            return;
        } catch (const StreamStopped& e) {  // stop() while a pipe's reader took nothing
            fail(e.what());
            return;
        } catch (const std::exception& e) {  // the disk filled up, a sequence's frame could not be written
            fail(e.what());
            return;
        }
        std::lock_guard<std::mutex> lock(mutex_);
        ++written_;
    }
}

void Recorder::fail(const std::string& why) {
    std::string failure = why;
    try {
        writer_.close();
        failure +=
            writer_.framesWritten() == 0
                ? std::string("; the recording was stopped before its first frame: nothing was written")
                : "; the recording was stopped and keeps its " + std::to_string(writer_.framesWritten()) + " frames";
    } catch (const IoError& e) {
        failure = e.what();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = failure;
    stopping_ = true;
    queue_.clear();
    not_full_.notify_all();
}

void Recorder::stop() {
    abandon_ = true;  // what is queued is still written, unless a pipe's reader has stalled
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
        not_empty_.notify_all();
        not_full_.notify_all();
    }
    if (thread_.joinable()) thread_.join();
    writer_.close();
}

int Recorder::written() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return written_;
}

int Recorder::queued() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<int>(queue_.size());
}

std::string Recorder::failure() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
}

bool Recorder::readerGone() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return reader_gone_;
}

double Recorder::blockedMs() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return blocked_ms_;
}

}  // namespace analogies
