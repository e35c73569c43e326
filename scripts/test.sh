#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite with ctest: once optimised
# with warnings as errors, once under AddressSanitizer + UndefinedBehaviorSanitizer.
#   scripts/test.sh            both builds
#   scripts/test.sh --quick    the optimised build only
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh

jobs=${BODYFOLLOW_JOBS:-$(nproc)}
run_suite() {
  local kind=$1 dir=$2
  scripts/build.sh "$kind"
  echo "test.sh: running the $kind test suite"
  ctest --test-dir "$dir" --output-on-failure --parallel "$jobs" --timeout 600
}

run_suite release build
if [ "${1:-}" != "--quick" ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # The release suite runs the scripted grasp test's 20 trials per object; under the
  # sanitizers (several times slower) two per object check the same code for memory errors.
  export BODYFOLLOW_GRASP_TRIALS=${BODYFOLLOW_GRASP_TRIALS:-2}
  run_suite sanitize build-sanitize
fi
echo "test.sh: all suites passed"
