// Motion estimation of the seed paper (section 4.2; ALGORITHM.md 2a, 2b): for each pixel p of the
// current frame, prev(p) is the pixel u of the previous frame inside the (6n+1) x (6n+1) window
// around p whose n x n neighbourhood has the smallest mean absolute difference from p's.
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

struct MotionField {
    cv::Mat prev;  // CV_32S: row-major index of prev(p) in the previous frame, -1 for none
    // CV_16SC2: u - p of the best match before the one-to-one rule (every pixel has one)
    cv::Mat displacement;
};

// current, previous: 8-bit luminance of one size. n: odd neighbourhood size (window radius 3n).
// Ties go to the smaller displacement |u - p|, then to the first u in scan order. Then the
// one-to-one rule: of several p that chose one u, only the one with the smallest displacement
// (ties: first in scan order) keeps it; the others get no correspondence.
//
// smoothness: each candidate's MAD is raised by this many grey levels per pixel of city-block
// displacement |dx| + |dy|, so a far match must be clearly better to win over a near one; 0 is
// the paper's plain MAD. Measured on Middlebury (n = 5): 0.16 takes the endpoint error from
// 0.60 / 1.08 / 0.64 to 0.35 / 0.40 / 0.49 of zero flow (RubberWhale / Dimetrodon / Yosemite).
MotionField estimateMotion(const cv::Mat& current, const cv::Mat& previous, int n, float smoothness);

// The one-to-one rule alone, on a displacement field (exposed for its unit test).
cv::Mat oneToOne(const cv::Mat& displacement);

}  // namespace analogies
