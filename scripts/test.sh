#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs every test: the desktop
# build's, then the web build's (WebAssembly, node, chromium); then the whole desktop suite
# again under AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset), and each fuzz
# target for a minute. `scripts/test.sh --quick` stops after the first run.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
scripts/install-web-deps.sh
scripts/check-format.sh
cmake --preset ci >/dev/null
cmake --build --preset ci -j"$(nproc)"
ctest --preset ci -j"$(nproc)"
# The web build (WebAssembly) and its tests: the C API under node, the page in chromium, and
# their worlds against the desktop program just built.
cmake --preset web >/dev/null
cmake --build --preset web -j"$(nproc)"
ctest --preset web -j"$(nproc)"
if [ "${1:-}" = "--quick" ]; then exit 0; fi

cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1 ctest --preset asan -j"$(nproc)"
scripts/fuzz.sh "${SANDFALL_FUZZ_SECONDS:-60}"
