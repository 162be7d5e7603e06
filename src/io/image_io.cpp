#include "io/image_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "io/partial_file.hpp"

namespace analogies {
namespace fs = std::filesystem;
namespace {


cv::Mat toBgr8(const cv::Mat& image) {
    cv::Mat eight = image;
    if (image.depth() == CV_16U) image.convertTo(eight, CV_8U, 1.0 / 257.0);
    else if (image.depth() != CV_8U) cv::normalize(image, eight, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::Mat bgr;
    switch (eight.channels()) {
        case 1: cv::cvtColor(eight, bgr, cv::COLOR_GRAY2BGR); break;
        case 4: cv::cvtColor(eight, bgr, cv::COLOR_BGRA2BGR); break;
        default: bgr = eight;
    }
    return bgr;
}

}  // namespace

void requireRegularFile(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw fileError(path, "no such file");
    if (fs::is_directory(path, ec)) throw fileError(path, "is a folder, not " + what);
    if (!fs::is_regular_file(path, ec)) throw fileError(path, "is a pipe or a device, not a file (give " + what + ")");
}

cv::Mat readImage(const std::string& path) {
    requireRegularFile(path, "an image");
    std::error_code ec;
    if (fs::file_size(path, ec) == 0) throw fileError(path, "the file is empty");
    if (access(path.c_str(), R_OK) != 0) throw fileError(path, std::strerror(errno));
    cv::Mat image;
    try {
        // Not IMREAD_UNCHANGED, which ignores EXIF orientation: a portrait phone photo is upright
        // here as in every viewer. Any depth and channel count still come through.
        image = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception&) {
        image.release();
    }
    if (image.empty()) {
        const std::string ext = fs::path(path).extension().string();
        for (const char* video : {".mp4", ".avi", ".mkv", ".mov", ".webm", ".m4v"})
            if (ext == video) throw fileError(path, "is a video, not an image (use analogies video)");
        throw fileError(path, "not an image that can be decoded (or a truncated one)");
    }
    return toBgr8(image);
}

void checkImageWritable(const std::string& path) {
    if (!cv::haveImageWriter(path)) throw fileError(path, "unknown image format (use .png, .jpg, .bmp, .tif)");
    checkFolderWritable(path);
    checkPartialName(path);
}

IoError fileError(const std::string& path, const std::string& problem) { return IoError(path + ": " + problem); }

double mib(std::uintmax_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

std::string lowerExtension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::uintmax_t availableBytes(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    std::error_code ec;
    const fs::space_info space = fs::space(parent.empty() ? fs::path(".") : parent, ec);
    return ec ? std::numeric_limits<std::uintmax_t>::max() : space.available;
}

void checkFolderWritable(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec)) throw fileError(path, "folder " + parent.string() + " does not exist");
    if (access(parent.c_str(), W_OK) != 0) throw fileError(path, "folder " + parent.string() + " is not writable");
}

void writeImage(const std::string& path, const cv::Mat& image) {
    checkImageWritable(path);
    const std::string temp = createPartialFile(path);
    bool written = false;
    try {
        written = cv::imwrite(temp, image);
    } catch (const cv::Exception&) {
        written = false;
    }
    std::error_code ec;
    if (!written) {
        fs::remove(temp, ec);
        throw fileError(path, "could not be written (disk full or an image the format cannot hold)");
    }
    fs::rename(temp, path, ec);
    if (ec) {
        const std::string reason = ec.message();
        fs::remove(temp, ec);
        throw fileError(path, "could not be written: " + reason);
    }
}

}  // namespace analogies

namespace analogies {

void writeTextFile(const std::string& path, const std::string& text) {
    const std::string temp = createPartialFile(path);
    {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        if (!out.flush()) {
            const std::string reason = std::strerror(errno);
            std::error_code ec;
            fs::remove(temp, ec);
            throw IoError(path + ": could not be written: " + reason);
        }
    }
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) {
        const std::string reason = ec.message();
        fs::remove(temp, ec);
        throw IoError(path + ": could not be written: " + reason);
    }
}

}  // namespace analogies
