#!/usr/bin/env bash
# Installs what is missing, builds a release and opens the game window (600x600 world).
# Arguments go to `sandfall play`, e.g. scripts/play.sh scenes/demo.png
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset release -DSANDFALL_TESTS=OFF -DSANDFALL_BENCH=OFF >/dev/null
cmake --build --preset release -j"$(nproc)"

if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "sandfall: no display to open a window on; rendering the demo scene to out/demo.png instead" >&2
  mkdir -p out
  exec build/release/cli/sandfall run scenes/demo.png --steps 600 --out out/demo.png --stats
fi
exec build/release/cli/sandfall play "$@"
