// Learned filters (issue 2): A a photo, A' = f(A), B other photos; B' scored against f(B).
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "engine/image_analogy.hpp"
#include "eval/metrics.hpp"
#include "eval/known_filters.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {

using Filter = std::function<cv::Mat(const cv::Mat&)>;

const char* const kExample = "stills/baboon.jpg";
const std::vector<std::string> kTargets = {"stills/home.jpg", "stills/building.jpg", "stills/squirrel_cls.jpg",
                                           "stills/fruits.jpg"};

struct Scored {
    std::string target;
    cv::Mat b, b_prime, reference;  // B, B', f(B)
};

std::vector<Scored> learn(const Filter& filter) {
    const cv::Mat a = test::loadPhoto(kExample, test::kQualitySize);
    AnalogyParams params;
    params.kappa = 0.0f;
    params.color = ColorMode::Luminance;
    std::vector<Scored> out;
    for (const std::string& target : kTargets) {
        const cv::Mat b = test::loadPhoto(target, test::kQualitySize);
        out.push_back({target, b, synthesizeImage(a, filter(a), b, params).output, filter(b)});
    }
    return out;
}

TEST(LearnedFilters, GaussianBlurBeatsTheIdentity) {
    double gain_sum = 0.0;
    const std::vector<Scored> results = learn(gaussianBlur);
    for (const Scored& r : results) {
        const double learned = psnrLuma(r.b_prime, r.reference), identity = psnrLuma(r.b, r.reference);
        const double to_b = psnrLuma(r.b_prime, r.b);
        std::printf("blur  %-24s B' vs f(B) %.2f dB (SSIM %.3f), identity %.2f dB, gain %+.2f dB, B' vs B %.2f dB\n",
                    r.target.c_str(), learned, ssimLuma(r.b_prime, r.reference), identity, learned - identity, to_b);
        EXPECT_GE(learned - identity, 1.0) << r.target;
        EXPECT_GE(learned - to_b, 2.0) << r.target << ": B' should be closer to f(B) than to B";
        gain_sum += learned - identity;
    }
    const double mean_gain = gain_sum / results.size();
    std::printf("blur  mean gain over the identity %+.2f dB\n", mean_gain);
    EXPECT_GE(mean_gain, 3.0);
}

TEST(LearnedFilters, EmbossCorrelatesWithTheTruth) {
    for (const Scored& r : learn(emboss)) {
        const double zncc = znccLuma(r.b_prime, r.reference), identity = znccLuma(r.b, r.reference);
        std::printf("emboss %-24s ZNCC(B', f(B)) %.3f, identity %.3f\n", r.target.c_str(), zncc, identity);
        EXPECT_GE(zncc, 0.3) << r.target;
    }
}

TEST(LearnedFilters, ToneFiltersAreReported) {
    const std::vector<std::pair<const char*, Filter>> filters = {{"stylization", stylization},
                                                                 {"posterize", posterize}};
    for (const auto& [name, filter] : filters)
        for (const Scored& r : learn(filter)) {
            const double learned = psnrLuma(r.b_prime, r.reference), identity = psnrLuma(r.b, r.reference);
            const double zncc = znccLuma(r.b_prime, r.reference);
            std::printf("%-11s %-24s B' vs f(B) %.2f dB, identity %.2f dB, gain %+.2f dB (no bar), ZNCC %.3f\n", name,
                        r.target.c_str(), learned, identity, learned - identity, zncc);
            // No bar on the tone (docs/QUALITY.md); but B' must be f(B)'s picture, not noise nor a copy of A'.
            EXPECT_GT(zncc, 0.5) << name << " " << r.target;
        }
}

}  // namespace
}  // namespace analogies
