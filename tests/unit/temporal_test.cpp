#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"
#include "engine/level_synthesis.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "eval/known_filters.hpp"
#include "eval/metrics.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

cv::Mat texture(cv::Size size, int seed) {
    cv::Mat m;
    test::randomTexture(size, seed).convertTo(m, CV_32F);
    return m;
}

// A camera that turns: the left half moved by (1, 0), the right half by (2, 0). coh counts a
// neighbour whose displacement is one off as kept with a slack of 1 px, and not with 0 (the
// paper's exact rule).
TEST(Coherence, SlackCountsNeighboursMovedOnePixelDifferentlyAsKept) {
    const cv::Size size(16, 16);
    const cv::Mat flat(size, CV_32F, cv::Scalar(100));
    MotionField motion;
    motion.prev.create(size, CV_32S);
    motion.displacement.create(size, CV_16SC2);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const short dx = x < 8 ? 1 : 2;
            motion.displacement.at<cv::Vec2s>(y, x) = {dx, 0};
            motion.prev.at<int>(y, x) = x + dx < size.width ? y * size.width + x + dx : -1;
        }
    const cv::Mat prev_map(size, CV_32S, cv::Scalar(0));
    const LevelPlanes target{flat, flat, {}, {}};
    for (int slack : {0, 1}) {
        CoherenceThresholds t;
        t.slack_px = slack;
        const PreviousLevel prev{flat, flat, prev_map, motion, t};
        const CoherenceDegree coh(prev, target);
        EXPECT_FLOAT_EQ(coh(8, 8), slack == 0 ? 3.0f / 5.0f : 1.0f) << "slack " << slack;
        EXPECT_FLOAT_EQ(coh(3, 8), 1.0f) << "slack " << slack;  // inside one half
    }
}

// Frame t is frame t-1 moved by (3, 2); the strip it uncovers is new content (black).
TEST(Coherence, OneInsideAPureTranslationAndZeroWhereContentIsNew) {
    const cv::Mat previous = texture({64, 48}, 3);
    cv::Mat current(previous.size(), CV_32F, cv::Scalar(0));
    previous(cv::Rect(0, 0, 61, 46)).copyTo(current(cv::Rect(3, 2, 61, 46)));
    cv::Mat prev8, cur8;
    previous.convertTo(prev8, CV_8U);
    current.convertTo(cur8, CV_8U);
    const MotionField motion = estimateMotion(cur8, prev8, 5, 0.16f);
    const cv::Mat prev_filtered = previous * 0.5f, prev_map(previous.size(), CV_32S, cv::Scalar(0));
    // B'_t so far: the previous B' carried along the motion, as a copy would make it.
    cv::Mat filtered(current.size(), CV_32F, cv::Scalar(0));
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) {
            const int u = motion.prev.at<int>(y, x);
            if (u >= 0) filtered.at<float>(y, x) = prev_filtered.ptr<float>()[u];
        }
    const PreviousLevel prev{previous, prev_filtered, prev_map, motion, CoherenceThresholds()};
    const LevelPlanes target{current, filtered, {}, {}};
    CoherenceDegree coh(prev, target);
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x) coh.synthesised(x, y);
    // Inside: beyond the reach (15 px) of the uncovered strip's stray claims, plus the 5x5.
    // (and 4 px from the far edges, where clamped 5x5 reads differ between the frames)
    for (int y = 2 + 15 + 2 + 2; y < 44; ++y)
        for (int x = 3 + 15 + 3 + 2; x < 60; ++x) ASSERT_FLOAT_EQ(coh(x, y), 1.0f) << x << "," << y;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 3; ++x) ASSERT_FLOAT_EQ(coh(x, y), 0.0f) << x << "," << y;
    for (int x = 0; x < 64; ++x) ASSERT_FLOAT_EQ(coh(x, 0), 0.0f) << x;
}

// A still frame, copied but for two pixels whose B' the scan changed by more than tau: coh of a
// pixel after them in scan order counts off those in its 5x5, one before them does not.
TEST(Coherence, ANeighbourSynthesisedWithAnotherFilteredValueCountsAsChanged) {
    const cv::Size size(20, 20);
    const cv::Mat b = texture(size, 7);
    MotionField motion;
    motion.prev.create(size, CV_32S);
    motion.displacement.create(size, CV_16SC2);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            motion.prev.at<int>(y, x) = y * size.width + x;
            motion.displacement.at<cv::Vec2s>(y, x) = {0, 0};
        }
    const cv::Mat prev_filtered = b * 0.5f, prev_map(size, CV_32S, cv::Scalar(0));
    cv::Mat filtered = prev_filtered.clone();
    filtered.at<float>(9, 10) += 50.0f;  // above (10, 10), in its 5x5
    filtered.at<float>(10, 8) += 50.0f;  // left of (10, 10)
    const PreviousLevel prev{b, prev_filtered, prev_map, motion, CoherenceThresholds()};
    const LevelPlanes target{b, filtered, {}, {}};
    CoherenceDegree coh(prev, target);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            float expected = -1.0f;  // not checked
            if (y == 10 && x == 10) expected = 23.0f / 25.0f;
            if (y == 9 && (x == 9 || x == 10)) expected = 1.0f;  // (9, 10) itself and (10, 8) not yet synthesised
            if (y == 11 && x == 11) expected = 24.0f / 25.0f;    // (10, 8) outside its 5x5
            if (expected >= 0.0f) {
                EXPECT_FLOAT_EQ(coh(x, y), expected) << x << "," << y;
            }
            coh.synthesised(x, y);
        }
}

// coh(p) as docs/ALGORITHM.md 2c words it, one neighbour at a time, for the test below.
float cohByTheRule(const PreviousLevel& prev, const cv::Mat& b, const cv::Mat& filtered, int x, int y) {
    const MotionField& m = prev.motion;
    if (m.prev.at<int>(y, x) < 0) return 0.0f;
    const CoherenceThresholds& t = prev.thresholds;
    const int r = t.n / 2, w = b.cols, h = b.rows;
    const cv::Vec2s d = m.displacement.at<cv::Vec2s>(y, x);
    int unchanged = 0, area = 0;
    for (int ry = std::max(0, y - r); ry <= std::min(h - 1, y + r); ++ry)
        for (int rx = std::max(0, x - r); rx <= std::min(w - 1, x + r); ++rx) {
            ++area;
            const int u = m.prev.at<int>(ry, rx);
            const cv::Vec2s rd = m.displacement.at<cv::Vec2s>(ry, rx);
            if (u < 0 || std::abs(b.at<float>(ry, rx) - prev.unfiltered.ptr<float>()[u]) > t.tau) continue;
            if (std::abs(rd[0] - d[0]) > t.slack_px || std::abs(rd[1] - d[1]) > t.slack_px) continue;
            const bool before_p = ry < y || (ry == y && rx < x);
            if (before_p && std::abs(filtered.at<float>(ry, rx) - prev.filtered.ptr<float>()[u]) > t.tau) continue;
            ++unchanged;
        }
    return static_cast<float>(unchanged) / area;
}

// CoherenceDegree counts B's part for every pixel first and takes off changed B' as the scan
// goes: on random frames, windows and slacks, frames of one row or column, it gives the rule's
// value at every pixel.
TEST(Coherence, CountingAheadGivesTheRulesValueEverywhere) {
    cv::RNG rng(11);
    const std::vector<cv::Size> sizes = {{1, 1},   {1, 7},   {7, 1},   {2, 2},  {3, 2},
                                         {300, 2}, {2, 300}, {23, 17}, {40, 40}};
    for (const cv::Size size : sizes)
        for (int n : {1, 3, 5, 7, 9}) {
            MotionField motion;
            motion.prev.create(size, CV_32S);
            motion.displacement.create(size, CV_16SC2);
            cv::Mat b(size, CV_32F), prev_b(size, CV_32F), prev_filtered(size, CV_32F), filtered(size, CV_32F);
            rng.fill(b, cv::RNG::UNIFORM, 0.0f, 20.0f);
            rng.fill(prev_b, cv::RNG::UNIFORM, 0.0f, 20.0f);
            rng.fill(prev_filtered, cv::RNG::UNIFORM, 0.0f, 100.0f);
            for (int y = 0; y < size.height; ++y)
                for (int x = 0; x < size.width; ++x) {
                    const int u = rng.uniform(0, 5) == 0 ? -1 : rng.uniform(0, size.area());
                    motion.prev.at<int>(y, x) = u;
                    motion.displacement.at<cv::Vec2s>(y, x) = {static_cast<short>(rng.uniform(-2, 3)),
                                                               static_cast<short>(rng.uniform(-2, 3))};
                    // Half of B' as a copy would make it, the rest moved by up to 20 grey levels.
                    const float carried = u >= 0 ? prev_filtered.ptr<float>()[u] : 50.0f;
                    filtered.at<float>(y, x) = carried + (rng.uniform(0, 2) ? 0.0f : rng.uniform(-20.0f, 20.0f));
                }
            CoherenceThresholds t;
            t.n = n;
            t.slack_px = rng.uniform(0, 3);
            const cv::Mat prev_map(size, CV_32S, cv::Scalar(0));
            const PreviousLevel prev{prev_b, prev_filtered, prev_map, motion, t};
            const LevelPlanes target{b, filtered, {}, {}};
            CoherenceDegree coh(prev, target);
            for (int y = 0; y < size.height; ++y)
                for (int x = 0; x < size.width; ++x) {
                    ASSERT_EQ(coh(x, y), cohByTheRule(prev, b, filtered, x, y))
                        << size << " n " << n << " slack " << t.slack_px << " at " << x << "," << y;
                    coh.synthesised(x, y);
                }
        }
}

struct TwoFrames {
    std::string name;
    cv::Mat a, a_prime, first, second;
};

// A learned blur, and two frames of a pan by (2, 1) over `wide` (100x74).
TwoFrames pan(const std::string& name, const cv::Mat& a, const cv::Mat& wide) {
    TwoFrames f;
    f.name = name;
    f.a = a;
    f.a_prime = gaussianBlur(a);
    f.first = wide(cv::Rect(0, 0, 96, 72)).clone();
    f.second = wide(cv::Rect(2, 1, 96, 72)).clone();
    return f;
}

// Shapes over blurred grain: edges, flat regions and texture, as footage has.
cv::Mat syntheticScene(cv::Size size, int seed) {
    cv::Mat scene(size, CV_8UC3);
    cv::RNG rng(seed);
    rng.fill(scene, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(scene, scene, cv::Size(), 1.5);
    for (int i = 0; i < 8; ++i)
        cv::circle(scene, {rng.uniform(0, size.width), rng.uniform(0, size.height)}, rng.uniform(4, 16),
                   cv::Scalar(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256)), -1);
    return scene;
}

// The riskiest paths run on synthetic frames and on photos.
std::vector<TwoFrames> pans() {
    return {
        pan("synthetic", syntheticScene({96, 72}, 1), syntheticScene({100, 74}, 2)),
        pan("photos", test::loadPhoto("stills/fruits.jpg", {96, 72}), test::loadPhoto("stills/home.jpg", {100, 74}))};
}

FrameResult secondFrame(const TwoFrames& f, float eps1, float eps2) {
    TemporalParams params;
    params.coherence.eps1 = eps1;
    params.coherence.eps2 = eps2;
    TemporalSynthesizer synthesizer(f.a, f.a_prime, params);
    EXPECT_TRUE(synthesizer.process(f.first).stats.first);
    return synthesizer.process(f.second);
}

// prev(p) of the second frame's finest level, found as the synthesizer finds it.
cv::Mat correspondences(const TwoFrames& f) {
    const TemporalParams params;
    return MotionEstimator(5, params.motion_smoothness, params.motion_search)
        .estimatePyramid(luminance(f.second), luminance(f.first), levelsFor(f.second.size(), params.analogy))
        .prev;
}

TEST(TemporalModes, ZeroThresholdsCopyEveryPixelWithACorrespondence) {
    for (const TwoFrames& f : pans()) {
        SCOPED_TRACE(f.name);
        const FrameResult r = secondFrame(f, 0.0f, 0.0f);
        const cv::Mat prev = correspondences(f);
        ASSERT_FALSE(r.stats.first);
        int without = 0;
        for (int y = 0; y < prev.rows; ++y)
            for (int x = 0; x < prev.cols; ++x) {
                const auto mode = static_cast<PixelMode>(r.modes.at<uchar>(y, x));
                ASSERT_EQ(mode, prev.at<int>(y, x) >= 0 ? PixelMode::Copy : PixelMode::Full) << x << "," << y;
                without += prev.at<int>(y, x) < 0;
            }
        EXPECT_GT(without, 0) << "the pan uncovers pixels with no correspondence";
    }
}

TEST(TemporalModes, ThresholdsAboveOneSearchEveryPixelInFull) {
    for (const TwoFrames& f : pans()) {
        SCOPED_TRACE(f.name);
        const FrameResult r = secondFrame(f, 1.01f, 1.01f);
        const auto pixels = r.stats.modePixels();
        long all = 0;
        for (long p : pixels) all += p;
        EXPECT_EQ(pixels[static_cast<int>(PixelMode::Full)], all);
    }
}

TEST(TemporalModes, DefaultThresholdsUseAllThreeModesOnAPan) {
    for (const TwoFrames& f : pans()) {
        SCOPED_TRACE(f.name);
        const FrameResult r = secondFrame(f, 0.3f, 0.8f);
        const auto pixels = r.stats.modePixels();
        EXPECT_GT(pixels[static_cast<int>(PixelMode::Copy)], 0);
        EXPECT_GT(pixels[static_cast<int>(PixelMode::Shortcut)], 0);
        EXPECT_GT(pixels[static_cast<int>(PixelMode::Full)], 0);
        EXPECT_EQ(pixels[static_cast<int>(PixelMode::FirstFrame)], 0);
    }
}

TEST(TemporalSynthesizer, ResetAndANewSizeStartAShot) {
    for (const TwoFrames& f : pans()) {
        SCOPED_TRACE(f.name);
        TemporalSynthesizer synthesizer(f.a, f.a_prime, TemporalParams());
        EXPECT_TRUE(synthesizer.process(f.first).stats.first);
        EXPECT_FALSE(synthesizer.process(f.second).stats.first);
        synthesizer.reset();
        EXPECT_TRUE(synthesizer.process(f.second).stats.first);
        cv::Mat smaller;
        cv::resize(f.first, smaller, {64, 48});
        const FrameResult r = synthesizer.process(smaller);
        EXPECT_TRUE(r.stats.first);
        EXPECT_EQ(r.output.size(), smaller.size());
        EXPECT_FALSE(synthesizer.process(smaller).stats.first);
    }
}

TEST(TemporalSynthesizer, IdenticalAcrossThreadCounts) {
    for (const TwoFrames& f : pans())
        for (FinestCandidate candidate : {FinestCandidate::Ann, FinestCandidate::Coarser}) {
            SCOPED_TRACE(f.name + (candidate == FinestCandidate::Ann ? ", ANN" : ", coarser"));
            std::vector<cv::Mat> outputs[2];
            for (int threads : {1, 2}) {
                TemporalParams params;
                params.analogy.threads = threads;
                params.analogy.finest_candidate = candidate;
                TemporalSynthesizer synthesizer(f.a, f.a_prime, params);
                for (const cv::Mat* frame : {&f.first, &f.second, &f.first})
                    outputs[threads - 1].push_back(synthesizer.process(*frame).output);
            }
            for (size_t i = 0; i < outputs[0].size(); ++i)
                EXPECT_EQ(cv::norm(outputs[0][i], outputs[1][i], cv::NORM_INF), 0.0) << "frame " << i;
        }
}

// FinestCandidate::Coarser, every pixel of the second frame searched in full: a finest pixel's
// match is a coherence candidate s(r) + (q - r), or the coarser level's match upsampled, which
// sits in q's own place of its 2x2 block (A here is 96x72: no clamping). The ANN walk's matches
// sit anywhere, and so do the first frame's, which keeps the walk.
TEST(TemporalSynthesizer, CoarserCandidateTakesTheUpsampledMatchWhereCoherenceLoses) {
    for (const TwoFrames& f : pans()) {
        SCOPED_TRACE(f.name);
        ASSERT_EQ(f.a.size(), cv::Size(96, 72));
        auto offParity = [&](FinestCandidate candidate, bool first) {
            TemporalParams params;
            params.analogy.kappa = 0.0f;
            params.analogy.finest_candidate = candidate;
            params.coherence.eps1 = params.coherence.eps2 = 1.01f;
            params.coherence.temporal_candidate = false;
            TemporalSynthesizer synthesizer(f.a, f.a_prime, params);
            const FrameResult one = synthesizer.process(f.first);
            const cv::Mat s = first ? one.source_map : synthesizer.process(f.second).source_map;
            int off = 0;
            for (int y = 0; y < s.rows; ++y)
                for (int x = 0; x < s.cols; ++x) {
                    const cv::Vec2i m = s.at<cv::Vec2i>(y, x);
                    bool coherent = false;
                    for (const Offset& o : kCausalOffsets) {
                        const int rx = x + o.dx, ry = y + o.dy;
                        if (rx >= 0 && ry >= 0 && rx < s.cols)
                            coherent |= s.at<cv::Vec2i>(ry, rx) - cv::Vec2i(o.dx, o.dy) == m;
                    }
                    off += !coherent && (m[0] % 2 != x % 2 || m[1] % 2 != y % 2);
                }
            return off;
        };
        EXPECT_EQ(offParity(FinestCandidate::Coarser, false), 0);
        EXPECT_GT(offParity(FinestCandidate::Ann, false), 50);
        EXPECT_GT(offParity(FinestCandidate::Coarser, true), 50);
    }
}

}  // namespace
}  // namespace analogies
