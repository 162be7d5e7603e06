// A style's settings file, style.ini: `key = value` lines, `#` comments, every key optional.
// The values are the synthesis parameters that make the style look its best; where a key is
// absent the engine's default holds, and a command-line option overrides either.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "engine/temporal_synthesizer.hpp"

namespace analogies {

struct StyleSettings {
    std::string description;  // one line, for `analogies styles` and the gallery
    // The keys of settingsTable() (engine/settings.hpp) that the file sets, with their values (a
    // choice's value is its word's index).
    std::map<std::string, double, std::less<>> values;

    std::optional<double> value(std::string_view key) const;
    void set(std::string_view key, double value);  // a key of the table (std::logic_error otherwise)
};

// Throws IoError "PATH:LINE: problem" for an unknown key, a bad value or a line without '=', and
// "PATH: problem" where the values over the defaults break a rule between settings.
StyleSettings parseStyleSettings(const std::string& text, const std::string& path);
StyleSettings readStyleSettings(const std::string& path);
std::string formatStyleSettings(const StyleSettings& settings);

// What a style made from a painting sets where its maker did not: the scene's fine structure
// carried (faces, thin lines) and the finest level's coarser candidate, as the bundled styles do.
void addPaintingDefaults(StyleSettings& settings);

// The settings' values over `params` (keys that are absent leave them as they are).
void applyStyleSettings(const StyleSettings& settings, TemporalParams& params);
// What "save these settings" writes: every key a run can choose, from `params`, and the
// description and what A is (SettingScope::StyleFile) from the style's own `settings`.
StyleSettings settingsFrom(const TemporalParams& params, const StyleSettings& settings);

}  // namespace analogies
