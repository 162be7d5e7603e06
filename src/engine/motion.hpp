// Motion estimation of the seed paper (section 4.2; docs/ALGORITHM.md 2a, 2b): for each pixel p of the
// current frame, prev(p) is the pixel u of the previous frame inside the (6n+1) x (6n+1) window
// around p whose n x n neighbourhood has the smallest mean absolute difference from p's.
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

// Where each pixel looks for prev(p) (docs/ALGORITHM.md 2a searches the whole window at every level).
enum class MotionSearch {
    Full,          // every displacement of the (6n+1) x (6n+1) window
    CoarseToFine,  // the coarsest level searches the window, each finer one only near the coarser level's motion
};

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
//
// coarser: empty, to search the whole window; or the displacement field of the next coarser
// pyramid level (half the size, odd sides rounding up), to search, in each 32 x 32 tile of the
// frame, only the displacements that the coarser level chose over the tile and one coarse pixel
// around it (doubled, each +-1 in x and y) and those within 1 px of zero. The window, the ties
// and the penalty stay as above: where the window's best displacement for a pixel is among its
// tile's candidates, it is chosen.
MotionField estimateMotion(const cv::Mat& current, const cv::Mat& previous, int n, float smoothness,
                           const cv::Mat& coarser = cv::Mat());

// The finest level's motion as the temporal synthesizer finds it: both frames (luminance 0-255,
// 8-bit or float) in Gaussian pyramids of `levels` levels, each level rounded to 8 bits;
// `search` says whether each level starts from the coarser one's field.
MotionField estimatePyramidMotion(const cv::Mat& current, const cv::Mat& previous, int levels, int n, float smoothness,
                                  MotionSearch search);

// The one-to-one rule alone, on a displacement field (exposed for its unit test).
cv::Mat oneToOne(const cv::Mat& displacement);

}  // namespace analogies
