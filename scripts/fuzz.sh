#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS (default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
command -v clang++ >/dev/null || { echo "fuzz: needs clang++ (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DBUILD_TESTING=OFF \
  -DANALOGIES_FUZZ=ON -DCMAKE_CXX_FLAGS="-O1 -g -fsanitize=fuzzer-no-link,address,undefined" >/dev/null
cmake --build build-fuzz -j2 --target fuzz_args fuzz_style_pair fuzz_style_settings fuzz_still_codecs
for target in args style_pair style_settings still_codecs; do
  corpus="build-fuzz/corpus/$target"
  mkdir -p "$corpus"
  echo "== fuzz_$target, $seconds s"
  # -close_fd_mask=1: the parser prints --help to stdout whenever the input asks for it
  "./build-fuzz/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -rss_limit_mb=4096 -close_fd_mask=1 \
    "$corpus" "tests/fuzz/seeds/$target" 2>&1 | tail -2
done
