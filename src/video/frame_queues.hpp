// A clip's decoding and encoding on threads of their own, beside its synthesis on the caller's:
// ReadAhead reads a few items ahead of the caller, WriteBehind writes a few behind it, each
// through a bounded queue (Mailbox in lock-step: ffplay's frame queues). An exception on either
// thread reaches the caller in place of the item it failed on; stopping either side wakes every
// wait, so that no thread is left running or blocked once they are destroyed.
#pragma once
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "video/mailbox.hpp"

namespace analogies {

constexpr int kQueuedFrames = 3;

template <typename T>
class ReadAhead {
public:
    // Calls `read` on a thread, at most `limit` times, until it gives false (the end). `stopping`
    // is set by stop(): a read that waits on a silent source (VideoReader's stop) should give up.
    ReadAhead(std::function<bool(T&)> read, int limit, std::atomic<bool>& stopping, int capacity = kQueuedFrames)
        : read_(std::move(read)), limit_(limit), stopping_(stopping), queue_(true, capacity), thread_([this] {
              run();
          }) {}
    ~ReadAhead() { stop(); }
    ReadAhead(const ReadAhead&) = delete;
    ReadAhead& operator=(const ReadAhead&) = delete;

    // The next item, waiting for it; false at the end. Throws what `read` threw, after the items
    // read before it.
    bool next(T& item) {
        if (queue_.take(item)) return true;
        if (error_) std::rethrow_exception(error_);
        return false;
    }
    // Ends the thread: the items not taken are dropped. A read under way is waited for.
    void stop() {
        stopping_ = true;
        queue_.close();
        if (thread_.joinable()) thread_.join();
    }

private:
    void run() {
        try {
            for (int i = 0; i < limit_ && !stopping_; ++i) {
                T item;
                if (!read_(item) || !queue_.put(std::move(item))) break;
            }
        } catch (...) {
            error_ = std::current_exception();  // before close(): next() sees it once the queue is empty
        }
        queue_.close();
    }

    std::function<bool(T&)> read_;
    const int limit_;
    std::atomic<bool>& stopping_;
    Mailbox<T> queue_;
    std::exception_ptr error_;
    std::thread thread_;
};

template <typename T>
class WriteBehind {
public:
    // Calls `write` on a thread for each item pushed, in order, and hands the items written back
    // (takeWritten), for the caller to say what was written. `abandoned` is set by abandon():
    // a write that waits on a stalled stream (VideoWriter's stop) should give up.
    WriteBehind(std::function<void(T&)> write, std::atomic<bool>& abandoned, int capacity = kQueuedFrames)
        : write_(std::move(write)), abandoned_(abandoned), queue_(true, capacity), thread_([this] { run(); }) {}
    ~WriteBehind() { abandon(); }
    WriteBehind(const WriteBehind&) = delete;
    WriteBehind& operator=(const WriteBehind&) = delete;

    // Queues `item`, waiting while the queue is full; false once a write has failed (finish()
    // throws why) or the writing was ended.
    bool push(T item) { return queue_.put(std::move(item)); }
    // The items written since the last call, oldest first.
    std::vector<T> takeWritten() {
        std::lock_guard<std::mutex> lock(written_mutex_);
        return std::exchange(written_, {});
    }
    // Writes what is queued and ends the thread. Throws what a write threw: the items after that
    // one are not written.
    void finish() {
        queue_.close();
        join();
        if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    }
    // Ends the thread at once: what is queued is dropped, a write under way is waited for.
    void abandon() {
        abandoned_ = true;
        queue_.close();
        join();
    }

private:
    void run() {
        for (T item; !abandoned_ && queue_.take(item);) {
            try {
                write_(item);
            } catch (...) {
                error_ = std::current_exception();
                queue_.close();  // a push() that waits for room returns
                return;
            }
            std::lock_guard<std::mutex> lock(written_mutex_);
            written_.push_back(std::move(item));
        }
    }
    void join() {
        if (thread_.joinable()) thread_.join();
    }

    std::function<void(T&)> write_;
    std::atomic<bool>& abandoned_;
    Mailbox<T> queue_;
    std::exception_ptr error_;
    std::mutex written_mutex_;
    std::vector<T> written_;
    std::thread thread_;
};

}  // namespace analogies
