#!/usr/bin/env bash
# Measures step time against world size and against active particles with `sandfall bench
# --json`, writes the figures to docs/perf/results.jsonl and plots docs/images/performance.png.
# Takes a few minutes; run it on an idle machine. Needs a release build (scripts/play.sh makes
# one).
set -euo pipefail
cd "$(dirname "$0")/.."

if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq python3-matplotlib >/dev/null
fi
bin=build/release/cli/sandfall
out=docs/perf/results.jsonl
mkdir -p docs/perf
: > "$out"
for size in 256 512 1024 2048; do
  for scene in busy settled mix blast; do
    for threads in 1 2; do
      "$bin" bench --scene "$scene" --size ${size}x${size} --threads "$threads" --steps 200 \
        --json >> "$out"
    done
  done
done
# The same activity (the 600x600 mix, walled in) in ever larger empty worlds.
for world in 601 1200 2400 4800; do
  "$bin" bench --scene mix --in ${world}x${world} --threads 1 --steps 400 --json >> "$out"
done
/usr/bin/python3 scripts/perf-plot.py "$out" docs/images/performance.png
echo "sandfall: wrote $out and docs/images/performance.png" >&2
