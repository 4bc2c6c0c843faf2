#!/usr/bin/env bash
# End to end, as a player: the air and the electricity in the real window under Xvfb. `v` shows
# the air view, coloured where a blast went off, and the HUD gives the pressure and wind under
# the mouse; the wind brush dragged into a cloud of smoke and held there blows it downwind; `e` shows the
# electric view, where a click of the spark brush on a copper wire sends a pulse along it into a
# lamp, which lights; the recording of it all (blow and spark events) replays to the same world
# headless and in the window.
# Usage: e2e_air.sh SANDFALL SHOTCHECK SOURCE_DIR
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source_dir=$(realpath "$3")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024

# [1] A charge of gunpowder 40 steps after it went off, in the air view.
"$sandfall" run "$source_dir/scenes/air_blast.png" --steps 40 --save blast.sand > /dev/null
# At one step a second until paused: the wave passes the cell looked at below by step 72 (its
# pressure under 1), which at 60 a second a loaded machine reached before the pause took.
start_game blast.sand --rate 1
press space
wait_hud paused 1
read -r cl ct cr cb <<< "$(world_on_screen)"
shot materials.png
press v
wait_hud view 'air view'
wait_hud message_text 'air view: .*'
cell_to_screen 60 50                 # in the blast's wave
xdotool mousemove "$sx" "$sy"
wait_hud cursor '60 50 1'
wait_hud hud2 '\(60, 50\)  .*   pressure \+[0-9]+\.[0-9], wind [0-9.]+( [a-z ]+)?'
pressure=$(hud hud2 | sed -n 's/.*pressure +\([0-9.]*\).*/\1/p')
awk -v p="$pressure" 'BEGIN { exit !(p >= 1) }' || die "the HUD gives no pressure in the wave: $(hud hud2)"
wait_hud hud4 '.*   air view.*'
shot air.png
press v
wait_hud view materials
# The pressure's colours, above the legend bar along the bottom: the wave's red-orange (and the
# blue of the suction behind it) cover much of the world in the air view, next to none of it in
# the materials view.
legend_top=$((cb - (cb - ct) / 8))
read -r red _ < <("$shotcheck" air.png 46190f 18 "$cl" "$ct" "$cr" "$legend_top")
read -r red_before _ < <("$shotcheck" materials.png 46190f 18 "$cl" "$ct" "$cr" "$legend_top")
[ "$red" -gt 20000 ] && [ "$red" -gt $((5 * red_before)) ] ||
  die "the air view shows no pressure where the blast went off ($red px of its colour, $red_before before)"
read -r blue _ < <("$shotcheck" air.png 16213e 16 "$cl" "$ct" "$cr" "$legend_top")
read -r blue_before _ < <("$shotcheck" materials.png 16213e 16 "$cl" "$ct" "$cr" "$legend_top")
[ "$blue" -gt $((5 * blue_before + 500)) ] || die "no suction shows ($blue px, $blue_before before)"
quit_game

# [2] A room with a cloud of smoke, and a copper wire into a lamp.
printf '%s\n' 'sandfall-replay 1' 'size 300 200' '0 rect wall 0 0 299 3 1 any' \
  '0 rect wall 0 196 299 199 1 any' '0 rect wall 0 0 3 199 1 any' '0 rect wall 296 0 299 199 1 any' \
  '0 rect smoke 120 70 160 110 1 any' '0 rect copper 20 170 99 171 1 any' \
  '0 rect lamp 100 164 110 177 1 any' 'end 1' > room.replay
"$sandfall" run --replay room.replay --save room.sand > /dev/null
start_game room.sand --record rec.replay
press space
wait_hud paused 1
read -r cl ct cr cb <<< "$(world_on_screen)"

# The spark brush, in the electric view: a click at the wire's end sets off a pulse.
press e
wait_hud view 'electric view'
press s bracketleft bracketleft bracketleft bracketleft bracketleft
wait_hud hud1 'spark brush   size 1 round'
cell_to_screen 21 170
xdotool mousemove "$sx" "$sy"
wait_hud cursor '21 170 1'
xdotool click 1
wait_hud hud2 '\(21, 170\)  copper, solid, -?[0-9]+ °C, pulse'
step0=$(hud step)
shot pulse0.png
read -r n0 px0 _ _ _ < <("$shotcheck" pulse0.png ffec60 30 "$cl" "$ct" "$cr" "$cb")
[ "$n0" -gt 0 ] || die "no pulse shows where the wire was sparked"
# One step a press of `.`: the pulse runs along the wire, one cell a step.
press --delay 30 --repeat 30 period
wait_hud step $((step0 + 30))
shot pulse30.png
read -r n30 px30 _ _ _ < <("$shotcheck" pulse30.png ffec60 30 "$cl" "$ct" "$cr" "$cb")
scale=$(hud scale)
[ "$n30" -gt 0 ] && [ $((px30 - px0)) -gt $((20 * scale)) ] ||
  die "the pulse did not run along the wire ($n0 px at x=$px0, then $n30 at x=$px30)"
# It reaches the lamp 80 cells on, which the HUD says carries it.
cell_to_screen 104 170
xdotool mousemove "$sx" "$sy"
wait_hud cursor '104 170 1'
press --delay 30 --repeat 45 period
wait_hud step $((step0 + 75))
lit=""
for i in $(seq 1 20); do
  if [[ "$(hud hud2)" =~ lamp.*(pulse|resting) ]]; then lit=$(hud hud2); break; fi
  s=$(hud step)
  press period
  wait_hud step $((s + 1))
done
[ -n "$lit" ] || die "the pulse never reached the lamp: $(hud hud2)"
press e
wait_hud view materials
# In the materials view the lamp the pulse runs through is lit: near white, where it was dim.
cell_to_screen 100 164
lx0=$sx ly0=$sy
cell_to_screen 110 177
shot lamp.png
read -r glow _ < <("$shotcheck" lamp.png fff0c8 50 "$lx0" "$ly0" "$sx" "$sy")
read -r glow_before _ < <("$shotcheck" pulse0.png fff0c8 50 "$lx0" "$ly0" "$sx" "$sy")
[ "$glow" -gt 60 ] && [ "$glow_before" = 0 ] || die "the lamp is not lit ($glow bright pixels, $glow_before before)"

# The wind brush: dragged quickly rightward through the smoke.
press w bracketright bracketright bracketright bracketright bracketright bracketright \
  bracketright bracketright bracketright bracketright bracketright bracketright bracketright \
  bracketright bracketright
wait_hud hud1 'wind brush   size 16'
# Dragged quickly rightward into the smoke (the world paused), then held still there while the
# world runs a second: held, it keeps blowing the drag's wind.
# The points are found first and moved through in one xdotool call, so the drag is as quick as
# a player's (the wind is the drag's speed).
moves=()
for i in $(seq 0 8); do
  cell_to_screen $((90 + 8 * i)) 90
  moves+=(mousemove "$sx" "$sy")
  [ "$i" = 0 ] && moves+=(mousedown 1)
  moves+=(sleep 0.02)
done
xdotool "${moves[@]}"
press v
wait_hud cursor '154 90 1'
step1=$(hud step)
press space
until_true "[ \"\$(hud step)\" -ge $((step1 + 60)) ]"
wait_hud hud2 '.*   pressure [-+][0-9.]+, wind [0-9.]+ right( and (up|down))?'
xdotool mouseup 1
# Paused again at once, so that the recording ends about a second after the drag however
# long a loaded machine takes to quit (the smoke spreads out evenly in time, wind or none).
press space
wait_hud paused 1
quit_game

# The recording holds the spark and the blow, and replays to the same world headless and in
# the window.
grep -q '^[0-9]* spark 21 170 21 170 1 round$' rec.replay || die "no spark recorded: $(cat rec.replay)"
grep -q '^[0-9]* blow ' rec.replay || die "no blow recorded: $(cat rec.replay)"
same_replay_hash rec.replay --out-scene blown.png

# Downwind: the same recording without its blows leaves the smoke where it was; with them,
# much more of it lies right of where the cloud was (x >= 160).
grep -v ' blow ' rec.replay > still.replay
"$sandfall" run --replay still.replay --out-scene still.png > /dev/null
read -r all _ < <("$shotcheck" blown.png 707078 0)
read -r right _ < <("$shotcheck" blown.png 707078 0 160 0 299 199)
read -r still_all _ < <("$shotcheck" still.png 707078 0)
read -r still_right _ < <("$shotcheck" still.png 707078 0 160 0 299 199)
[ "$all" -gt 500 ] || die "the smoke is gone ($all cells)"
[ $((100 * right / all)) -gt $((100 * still_right / still_all + 20)) ] ||
  die "the wind did not blow the smoke downwind: $right of $all cells right of x=160, $still_right of $still_all without it"
echo "e2e_air: ok (pressure $red px, suction $blue px; pulse $px0 -> $px30; $lit, $glow px lit; smoke right $right/$all vs $still_right/$still_all)"
