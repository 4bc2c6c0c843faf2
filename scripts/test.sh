#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test: the desktop
# build's, then the web build's (WebAssembly, node, chromium); then the whole desktop suite
# again under AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset), and each fuzz
# target for a minute. `scripts/test.sh --quick` stops after the first run. Each run of the
# tests ends with its ten slowest (scripts/slowest-tests.sh), pass or fail, so that a test
# drawing near its time limit is seen before a busy machine makes it fail.
set -euo pipefail
cd "$(dirname "$0")/.."

# Runs the tests of a preset whose build is in `dir`, then lists its slowest.
run_tests() {
  local preset=$1 dir=$2 status=0
  ctest --preset "$preset" -j"$(nproc)" || status=$?
  scripts/slowest-tests.sh "$dir"
  return "$status"
}

scripts/install-deps.sh
scripts/install-web-deps.sh
scripts/check-format.sh
cmake --preset ci >/dev/null
cmake --build --preset ci -j"$(nproc)"
run_tests ci build/release
# The web build (WebAssembly) and its tests: the C API under node, the page in chromium, and
# their worlds against the desktop program just built.
cmake --preset web >/dev/null
cmake --build --preset web -j"$(nproc)"
run_tests web build/web
if [ "${1:-}" = "--quick" ]; then exit 0; fi

cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1 run_tests asan build/asan
scripts/fuzz.sh "${SANDFALL_FUZZ_SECONDS:-60}"
