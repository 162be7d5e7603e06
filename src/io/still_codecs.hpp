// PNG and JPEG, read and written with libpng and libjpeg themselves. OpenCV's imgcodecs would do
// it too, but it brings GDAL and about 100 more shared libraries: 0.1 s of every start-up, more
// than a small image's whole synthesis. Other formats go through it (image_formats.hpp).
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace analogies {

enum class StillFormat { Png, Jpeg, Other };

// Whether a header's size is past what is decoded, 2^28 pixels (a 200 MP phone photo is less):
// a header may claim any size, and OpenCV's imread allows 2^30, whose 3 GB a JPEG of 160 bytes
// asked for under the fuzzer (tests/fuzz/fuzz_still_codecs). `error` then says so.
bool tooManyPixels(unsigned width, unsigned height, std::string& error);

// The format a file's first bytes (8 are enough) say it is.
StillFormat stillFormatOf(const std::vector<uchar>& head);
// The format an output named `path` is written in, by its extension.
StillFormat stillFormatNamed(const std::string& path);

// The Orientation tag (1-8) of EXIF's TIFF data (a JPEG's APP1 segment after "Exif\0\0", a
// PNG's eXIf chunk); 1, upright, where there is none or it is out of range.
int exifOrientation(const uchar* tiff, size_t size);
// The image turned upright from that orientation, as OpenCV's imread does.
cv::Mat upright(const cv::Mat& image, int orientation);

// The decoded image: imread(IMREAD_ANYDEPTH | IMREAD_ANYCOLOR)'s pixels at the file's depth, 8 or
// 16 bits, always as 3 channels of BGR (grey repeated, alpha dropped). Empty where
// libpng refused the file; `error` then says why, as a file's problem ("a PNG that cannot be
// decoded (libpng: ...)"). Turned as its eXIf chunk's orientation says, as in a JPEG.
cv::Mat decodePng(const std::vector<uchar>& bytes, std::string& error);
// 8 or 16 bits, 1, 3 or 4 channels (BGR, BGRA).
bool encodePng(const cv::Mat& image, std::vector<uchar>& bytes);

// As above, 8-bit BGR, turned as its EXIF orientation says (as every viewer shows a phone's
// portrait photo). Empty where libjpeg refused it or its image data ends early (a file cut short,
// or a segment corrupt, which imread would fill with grey), with `error` saying which; and empty
// with no error for CMYK and YCCK, which are left to the other formats' decoder.
cv::Mat decodeJpeg(const std::vector<uchar>& bytes, std::string& error);
// 8-bit, 1 or 3 channels (BGR), at OpenCV's default quality (95).
bool encodeJpeg(const cv::Mat& image, std::vector<uchar>& bytes);

}  // namespace analogies
