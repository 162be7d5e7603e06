#include "io/y4m.hpp"

#include "io/disk_reserve.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <poll.h>
#include <sstream>
#include <unistd.h>

#include "io/disk_reserve.hpp"
#include "io/image_io.hpp"

namespace analogies {
namespace {

constexpr const char* kMagic = "YUV4MPEG2";
constexpr size_t kMaxHeaderBytes = 4096;
constexpr size_t kMaxFrameLineBytes = 1024;
constexpr int kSilencePollMs = 200;  // how often a silent stream asks whether to stop
constexpr int kMaxSide_px = 8192;    // a frame buffer of a header's size is made before any frame

// BT.601 for 8-bit R'G'B' in BGR order, to and from Y'CrCb in studio range (Y 16-235, C
// 16-240) or full range (0-255).
cv::Matx34f bgrToYcrcb(bool full_range) {
    const float y = full_range ? 1.0f : 219.0f / 255.0f, c = full_range ? 1.0f : 224.0f / 255.0f;
    const float y0 = full_range ? 0.0f : 16.0f;
    return {0.114f * y, 0.587f * y, 0.299f * y, y0,
            -0.081312f * c, -0.418688f * c, 0.5f * c, 128.0f,
            0.5f * c, -0.331264f * c, -0.168736f * c, 128.0f};
}

cv::Matx34f ycrcbToBgr(bool full_range) {
    const float y = full_range ? 1.0f : 255.0f / 219.0f, c = full_range ? 1.0f : 255.0f / 224.0f;
    const float y0 = full_range ? 0.0f : 16.0f;
    const float b_cb = 1.772f * c, g_cb = -0.344136f * c, g_cr = -0.714136f * c, r_cr = 1.402f * c;
    return {y, 0.0f, b_cb, -y * y0 - 128.0f * b_cb,
            y, g_cr, g_cb, -y * y0 - 128.0f * (g_cr + g_cb),
            y, r_cr, 0.0f, -y * y0 - 128.0f * r_cr};
}

cv::Size chromaSize(const Y4mHeader& h) {
    switch (h.chroma) {
        case Y4mChroma::C420: return {(h.size.width + 1) / 2, (h.size.height + 1) / 2};
        case Y4mChroma::C422: return {(h.size.width + 1) / 2, h.size.height};
        case Y4mChroma::C444: return h.size;
        case Y4mChroma::Mono: return {0, 0};
    }
    return {0, 0};
}

bool parseRatio(const std::string& text, int& num, int& den) {
    const size_t colon = text.find(':');
    if (colon == std::string::npos) return false;
    try {
        size_t used = 0;
        num = std::stoi(text.substr(0, colon), &used);
        if (used != colon) return false;
        den = std::stoi(text.substr(colon + 1), &used);
        return used == text.size() - colon - 1;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

size_t Y4mHeader::frameBytes() const {
    return static_cast<size_t>(size.area()) + 2 * static_cast<size_t>(chromaSize(*this).area());
}

Y4mHeader parseY4mHeader(const std::string& line, const std::string& name) {
    std::istringstream tokens(line);
    std::string token;
    if (!(tokens >> token) || token != kMagic) throw fileError(name, "not a y4m stream (it does not start with YUV4MPEG2)");
    Y4mHeader header;
    header.size = {0, 0};
    while (tokens >> token) {
        const char tag = token[0];
        const std::string value = token.substr(1);
        if (tag == 'W' || tag == 'H') {
            int side = 0;
            try {
                side = std::stoi(value);
            } catch (const std::exception&) {
                side = 0;
            }
            if (side <= 0 || side > kMaxSide_px)
                throw fileError(name, "y4m header: bad frame " + std::string(tag == 'W' ? "width" : "height") + " '" +
                                            value + "' (1-" + std::to_string(kMaxSide_px) + ")");
            (tag == 'W' ? header.size.width : header.size.height) = side;
        } else if (tag == 'F') {
            int num = 0, den = 0;
            if (!parseRatio(value, num, den)) throw fileError(name, "y4m header: bad frame rate '" + value + "'");
            if (num == 0 && den == 0) continue;  // "unknown": the default rate
            if (num <= 0 || den <= 0) throw fileError(name, "y4m header: bad frame rate '" + value + "'");
            header.fps_num = num;
            header.fps_den = den;
        } else if (tag == 'A') {
            int num = 0, den = 0;
            if (!parseRatio(value, num, den) || num < 0 || den < 0)
                throw fileError(name, "y4m header: bad pixel aspect ratio '" + value + "'");
            if (num > 0 && den > 0 && num != den) header.sar_num = num, header.sar_den = den;
        } else if (tag == 'I') {
            if (value != "p" && value != "?")
                throw fileError(name, "an interlaced y4m stream (I" + value + "): deinterlace it first (ffmpeg -vf yadif)");
        } else if (token == "XCOLORRANGE=FULL") {
            header.full_range = true;
        } else if (tag == 'C') {
            if (value == "420" || value == "420jpeg" || value == "420paldv" || value == "420mpeg2") {
                header.chroma = Y4mChroma::C420;
                header.siting = value == "420mpeg2" ? Y4mSiting::Mpeg2
                                : value == "420paldv" ? Y4mSiting::Paldv
                                : value == "420"      ? Y4mSiting::Unnamed
                                                      : Y4mSiting::Jpeg;
            } else if (value == "422") header.chroma = Y4mChroma::C422;
            else if (value == "444") header.chroma = Y4mChroma::C444;
            else if (value == "mono") header.chroma = Y4mChroma::Mono;
            else
                throw fileError(name, "y4m colour space C" + value + " is not read (8-bit 420, 422, 444 or mono are: "
                                        "ffmpeg -pix_fmt yuv420p)");
        }
    }
    if (header.size.area() == 0) throw fileError(name, "y4m header gives no frame size (W and H)");
    return header;
}

std::string formatY4mHeader(const Y4mHeader& h) {
    const char* siting = h.siting == Y4mSiting::Mpeg2 ? "420mpeg2"
                         : h.siting == Y4mSiting::Paldv ? "420paldv"
                         : h.siting == Y4mSiting::Unnamed ? "420" : "420jpeg";
    const char* chroma = h.chroma == Y4mChroma::C420 ? siting : h.chroma == Y4mChroma::C422 ? "422"
                         : h.chroma == Y4mChroma::C444 ? "444" : "mono";
    return std::string(kMagic) + " W" + std::to_string(h.size.width) + " H" + std::to_string(h.size.height) + " F" +
           std::to_string(h.fps_num) + ":" + std::to_string(h.fps_den) + " Ip A" +
           (h.sar_num > 0 ? std::to_string(h.sar_num) + ":" + std::to_string(h.sar_den) : std::string("1:1")) + " C" + chroma +
           (h.full_range ? " XCOLORRANGE=FULL\n" : " XCOLORRANGE=LIMITED\n");
}

cv::Mat y4mToBgr(const Y4mHeader& h, const unsigned char* planes) {
    const cv::Mat luma(h.size, CV_8UC1, const_cast<unsigned char*>(planes));
    cv::Mat bgr;
    if (h.chroma == Y4mChroma::Mono) {
        cv::Mat grey;
        if (h.full_range) grey = luma;
        else luma.convertTo(grey, CV_8U, 255.0 / 219.0, -16.0 * 255.0 / 219.0);
        cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
        return bgr;
    }
    const cv::Size chroma = chromaSize(h);
    const unsigned char* cb_data = planes + h.size.area();
    cv::Mat cb(chroma, CV_8UC1, const_cast<unsigned char*>(cb_data));
    cv::Mat cr(chroma, CV_8UC1, const_cast<unsigned char*>(cb_data + chroma.area()));
    if (chroma != h.size) {
        cv::resize(cb, cb, h.size, 0, 0, cv::INTER_LINEAR);
        cv::resize(cr, cr, h.size, 0, 0, cv::INTER_LINEAR);
    }
    cv::Mat ycrcb;
    cv::merge(std::vector<cv::Mat>{luma, cr, cb}, ycrcb);
    cv::transform(ycrcb, bgr, ycrcbToBgr(h.full_range));
    return bgr;
}

void bgrToY4m(const Y4mHeader& h, const cv::Mat& bgr, std::string& planes) {
    CV_Assert(bgr.type() == CV_8UC3 && bgr.size() == h.size && h.chroma != Y4mChroma::Mono);
    // In floating point until the planes are 8-bit: subsampled chroma is rounded once, not twice.
    cv::Mat bgr_f, ycrcb;
    bgr.convertTo(bgr_f, CV_32F);
    cv::transform(bgr_f, ycrcb, bgrToYcrcb(h.full_range));
    cv::Mat channels[3];
    cv::split(ycrcb, channels);
    const cv::Size chroma = chromaSize(h);
    if (chroma != h.size)
        for (int c : {1, 2}) cv::resize(channels[c], channels[c], chroma, 0, 0, cv::INTER_AREA);
    planes.resize(h.frameBytes());
    unsigned char* out = reinterpret_cast<unsigned char*>(planes.data());
    for (int c : {0, 2, 1}) {  // Y, Cb, Cr
        cv::Mat plane(channels[c].size(), CV_8UC1, out);
        channels[c].convertTo(plane, CV_8U);
        out += plane.total();
    }
}

Y4mReader::Y4mReader(int fd, std::string name, std::function<bool()> stop)
    : fd_(fd), name_(std::move(name)), stop_(std::move(stop)) {
    std::string line;
    if (!readLine(line, kMaxHeaderBytes, "the y4m header")) throw fileError(name_, "the stream is empty (no y4m header)");
    header_ = parseY4mHeader(line, name_);
    planes_.resize(header_.frameBytes());
}

bool Y4mReader::fill() {
    char chunk[1 << 16];
    for (;;) {
        if (stop_ && stop_()) return false;
        pollfd p{fd_, POLLIN, 0};
        const int ready = poll(&p, 1, kSilencePollMs);
        if (ready < 0 && errno != EINTR) throw fileError(name_, std::string("cannot be read: ") + std::strerror(errno));
        if (ready <= 0) continue;
        const ssize_t got = ::read(fd_, chunk, sizeof chunk);
        if (got < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (got < 0) throw fileError(name_, std::string("cannot be read: ") + std::strerror(errno));
        if (got == 0) return false;
        buffer_.erase(0, buffer_pos_);
        buffer_pos_ = 0;
        buffer_.append(chunk, static_cast<size_t>(got));
        return true;
    }
}

bool Y4mReader::readLine(std::string& line, size_t max_bytes, const char* what) {
    for (;;) {
        const size_t end = buffer_.find('\n', buffer_pos_);
        if (end != std::string::npos) {
            line.assign(buffer_, buffer_pos_, end - buffer_pos_);
            buffer_pos_ = end + 1;
            return true;
        }
        if (buffer_.size() - buffer_pos_ > max_bytes) throw fileError(name_, std::string(what) + " is not a y4m line");
        const bool had_bytes = buffer_.size() > buffer_pos_;
        if (!fill()) {
            if (had_bytes && !(stop_ && stop_())) throw fileError(name_, std::string("the stream ends inside ") + what);
            return false;
        }
    }
}

bool Y4mReader::readExactly(char* data, size_t bytes, const char* what) {
    size_t done = 0;
    while (done < bytes) {
        if (buffer_pos_ == buffer_.size() && !fill()) {
            if (stop_ && stop_()) return false;
            throw fileError(name_, std::string("the stream ends inside ") + what + " (" + std::to_string(done) + " of " +
                                         std::to_string(bytes) + " bytes)");
        }
        const size_t take = std::min(bytes - done, buffer_.size() - buffer_pos_);
        std::memcpy(data + done, buffer_.data() + buffer_pos_, take);
        buffer_pos_ += take;
        done += take;
    }
    return true;
}

bool Y4mReader::read(cv::Mat& frame) {
    std::string line;
    const std::string what = "frame " + std::to_string(frames_ + 1) + " (after " + std::to_string(frames_) + " whole frames)";
    if (!readLine(line, kMaxFrameLineBytes, what.c_str())) return false;
    if (line.rfind("FRAME", 0) != 0 || (line.size() > 5 && line[5] != ' '))
        throw fileError(name_, what + ": expected a FRAME line, found '" + line.substr(0, 16) + "'");
    if (!readExactly(planes_.data(), planes_.size(), what.c_str())) return false;
    frame = y4mToBgr(header_, reinterpret_cast<const unsigned char*>(planes_.data()));
    ++frames_;
    return true;
}

Y4mWriter::Y4mWriter(int fd, std::string name, Y4mHeader header, std::function<bool()> stop)
    : fd_(fd), name_(std::move(name)), header_(std::move(header)), stop_(std::move(stop)) {}

void Y4mWriter::writeAll(const char* data, size_t bytes) {
    while (bytes > 0) {
        pollfd p{fd_, POLLOUT, 0};
        const int ready = poll(&p, 1, kSilencePollMs);
        if (ready <= 0) {
            if (ready < 0 && errno != EINTR) throw fileError(name_, std::string("could not be written: ") + std::strerror(errno));
            if (stop_ && stop_())
                throw StreamStopped(name_ + ": stopped while its reader took nothing; frame " + std::to_string(frames_ + 1) +
                                    " is cut short");
            continue;
        }
        // POLLOUT on a pipe promises room for PIPE_BUF bytes: a write of no more cannot block.
        const ssize_t put = ::write(fd_, data, std::min<size_t>(bytes, PIPE_BUF));
        if (put < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (put < 0 && errno == EPIPE)
            throw BrokenPipeError(name_ + ": the reader closed the stream after " + std::to_string(frames_) + " frames");
        if (put < 0 && (errno == ENOSPC || errno == EFBIG))
            throw DiskFullError(fileError(name_, errno == ENOSPC ? "the disk is full"
                                                                 : "the file size limit is reached (ulimit -f)").what());
        if (put < 0) throw fileError(name_, std::string("could not be written: ") + std::strerror(errno));
        data += put;
        bytes -= static_cast<size_t>(put);
    }
}

void Y4mWriter::write(const cv::Mat& bgr) {
    if (!header_written_) {
        const std::string header = formatY4mHeader(header_);
        writeAll(header.data(), header.size());
        header_written_ = true;
    }
    bgrToY4m(header_, bgr, planes_);
    static const char kFrameLine[] = "FRAME\n";
    writeAll(kFrameLine, sizeof kFrameLine - 1);
    writeAll(planes_.data(), planes_.size());
    ++frames_;
}

}  // namespace analogies
