#include "io/audio_transcoder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

extern "C" {
#include <libavutil/channel_layout.h>
}

namespace analogies {
using av::check;
namespace {

constexpr int64_t kBitRate = 128000;  // for a lossy encoder (AAC): transparent for speech and most music
constexpr int kPcmChunkSamples = 1024;  // PCM encoders take frames of any size

// The lowest rate the encoder takes at or above `rate` (AAC has no 11024 Hz: 11025), else its highest.
int supportedRate(const AVCodec& codec, int rate) {
    if (!codec.supported_samplerates) return rate;
    int above = 0, highest = 0;
    for (const int* r = codec.supported_samplerates; *r; ++r) {
        if (*r >= rate && (above == 0 || *r < above)) above = *r;
        highest = std::max(highest, *r);
    }
    return above ? above : highest;
}

// Channels without an order (some AVI and WAV headers) as FFmpeg's usual layout for their count.
void giveOrder(AVChannelLayout& layout) {
    if (layout.order != AV_CHANNEL_ORDER_UNSPEC) return;
    const int channels = layout.nb_channels;
    av_channel_layout_uninit(&layout);
    av_channel_layout_default(&layout, channels);
}

void describe(AVFrame& frame, const AVCodecContext& encoder) {
    frame.format = encoder.sample_fmt;
    frame.sample_rate = encoder.sample_rate;
    av_channel_layout_copy(&frame.ch_layout, &encoder.ch_layout);
}

}  // namespace

AudioTranscoder::AudioTranscoder(const AVStream& source, AVCodecID codec, const AVOutputFormat& container,
                                 double video_start_s, double end_s)
    : resampler_(swr_alloc()), decoded_(av_frame_alloc()), resampled_(av_frame_alloc()), chunk_(av_frame_alloc()),
      encoded_(av_packet_alloc()), source_time_base_(source.time_base), video_start_s_(video_start_s) {
    if (!resampler_ || !decoded_ || !resampled_ || !chunk_ || !encoded_) throw std::bad_alloc();
    const AVCodec* decoder = avcodec_find_decoder(source.codecpar->codec_id);
    if (!decoder) throw std::runtime_error("FFmpeg has no decoder for it");
    decoder_.reset(avcodec_alloc_context3(decoder));
    if (!decoder_) throw std::bad_alloc();
    check(avcodec_parameters_to_context(decoder_.get(), source.codecpar), "its parameters");
    decoder_->pkt_timebase = source.time_base;
    check(avcodec_open2(decoder_.get(), decoder, nullptr), "its decoder");

    const AVCodec* encoder = avcodec_find_encoder(codec);
    if (!encoder) throw std::runtime_error(std::string("FFmpeg has no ") + avcodec_get_name(codec) + " encoder");
    encoder_.reset(avcodec_alloc_context3(encoder));
    if (!encoder_) throw std::bad_alloc();
    encoder_->sample_fmt = encoder->sample_fmts ? encoder->sample_fmts[0] : decoder_->sample_fmt;
    encoder_->sample_rate = supportedRate(*encoder, decoder_->sample_rate);
    check(av_channel_layout_copy(&encoder_->ch_layout, &decoder_->ch_layout), "its channels");
    giveOrder(encoder_->ch_layout);
    encoder_->time_base = {1, encoder_->sample_rate};
    encoder_->bit_rate = kBitRate;
    if (container.flags & AVFMT_GLOBALHEADER) encoder_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    check(avcodec_open2(encoder_.get(), encoder, nullptr), std::string("the ") + encoder->name + " encoder");
    chunk_samples_ = encoder_->frame_size > 0 ? encoder_->frame_size : kPcmChunkSamples;
    fifo_.reset(av_audio_fifo_alloc(encoder_->sample_fmt, encoder_->ch_layout.nb_channels, chunk_samples_));
    if (!fifo_) throw std::bad_alloc();
    end_sample_ = std::llround(end_s * encoder_->sample_rate);
}

void AudioTranscoder::push(const AVPacket* packet, const PacketSink& sink) {
    if (packet && avcodec_send_packet(decoder_.get(), packet) < 0) return;
    if (!packet && !finished()) avcodec_send_packet(decoder_.get(), nullptr);
    while (!finished() && avcodec_receive_frame(decoder_.get(), decoded_.get()) == 0) {
        take(*decoded_, sink);
        av_frame_unref(decoded_.get());
    }
    if (packet) return;
    if (started_ && !finished()) {  // what the resampler still holds
        av_frame_unref(resampled_.get());
        describe(*resampled_, *encoder_);
        check(swr_convert_frame(resampler_.get(), resampled_.get(), nullptr), "resampling");
        check(av_audio_fifo_write(fifo_.get(), reinterpret_cast<void**>(resampled_->extended_data),
                                  resampled_->nb_samples), "buffering");
        keepSamples(true, sink);
    }
    send(nullptr, sink);
}

void AudioTranscoder::take(AVFrame& decoded, const PacketSink& sink) {
    if (!started_) {
        // Later frames follow on without a gap: a resampler's output has no timestamps of its own.
        const int64_t pts = decoded.best_effort_timestamp;
        const double at_s = (pts == AV_NOPTS_VALUE ? 0.0 : pts * av_q2d(source_time_base_)) - video_start_s_;
        next_sample_ = std::llround(at_s * encoder_->sample_rate);
        started_ = true;
    }
    giveOrder(decoded.ch_layout);
    av_frame_unref(resampled_.get());
    describe(*resampled_, *encoder_);
    int ret = swr_convert_frame(resampler_.get(), resampled_.get(), &decoded);
    if (ret == AVERROR_INPUT_CHANGED) {  // the source changed its rate or channels midway
        swr_close(resampler_.get());
        ret = swr_convert_frame(resampler_.get(), resampled_.get(), &decoded);
    }
    check(ret, "resampling");
    check(av_audio_fifo_write(fifo_.get(), reinterpret_cast<void**>(resampled_->extended_data),
                              resampled_->nb_samples), "buffering");
    keepSamples(false, sink);
}

// Drops what comes before the video's start, encodes whole frames up to end_sample_ (and at the
// `last`, what is left).
void AudioTranscoder::keepSamples(bool last, const PacketSink& sink) {
    if (next_sample_ < 0) {
        const int early = static_cast<int>(std::min<int64_t>(-next_sample_, av_audio_fifo_size(fifo_.get())));
        av_audio_fifo_drain(fifo_.get(), early);
        next_sample_ += early;
    }
    if (next_sample_ < 0) return;
    while (!finished()) {
        const int buffered = av_audio_fifo_size(fifo_.get());
        if (buffered == 0 || (buffered < chunk_samples_ && !last)) return;
        encode(static_cast<int>(std::min<int64_t>({chunk_samples_, buffered, end_sample_ - next_sample_})), sink);
    }
}

void AudioTranscoder::encode(int samples, const PacketSink& sink) {
    av_frame_unref(chunk_.get());
    describe(*chunk_, *encoder_);
    chunk_->nb_samples = samples;
    check(av_frame_get_buffer(chunk_.get(), 0), "buffering");
    av_audio_fifo_read(fifo_.get(), reinterpret_cast<void**>(chunk_->extended_data), samples);
    chunk_->pts = next_sample_;
    next_sample_ += samples;
    send(chunk_.get(), sink);
}

// A frame to the encoder (nullptr: the end), and every packet it has ready to the sink.
void AudioTranscoder::send(const AVFrame* frame, const PacketSink& sink) {
    check(avcodec_send_frame(encoder_.get(), frame), "encoding");
    int ret;
    while ((ret = avcodec_receive_packet(encoder_.get(), encoded_.get())) == 0) {
        sink(*encoded_);
        av_packet_unref(encoded_.get());
    }
    if (ret != AVERROR(EAGAIN) && ret != AVERROR_EOF) check(ret, "encoding");
}

}  // namespace analogies
