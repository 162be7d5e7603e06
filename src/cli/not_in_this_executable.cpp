// The `analogies` executable's definitions of what its commands can reach in the libraries it
// does not link (hand_off.hpp): each throws, and main hands the command to analogies-full.
#include "cli/video_options.hpp"
#include "io/image_formats.hpp"

namespace analogies {

cv::Mat decodeOtherImage(const std::string& path) { throw NotInThisExecutable(path); }
void checkOtherImageWritable(const std::string& path) { throw NotInThisExecutable(path); }
bool encodeOtherImage(const std::string& path, const cv::Mat&, std::vector<uchar>&) { throw NotInThisExecutable(path); }

namespace cli {

std::vector<cv::Mat> readClip(const std::string& path, int, cv::Size) { throw NotInThisExecutable(path); }

}  // namespace cli
}  // namespace analogies
