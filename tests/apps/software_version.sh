#!/bin/bash
# `bodyfollow --version` names the commit the binary was built from: the version every session
# log and study record carries (src/eval/CMakeLists.txt). Built after a commit in the same
# build folder, it must name that commit, not the one the folder was configured at.
#   software_version.sh BODYFOLLOW SOURCE_DIR PROJECT_VERSION
set -euo pipefail
bin=$1 source_dir=$2 project_version=$3
printed=$("$bin" --version)
if ! described=$(git -C "$source_dir" describe --always --dirty --tags 2>/dev/null); then
  expected=$project_version  # not a git checkout: the release alone
else
  expected="$project_version+$described"
fi
if [[ "$printed" != "$expected" ]]; then
  echo "bodyfollow --version printed '$printed'; the checkout is '$expected'" >&2
  echo "(a source file changed since the build? rebuild, then test)" >&2
  exit 1
fi
echo "bodyfollow --version: $printed"
