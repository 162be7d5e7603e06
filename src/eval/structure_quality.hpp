// Does B' keep B's fine structure: the eyes and mouth of a face, a lamp post, text? Two
// measures of the structure issue, shared by `analogies eval style`, `bench quality` and the
// quality tests:
// - fineStructure: how much of B's fine detail, the band of luminance that the blurred content
//   measure (sigma 3 px) leaves out, is still in B';
// - faces: the share of the faces that OpenCV's frontal-face Haar cascade finds in B which it
//   still finds in B' at the same place, and the ZNCC of fine-scale (sigma 1 px) luminance
//   inside those faces. The product itself has no face detector: this only checks its result.
#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace analogies {

struct StructureBars {
    static constexpr double kFacesKeptMin = 0.85;   // share of B's faces found again in B'
    static constexpr double kFaceOverlapMin = 0.3;  // intersection over union of the two boxes
    static constexpr double kFineSigma_px = 1.0;    // fine scale: faces' ZNCC, and the band's finer edge
    static constexpr double kCoarseSigma_px = 3.0;  // the content measure's scale (StyleBars): the band's coarser edge
    // The cascade's minNeighbors: a face of B must be a sure one (OpenCV's default of 3 also
    // fires on a glass or a dog's nose in real photos); B' is asked at OpenCV's default whether
    // the cascade still sees a face there.
    static constexpr int kSureFaceNeighbours = 6;
    static constexpr int kFaceNeighbours = 3;
};

// Agreement of the two luminances' band between kFineSigma_px and kCoarseSigma_px (a difference
// of Gaussians): 2 cov / (var + var'), in [-1, 1]. Unlike a ZNCC it falls where B' keeps B's
// detail faintly (blurred) or drowns it in its own; NaN where B has no detail (none to keep).
double fineStructure(const cv::Mat& b, const cv::Mat& b_prime);

// OpenCV's Haar cascade for frontal faces; the same one reads B and B'.
class FaceDetector {
public:
    // The cascade file (Debian's opencv-data: haarcascade_frontalface_default.xml). Throws
    // std::runtime_error naming the file where it cannot be read as a cascade.
    explicit FaceDetector(const std::string& cascade_path);
    ~FaceDetector();
    FaceDetector(FaceDetector&&) noexcept;
    // min_neighbours: the cascade's minNeighbors, how many overlapping hits make a face. Not
    // const: the cascade works in buffers of its own (one detector per thread).
    std::vector<cv::Rect> detect(const cv::Mat& bgr, int min_neighbours);

private:
    struct Cascade;
    std::unique_ptr<Cascade> cascade_;
};

// Where Debian's opencv-data puts the cascade.
constexpr const char* kDefaultFaceCascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

struct FaceFigures {
    int found = 0;               // faces found in B
    int kept = 0;                // of those, found again in B' (boxes overlapping by kFaceOverlapMin)
    double fine_zncc_sum = 0.0;  // ZNCC of sigma-1 luminance inside each face found in B, summed

    FaceFigures& operator+=(const FaceFigures& other);
    // Both are empty where B has no face: nothing to measure, which is not a score of 0.
    std::optional<double> keptShare() const;
    std::optional<double> fineZncc() const;
};

FaceFigures measureFaces(FaceDetector& detector, const cv::Mat& b, const cv::Mat& b_prime);

}  // namespace analogies
