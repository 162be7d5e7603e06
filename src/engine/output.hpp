// What the still and the video synthesis share at their end: B' and its source map out.
#pragma once
#include <opencv2/core.hpp>

#include "engine/params.hpp"
#include "engine/style_model.hpp"

namespace analogies {

// B' at the finest level from its source map: A''s colours (style) or Y from A' with B's I, Q.
// b_filtered_y: B''s luminance in B's grey levels (read in luminance mode only).
cv::Mat composeOutput(const StyleModel& model, const cv::Mat& source_map, const cv::Mat& b_bgr,
                      const cv::Mat& b_filtered_y, ColorMode mode);
// s as (x, y) pairs (CV_32SC2) instead of row-major indices into a level `source_width` wide.
cv::Mat sourceMapToXY(const cv::Mat& source_map, int source_width);

}  // namespace analogies
