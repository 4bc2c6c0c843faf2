#!/usr/bin/env bash
# End to end, as a player: seeing what you paint. At the default window size the tools are all
# in view (no scrolling, no label cut short); the brush's outline follows the mouse at its size,
# the line and the rectangle being dragged are drawn before they are painted; the HUD says what
# the brush holds; keys 1..9, the search and the eyedropper reach the materials; held still,
# the brush keeps pouring, and undo in the middle of a drag takes the stroke so far.
# Usage: e2e_brush.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024

start_game --size 300x200
press space
wait_hud paused 1

# The tools are in view whole at the default size, above the palette.
[ "$(hud tools_scroll)" = 0 ] || die "the tools panel scrolls ($(hud tools_scroll) px hidden)"
[ "$(hud tools_clipped)" = 0 ] || die "a tool's label is cut short"
read -r _ ty _ th <<< "$(hud tools)"
read -r _ my _ _ <<< "$(hud materials)"
[ "$my" -ge $((ty + th)) ] || die "the palette covers the tools"
[ $((ty + th)) -le "$HEIGHT" ] || die "the tools reach past the window ($((ty + th)) of $HEIGHT)"

# The HUD says what the brush holds.
wait_hud hud1 'sand   brush   size 6 round'
press bracketright bracketright bracketright bracketright r Tab
wait_hud hud1 'sand   rect   size 10 square'
press Tab b
wait_hud hud1 'sand   brush   size 10 round'

# The outline: a ring of the brush's size at the mouse, in a world with nothing else white.
scale=$(hud scale)
[ "$scale" -ge 2 ] 2>/dev/null || die "a 300x200 world should be drawn at a whole scale of 2x or more here, not $scale"
cell_to_screen 150 100
xdotool mousemove "$sx" "$sy"
wait_hud cursor '150 100 1'
shot ring.png
read -r cl ct cr cb <<< "$(world_on_screen)"
read -r n x0 y0 x1 y1 < <("$shotcheck" ring.png ffffff 60 "$cl" "$ct" "$cr" "$cb")
# A radius of 10 cells: a circle 21 cells across.
d=$((21 * scale))
[ "$n" -gt 60 ] || die "no brush outline at the mouse ($n white pixels)"
[ $((x1 - x0)) -ge $((d - 4)) ] && [ $((x1 - x0)) -le $((d + 4)) ] || die "the outline is $((x1 - x0)) px wide, not about $d"
[ $((y1 - y0)) -ge $((d - 4)) ] && [ $((y1 - y0)) -le $((d + 4)) ] || die "the outline is $((y1 - y0)) px tall, not about $d"
[ $(((x0 + x1) / 2 - sx)) -le 2 ] && [ $((sx - (x0 + x1) / 2)) -le 2 ] || die "the outline is not centred on the mouse"
press bracketleft bracketleft bracketleft bracketleft bracketleft
wait_hud size 5
shot small.png
read -r _ sx0 _ sx1 _ < <("$shotcheck" small.png ffffff 60 "$cl" "$ct" "$cr" "$cb")
[ $((sx1 - sx0)) -lt $((x1 - x0 - 12)) ] || die "the outline did not shrink with the brush"

# A line being dragged is drawn from where it began to the mouse, and painted on release.
press l
wait_hud tool line
cell_to_screen 40 40
xdotool mousemove "$sx" "$sy" mousedown 1
cell_to_screen 240 150
xdotool mousemove "$sx" "$sy"
wait_hud cursor '240 150 1'
shot line.png
read -r n lx0 ly0 lx1 ly1 < <("$shotcheck" line.png ffffff 60 "$cl" "$ct" "$cr" "$cb")
[ $((lx1 - lx0)) -gt $((190 * scale)) ] && [ $((ly1 - ly0)) -gt $((100 * scale)) ] ||
  die "the line being dragged is not drawn across its length ($lx0,$ly0 - $lx1,$ly1)"
[ "$(hud moving)" = 0 ] || die "the line was painted before its release"
xdotool mouseup 1
until_true '[ "$(hud moving)" -gt 100 ]'

# So is a rectangle (of wall, key 3): its outline spans the two corners.
press r 3
wait_hud tool rect
wait_hud material wall
cell_to_screen 20 120
xdotool mousemove "$sx" "$sy" mousedown 1
cell_to_screen 100 180
xdotool mousemove "$sx" "$sy"
wait_hud cursor '100 180 1'
shot rect.png
read -r n rx0 ry0 rx1 ry1 < <("$shotcheck" rect.png ffffff 60 "$cl" "$ct" "$cr" "$cb" )
[ $((rx1 - rx0)) -ge $((81 * scale - 2)) ] && [ $((rx1 - rx0)) -le $((81 * scale + 2)) ] &&
  [ $((ry1 - ry0)) -ge $((61 * scale - 2)) ] && [ $((ry1 - ry0)) -le $((61 * scale + 2)) ] || die "the rectangle being dragged is ($rx0,$ry0 - $rx1,$ry1), not 81x61 cells"
xdotool mouseup 1
until_true '[ "$(hud static)" = $((81 * 61)) ]'

# The materials: the search takes the first match, keys 1..9 the hotbar, i the one under the
# mouse (and puts it on a key).
focus=$(hud focus)
press slash
took_keyboard "$focus"
type_text acid
press Return
wait_hud material acid
wait_hud typing 0
hotbar=$(hud hotbar)
[[ " $hotbar " == *" acid "* ]] || die "acid is not on the hotbar: $hotbar"
press 2
wait_hud material water
press 1
wait_hud material sand
cell_to_screen 60 150                 # in the rectangle of wall painted above
xdotool mousemove "$sx" "$sy"
wait_hud cursor '60 150 1'
wait_hud hud2 '\(60, 150\)  wall, solid, -?[0-9]+ °C'
press 2
wait_hud material water
press i
wait_hud material wall
wait_hud message_text 'picked wall'

# Held still, the brush keeps pouring at its density (as in The Powder Toy), and ctrl+z in the
# middle of the drag takes what was poured so far; the rest of the drag is a step of its own.
press b 1 space
wait_hud paused 0
wait_hud tool brush
moving=$(hud moving)
cell_to_screen 150 20
xdotool mousemove "$sx" "$sy" mousedown 1
sleep 2
until_true "[ \"\$(hud moving)\" -gt $((moving + 600)) ]"
poured=$(($(hud moving) - moving))
press ctrl+z  # the pour so far goes; still held, the brush pours on as a stroke of its own
until_true "[ \"\$(hud moving)\" -lt $((moving + poured / 2)) ]"
cell_to_screen 200 20
xdotool mousemove "$sx" "$sy"
sleep 0.5
xdotool mouseup 1
until_true "[ \"\$(hud moving)\" -gt $moving ]"
press ctrl+z
until_true "[ \"\$(hud moving)\" = $moving ]"
quit_game
echo "e2e_brush: ok (ring ${x0}..${x1}, line ${lx0}..${lx1}, rect ${rx0}..${rx1}, held 2 s: $poured grains)"
