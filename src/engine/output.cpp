#include "engine/output.hpp"

#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"
#include "engine/workers.hpp"

namespace analogies {

cv::Mat composeOutput(const StyleModel& model, const cv::Mat& source_map, const cv::Mat& b_bgr,
                      const cv::Mat& b_filtered_y, ColorMode mode) {
    if (mode == ColorMode::Luminance) {
        cv::Mat yiq = bgrToYiq(b_bgr);
        cv::insertChannel(b_filtered_y, yiq, 0);
        return yiqToBgr(yiq);
    }
    const cv::Mat& colour = model.filteredColour();
    CV_Assert(colour.isContinuous());  // indexed by s, row-major
    const cv::Vec3b* colours = colour.ptr<cv::Vec3b>();
    cv::Mat out(source_map.size(), CV_8UC3);
    parallelForRanges(out.rows, [&](int begin, int end) {
        for (int y = begin; y < end; ++y) {
            const int* s = source_map.ptr<int>(y);
            cv::Vec3b* row = out.ptr<cv::Vec3b>(y);
            for (int x = 0; x < out.cols; ++x) row[x] = colours[s[x]];
        }
    });
    return out;
}

cv::Mat sourceMapToXY(const cv::Mat& source_map, int source_width) {
    cv::Mat xy(source_map.size(), CV_32SC2);
    parallelForRanges(xy.rows, [&](int begin, int end) {
        for (int y = begin; y < end; ++y) {
            const int* s = source_map.ptr<int>(y);
            cv::Vec2i* row = xy.ptr<cv::Vec2i>(y);
            for (int x = 0; x < xy.cols; ++x) row[x] = {s[x] % source_width, s[x] / source_width};
        }
    });
    return xy;
}

}  // namespace analogies
