#include "style/style_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include "io/image_io.hpp"
#include "io/partial_file.hpp"

namespace analogies {
namespace fs = std::filesystem;

bool isStyleFolder(const std::string& dir) {
    std::error_code ec;
    return fs::is_regular_file(fs::path(dir) / "A.png", ec) && fs::is_regular_file(fs::path(dir) / "Ap.png", ec);
}

StyleFolder openStyleFolder(const std::string& dir) {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw IoError(dir + ": a file, not a style folder");
    if (!fs::is_directory(dir, ec)) throw IoError(dir + ": no such style folder");
    if (!isStyleFolder(dir)) throw IoError(dir + ": not a style folder (it needs A.png and Ap.png)");
    StyleFolder folder;
    folder.dir = dir;
    folder.name = fs::path(dir).lexically_normal().filename().string();
    if (folder.name.empty()) folder.name = fs::path(dir).lexically_normal().parent_path().filename().string();
    if (fs::exists(folder.settingsPath(), ec) || fs::is_symlink(folder.settingsPath(), ec))
        folder.settings = readStyleSettings(folder.settingsPath());
    return folder;
}

StyleListing listStyleFolders(const std::vector<std::string>& roots) {
    StyleListing listing;
    for (const std::string& root : roots) {
        std::vector<std::string> dirs;
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(root, ec))
            if (isStyleFolder(entry.path().string())) dirs.push_back(entry.path().string());
        std::sort(dirs.begin(), dirs.end());
        for (const std::string& dir : dirs) {
            try {
                listing.styles.push_back(openStyleFolder(dir));
            } catch (const IoError& e) {
                listing.problems.push_back(e.what());
            }
        }
    }
    return listing;
}

cv::Mat styleThumbnail(const cv::Mat& a_prime) {
    const double scale = 160.0 / std::max(a_prime.cols, a_prime.rows);
    cv::Mat thumb;
    cv::resize(a_prime, thumb, cv::Size(), scale, scale, cv::INTER_AREA);
    return thumb;
}

std::string noticeTemplate(const std::string& name, const std::string& source, const std::string& how_a) {
    // clang-format off: one line of the file a line here
    return "# " + name + "\n\n"
           "- Artwork: (title, year)\n"
           "- Artist: (name, and the year they died)\n"
           "- Source: " + source + "\n"
           "- Licence: (public domain? state the basis)\n"
           "- How A was made: " + how_a + "\n";
    // clang-format on
}

void checkStyleFolderWritable(const std::string& dir, bool replace) {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw IoError(dir + ": exists and is not a folder");
    if (fs::exists(dir, ec) && !replace) throw IoError(dir + ": the folder exists (--force replaces its style files)");
    if (fs::exists(dir, ec) && !isStyleFolder(dir) && !fs::is_empty(dir, ec)) {
        std::string replaced;
        for (const char* file : {"A.png", "Ap.png", "thumb.png", "style.ini"})
            if (fs::exists(fs::path(dir) / file, ec)) replaced += std::string(replaced.empty() ? "" : ", ") + file;
        throw IoError(dir + ": not a style folder (it has no A.png and Ap.png)" +
                      (replaced.empty() ? std::string(" but other files") : "; --force would replace its " + replaced) +
                      ": --force replaces a style folder's files only; give a new folder");
    }
    checkFolderWritable(dir);
}

namespace {

// Renames the finished folder `from` onto `target`, which must still not exist: another run's
// is kept. `named`: the folder as the user gave it.
void renameNewFolder(const std::string& from, const std::string& target, const std::string& named) {
    if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) == 0) return;
    int error = errno;
    std::error_code ec;
    if (error == EINVAL) {  // a file system without it (NFS): a look, then a plain rename
        if (fs::exists(target, ec)) {
            error = EEXIST;
        } else {
            fs::rename(from, target, ec);
            if (!ec) return;
            error = ec.value() == ENOTEMPTY ? EEXIST : ec.value();  // another run's, made between
        }
    }
    throw IoError(named + (error == EEXIST ? std::string(": another run made the folder meanwhile: it is kept")
                                           : std::string(": the folder could not be made: ") + std::strerror(error)));
}

}  // namespace

std::string folderName(std::string dir) {
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    return dir;
}

void writeStyleFolder(const std::string& dir, const NewStyle& style, bool replace) {
    checkStyleFolderWritable(dir, replace);
    if (style.a.size() != style.a_prime.size()) throw IoError(dir + ": A and A' differ in size");
    std::error_code ec;
    const std::string target = folderName(dir);  // a partial name goes beside it
    const bool created = !fs::exists(target, ec);
    // A new folder is made under a partial name and renamed into place whole: a run that fails or
    // is killed leaves no half-made style to be mistaken for one, nor one that blocks the next run.
    const std::string into = created ? createPartialFolder(target) : target;
    try {
        if (access(into.c_str(), W_OK) != 0) throw IoError(dir + ": the folder is not writable");
        const std::string base = into + "/";
        writeImage(base + "A.png", style.a);
        writeImage(base + "Ap.png", style.a_prime);
        writeImage(base + "thumb.png", styleThumbnail(style.a_prime));
        writeTextFile(base + "style.ini", formatStyleSettings(style.settings));
        if (!fs::exists(base + "NOTICE.md", ec)) writeTextFile(base + "NOTICE.md", style.notice);
        if (created) renameNewFolder(into, target, dir);
    } catch (...) {  // an encoder's own exception too: nothing half-made is left
        if (created) fs::remove_all(into, ec);
        throw;
    }
}

void saveStyleSettings(const StyleFolder& folder, const StyleSettings& settings) {
    writeTextFile(folder.settingsPath(), formatStyleSettings(settings));
}

}  // namespace analogies
