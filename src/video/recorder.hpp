// Records stylized frames on a thread of its own through a bounded queue.
//
// Policy when the encoder falls behind: push() blocks the caller (the synthesis thread) until
// the queue has room, so that no frame synthesised while recording is ever lost; the time spent
// blocked is counted and shown. stop() drains the queue and closes a playable file. Where the
// disk fills up, the recording ends by itself: the file is closed with every frame written so
// far, failure() says why, and later pushes are ignored. A recording to a pipe ends the same way
// when the pipe's reader goes away.
#pragma once
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

#include "io/video_io.hpp"

namespace analogies {

class Recorder {
public:
    static constexpr int kDefaultCapacity = 16;

    // Opens the file at once, so that a bad path fails here (IoError), not on the thread.
    Recorder(const std::string& path, cv::Size size, double fps, const VideoTags& tags = {},
             int capacity = kDefaultCapacity);
    ~Recorder();  // stop()
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // A frame of another size (the working size changed) is scaled to the recording's.
    void push(const cv::Mat& frame);
    // Writes what is queued, closes the file and joins the thread. Throws IoError if the file
    // could not be finished.
    void stop();

    const std::string& path() const { return writer_.path(); }
    int written() const;
    int queued() const;
    double blockedMs() const;
    std::string failure() const;  // empty while recording goes well
    bool readerGone() const;      // the failure: a stream's reader closed it (a pipe)

private:
    void run();
    void fail(const std::string& why);  // on the thread: closes the file, ends the recording

    std::atomic<bool> abandon_{false};  // set by stop(): a write a stalled pipe does not take is given up
    VideoWriter writer_;
    const cv::Size size_;
    const int capacity_;
    mutable std::mutex mutex_;
    std::condition_variable not_empty_, not_full_;
    std::deque<cv::Mat> queue_;
    bool stopping_ = false;
    std::string failure_;
    bool reader_gone_ = false;
    int written_ = 0;
    double blocked_ms_ = 0.0;
    std::thread thread_;
};

}  // namespace analogies
