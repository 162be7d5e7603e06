#include "io/video_encoder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

#include "io/av_handles.hpp"
#include "io/disk_reserve.hpp"
#include "io/image_io.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace analogies {
namespace {

// What finishing a file may still write once the device is full: the encoder's
// held frames (x264's lookahead, about 40 frames, compresses to far less than
// four raw ones), FFmpeg's I/O buffer, and the container's index, which grows
// with the frames (an .mp4's sample tables take under 32 bytes a frame).
constexpr std::uintmax_t kReserveBaseBytes = 1u << 20, kIndexBytesPerFrame = 32;
constexpr long kFramesPerStep = 4096;  // the reserve grows seldom, by the index of this many frames
constexpr int kIoBufferBytes = 1 << 16;
constexpr std::uintmax_t kTrailerBytes = 4096;  // a container's headers rewritten at the end, its last cluster's
std::uintmax_t reserveFor(cv::Size size, long frames) {
    return kReserveBaseBytes + 4u * 3u * static_cast<std::uintmax_t>(size.area()) +
           kIndexBytesPerFrame * static_cast<std::uintmax_t>(frames);
}
// Matroska's muxer holds a cluster in memory until it is complete (5 MB by
// default): smaller ones keep what is held within the reserve.
constexpr const char* kClusterBytes = "1048576";

bool isH264(const std::string& path) { return lowerExtension(path) == ".mp4"; }

}  // namespace

struct VideoEncoder::State {
    std::string name;
    cv::Size size;
    int fd = -1;
    int64_t offset = 0, end = 0;    // where the next byte goes; the file's length
    std::uintmax_t size_limit = 0;  // ulimit -f
    std::unique_ptr<DiskReserve> reserve;
    std::string full;      // why no more frames go in: the reserve is in use
    int failed_errno = 0;  // a write failed outright
    AVIOContext* io = nullptr;
    av::Output container;
    av::Codec codec;
    av::Frame frame;
    av::Packet packet;
    av::Scaler scaler;   // BGR to the codec's pixels
    cv::Mat padded_bgr;  // each frame, copied where swscale may read past its rows (av::paddedBgr)
    long frames = 0, packets = 0;
    long most_held = 0;  // frames the encoder held back at most (x264's lookahead)
    int64_t largest_packet_bytes = 0;
    int64_t packet_bytes = 0;  // the packets given to the muxer
    int64_t muxed_bytes = 0;   // and the header

    // What finishing would still write beyond what the muxer was given: the frames the encoder
    // holds, at half again the mean packet (before the first packet, at `prior_frame_bytes`),
    // the next frame at the largest, the index and the trailer. Under a size limit this, not
    // the disk reserve, is the room kept.
    int64_t prior_frame_bytes = 0;
    std::uintmax_t finishingBytes() const {
        const int64_t mean_packet_bytes = packets > 0 ? packet_bytes / packets : prior_frame_bytes;
        const int64_t next_bytes = std::max(largest_packet_bytes, packets > 0 ? 0 : prior_frame_bytes);
        return kTrailerBytes + kIndexBytesPerFrame * static_cast<std::uintmax_t>(frames) +
               static_cast<std::uintmax_t>(most_held * mean_packet_bytes * 3 / 2 + next_bytes);
    }

    ~State() {
        if (container) container->pb = nullptr;  // ours, not FFmpeg's to close
        if (io) av_freep(&io->buffer);
        avio_context_free(&io);
        if (fd >= 0) close(fd);
    }

    // FFmpeg's output: every byte goes through here, so that a full device is
    // seen at once.
    static int writePacket(void* opaque, uint8_t* data, int bytes) {
        auto& s = *static_cast<State*>(opaque);
        for (int done = 0; done < bytes;) {
            const ssize_t put = pwrite(s.fd, data + done, static_cast<size_t>(bytes - done), s.offset);
            if (put > 0) {
                done += static_cast<int>(put);
                s.offset += put;
                continue;
            }
            if (put < 0 && errno == EINTR) continue;
            if (put < 0 && errno == ENOSPC && !s.reserve->released()) {
                s.reserve->release();  // the room kept back is the file's now
                s.full = "the disk is full";
                continue;
            }
            s.failed_errno = put < 0 ? errno : EIO;
            return AVERROR(s.failed_errno);
        }
        s.end = std::max(s.end, s.offset);
        return bytes;
    }
    static int64_t seek(void* opaque, int64_t offset, int whence) {
        auto& s = *static_cast<State*>(opaque);
        switch (whence & ~AVSEEK_FORCE) {
            case AVSEEK_SIZE:
                return s.end;
            case SEEK_SET:
                s.offset = offset;
                break;
            case SEEK_CUR:
                s.offset += offset;
                break;
            case SEEK_END:
                s.offset = s.end + offset;
                break;
            default:
                return AVERROR(EINVAL);
        }
        return s.offset;
    }

    // Sends `input` (null: the end) to the encoder and its packets to the
    // container.
    void encode(const AVFrame* input) {
        av::check(avcodec_send_frame(codec.get(), input), "encoding");
        for (;;) {
            const int ret = avcodec_receive_packet(codec.get(), packet.get());
            if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
            av::check(ret, "encoding");
            ++packets;
            largest_packet_bytes = std::max<int64_t>(largest_packet_bytes, packet->size);
            packet_bytes += packet->size;
            muxed_bytes += packet->size;
            av_packet_rescale_ts(packet.get(), codec->time_base, container->streams[0]->time_base);
            packet->stream_index = 0;
            av::check(av_interleaved_write_frame(container.get(), packet.get()), "writing");
        }
    }
    [[noreturn]] void fail(const std::runtime_error& e) const {
        throw fileError(name, failed_errno ? std::string("could not be written: ") + std::strerror(failed_errno)
                                           : std::string(e.what()));
    }
};

VideoEncoder::VideoEncoder(const std::string& file, const std::string& name, cv::Size size, double fps,
                           const VideoTags& tags)
    : state_(std::make_unique<State>()) {
    av::quietLogs();  // x264 prints its settings
    State& s = *state_;
    s.name = name;
    s.size = size;
    s.size_limit = fileSizeLimitBytes();
    // H.264 takes a frame in about a twentieth of its raw bytes; lossless FFV1 in most of them.
    const auto raw_frame_bytes = 3 * static_cast<int64_t>(size.area());
    s.prior_frame_bytes = isH264(file) ? raw_frame_bytes / 20 : raw_frame_bytes;
    if (s.size_limit < kTrailerBytes + 2 * static_cast<std::uintmax_t>(s.prior_frame_bytes))
        throw DiskFullError(fileError(name, "the file size limit (ulimit -f, " + std::to_string(s.size_limit >> 10) +
                                                " KiB) leaves no room to finish a file of " +
                                                std::to_string(size.width) + "x" + std::to_string(size.height) +
                                                " frames")
                                .what());
    s.reserve = std::make_unique<DiskReserve>(name, reserveFor(size, kFramesPerStep));
    s.fd = open(file.c_str(), O_WRONLY | O_CLOEXEC);
    if (s.fd < 0) throw fileError(name, std::string("could not be created: ") + std::strerror(errno));
    try {
        const bool h264 = isH264(file);
        const AVCodec* encoder =
            h264 ? avcodec_find_encoder_by_name("libx264") : avcodec_find_encoder(AV_CODEC_ID_FFV1);
        if (!encoder && h264) encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
        if (!encoder) throw std::runtime_error(std::string("FFmpeg has no ") + (h264 ? "H.264" : "FFV1") + " encoder");
        AVFormatContext* opened = nullptr;
        av::check(avformat_alloc_output_context2(&opened, nullptr, nullptr, file.c_str()), "choosing the container");
        s.container.reset(opened);
        opened->flags |= AVFMT_FLAG_BITEXACT;  // no random ids or version tags: one input, one file's bytes
        s.codec.reset(avcodec_alloc_context3(encoder));
        s.frame.reset(av_frame_alloc());
        s.packet.reset(av_packet_alloc());
        if (!s.codec || !s.frame || !s.packet) throw std::bad_alloc();

        AVCodecContext& c = *s.codec;
        c.width = size.width;
        c.height = size.height;
        const AVRational rate = av_d2q(fps, 1 << 20);
        c.time_base = av_inv_q(rate);
        c.framerate = rate;
        c.sample_aspect_ratio = AVRational{tags.sar_num, tags.sar_den};
        // RGB stays RGB in FFV1; H.264 holds YUV made by the inverse of the
        // conversion that decoded the input (BT.601 coefficients, whatever the
        // input's tags), so that with the input's tags a player shows the output as
        // it shows the input.
        c.pix_fmt = h264 ? AV_PIX_FMT_YUV420P : AV_PIX_FMT_0RGB32;
        c.color_primaries = static_cast<AVColorPrimaries>(tags.primaries);
        c.color_trc = static_cast<AVColorTransferCharacteristic>(tags.transfer);
        if (h264) {
            const bool tagged = tags.matrix != AVCOL_SPC_UNSPECIFIED && tags.matrix != AVCOL_SPC_RGB;
            c.colorspace = tagged ? static_cast<AVColorSpace>(tags.matrix) : AVCOL_SPC_SMPTE170M;
            c.color_range = tags.range == AVCOL_RANGE_JPEG ? AVCOL_RANGE_JPEG : AVCOL_RANGE_MPEG;
        } else {
            c.colorspace = AVCOL_SPC_RGB;
            c.color_range = AVCOL_RANGE_JPEG;
        }
        if (s.container->oformat->flags & AVFMT_GLOBALHEADER) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
        av::check(avcodec_open2(&c, encoder, nullptr), "opening the encoder");

        AVStream* stream = avformat_new_stream(s.container.get(), nullptr);
        if (!stream) throw std::bad_alloc();
        av::check(avcodec_parameters_from_context(stream->codecpar, &c), "setting up the stream");
        stream->time_base = c.time_base;
        stream->avg_frame_rate = rate;
        stream->sample_aspect_ratio = c.sample_aspect_ratio;

        auto* buffer = static_cast<unsigned char*>(av_malloc(kIoBufferBytes));
        if (!buffer) throw std::bad_alloc();
        s.io = avio_alloc_context(buffer, kIoBufferBytes, 1, &s, nullptr, &State::writePacket, &State::seek);
        if (!s.io) {
            av_free(buffer);
            throw std::bad_alloc();
        }
        s.container->pb = s.io;
        s.container->flags |= AVFMT_FLAG_CUSTOM_IO;
        AVDictionary* options = nullptr;
        av_dict_set(&options, "cluster_size_limit", kClusterBytes, 0);
        const int header = avformat_write_header(s.container.get(), &options);
        av_dict_free(&options);
        av::check(header, "writing");
        s.muxed_bytes = s.end;

        s.frame->format = c.pix_fmt;
        s.frame->width = size.width;
        s.frame->height = size.height;
        av::check(av_frame_get_buffer(s.frame.get(), 0), "allocating a frame");
        s.scaler.reset(sws_getContext(size.width, size.height, AV_PIX_FMT_BGR24, size.width, size.height, c.pix_fmt,
                                      SWS_BICUBIC, nullptr, nullptr, nullptr));
        if (!s.scaler)
            throw std::runtime_error("no conversion from BGR to " + std::string(av_get_pix_fmt_name(c.pix_fmt)));
        if (h264) {
            const int* coefficients = sws_getCoefficients(SWS_CS_ITU601);
            sws_setColorspaceDetails(s.scaler.get(), coefficients, 1, coefficients, 0, 0, 1 << 16, 1 << 16);
        }
    } catch (const std::runtime_error& e) {
        s.fail(e);
    }
}

VideoEncoder::~VideoEncoder() = default;

long VideoEncoder::frames() const { return state_->frames; }

void VideoEncoder::write(const cv::Mat& bgr) {
    State& s = *state_;
    CV_Assert(bgr.type() == CV_8UC3 && bgr.size() == s.size);
    try {
        av::check(av_frame_make_writable(s.frame.get()), "encoding");
        if (s.padded_bgr.empty()) s.padded_bgr = av::paddedBgr(s.size);
        bgr.copyTo(s.padded_bgr(cv::Rect({}, s.size)));
        const uint8_t* planes[1] = {s.padded_bgr.data};
        const int strides[1] = {static_cast<int>(s.padded_bgr.step)};
        sws_scale(s.scaler.get(), planes, strides, 0, s.size.height, s.frame->data, s.frame->linesize);
        s.frame->pts = s.frames;
        s.encode(s.frame.get());
    } catch (const std::runtime_error& e) {
        s.fail(e);
    }
    ++s.frames;
    s.most_held = std::max(s.most_held, s.frames - s.packets);
    if (s.full.empty() && s.reserve->bytes() < reserveFor(s.size, s.frames) &&
        !s.reserve->grow(reserveFor(s.size, s.frames + kFramesPerStep)))
        s.full = "the disk is full";
    const auto in_file = static_cast<std::uintmax_t>(std::max(s.end, s.muxed_bytes));  // with what the muxer holds
    if (s.full.empty() && s.size_limit - std::min(s.size_limit, in_file) < s.finishingBytes())
        s.full = "the file size limit is reached (ulimit -f, " + std::to_string(s.size_limit >> 10) +
                 " KiB: the rest is kept to finish the file)";
    if (!s.full.empty()) throw DiskFullError(fileError(s.name, s.full).what());
}

void VideoEncoder::finish() {
    State& s = *state_;
    s.reserve->release();
    try {
        s.encode(nullptr);
        av::check(av_write_trailer(s.container.get()), "writing");
        avio_flush(s.io);
        if (s.io->error < 0) av::check(s.io->error, "writing");
    } catch (const std::runtime_error& e) {
        s.fail(e);
    }
    if (close(s.fd) != 0) {
        s.fd = -1;
        s.failed_errno = errno;
        s.fail(std::runtime_error("closing"));
    }
    s.fd = -1;
}

}  // namespace analogies
