// Motion estimation of the seed paper (section 4.2; docs/ALGORITHM.md 2a, 2b): for each pixel p of the
// current frame, prev(p) is the pixel u of the previous frame inside the (6n+1) x (6n+1) window
// around p whose n x n neighbourhood has the smallest mean absolute difference from p's.
#pragma once
#include <deque>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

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

// The motion of a frame's pyramid from the previous frame's, level by level, coarsest first, as
// the temporal synthesizer runs it; `eval epe`, the tests and the benchmarks run this same object.
// It keeps its buffers from frame to frame.
class MotionEstimator {
public:
    MotionEstimator(int n, float smoothness, MotionSearch search);
    ~MotionEstimator();
    MotionEstimator(MotionEstimator&&) noexcept;
    MotionEstimator& operator=(MotionEstimator&&) noexcept;

    // Level `level` (0: the coarsest) of the current frame against the same level of the previous
    // one, 8-bit luminance of one size, as estimateMotion finds it. A coarse-to-fine search starts
    // from the field this object found last for level - 1, so each frame's levels go coarsest first.
    const MotionField& estimate(int level, const cv::Mat& current, const cv::Mat& previous);

    // The finest level's motion of two frames (luminance 0-255, 8-bit or float): both in Gaussian
    // pyramids of `levels` levels, each level rounded to 8 bits, as the synthesizer's are.
    const MotionField& estimatePyramid(const cv::Mat& current, const cv::Mat& previous, int levels);

private:
    struct Buffers;
    int n_;
    float smoothness_;
    MotionSearch search_;
    // The last field of each level; a deque, as a level's field is held by reference (the
    // synthesizer's PreviousLevel) while a finer one is added.
    std::deque<MotionField> fields_;
    std::unique_ptr<Buffers> buffers_;
};

// The one-to-one rule alone, on a displacement field (exposed for its unit test).
cv::Mat oneToOne(const cv::Mat& displacement);

}  // namespace analogies
