#!/usr/bin/env bash
# End to end, as a player: a world with a pool of lava in the real window under Xvfb. `h` shows
# the heat view (its legend bar under the world, in the HUD, never over it); after lava is taken out
# of the materials file, F5 reloads it and the lava is gone from the world, which is then saved.
# Usage: e2e_heat.sh SANDFALL SHOTCHECK SOURCE_DIR
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source_dir=$(realpath "$3")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024

cp "$source_dir/data/materials.toml" mats.toml
printf 'sandfall-replay 1\nsize 300 200\n0 rect wall 0 195 299 199 1 any\n0 rect lava 100 130 200 194 1 any\nend 1\n' > hot.replay
"$sandfall" run --replay hot.replay --save hot.sand > /dev/null

start_game hot.sand --materials mats.toml
press space                      # pause: the lava stays lava while we look
wait_hud paused 1
read -r cl ct cr cb <<< "$(world_on_screen)"
shot materials.png
press h
wait_hud message_text 'heat view: .*'
# The legend's long message is wrapped inside the canvas, not cut off at the window's edges.
read -r mx my mw mh <<< "$(hud message)"
until_true '[ "$(hud legend)" != "0 0 0 0" ]'
shot heat.png
geometry
read -r lx ly lw lh <<< "$(hud legend)"
legend_box="$((X + lx)) $((Y + ly)) $((X + lx + lw - 1)) $((Y + ly + lh - 1))"
geometry
[ "$mx" -ge 250 ] && [ $((mx + mw)) -le "$WIDTH" ] ||
  die "the heat view's message reaches past the canvas: $mx..$((mx + mw)) of 250..$WIDTH"
press h
# Lava leaves the materials file (stone, which melted into it, now melts into glass).
python3 - <<'PY'
s = open('mats.toml').read()
i = s.index('[[material]]\nname = "lava"')
j = s.index('[[material]]', i + 1)
s = (s[:i] + s[j:]).replace('hot_into = "lava"', 'hot_into = "glass"')
open('mats.toml', 'w').write(s)
PY
press F5
wait_hud message_text 'reloaded .*'
open_dialog ctrl+s save
press Return
wait_hud dialog none
quit_game

# The heat view's legend starts with the colour of -60 C (#2030c0): a flat band of it at the
# left of the legend, under the world; nothing in this world is that cold, so the world itself
# has none of it (the legend is not over it), as the materials view has none.
[ "$ly" -ge $((cb - Y)) ] || die "the legend (from y=$ly) is over the world (to y=$((cb - Y)))"
read -r cold x0 y0 x1 y1 < <("$shotcheck" heat.png 2030c0 24 $legend_box)
[ "$cold" -gt 100 ] || die "no legend in the heat view ($cold pixels of its coldest colour)"
[ $((x1 - x0)) -gt $((y1 - y0)) ] || die "the legend's cold end is not a bar ($x0,$y0 - $x1,$y1)"
read -r over _ < <("$shotcheck" heat.png 2030c0 24 "$cl" "$ct" "$cr" "$cb")
[ "$over" -lt 20 ] || die "the legend's colour is over the world ($over px)"
read -r before _ < <("$shotcheck" materials.png 2030c0 24 "$cl" "$ct" "$cr" "$cb")
[ "$before" -lt 20 ] || die "the materials view already shows the legend's colour ($before)"

# After F5 the world has no lava: the saved world loads under the edited file.
saved=$(ls world-*.sand 2>/dev/null | head -1)
[ -n "$saved" ] || die "ctrl+s saved nothing"
"$sandfall" run "$saved" --materials mats.toml --steps 0 --stats > saved.json ||
  die "the saved world does not load under the reloaded materials"
grep -q '"lava"' saved.json && die "lava is still in the world after F5: $(cat saved.json)"
grep -q '"glass"' saved.json || die "the reloaded table is not the one saved: $(cat saved.json)"
echo "e2e_heat: ok (legend $cold px; after F5 no lava)"
