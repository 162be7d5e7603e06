// The read-ahead and write-behind threads of `analogies video` (video/frame_queues.hpp): items in
// order, and an error on either side ends both without a thread left running or blocked.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "video/frame_queues.hpp"
#include "video/mailbox.hpp"

namespace analogies {
namespace {

// True once `done` holds; false after 10 s, where a thread that should have moved is stuck.
bool eventually(const std::function<bool()>& done) {
    for (int i = 0; i < 10000; ++i) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return done();
}

std::vector<int> upTo(int n) {
    std::vector<int> items(static_cast<size_t>(n));
    std::iota(items.begin(), items.end(), 0);
    return items;
}

// Reads 0, 1, 2, ... and fails on `failing` (INT_MAX: never); counts its calls.
std::function<bool(int&)> counting(std::atomic<int>& reads, int failing = INT_MAX) {
    return [&reads, failing](int& item) {
        item = reads++;
        if (item == failing) throw std::runtime_error("clip.mp4: damaged at frame " + std::to_string(item));
        return true;
    };
}

TEST(MailboxTest, SlotsInLockStepAreAQueueThatKeepsEveryValueInOrder) {
    Mailbox<int> queue(true, 3);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(queue.put(i));  // room for three: none waits
    std::thread producer([&] { queue.put(3); });
    ASSERT_TRUE(eventually([&] { return queue.waitingPuts() == 1; })) << "a put into a full queue did not wait";
    std::vector<int> taken;
    for (int v = 0; taken.size() < 4 && queue.take(v);) taken.push_back(v);
    producer.join();
    EXPECT_EQ(taken, upTo(4));
    EXPECT_EQ(queue.dropped(), 0);
}

TEST(MailboxTest, SlotsWithoutLockStepDropTheOldest) {
    Mailbox<int> box(false, 3);
    for (int i = 0; i < 5; ++i) box.put(i);
    box.close();
    std::vector<int> taken;
    for (int v = 0; box.take(v);) taken.push_back(v);
    EXPECT_EQ(taken, (std::vector<int>{2, 3, 4}));
    EXPECT_EQ(box.dropped(), 2);
}

TEST(ReadAheadTest, GivesTheItemsInOrderAndReadsNoMoreThanTheLimit) {
    std::atomic<int> reads{0};
    std::atomic<bool> stopping{false};
    ReadAhead<int> ahead(counting(reads), 10, stopping);
    std::vector<int> taken;
    for (int item = 0; ahead.next(item);) taken.push_back(item);
    EXPECT_EQ(taken, upTo(10));
    EXPECT_EQ(reads, 10);
}

TEST(ReadAheadTest, AnErrorComesAfterTheItemsReadBeforeIt) {
    std::atomic<int> reads{0};
    std::atomic<bool> stopping{false};
    ReadAhead<int> ahead(counting(reads, 4), INT_MAX, stopping);
    int item = -1, taken = 0;
    try {
        while (ahead.next(item)) EXPECT_EQ(item, taken++);
        FAIL() << "the read's error did not reach next()";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "clip.mp4: damaged at frame 4");
    }
    EXPECT_EQ(taken, 4);
}

TEST(ReadAheadTest, StopEndsAReadThatWaitsOnASilentSource) {
    std::atomic<bool> stopping{false}, waiting{false};
    ReadAhead<int> ahead(
        [&](int&) {
            waiting = true;
            while (!stopping) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            return false;  // as VideoReader::read when its stop says so
        },
        INT_MAX, stopping);
    ASSERT_TRUE(eventually([&] { return waiting.load(); }));
    ahead.stop();  // returns: the read gave up
    int item = 0;
    EXPECT_FALSE(ahead.next(item));
}

TEST(WriteBehindTest, WritesEveryItemInOrderBeforeFinishReturns) {
    std::vector<int> written;
    std::atomic<bool> abandoned{false};
    WriteBehind<int> behind([&](int& item) { written.push_back(item); }, abandoned);
    for (int i = 0; i < 20; ++i) ASSERT_TRUE(behind.push(i));
    behind.finish();
    EXPECT_EQ(written, upTo(20));
    EXPECT_EQ(behind.takeWritten(), upTo(20));  // handed back, in order
    EXPECT_TRUE(behind.takeWritten().empty());
}

TEST(WriteBehindTest, AWriteErrorReleasesAPushThatWaitsOnAFullQueue) {
    std::atomic<bool> abandoned{false}, took_first{false}, fail{false};
    WriteBehind<int> behind(
        [&](int& item) {
            if (item > 0) return;
            took_first = true;
            while (!fail) std::this_thread::sleep_for(std::chrono::milliseconds(1));
            throw std::runtime_error("out.mp4: no space left on the device");
        },
        abandoned);
    std::atomic<int> pushed{0};
    std::atomic<bool> last_push{true};
    std::thread producer([&] {
        for (int i = 0; last_push; ++i) {
            last_push = behind.push(i);
            if (last_push) ++pushed;
        }
    });
    // Item 0 in the write, 1 to 3 queued: the producer waits to push 4.
    ASSERT_TRUE(eventually([&] { return took_first && pushed == 1 + kQueuedFrames; }));
    fail = true;
    producer.join();  // returns: the failed write closed the queue
    EXPECT_FALSE(last_push);
    EXPECT_EQ(pushed, 1 + kQueuedFrames);
    EXPECT_TRUE(behind.takeWritten().empty());
    try {
        behind.finish();
        FAIL() << "finish() did not throw the write's error";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "out.mp4: no space left on the device");
    }
}

TEST(WriteBehindTest, AbandonEndsAWriteThatWaitsOnAStalledStream) {
    std::atomic<bool> abandoned{false}, waiting{false};
    std::atomic<int> writes{0};
    {
        WriteBehind<int> behind(
            [&](int&) {
                ++writes;
                waiting = true;
                while (!abandoned) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                throw std::runtime_error("stdout: stopped while its reader took nothing");  // as VideoWriter::write
            },
            abandoned);
        for (int i = 0; i < 3; ++i) behind.push(i);
        ASSERT_TRUE(eventually([&] { return waiting.load(); }));
    }  // the destructor abandons: it returns, and what was queued is dropped
    EXPECT_EQ(writes, 1);
}

// The command's pipeline: read ahead, each item passed on to be written behind.
TEST(FrameQueuesTest, AWriteErrorEndsAReadAheadBlockedOnAFullQueue) {
    std::atomic<int> reads{0};
    std::atomic<bool> stopping{false}, abandoned{false};
    ReadAhead<int> ahead(counting(reads), INT_MAX, stopping);
    WriteBehind<int> behind(
        [](int& item) {
            if (item == 5) throw std::runtime_error("out.mp4: no space left on the device");
        },
        abandoned);
    int item = 0, taken = 0;
    while (ahead.next(item) && behind.push(item)) ++taken;
    ++taken;  // the item whose push failed
    // The read-ahead fills its queue with the items not taken, and waits to put one more.
    ASSERT_TRUE(eventually([&] { return reads == taken + kQueuedFrames + 1; }));
    ahead.stop();  // returns: the put that waited ends
    EXPECT_THROW(behind.finish(), std::runtime_error);
    EXPECT_EQ(behind.takeWritten(), upTo(5));
    EXPECT_EQ(reads, taken + kQueuedFrames + 1);
}

TEST(FrameQueuesTest, AReadErrorReachesTheCallerWhileTheWriterWaitsForItems) {
    std::atomic<int> reads{0};
    std::atomic<bool> stopping{false}, abandoned{false};
    std::vector<int> written;
    ReadAhead<int> ahead(counting(reads, 3), INT_MAX, stopping);
    WriteBehind<int> behind([&](int& v) { written.push_back(v); }, abandoned);
    int item = 0;
    EXPECT_THROW(
        {
            while (ahead.next(item)) EXPECT_TRUE(behind.push(item));
        },
        std::runtime_error);
    behind.finish();  // returns: the writer waiting for an item ends once the queue is closed
    EXPECT_EQ(written, upTo(3));
}

}  // namespace
}  // namespace analogies
