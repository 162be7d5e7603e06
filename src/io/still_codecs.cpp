#include "io/still_codecs.hpp"

#include <cstring>

#include "io/image_io.hpp"

namespace analogies {

StillFormat stillFormatOf(const std::vector<uchar>& head) {
    if (head.size() >= 8 && std::memcmp(head.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return StillFormat::Png;
    if (head.size() >= 3 && head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff) return StillFormat::Jpeg;
    return StillFormat::Other;
}

bool tooManyPixels(unsigned width, unsigned height, std::string& error) {
    if (static_cast<double>(width) * height <= static_cast<double>(1 << 30)) return false;
    error = "an image of " + std::to_string(width) + "x" + std::to_string(height) +
            " pixels, more than the 2^30 that are decoded";
    return true;
}

StillFormat stillFormatNamed(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return StillFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg" || ext == ".jpe") return StillFormat::Jpeg;
    return StillFormat::Other;
}

}  // namespace analogies
