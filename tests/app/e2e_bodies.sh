#!/usr/bin/env bash
# End to end, as a player: the body brush in the real window under Xvfb. Without bodies it says
# so and the bodies button turns them on. `d` picks it; a stroke of wood dragged in mid-air over
# many frames is drawn but not painted until the button is let go, then it is one body (the HUD
# counts it) that falls onto the floor; the recording (bodies on, body events) replays to the
# same world headless and in the window.
# Usage: e2e_bodies.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024

# A room with a floor of wall (rows 150 to 159).
printf '%s\n' 'sandfall-replay 1' 'size 240 160' '0 rect wall 0 150 239 159 1 any' \
  '0 rect wall 0 0 3 149 1 any' '0 rect wall 236 0 239 149 1 any' 'end 1' > room.replay
"$sandfall" run --replay room.replay --save room.sand > /dev/null

# Without bodies the body brush says they are off, and the bodies button turns them on.
start_game room.sand --no-bodies --mute
wait_hud bodies_on 0
press d
wait_hud hud1 '.*   body   .*\(bodies are off\)'
read -r bx by bw bh <<< "$(hud bodies_button)"
[ "$bw" -gt 0 ] || die "no bodies button"
xdotool mousemove $((X + bx + bw / 2)) $((Y + by + bh / 2)) click 1
wait_hud bodies_on 1
wait_hud message_text 'rigid bodies on: .*'
wait_hud hud3 'moving 0   static [0-9,]+   bodies 0   step [0-9]+'
# The pointer is left over the world for the next window, which opens under it: under Xvfb,
# with the pointer over the panels when it opened, the panels went on seeing it there after
# xdotool moved it away (ImGui's mouse position, read from SDL's global mouse state), and kept
# the mouse from the world.
cell_to_screen 120 80
xdotool mousemove "$sx" "$sy"
wait_hud cursor '120 80 [01]'
quit_game

start_game room.sand --bodies --mute --record rec.replay
wait_hud hud3 'moving 0   static [0-9,]+   bodies 0   step [0-9]+'
press 6
wait_hud material wood
press d bracketleft bracketleft bracketleft
wait_hud tool body
wait_hud hud1 'wood   body   size 3 round'

# A stroke in the air, slowly enough to take many frames (and steps).
points=()
for i in $(seq 0 40); do points+=("$((60 + 3 * i)),40"); done
cell_to_screen "${points[0]%,*}" 40
xdotool mousemove "$sx" "$sy"
wait_hud cursor "${points[0]%,*} 40 1"  # the mouse is the canvas's, not the panels'
xdotool mousedown 1
step0=$(hud step)
for p in "${points[@]:1}"; do
  cell_to_screen "${p%,*}" 40
  xdotool mousemove "$sx" "$sy"
  sleep 0.02
done
until_true "[ \"\$(hud step)\" -ge $((step0 + 10)) ]"
shot drawing.png
read -r cl ct cr cb <<< "$(world_on_screen)"
[ "$(hud bodies)" = 0 ] || die "a body was made before the button was let go"
xdotool mouseup 1
wait_hud bodies 1
wait_hud hud3 'moving 0   static [0-9,]+   bodies 1   step [0-9]+'
# It falls: in two seconds of game time it lies on the floor (drawn at the bottom of the room).
step1=$(hud step)
until_true "[ \"\$(hud step)\" -ge $((step1 + 150)) ]"
shot landed.png
wood_y=$(awk -v t="$ct" -v b="$cb" 'BEGIN { printf "%d", t + (b - t) * 130 / 160 }')
read -r high _ < <("$shotcheck" drawing.png 8a5a2b 40 "$cl" "$ct" "$cr" "$wood_y")
read -r low _ < <("$shotcheck" landed.png 8a5a2b 40 "$cl" "$wood_y" "$cr" "$cb")
read -r still_high _ < <("$shotcheck" landed.png 8a5a2b 40 "$cl" "$ct" "$cr" "$wood_y")
[ "$high" -gt 100 ] || die "the stroke was not drawn while dragged ($high px of wood up high)"
[ "$low" -gt 100 ] && [ "$still_high" -lt $((low / 10)) ] ||
  die "the body did not fall to the floor ($low px low, $still_high still high)"
quit_game

grep -q '^bodies on$' rec.replay || die "the recording does not say bodies are on: $(cat rec.replay)"
body_events=$(grep -c '^[0-9]* body wood ' rec.replay)
[ "$(grep '^[0-9]* body wood ' rec.replay | cut -d' ' -f1 | sort -u | wc -l)" = 1 ] ||
  die "the stroke's body events are not all of one step: $(cat rec.replay)"
# Headless without --bodies: the recording's own line turns them on.
same_replay_hash rec.replay --out-scene end.png
read -r on_floor _ < <("$shotcheck" end.png 8a5a2b 0 0 120 239 149)
read -r wood _ < <("$shotcheck" end.png 8a5a2b 0)
[ "$wood" -gt 200 ] && [ "$on_floor" = "$wood" ] ||
  die "headless, the wood is not all on the floor ($on_floor of $wood cells below row 120)"
echo "e2e_bodies: ok ($body_events body events; $high px drawn, $low px landed; $wood cells on the floor; hash $replay_hash)"
