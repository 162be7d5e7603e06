#!/bin/sh
# Runs a command under a new Xvfb (1280x800, 24 bits) on a display number that the server picks
# itself (-displayfd), so that tests started together cannot take the same one, as xvfb-run -a
# can: it picks the first number without a lock file, and starts the server after.
set -eu
dir=$(mktemp -d)
xvfb=
trap '[ -z "$xvfb" ] || kill "$xvfb" 2>/dev/null; rm -rf "$dir"' EXIT
mkfifo "$dir/display"
Xvfb -displayfd 3 -nolisten tcp -screen 0 1280x800x24 3>"$dir/display" 2>"$dir/log" &
xvfb=$!
# Xvfb writes the number once it takes connections; it closes the pipe unwritten if it fails.
if ! read -r display <"$dir/display"; then
  echo "xvfb_run.sh: Xvfb did not start: $(tr '\n' ' ' <"$dir/log")" >&2
  exit 1
fi
code=0
DISPLAY=":$display" "$@" || code=$?
exit "$code"
