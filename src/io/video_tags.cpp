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

}  // namespace

VideoFile probeVideoFile(const std::string& path) {
    VideoFile file;
    av::quietLogs();
    AVFormatContext* opened = nullptr;
    if (avformat_open_input(&opened, path.c_str(), nullptr, nullptr) < 0) return file;
    const av::Input input(opened);
    if (avformat_find_stream_info(opened, nullptr) < 0) return file;
    int picture = -1;
    bool cover_art = false;
    for (unsigned i = 0; i < opened->nb_streams; ++i) {
        AVStream& stream = *opened->streams[i];
        const bool video = stream.codecpar->codec_type == AVMEDIA_TYPE_VIDEO;
        const bool attached = video && (stream.disposition & AV_DISPOSITION_ATTACHED_PIC);
        cover_art = cover_art || attached;
        if (video && !attached && picture < 0) {
            picture = static_cast<int>(i);
            file.tags = tagsOf(*opened, stream);
            file.counted_frames =
                stream.nb_frames > 0 && stream.nb_frames < (1 << 30) ? static_cast<int>(stream.nb_frames) : 0;
        } else if (!attached) {
            file.others.push_back({typeOf(stream.codecpar->codec_type), describe(i, stream)});
        }
    }
    file.cover_art_only = picture < 0 && cover_art;
    return file;
}

std::vector<std::string> streamsLeftOut(const std::string& path, const VideoFile& file, const std::string& audio_left_out) {
    std::vector<std::string> lines;
    for (const VideoFile::Stream& stream : file.others) {
        if (stream.type == AVMediaTypeCode::Audio && audio_left_out.empty()) continue;
        const std::string why = stream.type == AVMediaTypeCode::Audio   ? audio_left_out
                                : stream.type == AVMediaTypeCode::Video ? "the frames come from the file's first video stream"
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
