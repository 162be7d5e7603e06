// What a command reads and what it writes, each under the option that names it, checked before
// any work: an output is never one of the inputs nor another output (the same file by device
// and inode, after links; for a file not there yet, the same path once its folders' links are
// resolved; an image sequence pattern stands for every file it matches), and a partial file
// that an earlier, killed run left beside an output is named on stderr.
#pragma once
#include <string>
#include <vector>

namespace analogies::cli {

class FileRoles {
public:
    // An empty path adds nothing (an option not given).
    FileRoles& input(const std::string& option, const std::string& path);
    FileRoles& output(const std::string& option, const std::string& path);

    // Throws UsageError naming both options and paths where two roles name one file.
    void check() const;

private:
    struct Role {
        std::string option, path;
    };
    std::vector<Role> inputs_, outputs_;
};

}  // namespace analogies::cli
