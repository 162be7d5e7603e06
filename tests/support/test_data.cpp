#include "support/test_data.hpp"

#include "cli/options.hpp"
#include "cli/video_options.hpp"
#include "io/video_io.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace analogies::test {

std::string dataPath(const std::string& relative) {
    const std::string path = std::string(ANALOGIES_TEST_DATA_DIR) + "/" + relative;
    if (!std::filesystem::exists(path))
        throw std::runtime_error(path + ": missing; run scripts/setup.sh, which fetches the tests' footage and photos");
    return path;
}

std::string demoClip() { return std::string(ANALOGIES_SOURCE_DIR) + "/recordings/demo.mp4"; }

std::vector<StyleFolder> painterlyStyles() {
    std::vector<StyleFolder> styles;
    for (const StyleFolder& s : listStyleFolders({ANALOGIES_STYLES_DIR}).styles)
        if (!s.settings.value("labels")) styles.push_back(s);
    return styles;
}

std::vector<std::string> painterlyStyleNames() {
    std::vector<std::string> names;
    for (const StyleFolder& s : painterlyStyles()) names.push_back(s.name);
    return names;
}

std::string styleTestName(const testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

StyleImages bundledStyle() {
    return {cv::imread(std::string(ANALOGIES_STYLES_DIR) + "/oil/A.png"),
            cv::imread(std::string(ANALOGIES_STYLES_DIR) + "/oil/Ap.png")};
}

void writePngInPlace(const std::string& path, const cv::Mat& image, double share) {
    std::vector<uchar> bytes;
    cv::imencode(".png", image, bytes);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(share * bytes.size()));
}

cv::Mat loadPhoto(const std::string& relative, cv::Size size) {
    const cv::Mat image = cv::imread(dataPath(relative), cv::IMREAD_COLOR);
    if (image.empty()) throw std::runtime_error(dataPath(relative) + ": cannot be read");
    const double aspect = static_cast<double>(size.width) / size.height;
    cv::Rect crop(0, 0, image.cols, image.rows);
    if (image.cols > aspect * image.rows) {
        crop.width = static_cast<int>(aspect * image.rows);
        crop.x = (image.cols - crop.width) / 2;
    } else {
        crop.height = static_cast<int>(image.cols / aspect);
        crop.y = (image.rows - crop.height) / 2;
    }
    cv::Mat out;
    cv::resize(image(crop), out, size, 0, 0, cv::INTER_AREA);
    return out;
}

cv::Mat randomTexture(cv::Size size, int seed) {
    cv::Mat m(size, CV_8U);
    cv::RNG rng(seed);
    rng.fill(m, cv::RNG::UNIFORM, 60, 200);
    return m;
}

int countFrames(const std::string& path) {
    VideoReader reader(path);
    cv::Mat frame;
    int n = 0;
    while (reader.read(frame)) ++n;
    return n;
}

std::vector<cv::Mat> decodeVideo(const std::string& path) {
    VideoReader reader(path);
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (reader.read(frame)) frames.push_back(frame.clone());
    return frames;
}

std::vector<cv::Mat> loadClip(const std::string& relative, int max_frames, cv::Size size) {
    return cli::readClip(dataPath(relative), max_frames, size);
}

}  // namespace analogies::test
