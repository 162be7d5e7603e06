#include "io/video_tags.hpp"

#include <string>

#include "io/av_handles.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

namespace analogies {

VideoTags probeVideoTags(const std::string& path) {
    VideoTags tags;
    AVFormatContext* opened = nullptr;
    if (avformat_open_input(&opened, path.c_str(), nullptr, nullptr) < 0) return tags;
    const av::Input input(opened);
    if (avformat_find_stream_info(opened, nullptr) < 0) return tags;
    const int index = av_find_best_stream(opened, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) return tags;
    const AVStream& stream = *opened->streams[index];
    const AVCodecParameters& par = *stream.codecpar;
    const AVRational sar = av_guess_sample_aspect_ratio(opened, opened->streams[index], nullptr);
    if (sar.num > 0 && sar.den > 0 && sar.num != sar.den) tags.sar_num = sar.num, tags.sar_den = sar.den;
    tags.primaries = par.color_primaries;
    tags.transfer = par.color_trc;
    const AVPixFmtDescriptor* format = av_pix_fmt_desc_get(static_cast<AVPixelFormat>(par.format));
    if (format && (format->flags & AV_PIX_FMT_FLAG_RGB)) {
        tags.matrix = AVCOL_SPC_RGB;
        return tags;
    }
    tags.matrix = par.color_space;
    const bool range_by_format = format && std::string(format->name).rfind("yuvj", 0) == 0;
    if (!range_by_format) tags.range = par.color_range;
    return tags;
}

VideoTags scaledTags(VideoTags tags, cv::Size from, cv::Size to) {
    if (tags.sar_num == 0 || from == to || to.area() == 0) return tags;
    AVRational sar{0, 1};
    av_reduce(&sar.num, &sar.den, static_cast<int64_t>(tags.sar_num) * from.width * to.height,
              static_cast<int64_t>(tags.sar_den) * from.height * to.width, 1 << 30);
    tags.sar_num = sar.num == sar.den ? 0 : sar.num;
    tags.sar_den = sar.num == sar.den ? 1 : sar.den;
    return tags;
}

}  // namespace analogies
