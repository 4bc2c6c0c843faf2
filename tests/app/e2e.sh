#!/usr/bin/env bash
# End to end, as a player: starts the real `sandfall` window under Xvfb, drives it with xdotool
# (select sand, drag a stroke, let it fall, pause, save, quit), and checks the screenshots, the
# saved world and the recording: the window and `sandfall run --replay` give the same hash.
# Usage: e2e.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024

start_game --size 300x200 --record rec.replay
press space                      # pause, so the stroke can be seen where it was drawn
wait_hud paused 1
press 2 1                        # water, then sand: the keys reach the hotbar
wait_hud material sand
points=()
for i in $(seq 0 20); do points+=("$((90 + 6 * i)),60"); done
drag_cells 1 "${points[@]}"
until_true '[ "$(hud moving)" -gt 200 ]'
read -r cl ct cr cb <<< "$(world_on_screen)"
shot stroke.png
step0=$(hud step)
press space                      # let it fall for three seconds of game time
until_true "[ \"\$(hud step)\" -ge $((step0 + 180)) ]"
press space
wait_hud paused 1
shot fallen.png
open_dialog ctrl+s save          # the name it offers: world-DATE-TIME.sand, here
press Return
wait_hud dialog none
quit_game

# The stroke shows sand where it was drawn: a wide, flat band of sand-coloured pixels.
read -r n x0 y0 x1 y1 < <("$shotcheck" stroke.png e6c878 40 "$cl" "$ct" "$cr" "$cb")
[ "$n" -gt 200 ] || die "no sand where the stroke was drawn ($n pixels)"
[ $((x1 - x0)) -gt $((3 * (y1 - y0))) ] || die "the stroke is not a horizontal band ($x0,$y0 - $x1,$y1)"
stroke_bottom=$y1
# After three seconds it has fallen to the floor: the sand's lowest pixel is far lower.
read -r n2 fx0 fy0 fx1 fy1 < <("$shotcheck" fallen.png e6c878 40 "$cl" "$ct" "$cr" "$cb")
[ "$n2" -gt 200 ] || die "the sand has gone ($n2 pixels)"
[ "$fy1" -gt $((stroke_bottom + 200)) ] || die "the sand did not fall (lowest pixel $fy1, stroke at $stroke_bottom)"
[ "$fy0" -gt "$stroke_bottom" ] || die "sand is still up where it was drawn"

# The saved world loads in `sandfall run` and holds the sand.
saved=$(ls world-*.sand 2>/dev/null | head -1)
[ -n "$saved" ] || die "ctrl+s saved nothing"
"$sandfall" run "$saved" --steps 0 --stats > saved.json
sand=$(sed -n 's/.*"sand":\([0-9]*\).*/\1/p' saved.json)
[ "${sand:-0}" -gt 100 ] || die "the saved world has no sand ($sand)"

# The recording replays to the same world headless and in the window.
[ -f rec.replay ] || die "no recording"
same_replay_hash rec.replay
# The frame's parts can be timed in the window.
timing=$(timeout 120 "$sandfall" bench --app 30 --scene mix --size 200x150 --threads 1)
for part in step render upload ui present total; do
  echo "$timing" | grep -q "\"$part\":[0-9]" || die "bench --app gives no $part time: $timing"
done
echo "$timing" | grep -q '"frames":30,' || die "bench --app did not time 30 frames: $timing"
echo "e2e: ok (stroke $n px, fallen to y=$fy1, saved sand $sand, replay hash $replay_hash)"
