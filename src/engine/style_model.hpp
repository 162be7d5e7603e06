// The example pair A : A' made ready for matching one target: scaled to its working size,
// luminance-remapped to the target's statistics, and per level the PCA of its source vectors and
// the ANN index over them. Built once per target (per shot for video) and read-only afterwards.
#pragma once
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/ann_index.hpp"
#include "engine/color.hpp"
#include "engine/features.hpp"
#include "engine/params.hpp"
#include "engine/pca.hpp"

namespace analogies {

// Inputs the engine cannot work with; `subject` says which input, so a caller can name its file.
class InputError : public std::invalid_argument {
public:
    enum class Subject { Target, Example };
    InputError(Subject subject, const std::string& what) : std::invalid_argument(what), subject(subject) {}
    Subject subject;
};

struct SourceLevel {
    // A_l and A'_l luminance, remapped (CV_32F), and the coarser level's pair (empty at level 1)
    LevelPlanes planes;
    FeatureLayout layout;
    PcaProjection pca;
    std::unique_ptr<AnnIndex> index;  // over F_l(q) for every q of A_l, projected by pca

    int width() const { return planes.unfiltered.cols; }
    int height() const { return planes.unfiltered.rows; }
    // The squared distance from `vector` to F_l(source). Source vectors are gathered again from
    // the planes when asked for, not stored: the planes stay in cache, tens of MiB of vectors
    // would not.
    float distanceTo(const float* vector, int source) const {
        float gathered[FeatureLayout::kFineDims + FeatureLayout::kCoarseDims];
        layout.gather(planes, source % width(), source / width(), gathered);
        return squaredDistance(vector, gathered, layout.dims());
    }
};

class StyleModel {
public:
    // a, a_prime: BGR 8-bit, same size. The target's size fixes the working size and the number
    // of levels; its luminance statistics drive the remap. Throws InputError.
    // with_coarse_levels, if given, runs once every level but the finest is ready (never, with
    // one level), while the finest level's index may still be being built on another thread: it
    // may read those levels, and a first frame's coarse levels are synthesised there meanwhile.
    StyleModel(const cv::Mat& a, const cv::Mat& a_prime, cv::Size target_size,
               const LumaStats& target_luma, const AnalogyParams& params,
               const std::function<void(const StyleModel&)>& with_coarse_levels = {});

    int levels() const { return static_cast<int>(levels_.size()); }
    const SourceLevel& level(int index) const { return levels_[index]; }  // 0 = coarsest
    const SourceLevel& finest() const { return levels_.back(); }
    // A' at its working size in its original colours (for `style` colour mode).
    const cv::Mat& filteredColour() const { return a_prime_bgr_; }
    double buildMs() const { return build_ms_; }

private:
    std::vector<SourceLevel> levels_;
    cv::Mat a_prime_bgr_;
    double build_ms_ = 0.0;
};

// Levels for a target of this size under these parameters (params.levels or the default).
// Throws InputError where the target is too small for them.
int levelsFor(cv::Size target_size, const AnalogyParams& params);
// The example pair's working size for a target: long side at most example_scale x the target's.
cv::Size workingSizeFor(cv::Size example_size, cv::Size target_size, float example_scale);

}  // namespace analogies
