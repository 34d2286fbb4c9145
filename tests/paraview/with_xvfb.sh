#!/usr/bin/env bash
# Runs a command with an X server of its own (Debian's ParaView renders only through X: no EGL,
# no OSMesa). Xvfb chooses a free display itself and says which (-displayfd), so that concurrent
# runs never collide, and the server is stopped however the command ends. (xvfb-run was used
# first: two at once pick the same display, and its clean-up can exit early, leaving Xvfb running.)
# One command at a time renders (the others wait for the lock): Mesa's software renderer takes
# every core.
#   tests/paraview/with_xvfb.sh COMMAND [ARG...]
set -euo pipefail
exec 9>"${TMPDIR:-/tmp}/benthic-with-xvfb.lock"
flock 9
work=$(mktemp -d)
xvfb=
stop() {
  if [ -n "$xvfb" ]; then kill "$xvfb" 2>/dev/null || true; wait "$xvfb" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap stop EXIT
# -noreset: by default the server resets when its last client leaves, and a client that connects
# again during the reset (pvbatch connects more than once) is refused: "bad X server connection".
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$work/display" 2>"$work/xvfb.log" &
xvfb=$!
for _ in $(seq 1 300); do
  [ -s "$work/display" ] && break
  if ! kill -0 "$xvfb" 2>/dev/null; then
    echo "with_xvfb: Xvfb did not start:" >&2
    cat "$work/xvfb.log" >&2
    exit 1
  fi
  sleep 0.1
done
[ -s "$work/display" ] || { echo "with_xvfb: Xvfb gave no display in 30 s" >&2; exit 1; }
DISPLAY=":$(head -n 1 "$work/display")" "$@"
