#include "engine/best_match.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace analogies {

ApproximateSearch::ApproximateSearch(const SourceLevel& level)
    : level_(level), projected_(level.pca.outputDims()) {}

Match ApproximateSearch::operator()(const float* feature, float bound, int around, int subtree_size) {
    level_.pca.project(feature, projected_.data());
    const int source = around < 0 ? level_.index->nearest(projected_.data(), bound)
                                  : level_.index->nearestInSubtree(projected_.data(), around, subtree_size, bound);
    if (source < 0) return {};
    return {source, level_.distanceTo(feature, source)};
}

Match coherenceMatch(const SourceLevel& level, const float* feature, const cv::Mat& source_map, int x, int y,
                     int temporal) {
    Match best{-1, std::numeric_limits<float>::max()};
    // Where the neighbourhood is coherent its pixels propose one candidate many times: each is
    // measured once (a repeat could not win, as only a strictly nearer candidate replaces the best).
    std::array<int, kCausalOffsets.size() + 1> measured;
    int count = 0;
    if (temporal >= 0) {
        best = {temporal, level.distanceTo(feature, temporal)};
        measured[count++] = temporal;
    }
    for (const Offset& o : kCausalOffsets) {
        const int rx = x + o.dx, ry = y + o.dy;
        if (rx < 0 || ry < 0 || rx >= source_map.cols) continue;
        const int s = source_map.at<int>(ry, rx);
        if (s < 0) continue;
        const int cx = s % level.width() - o.dx, cy = s / level.width() - o.dy;
        if (cx < 0 || cy < 0 || cx >= level.width() || cy >= level.height()) continue;
        const int candidate = cy * level.width() + cx;
        if (std::find(measured.begin(), measured.begin() + count, candidate) != measured.begin() + count) continue;
        measured[count++] = candidate;
        const float d = level.distanceTo(feature, candidate);
        if (d < best.distance) best = {candidate, d};
    }
    return best;
}

int upsampledMatch(const SourceLevel& level, int coarser_source, int x, int y) {
    const int coarser_width = level.planes.coarse_unfiltered.cols;
    const int cx = std::min(level.width() - 1, 2 * (coarser_source % coarser_width) + x % 2);
    const int cy = std::min(level.height() - 1, 2 * (coarser_source / coarser_width) + y % 2);
    return cy * level.width() + cx;
}

}  // namespace analogies

namespace analogies {

BestMatchResult bestMatch(const SourceLevel& level, ApproximateSearch& approximate, const float* feature,
                          const cv::Mat& source_map, int x, int y, float coherence_factor, const SearchScope& scope) {
    const Match coh = coherenceMatch(level, feature, source_map, x, y, scope.temporal);
    const float bound = coh.source >= 0 ? coh.distance / coherence_factor : std::numeric_limits<float>::max();
    const Match app = scope.coarser >= 0 ? Match{scope.coarser, level.distanceTo(feature, scope.coarser)}
                                         : approximate(feature, bound, scope.around, scope.subtree_size);
    const bool coherent = preferCoherent(coh, app, coherence_factor);
    return {coherent ? coh : app, coherent};
}

}  // namespace analogies
