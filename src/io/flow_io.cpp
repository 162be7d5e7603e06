#include "io/flow_io.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "io/image_io.hpp"

namespace analogies {

cv::Mat readFlo(const std::string& path) {
    requireRegularFile(path, "a .flo file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot be opened");
    float tag = 0;
    int32_t width = 0, height = 0;
    in.read(reinterpret_cast<char*>(&tag), 4).read(reinterpret_cast<char*>(&width), 4).read(reinterpret_cast<char*>(&height), 4);
    if (!in || tag != 202021.25f) throw IoError(path + ": not a Middlebury .flo file (no PIEH tag)");
    if (width <= 0 || height <= 0 || width > 100000 || height > 100000)
        throw IoError(path + ": implausible size " + std::to_string(width) + "x" + std::to_string(height));
    // The header against the file's length before anything is allocated for it.
    std::error_code ec;
    const std::uintmax_t expected = 12 + 8 * static_cast<std::uintmax_t>(width) * static_cast<std::uintmax_t>(height);
    const std::uintmax_t actual = std::filesystem::file_size(path, ec);
    if (!ec && actual != expected)
        throw IoError(path + ": its header says " + std::to_string(width) + "x" + std::to_string(height) + " (" +
                      std::to_string(expected) + " bytes) but the file has " + std::to_string(actual) + " bytes");
    cv::Mat flow(height, width, CV_32FC2);
    in.read(reinterpret_cast<char*>(flow.data), static_cast<std::streamsize>(flow.total() * flow.elemSize()));
    if (!in) throw IoError(path + ": truncated (fewer flow vectors than its header says)");
    return flow;
}

}  // namespace analogies
