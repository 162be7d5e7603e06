#include "ui/style_gallery.hpp"

#include <algorithm>
#include <filesystem>

#include "io/image_io.hpp"

namespace analogies::ui {
namespace fs = std::filesystem;

GalleryListing listGallery(const std::vector<std::string>& roots) {
    GalleryListing listing;
    for (const std::string& root : roots) {
        std::vector<std::string> dirs;
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(root, ec))
            if (isStyleFolder(entry.path().string())) dirs.push_back(entry.path().string());
        std::sort(dirs.begin(), dirs.end());
        for (const std::string& dir : dirs) {
            try {
                listing.styles.push_back(openStyleFolder(dir));
            } catch (const IoError& e) {
                listing.problems.push_back(e.what());
            }
        }
    }
    return listing;
}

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
    params.temporal = launch.temporal;
    applyStyleSettings(settings, params);
    return params;
}

}  // namespace analogies::ui
