#include "cli/install_paths.hpp"

#include <cstdlib>
#include <filesystem>

#include "io/image_io.hpp"

namespace analogies::cli {
namespace fs = std::filesystem;
namespace {

// The running executable, its links resolved.
fs::path executable() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw IoError("/proc/self/exe: cannot be read (" + ec.message() + "), so the folder of this executable (its data, analogies-full) cannot be found");
    return exe;
}

// The folder above the executable's: PREFIX of PREFIX/bin/analogies, or CHECKOUT of CHECKOUT/build/analogies.
fs::path aboveExecutable() { return executable().parent_path().parent_path(); }

// styles/ marks it: every command but the window's needs only that, and the window names a
// missing shader itself.
bool holdsData(const fs::path& dir) {
    std::error_code ec;
    return fs::is_directory(dir / "styles", ec);
}

}  // namespace

std::string dataRoot() {
    const fs::path above = aboveExecutable(), installed = above / "share/analogies";
    for (const fs::path& dir : {installed, above})
        if (holdsData(dir)) return dir.string();
    throw IoError("no data folder (with styles/) for " + executable().string() + ": looked in " + installed.string() +
                  " and " + above.string());
}

std::string stylesRoot() {
    const char* env = std::getenv("ANALOGIES_STYLES");
    return env && *env ? env : dataRoot() + "/styles";
}

std::string shadersDir() { return dataRoot() + "/shaders"; }

std::string demoClip() { return dataRoot() + "/recordings/demo.mp4"; }

std::string demoStill() { return dataRoot() + "/recordings/demo.png"; }

std::string fullExecutable() { return (executable().parent_path() / "analogies-full").string(); }

std::string testDataDir(const std::vector<std::string>& needed, const std::string& option) {
    const fs::path dir = aboveExecutable() / "tests/data/debian";
    std::error_code ec;
    for (const std::string& file : needed)
        if (!fs::is_regular_file(dir / file, ec))
            throw IoError((dir / file).string() + ": missing (scripts/setup.sh in the checkout fetches it); give " +
                          option);
    return dir.string();
}

}  // namespace analogies::cli
