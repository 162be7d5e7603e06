#include "engine/pyramid.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace analogies {

cv::Size levelSize(cv::Size finest, int levels, int level) {
    cv::Size size = finest;
    for (int l = levels; l > level; --l) size = {(size.width + 1) / 2, (size.height + 1) / 2};
    return size;
}

int defaultLevels(cv::Size finest) {
    int levels = 1;
    while (levels < kMaxLevels) {
        const cv::Size coarser = levelSize(finest, levels + 1, 1);
        if (std::min(coarser.width, coarser.height) < kDefaultCoarsestSide_px) break;
        ++levels;
    }
    return levels;
}

bool fitsLevels(cv::Size finest, int levels) {
    const cv::Size coarsest = levelSize(finest, levels, 1);
    return std::min(coarsest.width, coarsest.height) >= kMinCoarsestSide_px;
}

Pyramid gaussianPyramid(const cv::Mat& finest, int levels) {
    Pyramid pyramid;
    gaussianPyramid(finest, levels, pyramid);
    return pyramid;
}

void gaussianPyramid(const cv::Mat& finest, int levels, Pyramid& pyramid) {
    pyramid.resize(levels);
    pyramid[levels - 1] = finest;
    for (int i = levels - 1; i > 0; --i) cv::pyrDown(pyramid[i], pyramid[i - 1], cv::Size(), cv::BORDER_REPLICATE);
}

}  // namespace analogies
