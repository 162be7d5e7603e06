// BestMatch of Hertzmann et al. 2001 (docs/ALGORITHM.md section 1): the approximate nearest source
// vector, Ashikhmin's coherence candidate, and the kappa rule that chooses between them.
#pragma once
#include <limits>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/style_model.hpp"

namespace analogies {

struct Match {
    int source = -1;  // row-major index into A_l; -1 where there is no candidate
    float distance = 0.0f;
};

// The search the global step of BestMatch runs; holds its scratch buffer, so one per thread.
class ApproximateSearch {
public:
    explicit ApproximateSearch(const SourceLevel& level);
    // p_app, or no match (source -1) where no source vector lies within `bound` in the PCA space.
    // With around >= 0, only the subtree of at least subtree_size points holding `around` is
    // searched (the shortcut search).
    Match operator()(const float* feature, float bound, int around, int subtree_size);

private:
    const SourceLevel& level_;
    std::vector<float> projected_;
};

// p_coh: over the already-synthesised r in q's causal 5x5 neighbourhood, the candidate
// s(r) + (q - r) inside A_l with the smallest full-vector distance to `feature`, and the extra
// candidate `temporal` where it is >= 0 (s_t-1(prev(q)) for video, docs/ALGORITHM.md section 3).
// source_map: CV_32S, the target level's s_l, -1 where nothing is synthesised yet.
Match coherenceMatch(const SourceLevel& level, const float* feature, const cv::Mat& source_map, int x, int y,
                     int temporal = -1);

// The kappa rule: the coherence candidate wins if d_coh <= d_app * coherence_factor.
inline bool preferCoherent(const Match& coh, const Match& app, float coherence_factor) {
    return coh.source >= 0 && (app.source < 0 || coh.distance <= app.distance * coherence_factor);
}

// BestMatch: p_coh unless p_app is nearer by more than the kappa rule allows. The PCA distance
// never exceeds the full one, so a p_app that could win lies within d_coh / factor in the PCA
// space: that bound prunes the ANN search without changing which candidate is chosen.
struct BestMatchResult {
    Match match;
    bool coherent;
};
// around, subtree_size: as for ApproximateSearch (around < 0: the whole index); temporal: as
// for coherenceMatch. coarser >= 0: p_app is that source pixel (upsampledMatch), and the ANN
// search does not run.
struct SearchScope {
    int around = -1;
    int subtree_size = 0;
    int temporal = -1;
    int coarser = -1;
};

// The pixel of A_l under q = (x, y) when the coarser level matched q's parent (x/2, y/2) to
// `coarser_source` in A_l-1: that match's child in the same place of its 2x2 block, clamped to A_l.
int upsampledMatch(const SourceLevel& level, int coarser_source, int x, int y);
BestMatchResult bestMatch(const SourceLevel& level, ApproximateSearch& approximate, const float* feature,
                          const cv::Mat& source_map, int x, int y, float coherence_factor, const SearchScope& scope);

}  // namespace analogies
