#include "engine/painting_pair.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace analogies {

const std::vector<std::string>& smoothingNames() {
    static const std::vector<std::string> names = {"gaussian", "median", "bilateral", "meanshift"};
    return names;
}

Smoothing smoothingFromName(const std::string& name) {
    const std::vector<std::string>& names = smoothingNames();
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<Smoothing>(i);
    throw std::invalid_argument("unknown smoothing '" + name + "' (known: gaussian, median, bilateral, meanshift)");
}

cv::Mat smoothPainting(const cv::Mat& painting, Smoothing how, int radius_px) {
    CV_Assert(painting.type() == CV_8UC3 && radius_px >= 1);
    cv::Mat a;
    switch (how) {
        case Smoothing::Gaussian:
            cv::GaussianBlur(painting, a, cv::Size(), radius_px / 2.0);
            break;
        case Smoothing::Median:
            cv::medianBlur(painting, a, 2 * radius_px + 1);
            break;
        case Smoothing::Bilateral: {
            // Three passes of a small filter flatten texture the way one large pass cannot,
            // at a fraction of its cost.
            cv::Mat pass = painting;
            for (int i = 0; i < 3; ++i) {
                cv::bilateralFilter(pass, a, 2 * radius_px + 1, 40.0, radius_px);
                pass = a.clone();
            }
            break;
        }
        case Smoothing::MeanShift:
            cv::pyrMeanShiftFiltering(painting, a, radius_px, 30.0);
            break;
    }
    return a;
}

cv::Mat fitLongSide(const cv::Mat& image, int max_side_px) {
    const int side = std::max(image.cols, image.rows);
    if (side <= max_side_px) return image;
    const double scale = static_cast<double>(max_side_px) / side;
    cv::Mat out;
    if (cvRound(std::min(image.cols, image.rows) * scale) > 0)  // as resize rounds
        cv::resize(image, out, cv::Size(), scale, scale, cv::INTER_AREA);
    else  // a strip (20000x1) that would scale to nothing across: 1 px
        cv::resize(image, out,
                   cv::Size(std::max(1, cvRound(image.cols * scale)), std::max(1, cvRound(image.rows * scale))), 0, 0,
                   cv::INTER_AREA);
    return out;
}

cv::Mat stretchTones(const cv::Mat& painting) {
    CV_Assert(painting.type() == CV_8UC3);
    cv::Mat grey;
    cv::cvtColor(painting, grey, cv::COLOR_BGR2GRAY);
    int histogram[256] = {};
    for (auto it = grey.begin<uchar>(); it != grey.end<uchar>(); ++it) ++histogram[*it];
    const long tail = static_cast<long>(grey.total() / 100);
    int low = 0, high = 255;
    for (long seen = 0; low < 255 && (seen += histogram[low]) <= tail;) ++low;
    for (long seen = 0; high > 0 && (seen += histogram[high]) <= tail;) --high;
    if (high <= low) return painting.clone();
    cv::Mat stretched;
    painting.convertTo(stretched, CV_8UC3, 255.0 / (high - low), -255.0 * low / (high - low));
    return stretched;
}

}  // namespace analogies
