// One audio stream decoded, resampled and encoded again: for a container that cannot hold its
// codec as it is (pcm_u8 into .mp4 becomes AAC), and for raw PCM, encoded again as itself so that
// the cut falls on a sample rather than at the end of a packet up to a second long. Keeps the
// samples from the video's start to `end_s` after it.
#pragma once
#include <cstdint>
#include <functional>

#include "io/av_handles.hpp"

namespace analogies {

class AudioTranscoder {
public:
    using PacketSink = std::function<void(AVPacket&)>;

    // `video_start_s`: where the video starts on the source's clock. Throws std::runtime_error
    // (the reason) where the stream's decoder or the encoder for `codec` cannot be opened.
    AudioTranscoder(const AVStream& source, AVCodecID codec, const AVOutputFormat& container, double video_start_s,
                    double end_s);

    const AVCodecContext& encoder() const { return *encoder_; }
    // A packet of the source stream, or nullptr at its end; the packets encoded go to `sink`, in
    // the encoder's time base. A packet that does not decode is left out (a damaged stretch).
    // Throws std::runtime_error where resampling or encoding fails.
    void push(const AVPacket* packet, const PacketSink& sink);
    // Every sample up to end_s is encoded: the rest of the source is not needed.
    bool finished() const { return started_ && next_sample_ >= end_sample_; }

private:
    void take(AVFrame& decoded, const PacketSink& sink);
    void keepSamples(bool last, const PacketSink& sink);
    void encode(int samples, const PacketSink& sink);
    void send(const AVFrame* frame, const PacketSink& sink);

    av::Codec decoder_, encoder_;
    av::Resampler resampler_;
    av::Fifo fifo_;
    av::Frame decoded_, resampled_, chunk_;
    av::Packet encoded_;
    AVRational source_time_base_;
    double video_start_s_;
    int chunk_samples_ = 0;    // the encoder's frame size
    int64_t end_sample_ = 0;   // output samples from the video's start
    int64_t next_sample_ = 0;  // the FIFO's first sample, counted the same way
    bool started_ = false;
};

}  // namespace analogies
