#!/usr/bin/env bash
# cmake --install BUILD into a temporary prefix, then moved elsewhere: the installed executable
# carries no path of the SOURCE tree, finds its data beside itself wherever the tree lies (the
# window's shaders too), and says where it looked when the data is not there.
set -euo pipefail
build=$1 source=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/installed" >/dev/null
mv "$tmp/installed" "$tmp/moved"
exe=$tmp/moved/bin/analogies
# Debug information names the sources; what the program can read does not. A sanitizer's checks
# carry their source locations (-fmacro-prefix-map does not reach them): no such check there.
if readelf -d "$exe" | grep -qE 'lib(a|t|ub)san'; then
  echo "note: $exe is a sanitizer build, whose checks name the sources: not looked for"
else
  strip -o "$tmp/stripped" "$exe"
  if strings "$tmp/stripped" | grep -F "$source"; then fail "$exe names the source tree $source"; fi
fi
bash "$(dirname "$0")/check_installed.sh" "$tmp/moved"
# The live window under Xvfb: its shaders and the default clip, the demo, from the moved tree.
# (Under AddressSanitizer the GL driver leaks a few bytes at exit: no leak check, as in gui_test.)
(cd "$tmp" && ASAN_OPTIONS=detect_leaks=0 sh "$(dirname "$0")/../support/xvfb_run.sh" \
   "$exe" live --frames 20 --size 64x48 --screenshot-after 2 --screenshot shot.png >/dev/null)
[ -s "$tmp/shot.png" ] && [ -s "$tmp/shot-output.png" ] || fail "live: no screenshot from the window"

mkdir -p "$tmp/lone/bin"
cp "$exe" "$tmp/lone/bin/"
if error=$(cd "$tmp" && "$tmp/lone/bin/analogies" styles 2>&1); then fail "a lone executable listed styles: $error"; fi
grep -qF "looked in $tmp/lone/share/analogies and $tmp/lone" <<<"$error" || fail "a lone executable said: $error"
