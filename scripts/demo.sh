#!/usr/bin/env bash
# Installs what is missing, builds, and starts the live preview on the bundled clip of a person
# (recordings/person.mp4) with the default style; options are passed to `live`, and -i CLIP or
# --camera DEVICE replaces the clip.
# Where there is no display it runs the same pipeline headless for ten seconds and writes the
# recording to out/demo.mkv (and out/demo.png, the bundled still stylized).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target analogies
mkdir -p out
case " $* " in  # the person clip, unless a source is given
  *" -i "* | *" --camera "*) ;;
  *) set -- -i recordings/person.mp4 "$@" ;;
esac
if [ -n "${DISPLAY:-}" ]; then
  ./build/analogies live "$@"
else
  echo "demo: no display, running headless (see README)"
  ./build/analogies image --b recordings/demo.png -o out/demo.png
  ./build/analogies live --headless --seconds 10 --record out/demo.mkv "$@"
  echo "demo: wrote out/demo.png and out/demo.mkv"
fi
