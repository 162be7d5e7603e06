#include "cli/hand_off.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

#include "cli/install_paths.hpp"

namespace analogies::cli {

void handOff(char** argv) {
    const std::string full = fullExecutable();
    std::fflush(stderr);
    execv(full.c_str(), argv);
    std::fprintf(stderr,
                 "analogies: %s: cannot be run (%s); it runs the video commands and the image formats other "
                 "than PNG and JPEG (reinstall the package)\n",
                 full.c_str(), std::strerror(errno));
    std::exit(1);
}

}  // namespace analogies::cli
