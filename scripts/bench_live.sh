#!/usr/bin/env bash
# The live app's figures at 320x240 on a clip (default: the bundled one), paced at the clip's own
# rate: the same pipeline headless and with the window (under Xvfb where there is no display),
# one after the other, SECONDS each (default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
clip=${2:-recordings/demo.mp4}
run=(./build/analogies live -i "$clip" --size 320x240 --seconds "$seconds")
echo "== $clip headless, ${seconds} s"
"${run[@]}" --headless | tail -1
echo "== $clip window, ${seconds} s"
if [ -n "${DISPLAY:-}" ]; then
  "${run[@]}" | tail -2
else
  xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}" | tail -2
fi
