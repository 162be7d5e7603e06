// Reading and writing still images. Every error names the file and the problem in one line.
#pragma once
#include <cstdint>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace analogies {

class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws IoError unless `path` is a regular file (or a link to one): a pipe or a device would
// hang the reader, a folder is no file. `what` names what was expected ("an image").
void requireRegularFile(const std::string& path, const std::string& what);

// A PNG or JPEG (still_codecs.hpp), or an image in another format that OpenCV or FFmpeg decodes
// (image_formats.hpp), as BGR 8-bit: grayscale is expanded, 16-bit scaled, alpha dropped, and the
// EXIF orientation applied.
cv::Mat readImage(const std::string& path);

// Throws unless a file could be created at `path`: its folder exists and is writable. Call
// before the work so that a bad path costs nothing.
void checkFolderWritable(const std::string& path);
// The same, and the extension names an image format.
void checkImageWritable(const std::string& path);

// "PATH: problem", the one-line form of every error about a file.
IoError fileError(const std::string& path, const std::string& problem);

// Bytes as MiB, for messages.
double mib(std::uintmax_t bytes);

// The file name's extension in lower case, with its dot (".png"); empty where there is none.
std::string lowerExtension(const std::string& path);

// Bytes free to this user on the device that holds `path`'s folder (the largest value where
// that cannot be told).
std::uintmax_t availableBytes(const std::string& path);

// Encodes `image` in the format `path`'s extension names and writes it there; false where the
// encoder or the disk refused it. Nothing is printed.
bool writeEncodedImage(const std::string& path, const cv::Mat& image);

enum class Existing { Replace, Keep };
// Writes beside the destination first and renames, so a failure never leaves a partial file.
// Existing::Keep: a file that is at `path` when the image is ready (another run's) is kept, and
// IoError says so.
void writeImage(const std::string& path, const cv::Mat& image, Existing existing = Existing::Replace);

}  // namespace analogies

namespace analogies {

// Writes `text` beside `path` and renames it into place (no partial file on failure).
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace analogies
