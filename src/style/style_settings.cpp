#include "style/style_settings.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include "engine/settings.hpp"
#include "io/image_io.hpp"

namespace analogies {
namespace {

constexpr std::uintmax_t kMaxSettingsBytes = 1 << 20;

std::string trim(const std::string& s) {
    const size_t begin = s.find_first_not_of(" \t\r");
    if (begin == std::string::npos) return "";
    return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

void setKey(StyleSettings& s, const std::string& key, const std::string& value) {
    if (key == "description") {
        s.description = value;
        return;
    }
    const Setting* entry = findSetting(key);
    if (!entry) {
        std::string known = "description";
        for (const Setting& e : settingsTable()) known += ", " + std::string(e.key);
        throw std::invalid_argument("unknown key '" + key + "' (known: " + known + ")");
    }
    s.values[key] = entry->parse(value, key);
}

}  // namespace

StyleSettings parseStyleSettings(const std::string& text, const std::string& path) {
    StyleSettings settings;
    const std::string bom = "\xEF\xBB\xBF";  // as some editors begin a UTF-8 file
    std::istringstream lines(text.rfind(bom, 0) == 0 ? text.substr(bom.size()) : text);
    std::map<std::string, int> line_of_key;
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        const std::string content = trim(line.substr(0, line.find('#')));
        if (content.empty()) continue;
        const size_t eq = content.find('=');
        const std::string where = path + ":" + std::to_string(number) + ": ";
        if (eq == std::string::npos) throw IoError(where + "expected 'key = value', got '" + content + "'");
        const std::string key = trim(content.substr(0, eq));
        if (line_of_key.count(key))
            throw IoError(where + key + " is set twice (first on line " + std::to_string(line_of_key[key]) + ")");
        line_of_key[key] = number;
        try {
            setKey(settings, key, trim(content.substr(eq + 1)));
        } catch (const std::invalid_argument& e) {
            throw IoError(where + e.what());
        }
    }
    TemporalParams over_defaults;
    applyStyleSettings(settings, over_defaults);
    if (const std::string broken = brokenRule(over_defaults); !broken.empty()) throw IoError(path + ": " + broken);
    return settings;
}

StyleSettings readStyleSettings(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw IoError(path + ": not a regular file");
    if (std::filesystem::file_size(path, ec) > kMaxSettingsBytes)
        throw IoError(path + ": larger than " + std::to_string(kMaxSettingsBytes >> 10) + " KiB: not a settings file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot be read");
    std::ostringstream content;
    content << in.rdbuf();
    const std::string text = content.str();
    if (text.find('\0') != std::string::npos) throw IoError(path + ": not a text file");
    return parseStyleSettings(text, path);
}

std::optional<double> StyleSettings::value(std::string_view key) const {
    const auto found = values.find(key);
    if (found == values.end()) return std::nullopt;
    return found->second;
}

void StyleSettings::set(std::string_view key, double value) { values[std::string(setting(key).key)] = value; }

std::string formatStyleSettings(const StyleSettings& s) {
    std::string out = "# analogies style settings: every key optional; the command line overrides them\n";
    if (!s.description.empty()) out += "description = " + s.description + "\n";
    for (const Setting& entry : settingsTable())
        if (const auto v = s.value(entry.key)) out += std::string(entry.key) + " = " + entry.format(*v) + "\n";
    return out;
}

void applyStyleSettings(const StyleSettings& s, TemporalParams& params) {
    for (const auto& [key, value] : s.values) setting(key).set(params, value);
}

StyleSettings settingsFrom(const TemporalParams& params, const StyleSettings& settings) {
    StyleSettings s = settings;
    for (const Setting& entry : settingsTable())
        if (entry.scope != SettingScope::StyleFile) s.set(entry.key, entry.get(params));
    return s;
}

void addPaintingDefaults(StyleSettings& settings) {
    if (!settings.value("structure")) settings.set("structure", static_cast<int>(StructureMode::On));
    if (!settings.value("finest_candidate"))
        settings.set("finest_candidate", static_cast<double>(FinestCandidate::Coarser));
}

}  // namespace analogies
