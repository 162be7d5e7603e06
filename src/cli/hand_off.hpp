// Two executables, so that a --help takes 0.01 s instead of 0.19, and a small still 0.2 s instead
// of 0.37 (issue 22): `analogies` links the engine with libpng and libjpeg alone (24 shared
// libraries, not 255), and runs image, style, styles and the help itself; analogies-full, beside it, links OpenCV's
// video and image modules and FFmpeg, and runs every command. `analogies` hands the others over by exec, with the same
// arguments, and so does a command of its own that meets what it cannot do (NotInThisExecutable: a TIFF, a clip).
#pragma once

namespace analogies::cli {

// Replaces this process by analogies-full with `argv`; where that fails, says why and exits 1.
[[noreturn]] void handOff(char** argv);

}  // namespace analogies::cli
