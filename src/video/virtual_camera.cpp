#include "video/virtual_camera.hpp"

#include <chrono>
#include <csignal>
#include <optional>
#include <pthread.h>

#include "io/image_io.hpp"

namespace analogies {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kStopGrace = std::chrono::seconds(1);  // for the last frame, where the target is full

// A write into a pipe whose reader has gone raises SIGPIPE in the writing thread, which would end
// the process: blocked here, it stays pending on this thread (discarded when it ends) and the
// write fails with EPIPE instead.
void blockSigpipe() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

}  // namespace

VirtualCamera::VirtualCamera(const std::string& path, cv::Size size, bool lock_step)
    : output_(path, size), mailbox_(lock_step), thread_([this] { run(); }) {}

VirtualCamera::~VirtualCamera() { stop(); }

void VirtualCamera::push(const cv::Mat& frame) { mailbox_.put(frame.clone()); }

void VirtualCamera::run() {
    blockSigpipe();
    std::optional<Clock::time_point> give_up_at;
    auto keep_waiting = [&] {
        if (!stopping_) return true;
        if (!give_up_at) give_up_at = Clock::now() + kStopGrace;
        return Clock::now() < *give_up_at;
    };
    cv::Mat frame;
    while (mailbox_.take(frame)) {
        try {
            if (!output_.write(frame, keep_waiting)) return;
        } catch (const std::exception& e) {  // a device gone, or a frame the writer cannot take
            std::lock_guard<std::mutex> lock(mutex_);
            failure_ = std::string(e.what()) + "; the virtual camera was stopped after " + std::to_string(written_) +
                       " frames";
            mailbox_.close();  // a lock-step push waits no more
            return;
        }
        std::lock_guard<std::mutex> lock(mutex_);
        ++written_;
    }
}

void VirtualCamera::stop() {
    stopping_ = true;
    mailbox_.close();  // the writer still takes the frame in the slot
    if (thread_.joinable()) thread_.join();
}

long VirtualCamera::written() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return written_;
}

std::string VirtualCamera::failure() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return failure_;
}

}  // namespace analogies
