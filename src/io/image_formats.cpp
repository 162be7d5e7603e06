#include "io/image_formats.hpp"

#include <opencv2/imgcodecs.hpp>

#include "io/image_io.hpp"
#include "io/video_decoder.hpp"

namespace analogies {

cv::Mat decodeOtherImage(const std::string& path) {
    cv::Mat image;
    try {
        // Not IMREAD_UNCHANGED, which ignores EXIF orientation: a portrait photo (a TIFF from a
        // camera) is upright here as in every viewer. Any depth and channel count still come through.
        image = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception&) {
        image.release();
    }
    if (image.empty() && lowerExtension(path) == ".gif") {
        // OpenCV's imread has no GIF decoder; FFmpeg's has: the first frame.
        bool decoded = false;
        try {
            VideoDecoder gif(path);
            decoded = gif.read(image);
        } catch (const IoError&) {
        }
        if (!decoded) throw fileError(path, "a GIF that cannot be decoded (convert it to PNG)");
    }
    return image;
}

void checkOtherImageWritable(const std::string& path) {
    if (!cv::haveImageWriter(path)) throw fileError(path, "unknown image format (use .png, .jpg, .bmp, .tif)");
    // A writer may be there and refuse at run time (OpenEXR is off in Debian's OpenCV): try it on
    // a small image now rather than after the work.
    std::vector<uchar> bytes;
    if (!encodeOtherImage(path, cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(128)), bytes))
        throw fileError(path,
                        "OpenCV here cannot write " + lowerExtension(path) + " images (use .png, .jpg, .bmp, .tif)");
}

bool encodeOtherImage(const std::string& path, const cv::Mat& image, std::vector<uchar>& bytes) {
    try {
        return cv::imencode(lowerExtension(path), image, bytes);
    } catch (const cv::Exception&) {
        return false;
    }
}

}  // namespace analogies
