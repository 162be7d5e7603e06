#!/usr/bin/env bash
# Soak: FRAMES (default 10000) frames through the live pipeline, headless, from a looping file,
# every frame processed (lock-step). Prints the stats line of every 30th second (fps, resident
# memory) and the summary with the peak, and fails (exit 1) where memory keeps growing: the
# resident size at the end more than GROWTH_MIB (default 8) above its size a quarter of the way in
# (the start-up's allocations are done by then).
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-10000}
clip=${2:-recordings/demo.mp4}
growth_mib=${GROWTH_MIB:-8}
./build/analogies live --headless --lock-step -i "$clip" --size 160x120 --frames "$frames" |
  awk -v growth="$growth_mib" '
    NR == 2 || NR % 30 == 0 || /^live:/ { print }
    match($0, /rss [0-9.]+ MiB/) { rss[++n] = substr($0, RSTART + 4, RLENGTH - 8) + 0 }
    END {
      if (n < 8) { print "soak: too short to judge memory (" n " samples; give more frames)"; exit 0 }
      quarter = rss[int(n / 4)]; last = rss[n]
      printf "soak: resident %.0f MiB a quarter of the way in, %.0f MiB at the end (bar: growth <= %d MiB)\n", quarter, last, growth
      if (last - quarter > growth) { print "soak: FAILED: memory keeps growing"; exit 1 }
    }'
