#include "video/v4l2_output_format.hpp"

#include "io/image_io.hpp"

namespace analogies {
namespace {

constexpr uint32_t kBytesPerPixel = 2;  // YUYV

std::string fourcc(uint32_t code) {
    std::string text;
    for (int shift = 0; shift < 32; shift += 8) {
        const char c = static_cast<char>((code >> shift) & 0xff);
        text += (c >= 0x20 && c < 0x7f) ? c : '?';
    }
    return text;
}

}  // namespace

std::string describeFormat(const v4l2_pix_format& pix) {
    return std::to_string(pix.width) + "x" + std::to_string(pix.height) + " " + fourcc(pix.pixelformat);
}

v4l2_format yuyvOutputFormat(const std::string& device, cv::Size size) {
    if (size.width <= 0 || size.height <= 0 || size.width % 2 != 0)
        throw IoError(device + ": YUYV takes an even width, got " + std::to_string(size.width) + "x" +
                      std::to_string(size.height) + " (a pair of pixels shares its chroma)");
    v4l2_format format{};
    format.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
    v4l2_pix_format& pix = format.fmt.pix;
    pix.width = static_cast<uint32_t>(size.width);
    pix.height = static_cast<uint32_t>(size.height);
    pix.pixelformat = V4L2_PIX_FMT_YUYV;
    pix.field = V4L2_FIELD_NONE;
    pix.bytesperline = kBytesPerPixel * pix.width;
    pix.sizeimage = pix.bytesperline * pix.height;
    pix.colorspace = V4L2_COLORSPACE_SMPTE170M;
    pix.ycbcr_enc = V4L2_YCBCR_ENC_601;
    pix.quantization = V4L2_QUANTIZATION_LIM_RANGE;
    return format;
}

void checkDriverFormat(const std::string& device, const v4l2_format& asked, const v4l2_format& answer) {
    const v4l2_pix_format &want = asked.fmt.pix, &got = answer.fmt.pix;
    if (got.width != want.width || got.height != want.height || got.pixelformat != want.pixelformat) {
        const std::string or_size =
            got.pixelformat == want.pixelformat
                ? ", or use --size " + std::to_string(got.width) + "x" + std::to_string(got.height)
                : "";
        throw IoError(device + ": the driver set " + describeFormat(got) + " where " + describeFormat(want) +
                      " was asked (another program holds the device's format: close it" + or_size + ")");
    }
    if (got.bytesperline < kBytesPerPixel * got.width || got.sizeimage < got.bytesperline * got.height)
        throw IoError(device + ": the driver's " + describeFormat(got) + " has rows of " +
                      std::to_string(got.bytesperline) + " bytes and images of " + std::to_string(got.sizeimage) +
                      ", too small for it");
}

}  // namespace analogies
