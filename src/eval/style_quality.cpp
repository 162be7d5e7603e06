#include "eval/style_quality.hpp"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "engine/color.hpp"
#include "engine/style_model.hpp"
#include "eval/clip_quality.hpp"
#include "eval/metrics.hpp"

namespace analogies {
namespace {

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();
// Below this standard deviation (0-255) a blurred luminance is flat: float rounding, not content.
constexpr double kFlatSd = 1e-3;

bool isFlat(const cv::Mat& y) {
    cv::Scalar mean, sd;
    cv::meanStdDev(y, mean, sd);
    return sd[0] <= kFlatSd;
}

// A mean over the frames where a figure is defined (not NaN); NaN where it is in none.
struct DefinedMean {
    double sum = 0.0;
    int n = 0;
    void add(double value) {
        if (std::isnan(value)) return;
        sum += value;
        ++n;
    }
    double value() const { return n ? sum / n : kUndefined; }
};

cv::Mat blurredLuma(const cv::Mat& bgr) {
    cv::Mat y;
    cv::GaussianBlur(luminance(bgr), y, cv::Size(), StyleBars::kBlurSigma_px);
    return y;
}

}  // namespace

double blurredContent(const cv::Mat& b, const cv::Mat& b_prime) {
    const cv::Mat y_b = blurredLuma(b);
    return isFlat(y_b) ? kUndefined : zncc(y_b, blurredLuma(b_prime));
}

double blurredContrast(const cv::Mat& b, const cv::Mat& b_prime) {
    cv::Scalar mean, sd_b, sd_bp;
    cv::meanStdDev(blurredLuma(b), mean, sd_b);
    cv::meanStdDev(blurredLuma(b_prime), mean, sd_bp);
    return sd_b[0] > kFlatSd ? sd_bp[0] / sd_b[0] : kUndefined;
}

TextureHistogram textureHistogram(const cv::Mat& bgr) {
    const cv::Mat y = luminance(bgr);
    cv::Mat smooth, residual;
    cv::GaussianBlur(y, smooth, cv::Size(), 1.5);
    cv::absdiff(y, smooth, residual);
    TextureHistogram h{};
    for (int r = 0; r < residual.rows; ++r) {
        const float* row = residual.ptr<float>(r);
        for (int c = 0; c < residual.cols; ++c) h[std::min(39, static_cast<int>(row[c]))] += 1.0;
    }
    for (double& bin : h) bin /= static_cast<double>(residual.total());
    return h;
}

double chiSquare(const TextureHistogram& p, const TextureHistogram& q) {
    double d = 0.0;
    for (size_t i = 0; i < p.size(); ++i)
        if (p[i] + q[i] > 0) d += (p[i] - q[i]) * (p[i] - q[i]) / (p[i] + q[i]);
    return d;
}

double ownLabelShare(const cv::Mat& b_labels, const cv::Mat& a_labels, const cv::Mat& source_map,
                     const LabelClasses& classes) {
    CV_Assert(b_labels.size() == source_map.size() && source_map.type() == CV_32SC2);
    cv::Mat b_grey, a_grey, low, high;
    cv::cvtColor(b_labels, b_grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(a_labels, a_grey, cv::COLOR_BGR2GRAY);
    const cv::Mat box = cv::Mat::ones(5, 5, CV_8U);
    cv::erode(b_grey, low, box);
    cv::dilate(b_grey, high, box);
    long unambiguous = 0, own = 0;
    for (int y = 0; y < b_grey.rows; ++y)
        for (int x = 0; x < b_grey.cols; ++x) {
            if (low.at<uchar>(y, x) != high.at<uchar>(y, x)) continue;
            const cv::Vec2i s = source_map.at<cv::Vec2i>(y, x);
            ++unambiguous;
            own += classes.classOfGrey(a_grey.at<uchar>(s[1], s[0])) == classes.classOfGrey(b_grey.at<uchar>(y, x));
        }
    return unambiguous ? static_cast<double>(own) / unambiguous : kUndefined;
}

StyleQuality evaluateStyle(const std::vector<cv::Mat>& frames, const cv::Mat& a, const cv::Mat& a_prime,
                           const TemporalParams& params, const std::optional<LabelClasses>& labels,
                           bool temporal_figures, FaceDetector* faces) {
    CV_Assert(!frames.empty());
    const TextureHistogram style_texture = textureHistogram(a_prime);
    cv::Mat a_labels;
    if (labels) {
        // A at the working size the source map points into; nearest, so labels stay labels.
        cv::resize(a, a_labels, workingSizeFor(a.size(), frames.front().size(), params.analogy.example_scale), 0, 0,
                   cv::INTER_NEAREST);
    }
    StyleQuality q;
    DefinedMean content, contrast, structure, own_labels;
    const FrameObserver observe = [&](size_t t, const FrameResult& r) {
        content.add(blurredContent(frames[t], r.output));
        contrast.add(blurredContrast(frames[t], r.output));
        q.texture_output += chiSquare(textureHistogram(r.output), style_texture);
        q.texture_input += chiSquare(textureHistogram(frames[t]), style_texture);
        structure.add(fineStructure(frames[t], r.output));
        if (faces) q.faces += measureFaces(*faces, frames[t], r.output);
        if (labels) own_labels.add(ownLabelShare(frames[t], a_labels, r.source_map, *labels));
    };
    ClipQuality clip;
    if (temporal_figures) {
        clip = evaluateClip(frames, a, a_prime, params, {}, observe);
    } else {
        TemporalSynthesizer synthesizer(a, a_prime, params);
        for (size_t t = 0; t < frames.size(); ++t) observe(t, synthesizer.process(frames[t]));
    }
    const double n = static_cast<double>(frames.size());
    q.frames = static_cast<int>(frames.size());
    q.content = content.value();
    q.contrast = contrast.value();
    q.texture_output /= n;
    q.texture_input /= n;
    q.structure = structure.value();
    if (labels) q.own_labels = own_labels.value();
    q.flicker_ratio = clip.flickerRatio();
    q.warp_ratio = clip.warpRatio();
    q.median_frame_ms = clip.temporal.median_frame_ms;
    q.copy_share = clip.temporal.copy_share;
    return q;
}

std::vector<StyleBar> styleBars(const StyleQuality& q, bool temporal_figures) {
    const std::string flat = "B is flat: it has no scene to keep";
    std::vector<StyleBar> bars;
    if (q.own_labels) {
        bars.push_back(
            {"own_labels", *q.own_labels, true, StyleBars::kLabelsMin, "no pixel's 5x5 neighbourhood has one label"});
    } else {
        bars.push_back({"content", q.content, true, StyleBars::kContentMin, flat});
        bars.push_back({"contrast", q.contrast, true, StyleBars::kContrastMin, flat});
        bars.push_back({"texture_ratio", q.textureRatio(), false, StyleBars::kTextureMax,
                        "B's texture is A''s already: chi2(B, A') is 0"});
    }
    if (temporal_figures) {
        bars.push_back(
            {"flicker_ratio", q.flicker_ratio, false, StyleBars::kFlickerMax,
             "--independent does not flicker on static pixels (or none is static): nothing to compare with"});
        if (!q.own_labels)
            bars.push_back(
                {"warp_ratio", q.warp_ratio, false, StyleBars::kWarpMax,
                 "--independent has no warping error (or the flow is valid nowhere): nothing to compare with"});
    }
    if (const std::optional<double> kept = q.faces.keptShare())
        bars.push_back({"faces_kept", *kept, true, StructureBars::kFacesKeptMin, ""});
    return bars;
}

}  // namespace analogies
