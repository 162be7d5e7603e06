// Image Analogies on one image: A : A' :: B : B'.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "engine/level_synthesis.hpp"
#include "engine/params.hpp"
#include "engine/style_model.hpp"
#include "engine/style_model_store.hpp"

namespace analogies {

struct AnalogyStats {
    double build_ms = 0.0;      // preparing the example pair (features, PCA, indexes), or loading it
    bool model_loaded = false;  // the style model came from the store
    double synthesis_ms = 0.0;  // all levels, summed (the coarse ones run during the build)
    double total_ms = 0.0;      // the whole image, from the example pair to B'
    std::vector<LevelStats> levels;  // coarsest first

    double coherentShare() const;
};

struct AnalogyResult {
    cv::Mat output;      // B', BGR 8-bit, B's size
    cv::Mat source_map;  // s at the finest level: CV_32SC2 (x, y) into A' at its working size
    AnalogyStats stats;
};

// a, a_prime, b: BGR 8-bit. Throws InputError on sizes that cannot work. store: as for
// TemporalSynthesizer, or null.
AnalogyResult synthesizeImage(const cv::Mat& a, const cv::Mat& a_prime, const cv::Mat& b,
                              const AnalogyParams& params, StyleModelStore* store = nullptr);

}  // namespace analogies
