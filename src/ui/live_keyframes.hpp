// Keyframes painted while the live window runs (the EbSynth way of working): a frame of the input
// is kept as A with a copy beside it to paint over, in any paint program; once the copy is saved
// painted, it is A' and the live output goes on with that pair. No window here: the folder, its
// files watched by polling, and the worker that reads paintings and builds their style models off
// the window's thread and the synthesis thread.
#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/temporal_synthesizer.hpp"

namespace analogies::ui {

struct Keyframe {
    int number = 0;                      // the files' NNNNN
    std::string frame_path, paint_path;  // NNNNN.png (A) and NNNNN-paint.png (A' once painted)
    cv::Mat frame;                       // A: the input at the working size
    cv::Mat painting;                    // A': empty until painted
    int painting_version = 0;            // bumped each time a new painting is taken
    // What the last poll saw of paint_path: a file that did not change is not read again.
    std::filesystem::file_time_type seen_time{};
    std::uintmax_t seen_size = 0;
    bool said_unreadable = false;  // once per painting: paint programs write in steps
};

// The keyframes of one folder, in the order they were made. Single-threaded.
class KeyframeList {
public:
    explicit KeyframeList(std::string folder) : folder_(std::move(folder)) {}
    const std::string& folder() const { return folder_; }
    const std::vector<Keyframe>& keyframes() const { return keyframes_; }

    // Writes `frame` as NNNNN.png and NNNNN-paint.png, numbered after the folder's highest, the
    // folder made where missing; returns its index. Throws IoError.
    int add(const cv::Mat& frame);
    // Reads the paint files that changed since the last poll; returns the indices of those newly
    // painted (a whole image of the frame's size that is not the frame). What it refuses or cannot
    // read yet is said in `notes`, once per painting.
    std::vector<int> poll(std::vector<std::string>& notes);

private:
    std::string folder_;
    std::vector<Keyframe> keyframes_;
};

// What the window shows of a keyframe.
struct KeyframeRow {
    int number = 0;
    std::string paint_path;
    cv::Mat thumbnail_source;  // the painting, or the frame while it waits for one
    int painting_version = 0;  // the thumbnail changes with it
    bool painted = false;
};

// A keyframe's style, built and run once on its own frame: the live output goes on from it.
struct PreparedKeyframe {
    int index = -1;
    std::unique_ptr<TemporalSynthesizer> synthesizer;
};

// A KeyframeList on a thread of its own: it writes keyframes, polls the folder every 250 ms and
// builds the style of the keyframe wanted (the last painted, or the last chosen), one at a time;
// a style overtaken by a newer wish while it was built is dropped.
class KeyframeWorker {
public:
    // `params`: what a keyframe's style runs with, until setParams.
    KeyframeWorker(std::string folder, const TemporalParams& params);
    ~KeyframeWorker();
    KeyframeWorker(const KeyframeWorker&) = delete;
    KeyframeWorker& operator=(const KeyframeWorker&) = delete;

    const std::string& folder() const { return folder_; }
    void add(const cv::Mat& frame);
    void use(int index);  // a painted keyframe's style, built again
    void stopUsing();     // back to another style: a build under way is dropped
    void setParams(const TemporalParams& params);  // for the styles built from now on

    std::vector<KeyframeRow> rows() const;
    std::vector<std::string> takeNotes();  // a line each: files written, paintings taken or refused
    std::optional<PreparedKeyframe> takePrepared();
    // The keyframe whose style is being built and for how long; -1 when none is.
    int preparing(double& elapsed_s) const;

private:
    void loop();
    void note(const std::string& line);  // with mutex_ held

    const std::string folder_;
    KeyframeList list_;  // the worker thread's; rows_ is what others see of it

    mutable std::mutex mutex_;  // guards everything below
    TemporalParams params_;
    std::condition_variable wake_;
    bool running_ = true;
    std::deque<cv::Mat> to_add_;
    int wanted_ = -1;  // the keyframe whose style should be in use
    long wish_ = 0;    // bumped with every change of wanted_
    std::vector<KeyframeRow> rows_;
    std::vector<std::string> notes_;
    std::optional<PreparedKeyframe> prepared_;
    int preparing_ = -1;
    std::chrono::steady_clock::time_point preparing_since_;
    std::thread thread_;  // last: starts once the members above are made
};

}  // namespace analogies::ui
