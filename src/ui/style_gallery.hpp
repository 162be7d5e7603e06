// The styles the live window's gallery offers: the style folders under its roots, each read on
// its own so that one malformed folder is said and skipped instead of hiding the others.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "engine/temporal_synthesizer.hpp"
#include "io/style_folder.hpp"

namespace analogies::ui {

struct GalleryListing {
    std::vector<StyleFolder> styles;    // root by root, by name within each
    std::vector<std::string> problems;  // one line per folder left out (IoError's message)
};

// The style folders directly under each root; a root that does not exist adds nothing.
GalleryListing listGallery(const std::vector<std::string>& roots);

// thumb.png, or a thumbnail made from Ap.png where the folder has none. Throws IoError.
cv::Mat readThumbnail(const StyleFolder& style);

// What switching to a style runs with: its settings over the defaults, keeping the engine options
// that style.ini has no keys for (ANN search, motion smoothness, --independent) from `launch`.
TemporalParams styleParams(const StyleSettings& settings, const TemporalParams& launch);

}  // namespace analogies::ui
