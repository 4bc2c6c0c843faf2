#!/usr/bin/env bash
# Draws docs/images/play-feel.png: the play-feel scenes (scenes/feel_*.png) run by an older build
# and by this one, a row each, the older on the left. Usage: scripts/feel-strip.sh [OLD_COMMIT]
# (default 3d0dd29, the build before the play-feel rules). The older build goes to build/feel-old.
set -euo pipefail
cd "$(dirname "$0")/.."
old_ref="${1:-3d0dd29}"
out="docs/images/play-feel.png"

scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target sandfall >/dev/null
new_bin="build/release/cli/sandfall"

old_src="build/feel-old/src"
if [ ! -d "$old_src" ]; then
  git worktree add --detach "$old_src" "$old_ref" >/dev/null
else
  git -C "$old_src" checkout -q --detach "$old_ref"
fi
cmake -S "$old_src" -B build/feel-old/build -DCMAKE_BUILD_TYPE=Release -DSANDFALL_TESTS=OFF \
  -DSANDFALL_BENCH=OFF >/dev/null
cmake --build build/feel-old/build -j"$(nproc)" --target sandfall >/dev/null
old_bin="build/feel-old/build/cli/sandfall"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# name | steps to show | what the row shows | the part shown (optional) | its zoom, % (optional)
cases=(
  "pour|300 900 1800|sand poured from a point, the lower half: a spire, then a cone|234x130+3+127|100"
  "cement|60 180 600|a lump of cement: a dome set inside, then a puddle that sets once still"
  "oil|120 360 720|a column of oil: still sloped after 12 s, then level"
  "lake|120 300 600|sand tipped into a lake: a third of the lake gone, then most of it kept"
  "fire|600 1800 3000|a block of wood lit on top: smothered under ash, then burning down into it"
  "blast|6 18 240|a buried charge: a cave under glass, then a crater and flying sand"
  "surface|60 600 1800|a splash into a pool, its top row four times as large: single cells and pairs left standing, then runs|100x12+50+31|400"
)

rows=()
for c in "${cases[@]}"; do
  IFS='|' read -r name steps caption crop zoom <<<"$c"
  frames=()
  for bin in "$old_bin" "$new_bin"; do
    for s in $steps; do
      f="$work/$name-$(basename "$(dirname "$(dirname "$bin")")")-$s.png"
      "$bin" run "scenes/feel_$name.png" --steps "$s" --out "$f"
      if [ -n "$crop" ]; then convert "$f" -crop "$crop" +repage -scale "${zoom:-100}%" "$f"; fi
      frames+=("$f")
    done
    frames+=("$work/gap.png")
    [ -f "$work/gap.png" ] || convert -size 12x1 xc:'#ffffff' "$work/gap.png"
  done
  unset 'frames[${#frames[@]}-1]'
  convert "${frames[@]}" -bordercolor '#ffffff' -border 2 +append "$work/$name-row.png"
  convert -background '#ffffff' -fill '#202020' -font DejaVu-Sans -pointsize 15 \
    label:"$caption" "$work/$name-label.png"
  convert "$work/$name-label.png" "$work/$name-row.png" -background '#ffffff' -gravity west \
    -append "$work/$name.png"
  rows+=("$work/$name.png")
done
convert "${rows[@]}" -background '#ffffff' -gravity north -splice 0x8 -gravity west -append \
  -resize '1600x>' "$work/strip.png"
mv "$work/strip.png" "$out"
echo "wrote $out"
