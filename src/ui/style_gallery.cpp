#include "ui/style_gallery.hpp"

#include <filesystem>

#include "io/image_io.hpp"

namespace analogies::ui {
namespace fs = std::filesystem;

cv::Mat readThumbnail(const StyleFolder& style) {
    std::error_code ec;
    if (fs::is_regular_file(style.thumbnailPath(), ec)) return readImage(style.thumbnailPath());
    return styleThumbnail(readImage(style.aPrimePath()));
}

TemporalParams styleParams(const StyleSettings& settings, const TemporalParams& launch) {
    TemporalParams params;
    params.analogy.pca_dims = launch.analogy.pca_dims;
    params.analogy.ann_eps = launch.analogy.ann_eps;
    params.analogy.ann_leaves = launch.analogy.ann_leaves;
    params.motion_smoothness = launch.motion_smoothness;
    params.motion_search = launch.motion_search;
    params.temporal = launch.temporal;
    applyStyleSettings(settings, params);
    return params;
}

}  // namespace analogies::ui
