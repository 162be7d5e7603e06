// A mailbox between two threads, of one slot by default: the newest value wins. A producer that
// overwrites an unread value (drops the oldest, with more slots) counts a drop, so a slow consumer
// drops frames instead of piling up latency. In lock-step mode the producer waits for a slot to
// be read instead (no drops): with more slots, a bounded queue such as ffplay's frame queues, for
// runs that must process every frame. close() wakes every waiter; after it, put() fails and
// take() returns the values still in the slots, oldest first, then false.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>

namespace analogies {

template <typename T>
class Mailbox {
public:
    explicit Mailbox(bool lock_step = false, int slots = 1)
        : lock_step_(lock_step), capacity_(static_cast<size_t>(slots)) {}

    // False once closed.
    bool put(T value) {
        std::unique_lock<std::mutex> lock(mutex_);
        ++waiting_puts_;
        read_.wait(lock, [&] { return !lock_step_ || slots_.size() < capacity_ || closed_; });
        --waiting_puts_;
        if (closed_) return false;
        if (slots_.size() == capacity_) {
            slots_.pop_front();
            ++dropped_;
        }
        slots_.push_back(std::move(value));
        written_.notify_one();
        return true;
    }

    // Waits for a value; false once closed and empty.
    bool take(T& value) {
        std::unique_lock<std::mutex> lock(mutex_);
        written_.wait(lock, [&] { return !slots_.empty() || closed_; });
        if (slots_.empty()) return false;
        value = std::move(slots_.front());
        slots_.pop_front();
        read_.notify_one();
        return true;
    }

    void close() {
        std::lock_guard<std::mutex> lock(mutex_);
        closed_ = true;
        written_.notify_all();
        read_.notify_all();
    }

    // From now on put() replaces the value instead of waiting, as without lock-step; a put()
    // that waits returns.
    void stopWaiting() {
        std::lock_guard<std::mutex> lock(mutex_);
        lock_step_ = false;
        read_.notify_all();
    }

    // Opens a closed mailbox again, empty (for a reopened source).
    void reopen() {
        std::lock_guard<std::mutex> lock(mutex_);
        closed_ = false;
        slots_.clear();
    }

    long dropped() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return dropped_;
    }

    // Puts that wait for a slot to be read (lock-step).
    int waitingPuts() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return waiting_puts_;
    }

private:
    bool lock_step_;
    const size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable written_, read_;
    std::deque<T> slots_;
    bool closed_ = false;
    long dropped_ = 0;
    int waiting_puts_ = 0;
};

}  // namespace analogies
