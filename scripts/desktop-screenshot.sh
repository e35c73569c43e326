#!/usr/bin/env bash
# Screenshot of the real desktop-operator window on an X server (Xvfb), for
# docs/images/desktop_operator.png: starts `bodyfollow sim --operator desktop` under
# xvfb-run, holds the left touchpad forward for a moment (so the input arrows show), and
# grabs the X root window (xwd), converted to PNG by ffmpeg (its xwd decoder). The 1280x720
# window fills the 1280x720 screen (no window manager, so no decorations).
# Usage: scripts/desktop-screenshot.sh [BODYFOLLOW_BINARY] [OUT.png]
set -euo pipefail
bin=$(realpath "${1:-build/apps/bodyfollow/bodyfollow}")
out=$(realpath -m "${2:-docs/images/desktop_operator.png}")
xvfb-run -a -s "-screen 0 1280x720x24" bash -c '
  set -euo pipefail
  "$0" sim --scene training --mode baseline --operator desktop --seconds 60 >/dev/null &
  sim=$!
  wid=$(timeout 30 xdotool search --sync --name "bodyfollow desktop operator" | head -1)
  xdotool windowfocus --sync "$wid" sleep 2 key 1 keydown Up sleep 1.5
  xwd -root -silent -out "$1.xwd"
  ffmpeg -loglevel error -y -i "$1.xwd" "$1"
  rm -f "$1.xwd"
  xdotool keyup Up key Escape
  wait "$sim"' "$bin" "$out"
echo "wrote $out"
