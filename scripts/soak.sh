#!/usr/bin/env bash
# Soak: FRAMES (default 10000) frames through the live pipeline, headless, from a looping file,
# every frame processed (lock-step). Prints the stats line of every 30th second (fps, resident
# memory) and the summary with the peak: memory must not grow over the run.
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-10000}
clip=${2:-recordings/demo.mp4}
./build/analogies live --headless --lock-step -i "$clip" --size 160x120 --frames "$frames" |
  awk 'NR == 2 || NR % 30 == 0 || /^live:/'
