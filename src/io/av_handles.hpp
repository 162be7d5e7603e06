// Owning handles for the C objects of FFmpeg's libraries (libavformat, libavcodec, libavutil,
// libswresample, libswscale), and FFmpeg's error codes as text.
#pragma once
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/audio_fifo.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

namespace analogies::av {

struct InputCloser {
    void operator()(AVFormatContext* c) const { avformat_close_input(&c); }
};
// An output's file is closed with it (a failed write leaves it to the caller to remove).
struct OutputCloser {
    void operator()(AVFormatContext* c) const {
        if (c->pb) avio_closep(&c->pb);
        avformat_free_context(c);
    }
};
struct CodecFreer {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct PacketFreer {
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct FrameFreer {
    void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct ResamplerFreer {
    void operator()(SwrContext* s) const { swr_free(&s); }
};
struct ScalerFreer {
    void operator()(SwsContext* s) const { sws_freeContext(s); }
};
struct FifoFreer {
    void operator()(AVAudioFifo* f) const { av_audio_fifo_free(f); }
};

using Input = std::unique_ptr<AVFormatContext, InputCloser>;
using Output = std::unique_ptr<AVFormatContext, OutputCloser>;
using Codec = std::unique_ptr<AVCodecContext, CodecFreer>;
using Packet = std::unique_ptr<AVPacket, PacketFreer>;
using Frame = std::unique_ptr<AVFrame, FrameFreer>;
using Resampler = std::unique_ptr<SwrContext, ResamplerFreer>;
using Scaler = std::unique_ptr<SwsContext, ScalerFreer>;
using Fifo = std::unique_ptr<AVAudioFifo, FifoFreer>;

// Room for a BGR picture that swscale writes or reads. Its vector code moves whole blocks of
// pixels, past a row's last pixel where the width is no multiple of the block (decoding a 200x150
// clip overran the heap), so the rows are padded to kRowBlock_px and a spare row follows; the
// picture itself is the top-left `size` of it.
constexpr int kRowBlock_px = 64;
inline cv::Mat paddedBgr(cv::Size size) {
    return cv::Mat(size.height + 1, (size.width + kRowBlock_px - 1) / kRowBlock_px * kRowBlock_px, CV_8UC3);
}

// FFmpeg's own log lines ("moov atom not found") would follow our one-line errors and say
// nothing they do not. Process-wide: FFmpeg has no other.
inline void quietLogs() { av_log_set_level(AV_LOG_PANIC); }

inline std::string errorText(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

// Throws std::runtime_error("`what`: FFmpeg's reason") where `code` is an error.
inline void check(int code, const std::string& what) {
    if (code < 0) throw std::runtime_error(what + ": " + errorText(code));
}

}  // namespace analogies::av
