#!/usr/bin/env bash
# End to end, as a player: the HUD tells the truth. Under the mouse: the material, its state
# and its temperature; "moving" counts powders, liquids, gases and fire, "static" the solids,
# as the saved world's own counts say; undo and redo take the step counter back with the
# world; the save dialog holds the world still, so the file is the world as it was when
# ctrl+s was pressed; a GIF clip lasts as long as it was recorded.
# Usage: e2e_hud.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024

printf '%s\n' 'sandfall-replay 1' 'size 200 150' '0 rect wall 0 145 199 149 1 any' \
  '0 rect lava 10 125 50 144 1 any' '0 rect water 120 125 190 144 1 any' \
  '0 rect wood 80 105 95 144 1 any' 'end 1' > hot.replay
"$sandfall" run --replay hot.replay --save hot.sand > /dev/null
start_game hot.sand --rate 30
press space
wait_hud paused 1

# Under the mouse.
cell_to_screen 30 140
xdotool mousemove "$sx" "$sy"
wait_hud hud2 '\(30, 140\)  lava, liquid, [0-9]+ °C'
lava_t=$(hud hud2 | sed 's/.*, \([0-9]*\) °C/\1/')
[ "$lava_t" -ge 600 ] || die "lava under the mouse is only $lava_t C"
cell_to_screen 150 140
xdotool mousemove "$sx" "$sy"
wait_hud hud2 '\(150, 140\)  water, liquid, [0-9]+ °C'
cell_to_screen 88 120
xdotool mousemove "$sx" "$sy"
wait_hud hud2 '\(88, 120\)  wood, solid, -?[0-9]+ °C'

# Moving and static cells, against the counts of the world saved as it is.
open_dialog ctrl+s save
press Return
wait_hud dialog none
saved=$(ls world-*.sand | head -1)
"$sandfall" run "$saved" --steps 0 --stats > counts.json
"$sandfall" materials --json | grep -E '^    "(name|kind)"' | sed 's/.*: "\(.*\)",*/\1/' | paste - - > kinds
moving=0
fixed=0
while read -r name n; do
  kind=$(awk -v m="$name" '$1 == m { print $2 }' kinds)
  case "$kind" in
    static) fixed=$((fixed + n)) ;;
    powder | liquid | gas | fire) moving=$((moving + n)) ;;
  esac
done < <(grep -o '"[a-z_]*":[0-9]*' counts.json | sed 's/"\([a-z_]*\)":\([0-9]*\)/\1 \2/' |
  grep -v -E '^(width|height|steps|seed) ')
until_true "[ \"\$(hud moving)\" = $moving ] && [ \"\$(hud static)\" = $fixed ]"
[ "$fixed" -ge $((200 * 5 + 16 * 40)) ] || die "the saved world has only $fixed static cells"

# Undo and redo take the step counter back with the world.
press 1
s0=$(hud step)
drag_cells 1 60,20 100,20 140,20
until_true "[ \"\$(hud moving)\" -gt $moving ]"
press period period period period period
wait_hud step $((s0 + 5))
press ctrl+z
wait_hud step "$s0"
until_true "[ \"\$(hud moving)\" = $moving ]"
press ctrl+y
wait_hud step $((s0 + 5))

# The save dialog holds the world still.
press space
wait_hud paused 0
until_true "[ \"\$(hud step)\" -gt $((s0 + 10)) ]"
rm -f world-*.sand
open_dialog ctrl+s save
wait_hud paused 1
held=$(hud step)
# A second and 30 frames of the window later (at 30 steps a second, 30 steps if it ran on),
# the world has not moved.
frame=$(hud frame)
t0=$(date +%s%N)
until_true "[ \"\$(hud frame)\" -ge $((frame + 30)) ] && [ \$(( \$(date +%s%N) - $t0 )) -ge 1000000000 ]"
[ "$(hud step)" = "$held" ] || die "the world went on while the save dialog was open"
press Return
wait_hud dialog none
saved=$(ls world-*.sand | head -1)
steps=$("$sandfall" run "$saved" --steps 0 --stats | sed -n 's/.*"steps":\([0-9]*\).*/\1/p')
[ "$steps" = "$held" ] || die "the save holds step $steps, the window showed $held when ctrl+s was pressed"

# A GIF clip lasts as long as it was recorded (delays are hundredths of a second).
press F9
wait_hud gif 1
t0=$(date +%s%N)
until_true "[ \$(( (\$(date +%s%N) - $t0) / 1000000 )) -ge 6000 ]"
press F9
wait_hud gif 0
t1=$(date +%s%N)
clip=$(ls shots/sandfall-*.gif | head -1)   # clips go to shots/ of the folder, not among the worlds
read -r frames hundredths < <("$shotcheck" --gif "$clip")
wall=$(((t1 - t0) / 10000000))
[ "$frames" -ge 3 ] || die "the clip has only $frames frames"
# Its start and end are seen here up to a frame late, each: allow two frames besides 6 %.
slack=$((wall * 6 / 100 + 2 * hundredths / frames))
[ "$hundredths" -ge $((wall - slack)) ] && [ "$hundredths" -le $((wall + slack)) ] ||
  die "the clip plays for $hundredths/100 s; it was recorded for about $wall/100 s"
quit_game
echo "e2e_hud: ok (lava $lava_t C; moving $moving, static $fixed; undo to step $s0; saved at $held; clip $frames frames, $hundredths/100 s of $wall)"
