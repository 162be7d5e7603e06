#include "eval/structure_quality.hpp"

#include <limits>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <stdexcept>

#include "engine/color.hpp"
#include "eval/metrics.hpp"

namespace analogies {
namespace {

cv::Mat blurred(const cv::Mat& y, double sigma_px) {
    cv::Mat out;
    cv::GaussianBlur(y, out, cv::Size(), sigma_px);
    return out;
}

double overlap(const cv::Rect& a, const cv::Rect& b) {
    const double inter = (a & b).area();
    return inter / (a.area() + b.area() - inter);
}

}  // namespace

double fineStructure(const cv::Mat& b, const cv::Mat& b_prime) {
    auto band = [](const cv::Mat& bgr) {
        const cv::Mat y = luminance(bgr);
        cv::Mat d = blurred(y, StructureBars::kFineSigma_px) - blurred(y, StructureBars::kCoarseSigma_px);
        return cv::Mat(d - cv::mean(d)[0]);
    };
    const cv::Mat x = band(b), y = band(b_prime);
    const double energy_b = x.dot(x);
    constexpr double kFlatEnergy = 1e-6;  // a pixel's, below which B's band is float rounding, not detail
    return energy_b > kFlatEnergy * static_cast<double>(x.total()) ? 2.0 * x.dot(y) / (energy_b + y.dot(y)) : std::numeric_limits<double>::quiet_NaN();
}

struct FaceDetector::Cascade {
    cv::CascadeClassifier classifier;
};

FaceDetector::FaceDetector(const std::string& cascade_path) : cascade_(std::make_unique<Cascade>()) {
    bool loaded = false;
    try {
        loaded = cascade_->classifier.load(cascade_path) && !cascade_->classifier.empty();
    } catch (const cv::Exception&) {  // OpenCV throws for a file it cannot parse, returns false for one it cannot open
    }
    if (!loaded)
        throw std::runtime_error(cascade_path + ": not a face cascade that OpenCV can read (Debian: apt-get install opencv-data)");
}

FaceDetector::~FaceDetector() = default;
FaceDetector::FaceDetector(FaceDetector&&) noexcept = default;

std::vector<cv::Rect> FaceDetector::detect(const cv::Mat& bgr, int min_neighbours) {
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    std::vector<cv::Rect> faces;
    // 24 px: the cascade's own window.
    cascade_->classifier.detectMultiScale(grey, faces, 1.1, min_neighbours, 0, cv::Size(24, 24));
    return faces;
}

FaceFigures& FaceFigures::operator+=(const FaceFigures& other) {
    found += other.found;
    kept += other.kept;
    fine_zncc_sum += other.fine_zncc_sum;
    return *this;
}

std::optional<double> FaceFigures::keptShare() const {
    if (found == 0) return std::nullopt;
    return static_cast<double>(kept) / found;
}

std::optional<double> FaceFigures::fineZncc() const {
    if (found == 0) return std::nullopt;
    return fine_zncc_sum / found;
}

FaceFigures measureFaces(FaceDetector& detector, const cv::Mat& b, const cv::Mat& b_prime) {
    CV_Assert(b.size() == b_prime.size());
    const std::vector<cv::Rect> in_b = detector.detect(b, StructureBars::kSureFaceNeighbours);
    if (in_b.empty()) return {};
    const std::vector<cv::Rect> in_b_prime = detector.detect(b_prime, StructureBars::kFaceNeighbours);
    const cv::Mat y_b = blurred(luminance(b), StructureBars::kFineSigma_px);
    const cv::Mat y_bp = blurred(luminance(b_prime), StructureBars::kFineSigma_px);
    FaceFigures f;
    for (const cv::Rect& face : in_b) {
        ++f.found;
        for (const cv::Rect& again : in_b_prime)
            if (overlap(face, again) >= StructureBars::kFaceOverlapMin) {
                ++f.kept;
                break;
            }
        f.fine_zncc_sum += zncc(y_b(face), y_bp(face));
    }
    return f;
}

}  // namespace analogies
