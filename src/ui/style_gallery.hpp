// What the live window's gallery shows of a style, and what choosing one runs with.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/temporal_synthesizer.hpp"
#include "style/style_folder.hpp"

namespace analogies::ui {

// thumb.png, or a thumbnail made from Ap.png where the folder has none. Throws IoError.
cv::Mat readThumbnail(const StyleFolder& style);

// What switching to a style runs with: its settings over the defaults, keeping `launch`'s value
// of each setting of the run's (SettingRole::Run) that the style does not set, and --independent.
TemporalParams styleParams(const StyleSettings& settings, const TemporalParams& launch);

}  // namespace analogies::ui
