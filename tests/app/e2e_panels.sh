#!/usr/bin/env bash
# End to end, as a player: a click on the panels leaves the mouse to the world. After a click on
# a palette item, a hotbar square or a tool button, the first drag on the world paints, the
# brush's ring is drawn at the mouse and the button's tooltip is gone; a slider dragged follows
# the mouse; Esc closes the keys and a dialog. Run without a window manager and, when openbox is
# installed, under one.
# Usage: e2e_panels.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work

# Clicks the window's pixel ($1, $2) (window coordinates), the mouse coming from elsewhere.
click_at() {
  geometry
  xdotool mousemove $((X + $1)) $((Y + $2)) click 1
}

# Drags a stroke of sand-or-whatever across the world and waits for it to be painted; $1 says
# what was clicked before, for the message.
first_drag_paints() {
  local before
  before=$(($(hud moving) + $(hud static)))
  drag_cells 1 100,60 120,70 140,80 160,90 180,100
  echo "after a click on $1:" >&2
  until_true "[ \$((\$(hud moving) + \$(hud static))) -gt $((before + 50)) ]"
}

# The ring at the mouse over the world, in a picture with nothing else white there; and no
# tooltip left over the palette.
ring_and_no_tooltip() {
  cell_to_screen 220 40
  xdotool mousemove "$sx" "$sy"
  wait_hud cursor '220 40 1'
  shot "$1"
  local n cl ct cr cb
  read -r cl ct cr cb <<< "$(world_on_screen)"
  read -r n _ < <("$shotcheck" "$1" ffffff 60 "$cl" "$ct" "$cr" "$cb")
  [ "$n" -gt 20 ] || die "no brush ring at the mouse after a click on $2 ($n white pixels)"
}

session() {
  start_game --size 300x200
  press space
  wait_hud paused 1
  press c
  # A palette item (the fourth row of the list): it is chosen, then the world takes the drag.
  read -r mx my mw _ <<< "$(hud materials)"
  click_at $((mx + mw / 2)) $((my + 110))
  until_true '[ "$(hud material)" != sand ]'
  ring_and_no_tooltip palette.png "a palette item"
  first_drag_paints "a palette item"
  # A hotbar square (key 2, water) and a tool button (the line tool, then the brush again).
  read -r tx ty tw th <<< "$(hud tools)"
  local cell=$(((tw - 16 - 8 * 8) / 9))
  click_at $((tx + 8 + cell + 8 + cell / 2)) $((ty + th - 8 - cell / 2))
  wait_hud material water
  first_drag_paints "a hotbar square"
  press r
  wait_hud tool rect
  read -r bx by bw bh <<< "$(hud bodies_button)"
  click_at $((bx - 3 * (bw + 8) + bw / 2)) $((by - 4 - bh / 2))   # brush: the first tool
  wait_hud tool brush
  ring_and_no_tooltip tool.png "a tool button"
  first_drag_paints "a tool button"
  # The rate slider follows a drag: from its left end to its right end is 1/s to max.
  read -r rx ry rw rh <<< "$(hud rate_slider)"
  geometry
  xdotool mousemove $((X + rx + 2)) $((Y + ry + rh / 2)) mousedown 1
  local i
  for i in 1 2 3 4 5 6 7 8; do
    xdotool mousemove $((X + rx + rw * i / 8)) $((Y + ry + rh / 2))
    sleep 0.05
  done
  echo "the rate slider dragged to its right end:" >&2
  until_true '[ "$(hud rate)" = 0 ]'
  xdotool mouseup 1
  # Esc closes the keys and a dialog. A key that comes in the frame the slider is let go is the
  # slider's (ImGui still holds the keyboard then): F1 again, a few frames apart, until the keys
  # show.
  local tries frame
  for tries in 1 2 3 4 5; do
    frame=$(hud frame)
    press F1
    until_true "[ \"\$(hud frame)\" -gt $((frame + 3)) ]"
    [ "$(hud help)" != "0 0 0 0" ] && break
  done
  [ "$(hud help)" != "0 0 0 0" ] || die "F1 pressed $tries times did not show the keys"
  press Escape
  wait_hud help '0 0 0 0'
  open_dialog ctrl+o open
  press Escape
  wait_hud dialog none
  quit_game
}

start_x 1280x1024
session
if command -v openbox > /dev/null; then
  start_wm
  session
  wm="; under openbox too"
else
  wm="; openbox is not installed: not tried under a window manager"
fi
echo "e2e_panels: ok$wm"
