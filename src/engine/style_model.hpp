// The example pair A : A' prepared for matching (StyleModel), and the errors of inputs that cannot be.
#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/ann_index.hpp"
#include "engine/color.hpp"
#include "engine/features.hpp"
#include "engine/params.hpp"
#include "engine/model_stream.hpp"
#include "engine/pca.hpp"
#include "engine/pyramid.hpp"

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

// The example pair A : A' made ready for matching targets of one size: scaled to its working
// size, and per level its luminance planes, the PCA of its source vectors and the ANN index over
// them. It does not depend on a target's content: the luminance remap of Hertzmann et al. 2001
// (3.4) maps the target onto A's statistics (exampleLuma), not A onto the target's, which matches
// the same pixels (the remap is affine, and distances scale alike), so one model serves every
// shot and can be kept on disk.
//
// It is prepared in two steps: the constructor scales the pair and builds its pyramids; then
// indexLevel, once per level, fits the PCA and builds the index. Levels are independent, so a
// caller may index them side by side and search a level as soon as it is indexed.
class StyleModel {
public:
    // a, a_prime: BGR 8-bit, same size. The target's size fixes the working size and the number
    // of levels. Throws InputError.
    StyleModel(const cv::Mat& a, const cv::Mat& a_prime, cv::Size target_size, const AnalogyParams& params);
    void indexLevel(int index);
    void indexAllLevels();  // side by side, the finest (three quarters of the work) first

    int levels() const { return static_cast<int>(levels_.size()); }
    const SourceLevel& level(int index) const { return levels_[index]; }  // 0 = coarsest
    const SourceLevel& finest() const { return levels_.back(); }
    // A' at its working size in its original colours (for `style` colour mode).
    const cv::Mat& filteredColour() const { return a_prime_bgr_; }
    // A's luminance statistics at its working size, which a target's luminance is remapped to.
    const LumaStats& exampleLuma() const { return example_luma_; }

    // Every level indexed, as bytes and back; read throws ModelFormatError where they cannot be
    // a model.
    void write(ModelSink& sink) const;
    static StyleModel read(ModelSource& source);

private:
    StyleModel() = default;
    void addLevels(const Pyramid& a_pyramid, const Pyramid& ap_pyramid);

    std::vector<SourceLevel> levels_;
    cv::Mat a_prime_bgr_;
    LumaStats example_luma_;
    AnalogyParams params_;
};

// Levels for a target of this size under these parameters (params.levels or the default).
// Throws InputError where the target is too small for them.
int levelsFor(cv::Size target_size, const AnalogyParams& params);
// The example pair's working size for a target: long side at most example_scale x the target's.
cv::Size workingSizeFor(cv::Size example_size, cv::Size target_size, float example_scale);

}  // namespace analogies
