#include "ui/painting_style.hpp"

#include <filesystem>

#include "engine/painting_pair.hpp"
#include "io/image_io.hpp"
#include "style/style_folder.hpp"

namespace analogies::ui {
namespace fs = std::filesystem;
namespace {

// `parent`/`stem`, or the first of `stem`-2, -3, ... that does not exist yet.
std::string freeFolder(const std::string& parent, const std::string& stem) {
    std::error_code ec;
    std::string dir = parent + "/" + stem;
    for (int n = 2; fs::exists(dir, ec); ++n) dir = parent + "/" + stem + "-" + std::to_string(n);
    return dir;
}

}  // namespace

std::string makePaintingStyle(const std::string& painting_path, const std::string& parent) {
    NewStyle style;
    style.a_prime = fitLongSide(readImage(painting_path), kPaintingMaxSide_px);
    style.a = smoothPainting(style.a_prime, Smoothing::Median, kStrokeRadius_px);
    std::error_code ec;
    if (!fs::is_directory(parent, ec) && !fs::create_directories(parent, ec))
        throw IoError(parent + ": the styles folder could not be made: " + ec.message());
    const std::string stem = fs::path(painting_path).stem().string();
    const std::string dir = freeFolder(parent, stem);
    style.settings.description = "made in the live window from " + fs::path(painting_path).filename().string();
    addPaintingDefaults(style.settings);  // as analogies style make --painting
    style.notice = noticeTemplate(fs::path(dir).filename().string(), painting_path + " (dropped on the live window)",
                                  "the painting smoothed: median, radius " + std::to_string(kStrokeRadius_px) + " px");
    writeStyleFolder(dir, style, false);
    return dir;
}

PaintingStyleJob::PaintingStyleJob(const std::string& painting_path, const std::string& parent)
    : painting_(painting_path),
      start_(std::chrono::steady_clock::now()),
      folder_(std::async(std::launch::async, makePaintingStyle, painting_path, parent)) {}

PaintingStyleJob::~PaintingStyleJob() {
    if (folder_.valid()) folder_.wait();
}

double PaintingStyleJob::elapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
}

std::optional<std::string> PaintingStyleJob::take() {
    if (!folder_.valid() || folder_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
    return folder_.get();
}

}  // namespace analogies::ui
