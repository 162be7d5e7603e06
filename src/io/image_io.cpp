#include "io/image_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <fstream>
#include <iterator>
#include <vector>
#include <opencv2/imgproc.hpp>
#include <sys/statvfs.h>
#include <unistd.h>

#include "io/partial_file.hpp"
#include "io/image_formats.hpp"
#include "io/still_codecs.hpp"

namespace analogies {
namespace fs = std::filesystem;
namespace {

// /proc, /sys, cgroups: file systems whose files are the kernel's answers, not stored data. They
// have no blocks, so statvfs says 0 bytes free and file_size 0 for files that read as text.
bool kernelFileSystem(const fs::path& path) {
    struct statvfs vfs {};
    return statvfs(path.c_str(), &vfs) == 0 && vfs.f_blocks == 0;
}

// The file's first `count` bytes, or all of them (-1).
std::vector<uchar> fileBytes(const std::string& path, std::streamsize count = -1) {
    std::ifstream in(path, std::ios::binary);
    std::vector<uchar> bytes;
    if (count < 0) {
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } else {
        bytes.resize(static_cast<size_t>(count));
        in.read(reinterpret_cast<char*>(bytes.data()), count);
        bytes.resize(static_cast<size_t>(in.gcount()));
    }
    if (in.bad()) throw fileError(path, std::strerror(errno));
    return bytes;
}

// The image, decoded by its first bytes' format; empty where it cannot be. Only a PNG or a JPEG
// is read whole here: another file (a TIFF, a clip given by mistake) is left to its decoder.
cv::Mat decode(const std::string& path) {
    const StillFormat format = stillFormatOf(fileBytes(path, 8));
    if (format == StillFormat::Other) return decodeOtherImage(path);
    const std::vector<uchar> bytes = fileBytes(path);
    std::string error;
    const cv::Mat image = format == StillFormat::Png ? decodePng(bytes, error) : decodeJpeg(bytes, error);
    if (!error.empty()) throw fileError(path, error);
    return image.empty() ? decodeOtherImage(path) : image;  // another format, or a CMYK JPEG
}

cv::Mat toBgr8(const cv::Mat& image) {
    cv::Mat eight = image;
    if (image.depth() == CV_16U)
        image.convertTo(eight, CV_8U, 1.0 / 257.0);
    else if (image.depth() != CV_8U)
        cv::normalize(image, eight, 0, 255, cv::NORM_MINMAX, CV_8U);
    cv::Mat bgr;
    switch (eight.channels()) {
        case 1:
            cv::cvtColor(eight, bgr, cv::COLOR_GRAY2BGR);
            break;
        case 4:
            cv::cvtColor(eight, bgr, cv::COLOR_BGRA2BGR);
            break;
        default:
            bgr = eight;
    }
    return bgr;
}

}  // namespace

void requireRegularFile(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw fileError(path, "no such file");
    if (fs::is_directory(path, ec)) throw fileError(path, "is a folder, not " + what);
    if (!fs::is_regular_file(path, ec)) throw fileError(path, "is a pipe or a device, not a file (give " + what + ")");
    if (kernelFileSystem(path))
        throw fileError(path, "is a file of the kernel's (/proc, /sys: no stored data), not " + what);
}

cv::Mat readImage(const std::string& path) {
    requireRegularFile(path, "an image");
    std::error_code ec;
    if (fs::file_size(path, ec) == 0) throw fileError(path, "the file is empty");
    if (access(path.c_str(), R_OK) != 0) throw fileError(path, std::strerror(errno));
    const cv::Mat image = decode(path);
    if (image.empty()) {
        const std::string ext = fs::path(path).extension().string();
        for (const char* video : {".mp4", ".avi", ".mkv", ".mov", ".webm", ".m4v"})
            if (ext == video) throw fileError(path, "is a video, not an image (use analogies video)");
        throw fileError(path, "not an image that can be decoded (or a truncated one)");
    }
    return toBgr8(image);
}

void checkImageWritable(const std::string& path) {
    if (stillFormatNamed(path) == StillFormat::Other) checkOtherImageWritable(path);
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
    if (kernelFileSystem(parent))
        throw fileError(path, "folder " + parent.string() +
                                  " is the kernel's (/proc, /sys), not a file system that "
                                  "stores files: nothing can be written there");
    if (access(parent.c_str(), W_OK) != 0) throw fileError(path, "folder " + parent.string() + " is not writable");
}

bool writeEncodedImage(const std::string& path, const cv::Mat& image) {
    std::vector<uchar> bytes;
    const StillFormat format = stillFormatNamed(path);
    const bool encoded = format == StillFormat::Png    ? encodePng(image, bytes)
                         : format == StillFormat::Jpeg ? encodeJpeg(image, bytes)
                                                       : encodeOtherImage(path, image, bytes);
    if (!encoded) return false;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    return !out.fail();
}

void writeImage(const std::string& path, const cv::Mat& image, Existing existing) {
    checkImageWritable(path);
    const std::string temp = createPartialFile(path);
    std::error_code ec;
    if (!writeEncodedImage(temp, image)) {
        fs::remove(temp, ec);
        throw fileError(path, "could not be written (disk full or an image the format cannot hold)");
    }
    if (existing == Existing::Keep) {
        if (renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, path.c_str(), RENAME_NOREPLACE) == 0) return;
        // A file system without it (NFS) says EINVAL: there a look, then the rename below.
        const int error = errno;
        if (error != EINVAL || fs::exists(path, ec)) {
            fs::remove(temp, ec);
            throw fileError(path, error == EINVAL || error == EEXIST
                                      ? "is there already: it is kept"
                                      : std::string("could not be written: ") + std::strerror(error));
        }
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
