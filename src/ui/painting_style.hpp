// A style made from a painting dropped on the live window: A' is the painting (long side at most
// 800 px) and A the painting with its strokes smoothed away (painting_pair.hpp), as
// `analogies style make --painting` makes it.
#pragma once
#include <string>

namespace analogies::ui {

// Where the live window keeps the styles it makes, under the current folder.
constexpr const char* kMadeStylesRoot = "analogies-styles";

// Writes the style folder `parent`/<the painting's file stem> (then -2, -3, ... where that
// exists), creating `parent` where it is missing; returns the folder. Throws IoError.
std::string makePaintingStyle(const std::string& painting_path, const std::string& parent);

}  // namespace analogies::ui
