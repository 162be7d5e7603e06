// A request that cannot be done as asked: the asker's fault, not the files' (an option out of
// range, an output that is also an input). The command line prints it as one line and exits 2;
// the live window shows it.
#pragma once
#include <stdexcept>

namespace analogies {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace analogies
