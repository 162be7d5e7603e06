// Image sequences named by a printf-style pattern (frames/%04d.png): the files it matches, in the
// order of their numbers, wherever the numbers start and whatever gaps they leave.
#pragma once
#include <string>
#include <vector>

namespace analogies {

// A sequence pattern: it holds a %d or %0Nd, and no file has that very name (a real file name
// with a '%' in it is that file). As for printf, "%%" is a literal % (100%%_%04d.png names
// 100%_0001.png).
bool isSequencePattern(const std::string& path);

// `name` is what the pattern's file name part makes of some number (%d and %0Nd: digits).
bool matchesSequencePattern(const std::string& pattern_name, const std::string& name);

// The file name that the pattern's file name part gives `number` (%d, or %0Nd: zero-padded to
// N digits; %Nd: padded with spaces), as printf would, without handing the pattern to printf.
std::string sequenceFileName(const std::string& pattern_name, long number);

// Why a pattern's file name part cannot name the frames written (empty where it can): one %d
// or %0Nd, N at most 18, and no space padding (%5d), which no reader takes back.
std::string outputPatternProblem(const std::string& pattern_name);

struct SequenceFrame {
    long number;
    std::string path;
};
// The files in the pattern's folder that it matches, by number.
std::vector<SequenceFrame> sequenceFrames(const std::string& pattern);

}  // namespace analogies
