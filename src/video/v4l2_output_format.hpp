// The format the virtual camera asks a V4L2 output device for, and the check of the driver's
// answer: pure functions over struct v4l2_format, so that the negotiation is tested without a
// device.
//
// YUYV (packed 4:2:2) because it is the raw format every consumer of a v4l2loopback camera takes:
// Chrome and Firefox (through libyuv), OBS, Zoom, Teams, GStreamer and FFmpeg; YU12 (4:2:0) is
// refused by some of them and halves the chroma's rows besides. Progressive (field none). Its
// colorimetry is BT.601 limited range (SMPTE 170M), what the conversion in video/yuyv.hpp writes:
// the matrix a reader assumes for YUYV, so that sRGB or REC709 would only mislabel it.
#pragma once
#include <linux/videodev2.h>
#include <opencv2/core.hpp>
#include <string>

namespace analogies {

// YUYV of `size`, rows of 2 * width bytes. Throws IoError naming `device` for a size YUYV cannot
// carry: an odd width (the two pixels of a pair share their chroma) or an empty one.
v4l2_format yuyvOutputFormat(const std::string& device, cv::Size size);

// What VIDIOC_S_FMT answered, against what was asked: a driver that changed the width, the
// height or the pixel format (v4l2loopback keeps the format another program set), or whose rows
// or image are too small for them, throws IoError naming the device and both formats.
void checkDriverFormat(const std::string& device, const v4l2_format& asked, const v4l2_format& answer);

// "320x240 YUYV"
std::string describeFormat(const v4l2_pix_format& pix);

}  // namespace analogies
