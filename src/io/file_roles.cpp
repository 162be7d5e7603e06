#include "io/file_roles.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include "io/image_io.hpp"
#include "io/image_sequence.hpp"
#include "io/partial_file.hpp"
#include "io/still_codecs.hpp"
#include "io/output_names.hpp"

namespace analogies {
namespace fs = std::filesystem;
namespace {

fs::path resolved(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return ec ? fs::absolute(path) : p;
}

// Whether the pattern `a` stands for the file, or for one of the files of the pattern, `b`.
bool patternCovers(const fs::path& a, const std::string& b_path, const fs::path& b) {
    if (a.parent_path() != b.parent_path()) return false;
    if (!isSequencePattern(b_path)) return matchesSequencePattern(a.filename().string(), b.filename().string());
    for (const SequenceFrame& frame : sequenceFrames(b_path))
        if (matchesSequencePattern(a.filename().string(), fs::path(frame.path).filename().string())) return true;
    return false;
}

// The file at `path`, or where path is "-", the file that the stream `stdio` is redirected from
// or to (`-i - < clip.y4m`, `-o - >> clip.y4m`); false where there is none.
bool fileAt(const std::string& path, int stdio, struct stat& st) {
    if (path == "-") return fstat(stdio, &st) == 0 && S_ISREG(st.st_mode);
    return stat(path.c_str(), &st) == 0;
}

// `a_stdio`, `b_stdio`: the stream that "-" means for each (stdin for an input, stdout for an output).
bool sameFile(const std::string& a, int a_stdio, const std::string& b, int b_stdio) {
    struct stat sa {
    }, sb{};
    if (fileAt(a, a_stdio, sa) && fileAt(b, b_stdio, sb)) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    // Two streams: stdin, and stdout (whichever descriptor holds it now).
    if (a == "-" || b == "-") return a == b && (a_stdio == STDIN_FILENO) == (b_stdio == STDIN_FILENO);
    const fs::path ra = resolved(a), rb = resolved(b);
    if (ra == rb) return true;
    if (isSequencePattern(a)) return patternCovers(ra, b, rb);
    if (isSequencePattern(b)) return patternCovers(rb, a, ra);
    return false;
}

// Outputs are written beside their name and renamed onto it: that would put a file in the place
// of a link (leaving its target as it was) or of a device or pipe (/dev/null, as root).
void requireReplaceable(const std::string& option, const std::string& path) {
    struct stat st {};
    if (path == "-" || lstat(path.c_str(), &st) != 0) return;
    if (S_ISLNK(st.st_mode)) {
        std::error_code ec;
        const fs::path target = fs::canonical(path, ec);
        throw UsageError(option + " " + path + " is a symbolic link: the output would replace it, not its target; " +
                         (ec ? std::string("name the file itself") : "name its target, " + target.string()));
    }
    if (!S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
        throw UsageError(option + " " + path + " is a device, a pipe or a socket, not a file" +
                         (option == "-o" ? ": for a stream on stdout, give -o -" : ""));
}

void checkDeviceThere(const std::string& path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) throw IoError(path + ": no such device or file (is v4l2loopback loaded? see README)");
    if (fs::is_directory(status)) throw IoError(path + ": is a folder, not a device");
    // Raw YUYV has no header: only its name tells an earlier run's frames from a user's file,
    // which opening for frames would truncate.
    // The file's own name, not a link's, and no other name of it (a hard link to a user's video).
    const std::string ext = lowerExtension(fs::canonical(path, ec).string());
    struct stat file {};
    const bool other_names = stat(path.c_str(), &file) == 0 && S_ISREG(file.st_mode) && file.st_nlink > 1;
    if (fs::is_regular_file(status) && fs::file_size(path, ec) > 0 &&
        (other_names || (ext != ".yuyv" && ext != ".yuv")))
        throw IoError(path + ": is a file that holds something (" + std::to_string(fs::file_size(path, ec)) +
                      " bytes) and the frames would replace it; give a V4L2 device, a FIFO, an empty file, or a raw "
                      "video file named .yuyv or .yuv");
    struct stat target {
    }, out{};
    if (stat(path.c_str(), &target) == 0 && fstat(STDOUT_FILENO, &out) == 0 && target.st_dev == out.st_dev &&
        target.st_ino == out.st_ino)
        throw IoError(path + ": is this run's stdout, which its messages share; for frames on stdout, -o - (y4m)");
}

}  // namespace

// Frames on stdout go to the descriptor stdoutForFrames() moved them to; fd 1 is stderr by then.
int FileRoles::stream(const Role& output) {
    return output.path == "-" && output.kind == OutputKind::Video ? stdoutForFrames() : STDOUT_FILENO;
}

std::string FileRoles::named(const Role& role, const char* stream) {
    return role.option + " " + role.path + (role.path == "-" ? std::string(" (") + stream + ")" : "");
}

FileRoles& FileRoles::input(const std::string& option, const std::string& path) {
    if (!path.empty()) inputs_.push_back({option, path});
    return *this;
}

FileRoles& FileRoles::output(const std::string& option, const std::string& path, OutputKind kind) {
    if (!path.empty()) outputs_.push_back({option, path, kind});
    return *this;
}

FileRoles& FileRoles::style(const std::string& dir, const std::string& a_path, const std::string& a_prime_path) {
    if (dir.empty()) return input("--a", a_path).input("--ap", a_prime_path);
    for (const char* file : {"A.png", "Ap.png", "style.ini", "thumb.png", "NOTICE.md"})
        input("--style", dir + "/" + file);
    return *this;
}

void FileRoles::check() const {
    for (const Role& out : outputs_) {
        if (out.path == "-") continue;  // stdout: no folder to write in
        try {
            switch (out.kind) {
                case OutputKind::Image:
                    checkImageWritable(out.path);
                    break;
                case OutputKind::Video:
                    checkVideoWritable(out.path);
                    break;
                case OutputKind::Text:
                    checkFolderWritable(out.path);
                    checkPartialName(out.path);
                    break;
                case OutputKind::Folder: {
                    std::error_code ec;
                    // One that is there takes the files itself, whatever its parent's permissions.
                    if (!fs::is_directory(out.path, ec))
                        checkFolderWritable(out.path);
                    else if (access(out.path.c_str(), W_OK) != 0)
                        throw IoError(out.path + ": the folder is not writable");
                    break;
                }
                case OutputKind::Inside:
                    break;
                case OutputKind::Device:
                    checkDeviceThere(out.path);
                    break;
                case OutputKind::Stream: {
                    std::error_code ec;
                    if (!fs::exists(out.path, ec))
                        checkFolderWritable(out.path);
                    else if (fs::is_directory(out.path, ec))
                        throw IoError(out.path + ": is a folder, not a file name");
                    break;
                }
            }
        } catch (const IoError& e) {
            throw UsageError(e.what());
        }
    }
    for (size_t i = 0; i < outputs_.size(); ++i) {
        const Role& out = outputs_[i];
        for (const Role& in : inputs_)
            if (sameFile(in.path, STDIN_FILENO, out.path, stream(out)))
                throw UsageError(named(out, "stdout") + " is the same file as " + named(in, "stdin") +
                                 ": an output must not overwrite an input");
        for (size_t j = 0; j < i; ++j)
            if (sameFile(outputs_[j].path, stream(outputs_[j]), out.path, stream(out)))
                throw UsageError(out.option + " " + out.path + " is the same file as " + outputs_[j].option + " " +
                                 outputs_[j].path + ": give each output its own name");
    }
    for (const Role& out : outputs_)
        if (out.kind != OutputKind::Device && out.kind != OutputKind::Stream && out.kind != OutputKind::Inside)
            requireReplaceable(out.option, out.path);
    for (const Role& out : outputs_)
        for (const Leftover& left : out.path == "-" ? std::vector<Leftover>() : leftoverPartials(out.path))
            std::fprintf(stderr,
                         left.writer_alive ? "%s: %s is another run's, still writing it; whichever finishes last "
                                             "gives the file its content\n"
                                           : "%s: %s was left by a run that was killed; it may hold frames: look "
                                             "at it, then remove it\n",
                         out.path.c_str(), left.path.c_str());
}

void requireExactFormat(const std::string& option, const std::string& path, const MapValues& map) {
    std::vector<std::string> exact = {".png", ".tif", ".tiff", ".ppm", ".pnm"};
    if (map.max_value <= 255) exact.insert(exact.end(), {".bmp", ".dib", ".webp", ".ras", ".sr"});
    const bool video = map.video && sinkKind(path) != SinkKind::ImageSequence;
    if (video) exact = {".mkv", ".avi"};
    const std::string ext = lowerExtension(path);
    if (path != "-" && std::find(exact.begin(), exact.end(), ext) != exact.end()) return;
    const bool lossy =
        path == "-" || stillFormatNamed(path) == StillFormat::Jpeg || ext == ".mp4" || ext == ".y4m";
    std::string why = "a format that does not keep every value exactly";
    if (lossy)
        why = "a lossy format: the values come back changed";
    else if (video)
        why = "not a lossless video format";
    else if (map.max_value > 255)
        why = "at most 8 bits a channel, and the values reach " + std::to_string(map.max_value);
    throw UsageError(option + " " + path + ": " + why + " for " + map.what + "; use " +
                     (video ? ".mkv or .avi (lossless FFV1), or a .png sequence" : ".png or .tif"));
}

}  // namespace analogies
