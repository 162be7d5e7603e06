#include "io/image_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>

namespace analogies {
namespace fs = std::filesystem;
namespace {

// A %d or %0Nd in a pattern's file name: where it starts and ends, and its width ("05", "").
struct Conversion {
    size_t begin, end;
    std::string width;
};

// The conversions of a pattern's file name, in order; "%%" is a literal %, as for printf.
std::vector<Conversion> conversions(const std::string& name) {
    std::vector<Conversion> found;
    for (size_t i = 0; i < name.size(); ++i) {
        if (name[i] != '%') continue;
        if (i + 1 < name.size() && name[i + 1] == '%') {
            ++i;
            continue;
        }
        size_t j = i + 1;
        while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) ++j;
        if (j < name.size() && name[j] == 'd') {
            found.push_back({i, j + 1, name.substr(i + 1, j - i - 1)});
            i = j;
        }
    }
    return found;
}

// Text of a pattern's file name outside its number, as printf writes it: "%%" as "%".
std::string literal(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        out += text[i];
        if (text[i] == '%' && i + 1 < text.size() && text[i + 1] == '%') ++i;
    }
    return out;
}

std::string escapedForRegex(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (std::string("\\^$.|?*+()[]{}").find(c) != std::string::npos) out += '\\';
        out += c;
    }
    return out;
}

// The pattern's file name as a regular expression whose one group is the number.
std::regex patternExpression(const std::string& pattern_name) {
    const std::vector<Conversion> found = conversions(pattern_name);
    if (found.empty()) return std::regex(escapedForRegex(literal(pattern_name)));
    const Conversion& number = found.front();
    return std::regex(escapedForRegex(literal(pattern_name.substr(0, number.begin))) + "([0-9]+)" +
                      escapedForRegex(literal(pattern_name.substr(number.end))));
}

}  // namespace

bool isSequencePattern(const std::string& path) {
    std::error_code ec;
    return path.find('%') != std::string::npos && !fs::exists(path, ec) &&
           !conversions(fs::path(path).filename().string()).empty();
}

bool matchesSequencePattern(const std::string& pattern_name, const std::string& name) {
    return std::regex_match(name, patternExpression(pattern_name));
}

std::string sequenceFileName(const std::string& pattern_name, long number) {
    const std::vector<Conversion> found = conversions(pattern_name);
    if (found.empty()) return pattern_name;
    const Conversion& c = found.front();
    std::string digits = std::to_string(number);
    const size_t padded = c.width.empty() ? 0 : std::stoul(c.width);
    if (digits.size() < padded) digits.insert(0, padded - digits.size(), c.width[0] == '0' ? '0' : ' ');
    return literal(pattern_name.substr(0, c.begin)) + digits + literal(pattern_name.substr(c.end));
}

std::string outputPatternProblem(const std::string& pattern_name) {
    const std::vector<Conversion> found = conversions(pattern_name);
    if (found.size() != 1)
        return "a sequence pattern takes one %d or %0Nd (this has " + std::to_string(found.size()) + ")";
    const std::string& width = found.front().width;
    if (!width.empty() && width[0] != '0')
        return "%" + width + "d pads numbers with spaces, which no reader takes back: use %0" + width + "d";
    if (width.size() > 3 || (!width.empty() && std::stoi(width) > 18))
        return "%" + width + "d: numbers of at most 18 digits";
    return {};
}

std::vector<SequenceFrame> sequenceFrames(const std::string& pattern) {
    const fs::path folder = fs::path(pattern).parent_path().empty() ? fs::path(".") : fs::path(pattern).parent_path();
    const std::regex expression = patternExpression(fs::path(pattern).filename().string());
    std::vector<SequenceFrame> frames;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        std::smatch m;
        if (!std::regex_match(name, m, expression) || m[1].length() > 15) continue;
        const std::string path = fs::path(pattern).parent_path().empty() ? name : (fs::path(pattern).parent_path() / name).string();
        frames.push_back({std::stol(m[1]), path});
    }
    std::sort(frames.begin(), frames.end(),
              [](const SequenceFrame& a, const SequenceFrame& b) { return a.number < b.number || (a.number == b.number && a.path < b.path); });
    return frames;
}

}  // namespace analogies
