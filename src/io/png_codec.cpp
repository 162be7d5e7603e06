// PNG through libpng's own API. libpng reports errors by longjmp: each function that sets the
// jump holds no C++ object of its own, so the jump skips no destructor.
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <png.h>

#include "io/still_codecs.hpp"

namespace analogies {
namespace {

struct PngErrors {
    std::jmp_buf jump;
    char message[256];
};

[[noreturn]] void onPngError(png_structp png, png_const_charp message) {
    auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
    std::snprintf(errors->message, sizeof errors->message, "%s", message);
    std::longjmp(errors->jump, 1);
}
void onPngWarning(png_structp, png_const_charp) {}  // ours say what matters, in one line

struct Source {
    const std::vector<uchar>* bytes;
    size_t at;
    bool cut_short;  // it ended before its IEND chunk
};

void readFromMemory(png_structp png, png_bytep out, size_t length) {
    auto* source = static_cast<Source*>(png_get_io_ptr(png));
    if (source->bytes->size() - source->at < length) {
        source->cut_short = true;
        png_error(png, "the file ends early");
    }
    std::memcpy(out, source->bytes->data() + source->at, length);
    source->at += length;
}

void appendToMemory(png_structp png, png_bytep data, size_t length) {
    auto* bytes = static_cast<std::vector<uchar>*>(png_get_io_ptr(png));
    bytes->insert(bytes->end(), data, data + length);
}
void noFlush(png_structp) {}

// Reads the header and sets the transforms to 3 channels of BGR at the file's 8 or 16 bits.
bool readPngHeader(png_structp png, png_infop info, PngErrors& errors) {
    if (setjmp(errors.jump)) return false;
    png_read_info(png, info);
    png_set_expand(png);  // a palette, grey below 8 bits, tRNS: to 8-bit grey or RGB, with alpha
    png_set_strip_alpha(png);
    if (!(png_get_color_type(png, info) & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(png);
    png_set_bgr(png);
    if (png_get_bit_depth(png, info) == 16) png_set_swap(png);  // PNG is big-endian
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return true;
}

// Also the chunks after the image (an eXIf may come there) into `info`.
bool readPngRows(png_structp png, png_infop info, png_bytepp rows, PngErrors& errors) {
    if (setjmp(errors.jump)) return false;
    png_read_image(png, rows);
    png_read_end(png, info);
    return true;
}

int pngOrientation(png_structp png, png_infop info) {
    png_uint_32 size = 0;
    png_bytep exif = nullptr;
    return png_get_eXIf_1(png, info, &size, &exif) != 0 && exif ? exifOrientation(exif, size) : 1;
}

}  // namespace

cv::Mat decodePng(const std::vector<uchar>& bytes, std::string& error) {
    PngErrors errors{};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        error = "out of memory";
        return {};
    }
    Source source{&bytes, 0, false};
    png_set_read_fn(png, &source, readFromMemory);
    cv::Mat image;
    bool read = readPngHeader(png, info, errors);
    if (read && tooManyPixels(png_get_image_width(png, info), png_get_image_height(png, info), error)) {
        png_destroy_read_struct(&png, &info, nullptr);
        return {};
    }
    if (read) {
        image.create(static_cast<int>(png_get_image_height(png, info)),
                     static_cast<int>(png_get_image_width(png, info)),
                     CV_MAKETYPE(png_get_bit_depth(png, info) == 16 ? CV_16U : CV_8U, 3));
        std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
        for (int y = 0; y < image.rows; ++y) rows[static_cast<size_t>(y)] = image.ptr(y);
        read = readPngRows(png, info, rows.data(), errors);
    }
    const int orientation = read ? pngOrientation(png, info) : 1;
    png_destroy_read_struct(&png, &info, nullptr);
    if (read) return upright(image, orientation);
    error = source.cut_short ? "a truncated PNG (it ends before its IEND chunk)"
                             : std::string("a PNG that cannot be decoded (libpng: ") + errors.message + ")";
    return {};
}

namespace {

bool writePng(png_structp png, png_infop info, PngErrors& errors, const cv::Mat& image) {
    if (setjmp(errors.jump)) return false;
    const int colour = image.channels() == 1   ? PNG_COLOR_TYPE_GRAY
                       : image.channels() == 3 ? PNG_COLOR_TYPE_RGB
                                               : PNG_COLOR_TYPE_RGB_ALPHA;
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows),
                 image.depth() == CV_16U ? 16 : 8, colour, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    // OpenCV's own choice for imwrite: fast, and the files a little larger than at level 6.
    png_set_compression_level(png, 1);
    png_write_info(png, info);
    png_set_bgr(png);
    if (image.depth() == CV_16U) png_set_swap(png);
    for (int y = 0; y < image.rows; ++y) png_write_row(png, image.ptr(y));
    png_write_end(png, info);
    return true;
}

}  // namespace

bool encodePng(const cv::Mat& image, std::vector<uchar>& bytes) {
    const int channels = image.channels();
    if ((image.depth() != CV_8U && image.depth() != CV_16U) || (channels != 1 && channels != 3 && channels != 4) ||
        image.empty())
        return false;
    PngErrors errors{};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, onPngError, onPngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return false;
    }
    bytes.clear();
    png_set_write_fn(png, &bytes, appendToMemory, noFlush);
    const bool written = writePng(png, info, errors, image);
    png_destroy_write_struct(&png, &info);
    return written;
}

}  // namespace analogies
