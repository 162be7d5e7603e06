// The engine's worker threads (engine/workers.hpp): they run every task, nested loops and
// exceptions included, and the same frames and parameters give the same bits with one worker as
// with two, every mode of the temporal method included. Synthetic frames: no data files needed.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <thread>

#include "engine/temporal_synthesizer.hpp"
#include "engine/workers.hpp"

namespace analogies {
namespace {

cv::Mat texture(cv::Size size, int seed) {
    cv::Mat noise(size, CV_8UC3);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(noise, noise, cv::Size(), 2.0);
    return noise;
}

// A pan over a texture, with a patch that changes in the last frames, so that copy, shortcut
// and full searches all run.
std::vector<cv::Mat> pan(int frames) {
    const cv::Mat scene = texture({160, 100}, 7);
    std::vector<cv::Mat> out;
    for (int t = 0; t < frames; ++t) {
        cv::Mat frame = scene(cv::Rect(2 * t, 0, 120, 90)).clone();
        if (t >= 2) cv::circle(frame, {30 + 5 * t, 45}, 12, cv::Scalar(250, 30, 30), -1);
        out.push_back(frame);
    }
    return out;
}

// True where `workers` run two tasks at once: the first waits (10 s at most) for the second.
bool twoTasksAtOnce(Workers& workers) {
    std::mutex mutex;
    std::condition_variable both;
    int entered = 0;
    workers.run(2, [&](int) {
        std::unique_lock<std::mutex> lock(mutex);
        ++entered;
        both.notify_all();
        both.wait_for(lock, std::chrono::seconds(10), [&] { return entered == 2; });
    });
    return entered == 2;
}

TEST(Workers, TwoRunTwoTasksAtOnceAndEveryTaskOnce) {
    Workers workers(2);
    EXPECT_EQ(workers.count(), 2);
    EXPECT_TRUE(twoTasksAtOnce(workers));
    std::vector<std::atomic<int>> runs(1000);
    workers.run(1000, [&](int task) { ++runs[task]; });
    for (int task = 0; task < 1000; ++task) ASSERT_EQ(runs[task].load(), 1) << "task " << task;
}

TEST(Workers, ALoopStartedInATaskRunsOnTheSameWorkers) {
    Workers workers(2);
    const WorkersInUse use(workers);
    std::atomic<int> inner{0};
    std::atomic<bool> nested_on_workers{true};
    // The outer tasks each start a loop: with two workers both outer tasks hold a thread, so the
    // inner ones can only end if they run on those same threads.
    parallelFor(2, [&](int) {
        if (&currentWorkers() != &workers) nested_on_workers = false;
        parallelFor(50, [&](int) { ++inner; });
    });
    EXPECT_EQ(inner.load(), 100);
    EXPECT_TRUE(nested_on_workers.load());
}

TEST(Workers, ATasksExceptionReachesTheCallerAndTheWorkersGoOn) {
    Workers workers(2);
    EXPECT_THROW(workers.run(100,
                             [&](int task) {
                                 if (task == 3) throw std::runtime_error("task 3 failed");
                             }),
                 std::runtime_error);
    std::atomic<int> after{0};
    workers.run(10, [&](int) { ++after; });
    EXPECT_EQ(after.load(), 10);
}

TEST(Workers, TwoOfDifferentCountsRunSideBySide) {
    Workers one(1), two(2);
    EXPECT_EQ(one.count(), 1);
    std::thread beside([&] { EXPECT_TRUE(twoTasksAtOnce(two)); });
    std::atomic<int> serial{0};
    one.run(20, [&](int) { ++serial; });
    beside.join();
    EXPECT_EQ(serial.load(), 20);
}

std::vector<FrameResult> run(int threads, const std::vector<cv::Mat>& frames, TemporalParams params = {}) {
    params.analogy.threads = threads;
    const cv::Mat a = texture({100, 80}, 1);
    cv::Mat a_prime;
    cv::bitwise_not(texture({100, 80}, 1), a_prime);
    a_prime = 0.5 * a_prime + 0.5 * texture({100, 80}, 2);
    TemporalSynthesizer synthesizer(a, a_prime, params);
    std::vector<FrameResult> results;
    for (const cv::Mat& f : frames) results.push_back(synthesizer.process(f));
    return results;
}

TEST(EngineThreads, TwoWorkersGiveTheBitsOfOne) {
    const std::vector<cv::Mat> frames = pan(5);
    const std::vector<FrameResult> one = run(1, frames), two = run(2, frames);
    std::array<long, kPixelModes> modes{};
    for (size_t t = 0; t < frames.size(); ++t) {
        EXPECT_EQ(cv::norm(one[t].output, two[t].output, cv::NORM_INF), 0.0) << "frame " << t;
        EXPECT_EQ(cv::norm(one[t].source_map, two[t].source_map, cv::NORM_INF), 0.0) << "frame " << t;
        const auto pixels = two[t].stats.modePixels();
        for (int m = 0; m < kPixelModes; ++m) modes[m] += pixels[m];
    }
    for (PixelMode m : {PixelMode::Copy, PixelMode::Shortcut, PixelMode::Full, PixelMode::FirstFrame})
        EXPECT_GT(modes[static_cast<int>(m)], 0) << "mode " << static_cast<int>(m) << " never ran";
}

// The widest coh window reads 4 rows up and 4 columns ahead of a pixel, beyond the causal 5x5:
// the wavefront must wait for those too (ThreadSanitizer sees a read that runs ahead of them).
TEST(EngineThreads, TheWidestCoherenceWindowGivesTheBitsOfOne) {
    const std::vector<cv::Mat> frames = pan(4);
    TemporalParams params;
    params.coherence.n = 9;
    const std::vector<FrameResult> two = run(2, frames, params), one = run(1, frames, params);
    for (size_t t = 0; t < frames.size(); ++t) {
        EXPECT_EQ(cv::norm(one[t].output, two[t].output, cv::NORM_INF), 0.0) << "frame " << t;
        EXPECT_EQ(cv::norm(one[t].source_map, two[t].source_map, cv::NORM_INF), 0.0) << "frame " << t;
    }
}

}  // namespace
}  // namespace analogies
