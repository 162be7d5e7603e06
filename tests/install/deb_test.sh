#!/usr/bin/env bash
# Builds the Debian package from BUILD with cpack, checks its files and fields (VERSION), and runs
# the executable from the package's files extracted into a temporary root.
set -euo pipefail
build=$1 version=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" >/dev/null
deb=$tmp/analogies_${version}_$(dpkg --print-architecture).deb
[ -f "$deb" ] || fail "cpack made no $deb: $(ls "$tmp")"
contents=$(dpkg-deb -c "$deb")
for file in usr/bin/analogies usr/bin/analogies-full usr/share/analogies/styles/oil/A.png usr/share/analogies/shaders/frame.vert \
            usr/share/analogies/shaders/frame.frag usr/share/analogies/recordings/demo.mp4 \
            usr/share/analogies/recordings/NOTICE.md usr/share/doc/analogies/copyright; do
  grep -q " \./$file\$" <<<"$contents" || fail "$deb holds no $file"
done
for field in Package:analogies Version:$version Section:graphics; do
  [ "$(dpkg-deb -f "$deb" "${field%%:*}")" = "${field#*:}" ] || fail "$deb: ${field%%:*} is not ${field#*:}"
done
depends=$(dpkg-deb -f "$deb" Depends)
grep -q 'libopencv-core406' <<<"$depends" || fail "$deb: Depends ($depends) names no libopencv-core406"

dpkg-deb -x "$deb" "$tmp/root"
bash "$(dirname "$0")/check_installed.sh" "$tmp/root/usr"
