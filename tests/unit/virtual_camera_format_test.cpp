// The virtual camera's format negotiation and its BGR to YUYV conversion, without a device, and
// its writer on a regular file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "io/image_io.hpp"
#include "video/v4l2_output.hpp"
#include "video/v4l2_output_format.hpp"
#include "video/yuyv.hpp"

namespace analogies {
namespace {

const std::string kDevice = "/dev/video10";

std::string thrownBy(const std::function<void()>& f) {
    try {
        f();
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

// A smooth image: gradients over the whole 8-bit range, a level or so from one pixel to the
// next along the rows that 4:2:2 halves.
cv::Mat gradientImage(cv::Size size) {
    cv::Mat image(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            image.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uchar>(255 * x / (size.width - 1)),
                                                  cv::saturate_cast<uchar>(255 * y / (size.height - 1)),
                                                  cv::saturate_cast<uchar>(128 + 100 * std::sin(0.02 * x + 0.1 * y)));
    return image;
}

TEST(VirtualCameraFormat, AsksForProgressiveYuyvOfTheWorkingSize) {
    const v4l2_format format = yuyvOutputFormat(kDevice, {320, 240});
    EXPECT_EQ(format.type, V4L2_BUF_TYPE_VIDEO_OUTPUT);
    EXPECT_EQ(format.fmt.pix.width, 320u);
    EXPECT_EQ(format.fmt.pix.height, 240u);
    EXPECT_EQ(format.fmt.pix.pixelformat, static_cast<uint32_t>(V4L2_PIX_FMT_YUYV));
    EXPECT_EQ(format.fmt.pix.field, static_cast<uint32_t>(V4L2_FIELD_NONE));
    EXPECT_EQ(format.fmt.pix.bytesperline, 640u);
    EXPECT_EQ(format.fmt.pix.sizeimage, 640u * 240u);
    EXPECT_EQ(format.fmt.pix.colorspace, static_cast<uint32_t>(V4L2_COLORSPACE_SMPTE170M));
    EXPECT_NO_THROW(yuyvOutputFormat(kDevice, {320, 241}));  // 4:2:2 shares chroma along rows only
}

TEST(VirtualCameraFormat, AnOddWidthIsRefused) {
    const std::string message = thrownBy([] { yuyvOutputFormat(kDevice, {321, 240}); });
    EXPECT_NE(message.find(kDevice + ": YUYV takes an even width, got 321x240"), std::string::npos) << message;
    EXPECT_FALSE(thrownBy([] { yuyvOutputFormat(kDevice, {0, 240}); }).empty());
}

TEST(VirtualCameraFormat, TheDriversOwnAnswerIsTakenWithItsPadding) {
    const v4l2_format asked = yuyvOutputFormat(kDevice, {320, 240});
    v4l2_format answer = asked;
    answer.fmt.pix.colorspace = V4L2_COLORSPACE_SRGB;  // colorimetry is the driver's to say
    answer.fmt.pix.bytesperline = 768;
    answer.fmt.pix.sizeimage = 768 * 240;
    EXPECT_NO_THROW(checkDriverFormat(kDevice, asked, answer));
}

TEST(VirtualCameraFormat, AnAnswerThatDiffersIsRefusedSayingBoth) {
    const v4l2_format asked = yuyvOutputFormat(kDevice, {320, 240});
    v4l2_format resized = asked;  // v4l2loopback keeps the format of the program that holds it
    resized.fmt.pix.width = 640;
    resized.fmt.pix.height = 480;
    resized.fmt.pix.bytesperline = 1280;
    resized.fmt.pix.sizeimage = 1280 * 480;
    const std::string message = thrownBy([&] { checkDriverFormat(kDevice, asked, resized); });
    EXPECT_NE(message.find(kDevice + ": the driver set 640x480 YUYV where 320x240 YUYV was asked"), std::string::npos)
        << message;
    EXPECT_NE(message.find("--size 640x480"), std::string::npos) << message;

    v4l2_format other_format = asked;
    other_format.fmt.pix.pixelformat = V4L2_PIX_FMT_YUV420;
    const std::string format_message = thrownBy([&] { checkDriverFormat(kDevice, asked, other_format); });
    EXPECT_NE(format_message.find("320x240 YU12 where 320x240 YUYV was asked"), std::string::npos) << format_message;

    v4l2_format short_image = asked;
    short_image.fmt.pix.sizeimage = 1000;
    EXPECT_NE(thrownBy([&] { checkDriverFormat(kDevice, asked, short_image); }).find("too small"), std::string::npos);
}

TEST(VirtualCameraFormat, YuyvReadsBackThroughOpenCvWithinTwoLevels) {
    const cv::Mat bgr = gradientImage({256, 48});
    cv::Mat yuyv, back;
    bgrToYuyv(bgr, yuyv, 2 * 256);
    ASSERT_EQ(yuyv.size(), cv::Size(512, 48));
    cv::cvtColor(yuyv.reshape(2), back, cv::COLOR_YUV2BGR_YUYV);
    EXPECT_LE(cv::norm(back, bgr, cv::NORM_INF), 2.0);

    // Its Y is OpenCV's BT.601 luma.
    cv::Mat i420;
    cv::cvtColor(bgr, i420, cv::COLOR_BGR2YUV_I420);
    std::vector<cv::Mat> channels;
    cv::split(yuyv.reshape(2), channels);
    EXPECT_LE(cv::norm(channels[0], i420.rowRange(0, 48), cv::NORM_INF), 1.0);
}

TEST(VirtualCameraFormat, RowPaddingIsZero) {
    cv::Mat yuyv;
    bgrToYuyv(gradientImage({8, 4}), yuyv, 20);
    ASSERT_EQ(yuyv.size(), cv::Size(20, 4));
    EXPECT_EQ(cv::countNonZero(yuyv.colRange(16, 20)), 0);
    EXPECT_EQ(cv::countNonZero(yuyv.colRange(0, 16)), 16 * 4);
}

// The working size changed in the window: the frame is scaled to the size negotiated at the start.
TEST(V4l2OutputTest, AFrameOfAnotherSizeIsScaledToTheNegotiatedOne) {
    const std::string file =
        (std::filesystem::temp_directory_path() / ("analogies-v4l2-output-" + std::to_string(::getpid()))).string();
    std::ofstream(file, std::ios::binary) << std::string(5 * 64 * 48 * 2, 'x');  // longer: truncated on open
    {
        V4l2Output output(file, {64, 48});
        const cv::Mat large = gradientImage({128, 96});
        ASSERT_TRUE(output.write(large, [] { return false; }));
        ASSERT_TRUE(output.write(gradientImage({64, 48}), [] { return false; }));
    }
    EXPECT_EQ(std::filesystem::file_size(file), 2u * 64 * 48 * 2);
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace analogies
