#include "io/video_tags.hpp"

#include <string>

#include "io/av_handles.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

namespace analogies {

namespace {

VideoTags tagsOf(AVFormatContext& file, AVStream& stream) {
    VideoTags tags;
    const AVCodecParameters& par = *stream.codecpar;
    const AVRational sar = av_guess_sample_aspect_ratio(&file, &stream, nullptr);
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

AVMediaTypeCode typeOf(AVMediaType type) {
    switch (type) {
        case AVMEDIA_TYPE_VIDEO:
            return AVMediaTypeCode::Video;
        case AVMEDIA_TYPE_AUDIO:
            return AVMediaTypeCode::Audio;
        case AVMEDIA_TYPE_SUBTITLE:
            return AVMediaTypeCode::Subtitle;
        default:
            return AVMediaTypeCode::Other;
    }
}

std::string describe(unsigned index, const AVStream& stream) {
    const AVCodecParameters& par = *stream.codecpar;
    const char* type = av_get_media_type_string(par.codec_type);
    std::string text = std::string(type ? type : "unknown") + " stream " + std::to_string(index) + " (" +
                       (par.codec_id == AV_CODEC_ID_NONE ? "an unknown codec" : avcodec_get_name(par.codec_id));
    if (par.codec_type == AVMEDIA_TYPE_VIDEO)
        text += ", " + std::to_string(par.width) + "x" + std::to_string(par.height);
    return text + ")";
}

bool attachedPicture(const AVStream& stream) { return stream.disposition & AV_DISPOSITION_ATTACHED_PIC; }

}  // namespace

int pictureStream(const AVFormatContext& file) {
    int picture = -1;
    int64_t largest_px = -1;
    for (unsigned i = 0; i < file.nb_streams; ++i) {
        const AVStream& stream = *file.streams[i];
        if (stream.codecpar->codec_type != AVMEDIA_TYPE_VIDEO || attachedPicture(stream)) continue;
        const int64_t area_px = static_cast<int64_t>(stream.codecpar->width) * stream.codecpar->height;
        if (area_px > largest_px) picture = static_cast<int>(i), largest_px = area_px;
    }
    return picture;
}

VideoFile describeVideoFile(AVFormatContext& file, int picture) {
    VideoFile described;
    bool cover_art = false;
    for (unsigned i = 0; i < file.nb_streams; ++i) {
        AVStream& stream = *file.streams[i];
        cover_art = cover_art || (stream.codecpar->codec_type == AVMEDIA_TYPE_VIDEO && attachedPicture(stream));
        if (static_cast<int>(i) == picture) {
            described.tags = tagsOf(file, stream);
            described.counted_frames =
                stream.nb_frames > 0 && stream.nb_frames < (1 << 30) ? static_cast<int>(stream.nb_frames) : 0;
        } else if (!attachedPicture(stream)) {
            described.others.push_back({typeOf(stream.codecpar->codec_type), describe(i, stream)});
        }
    }
    described.cover_art_only = picture < 0 && cover_art;
    return described;
}

VideoFile probeVideoFile(const std::string& path) {
    av::quietLogs();
    AVFormatContext* opened = nullptr;
    if (avformat_open_input(&opened, path.c_str(), nullptr, nullptr) < 0) return {};
    const av::Input input(opened);
    if (avformat_find_stream_info(opened, nullptr) < 0) return {};
    return describeVideoFile(*opened, pictureStream(*opened));
}

std::vector<std::string> streamsLeftOut(const std::string& path, const VideoFile& file, const std::string& audio_left_out) {
    std::vector<std::string> lines;
    for (const VideoFile::Stream& stream : file.others) {
        if (stream.type == AVMediaTypeCode::Audio && audio_left_out.empty()) continue;
        const std::string why = stream.type == AVMediaTypeCode::Audio   ? audio_left_out
                                : stream.type == AVMediaTypeCode::Video ? "the frames come from the file's largest video stream"
                                                                        : "outputs hold video and audio only";
        lines.push_back(path + ": " + stream.description + " is left out: " + why);
    }
    return lines;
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
