#include "video/live_pipeline.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "io/image_io.hpp"

namespace analogies {
namespace {

constexpr size_t kLatencyWindow = 120;  // frames

double percentile(std::deque<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, static_cast<size_t>(p * (values.size() - 1) + 0.5))];
}

double rate(const std::deque<LiveClock::time_point>& times) {
    if (times.size() < 2) return 0.0;
    const double seconds = std::chrono::duration<double>(times.back() - times.front()).count();
    return seconds > 0 ? (times.size() - 1) / seconds : 0.0;
}

}  // namespace

LivePipeline::LivePipeline(const SourceSpec& source, cv::Mat a, cv::Mat a_prime, const TemporalParams& params,
                           const PipelineOptions& options)
    : spec_(source),
      source_(openSource(source)),
      options_(options),
      mailbox_(options.lock_step),
      synthesizer_(
          std::make_unique<TemporalSynthesizer>(std::move(a), std::move(a_prime), params, options.style_store)),
      params_(params),
      size_(options.size),
      fps_(source_->fps()) {
    // A size that follows the machine starts on its ladder's step for this source, never above the
    // source's own size, before a recording started with the pipeline takes the size in use.
    // The synthesis thread makes its governor from the frames as they come, which a camera may
    // deliver at another size than it announced.
    if (options_.adapt_size && source_->frameSize().area() > 0)
        options_.size = size_ = WorkingSizeGovernor(source_->frameSize(), fps_, options_.size).size();
}

LivePipeline::~LivePipeline() {
    try {
        stop();
    } catch (const std::exception&) {
        // A recording that could not be finished: stop() called explicitly reports it.
    }
}

void LivePipeline::start() {
    running_ = true;
    capture_thread_ = std::thread([this] { captureLoop(); });
    synthesis_thread_ = std::thread([this] { synthesisLoop(); });
}

void LivePipeline::stop() {
    running_ = false;
    if (source_) source_->interrupt();  // a pipe that is silent: its reader stops waiting
    mailbox_.close();
    std::shared_ptr<VirtualCamera> camera;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        camera = virtual_camera_;
    }
    if (camera) camera->stopWaiting();  // a lock-step push into a target that takes nothing returns
    if (capture_thread_.joinable()) capture_thread_.join();
    if (synthesis_thread_.joinable()) synthesis_thread_.join();
    stopRecording();
    if (camera) camera->stop();  // after the last frame synthesised
}

void LivePipeline::reopenSource() {
    if (!source_ended_) return;
    if (capture_thread_.joinable()) capture_thread_.join();
    if (synthesis_thread_.joinable()) synthesis_thread_.join();  // it ends with the source
    source_ = openSource(spec_);
    source_ended_ = false;
    finished_ = false;
    mailbox_.reopen();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        error_.clear();
    }
    start();
}

void LivePipeline::noteRate(std::deque<LiveClock::time_point>& times, LiveClock::time_point now) {
    times.push_back(now);
    while (times.size() > 2 && now - times.front() > std::chrono::seconds(2)) times.pop_front();
}

void LivePipeline::captureLoop() {
    cv::Mat frame;
    const auto keep_notes = [this] {
        std::vector<std::string> notes = source_->takeNotes();
        std::lock_guard<std::mutex> lock(mutex_);
        notes_.insert(notes_.end(), notes.begin(), notes.end());
    };
    try {
        while (running_ && source_->read(frame)) {
            keep_notes();
            const LiveClock::time_point now = LiveClock::now();
            {
                std::lock_guard<std::mutex> lock(mutex_);
                ++captured_;
                noteRate(capture_times_, now);
            }
            if (!mailbox_.put({frame.clone(), now})) break;
        }
        keep_notes();
    } catch (const std::exception& e) {
        // A file deleted or damaged while it loops, a camera gone: the source has ended, and
        // says why; the synthesis thread finishes what it has, and any recording is kept.
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = e.what();
    }
    source_ended_ = true;
    mailbox_.close();  // the synthesis thread still takes the last frame
}

void LivePipeline::synthesisLoop() {
    Captured captured;
    while (mailbox_.take(captured)) {
        if (!running_) break;
        Controls controls;
        long serial = 0;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (paused_ && steps_ == 0) continue;
            if (steps_ > 0) --steps_;
            std::swap(controls, pending_);
            serial = settings_serial_;
        }
        if (controls.synthesizer) synthesizer_ = std::move(controls.synthesizer);
        if (controls.style)
            synthesizer_ = std::make_unique<TemporalSynthesizer>(
                controls.style->first, controls.style->second,
                controls.params ? *controls.params : synthesizer_->params(), options_.style_store);
        else if (controls.params)
            synthesizer_->setParams(*controls.params);
        if (controls.reset) synthesizer_->reset();
        if (controls.size) {
            options_.size = *controls.size;
            options_.adapt_size = false;  // a size chosen is kept
            governor_.reset();
        }
        if (options_.adapt_size && !governor_) {
            // From the size in use: a recording or a virtual camera may have held it.
            governor_.emplace(captured.frame.size(), fps_,
                              options_.size.area() > 0 ? options_.size : captured.frame.size());
            if (!tryAdaptedSize(governor_->size())) governor_.reset();
        }
        const auto work_start = LiveClock::now();

        const cv::Size size = options_.size.area() > 0 ? options_.size : captured.frame.size();
        LiveFrame out;
        out.captured = captured.time;
        if (captured.frame.size() == size)
            out.input = captured.frame;
        else
            cv::resize(captured.frame, out.input, size, 0, 0, cv::INTER_AREA);
        try {
            out.result = synthesizer_->process(out.input);
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(mutex_);
            error_ = e.what();
            continue;
        }
        std::shared_ptr<Recorder> recorder;
        std::shared_ptr<VirtualCamera> camera;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            recorder = recorder_;
            camera = virtual_camera_;
        }
        if (recorder) {
            recorder->push(options_.record_size.empty() ? out.result.output
                                                        : outputAt(out.result, options_.record_size));
            const std::string failure = recorder->failure();
            if (!failure.empty()) {
                std::lock_guard<std::mutex> lock(mutex_);
                error_ = failure;
                record_reader_gone_ = recorder->readerGone();
                if (recorder_ == recorder) recorder_.reset();
            }
        }
        const LiveClock::time_point now = LiveClock::now();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            out.index = latest_.index + 1;
            out.settings_serial = serial;
            if (out.result.stats.cut) {
                ++cuts_;
                last_cut_frame_ = out.index;
            }
            latest_ = out;
            noteRate(output_times_, now);
            latencies_ms_.push_back(std::chrono::duration<double, std::milli>(now - captured.time).count());
            if (latencies_ms_.size() > kLatencyWindow) latencies_ms_.pop_front();
        }
        if (camera) camera->push(out.result.output);  // every output the window or the headless loop may show
        // Judged on all the frame's work here (a recording's detail too), not the synthesis alone;
        // a size that cannot change now (held) is given up, and the next frame starts anew.
        const double work_ms = std::chrono::duration<double, std::milli>(LiveClock::now() - work_start).count();
        if (governor_ && governor_->observe(work_ms) && !tryAdaptedSize(governor_->size())) governor_.reset();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (sizeHeld()) governor_.reset();
            adapting_ = governor_.has_value();
            keeps_rate_ = !governor_ || governor_->keepsRate();
        }
        if (on_publish_) on_publish_();
        if (options_.max_frames > 0 && out.index + 1 >= options_.max_frames) {
            source_ended_ = true;  // as many frames as were asked for: no more are taken
            mailbox_.close();
            break;
        }
    }
    finished_ = source_ended_.load();
}

bool LivePipeline::latest(LiveFrame& frame, long after_index) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (latest_.index <= after_index) return false;
    frame = latest_;
    return true;
}

LiveStats LivePipeline::stats() const {
    std::lock_guard<std::mutex> lock(mutex_);
    LiveStats s;
    s.captured = captured_;
    s.synthesised = latest_.index + 1;
    s.dropped = mailbox_.dropped();
    s.input_fps = rate(capture_times_);
    s.output_fps = rate(output_times_);
    s.latency_median_ms = percentile(latencies_ms_, 0.5);
    s.latency_p95_ms = percentile(latencies_ms_, 0.95);
    s.source_ended = source_ended_.load();
    s.cuts = cuts_;
    s.last_cut_frame = last_cut_frame_;
    s.error = error_;
    s.record_reader_gone = record_reader_gone_;
    s.paused = paused_;
    s.working_size = latest_.result.output.size();
    s.working_size_adapts = adapting_;
    s.working_size_keeps_rate = keeps_rate_;
    if (virtual_camera_) {
        s.virtual_camera_path = virtual_camera_->path();
        s.virtual_camera_written = virtual_camera_->written();
        s.virtual_camera_dropped = virtual_camera_->dropped();
        if (s.error.empty()) s.error = virtual_camera_->failure();
    }
    if (recorder_) {
        s.recording = true;
        s.record_path = recorder_->path();
        s.record_written = recorder_->written();
        s.record_queued = recorder_->queued();
        s.record_blocked_ms = recorder_->blockedMs();
    }
    return s;
}

std::vector<std::string> LivePipeline::takeNotes() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> notes;
    notes.swap(notes_);
    return notes;
}

void LivePipeline::setParams(const TemporalParams& params) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.params = params;
    params_ = params;
    ++settings_serial_;
}

TemporalParams LivePipeline::params() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return params_;
}

void LivePipeline::setStyle(cv::Mat a, cv::Mat a_prime) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.style = std::make_pair(std::move(a), std::move(a_prime));
    pending_.params = params_;
    ++settings_serial_;
}

void LivePipeline::useSynthesizer(std::unique_ptr<TemporalSynthesizer> synthesizer) {
    std::lock_guard<std::mutex> lock(mutex_);
    params_ = synthesizer->params();
    pending_.style.reset();
    pending_.params.reset();
    pending_.reset = false;  // the synthesizer's own temporal state goes on
    pending_.synthesizer = std::move(synthesizer);
    ++settings_serial_;
}

bool LivePipeline::sizeHeld() const {
    return (recorder_ && options_.record_size.empty()) || virtual_camera_ || pending_.size;
}

bool LivePipeline::tryAdaptedSize(cv::Size size) {
    std::lock_guard<std::mutex> lock(mutex_);  // so that no recording starts between the check and the change
    if (sizeHeld()) return false;
    options_.size = size;
    size_ = size;
    return true;
}

void LivePipeline::setSize(cv::Size size) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.size = size;
    size_ = size;
    ++settings_serial_;
}

void LivePipeline::resetTemporal() {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.reset = true;
    ++settings_serial_;
}

void LivePipeline::setPaused(bool paused) {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = paused;
    steps_ = 0;
}

void LivePipeline::step() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++steps_;
}

long LivePipeline::settingsSerial() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return settings_serial_;
}

cv::Size LivePipeline::outputSize() const {
    return size_.area() > 0 ? size_
                            : (latest_.result.output.empty() ? source_->frameSize() : latest_.result.output.size());
}

void LivePipeline::startRecording(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (recorder_) return;
    const cv::Size size = options_.record_size.empty() ? outputSize() : options_.record_size;
    if (size.area() == 0) throw IoError(path + ": nothing to record yet (no frame synthesised)");
    recorder_ = std::make_shared<Recorder>(path, size, fps_, scaledTags(source_->tags(), source_->frameSize(), size));
}

void LivePipeline::startVirtualCamera(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (virtual_camera_) return;
    const cv::Size size = outputSize();
    if (size.area() == 0) throw IoError(path + ": no working size for the virtual camera yet (no frame synthesised)");
    virtual_camera_ = std::make_shared<VirtualCamera>(path, size, options_.lock_step);
}

void LivePipeline::stopRecording() {
    std::shared_ptr<Recorder> recorder;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        recorder = std::move(recorder_);
    }
    if (recorder) recorder->stop();  // a push racing with this returns without queueing
}

}  // namespace analogies
