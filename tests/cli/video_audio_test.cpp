// `analogies video` keeps the input's audio: every stream, in sync, cut to the frames written;
// copied where the output's container holds the codec, encoded again where it does not.
#include <gtest/gtest.h>

#include <regex>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/cli_runner.hpp"
#include "support/media_probe.hpp"
#include "support/test_data.hpp"

namespace analogies {
namespace {
namespace fs = std::filesystem;

class VideoAudio : public test::TempFolderTest {
protected:
    // A clip of tests/data/debian through `analogies video` at 64x48.
    test::Outcome stylize(const std::string& clip, const std::string& output, const std::string& options = "") {
        return test::runCli("video --style oil -i " + test::dataPath("video/" + clip) + " -o " + path(output) +
                            " --size 64x48 " + options);
    }

    // A clip made by ffmpeg from its lavfi sources (`inputs`), written with `codecs`.
    void make(const std::string& name, const std::string& inputs, const std::string& codecs) {
        ASSERT_EQ(test::runShell("ffmpeg -v error -y " + inputs + " " + codecs + " " + path(name)).exit_code, 0)
            << "ffmpeg could not make " << name;
    }
};

TEST_F(VideoAudio, AacIsCopiedIntoMp4AndMkvAndCutToTheFrames) {
    // realshort.mp4: 36 frames, 1.17 s of AAC
    for (const std::string out : {"out.mp4", "out.mkv"}) {
        const test::Outcome r = stylize("realshort.mp4", out, "--frames 20");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const double frame_s = 1499 / 45000.0;
        EXPECT_NEAR(test::expectAudioInSync(path(out), {"aac"}), 20 * frame_s, frame_s);
    }
    EXPECT_TRUE(partialFiles().empty());
}

// box.mp4's audio is MPEG-1 Layer II; .mp4's tag for MPEG-1 audio does not say the layer, and
// ffprobe reads it as mp2 or mp3 from the packets it looks at.
TEST_F(VideoAudio, MpegAudioOfALongClipIsCutToTheFramesKept) {
    // box.mp4: 15.2 s, its audio from 0.067 s on
    for (const std::string out : {"out.mp4", "out.mkv"}) {
        const test::Outcome r = stylize("box.mp4", out, "--frames 15");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const double frame_s = 1001 / 30000.0;
        EXPECT_NEAR(test::expectAudioInSync(path(out), {"mp2|mp3"}, 0.067), 15 * frame_s, frame_s);
    }
}

TEST_F(VideoAudio, PcmIsEncodedAsAacForMp4AndKeptForMkvCutAtTheSample) {
    // kphotoalbum_movie.avi: pcm_u8 at 11024 Hz in packets of a second
    for (const auto& [out, codec] : {std::pair<std::string, std::string>{"out.mp4", "aac"}, {"out.mkv", "pcm_u8"}}) {
        const test::Outcome r = stylize("kphotoalbum_movie.avi", out, "--frames 20");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NEAR(test::expectAudioInSync(path(out), {codec}), 20 / 15.0, 1 / 15.0);
    }
}

// At 187 fps a frame (5 ms) is shorter than an MP3 packet (24 ms): a copied stream ends at the
// packet boundary nearest the last frame's end.
TEST_F(VideoAudio, Mp3InAnAviIsCopiedAndCutAtTheNearestPacket) {
    const test::Outcome r = stylize("balle1-vp9.avi", "out.mkv", "--frames 20");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    test::expectAudioInSync(path("out.mkv"), {"mp3"}, 0.0, 0.012);
}

TEST_F(VideoAudio, NoAudioLeavesItOut) {
    const test::Outcome r = stylize("realshort.mp4", "out.mp4", "--frames 10 --no-audio");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::vector<test::ProbedStream> streams = test::probeStreams(path("out.mp4"));
    EXPECT_EQ(test::streamsOf(streams, "video").size(), 1u);
    EXPECT_TRUE(test::streamsOf(streams, "audio").empty());
}

// The FLAC stream: avformat_query_codec says .mp4 holds it, but FFmpeg 5.1's muxer refuses it as
// experimental, and every stream is encoded as AAC then.
TEST_F(VideoAudio, EveryStreamOfAudioLongerThanTheVideoIsCutToIt) {
    make("long.mkv",
         "-f lavfi -i testsrc=size=64x48:rate=10:duration=1 -f lavfi -i sine=duration=3 "
         "-f lavfi -i sine=frequency=880:duration=2:sample_rate=8000 -f lavfi -i sine=frequency=220:duration=2",
         "-map 0 -map 1 -map 2 -map 3 -c:v ffv1 -c:a:0 aac -c:a:1 pcm_s16le -c:a:2 flac");
    const std::string input = path("long.mkv");
    const test::Outcome mp4 = test::runCli("video --style oil -i " + input + " -o " + path("out.mp4"));
    ASSERT_EQ(mp4.exit_code, 0) << mp4.output;
    EXPECT_NEAR(test::expectAudioInSync(path("out.mp4"), {"aac", "aac", "aac"}), 1.0, 0.1);
    const test::Outcome avi = test::runCli("video --style oil -i " + input + " -o " + path("out.avi"));
    ASSERT_EQ(avi.exit_code, 0) << avi.output;
    EXPECT_NEAR(test::expectAudioInSync(path("out.avi"), {"aac", "pcm_s16le", "flac"}), 1.0, 0.1);
}

// AVI holds no start offset: audio that starts a second after the picture is kept and said to
// play early there; .mkv keeps the offset and says nothing.
TEST_F(VideoAudio, LateAudioInAnAviIsSaidToPlayEarly) {
    make("late.mp4", "-f lavfi -i testsrc=size=64x48:rate=25:duration=2 -itsoffset 1 -f lavfi -i sine=duration=1",
         "-map 0:v -map 1:a -c:v libx264 -c:a aac");
    const test::Outcome avi = test::runCli("video --style oil -i " + path("late.mp4") + " -o " + path("late.avi"));
    ASSERT_EQ(avi.exit_code, 0) << avi.output;
    EXPECT_TRUE(std::regex_search(avi.output, std::regex("late\\.mp4: audio stream 1 starts 0\\.9[0-9] s after the picture "
                                                         "and AVI holds no start offset")))
        << avi.output;
    const test::Outcome mkv = test::runCli("video --style oil -i " + path("late.mp4") + " -o " + path("late.mkv"));
    ASSERT_EQ(mkv.exit_code, 0) << mkv.output;
    EXPECT_EQ(mkv.output.find("start offset"), std::string::npos) << mkv.output;
}

TEST_F(VideoAudio, AY4mHasNoAudioAndNothingIsSaid) {
    make("in.y4m", "-f lavfi -i testsrc=size=64x48:rate=10:duration=0.5", "-pix_fmt yuv420p");
    const test::Outcome r = test::runCli("video --style oil -i " + path("in.y4m") + " -o " + path("out.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("audio"), std::string::npos) << r.output;
    EXPECT_TRUE(test::streamsOf(test::probeStreams(path("out.mkv")), "audio").empty());
}

// An AVI whose audio stream names a codec FFmpeg does not know (WAVE format 0x3131).
TEST_F(VideoAudio, AudioThatCannotBeDecodedIsNamedAndTheVideoWrittenWithoutIt) {
    make("pcm.avi", "-f lavfi -i testsrc=size=64x48:rate=10:duration=0.5 -f lavfi -i sine=duration=0.5",
         "-c:v mjpeg -c:a pcm_u8");
    std::string bytes;
    {
        std::ifstream in(path("pcm.avi"), std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const size_t format = bytes.find("strf", bytes.find("auds")) + 8;
    ASSERT_LT(format, bytes.size());
    bytes[format] = bytes[format + 1] = '1';
    std::ofstream(path("unknown.avi"), std::ios::binary) << bytes;

    const test::Outcome r = test::runCli("video --style oil -i " + path("unknown.avi") + " -o " + path("out.mp4"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(path("unknown.avi") + ": audio stream 1 (an unknown codec) cannot be converted for mp4 "
                            "(FFmpeg has no decoder for it): the video is written without it\n"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(test::countFrames(path("out.mp4")), 5);
    EXPECT_TRUE(test::streamsOf(test::probeStreams(path("out.mp4")), "audio").empty());
}

// What an output leaves out of its input is said, a line a stream; --no-audio says it for audio.
TEST_F(VideoAudio, StreamsAnOutputLeavesOutAreSaid) {
    std::ofstream(path("subs.srt")) << "1\n00:00:00,000 --> 00:00:00,400\nhello\n";
    make("in.mkv", "-f lavfi -i testsrc=size=64x48:rate=10:duration=0.5 -f lavfi -i sine=duration=0.5 -i " + path("subs.srt"),
         "-map 0 -map 1 -map 2 -c:v ffv1 -c:a aac -c:s srt");
    for (const std::string out : {"out.y4m", "out/%03d.png"}) {
        fs::create_directories(path("out"));
        const test::Outcome r = test::runCli("video --style oil --independent -i " + path("in.mkv") + " -o " + path(out));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_NE(r.output.find(path("in.mkv") + ": audio stream 1 (aac) is left out: this output holds no audio"),
                  std::string::npos)
            << r.output;
    }
    const test::Outcome mkv = test::runCli("video --style oil --independent -i " + path("in.mkv") + " -o " + path("out.mkv"));
    ASSERT_EQ(mkv.exit_code, 0) << mkv.output;
    EXPECT_NE(mkv.output.find(path("in.mkv") + ": subtitle stream 2 (subrip) is left out: outputs hold video and audio only"),
              std::string::npos)
        << mkv.output;
    EXPECT_EQ(mkv.output.find("audio stream 1"), std::string::npos) << mkv.output;
    const test::Outcome silent =
        test::runCli("video --style oil --independent --no-audio -i " + path("in.mkv") + " -o " + path("silent.y4m"));
    ASSERT_EQ(silent.exit_code, 0) << silent.output;
    EXPECT_EQ(silent.output.find("audio stream 1"), std::string::npos) << silent.output;
}

// A file FFmpeg made whole, with audio a little longer than the picture: Matroska's frame count
// is an estimate from the duration, and no sign of damage.
TEST_F(VideoAudio, AWholeMkvWithLongerAudioIsNotCalledDamaged) {
    make("long.mkv", "-f lavfi -i testsrc=size=64x48:rate=25:duration=1 -f lavfi -i sine=duration=1.06",
         "-c:v ffv1 -c:a aac");
    const test::Outcome r = test::runCli("video --style oil --independent -i " + path("long.mkv") + " -o " + path("out.mkv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("25 frames"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("damaged"), std::string::npos) << r.output;
}

// Audio with a cover picture is no video, as audio alone is not.
TEST_F(VideoAudio, AudioWithACoverPictureIsNoVideo) {
    make("cover.mp3", "-f lavfi -i sine=duration=0.5 -f lavfi -i testsrc=size=64x64:duration=0.1",
         "-map 0 -map 1 -frames:v 1 -c:a libmp3lame -c:v mjpeg -disposition:v attached_pic -shortest");
    const test::Outcome r = test::runCli("video --style oil -i " + path("cover.mp3") + " -o " + path("out.mkv"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(path("cover.mp3") + ": not a video that can be decoded"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.mkv")));
}

// Opus and ALAC are encoded again as AAC for AVI, whose encoder starts before time 0: the frames
// still come one slot apart, none shown twice.
TEST_F(VideoAudio, AnAviWithAudioEncodedAgainKeepsItsFramesEvenlySpaced) {
    for (const std::string codec : {"libopus", "alac"}) {
        make(codec + ".mkv", "-f lavfi -i testsrc=size=64x48:rate=25:duration=1 -f lavfi -i sine=sample_rate=48000:duration=1",
             "-c:v ffv1 -c:a " + codec);
        const test::Outcome r =
            test::runCli("video --style oil --independent -i " + path(codec + ".mkv") + " -o " + path(codec + ".avi"));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const test::Outcome times = test::runShell("ffprobe -v error -select_streams v:0 -show_entries packet=pts -of csv=p=0 " +
                                                   path(codec + ".avi"));
        std::istringstream lines(times.output);
        std::vector<long> slots;
        for (long slot = 0; lines >> slot;) slots.push_back(slot);
        ASSERT_EQ(slots.size(), 25u) << times.output;
        for (size_t i = 0; i < slots.size(); ++i) EXPECT_EQ(slots[i], static_cast<long>(i)) << codec << ": " << times.output;
        test::expectAudioInSync(path(codec + ".avi"), {"aac"});
    }
}

// A file size limit that the video fits under, with the room it keeps to be finished, and the
// copy with audio (384 kB of PCM more) does not: the write fails halfway through the copy.
TEST_F(VideoAudio, AFailureToAddTheAudioKeepsTheVideoAndSaysSo) {
    make("pcm.mkv", "-f lavfi -i testsrc=size=64x48:rate=10:duration=2 -f lavfi -i sine=duration=2:sample_rate=48000",
         "-ac 2 -c:v ffv1 -c:a pcm_s16le");
    const std::string stylize_pcm =
        std::string(ANALOGIES_EXE) + " video --style oil --independent -i " + path("pcm.mkv") + " -o ";
    ASSERT_EQ(test::runShell(stylize_pcm + path("silent.mkv") + " --no-audio").exit_code, 0);
    const auto limit_blocks = (fs::file_size(path("silent.mkv")) + (128 << 10)) / 512;  // dash's ulimit -f counts 512 bytes
    const test::Outcome r =
        test::runShell("ulimit -f " + std::to_string(limit_blocks) + "; " + stylize_pcm + path("out.mkv"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(path("out.mkv") + ": the audio could not be added (writing: File too large): the file "
                            "holds the video without it\n"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(fs::file_size(path("out.mkv")), fs::file_size(path("silent.mkv")));
    EXPECT_TRUE(partialFiles().empty());
}

}  // namespace
}  // namespace analogies
