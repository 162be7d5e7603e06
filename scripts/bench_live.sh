#!/usr/bin/env bash
# The live app's figures on the bundled 320x240 clip: the same pipeline headless and with the
# window (under Xvfb where there is no display), one after the other, SECONDS each (default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
echo "== headless, ${seconds} s"
./build/analogies live --headless --seconds "$seconds" | tail -1
echo "== window, ${seconds} s"
if [ -n "${DISPLAY:-}" ]; then
  ./build/analogies live --seconds "$seconds" | tail -2
else
  xvfb-run -a -s "-screen 0 1280x800x24" ./build/analogies live --seconds "$seconds" | tail -2
fi
