// The live pipeline's threads, in process (the tests a ThreadSanitizer build runs).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "engine/temporal_synthesizer.hpp"
#include "io/image_io.hpp"
#include "io/video_io.hpp"
#include "support/cli_runner.hpp"
#include "support/test_data.hpp"
#include "support/thread_backend.hpp"
#include "video/live_pipeline.hpp"
#include "video/mailbox.hpp"

namespace analogies {
namespace {

#if defined(__SANITIZE_THREAD__)
// OpenCV's TBB pool is not instrumented: under ThreadSanitizer the engine's workers are two
// std::threads instead, so that TSan checks the engine's threads as well as the pipeline's.
const bool kEngineOnStdThreads = (test::useStdThreadBackend(2), true);
#endif
const cv::Size kSize(64, 48);

void waitFinished(const LivePipeline& pipeline) {
    for (int i = 0; i < 6000 && !pipeline.finished(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(pipeline.finished());
}

// The bundled clip, read as fast as the pipeline takes it, every frame processed.
SourceSpec replay(bool loop) {
    SourceSpec spec;
    spec.file = test::demoClip();
    spec.loop = loop;
    spec.paced = false;
    return spec;
}

// Waits (10 s at most) for an output made with the settings `serial`; `frame` is the newest seen.
bool waitForSerial(const LivePipeline& pipeline, long serial, LiveFrame& frame) {
    for (int i = 0; i < 2000; ++i) {
        if (pipeline.latest(frame, frame.index) && frame.settings_serial == serial) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
}

PipelineOptions options(bool lock_step) {
    PipelineOptions o;
    o.size = kSize;
    o.lock_step = lock_step;
    return o;
}
PipelineOptions lockStep() { return options(true); }

size_t threadCount() {
    const std::filesystem::directory_iterator tasks("/proc/self/task");
    return static_cast<size_t>(std::distance(begin(tasks), end(tasks)));
}

class Pipeline : public test::TempFolderTest {};

TEST(MailboxTest, TheNewestValueWinsAndDropsAreCounted) {
    Mailbox<int> box;
    EXPECT_TRUE(box.put(1));
    EXPECT_TRUE(box.put(2));
    int v = 0;
    EXPECT_TRUE(box.take(v));
    EXPECT_EQ(v, 2);
    EXPECT_EQ(box.dropped(), 1);
    box.put(3);
    box.close();
    EXPECT_FALSE(box.put(4));
    EXPECT_TRUE(box.take(v));  // what was in the slot is still delivered
    EXPECT_EQ(v, 3);
    EXPECT_FALSE(box.take(v));
}

TEST(MailboxTest, LockStepWaitsInsteadOfDropping) {
    Mailbox<int> box(true);
    std::thread producer([&] {
        for (int i = 0; i < 100; ++i) box.put(i);
        box.close();
    });
    int v = 0, expected = 0;
    while (box.take(v)) EXPECT_EQ(v, expected++);
    producer.join();
    EXPECT_EQ(expected, 100);
    EXPECT_EQ(box.dropped(), 0);
}

TEST(MailboxTest, StopWaitingReleasesAPutThatWaits) {
    Mailbox<int> box(true);
    box.put(1);
    std::atomic<bool> returned{false};
    std::thread producer([&] {
        box.put(2);  // waits: 1 is unread
        returned = true;
    });
    while (box.waitingPuts() == 0 && !returned) std::this_thread::yield();
    EXPECT_FALSE(returned) << "a lock-step put did not wait for the unread value";
    box.stopWaiting();
    producer.join();
    int v = 0;
    EXPECT_TRUE(box.take(v));
    EXPECT_EQ(v, 2);
    EXPECT_EQ(box.dropped(), 1);
}

// Lock-step replay through the live pipeline records exactly the frames the batch path makes.
TEST_F(Pipeline, LockStepReplayRecordsWhatTheTemporalSynthesizerMakes) {
    const test::StyleImages style = test::bundledStyle();
    const TemporalParams params;
    LivePipeline pipeline(replay(false), style.a, style.a_prime, params, lockStep());
    pipeline.startRecording(path("live.mkv"));
    pipeline.start();
    waitFinished(pipeline);
    pipeline.stop();
    const LiveStats stats = pipeline.stats();
    EXPECT_EQ(stats.dropped, 0);

    TemporalSynthesizer batch(style.a, style.a_prime, params);
    const std::vector<cv::Mat> recorded = test::decodeVideo(path("live.mkv"));
    VideoReader reader(test::demoClip());
    cv::Mat frame, scaled;
    size_t i = 0;
    for (; reader.read(frame); ++i) {
        cv::resize(frame, scaled, kSize, 0, 0, cv::INTER_AREA);
        const cv::Mat expected = batch.process(scaled).output;
        ASSERT_LT(i, recorded.size());
        EXPECT_EQ(cv::norm(expected, recorded[i], cv::NORM_INF), 0.0) << "frame " << i;
    }
    EXPECT_EQ(recorded.size(), i);
    EXPECT_EQ(stats.synthesised, static_cast<long>(i));
}

TEST_F(Pipeline, RecordingHoldsEveryFrameSynthesisedWhileItWasOn) {
    const test::StyleImages style = test::bundledStyle();
    PipelineOptions options;
    options.size = kSize;
    SourceSpec spec;
    spec.file = test::demoClip();  // paced at 30 fps, looping: frames are dropped while synthesis is busy
    LivePipeline pipeline(spec, style.a, style.a_prime, TemporalParams(), options);
    pipeline.start();
    for (int i = 0; i < 500 && pipeline.stats().synthesised < 3; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const long before = pipeline.stats().synthesised;
    pipeline.startRecording(path("part.mkv"));
    for (int i = 0; i < 6000 && pipeline.stats().synthesised < before + 8; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    pipeline.stopRecording();
    const long after = pipeline.stats().synthesised;
    pipeline.stop();
    const int frames = static_cast<int>(test::decodeVideo(path("part.mkv")).size());
    // Frames synthesised while recording was on: between the two counts (a frame in flight at
    // either switch may fall on either side).
    EXPECT_GE(frames, after - before - 1);
    EXPECT_LE(frames, after - before + 1);
    EXPECT_GT(frames, 3);
}

TEST_F(Pipeline, ParameterChangesReachTheNextFrames) {
    const test::StyleImages style = test::bundledStyle();
    LivePipeline pipeline(replay(true), style.a, style.a_prime, TemporalParams(), lockStep());
    pipeline.start();
    LiveFrame frame;
    for (int i = 0; i < 1000 && !pipeline.latest(frame, 2); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(frame.settings_serial, 0);
    TemporalParams copy_everything;
    copy_everything.coherence.eps1 = copy_everything.coherence.eps2 = 0.0f;
    pipeline.setParams(copy_everything);
    const long serial = pipeline.settingsSerial();
    const long changed_at = frame.index;
    const bool seen = waitForSerial(pipeline, serial, frame);
    pipeline.stop();
    ASSERT_TRUE(seen);
    EXPECT_GT(frame.index, changed_at);
    // eps1 = eps2 = 0: only pixels without a correspondence are searched.
    EXPECT_EQ(frame.result.stats.modePixels()[static_cast<int>(PixelMode::Shortcut)], 0);
    EXPECT_GT(frame.result.stats.modeShare(PixelMode::Copy), 0.5);
}

TEST_F(Pipeline, ASynthesizerMadeElsewhereGoesOnWithNoBuildOnTheSynthesisThread) {
    const test::StyleImages style = test::bundledStyle();
    LivePipeline pipeline(replay(true), style.a, style.a_prime, TemporalParams(), lockStep());
    pipeline.start();
    LiveFrame frame;
    for (int i = 0; i < 1000 && !pipeline.latest(frame, 2); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // A pair of this frame and its inverse, built and run once on that frame here.
    const cv::Mat a = frame.input.clone(), a_prime = cv::Scalar::all(255) - frame.input;
    TemporalParams params;
    params.analogy.kappa = 7.0f;
    // The frame stepped is whichever the source reached meanwhile, many frames on in a handheld
    // clip: a cut found there would start a new shot, which is not what this test is about.
    params.cuts.enabled = false;
    auto made = std::make_unique<TemporalSynthesizer>(a, a_prime, params);
    auto twin = std::make_unique<TemporalSynthesizer>(a, a_prime, params);
    made->process(a);
    twin->process(a);
    pipeline.setPaused(true);  // one frame, stepped: the twin below makes the same one
    pipeline.useSynthesizer(std::move(made));
    pipeline.step();
    const long serial = pipeline.settingsSerial();
    EXPECT_EQ(pipeline.params().analogy.kappa, 7.0f);
    const bool seen = waitForSerial(pipeline, serial, frame);
    pipeline.stop();
    ASSERT_TRUE(seen);
    EXPECT_FALSE(frame.result.stats.first);  // it went on from the frame it was run on: no model built
    EXPECT_EQ(frame.result.stats.build_ms, 0.0);
    EXPECT_EQ(cv::norm(frame.result.output, twin->process(frame.input).output, cv::NORM_INF), 0.0);
}

TEST_F(Pipeline, StopsTwiceAndWithoutStarting) {
    const test::StyleImages style = test::bundledStyle();
    SourceSpec spec;
    spec.file = test::demoClip();
    LivePipeline idle(spec, style.a, style.a_prime, TemporalParams(), options(false));
    idle.stop();
    EXPECT_EQ(idle.stats().synthesised, 0);
    EXPECT_EQ(idle.stats().captured, 0);
    // One engine worker, and OpenCV's pool (its scaling) held to one: neither keeps threads of its
    // own, so the process's threads are the pipeline's and those it had before.
    const int workers = cv::getNumThreads();
    cv::setNumThreads(1);
    TemporalParams one_worker;
    one_worker.analogy.threads = 1;
    LivePipeline running(spec, style.a, style.a_prime, one_worker, options(false));
    const size_t threads_before = threadCount();
    running.start();
    for (int i = 0; i < 6000 && running.stats().synthesised == 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    running.stop();
    const LiveStats stopped = running.stats();
    // Stopped means stopped: its threads have ended, so none captures or synthesises behind the
    // caller's back.
    EXPECT_EQ(threadCount(), threads_before);
    running.stop();
    EXPECT_EQ(threadCount(), threads_before);
    EXPECT_EQ(running.stats().captured, stopped.captured);
    EXPECT_EQ(running.stats().synthesised, stopped.synthesised);
    EXPECT_GT(stopped.synthesised, 0) << "it ran before it stopped";
    cv::setNumThreads(workers);
}

TEST_F(Pipeline, ASourceThatEndsCanBeReopenedAndTheRecordingGoesOn) {
    const test::StyleImages style = test::bundledStyle();
    // A file without looping stands in for a camera that stops returning frames.
    LivePipeline pipeline(replay(false), style.a, style.a_prime, TemporalParams(), lockStep());
    pipeline.startRecording(path("both.mkv"));
    pipeline.start();
    waitFinished(pipeline);
    EXPECT_TRUE(pipeline.stats().source_ended);
    EXPECT_EQ(pipeline.stats().synthesised, 36);
    pipeline.reopenSource();
    EXPECT_FALSE(pipeline.stats().source_ended);
    waitFinished(pipeline);
    pipeline.stop();
    EXPECT_EQ(pipeline.stats().synthesised, 72);
    EXPECT_EQ(test::decodeVideo(path("both.mkv")).size(), 72u);
}

// Paced replay of a variable-frame-rate file keeps the file's own timing: frame n of this clip
// is due n^2 / 900 s after the source opens, and none comes sooner (a loaded machine makes frames
// late, never early). At the clip's own 30 fps, frames 31 to 35 would come 34 to 194 ms early.
TEST_F(Pipeline, PacedReplayFollowsTheTimestampsOfAVariableFrameRateFile) {
    const std::string clip = path("vfr.mkv");
    ASSERT_EQ(test::runShell("ffmpeg -v error -y -i " + test::demoClip() +
                             " -vf \"setpts='N*N/900/TB'\" -fps_mode passthrough -c:v ffv1 " + clip)
                  .exit_code,
              0);
    SourceSpec spec;
    spec.file = clip;
    spec.loop = false;
    const auto start = std::chrono::steady_clock::now();
    const std::unique_ptr<FrameSource> source = openSource(spec);
    cv::Mat frame;
    std::vector<double> arrival_ms;
    while (source->read(frame))
        arrival_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    ASSERT_EQ(arrival_ms.size(), 36u);
    const double rounding_ms = 1.0;  // Matroska keeps timestamps in whole milliseconds
    for (int n = 0; n < 36; ++n) EXPECT_GE(arrival_ms[n], 1000.0 * n * n / 900.0 - rounding_ms) << "frame " << n;
}

TEST(FrameSourceTest, AMissingCameraIsAClearError) {
    SourceSpec spec;
    spec.camera = "/dev/video-none";
    try {
        openSource(spec);
        FAIL() << "a missing camera opened";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("camera /dev/video-none: not found"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace analogies
