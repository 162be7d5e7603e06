#include "io/image_sequence.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>

namespace analogies {
namespace fs = std::filesystem;
namespace {

// The pattern's file name as a regular expression whose one group is the number.
std::regex patternExpression(const std::string& pattern_name) {
    std::string expression;
    bool numbered = false;
    for (size_t i = 0; i < pattern_name.size(); ++i) {
        const char c = pattern_name[i];
        if (c == '%' && !numbered) {
            size_t j = i + 1;
            while (j < pattern_name.size() && std::isdigit(static_cast<unsigned char>(pattern_name[j]))) ++j;
            if (j < pattern_name.size() && pattern_name[j] == 'd') {
                expression += "([0-9]+)";
                numbered = true;
                i = j;
                continue;
            }
        }
        if (std::string("\\^$.|?*+()[]{}").find(c) != std::string::npos) expression += '\\';
        expression += c;
    }
    return std::regex(expression);
}

}  // namespace

bool isSequencePattern(const std::string& path) {
    std::error_code ec;
    return path.find('%') != std::string::npos && !fs::exists(path, ec) &&
           std::regex_search(fs::path(path).filename().string(), std::regex("%[0-9]*d"));
}

bool matchesSequencePattern(const std::string& pattern_name, const std::string& name) {
    return std::regex_match(name, patternExpression(pattern_name));
}

std::string sequenceFileName(const std::string& pattern_name, long number) {
    std::smatch m;
    if (!std::regex_search(pattern_name, m, std::regex("%([0-9]*)d"))) return pattern_name;
    const std::string width = m[1].str();
    std::string digits = std::to_string(number);
    const size_t padded = width.empty() ? 0 : std::stoul(width);
    if (digits.size() < padded) digits.insert(0, padded - digits.size(), width[0] == '0' ? '0' : ' ');
    return m.prefix().str() + digits + m.suffix().str();
}

std::string outputPatternProblem(const std::string& pattern_name) {
    const std::regex conversion("%([0-9]*)d");
    const auto count = std::distance(std::sregex_iterator(pattern_name.begin(), pattern_name.end(), conversion),
                                     std::sregex_iterator());
    if (count != 1) return "a sequence pattern takes one %d or %0Nd (this has " + std::to_string(count) + ")";
    std::smatch m;
    std::regex_search(pattern_name, m, conversion);
    const std::string width = m[1].str();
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
