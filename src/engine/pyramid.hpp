// Gaussian pyramids, stored coarsest first: pyramid[0] is level 1, pyramid.back() is level L.
#pragma once
#include <opencv2/core.hpp>
#include <vector>

namespace analogies {

using Pyramid = std::vector<cv::Mat>;

constexpr int kMaxLevels = 5;
constexpr int kDefaultCoarsestSide_px = 24;
constexpr int kMinCoarsestSide_px = 8;

// Each level is half the next finer one, odd sizes rounding up.
cv::Size levelSize(cv::Size finest, int levels, int level);
// As many levels as keep the coarsest short side >= 24 px, at most 5 (at least 1).
int defaultLevels(cv::Size finest);
// True where the coarsest of `levels` levels keeps a short side of at least kMinCoarsestSide_px.
bool fitsLevels(cv::Size finest, int levels);

Pyramid gaussianPyramid(const cv::Mat& finest, int levels);
// The same into `pyramid`, whose levels' buffers are reused where they have the size already.
void gaussianPyramid(const cv::Mat& finest, int levels, Pyramid& pyramid);

}  // namespace analogies
