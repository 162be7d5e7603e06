// SIGINT / SIGTERM / SIGHUP as a flag that long-running commands poll between frames, so that they can
// close their outputs cleanly (exit code 130 says the run was interrupted). SIGPIPE is ignored
// by main() for every command: a closed pipe is an error that the writer reports, not a kill.
#pragma once

namespace analogies::cli {

constexpr int kInterruptedExitCode = 130;
// The reader of the frames on stdout went away (ffmpeg ended, `head` had enough): 128 + SIGPIPE,
// what a shell reports for a program that a broken pipe ends.
constexpr int kBrokenPipeExitCode = 141;

void installInterruptHandler();
bool interrupted();

}  // namespace analogies::cli
