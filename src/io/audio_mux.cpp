#include "io/audio_mux.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <utility>

#include "io/audio_transcoder.hpp"
#include "io/av_handles.hpp"
#include "io/image_io.hpp"
#include "io/partial_file.hpp"
#include "io/video_tags.hpp"

namespace analogies {
using av::check;
namespace {

constexpr AVCodecID kReencodedCodec = AV_CODEC_ID_AAC;  // FFmpeg's own encoder; .mp4, .mkv and .avi hold it

// FFmpeg's raw PCM codecs come first among its audio codecs, before the ADPCM ones.
bool isRawPcm(AVCodecID codec) { return codec >= AV_CODEC_ID_FIRST_AUDIO && codec < AV_CODEC_ID_ADPCM_IMA_QT; }

enum class Copying { Allowed, Refused };

// What a source stream of `codec` is written as: AV_CODEC_ID_NONE copies its packets.
AVCodecID targetCodec(AVCodecID codec, const AVOutputFormat& container, Copying copying) {
    if (avformat_query_codec(&container, codec, FF_COMPLIANCE_NORMAL) != 1) return kReencodedCodec;
    if (isRawPcm(codec) && avcodec_find_encoder(codec)) return codec;
    return copying == Copying::Allowed ? AV_CODEC_ID_NONE : kReencodedCodec;
}

av::Input openInput(const std::string& path) {
    AVFormatContext* opened = nullptr;
    check(avformat_open_input(&opened, path.c_str(), nullptr, nullptr), "opening it");
    av::Input input(opened);
    check(avformat_find_stream_info(opened, nullptr), "reading its streams");
    return input;
}

bool isAudio(const AVStream& stream) { return stream.codecpar->codec_type == AVMEDIA_TYPE_AUDIO; }

bool anyAudio(const AVFormatContext& file) {
    for (unsigned i = 0; i < file.nb_streams; ++i)
        if (isAudio(*file.streams[i])) return true;
    return false;
}

constexpr double kAviOffsetNoted_s = 0.02;  // below a frame at 50 fps: not heard as out of sync

// The start of the video stream the frames come from, in seconds.
double videoStartS(const AVFormatContext& file) {
    const int picture = pictureStream(file);
    if (picture < 0) return 0.0;
    const AVStream& stream = *file.streams[picture];
    return stream.start_time == AV_NOPTS_VALUE ? 0.0 : stream.start_time * av_q2d(stream.time_base);
}

int64_t timestampOf(const AVPacket& packet) { return packet.pts != AV_NOPTS_VALUE ? packet.pts : packet.dts; }

struct AudioStream {
    const AVStream* source;
    AVStream* out;
    std::unique_ptr<AudioTranscoder> transcoder;  // none: the packets are copied
    int64_t priming = 0;  // an encoder's lead-in before time 0, moved to 0 where the container has fixed frame slots
    bool copy_done = false;
    bool finished() const { return transcoder ? transcoder->finished() : copy_done; }
};

// The output file as it is written: the video's packets and the source's audio, in the order of
// their times.
class Mux {
public:
    // Throws std::runtime_error (the reason) where the output cannot be set up.
    Mux(AVFormatContext& source, const std::string& source_path, const std::string& video, const std::string& partial,
        double duration_s, Copying copying, std::vector<std::string>& notes);
    bool hasAudio() const { return !streams_.empty(); }
    // Opens the file and writes its header; false where the muxer refuses a codec as experimental.
    bool begin();
    void write();

private:
    void addAudio(int index, Copying copying);
    bool nextFrame(AVPacket& packet);
    bool nextAudio(AVPacket& packet);
    AudioTranscoder::PacketSink sinkFor(AudioStream& stream);
    void takeAudio(AVPacket& packet);
    void copyAudio(AVPacket& packet, AudioStream& stream);
    void send(AVPacket& packet);
    double audioTimeS(const AVPacket& packet) const;

    AVFormatContext& source_;
    const std::string &source_path_, &partial_;
    std::vector<std::string>& notes_;
    av::Input video_;
    av::Output out_;
    std::vector<AudioStream> streams_;
    std::vector<int> slot_;  // for each source stream, its place in streams_ or -1
    double video_start_s_, duration_s_;
    double audio_read_s_ = 0.0;  // how far the source's audio has been read
    bool audio_live_ = true;     // audio packets still come: the muxer interleaves
};

Mux::Mux(AVFormatContext& source, const std::string& source_path, const std::string& video, const std::string& partial,
         double duration_s, Copying copying, std::vector<std::string>& notes)
    : source_(source),
      source_path_(source_path),
      partial_(partial),
      notes_(notes),
      video_(openInput(video)),
      slot_(source.nb_streams, -1),
      video_start_s_(videoStartS(source)),
      duration_s_(duration_s) {
    AVFormatContext* out = nullptr;
    check(avformat_alloc_output_context2(&out, nullptr, nullptr, partial.c_str()), "choosing the container");
    out_.reset(out);
    out->flags |= AVFMT_FLAG_BITEXACT;  // as the video's own file: the same bytes from the same input
    if (video_->nb_streams == 0) throw std::runtime_error("the video written holds no stream");
    const AVStream& frames = *video_->streams[0];
    AVStream* stream = avformat_new_stream(out, nullptr);
    if (!stream) throw std::bad_alloc();
    check(avcodec_parameters_copy(stream->codecpar, frames.codecpar), "copying the video");
    stream->codecpar->codec_tag = 0;  // the container picks its own tag
    stream->time_base = frames.time_base;
    for (unsigned i = 0; i < source.nb_streams; ++i)
        if (isAudio(*source.streams[i])) addAudio(static_cast<int>(i), copying);
}

void Mux::addAudio(int index, Copying copying) {
    const AVStream& source = *source_.streams[index];
    // AVI has no start offset: audio that starts after the picture is heard from its start.
    const double late_s =
        source.start_time == AV_NOPTS_VALUE ? 0.0 : source.start_time * av_q2d(source.time_base) - video_start_s_;
    if (std::string(out_->oformat->name) == "avi" && late_s > kAviOffsetNoted_s) {
        char note[160];
        std::snprintf(note, sizeof note,
                      ": audio stream %d starts %.2f s after the picture and AVI holds no start offset: "
                      "it plays %.2f s early (.mkv or .mp4 keep it in sync)",
                      index, late_s, late_s);
        notes_.push_back(source_path_ + note);
    }
    const AVCodecID codec = targetCodec(source.codecpar->codec_id, *out_->oformat, copying);
    AudioStream audio{&source, nullptr, nullptr};
    if (codec != AV_CODEC_ID_NONE) {
        try {
            audio.transcoder =
                std::make_unique<AudioTranscoder>(source, codec, *out_->oformat, video_start_s_, duration_s_);
        } catch (const std::runtime_error& e) {
            const AVCodecID from = source.codecpar->codec_id;
            notes_.push_back(source_path_ + ": audio stream " + std::to_string(index) + " (" +
                             (from == AV_CODEC_ID_NONE ? "an unknown codec" : avcodec_get_name(from)) +
                             ") cannot be converted for " + out_->oformat->name + " (" + e.what() +
                             "): the video is written without it");
            return;
        }
    }
    audio.out = avformat_new_stream(out_.get(), nullptr);
    if (!audio.out) throw std::bad_alloc();
    if (audio.transcoder) {
        check(avcodec_parameters_from_context(audio.out->codecpar, &audio.transcoder->encoder()), "the audio encoder");
        audio.out->time_base = audio.transcoder->encoder().time_base;
    } else {
        check(avcodec_parameters_copy(audio.out->codecpar, source.codecpar), "copying the audio");
        audio.out->codecpar->codec_tag = 0;
        audio.out->time_base = source.time_base;
    }
    slot_[index] = static_cast<int>(streams_.size());
    streams_.push_back(std::move(audio));
}

bool Mux::begin() {
    check(avio_open(&out_->pb, partial_.c_str(), AVIO_FLAG_WRITE), "creating the file");
    const int ret = avformat_write_header(out_.get(), nullptr);
    if (ret == AVERROR_EXPERIMENTAL) return false;
    check(ret, "writing");
    return true;
}

void Mux::write() {
    const av::Packet frame(av_packet_alloc()), sound(av_packet_alloc());
    if (!frame || !sound) throw std::bad_alloc();
    const AVStream& frames = *video_->streams[0];
    bool frames_left = nextFrame(*frame), sound_left = nextAudio(*sound);
    while (frames_left || sound_left) {
        if (sound_left && (!frames_left || audioTimeS(*sound) <= timestampOf(*frame) * av_q2d(frames.time_base))) {
            takeAudio(*sound);
            sound_left = nextAudio(*sound);
            continue;
        }
        av_packet_rescale_ts(frame.get(), frames.time_base, out_->streams[0]->time_base);
        frame->stream_index = 0;
        frame->pos = -1;
        send(*frame);
        frames_left = nextFrame(*frame);
    }
    check(av_write_trailer(out_.get()), "writing");
    check(avio_closep(&out_->pb), "writing");
}

bool Mux::nextFrame(AVPacket& packet) {
    const int ret = av_read_frame(video_.get(), &packet);
    if (ret != AVERROR_EOF) check(ret, "reading the video written");
    return ret >= 0;
}

// The next packet of an audio stream that is still wanted; false once none is, after the
// transcoders are emptied.
bool Mux::nextAudio(AVPacket& packet) {
    bool wanted = false;
    for (const AudioStream& s : streams_) wanted = wanted || !s.finished();
    while (wanted) {
        const int ret = av_read_frame(&source_, &packet);
        if (ret < 0) {
            char problem[200];
            std::snprintf(problem, sizeof problem, ": the audio cannot be read past %.2f s (%s): it ends there",
                          audio_read_s_, av::errorText(ret).c_str());
            if (ret != AVERROR_EOF) notes_.push_back(source_path_ + problem);
            break;
        }
        // Streams that appear mid-file (MPEG-TS) have no slot: not among the audio kept.
        const int slot = packet.stream_index < static_cast<int>(slot_.size()) ? slot_[packet.stream_index] : -1;
        if (slot >= 0 && !streams_[slot].finished() && timestampOf(packet) != AV_NOPTS_VALUE) return true;
        av_packet_unref(&packet);
    }
    for (AudioStream& s : streams_)
        if (s.transcoder) s.transcoder->push(nullptr, sinkFor(s));
    check(av_interleaved_write_frame(out_.get(), nullptr), "writing");  // the rest of the video goes alone
    audio_live_ = false;
    return false;
}

void Mux::takeAudio(AVPacket& packet) {
    audio_read_s_ = std::max(audio_read_s_, audioTimeS(packet));
    AudioStream& stream = streams_[slot_[packet.stream_index]];
    if (!stream.transcoder) return copyAudio(packet, stream);
    stream.transcoder->push(&packet, sinkFor(stream));
    av_packet_unref(&packet);
}

AudioTranscoder::PacketSink Mux::sinkFor(AudioStream& stream) {
    return [this, &stream](AVPacket& encoded) {
        av_packet_rescale_ts(&encoded, stream.transcoder->encoder().time_base, stream.out->time_base);
        // AVI holds no time before 0: its muxer would move every stream by the lead-in, and the
        // frames, rounded to their slots, would no longer be evenly spaced.
        const bool fixed_slots = !(out_->oformat->flags & (AVFMT_TS_NEGATIVE | AVFMT_VARIABLE_FPS));
        if (fixed_slots && encoded.pts != AV_NOPTS_VALUE && encoded.pts + stream.priming < 0)
            stream.priming = -encoded.pts;
        if (encoded.pts != AV_NOPTS_VALUE) encoded.pts += stream.priming;
        if (encoded.dts != AV_NOPTS_VALUE) encoded.dts += stream.priming;
        encoded.stream_index = stream.out->index;
        send(encoded);
    };
}

// A packet is kept where more than half of it lies within the frames' time.
void Mux::copyAudio(AVPacket& packet, AudioStream& stream) {
    const AVRational time_base = stream.source->time_base;
    const double middle_s = audioTimeS(packet) + 0.5 * packet.duration * av_q2d(time_base);
    if (middle_s >= duration_s_) stream.copy_done = true;
    if (middle_s < 0.0 || middle_s >= duration_s_) return av_packet_unref(&packet);
    const int64_t start = std::llround(video_start_s_ / av_q2d(time_base));
    if (packet.pts != AV_NOPTS_VALUE) packet.pts -= start;
    if (packet.dts != AV_NOPTS_VALUE) packet.dts -= start;
    av_packet_rescale_ts(&packet, time_base, stream.out->time_base);
    packet.stream_index = stream.out->index;
    packet.pos = -1;
    send(packet);
}

void Mux::send(AVPacket& packet) {
    if (audio_live_) {
        check(av_interleaved_write_frame(out_.get(), &packet), "writing");
        return;
    }
    const int ret = av_write_frame(out_.get(), &packet);
    av_packet_unref(&packet);
    check(ret, "writing");
}

double Mux::audioTimeS(const AVPacket& packet) const {
    return timestampOf(packet) * av_q2d(source_.streams[packet.stream_index]->time_base) - video_start_s_;
}

// A Mux with its header written; none where no audio is left to add. avformat_query_codec answers
// from the container's table of codecs, and the muxer may still refuse one as experimental (FLAC
// in .mp4, in FFmpeg 5.1): every stream is encoded then.
std::unique_ptr<Mux> startMux(AVFormatContext& source, const std::string& source_path, const std::string& video,
                              const std::string& partial, double duration_s, std::vector<std::string>& notes) {
    for (const Copying copying : {Copying::Allowed, Copying::Refused}) {
        notes.clear();
        auto mux = std::make_unique<Mux>(source, source_path, video, partial, duration_s, copying, notes);
        if (!mux->hasAudio()) return nullptr;
        if (mux->begin()) return mux;
    }
    throw std::runtime_error("writing: the muxer refuses the audio as experimental");
}

}  // namespace

MuxedAudio muxAudio(const std::string& video, const std::string& source, double duration_s, const std::string& output) {
    MuxedAudio result;
    av::Input input;
    try {
        input = openInput(source);
    } catch (const std::runtime_error& e) {
        result.notes.push_back(source + ": its audio cannot be read (" + e.what() +
                               "): the video is written without it");
        return result;
    }
    if (!anyAudio(*input)) return result;
    const std::string partial = createPartialFile(output);
    try {
        if (const std::unique_ptr<Mux> mux = startMux(*input, source, video, partial, duration_s, result.notes)) {
            mux->write();
            result.path = partial;
        }
    } catch (const std::runtime_error& e) {
        std::error_code ec;
        std::filesystem::remove(partial, ec);
        throw IoError(output + ": the audio could not be added (" + e.what() + ")");
    }
    if (result.path.empty()) {
        std::error_code ec;
        std::filesystem::remove(partial, ec);
    }
    return result;
}

}  // namespace analogies
