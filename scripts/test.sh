#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test: the desktop
# build's (gcc), then the web build's (WebAssembly, node, chromium); then the desktop build again
# with clang under AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset) and its whole
# suite, and each fuzz target for 30 s (SANDFALL_FUZZ_SECONDS). `scripts/test.sh --quick` stops
# after the first run. Each run of a whole suite ends with its ten slowest
# (scripts/slowest-tests.sh), pass or fail, so that a test drawing near its time limit is seen
# before a busy machine makes it fail; the script ends, pass or fail, with how long each stage
# took, so that the whole stays inside the 25 minutes it has on a two-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."

# Runs the tests of a preset whose build is in `dir`, then lists its slowest.
run_tests() {
  local preset=$1 dir=$2 status=0
  ctest --preset "$preset" -j"$(nproc)" || status=$?
  scripts/slowest-tests.sh "$dir" || echo "test.sh: could not list the slowest tests of $dir" >&2
  return "$status"
}

# Each stage's time, listed when the script ends (by the trap, however it ends).
stage_name="" stage_start=$SECONDS times=""
stage() {
  if [ -n "$stage_name" ]; then
    times+=$(printf '%6d s  %s' $((SECONDS - stage_start)) "$stage_name")$'\n'
  fi
  stage_name=$1 stage_start=$SECONDS
}
trap 'stage ""; printf "test.sh: %d s in all\n%s" "$SECONDS" "$times" >&2' EXIT

stage "installing and checking the format"
scripts/install-deps.sh
scripts/install-web-deps.sh
scripts/check-format.sh
stage "the gcc build"
cmake --preset ci >/dev/null
cmake --build --preset ci -j"$(nproc)"
stage "the gcc suite"
run_tests ci build/release
# The web build (WebAssembly) and its tests: the C API under node, the page in chromium, and
# their worlds against the desktop program just built.
stage "the web build"
cmake --preset web >/dev/null
cmake --build --preset web -j"$(nproc)"
stage "the web suite"
run_tests web build/web
if [ "${1:-}" = "--quick" ]; then exit 0; fi

# The desktop build again, with clang and with AddressSanitizer and UndefinedBehaviorSanitizer
# (the asan preset), warnings as errors: every target is built, so what clang warns about stops
# CI as what gcc warns about does, and the whole suite runs under the sanitizers. Then the two
# builds must give the same worlds: a scene's hash is the same on any machine, whichever
# compiler built it at whichever optimisation.
stage "the asan build (clang)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
stage "the asan suite"
ASAN_OPTIONS=detect_leaks=1 run_tests asan build/asan
stage "gcc's worlds against clang's"
for scene in scenes/demo.png scenes/bodies.png; do
  gcc_stats=$(build/release/cli/sandfall run "$scene" --steps 300 --threads 2 --stats)
  clang_stats=$(build/asan/cli/sandfall run "$scene" --steps 300 --threads 2 --stats)
  if [ "$gcc_stats" != "$clang_stats" ]; then
    echo "test.sh: $scene after 300 steps is another world built with clang than with gcc" >&2
    exit 1
  fi
done
stage "the fuzz targets"
scripts/fuzz.sh "${SANDFALL_FUZZ_SECONDS:-30}"
