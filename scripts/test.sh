#!/usr/bin/env bash
# The README's test command, and what CI runs. Installs what is missing, then:
#   1. Release: the whole suite;
#   2. Asan (AddressSanitizer + UndefinedBehaviorSanitizer): every test but the quality
#      measurements, which run the same engine code on larger frames and take a quarter of an
#      hour under ASan (so they are not built there), and the packaging tests (install), which
#      package and move the executable that the other tests run;
#   3. Tsan (ThreadSanitizer): the pipeline's in-process thread tests and the engine's workers
#      (on two std::threads: tests/support/thread_backend.hpp), the only executable built there.
# Each build keeps its own folder, so a second run rebuilds only what changed. ctest runs two
# tests at a time: most of them wait on a child process, a pipe or a window, not on the CPU.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

stage() { printf '\n== %s\n' "$*"; }

stage "Release: the whole suite"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build -j2 --output-on-failure

stage "AddressSanitizer + UndefinedBehaviorSanitizer: all but the quality and packaging tests"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Asan -DANALOGIES_QUALITY_TESTS=OFF
cmake --build build-asan -j2
ctest --test-dir build-asan -j2 --output-on-failure -LE install

stage "ThreadSanitizer: the live pipeline's threads"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Tsan
cmake --build build-tsan -j2 --target threads_tests
TSAN_OPTIONS="suppressions=$PWD/tests/tsan.supp halt_on_error=1" \
  ctest --test-dir build-tsan -j2 --output-on-failure -L threads
