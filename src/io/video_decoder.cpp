#include "io/video_decoder.hpp"

#include <cmath>
#include <opencv2/core.hpp>

#include "io/av_handles.hpp"
#include "io/image_io.hpp"

extern "C" {
#include <libavutil/display.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace analogies {
namespace {

// A damaged stretch fails some reads and then the file reads again; at a real read error every
// read fails, and these tries cost nothing.
constexpr int kFailedReadsBeforeEnd = 64;

// The turn, in quarters clockwise, that shows the stream upright.
int quarterTurns(const AVStream& stream) {
    const uint8_t* matrix = av_stream_get_side_data(&stream, AV_PKT_DATA_DISPLAYMATRIX, nullptr);
    if (!matrix) return 0;
    const double counter_clockwise_deg = av_display_rotation_get(reinterpret_cast<const int32_t*>(matrix));
    if (std::isnan(counter_clockwise_deg)) return 0;
    return ((-static_cast<int>(std::lround(counter_clockwise_deg / 90.0))) % 4 + 4) % 4;
}

double seconds(int64_t ticks, AVRational time_base) { return static_cast<double>(ticks) * av_q2d(time_base); }

}  // namespace

struct VideoDecoder::State {
    av::Input input;
    av::Codec codec;
    av::Packet packet{av_packet_alloc()};
    av::Frame picture{av_frame_alloc()};
    av::Scaler scaler;
    std::string path;
    AVStream* stream = nullptr;
    VideoFile file;
    int quarter_turns = 0;
    bool draining = false;
    int failed_reads = 0;
    int undecoded_packets = 0;
    double timestamp_ms = 0.0;

    void toBgr(const AVFrame& frame, cv::Mat& bgr) {
        scaler.reset(sws_getCachedContext(scaler.release(), frame.width, frame.height,
                                          static_cast<AVPixelFormat>(frame.format), frame.width, frame.height,
                                          AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr, nullptr));
        if (!scaler)
            throw fileError(path, std::string("its pixel format (") +
                                      av_get_pix_fmt_name(static_cast<AVPixelFormat>(frame.format)) +
                                      ") cannot be converted to BGR");
        const cv::Size size(frame.width, frame.height);
        cv::Mat padded = av::paddedBgr(size);
        uint8_t* planes[4] = {padded.data, nullptr, nullptr, nullptr};
        int steps[4] = {static_cast<int>(padded.step), 0, 0, 0};
        sws_scale(scaler.get(), frame.data, frame.linesize, 0, frame.height, planes, steps);
        const cv::Mat upright = padded(cv::Rect({}, size));  // copied out below: the frame alone
        static constexpr cv::RotateFlags kTurns[] = {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_180,
                                                     cv::ROTATE_90_COUNTERCLOCKWISE};
        if (quarter_turns == 0)
            bgr = upright.clone();
        else
            cv::rotate(upright, bgr, kTurns[quarter_turns - 1]);
    }

    // Feeds the decoder the stream's next packet, or the end of the stream; false once it has had that.
    bool feed() {
        if (draining) return false;
        for (;;) {
            const int read = av_read_frame(input.get(), packet.get());
            if (read == AVERROR_EOF || (read < 0 && ++failed_reads >= kFailedReadsBeforeEnd)) {
                draining = true;
                avcodec_send_packet(codec.get(), nullptr);
                return true;
            }
            if (read < 0) continue;
            failed_reads = 0;
            const bool ours = packet->stream_index == stream->index;
            const int sent = ours ? avcodec_send_packet(codec.get(), packet.get()) : 0;
            av_packet_unref(packet.get());
            if (sent < 0 && sent != AVERROR(EAGAIN)) ++undecoded_packets;
            if (ours) return true;
        }
    }
};

VideoDecoder::VideoDecoder(const std::string& path) : state_(std::make_unique<State>()) {
    av::quietLogs();
    State& s = *state_;
    s.path = path;
    AVFormatContext* opened = nullptr;
    if (avformat_open_input(&opened, path.c_str(), nullptr, nullptr) < 0)
        throw fileError(path, "not a video that can be decoded");
    s.input.reset(opened);
    if (avformat_find_stream_info(opened, nullptr) < 0) throw fileError(path, "not a video that can be decoded");
    const int picture = pictureStream(*opened);
    s.file = describeVideoFile(*opened, picture);
    if (s.file.cover_art_only) throw fileError(path, "not a video that can be decoded (audio with a cover picture)");
    if (picture < 0) throw fileError(path, "not a video that can be decoded (it holds no video stream)");
    s.stream = opened->streams[picture];
    for (unsigned i = 0; i < opened->nb_streams; ++i)
        if (static_cast<int>(i) != picture) opened->streams[i]->discard = AVDISCARD_ALL;

    const AVCodec* decoder = avcodec_find_decoder(s.stream->codecpar->codec_id);
    if (!decoder)
        throw fileError(path, std::string("not a video that can be decoded (no decoder for ") +
                                  avcodec_get_name(s.stream->codecpar->codec_id) + ")");
    s.codec.reset(avcodec_alloc_context3(decoder));
    if (!s.codec || avcodec_parameters_to_context(s.codec.get(), s.stream->codecpar) < 0)
        throw fileError(path, "not a video that can be decoded");
    s.codec->thread_count = 0;  // as many as FFmpeg finds cores; its output is the same for any count
    s.codec->pkt_timebase = s.stream->time_base;
    if (avcodec_open2(s.codec.get(), decoder, nullptr) < 0)
        throw fileError(path,
                        std::string("not a video that can be decoded (its ") + decoder->name + " decoder refuses it)");
    s.quarter_turns = quarterTurns(*s.stream);
    VideoTags& tags = s.file.tags;
    if (s.quarter_turns % 2 == 1 && tags.sar_num > 0) std::swap(tags.sar_num, tags.sar_den);
}

VideoDecoder::~VideoDecoder() = default;

bool VideoDecoder::read(cv::Mat& bgr) {
    State& s = *state_;
    for (;;) {
        const int received = avcodec_receive_frame(s.codec.get(), s.picture.get());
        if (received == 0) {
            const int64_t start = s.stream->start_time == AV_NOPTS_VALUE ? 0 : s.stream->start_time;
            const int64_t due = s.picture->best_effort_timestamp;
            s.timestamp_ms = due == AV_NOPTS_VALUE ? 0.0 : 1000.0 * seconds(due - start, s.stream->time_base);
            s.toBgr(*s.picture, bgr);
            av_frame_unref(s.picture.get());
            return true;
        }
        if (received == AVERROR_EOF) return false;
        if (received != AVERROR(EAGAIN)) ++s.undecoded_packets;
        if (!s.feed()) return false;
    }
}

const VideoFile& VideoDecoder::file() const { return state_->file; }

double VideoDecoder::fps() const {
    const State& s = *state_;
    const double mean = av_q2d(s.stream->avg_frame_rate);
    if (mean > 0.0) return mean;
    const double guessed = av_q2d(av_guess_frame_rate(s.input.get(), s.stream, nullptr));
    return guessed > 0.0 ? guessed : 0.0;
}

int VideoDecoder::claimedFrames() const {
    const State& s = *state_;
    if (s.file.counted_frames > 0) return s.file.counted_frames;
    double duration_s = s.input->duration > 0 ? seconds(s.input->duration, AV_TIME_BASE_Q) : 0.0;
    if (duration_s <= 0.0 && s.stream->duration > 0) duration_s = seconds(s.stream->duration, s.stream->time_base);
    const double frames = std::floor(duration_s * fps() + 0.5);
    return frames > 0.0 && frames < 1e9 ? static_cast<int>(frames) : 0;
}

double VideoDecoder::timestampMs() const { return state_->timestamp_ms; }

int VideoDecoder::takeUndecodedPackets() {
    const int undecoded = state_->undecoded_packets;
    state_->undecoded_packets = 0;
    return undecoded;
}

}  // namespace analogies
