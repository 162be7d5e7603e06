// A style's settings file, style.ini: `key = value` lines, `#` comments, every key optional.
// The values are the synthesis parameters that make the style look its best; where a key is
// absent the engine's default holds, and a command-line option overrides either.
#pragma once
#include <optional>
#include <string>

#include "engine/temporal_synthesizer.hpp"

namespace analogies {

struct StyleSettings {
    std::string description;           // one line, for `analogies styles` and the gallery
    std::optional<float> kappa;
    std::optional<ColorMode> color;
    std::optional<bool> remap;
    std::optional<bool> structure;     // carry B's fine structure into B' (off: the paper's method)
    std::optional<int> levels;         // 0: automatic
    std::optional<float> example_scale;  // working size: A's long side at most this times B's
    std::optional<int> pca, ann_leaves;  // the ANN search's dimensions and leaf limit
    std::optional<float> eps1, eps2, tau;
    std::optional<int> coh_slack;
    std::optional<int> motion_n;
    // Texture by numbers: A is a label map of this many classes (label_map.hpp), and so must
    // every B be (analogies labels makes them).
    std::optional<int> labels;
};

// Throws IoError "PATH:LINE: problem" for an unknown key, a bad value or a line without '='.
StyleSettings parseStyleSettings(const std::string& text, const std::string& path);
StyleSettings readStyleSettings(const std::string& path);
std::string formatStyleSettings(const StyleSettings& settings);

// The settings' values over `params` (keys that are absent leave them as they are).
void applyStyleSettings(const StyleSettings& settings, TemporalParams& params);
// Every key, from `params`: what "save these settings" writes.
StyleSettings settingsFrom(const TemporalParams& params, const std::string& description);

}  // namespace analogies
