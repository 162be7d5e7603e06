// Reading and writing videos through OpenCV's FFmpeg backend (and image sequences such as
// frames/%04d.png). Errors name the file and the problem in one line.
#pragma once
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace analogies {

class VideoReader {
public:
    // A video file, or a printf-style image sequence pattern (contains '%'). Throws IoError when
    // the file is missing, empty, or yields no frame.
    explicit VideoReader(const std::string& path);

    // The next frame as BGR 8-bit; false at the end of the stream.
    bool read(cv::Mat& frame);

    const std::string& path() const { return path_; }
    cv::Size frameSize() const { return size_; }  // of the first frame
    double fps() const { return fps_; }  // the container's rate, 25 where it has none
    int framesRead() const { return frames_read_; }

private:
    bool decode(cv::Mat& frame);

    std::string path_;
    cv::VideoCapture capture_;
    cv::Mat first_;  // read ahead at open, to fail early on a file with no decodable frame
    cv::Size size_;
    double fps_ = 25.0;
    int frames_read_ = 0;
};

// Throws IoError unless `path` names a writable place and a supported container (.mp4 for
// H.264, .mkv or .avi for lossless FFV1).
void checkVideoWritable(const std::string& path);

class VideoWriter {
public:
    // Frames go to a hidden file beside `path`, renamed onto it by close(): a run that fails
    // never leaves a partial file under the final name. Throws IoError.
    VideoWriter(const std::string& path, cv::Size size, double fps);
    ~VideoWriter();  // without close(): the partial file is removed
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    void write(const cv::Mat& frame);  // BGR 8-bit, or 8-bit grey, of the size given
    // Finishes the container and gives the file its name; it plays with every frame written.
    void close();
    int framesWritten() const { return frames_; }
    const std::string& path() const { return path_; }

private:
    std::string path_, partial_;
    cv::Size size_;
    cv::VideoWriter writer_;
    int frames_ = 0;
    bool closed_ = false;
};

}  // namespace analogies
