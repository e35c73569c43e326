#!/usr/bin/env bash
# The demo's path end to end with the real program: a short simulated session under coupled
# control writes a session log and an MP4; replaying the log reproduces every controller
# result bit for bit and re-renders the operator view, whose MP4 ffprobe reads back at the
# expected size and length. Usage: demo_replay_video.sh BODYFOLLOW_BINARY
set -euo pipefail
bin=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" demo --out "$out/demo" --max-seconds 4 --fps 10 > "$out/demo.txt" 2>&1
test -s "$out/demo/session.bflog"
test -s "$out/demo/summary.json"
"$bin" replay "$out/demo/session.bflog" --video "$out/replay.mp4" --fps 10 | tee "$out/replay.txt"
grep -q "MATCH: every result reproduced bit for bit" "$out/replay.txt"
grep -q "joints within 0, base within 0 m" "$out/replay.txt"
for mp4 in "$out/demo/operator_view.mp4" "$out/replay.mp4"; do
  probe=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height,nb_frames \
          -of csv=p=0 "$mp4")
  echo "$mp4: $probe"
  # 1280x720, 4 s at 10 fps: 40 frames (one more when a phase change lands on a frame).
  [[ "$probe" =~ ^1280,720,(40|41)$ ]] || { echo "unexpected video: $probe" >&2; exit 1; }
done
