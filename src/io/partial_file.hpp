// Outputs are written under a hidden name beside their final one,
// `.<stem>.partial-<pid>-<6 random>.<ext>`, and renamed into place when complete: a failed run
// never leaves a broken file under the name asked for, and the name is unique to its run
// (created exclusively), so two runs that write the same output never write into one file. The
// extension stays last: encoders pick the format by it.
#pragma once
#include <string>
#include <vector>

namespace analogies {

// Throws IoError naming `path` where the partial file's name would be longer than the folder's
// file system allows (NAME_MAX), or where `path` is a folder.
void checkPartialName(const std::string& path);

// Creates the partial file for `path`, empty, and returns its path. Throws IoError with the
// system's reason.
std::string createPartialFile(const std::string& path);

// The same for an image sequence's frames: a folder of that name, created empty. Throws IoError.
std::string createPartialFolder(const std::string& pattern);

// A file open for reading and writing on the device of `path`'s folder, with no name where the
// file system can make one (O_TMPFILE), else with a partial name removed at once: it never
// outlives the process, even one killed with SIGKILL. -1 with errno where it cannot be made.
int openNamelessFile(const std::string& path);

struct Leftover {
    std::string path;
    bool writer_alive = false;  // the process that made it is still running (another run's work)
};

// Partial files beside `path` that other runs made: running ones, or runs killed before they
// could clean up. By name.
std::vector<Leftover> leftoverPartials(const std::string& path);

}  // namespace analogies
