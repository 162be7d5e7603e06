// The engine's worker threads (OpenCV's parallel_for_; two std::threads under ThreadSanitizer,
// see thread_backend.hpp): the same frames and parameters give the same bits with one worker as
// with two, every mode of the temporal method included. Synthetic frames: no data files needed.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/temporal_synthesizer.hpp"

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

// True where parallel_for_ runs two stripes at once: the first waits (10 s at most) for the second.
bool twoStripesAtOnce() {
    std::mutex mutex;
    std::condition_variable both;
    int entered = 0;
    cv::parallel_for_(cv::Range(0, 2), [&](const cv::Range&) {
        std::unique_lock<std::mutex> lock(mutex);
        ++entered;
        both.notify_all();
        both.wait_for(lock, std::chrono::seconds(10), [&] { return entered == 2; });
    });
    return entered == 2;
}

std::vector<FrameResult> run(int threads, const std::vector<cv::Mat>& frames, const TemporalParams& params = {}) {
    const int before = cv::getNumThreads();
    cv::setNumThreads(threads);
    if (threads > 1) {
        EXPECT_TRUE(twoStripesAtOnce()) << "OpenCV's pool runs one stripe at a time";
    }
    const cv::Mat a = texture({100, 80}, 1);
    cv::Mat a_prime;
    cv::bitwise_not(texture({100, 80}, 1), a_prime);
    a_prime = 0.5 * a_prime + 0.5 * texture({100, 80}, 2);
    TemporalSynthesizer synthesizer(a, a_prime, params);
    std::vector<FrameResult> results;
    for (const cv::Mat& f : frames) results.push_back(synthesizer.process(f));
    cv::setNumThreads(before);
    return results;
}

TEST(EngineThreads, TwoWorkersGiveTheBitsOfOne) {
    const std::vector<cv::Mat> frames = pan(5);
    // Two first: once OpenCV's TBB pool has been held to one worker, it ignores later requests
    // for more (as in Determinism.ThreadCountDoesNotChangeTheOutput).
    const std::vector<FrameResult> two = run(2, frames), one = run(1, frames);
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
