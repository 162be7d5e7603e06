#include "io/still_codecs.hpp"

#include <cstring>
#include <opencv2/core.hpp>

#include "io/image_io.hpp"

namespace analogies {

StillFormat stillFormatOf(const std::vector<uchar>& head) {
    if (head.size() >= 8 && std::memcmp(head.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return StillFormat::Png;
    if (head.size() >= 3 && head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff) return StillFormat::Jpeg;
    return StillFormat::Other;
}

bool tooManyPixels(unsigned width, unsigned height, std::string& error) {
    if (static_cast<double>(width) * height <= static_cast<double>(1 << 28)) return false;
    error = "an image of " + std::to_string(width) + "x" + std::to_string(height) +
            " pixels, more than the 2^28 that are decoded";
    return true;
}

int exifOrientation(const uchar* tiff, size_t size) {
    if (size < 8 || (tiff[0] != 'I' && tiff[0] != 'M')) return 1;
    const bool little = tiff[0] == 'I';
    const auto u16 = [&](size_t at) -> unsigned {
        if (at + 2 > size) return 0;
        return little ? tiff[at] | tiff[at + 1] << 8 : tiff[at] << 8 | tiff[at + 1];
    };
    const auto u32 = [&](size_t at) -> size_t {
        return little ? u16(at) | size_t(u16(at + 2)) << 16 : size_t(u16(at)) << 16 | u16(at + 2);
    };
    const size_t ifd = u32(4);  // the first image file directory
    const unsigned entries = u16(ifd);
    for (size_t entry = ifd + 2; entry + 12 <= size && entry < ifd + 2 + 12 * size_t(entries); entry += 12)
        if (u16(entry) == 0x0112) {  // Orientation, a SHORT
            const unsigned value = u16(entry + 8);
            return value >= 1 && value <= 8 ? static_cast<int>(value) : 1;
        }
    return 1;
}

cv::Mat upright(const cv::Mat& image, int orientation) {
    cv::Mat out;
    switch (orientation) {
        case 2:  // mirrored
            cv::flip(image, out, 1);
            return out;
        case 3:  // turned half round
            cv::flip(image, out, -1);
            return out;
        case 4:  // upside down, mirrored
            cv::flip(image, out, 0);
            return out;
        case 5:
            cv::transpose(image, out);
            return out;
        case 6:  // turned right
            cv::transpose(image, out);
            cv::flip(out, out, 1);
            return out;
        case 7:
            cv::transpose(image, out);
            cv::flip(out, out, -1);
            return out;
        case 8:  // turned left
            cv::transpose(image, out);
            cv::flip(out, out, 0);
            return out;
        default:
            return image;
    }
}

StillFormat stillFormatNamed(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext == ".png") return StillFormat::Png;
    if (ext == ".jpg" || ext == ".jpeg" || ext == ".jpe") return StillFormat::Jpeg;
    return StillFormat::Other;
}

}  // namespace analogies
