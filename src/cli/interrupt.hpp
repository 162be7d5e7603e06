// SIGINT / SIGTERM / SIGHUP as a flag that long-running commands poll between frames, so that they can
// close their outputs cleanly (exit code 130 says the run was interrupted).
#pragma once

namespace analogies::cli {

constexpr int kInterruptedExitCode = 130;

void installInterruptHandler();
bool interrupted();

}  // namespace analogies::cli
