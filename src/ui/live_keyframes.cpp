#include "ui/live_keyframes.hpp"

#include <algorithm>

#include "io/image_io.hpp"
#include "io/keyframe_names.hpp"

namespace analogies::ui {
namespace fs = std::filesystem;
namespace {

constexpr auto kPollPeriod = std::chrono::milliseconds(250);
std::string sizeText(const cv::Mat& image) { return std::to_string(image.cols) + "x" + std::to_string(image.rows); }

}  // namespace

int KeyframeList::add(const cv::Mat& frame) {
    std::error_code ec;
    if (!fs::is_directory(folder_, ec) && !fs::create_directories(folder_, ec))
        throw IoError(folder_ + ": the keyframes folder could not be made: " + ec.message());
    int number = keyframes_.empty() ? 0 : keyframes_.back().number;
    for (const fs::directory_entry& entry : fs::directory_iterator(folder_, ec))
        number = std::max(number, keyframeFileFrame(entry.path().filename().string()));
    Keyframe keyframe;
    keyframe.number = number + 1;
    keyframe.frame_path = keyframeFramePath(folder_, keyframe.number);
    keyframe.paint_path = keyframePaintingPath(folder_, keyframe.number);
    keyframe.frame = frame.clone();
    writeImage(keyframe.paint_path, keyframe.frame, Existing::Keep);  // never over another window's
    writeImage(keyframe.frame_path, keyframe.frame);
    keyframe.seen_time = fs::last_write_time(keyframe.paint_path, ec);
    keyframe.seen_size = fs::file_size(keyframe.paint_path, ec);
    keyframes_.push_back(std::move(keyframe));
    return static_cast<int>(keyframes_.size()) - 1;
}

std::vector<int> KeyframeList::poll(std::vector<std::string>& notes) {
    std::vector<int> painted;
    for (size_t i = 0; i < keyframes_.size(); ++i) {
        Keyframe& k = keyframes_[i];
        std::error_code time_error, size_error;
        const fs::file_time_type time = fs::last_write_time(k.paint_path, time_error);
        const std::uintmax_t size = fs::file_size(k.paint_path, size_error);
        if (time_error || size_error || (time == k.seen_time && size == k.seen_size)) continue;
        k.seen_time = time;
        k.seen_size = size;
        cv::Mat image;
        try {
            image = readImage(k.paint_path);
        } catch (const IoError& e) {
            if (!k.said_unreadable) notes.push_back(std::string(e.what()) + ": not taken until it reads whole");
            k.said_unreadable = true;
            continue;
        }
        k.said_unreadable = false;
        if (image.size() != k.frame.size()) {
            notes.push_back(k.paint_path + ": the painting is " + sizeText(image) + " but its frame is " +
                            sizeText(k.frame) + ": paint over the copy at its own size");
            continue;
        }
        const bool unchanged = cv::norm(image, k.painting.empty() ? k.frame : k.painting, cv::NORM_INF) == 0;
        if (unchanged) continue;
        k.painting = image;
        ++k.painting_version;
        painted.push_back(static_cast<int>(i));
    }
    return painted;
}

KeyframeWorker::KeyframeWorker(std::string folder, const TemporalParams& params)
    : folder_(std::move(folder)), list_(folder_), params_(params) {
    thread_ = std::thread([this] { loop(); });
}

KeyframeWorker::~KeyframeWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        running_ = false;
    }
    wake_.notify_all();
    thread_.join();
}

void KeyframeWorker::add(const cv::Mat& frame) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        to_add_.push_back(frame.clone());
    }
    wake_.notify_all();
}

void KeyframeWorker::use(int index) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        wanted_ = index;
        ++wish_;
    }
    wake_.notify_all();
}

void KeyframeWorker::stopUsing() {
    std::lock_guard<std::mutex> lock(mutex_);
    wanted_ = -1;
    ++wish_;
    prepared_.reset();
}

void KeyframeWorker::setParams(const TemporalParams& params) {
    std::lock_guard<std::mutex> lock(mutex_);
    params_ = params;
}

std::vector<KeyframeRow> KeyframeWorker::rows() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return rows_;
}

std::vector<std::string> KeyframeWorker::takeNotes() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> notes;
    notes.swap(notes_);
    return notes;
}

std::optional<PreparedKeyframe> KeyframeWorker::takePrepared() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<PreparedKeyframe> prepared = std::move(prepared_);
    prepared_.reset();
    return prepared;
}

int KeyframeWorker::preparing(double& elapsed_s) const {
    std::lock_guard<std::mutex> lock(mutex_);
    elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - preparing_since_).count();
    return preparing_;
}

void KeyframeWorker::note(const std::string& line) { notes_.push_back(line); }

void KeyframeWorker::loop() {
    long built_wish = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    while (running_) {
        wake_.wait_for(lock, kPollPeriod, [&] { return !running_ || !to_add_.empty() || wish_ != built_wish; });
        if (!running_) break;
        std::deque<cv::Mat> frames;
        frames.swap(to_add_);
        lock.unlock();
        std::vector<std::string> notes;
        for (const cv::Mat& frame : frames) {
            try {
                const Keyframe& k = list_.keyframes()[list_.add(frame)];
                notes.push_back("keyframe " + std::to_string(k.number) + ": wrote " + k.frame_path + " and " +
                                k.paint_path + ": paint over the copy and save it");
            } catch (const IoError& e) {
                notes.push_back(e.what());
            }
        }
        const std::vector<int> painted = list_.poll(notes);
        std::vector<KeyframeRow> rows;
        for (const Keyframe& k : list_.keyframes())
            rows.push_back({k.number, k.paint_path, k.painting.empty() ? k.frame : k.painting, k.painting_version,
                            !k.painting.empty()});
        lock.lock();
        for (const std::string& line : notes) note(line);
        rows_ = std::move(rows);
        for (int index : painted)
            note("keyframe " + std::to_string(list_.keyframes()[index].number) + " painted: building its style");
        if (!painted.empty()) {
            wanted_ = painted.back();
            ++wish_;
        }
        if (wish_ == built_wish) continue;
        built_wish = wish_;
        if (wanted_ < 0 || list_.keyframes()[wanted_].painting.empty()) continue;
        const int index = wanted_;
        const Keyframe& k = list_.keyframes()[index];
        const TemporalParams params = params_;
        preparing_ = index;
        preparing_since_ = std::chrono::steady_clock::now();
        lock.unlock();
        PreparedKeyframe prepared{index, nullptr};
        std::string failure;
        try {
            // Its first frame is its own: the style model is built here, and the pair's remap
            // fitted to the footage the painting was made on.
            prepared.synthesizer = std::make_unique<TemporalSynthesizer>(k.frame, k.painting, params);
            prepared.synthesizer->process(k.frame);
        } catch (const std::exception& e) {
            failure = k.paint_path + ": " + e.what();
        }
        lock.lock();
        preparing_ = -1;
        if (!failure.empty()) note(failure);
        else if (built_wish == wish_) prepared_ = std::move(prepared);
    }
}

}  // namespace analogies::ui
