// What a message says of a file name or a decoder's note, made safe for a terminal.
#pragma once
#include <string>

namespace analogies::cli {

// Control bytes (a newline, an escape sequence) as \xNN: a message stays one line and cannot
// drive the terminal, whatever a file is named.
std::string printable(const std::string& message);

}  // namespace analogies::cli
