#!/usr/bin/env bash
# End to end, as a player: the world in the window. A world larger than the screen opens in a
# window that fits the screen, zoomed out so that all of it is seen (its four walls on the
# screenshot); a small one is fitted as large as it goes, refitted when the window is resized;
# - zooms out below 1:1 and 0 fits again; at 640x480 the HUD and the messages (wrapped) stay
# beside the panels and inside the window; ctrl+n makes a world of a typed size, and c clears
# it keeping its size.
# Usage: e2e_view.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1600x1000

# --size 1500x1000 on a 1600x1000 screen: the window stays on the screen.
start_game --size 1500x1000
[ "$X" -ge 0 ] && [ "$Y" -ge 0 ] && [ $((X + WIDTH)) -le 1600 ] && [ $((Y + HEIGHT)) -le 1000 ] ||
  die "--size 1500x1000 opened a window off the screen ($X,$Y ${WIDTH}x$HEIGHT)"
wait_hud world '1500 1000'
quit_game

# A 1500x1000 world walled round on a 1600x1000 screen.
printf 'sandfall-replay 1\nsize 1500 1000\n0 rect wall 0 0 1499 3 1 any\n0 rect wall 0 996 1499 999 1 any\n0 rect wall 0 0 3 999 1 any\n0 rect wall 1496 0 1499 999 1 any\nend 1\n' > big.replay
"$sandfall" run --replay big.replay --save big.sand > /dev/null
start_game big.sand
[ "$WIDTH" -le 1600 ] && [ "$HEIGHT" -le 1000 ] || die "the window (${WIDTH}x$HEIGHT) is larger than the screen"
[ "$X" -ge 0 ] && [ "$Y" -ge 0 ] && [ $((X + WIDTH)) -le 1600 ] && [ $((Y + HEIGHT)) -le 1000 ] ||
  die "the window reaches off the screen ($X,$Y ${WIDTH}x$HEIGHT)"
press space
wait_hud paused 1
scale=$(hud scale)
awk -v s="$scale" 'BEGIN { exit !(s < 1) }' || die "a world larger than the window is not zoomed out ($scale)"
read -r cx cy cw ch <<< "$(hud canvas)"
shot big.png
read -r n x0 y0 x1 y1 < <("$shotcheck" big.png 808080 40 "$((X + cx))" "$((Y + cy))" \
  "$((X + cx + cw - 1))" "$((Y + cy + ch - 1))")
# All four walls are in the canvas, and the world fills it one way or the other.
expect_w=$(awk -v s="$scale" 'BEGIN { printf "%d", 1500 * s }')
[ $((x1 - x0 + 1)) -ge $((expect_w - 3)) ] || die "the walls span $((x1 - x0 + 1)) px, not the world's $expect_w"
[ $((x1 - x0 + 1)) -ge $((cw - 20)) ] || [ $((y1 - y0 + 1)) -ge $((ch - 20)) ] ||
  die "the world ($x0,$y0 - $x1,$y1) does not fill the canvas ${cw}x$ch"
quit_game

# The 240x360 hourglass: as large as it fits, not a stamp.
start_game "$e2e_dir/../../scenes/hourglass.png"
read -r cx cy cw ch <<< "$(hud canvas)"
read -r wx wy ww wh <<< "$(hud world_rect)"
[ "$wh" -ge $((ch * 3 / 4)) ] || die "the hourglass is ${ww}x$wh in a canvas of ${cw}x$ch"
fit=$(hud fitted)
# Resizing the window refits the world.
xdotool windowsize "$win" 900 600
wait_hud window '0 0 900 600'
until_true '[ "$(hud fitted)" != "'"$fit"'" ] && [ "$(hud scale)" = "$(hud fitted)" ]'
read -r cx cy cw ch <<< "$(hud canvas)"
read -r wx wy ww wh <<< "$(hud world_rect)"
# One rule: the largest whole scale that fits (sharp cells), whatever the window's size.
scale=$(hud scale)
[[ "$scale" =~ ^[0-9]+$ ]] || die "after resizing, the world is drawn at $scale, not a whole scale"
[ "$wy" -ge "$cy" ] && [ $((wy + wh)) -le $((cy + ch)) ] && [ "$wh" = $((360 * scale)) ] &&
  { [ $((360 * (scale + 1))) -gt $((ch - 8)) ] || [ $((240 * (scale + 1))) -gt $((cw - 8)) ]; } ||
  die "after resizing, the world ($wy+$wh at ${scale}x) is not the largest whole scale in the canvas ($cy+$ch)"
# - zooms out below 1:1 and 0 fits again.
press minus minus
wait_hud fit 0
until_true 'awk -v s="$(hud scale)" "BEGIN { exit !(s < 1) }"'
press 0
wait_hud fit 1
[ "$(hud scale)" = "$(hud fitted)" ] || die "0 did not return to the fit"
press plus
wait_hud fit 0
press 0
wait_hud fit 1

# The smallest window: the HUD and the messages beside the panels, inside the window.
xdotool windowsize "$win" 640 480
wait_hud window '0 0 640 480'
inside() {  # KEY: its box lies right of the panels and within the window, from this frame on
  local bx by bw bh frame
  if [ "$1" != message ]; then  # (a message is logged from its second frame, at its size)
    frame=$(hud frame)
    until_true "[ \"\$(hud frame)\" -gt $((frame + 2)) ]"
  fi
  read -r bx by bw bh <<< "$(hud "$1")"
  [ "$bw" -gt 0 ] || die "$1 is not shown"
  [ "$bx" -ge 250 ] && [ "$by" -ge 0 ] && [ $((bx + bw)) -le 640 ] && [ $((by + bh)) -le 480 ] ||
    die "$1 ($bx,$by ${bw}x$bh) is under the panels or past the window's edge"
}
inside hud
press h
wait_hud message_text 'heat view: .*'
inside message
read -r _ _ _ mh <<< "$(hud message)"
[ "$mh" -gt 40 ] || die "the heat view's long message is not wrapped (height $mh)"
shot small-heat.png
press h
long="no/such/folder/with/a/rather/long/name/that/goes/on/and/on/for/a/while/world.sand"
open_dialog ctrl+o open
type_text "$long"
press Return
wait_hud message_text ".*no/such/folder.*"
inside message
inside hud
shot small-error.png

# ctrl+n: a world of any size; c keeps it.
open_dialog ctrl+n new
type_text 320x180
press Return
wait_hud world '320 180'
wait_hud fit 1
press c
wait_hud message_text 'cleared.*'
[ "$(hud world)" = "320 180" ] || die "clear changed the world's size to $(hud world)"
quit_game
echo "e2e_view: ok (1500x1000 at $scale, walls $x0..$x1; resized and 640x480 layouts inside)"
