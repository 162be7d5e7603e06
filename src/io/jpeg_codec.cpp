// JPEG through libjpeg(-turbo)'s own API, with its default decoding (ISLOW DCT, fancy
// upsampling): the same pixels as OpenCV's imread. libjpeg reports errors by longjmp: each
// function that sets the jump holds no C++ object of its own, so the jump skips no destructor.
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
// jpeglib.h needs FILE and size_t declared before it.
#include <jpeglib.h>
#include <jerror.h>  // after jpeglib.h: its message codes
#include <opencv2/core.hpp>

#include "io/still_codecs.hpp"

namespace analogies {
namespace {

struct JpegErrors {
    jpeg_error_mgr manager;  // first: libjpeg hands back a pointer to it
    std::jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
    bool cut_short;

    // libjpeg's error manager, with its errors and warnings coming here.
    jpeg_error_mgr* install();
};

[[noreturn]] void onJpegError(j_common_ptr jpeg) {
    auto* errors = reinterpret_cast<JpegErrors*>(jpeg->err);
    jpeg->err->format_message(jpeg, errors->message);
    std::longjmp(errors->jump, 1);
}
// libjpeg goes on where the image data ends early (a file cut short, or a marker inside the
// data), with grey for the rest; it is an error here. A file that lacks only its end marker is
// whole. Its other warnings would be printed on stderr after ours.
void onJpegMessage(j_common_ptr jpeg, int level) {
    auto* errors = reinterpret_cast<JpegErrors*>(jpeg->err);
    if (level < 0 && jpeg->err->msg_code == JWRN_HIT_MARKER) errors->cut_short = true;
}

jpeg_error_mgr* JpegErrors::install() {
    jpeg_std_error(&manager);
    manager.error_exit = onJpegError;
    manager.emit_message = onJpegMessage;
    return &manager;
}

constexpr unsigned kExifMarker = JPEG_APP0 + 1;

// Creates the decompressor (its own failures jump too) and reads the header, and the EXIF
// orientation: the saved markers go with the image's memory at the end.
bool readJpegHeader(jpeg_decompress_struct& jpeg, JpegErrors& errors, const std::vector<uchar>& bytes,
                    int& orientation) {
    if (setjmp(errors.jump)) return false;
    jpeg_create_decompress(&jpeg);
    jpeg_mem_src(&jpeg, bytes.data(), static_cast<unsigned long>(bytes.size()));
    jpeg_save_markers(&jpeg, kExifMarker, 0xffff);
    jpeg_read_header(&jpeg, TRUE);
    for (jpeg_saved_marker_ptr m = jpeg.marker_list; m && orientation == 1; m = m->next)
        if (m->marker == kExifMarker && m->data_length > 6 && std::memcmp(m->data, "Exif\0\0", 6) == 0)
            orientation = exifOrientation(m->data + 6, m->data_length - 6);
    return true;
}

// A progressive JPEG's scans are all read here, into a buffer of the whole image's size: after
// the size is checked.
bool startJpeg(jpeg_decompress_struct& jpeg, JpegErrors& errors) {
    if (setjmp(errors.jump)) return false;
    jpeg.out_color_space = JCS_EXT_BGR;
    jpeg_start_decompress(&jpeg);
    return true;
}

bool readJpegRows(jpeg_decompress_struct& jpeg, JpegErrors& errors, JSAMPROW* rows) {
    if (setjmp(errors.jump)) return false;
    while (jpeg.output_scanline < jpeg.output_height)
        jpeg_read_scanlines(&jpeg, rows + jpeg.output_scanline, jpeg.output_height - jpeg.output_scanline);
    jpeg_finish_decompress(&jpeg);
    return true;
}

}  // namespace

cv::Mat decodeJpeg(const std::vector<uchar>& bytes, std::string& error) {
    jpeg_decompress_struct jpeg{};
    JpegErrors errors{};
    jpeg.err = errors.install();
    cv::Mat image;
    int orientation = 1;
    bool read = readJpegHeader(jpeg, errors, bytes, orientation);
    // CMYK and YCCK: left to the other formats' decoder.
    const bool cmyk = read && (jpeg.jpeg_color_space == JCS_CMYK || jpeg.jpeg_color_space == JCS_YCCK);
    if (read && !cmyk && tooManyPixels(jpeg.image_width, jpeg.image_height, error)) {
        jpeg_destroy_decompress(&jpeg);
        return {};
    }
    if (read && !cmyk) read = startJpeg(jpeg, errors);
    if (read && !cmyk) {
        image.create(static_cast<int>(jpeg.output_height), static_cast<int>(jpeg.output_width), CV_8UC3);
        std::vector<JSAMPROW> rows(static_cast<size_t>(image.rows));
        for (int y = 0; y < image.rows; ++y) rows[static_cast<size_t>(y)] = image.ptr(y);
        read = readJpegRows(jpeg, errors, rows.data());
    }
    jpeg_destroy_decompress(&jpeg);
    if (!read) {
        error = std::string("a JPEG that cannot be decoded (libjpeg: ") + errors.message + ")";
        return {};
    }
    if (errors.cut_short) {
        error = "a truncated or corrupt JPEG (its image data ends early)";
        return {};
    }
    return cmyk ? cv::Mat() : upright(image, orientation);
}

namespace {

bool writeJpeg(jpeg_compress_struct& jpeg, JpegErrors& errors, const cv::Mat& image, unsigned char** out,
               unsigned long* size) {
    if (setjmp(errors.jump)) return false;
    jpeg_create_compress(&jpeg);  // its own failures jump too
    jpeg_mem_dest(&jpeg, out, size);
    jpeg.image_width = static_cast<JDIMENSION>(image.cols);
    jpeg.image_height = static_cast<JDIMENSION>(image.rows);
    jpeg.input_components = image.channels();
    jpeg.in_color_space = image.channels() == 1 ? JCS_GRAYSCALE : JCS_EXT_BGR;
    jpeg_set_defaults(&jpeg);
    jpeg_set_quality(&jpeg, 95, TRUE);
    jpeg_start_compress(&jpeg, TRUE);
    while (jpeg.next_scanline < jpeg.image_height) {
        JSAMPROW row = const_cast<JSAMPROW>(image.ptr(static_cast<int>(jpeg.next_scanline)));
        jpeg_write_scanlines(&jpeg, &row, 1);
    }
    jpeg_finish_compress(&jpeg);
    return true;
}

}  // namespace

bool encodeJpeg(const cv::Mat& image, std::vector<uchar>& bytes) {
    if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3) || image.empty()) return false;
    jpeg_compress_struct jpeg{};
    JpegErrors errors{};
    jpeg.err = errors.install();
    unsigned char* out = nullptr;
    unsigned long size = 0;
    const bool written = writeJpeg(jpeg, errors, image, &out, &size);
    jpeg_destroy_compress(&jpeg);
    if (written) bytes.assign(out, out + size);
    std::free(out);
    return written;
}

}  // namespace analogies
