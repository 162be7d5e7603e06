#include "video/yuyv.hpp"

#include <string>

#include "io/y4m.hpp"

namespace analogies {

// y4m's 4:2:2 planes (io/y4m.hpp: the same BT.601 studio-range conversion as the pipes), packed.
void bgrToYuyv(const cv::Mat& bgr, cv::Mat& yuyv, size_t bytes_per_line) {
    CV_Assert(bgr.type() == CV_8UC3 && bgr.cols % 2 == 0 && bytes_per_line >= 2 * static_cast<size_t>(bgr.cols));
    Y4mHeader planar;
    planar.size = bgr.size();
    planar.chroma = Y4mChroma::C422;
    std::string planes;
    bgrToY4m(planar, bgr, planes);
    const size_t width = static_cast<size_t>(bgr.cols), luma_bytes = width * bgr.rows, chroma_row = width / 2;
    const unsigned char* luma = reinterpret_cast<const unsigned char*>(planes.data());
    const unsigned char* cb = luma + luma_bytes;
    const unsigned char* cr = cb + chroma_row * bgr.rows;
    yuyv.create(bgr.rows, static_cast<int>(bytes_per_line), CV_8UC1);
    if (bytes_per_line > 2 * width) yuyv.setTo(0);
    for (int y = 0; y < bgr.rows; ++y) {
        unsigned char* out = yuyv.ptr<unsigned char>(y);
        const unsigned char *l = luma + y * width, *u = cb + y * chroma_row, *v = cr + y * chroma_row;
        for (size_t pair = 0; pair < chroma_row; ++pair, out += 4) {
            out[0] = l[2 * pair];
            out[1] = u[pair];
            out[2] = l[2 * pair + 1];
            out[3] = v[pair];
        }
    }
}

}  // namespace analogies
