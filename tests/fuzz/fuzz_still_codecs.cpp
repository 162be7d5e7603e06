// Fuzzes the PNG and JPEG decoders of io/still_codecs (libpng and libjpeg's longjmp errors, the
// EXIF orientation parser) on the bytes as they are: an image or an error message, nothing else.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "io/still_codecs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::vector<uchar> bytes(data, data + size);
    std::string error;
    cv::Mat image;
    switch (analogies::stillFormatOf(bytes)) {
        case analogies::StillFormat::Png:
            image = analogies::decodePng(bytes, error);
            break;
        case analogies::StillFormat::Jpeg:
            image = analogies::decodeJpeg(bytes, error);
            break;
        case analogies::StillFormat::Other:
            return 0;
    }
    if (!image.empty() && !error.empty()) __builtin_trap();  // one or the other
    if (!image.empty() && (image.channels() != 3 || (image.depth() != CV_8U && image.depth() != CV_16U)))
        __builtin_trap();
    return 0;
}
