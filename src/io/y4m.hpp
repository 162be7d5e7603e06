// YUV4MPEG2 (y4m), the uncompressed stream ffmpeg pipes between programs (`-f yuv4mpegpipe`):
// a one-line header ("YUV4MPEG2 W320 H240 F30000:1001 Ip A1:1 C420jpeg"), then per frame a
// "FRAME" line and the Y, Cb and Cr planes. Read from a file descriptor (stdin, a file) and
// written to one (stdout, a file). Colours are BT.601, in studio range (Y 16-235) as ffmpeg's
// yuv420p takes them, or full range where the header says XCOLORRANGE=FULL.
#pragma once
#include <functional>
#include <opencv2/core.hpp>
#include <string>

namespace analogies {

enum class Y4mChroma { C420, C422, C444, Mono };
// Where 4:2:0's chroma samples sit: C420jpeg (between the luma samples), C420mpeg2 (left),
// C420paldv (top left), or C420 (not said). Kept from reader to writer as it is: frames are
// read and written with the samples between, so a stream labelled as it came keeps its colours
// where they were.
enum class Y4mSiting { Jpeg, Mpeg2, Paldv, Unnamed };

struct Y4mHeader {
    cv::Size size;
    int fps_num = 25, fps_den = 1;  // exactly as the stream gives it (30000:1001)
    Y4mChroma chroma = Y4mChroma::C420;
    Y4mSiting siting = Y4mSiting::Jpeg;  // C420 only
    bool full_range = false;  // XCOLORRANGE=FULL (a JPEG-like yuvj stream, from an MJPEG camera)
    int sar_num = 0, sar_den = 0;  // A, the pixel aspect ratio; 0:0 where unknown (square)
    double fps() const { return static_cast<double>(fps_num) / fps_den; }
    size_t frameBytes() const;
};

// Parses the header line (without its newline); throws IoError naming `name` and the problem
// (an interlaced, high bit depth or alpha stream, a missing size).
Y4mHeader parseY4mHeader(const std::string& line, const std::string& name);
std::string formatY4mHeader(const Y4mHeader& header);

// BGR 8-bit from one frame's planes, and back.
cv::Mat y4mToBgr(const Y4mHeader& header, const unsigned char* planes);
void bgrToY4m(const Y4mHeader& header, const cv::Mat& bgr, std::string& planes);

class Y4mReader {
public:
    // Reads the header at once (throws IoError: not a y4m stream, an unsupported one). `fd` is
    // not closed. `stop` is asked while the stream is silent (a pipe whose writer is slow), so a
    // stop request never waits on a stalled upstream.
    Y4mReader(int fd, std::string name, std::function<bool()> stop = {});
    // The next frame as BGR; false at the end of the stream (and after a stop request). A
    // stream that ends inside a frame, or a damaged frame line, throws IoError.
    bool read(cv::Mat& frame);
    const Y4mHeader& header() const { return header_; }

private:
    // false at the end of the stream (or a stop request) before any byte; throws where it
    // ends after some.
    bool readExactly(char* data, size_t bytes, const char* what);
    bool readLine(std::string& line, size_t max_bytes, const char* what);
    bool fill();  // more bytes into buffer_; false at the end of the stream or on a stop request

    int fd_;
    std::string name_;
    std::function<bool()> stop_;
    Y4mHeader header_;
    std::string buffer_, planes_;
    size_t buffer_pos_ = 0;
    long frames_ = 0;
};

// A stream that cannot be written further because its reader has gone (a closed pipe).
class BrokenPipeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A write given up on a stop request while the stream's reader took nothing (a stalled pipe).
class StreamStopped : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Y4mWriter {
public:
    // The header is written with the first frame. `fd` is not closed. `stop` is asked while the
    // stream's reader takes nothing, so that a stop request never waits on a stalled downstream.
    Y4mWriter(int fd, std::string name, Y4mHeader header, std::function<bool()> stop = {});
    // Throws BrokenPipeError where the reader has gone, StreamStopped on a stop request while it
    // takes nothing, DiskFullError where the file can take no more (part of the frame may be
    // written), IoError for another failure.
    void write(const cv::Mat& bgr);
    long framesWritten() const { return frames_; }

private:
    void writeAll(const char* data, size_t bytes);

    int fd_;
    std::string name_;
    Y4mHeader header_;
    std::function<bool()> stop_;
    std::string planes_;
    bool header_written_ = false;
    long frames_ = 0;
};

}  // namespace analogies
