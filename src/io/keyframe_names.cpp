#include "io/keyframe_names.hpp"

#include <cstdio>
#include <filesystem>
#include <regex>

namespace analogies {
namespace {

std::string numbered(const std::string& folder, int frame, const char* suffix) {
    char name[32];
    std::snprintf(name, sizeof name, "%05d%s.png", frame, suffix);
    return (std::filesystem::path(folder) / name).string();
}

}  // namespace

std::string keyframeFramePath(const std::string& folder, int frame) { return numbered(folder, frame, ""); }

std::string keyframePaintingPath(const std::string& folder, int frame) { return numbered(folder, frame, "-paint"); }

int paintingFrame(const std::string& name) {
    static const std::regex painting(R"((\d{1,9})-paint\.(png|jpg|jpeg|tif|tiff|bmp|webp))", std::regex::icase);
    std::smatch m;
    return std::regex_match(name, m, painting) ? std::stoi(m[1]) : -1;
}

int keyframeFileFrame(const std::string& name) {
    static const std::regex frame(R"((\d{1,9})\.png)");
    std::smatch m;
    return std::regex_match(name, m, frame) ? std::stoi(m[1]) : paintingFrame(name);
}

}  // namespace analogies
