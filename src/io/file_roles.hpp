// What a command reads and what it writes, each under the option that names it, checked before
// any work (bad usage: exit 2): every output can be written (its folder exists and is writable,
// its name fits beside its partial file, it is no folder, its format has a writer, and it is no
// symbolic link, device or pipe, which the rename onto its name would replace); no output is
// one of the inputs nor another output (the same file by device and inode, after links; for a
// file not there yet, the same path once its folders' links are resolved; an image sequence
// pattern stands for every file it matches); and a partial file that another run left beside
// an output is named on stderr.
#pragma once
#include <string>
#include <vector>

#include "io/usage_error.hpp"

namespace analogies {

enum class OutputKind {
    Image,   // a still format (.png, .jpg, .tif, ...)
    Video,   // .mp4, .mkv, .avi
    Text,    // any name
    Folder,  // a folder to create (its parent must exist)
    Inside,  // a file in a folder still to be made: compared, not checked for writing
    Device,  // a device, FIFO or file written in place (--virtual-camera): it must be there, no folder,
             // and a file that is not empty must be raw video by its name (.yuyv, .yuv)
    Stream,  // a file, FIFO or device written in place as it goes (--progress FILE), no folder
};

class FileRoles {
public:
    // An empty path adds nothing (an option not given).
    FileRoles& input(const std::string& option, const std::string& path);
    FileRoles& output(const std::string& option, const std::string& path, OutputKind kind);
    // Every file of a style folder (A.png, Ap.png, style.ini, thumb.png, NOTICE.md), or the --a/--ap pair.
    FileRoles& style(const std::string& dir, const std::string& a_path, const std::string& a_prime_path);

    // Throws UsageError naming both options and paths where two roles name one file.
    void check() const;

private:
    struct Role {
        std::string option, path;
        OutputKind kind = OutputKind::Inside;
    };
    // The descriptor that "-" names as this output.
    static int stream(const Role& output);
    // "-o out.mkv", "-i - (stdin)".
    static std::string named(const Role& role, const char* stream);
    std::vector<Role> inputs_, outputs_;
};

// What a map written by --save-source-map or --save-modes holds, for the format check below.
struct MapValues {
    std::string what;     // "the source map's coordinates"
    int max_value = 255;  // the largest value a channel takes
    bool video = false;   // written by a VideoWriter (else one still image)
};

// Throws UsageError naming `option` where `path`'s format cannot hold the map exactly: a lossy
// one (JPEG, H.264, y4m's 4:2:0), or one of 8 bits a channel where a value may exceed 255. Call
// before the work.
void requireExactFormat(const std::string& option, const std::string& path, const MapValues& map);

}  // namespace analogies
