#include "cli/hand_off.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "cli/install_paths.hpp"
#include "cli/printable.hpp"
#include "io/image_io.hpp"

namespace analogies::cli {

void handOff(char** argv) {
    std::string full;
    try {
        full = fullExecutable();
    } catch (const IoError& e) {  // no /proc: this executable's own place is unknown
        std::fprintf(stderr, "analogies: %s\n", printable(e.what()).c_str());
        std::exit(1);
    }
    // A copy or link of this executable under the other's name would exec itself for ever.
    std::error_code ec;
    if (std::filesystem::equivalent(full, "/proc/self/exe", ec)) {
        std::fprintf(stderr, "analogies: %s: is this executable itself, not analogies-full (reinstall the package)\n",
                     full.c_str());
        std::exit(1);
    }
    execv(full.c_str(), argv);
    std::fprintf(stderr,
                 "analogies: %s: cannot be run (%s); it runs the video commands and the image formats other than "
                 "PNG and JPEG (reinstall the package)\n",
                 full.c_str(), std::strerror(errno));
    std::exit(1);
}

}  // namespace analogies::cli
