#!/usr/bin/env bash
# Installs dependencies, builds, and runs the main job: `bodyfollow demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
scripts/build.sh release
exec build/apps/bodyfollow/bodyfollow demo "$@"
