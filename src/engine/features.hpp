// Feature vectors F_l(q) of docs/ALGORITHM.md section 1: 5x5 of the unfiltered level, the causal 12 of
// the filtered level, and 3x3 + 3x3 of the coarser level's pair around the parent pixel q/2.
// Gaussian weights are folded in (each value is scaled by sqrt(w)), so the squared L2 distance
// between two vectors is the matching distance.
#pragma once
#include <array>
#include <opencv2/core.hpp>

namespace analogies {

struct Offset {
    int dx, dy;
};

// The 12 pixels of a 5x5 neighbourhood synthesised before its centre in scan-line order:
// two full rows above, then two pixels to the left.
constexpr std::array<Offset, 12> kCausalOffsets = {{
    {-2, -2}, {-1, -2}, {0, -2}, {1, -2}, {2, -2},
    {-2, -1}, {-1, -1}, {0, -1}, {1, -1}, {2, -1},
    {-2, 0},  {-1, 0},
}};

// The luminance planes (CV_32F) one level's feature vectors read; coarse_* are empty at level 1.
struct LevelPlanes {
    cv::Mat unfiltered;         // A_l or B_l
    cv::Mat filtered;           // A'_l or B'_l
    cv::Mat coarse_unfiltered;  // A_l-1 or B_l-1
    cv::Mat coarse_filtered;    // A'_l-1 or B'_l-1
};

class FeatureLayout {
public:
    static constexpr int kFineDims = 25 + 12;
    static constexpr int kCoarseDims = 9 + 9;

    // unfiltered_weight: the fine 5x5 of A_l / B_l weighs this much against the rest (1 in the
    // paper; StructureGuide::kUnfilteredWeight where structure is carried).
    explicit FeatureLayout(bool has_coarser_level, float unfiltered_weight = 1.0f);

    int dims() const { return has_coarser_ ? kFineDims + kCoarseDims : kFineDims; }

    // Writes dims() floats for pixel (x, y); pixels outside the planes read clamp-to-edge.
    void gather(const LevelPlanes& planes, int x, int y, float* out) const;

    // One row per `step`-th pixel, in scan-line order: source vectors of a fully known level.
    cv::Mat gatherAll(const LevelPlanes& planes, int step = 1) const;

private:
    bool has_coarser_;
    std::array<float, 25> fine_weight_{};    // sqrt of the 5x5 Gaussian, normalised to sum 1
    std::array<float, 25> unfiltered_block_weight_{};  // fine_weight_ times the unfiltered block's weight
    std::array<float, 9> coarse_weight_{};   // sqrt of the 3x3 Gaussian, normalised to sum 1
};

inline float squaredDistance(const float* a, const float* b, int dims) {
    float sum = 0.0f;
    for (int i = 0; i < dims; ++i) {
        const float d = a[i] - b[i];
        sum += d * d;
    }
    return sum;
}

}  // namespace analogies
