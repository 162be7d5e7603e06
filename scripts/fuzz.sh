#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS (default 60).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
command -v clang++ >/dev/null || { echo "fuzz: needs clang++ (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DBUILD_TESTING=OFF \
  -DANALOGIES_FUZZ=ON -DCMAKE_CXX_FLAGS="-O1 -g -fsanitize=fuzzer-no-link,address,undefined" >/dev/null
cmake --build build-fuzz -j2 --target fuzz_args fuzz_style_pair
for target in fuzz_args fuzz_style_pair; do
  mkdir -p "build-fuzz/corpus/$target"
  echo "== $target, $seconds s"
  "./build-fuzz/tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=4096 "build-fuzz/corpus/$target" 2>&1 | tail -3
done
