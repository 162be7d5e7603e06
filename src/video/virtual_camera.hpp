// The live pipeline's virtual camera: every published output goes to a V4L2 output device (or a
// file or FIFO: video/v4l2_output.hpp) on a thread of its own, through a one-slot mailbox. A
// target slower than synthesis drops frames, counted, instead of stalling it: a camera delivers
// the newest frame. In lock-step mode push() waits for the writer instead, so that every frame
// reaches the target (replays and tests). A target that fails (the reader closed the pipe, the
// device went away) ends the virtual camera: failure() says why, and later pushes are ignored.
#pragma once
#include <atomic>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <thread>

#include "video/mailbox.hpp"
#include "video/v4l2_output.hpp"

namespace analogies {

class VirtualCamera {
public:
    // Opens and negotiates at once, so that a bad target fails here (IoError), not on the thread.
    VirtualCamera(const std::string& path, cv::Size size, bool lock_step);
    ~VirtualCamera();  // stop()
    VirtualCamera(const VirtualCamera&) = delete;
    VirtualCamera& operator=(const VirtualCamera&) = delete;

    void push(const cv::Mat& frame);
    // Before the last push of a lock-step run that is stopping: push() waits no more (it
    // replaces a frame not yet written), so that a target that takes nothing holds no one.
    void stopWaiting() { mailbox_.stopWaiting(); }
    // Writes the frame still waiting (giving it up where the target takes nothing for a second)
    // and joins the thread. Safe to call twice.
    void stop();

    const std::string& path() const { return output_.path(); }
    long written() const;
    long dropped() const { return mailbox_.dropped(); }
    std::string failure() const;  // empty while the frames go out

private:
    void run();

    V4l2Output output_;
    Mailbox<cv::Mat> mailbox_;
    std::atomic<bool> stopping_{false};
    mutable std::mutex mutex_;  // guards the two below
    long written_ = 0;
    std::string failure_;
    std::thread thread_;
};

}  // namespace analogies
