// A one-slot mailbox between two threads: the newest value wins. A producer that overwrites an
// unread value counts a drop, so a slow consumer drops frames instead of piling up latency.
// In lock-step mode the producer waits for the slot to be read instead (no drops), for replays
// that must process every frame. close() wakes every waiter; after it, put() fails and take()
// returns the value still in the slot, then false.
#pragma once
#include <condition_variable>
#include <mutex>
#include <optional>

namespace analogies {

template <typename T>
class Mailbox {
public:
    explicit Mailbox(bool lock_step = false) : lock_step_(lock_step) {}

    // False once closed.
    bool put(T value) {
        std::unique_lock<std::mutex> lock(mutex_);
        ++waiting_puts_;
        read_.wait(lock, [&] { return !lock_step_ || !slot_ || closed_; });
        --waiting_puts_;
        if (closed_) return false;
        if (slot_) ++dropped_;
        slot_ = std::move(value);
        written_.notify_one();
        return true;
    }

    // Waits for a value; false once closed and empty.
    bool take(T& value) {
        std::unique_lock<std::mutex> lock(mutex_);
        written_.wait(lock, [&] { return slot_ || closed_; });
        if (!slot_) return false;
        value = std::move(*slot_);
        slot_.reset();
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
        slot_.reset();
    }

    long dropped() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return dropped_;
    }

    // Puts that wait for the slot to be read (lock-step).
    int waitingPuts() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return waiting_puts_;
    }

private:
    bool lock_step_;
    mutable std::mutex mutex_;
    std::condition_variable written_, read_;
    std::optional<T> slot_;
    bool closed_ = false;
    long dropped_ = 0;
    int waiting_puts_ = 0;
};

}  // namespace analogies
