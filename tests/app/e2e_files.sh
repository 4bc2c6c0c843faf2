#!/usr/bin/env bash
# End to end, as a player: files and settings. ctrl+o lists the folder's worlds (saves and
# scenes; not a picture that is no world, nor the screenshots, which go to a folder of their
# own), newest first, with their sizes and thumbnails, then sandfall's own scenes; the arrow keys
# and Return open one, a typed path still works and a typed folder is listed. The brush, the window's size, the rate, the folder, the hotbar
# and the sound are kept in the XDG config folder between runs; a broken settings line is
# named on stderr and costs only itself.
# Usage: e2e_files.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024

mkdir worlds
world() {  # NAME W H MINUTES_OLD: a world with some sand, saved or as a scene
  printf 'sandfall-replay 1\nsize %d %d\n0 rect sand 2 2 10 10 1 any\nend 1\n' "$2" "$3" > w.replay
  case "$1" in
    *.sand) "$sandfall" run --replay w.replay --save "worlds/$1" > /dev/null ;;
    *.png) "$sandfall" run --replay w.replay --out-scene "worlds/$1" > /dev/null ;;
  esac
  touch -d "$4 minutes ago" "worlds/$1"
}
world old.sand 200 100 30
world scene.png 120 90 20
world newest.sand 80 60 10
echo "not a world" > worlds/notes.txt
convert -size 64x48 xc:'#0cc84d' worlds/picture.png   # a picture, no world: not listed

start_game
open_dialog ctrl+o open
type_text "$work/worlds"
focus=$(hud focus)
press Return                   # a folder: it is listed, and the field is ready for a name
wait_hud files 'newest.sand:80x60 scene.png:120x90 old.sand:200x100 scenes/air_blast.png:256x160 .*'
[[ "$(hud files)" == *" scenes/demo.png:600x600 "* ]] || die "sandfall's scenes are not listed: $(hud files)"
took_keyboard "$focus"
shot open.png
press Down Return              # the first, newest
wait_hud world '80 60'
wait_hud dialog none
press F12                      # a screenshot: into worlds/shots, not among the worlds
wait_hud message_text "screenshot: .*/worlds/shots/sandfall-[0-9-]*\.png"
ls worlds/shots/sandfall-*.png > /dev/null || die "no screenshot in worlds/shots: $(ls -R worlds)"
open_dialog ctrl+o open        # the folder it came from
wait_hud files 'newest.sand:80x60 scene.png:120x90 old.sand:200x100 scenes/air_blast.png:256x160 .*'
press Down Down Return
wait_hud world '120 90'
open_dialog ctrl+o open        # a name typed: in the folder listed
type_text old.sand
press Return
wait_hud world '200 100'
wait_hud message_text "opened .*/worlds/old.sand"
open_dialog ctrl+o open        # the first of sandfall's scenes, after the folder's three
press Down Down Down Down Return
wait_hud world '256 160'
wait_hud message_text "opened .*/scenes/air_blast.png"
open_dialog ctrl+o open        # a whole path typed
type_text "$work/worlds/newest.sand"
press Return
wait_hud world '80 60'
wait_hud dialog none           # closed, and its field no longer takes the keys
wait_hud typing 0

# Settings to keep: a bigger square brush, sound off, a slower rate, the hotbar, a smaller
# window.
press bracketright bracketright bracketright Tab m
wait_hud size 9
wait_hud shape square
wait_hud muted 1
geometry                       # the rate: a click a quarter of the way along its slider
read -r rx ry rw rh <<< "$(hud rate_slider)"
xdotool mousemove $((X + rx + rw / 4)) $((Y + ry + rh / 2)) click 1
until_true '[ "$(hud rate)" -gt 0 ] && [ "$(hud rate)" -lt 60 ]'
rate=$(hud rate)
focus=$(hud focus)             # acid onto the hotbar, through the search
press slash
took_keyboard "$focus"
type_text acid
press Return
wait_hud material acid
wait_hud typing 0
hotbar=$(hud hotbar)
xdotool windowsize "$win" 1000 700
wait_hud window '0 0 1000 700'
quit_game
settings="$XDG_CONFIG_HOME/sandfall/settings.ini"
[ -f "$settings" ] || die "no settings written in $XDG_CONFIG_HOME"
grep -qx 'window = 1000 700' "$settings" || die "the window's size is not kept: $(cat "$settings")"
grep -qx 'brush = 9 square 0.60' "$settings" || die "the brush is not kept: $(cat "$settings")"
grep -qx "folder = $(realpath "$work/worlds")" "$settings" || die "the folder is not kept: $(cat "$settings")"
grep -qx 'sound = off' "$settings" || die "the sound is not kept: $(cat "$settings")"
grep -qx "rate = $rate" "$settings" || die "the rate ($rate) is not kept: $(cat "$settings")"

start_game
geometry
[ "$WIDTH" = 1000 ] && [ "$HEIGHT" = 700 ] || die "the window opened at ${WIDTH}x$HEIGHT, not 1000x700"
wait_hud size 9
wait_hud shape square
wait_hud muted 1
wait_hud rate "$rate"
[ "$(hud hotbar)" = "$hotbar" ] || die "the hotbar is not kept: \"$(hud hotbar)\", was \"$hotbar\""
wait_hud folder "$(realpath "$work/worlds")"
press m                        # sound on again
wait_hud muted 0
quit_game
grep -qx 'sound = on' "$settings" || die "sound on is not kept: $(cat "$settings")"

# --mute is for this time only; a broken line is named and the rest is read.
sed -i 's/^rate = .*/rate = fast/' "$settings"
start_game --mute
wait_hud muted 1
wait_hud size 9
grep -q "sandfall: $settings:[0-9]*: rate: " play.err || die "the broken line is not named: $(cat play.err)"
quit_game
grep -qx 'sound = on' "$settings" || die "--mute changed the setting: $(cat "$settings")"
grep -qx 'rate = 60' "$settings" || die "the broken rate was not set right: $(cat "$settings")"
echo "e2e_files: ok"
