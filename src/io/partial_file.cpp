#include "io/partial_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

#include "io/image_io.hpp"

namespace analogies {
namespace fs = std::filesystem;
namespace {

constexpr const char* kMarker = ".partial-";
constexpr size_t kUnique = 6;
constexpr size_t kPidDigits = 10;  // pid_t's largest, for the name length check

std::string uniquePart() {
    static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
    static thread_local std::mt19937 random{std::random_device{}()};
    std::uniform_int_distribution<size_t> pick(0, sizeof kAlphabet - 2);
    std::string part(kUnique, 'x');
    for (char& c : part) c = kAlphabet[pick(random)];
    return std::to_string(getpid()) + "-" + part;
}

fs::path folderOf(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

// Everything before the unique part, and after it.
std::string prefixOf(const fs::path& target) { return "." + target.stem().string() + kMarker; }

// A zombie (killed, not yet reaped) has written its last byte: not running.
bool processRunning(long pid) {
    if (pid <= 0 || (kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM)) return false;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return true;
    const size_t name_end = line.rfind(')');
    const char state = name_end != std::string::npos && name_end + 2 < line.size() ? line[name_end + 2] : 'R';
    return state != 'Z' && state != 'X';
}

}  // namespace

void checkPartialName(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw IoError(path + ": is a folder, not a file name");
    const fs::path target(path);
    const long name_max = pathconf(folderOf(path).c_str(), _PC_NAME_MAX);
    const size_t limit = name_max > 0 ? static_cast<size_t>(name_max) : 255;
    const size_t length = prefixOf(target).size() + kPidDigits + 1 + kUnique + target.extension().string().size();
    if (target.filename().string().size() > limit)
        throw IoError(path + ": the file name is " + std::to_string(target.filename().string().size()) +
                      " bytes, longer than the " + std::to_string(limit) + " its folder allows");
    if (length > limit)
        throw IoError(path + ": the file name is too long: its partial file would need " + std::to_string(length) +
                      " bytes of the " + std::to_string(limit) + " its folder allows (shorten it by " +
                      std::to_string(length - limit) + ")");
}

namespace {

// Makes the first name not taken; `make` returns 0, or -1 with errno set.
template <typename Make>
std::string createUnique(const std::string& path, Make make) {
    checkPartialName(path);
    const fs::path target(path);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string name =
            (folderOf(path) / (prefixOf(target) + uniquePart() + target.extension().string())).string();
        if (make(name) == 0) return name;
        if (errno != EEXIST) throw IoError(path + ": could not be created: " + std::strerror(errno));
    }
    throw IoError(path + ": could not be created: no free partial file name");
}

}  // namespace

std::string createPartialFile(const std::string& path) {
    // open(O_EXCL) rather than mkstemps: the file gets the umask's permissions, as the output
    // it becomes should.
    return createUnique(path, [](const std::string& name) {
        const int fd = open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        return fd >= 0 ? close(fd) : -1;
    });
}

std::string createPartialFolder(const std::string& pattern) {
    return createUnique(pattern, [](const std::string& name) { return mkdir(name.c_str(), 0777); });
}

std::vector<Leftover> leftoverPartials(const std::string& path) {
    const fs::path target(path);
    const std::string prefix = prefixOf(target), extension = target.extension().string();
    // Before partial names were unique, every run's was `.<stem>.partial<ext>`.
    const std::string old_name = "." + target.stem().string() + ".partial" + extension;
    std::vector<Leftover> found;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folderOf(path), ec)) {
        const std::string name = entry.path().filename().string();
        if (name == old_name) {
            found.push_back({entry.path().string(), false});
            continue;
        }
        if (name.rfind(prefix, 0) != 0 || name.size() < prefix.size() + extension.size() ||
            name.compare(name.size() - extension.size(), extension.size(), extension) != 0)
            continue;
        // <pid>-<unique>
        const std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - extension.size());
        const size_t dash = middle.find('-');
        if (dash == std::string::npos || dash == 0 || middle.size() != dash + 1 + kUnique ||
            middle.find_first_not_of("0123456789") != dash)
            continue;
        found.push_back({entry.path().string(), processRunning(std::stol(middle.substr(0, dash)))});
    }
    std::sort(found.begin(), found.end(), [](const Leftover& a, const Leftover& b) { return a.path < b.path; });
    return found;
}

int openNamelessFile(const std::string& path) {
    const std::string parent = std::filesystem::path(path).parent_path().string();
    const int fd = open(parent.empty() ? "." : parent.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd >= 0 || (errno != EOPNOTSUPP && errno != EISDIR && errno != ENOENT)) return fd;
    const std::string named = createPartialFile(path);
    const int named_fd = open(named.c_str(), O_RDWR | O_CLOEXEC);
    const int saved = errno;
    unlink(named.c_str());
    errno = saved;
    return named_fd;
}

}  // namespace analogies
