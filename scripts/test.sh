#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test: the desktop
# build's, then the web build's (WebAssembly, node, chromium); then the desktop build again with
# clang and most of its suite (below); then the whole desktop suite again under AddressSanitizer
# and UndefinedBehaviorSanitizer (the asan preset), and each fuzz target for a minute.
# `scripts/test.sh --quick` stops after the first run. Each run of a whole suite ends with its
# ten slowest (scripts/slowest-tests.sh), pass or fail, so that a test drawing near its time
# limit is seen before a busy machine makes it fail.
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

# The desktop build again with clang, warnings as errors (the ci-clang preset): every target is
# built, so what clang warns about stops CI as what gcc warns about does. Its suite is not run
# again whole: on a two-core machine this script has 25 minutes, of which gcc's build and suite
# take about 13 and clang's build 7 to 11. Of clang's suite it runs all but the window's
# end-to-end tests (three minutes one at a time, driving SDL and ImGui through X as gcc's run
# did) and the determinism tests that step whole scenes twice over (4.5 minutes of a core;
# that sleeping chunks and the row loops' fast paths change nothing is the engine's own logic,
# run above). That leaves every test that pins results and formats (the engine's, the command
# line's, saves, replays, the C API's), in under three minutes. Then the two builds must give
# the same worlds: a scene's hash is the same on any machine, whichever compiler built it.
cmake --preset ci-clang >/dev/null
cmake --build --preset ci-clang -j"$(nproc)"
ctest --preset ci-clang -j"$(nproc)" -E \
  '^App\.|^Determinism/EveryScene\.'
for scene in scenes/demo.png scenes/bodies.png; do
  gcc_stats=$(build/release/cli/sandfall run "$scene" --steps 300 --threads 2 --stats)
  clang_stats=$(build/ci-clang/cli/sandfall run "$scene" --steps 300 --threads 2 --stats)
  if [ "$gcc_stats" != "$clang_stats" ]; then
    echo "test.sh: $scene after 300 steps is another world built with clang than with gcc" >&2
    exit 1
  fi
done

cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1 run_tests asan build/asan
scripts/fuzz.sh "${SANDFALL_FUZZ_SECONDS:-60}"
