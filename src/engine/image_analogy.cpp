#include "engine/image_analogy.hpp"

#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"
#include "engine/temporal_synthesizer.hpp"

namespace analogies {

cv::Mat sourceMapToXY(const cv::Mat& source_map, int source_width) {
    cv::Mat xy(source_map.size(), CV_32SC2);
    for (int y = 0; y < xy.rows; ++y)
        for (int x = 0; x < xy.cols; ++x) {
            const int s = source_map.at<int>(y, x);
            xy.at<cv::Vec2i>(y, x) = {s % source_width, s / source_width};
        }
    return xy;
}

cv::Mat composeOutput(const StyleModel& model, const cv::Mat& source_map, const cv::Mat& b_bgr,
                      const cv::Mat& b_filtered_y, ColorMode mode) {
    if (mode == ColorMode::Luminance) {
        cv::Mat yiq = bgrToYiq(b_bgr);
        cv::insertChannel(b_filtered_y, yiq, 0);
        return yiqToBgr(yiq);
    }
    const cv::Mat& colour = model.filteredColour();
    cv::Mat out(source_map.size(), CV_8UC3);
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x) {
            const int s = source_map.at<int>(y, x);
            out.at<cv::Vec3b>(y, x) = colour.at<cv::Vec3b>(s / colour.cols, s % colour.cols);
        }
    return out;
}

double AnalogyStats::coherentShare() const {
    long pixels = 0, coherent = 0;
    for (const LevelStats& l : levels) {
        pixels += l.pixels;
        coherent += l.coherent_pixels;
    }
    return pixels > 0 ? static_cast<double>(coherent) / pixels : 0.0;
}

cv::Mat targetLuminance(const cv::Mat& b_bgr) {
    cv::Mat y;
    cv::extractChannel(bgrToYiq(b_bgr), y, 0);
    return y;
}

// A still is synthesised as a clip's first frame, which prepares the example pair for it and
// synthesises the coarse levels while the finest level's index is still being built.
AnalogyResult synthesizeImage(const cv::Mat& a, const cv::Mat& a_prime, const cv::Mat& b,
                              const AnalogyParams& params, StyleModelStore* store) {
    TemporalParams still;
    still.analogy = params;
    TemporalSynthesizer synthesizer(a, a_prime, still, store);
    FrameResult frame = synthesizer.process(b);
    const FrameStats& s = frame.stats;
    return {frame.output, frame.source_map, {s.build_ms, s.model_loaded, s.synthesis_ms, s.total_ms, s.levels}};
}

}  // namespace analogies
