#!/usr/bin/env bash
# Installs what is missing, builds, and stylizes the bundled demo image with the default style.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2 --target analogies
mkdir -p out
./build/analogies image --style pastel --b styles/pastel/B.png -o out/demo.png
echo "demo: wrote out/demo.png"
