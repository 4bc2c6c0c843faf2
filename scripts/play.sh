#!/usr/bin/env bash
# Installs what is missing, builds a release and starts sandfall. Until the game window lands,
# that is a headless run of the demo scene, rendered to out/demo.png.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset release -DSANDFALL_TESTS=OFF -DSANDFALL_BENCH=OFF >/dev/null
cmake --build --preset release -j"$(nproc)"

mkdir -p out
build/release/cli/sandfall run scenes/demo.png --steps 600 --out out/demo.png --stats
echo "sandfall: the demo scene after 10 s of game time is in out/demo.png" >&2
