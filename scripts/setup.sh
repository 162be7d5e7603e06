#!/usr/bin/env bash
# Installs the Debian 12 packages the build and the tests need, only those missing, and fetches
# the tests' footage and photos (scripts/fetch_test_data.sh).
set -euo pipefail
packages=(cmake g++ make pkg-config libopencv-dev libflann-dev liblz4-dev libpng-dev libjpeg-dev libgtest-dev ffmpeg
          libavformat-dev libavcodec-dev libavutil-dev libswresample-dev libswscale-dev  # video files and their audio
          libglfw3-dev libimgui-dev libgl-dev libgl1-mesa-dri xvfb xauth xdotool
          libx11-dev   # libx11-dev: the GUI test builds an XDND drag source to drop files on the window
          opencv-data) # the frontal-face Haar cascade that eval style and the face tests measure with
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: run as root (or with sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
bash "$(dirname "$0")/fetch_test_data.sh"
