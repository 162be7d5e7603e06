#!/usr/bin/env bash
# cmake --install BUILD into a temporary prefix, then moved elsewhere: the installed executable
# carries no path of the SOURCE tree, finds its data beside itself wherever the tree lies, and
# says where it looked when the data is not there.
set -euo pipefail
build=$1 source=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/installed" >/dev/null
mv "$tmp/installed" "$tmp/moved"
exe=$tmp/moved/bin/analogies
# Debug information (the Asan build's) names the sources; what the program can read does not.
strip -o "$tmp/stripped" "$exe"
if strings "$tmp/stripped" | grep -F "$source"; then fail "$exe names the source tree $source"; fi
bash "$(dirname "$0")/check_installed.sh" "$tmp/moved"

mkdir -p "$tmp/lone/bin"
cp "$exe" "$tmp/lone/bin/"
if error=$(cd "$tmp" && "$tmp/lone/bin/analogies" styles 2>&1); then fail "a lone executable listed styles: $error"; fi
grep -qF "looked in $tmp/lone/share/analogies and $tmp/lone" <<<"$error" || fail "a lone executable said: $error"
