#include "io/style_settings.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <fstream>
#include <sstream>

#include "io/image_io.hpp"

namespace analogies {
namespace {

constexpr std::uintmax_t kMaxSettingsBytes = 1 << 20;

std::string trim(const std::string& s) {
    const size_t begin = s.find_first_not_of(" \t\r");
    if (begin == std::string::npos) return "";
    return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

// A number within [min, max]; anything else throws a message for the caller to place.
double number(const std::string& key, const std::string& value, double min, double max) {
    size_t used = 0;
    double v = 0.0;
    try {
        v = std::stod(value, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != value.size() || !std::isfinite(v))
        throw std::invalid_argument(key + " must be a number, got '" + value + "'");
    if (v < min || v > max) {
        std::ostringstream range;
        range << key << " must be in [" << min << ", " << max << "], got " << value;
        throw std::invalid_argument(range.str());
    }
    return v;
}

int integer(const std::string& key, const std::string& value, int min, int max) {
    const double v = number(key, value, min, max);
    if (v != std::floor(v)) throw std::invalid_argument(key + " must be a whole number, got '" + value + "'");
    return static_cast<int>(v);
}

bool onOff(const std::string& key, const std::string& value) {
    if (value == "on") return true;
    if (value == "off") return false;
    throw std::invalid_argument(key + " must be on or off, got '" + value + "'");
}

void setKey(StyleSettings& s, const std::string& key, const std::string& value) {
    if (key == "description") s.description = value;
    else if (key == "kappa") s.kappa = static_cast<float>(number(key, value, 0.0, 100.0));
    else if (key == "color") {
        if (value != "style" && value != "luminance")
            throw std::invalid_argument("color must be style or luminance, got '" + value + "'");
        s.color = value == "style" ? ColorMode::Style : ColorMode::Luminance;
    } else if (key == "remap") s.remap = onOff(key, value);
    else if (key == "structure") s.structure = onOff(key, value);
    else if (key == "levels") s.levels = integer(key, value, 0, 5);
    else if (key == "example_scale") s.example_scale = static_cast<float>(number(key, value, 0.25, 4.0));
    else if (key == "pca") s.pca = integer(key, value, 4, 55);
    else if (key == "ann_leaves") s.ann_leaves = integer(key, value, 0, 1000000);
    else if (key == "eps1") s.eps1 = static_cast<float>(number(key, value, 0.0, 1.01));
    else if (key == "eps2") s.eps2 = static_cast<float>(number(key, value, 0.0, 1.01));
    else if (key == "tau") s.tau = static_cast<float>(number(key, value, 0.0, 255.0));
    else if (key == "coh_slack") s.coh_slack = integer(key, value, 0, 2);
    else if (key == "motion_n") {
        s.motion_n = integer(key, value, 1, 9);
        if (*s.motion_n % 2 == 0) throw std::invalid_argument("motion_n must be odd, got " + value);
    } else if (key == "labels") s.labels = integer(key, value, 2, 16);
    else
        throw std::invalid_argument("unknown key '" + key +
                                    "' (known: description, kappa, color, remap, structure, levels, example_scale, pca, ann_leaves, eps1, eps2, "
                                    "tau, coh_slack, motion_n, labels)");
}

std::string text(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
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
    if (settings.eps1 && settings.eps2 && *settings.eps1 > *settings.eps2)
        throw IoError(path + ": eps1 must not exceed eps2");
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

std::string formatStyleSettings(const StyleSettings& s) {
    std::string out = "# analogies style settings: every key optional; the command line overrides them\n";
    if (!s.description.empty()) out += "description = " + s.description + "\n";
    if (s.kappa) out += "kappa = " + text(*s.kappa) + "\n";
    if (s.color) out += std::string("color = ") + (*s.color == ColorMode::Style ? "style" : "luminance") + "\n";
    if (s.remap) out += std::string("remap = ") + (*s.remap ? "on" : "off") + "\n";
    if (s.structure) out += std::string("structure = ") + (*s.structure ? "on" : "off") + "\n";
    if (s.levels) out += "levels = " + std::to_string(*s.levels) + "\n";
    if (s.example_scale) out += "example_scale = " + text(*s.example_scale) + "\n";
    if (s.pca) out += "pca = " + std::to_string(*s.pca) + "\n";
    if (s.ann_leaves) out += "ann_leaves = " + std::to_string(*s.ann_leaves) + "\n";
    if (s.eps1) out += "eps1 = " + text(*s.eps1) + "\n";
    if (s.eps2) out += "eps2 = " + text(*s.eps2) + "\n";
    if (s.tau) out += "tau = " + text(*s.tau) + "\n";
    if (s.coh_slack) out += "coh_slack = " + std::to_string(*s.coh_slack) + "\n";
    if (s.motion_n) out += "motion_n = " + std::to_string(*s.motion_n) + "\n";
    if (s.labels) out += "labels = " + std::to_string(*s.labels) + "\n";
    return out;
}

void applyStyleSettings(const StyleSettings& s, TemporalParams& params) {
    AnalogyParams& a = params.analogy;
    CoherenceThresholds& c = params.coherence;
    a.kappa = s.kappa.value_or(a.kappa);
    a.color = s.color.value_or(a.color);
    a.remap_luminance = s.remap.value_or(a.remap_luminance);
    a.structure = s.structure.value_or(a.structure);
    a.levels = s.levels.value_or(a.levels);
    a.example_scale = s.example_scale.value_or(a.example_scale);
    a.pca_dims = s.pca.value_or(a.pca_dims);
    a.ann_leaves = s.ann_leaves.value_or(a.ann_leaves);
    c.eps1 = s.eps1.value_or(c.eps1);
    c.eps2 = s.eps2.value_or(c.eps2);
    c.tau = s.tau.value_or(c.tau);
    c.slack_px = s.coh_slack.value_or(c.slack_px);
    c.n = s.motion_n.value_or(c.n);
    params.label_classes = s.labels.value_or(params.label_classes);
}

StyleSettings settingsFrom(const TemporalParams& params, const std::string& description) {
    StyleSettings s;
    s.description = description;
    s.kappa = params.analogy.kappa;
    s.color = params.analogy.color;
    s.remap = params.analogy.remap_luminance;
    s.structure = params.analogy.structure;
    s.levels = params.analogy.levels;
    s.example_scale = params.analogy.example_scale;
    s.pca = params.analogy.pca_dims;
    s.ann_leaves = params.analogy.ann_leaves;
    s.eps1 = params.coherence.eps1;
    s.eps2 = params.coherence.eps2;
    s.tau = params.coherence.tau;
    s.coh_slack = params.coherence.slack_px;
    s.motion_n = params.coherence.n;
    if (params.label_classes > 0) s.labels = params.label_classes;
    return s;
}

}  // namespace analogies
