#!/usr/bin/env bash
# Takes the README's pictures of the window (docs/images/window.png, window-help.png,
# window-air.png) from the real game under Xvfb, driven as in the end-to-end tests, and makes
# the clip of the rigid bodies' scene (docs/images/bodies.gif, headless). Usage:
# scripts/window-shots.sh (after a build with `cmake --preset ci && cmake --build --preset ci`).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
sandfall="$root/build/release/cli/sandfall"
E2E_NAME=window-shots
source tests/app/session_lib.sh
make_work
start_x 1280x1024

# Crops a screenshot of the screen to the window.
window_shot() {
  geometry
  shot "$work/screen.png"
  convert "$work/screen.png" -crop "${WIDTH}x${HEIGHT}+${X}+${Y}" +repage "$1"
}

start_game "$root/scenes/demo.png" --mute
until_true '[ "$(hud step)" -ge 150 ]'
press 2                                    # water, poured on the hut's roof
points=()
for i in $(seq 0 12); do points+=("$((440 + 6 * i)),150"); done
drag_cells 1 "${points[@]}"
until_true '[ "$(hud step)" -ge 260 ]'
press space
wait_hud paused 1
cell_to_screen 475 245                     # the campfire, under the mouse
xdotool mousemove "$sx" "$sy"
wait_hud cursor '475 245 1'
window_shot "$root/docs/images/window.png"
press F1
wait_hud help '[0-9]+ [0-9]+ [1-9][0-9]* [1-9][0-9]*'
window_shot "$root/docs/images/window-help.png"
quit_game

# The air view: a charge of gunpowder 40 steps after it went off, the mouse in its wave.
"$sandfall" run "$root/scenes/air_blast.png" --steps 40 --save "$work/blast.sand" > /dev/null
start_game "$work/blast.sand" --mute
press space
wait_hud paused 1
press v
wait_hud view 'air view'
cell_to_screen 70 60
xdotool mousemove "$sx" "$sy"
wait_hud hud2 '\(70, 60\)  .*pressure.*'
wait_hud message_text ''
window_shot "$root/docs/images/window-air.png"
quit_game

# The rigid bodies (docs/bodies.md): the bridge over lava burns through and falls, the block of
# ice rises to the top of its tank; 25 s of game time at 6 frames a second, under 2 MB.
"$sandfall" run "$root/scenes/bodies.png" --bodies --gif "$root/docs/images/bodies.gif" --every 10 \
  --steps 1500 > /dev/null
echo "window-shots: docs/images/window.png, window-help.png, window-air.png and bodies.gif"
