// PNG and JPEG through libpng and libjpeg themselves (io/still_codecs): the same pixels as
// OpenCV's imread and imwrite, which the project used before and the tests still read with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "io/image_io.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

class StillCodecs : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() / ("analogies-codecs-" + std::to_string(getpid()));
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }
    std::string path(const std::string& name) const { return (folder_ / name).string(); }

    fs::path folder_;
};

// What readImage promised before: imread's pixels, 16 bits scaled by 1/257, grey repeated, alpha dropped.
cv::Mat asOpenCvRead(const std::string& path) {
    const cv::Mat image = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    cv::Mat eight = image, bgr;
    if (image.depth() == CV_16U) image.convertTo(eight, CV_8U, 1.0 / 257.0);
    if (eight.channels() == 1)
        cv::cvtColor(eight, bgr, cv::COLOR_GRAY2BGR);
    else if (eight.channels() == 4)
        cv::cvtColor(eight, bgr, cv::COLOR_BGRA2BGR);
    else
        bgr = eight;
    return bgr;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST_F(StillCodecs, EveryPhotoAndPaintingOfTheProjectDecodesAsOpenCvDoes) {
    int files = 0;
    const fs::path source = ANALOGIES_SOURCE_DIR;
    for (const fs::path& root : {source / "tests/data", source / "styles", source / "recordings"})
        for (const auto& entry : fs::recursive_directory_iterator(root)) {
            const std::string ext = lowerExtension(entry.path().string());
            if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") continue;
            EXPECT_TRUE(same(readImage(entry.path().string()), asOpenCvRead(entry.path().string()))) << entry.path();
            ++files;
        }
    EXPECT_GE(files, 20);
}

TEST_F(StillCodecs, EveryPngLayoutDecodesAsOpenCvDoes) {
    cv::Mat photo = readImage(test::dataPath("stills/baboon.jpg"));
    cv::resize(photo, photo, {61, 47}, 0, 0, cv::INTER_AREA);  // odd sizes: no row is padded by luck
    cv::Mat grey, bgra, deep;
    cv::cvtColor(photo, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(photo, bgra, cv::COLOR_BGR2BGRA);
    bgra.col(3).setTo(cv::Scalar(0, 0, 0, 0));  // a transparent column keeps its colour
    photo.convertTo(deep, CV_16U, 257.0, 3.0);
    cv::Mat deep_grey;
    grey.convertTo(deep_grey, CV_16U, 251.0);
    for (const auto& [name, image] : std::vector<std::pair<std::string, cv::Mat>>{
             {"bgr8", photo}, {"grey8", grey}, {"bgra8", bgra}, {"bgr16", deep}, {"grey16", deep_grey}})
        ASSERT_TRUE(cv::imwrite(path(name + ".png"), image)) << name;
    // The layouts OpenCV does not write: a palette, grey with alpha, 1 bit a pixel, interlaced.
    for (const auto& [name, args] : std::vector<std::pair<std::string, std::string>>{
             {"palette", "-pix_fmt pal8"}, {"grey_alpha", "-pix_fmt ya8"}, {"one_bit", "-pix_fmt monob"}})
        ASSERT_EQ(
            std::system(("ffmpeg -v error -y -i " + path("bgr8.png") + " " + args + " " + path(name + ".png")).c_str()),
            0)
            << name;
    int checked = 0;
    for (const auto& entry : fs::directory_iterator(folder_)) {
        EXPECT_TRUE(same(readImage(entry.path().string()), asOpenCvRead(entry.path().string()))) << entry.path();
        ++checked;
    }
    EXPECT_EQ(checked, 8);
}

TEST_F(StillCodecs, WritesThePixelsOpenCvReadsBack) {
    cv::Mat photo = readImage(test::dataPath("stills/fruits.jpg"));
    cv::resize(photo, photo, {123, 77}, 0, 0, cv::INTER_AREA);
    cv::Mat deep, bgra, grey;
    photo.convertTo(deep, CV_16U, 257.0, 1.0);
    cv::cvtColor(photo, bgra, cv::COLOR_BGR2BGRA);
    cv::cvtColor(photo, grey, cv::COLOR_BGR2GRAY);
    for (const cv::Mat& image : {photo, deep, bgra, grey}) {
        writeImage(path("out.png"), image);
        EXPECT_TRUE(same(cv::imread(path("out.png"), cv::IMREAD_UNCHANGED), image)) << image.type();
    }
    // JPEG at OpenCV's default quality: the same file as imwrite's.
    for (const cv::Mat& image : {photo, grey}) {
        writeImage(path("out.jpg"), image);
        std::vector<uchar> theirs;
        ASSERT_TRUE(cv::imencode(".jpg", image, theirs));
        std::ifstream in(path("out.jpg"), std::ios::binary);
        const std::vector<uchar> ours((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(ours, theirs) << image.type();
    }
}

void writeBytes(const std::string& path, const std::vector<uchar>& bytes) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

// A PNG's chunk: length, type, data, CRC-32 of type and data.
std::vector<uchar> pngChunk(const std::string& type, const std::vector<uchar>& data) {
    std::vector<uchar> chunk;
    for (int shift : {24, 16, 8, 0}) chunk.push_back(static_cast<uchar>(data.size() >> shift));
    std::vector<uchar> body(type.begin(), type.end());
    body.insert(body.end(), data.begin(), data.end());
    uint32_t crc = 0xffffffffu;
    for (const uchar byte : body) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    crc ^= 0xffffffffu;
    chunk.insert(chunk.end(), body.begin(), body.end());
    for (int shift : {24, 16, 8, 0}) chunk.push_back(static_cast<uchar>(crc >> shift));
    return chunk;
}

TEST_F(StillCodecs, AHeaderThatClaimsAHugeImageIsRefusedBeforeItsMemoryIsTaken) {
    // 100000 x 100000 RGB: 30 GB, from a PNG of 57 bytes.
    std::vector<uchar> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const std::vector<uchar> ihdr = {0, 1, 0x86, 0xa0, 0, 1, 0x86, 0xa0, 8, 2, 0, 0, 0};
    for (const auto& chunk :
         {pngChunk("IHDR", ihdr), pngChunk("IDAT", {0x78, 0x9c, 0x03, 0, 0, 0, 0, 1}), pngChunk("IEND", {})})
        png.insert(png.end(), chunk.begin(), chunk.end());
    writeBytes(path("huge.png"), png);
    // A progressive JPEG's scans are all read into a buffer of its whole size: 40000 x 40000 in
    // its frame header would take some 5 GB before the first row.
    std::vector<uchar> jpeg;
    ASSERT_TRUE(
        cv::imencode(".jpg", cv::Mat(16, 16, CV_8UC3, cv::Scalar(1, 2, 3)), jpeg, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
    const uchar kProgressiveFrame[] = {0xff, 0xc2};
    const auto sof = std::search(jpeg.begin(), jpeg.end(), std::begin(kProgressiveFrame), std::end(kProgressiveFrame));
    ASSERT_NE(sof, jpeg.end()) << "no progressive frame header";
    for (const int at : {5, 7}) {  // height and width, after the length and the precision
        sof[at] = 0x9c;
        sof[at + 1] = 0x40;
    }
    writeBytes(path("huge.jpg"), jpeg);
    for (const auto& [name, size] : {std::pair{"huge.png", "100000x100000"}, std::pair{"huge.jpg", "40000x40000"}})
        try {
            readImage(path(name));
            ADD_FAILURE() << name << " was decoded";
        } catch (const IoError& e) {
            EXPECT_EQ(std::string(e.what()),
                      path(name) + ": an image of " + size + " pixels, more than the 2^28 that are decoded");
        }
}

TEST_F(StillCodecs, FilesWholeButForTheirEndsDecodeAsOpenCvDoesAndThoseCutInsideTheImageAreSaid) {
    cv::Mat photo = readImage(test::dataPath("stills/home.jpg"));
    std::vector<uchar> png, jpeg;
    ASSERT_TRUE(cv::imencode(".png", photo, png));
    ASSERT_TRUE(cv::imencode(".jpg", photo, jpeg));
    std::vector<uchar> trailing = png;  // bytes after IEND, as some tools leave
    trailing.insert(trailing.end(), {'\n', 0, 0});
    writeBytes(path("trailing.png"), trailing);
    writeBytes(path("no-eoi.jpg"), std::vector<uchar>(jpeg.begin(), jpeg.end() - 2));  // all but its end marker
    for (const char* name : {"trailing.png", "no-eoi.jpg"})
        EXPECT_TRUE(same(readImage(path(name)), asOpenCvRead(path(name)))) << name;
    // Cut in the middle of the image data, with an end marker put after the cut.
    std::vector<uchar> cut(jpeg.begin(), jpeg.begin() + static_cast<long>(jpeg.size() / 2));
    cut.insert(cut.end(), {0xff, 0xd9});
    writeBytes(path("cut.jpg"), cut);
    writeBytes(path("cut.png"), std::vector<uchar>(png.begin(), png.begin() + static_cast<long>(png.size() / 2)));
    for (const auto& [name, said] : {std::pair{"cut.jpg", "a truncated or corrupt JPEG (its image data ends early)"},
                                     std::pair{"cut.png", "a truncated PNG (it ends before its IEND chunk)"}})
        try {
            readImage(path(name));
            ADD_FAILURE() << name << " was decoded";
        } catch (const IoError& e) {
            EXPECT_EQ(std::string(e.what()), path(name) + ": " + said);
        }
}

TEST_F(StillCodecs, APngsExifOrientationIsHonouredAsInAJpeg) {
    cv::Mat landscape(30, 40, CV_8UC3, cv::Scalar(40, 40, 40));
    landscape(cv::Rect(0, 0, 40, 10)).setTo(cv::Scalar(250, 250, 250));
    std::vector<uchar> png;
    ASSERT_TRUE(cv::imencode(".png", landscape, png));
    // "Turn right" (6): TIFF little-endian, one entry, 0x0112 SHORT 1 = 6.
    const std::vector<uchar> exif = {'I', 'I', 0x2a, 0, 8, 0, 0, 0, 1, 0, 0x12, 0x01, 3,
                                     0,   1,   0,    0, 0, 6, 0, 0, 0, 0, 0,    0,    0};
    const std::vector<uchar> chunk = pngChunk("eXIf", exif);
    std::vector<uchar> turned(png.begin(), png.begin() + 33);  // the signature and IHDR
    turned.insert(turned.end(), chunk.begin(), chunk.end());
    turned.insert(turned.end(), png.begin() + 33, png.end());
    writeBytes(path("turned.png"), turned);
    const cv::Mat read = readImage(path("turned.png"));
    EXPECT_EQ(read.size(), cv::Size(30, 40)) << "portrait, as a viewer shows it";
    EXPECT_TRUE(same(read, asOpenCvRead(path("turned.png"))));
}

}  // namespace
}  // namespace analogies
