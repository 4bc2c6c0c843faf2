#!/usr/bin/env bash
# Draws docs/images/experiments.png: every experiment of the catalogue (tools/experiments.h) a
# row, at 1 s, 5 s, 20 s and 60 s of game time. Writes the catalogue's replays to
# scenes/experiments/ first (make_experiments), so the sheet shows what the files hold.
# Usage: scripts/experiments-sheet.sh [OUT.png] [NAME...] (only those experiments).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/images/experiments.png}"
shift || true
only=("$@")

cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target sandfall make_experiments >/dev/null
bin=build/release/cli/sandfall
build/release/tools/make_experiments scenes/experiments

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
frames=()
while IFS='|' read -r name title _; do
  if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " =~ " ${name} " ]]; then continue; fi
  for s in 60 300 1200 3600; do
    f="$work/$name-$s.png"
    "$bin" run --replay "scenes/experiments/$name.replay" --steps "$s" --out "$f"
    convert "$f" -resize 240x160 -background '#101018' -gravity center -extent 240x160 \
      -set label "$title, $((s / 60)) s" "$f"
    frames+=("$f")
  done
done < <(build/release/tools/make_experiments --list)
montage "${frames[@]}" -tile 4x -geometry +3+3 -background '#202028' -fill '#e0e0e0' \
  -font DejaVu-Sans -pointsize 12 "$out"
echo "sandfall: wrote $out" >&2
