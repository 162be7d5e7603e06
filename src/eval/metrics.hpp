// Image quality measures on luminance (docs/QUALITY.md, "Fidelity").
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

// PSNR in dB between the luminances of two BGR 8-bit images of one size.
double psnrLuma(const cv::Mat& a, const cv::Mat& b);

// Zero-mean normalised cross-correlation of two one-channel float images of one size, in
// [-1, 1]; 0 where either is flat.
double zncc(const cv::Mat& x, const cv::Mat& y);
// Zero-mean normalised cross-correlation of the two luminances, in [-1, 1].
double znccLuma(const cv::Mat& a, const cv::Mat& b);

// Mean SSIM of the two luminances (Gaussian window 11, sigma 1.5).
double ssimLuma(const cv::Mat& a, const cv::Mat& b);

}  // namespace analogies

namespace analogies {

struct EndpointError {
    double mean = 0.0;  // over pixels with known ground truth (and not masked)
    long pixels = 0;
};

// Mean |estimate - truth| of two CV_32FC2 flows; truth components above 1e9 are unknown.
// mask (optional, CV_8U): only non-zero pixels count.
EndpointError endpointError(const cv::Mat& estimate, const cv::Mat& truth, const cv::Mat& mask = cv::Mat());

}  // namespace analogies
