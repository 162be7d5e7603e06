#!/usr/bin/env bash
# Soak: FRAMES (default 10000) frames through the live pipeline, headless, from a looping file,
# every frame processed (lock-step). Prints the first and last stats lines (fps, resident memory)
# and the summary with the peak: memory must not grow over the run.
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-10000}
clip=${2:-recordings/demo.mp4}
log=$(mktemp)
./build/analogies live --headless --lock-step -i "$clip" --size 160x120 --frames "$frames" > "$log"
echo "first seconds:"; sed -n '2,4p' "$log"
echo "last seconds:"; tail -n 4 "$log" | head -n 3
tail -n 1 "$log"
rm -f "$log"
