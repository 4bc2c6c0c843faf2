#!/usr/bin/env bash
# End to end, as a player: the sound, through SDL's disk audio driver (the samples go to a file
# at the speed they would be played). An empty world is silent; a fire is heard; m silences it
# and is kept as a setting; --mute silences one run and leaves the setting alone; a blast of
# gunpowder is heard as one.
# Usage: e2e_sound.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
shotcheck=$(realpath "$2")
export SDL_AUDIODRIVER=disk
source "$(dirname "$(realpath "$0")")/session_lib.sh"
make_work
start_x 1280x1024
export SDL_DISKAUDIOFILE="$work/sound.raw"
bytes_per_s=$((48000 * 4))

# Waits until the sound file holds $1 seconds more than it does now.
listen() {
  local start
  start=$(stat -c %s "$SDL_DISKAUDIOFILE" 2>/dev/null || echo 0)
  until_true "[ \$(stat -c %s \"$SDL_DISKAUDIOFILE\" 2>/dev/null || echo 0) -ge $((start + $1 * bytes_per_s)) ]"
}
level() {  # "rms peak samples" of the last $1 seconds
  "$shotcheck" --rms "$SDL_DISKAUDIOFILE" "$1"
}

start_game --size 200x150
wait_hud sound open
listen 2
read -r rms peak _ < <(level 1)
[ "$peak" = 0.000000 ] || die "an empty world is not silent (rms $rms, peak $peak)"
quit_game

# A fire: wood burning on a floor, in view.
printf '%s\n' 'sandfall-replay 1' 'size 200 150' '0 rect wall 0 145 199 149 1 any' \
  '0 rect wood 40 100 160 144 1 any' '0 rect fire 40 95 160 99 1 any' 'end 1' > fire.replay
"$sandfall" run --replay fire.replay --steps 30 --save fire.sand > /dev/null
rm -f "$SDL_DISKAUDIOFILE"
start_game fire.sand
until_true '[ "$(hud heard | cut -d" " -f1)" -gt 500 ]'
listen 2
read -r fire_rms _ _ < <(level 1)
awk -v r="$fire_rms" 'BEGIN { exit !(r > 0.02) }' || die "the fire is not heard (rms $fire_rms)"
press m
wait_hud muted 1
listen 1
read -r rms peak _ < <(level 0.5)
awk -v p="$peak" 'BEGIN { exit !(p < 0.0001) }' || die "m did not silence the fire (peak $peak)"
quit_game
grep -qx 'sound = off' "$XDG_CONFIG_HOME/sandfall/settings.ini" || die "muting is not kept"

start_game fire.sand
wait_hud muted 1
press m
wait_hud muted 0
listen 2
read -r rms _ _ < <(level 1)
awk -v r="$rms" 'BEGIN { exit !(r > 0.02) }' || die "m did not bring the sound back (rms $rms)"
quit_game
grep -qx 'sound = on' "$XDG_CONFIG_HOME/sandfall/settings.ini" || die "unmuting is not kept"

rm -f "$SDL_DISKAUDIOFILE"
start_game fire.sand --mute
wait_hud muted 1
listen 2
read -r rms peak _ < <(level 1.5)
awk -v p="$peak" 'BEGIN { exit !(p < 0.0001) }' || die "--mute is not silent (peak $peak)"
quit_game
grep -qx 'sound = on' "$XDG_CONFIG_HOME/sandfall/settings.ini" || die "--mute changed the setting"

# A blast: gunpowder set off by fire.
printf '%s\n' 'sandfall-replay 1' 'size 200 150' '0 rect wall 0 145 199 149 1 any' \
  '0 rect gunpowder 60 110 140 144 1 any' 'end 1' > powder.replay
"$sandfall" run --replay powder.replay --steps 60 --save powder.sand > /dev/null
start_game powder.sand
wait_hud sound open
press 4                         # fire
cell_to_screen 100 105
xdotool mousemove "$sx" "$sy" click 1
until_true '[ "$(hud blasts)" -gt 0 ]'
quit_game
echo "e2e_sound: ok (fire rms $fire_rms; muted, unmuted, --mute; blasts heard)"
