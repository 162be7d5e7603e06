// Where the executable's bundled files are, found at run time from the executable's own place
// (/proc/self/exe), never from a path compiled in: an installed tree (PREFIX/bin/analogies beside
// PREFIX/share/analogies) or a build folder of a checkout (CHECKOUT/build/analogies).
#pragma once
#include <string>
#include <vector>

namespace analogies::cli {

// The folder that holds styles/, shaders/ and recordings/: ../share/analogies from the
// executable's folder, else that folder's parent (a checkout). Throws IoError naming both where
// neither holds styles/.
std::string dataRoot();

// The bundled styles' folder: $ANALOGIES_STYLES, or dataRoot()'s styles/.
std::string stylesRoot();
// The live window's GLSL.
std::string shadersDir();
// The bundled demo clip, and its first frame as the demo still.
std::string demoClip();
std::string demoStill();

// analogies-full, beside this executable (hand_off.hpp).
std::string fullExecutable();

// The tests' footage and photos, for bench quality: tests/data/debian of the checkout the
// executable was built in (scripts/setup.sh fetches them). Throws IoError naming the first of
// `needed` (paths under it) that is missing there, and `option` to give instead.
std::string testDataDir(const std::vector<std::string>& needed, const std::string& option);

}  // namespace analogies::cli
