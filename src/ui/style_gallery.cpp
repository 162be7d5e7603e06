#include "ui/style_gallery.hpp"

#include <filesystem>

#include "engine/settings.hpp"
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
    for (const Setting& setting : settingsTable())
        if (setting.role == SettingRole::Run) setting.set(params, setting.get(launch));
    params.temporal = launch.temporal;  // --independent: the baseline, a choice of the run
    applyStyleSettings(settings, params);
    return params;
}

}  // namespace analogies::ui
