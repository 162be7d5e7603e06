// A style made from a painting dropped on the live window: A' is the painting (long side at most
// 800 px) and A the painting with its strokes smoothed away (painting_pair.hpp), as
// `analogies style make --painting` makes it.
#pragma once
#include <chrono>
#include <future>
#include <optional>
#include <string>

namespace analogies::ui {

// Where the live window keeps the styles it makes, under the current folder.
constexpr const char* kMadeStylesRoot = "analogies-styles";

// Writes the style folder `parent`/<the painting's file stem> (then -2, -3, ... where that
// exists), creating `parent` where it is missing; returns the folder. Throws IoError.
std::string makePaintingStyle(const std::string& painting_path, const std::string& parent);

// makePaintingStyle on a thread of its own, so that the window goes on drawing meanwhile (a
// painting takes up to a second to smooth and write).
class PaintingStyleJob {
public:
    PaintingStyleJob(const std::string& painting_path, const std::string& parent);
    ~PaintingStyleJob();  // waits for the job to end

    const std::string& painting() const { return painting_; }
    double elapsedMs() const;
    // The style folder once it is made (throwing the job's IoError where it failed); none while
    // the job runs.
    std::optional<std::string> take();

private:
    std::string painting_;
    std::chrono::steady_clock::time_point start_;
    std::future<std::string> folder_;
};

}  // namespace analogies::ui
