#!/usr/bin/env bash
# Writes a copy of models/ whose cleaning scene holds the cloth alone (the three bottles
# removed), for trying the cloth's pinch grasp without the bottles before it:
#   scripts/cloth-only-scene.sh [DIR]          (default /tmp/bodyfollow-cloth-only)
#   BODYFOLLOW_DATA_DIR=DIR build/tests/eval/trial_completion 8 cleaning:baseline cleaning:coupled
# (docs/participants.md, "How a trial uses it").
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-/tmp/bodyfollow-cloth-only}
bin=${BODYFOLLOW_BIN:-build/apps/bodyfollow/bodyfollow}
if [[ ! -x $bin ]]; then
  echo "cloth-only-scene.sh: $bin not found; build first (scripts/build.sh)" >&2
  exit 1
fi
rm -rf "$dir"
mkdir -p "$dir"
cp -r models "$dir/"
grep -v 'name: bottle_' models/scenes/cleaning.yaml > "$dir/models/scenes/cleaning.yaml"
BODYFOLLOW_DATA_DIR=$dir "$bin" sim --write-scenes > /dev/null
echo "cloth-only-scene.sh: $dir/models/scenes/cleaning.{yaml,xml} hold the cloth alone"
