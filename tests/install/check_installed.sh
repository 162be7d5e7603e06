#!/usr/bin/env bash
# Runs an installed analogies (PREFIX/bin/analogies, its data in PREFIX/share/analogies) in a
# temporary folder with no checkout beside it, and checks what it writes; then with
# ANALOGIES_STYLES, which moves the styles folder.
set -euo pipefail
prefix=$1
exe=$prefix/bin/analogies data=$prefix/share/analogies
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
unset ANALOGIES_STYLES

fail() { echo "FAIL: $*" >&2; exit 1; }
# WxH of an image, or of a video's first stream
size() { ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=s=x:p=0 "$1"; }

"$exe" styles | grep -q '^  oil .*(the default)$' || fail "analogies styles: no default style oil"
ffmpeg -v error -i "$data/recordings/demo.png" -vf scale=64:48 photo.png
"$exe" image --style oil --b photo.png -o out.png
[ "$(size out.png)" = 64x48 ] || fail "image: out.png is '$(size out.png)', not 64x48"
"$exe" video --style oil -i "$data/recordings/demo.mp4" --frames 3 --size 64x48 -o out.mkv >/dev/null
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 out.mkv)
[ "$frames" = 3 ] && [ "$(size out.mkv)" = 64x48 ] || fail "video: out.mkv has $frames frames of '$(size out.mkv)', not 3 of 64x48"

mkdir mine
cp -r "$data/styles/oil" mine/copied
listed=$(ANALOGIES_STYLES=$work/mine "$exe" styles)
[ "$(awk '{print $1}' <<<"$listed")" = copied ] || fail "ANALOGIES_STYLES=$work/mine: analogies styles lists: $listed"
ANALOGIES_STYLES=$work/mine "$exe" image --style copied --b photo.png -o mine.png
[ "$(size mine.png)" = 64x48 ] || fail "ANALOGIES_STYLES: image --style copied wrote no 64x48 mine.png"
