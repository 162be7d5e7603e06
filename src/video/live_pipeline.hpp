// The live pipeline: a capture thread puts the newest frame into a one-slot mailbox, a synthesis
// thread runs the temporal synthesizer on it and publishes the newest output, and an optional
// recorder thread encodes every synthesised frame while recording is on, and an optional virtual
// camera thread sends every output to a V4L2 output device. The caller's thread (the
// window, or the headless loop) reads the newest output and sends controls, which reach the
// synthesis thread between frames. Frames carry a serial, bumped by every change of style or
// parameters, so a reader can tell which output reflects a change.
#pragma once
#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <thread>

#include "engine/style_model_store.hpp"
#include "engine/temporal_synthesizer.hpp"
#include "video/frame_source.hpp"
#include "video/mailbox.hpp"
#include "video/recorder.hpp"
#include "video/virtual_camera.hpp"
#include "video/working_size_governor.hpp"

namespace analogies {

using LiveClock = std::chrono::steady_clock;

struct PipelineOptions {
    cv::Size size;           // working frame size; empty: the source's
    bool lock_step = false;  // capture waits for synthesis: every frame processed, none dropped
    long max_frames = 0;     // stop after this many synthesised frames (0: no limit)
    // Prepared style models are looked for here and kept here (null: none); used by the
    // synthesis thread only, and must outlive the pipeline.
    StyleModelStore* style_store = nullptr;
    // Recordings' frame size; empty: the working size. Larger, the painting's detail fills it
    // (outputAt), as `video --output-size` writes files.
    cv::Size record_size{};
    // The working size follows the machine (WorkingSizeGovernor, from `size`) until one is set
    // (setSize) or something records at it (a recording at the working size, a virtual camera).
    bool adapt_size = false;
};

struct LiveFrame {
    long index = -1;           // frames synthesised before this one
    long settings_serial = 0;  // which parameters and style produced it
    LiveClock::time_point captured;
    cv::Mat input;       // B_t at the working size
    FrameResult result;  // B'_t, its modes and matches (outputAt draws it larger), its figures
};

struct LiveStats {
    long captured = 0, synthesised = 0, dropped = 0;
    double input_fps = 0.0, output_fps = 0.0;              // over the last second or so
    double latency_median_ms = 0.0, latency_p95_ms = 0.0;  // capture to publication, recent frames
    bool source_ended = false;
    long cuts = 0;                    // shot cuts found in the frames (each started a new shot)
    long last_cut_frame = -1;         // the last one's LiveFrame::index
    std::string error;                // a synthesis, recording or virtual camera failure, shown to the user
    bool record_reader_gone = false;  // the error: the recording's pipe was closed by its reader
    bool recording = false;
    std::string record_path;
    int record_written = 0, record_queued = 0;
    double record_blocked_ms = 0.0;
    std::string virtual_camera_path;  // empty: no virtual camera
    long virtual_camera_written = 0, virtual_camera_dropped = 0;
    bool paused = false;
    cv::Size working_size;  // the newest output's
    bool working_size_adapts = false;
    bool working_size_keeps_rate = true;  // false: the smallest adaptive size, and still too slow
};

class LivePipeline {
public:
    // Opens the source (throws IoError: a missing or busy camera, an unreadable file).
    LivePipeline(const SourceSpec& source, cv::Mat a, cv::Mat a_prime, const TemporalParams& params,
                 const PipelineOptions& options);
    ~LivePipeline();  // stop()

    void start();
    // Stops the threads and closes any recording (playable). Safe to call twice.
    void stop();
    // True once the source has ended and its last frame has been synthesised.
    bool finished() const { return finished_.load(); }
    // After the source has ended (a camera unplugged, a file at its end): opens it again and goes
    // on, keeping the temporal state, the settings and any recording. Throws IoError.
    void reopenSource();

    // The newest output, if it is newer than `after_index`.
    bool latest(LiveFrame& frame, long after_index) const;
    LiveStats stats() const;
    // What the source left out since the last call (FrameSource::takeNotes), a line each.
    std::vector<std::string> takeNotes();

    // Controls, applied by the synthesis thread before its next frame.
    void setParams(const TemporalParams& params);
    TemporalParams params() const;
    void setStyle(cv::Mat a, cv::Mat a_prime);
    // A synthesizer made and run on another thread (its style model built there), with its own
    // parameters: the synthesis thread goes on from it, never waiting for a build.
    void useSynthesizer(std::unique_ptr<TemporalSynthesizer> synthesizer);
    void setSize(cv::Size size);  // the working size; a new size starts a new shot
    void resetTemporal();
    void setPaused(bool paused);
    void step();  // while paused: synthesise one more frame
    long settingsSerial() const;

    // Called on the synthesis thread after each new output (a window wakes its event loop).
    // Set before start().
    void onPublish(std::function<void()> callback) { on_publish_ = std::move(callback); }

    // Starts a recording of every frame synthesised from now on (throws IoError for a bad path).
    void startRecording(const std::string& path);
    void stopRecording();

    // Sends every output from now on to a V4L2 output device, a file or a FIFO, at the working
    // size (throws IoError: not an output device, a format the driver changed). Once.
    void startVirtualCamera(const std::string& path);

private:
    struct Captured {
        cv::Mat frame;
        LiveClock::time_point time;
    };
    struct Controls {
        std::optional<TemporalParams> params;
        std::optional<std::pair<cv::Mat, cv::Mat>> style;
        std::unique_ptr<TemporalSynthesizer> synthesizer;
        std::optional<cv::Size> size;
        bool reset = false;
    };

    void captureLoop();
    void synthesisLoop();
    void noteRate(std::deque<LiveClock::time_point>& times, LiveClock::time_point now);
    // The working size cannot adapt now: a recording at it, a virtual camera, or a size set for
    // the next frame (with mutex_ held).
    bool sizeHeld() const;
    // The working size from the next frame on, unless it is held (synthesis thread).
    bool tryAdaptedSize(cv::Size size);
    cv::Size outputSize() const;  // with mutex_ held; empty before the first frame of a source's size

    SourceSpec spec_;
    std::unique_ptr<FrameSource> source_;
    PipelineOptions options_;  // options_.size: synthesis thread only, after start()
    Mailbox<Captured> mailbox_;
    std::unique_ptr<TemporalSynthesizer> synthesizer_;  // synthesis thread only
    std::optional<WorkingSizeGovernor> governor_;       // synthesis thread only: while the working size adapts
    std::atomic<bool> running_{false}, finished_{false}, source_ended_{false};
    std::thread capture_thread_, synthesis_thread_;

    mutable std::mutex mutex_;  // guards everything below
    Controls pending_;
    TemporalParams params_;
    cv::Size size_;           // what options_.size will be from the next frame on
    bool adapting_ = false;   // governor_ is in use (for stats)
    bool keeps_rate_ = true;  // governor_'s keepsRate()
    long settings_serial_ = 0;
    bool paused_ = false;
    int steps_ = 0;
    LiveFrame latest_;
    long captured_ = 0;
    long cuts_ = 0, last_cut_frame_ = -1;
    std::deque<LiveClock::time_point> capture_times_, output_times_;
    std::deque<double> latencies_ms_;
    std::string error_;
    std::vector<std::string> notes_;  // the source's, not yet taken
    bool record_reader_gone_ = false;
    std::shared_ptr<Recorder> recorder_;             // shared, so a push that blocks holds no lock here
    std::shared_ptr<VirtualCamera> virtual_camera_;  // kept once stopped, for its figures
    double fps_ = 30.0;
    std::function<void()> on_publish_;
};

}  // namespace analogies
