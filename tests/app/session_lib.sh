# Shared steps of the end-to-end tests of the window (sourced by tests/app/e2e*.sh).
#
# Each test starts its own X server (Xvfb picks a free display and says which once it accepts
# connections), so no test waits on or races another's server. Nothing here sleeps for a
# guessed time: each step waits, up to a generous timeout, for what the window reports in its
# log (SANDFALL_HUD_LOG: what the panels show, written after each frame that changed it).

set -E
trap 'echo "session: \"$BASH_COMMAND\" failed (status $?) at line $LINENO" >&2' ERR

# How long any one wait may take, seconds: far longer than it should on a loaded machine.
: "${E2E_TIMEOUT:=60}"
# The folder of these scripts (the scenes are in ../../scenes).
e2e_dir=$(dirname "$(realpath "${BASH_SOURCE[0]}")")

# Prints its arguments and the end of the window's log and stderr, and fails the test.
die() {
  echo "$E2E_NAME: $*" >&2
  if [ -n "${hud_log:-}" ] && [ -f "$hud_log" ]; then
    echo "--- the window's last log:" >&2
    cat "$hud_log" >&2
  fi
  if [ -f "$work/play.err" ]; then
    echo "--- its stderr:" >&2
    tail -20 "$work/play.err" >&2
  fi
  exit 1
}

# A fresh folder for the test, removed at the end, with the window's settings kept in it
# (XDG_CONFIG_HOME) rather than in the user's; sets $work and cds into it.
make_work() {
  E2E_NAME=${E2E_NAME:-$(basename "$0" .sh)}
  work=$(mktemp -d)
  export XDG_CONFIG_HOME="$work/config"
  export SDL_AUDIODRIVER="${SDL_AUDIODRIVER:-dummy}"
  hud_log="$work/hud.log"
  export SANDFALL_HUD_LOG="$hud_log"
  trap 'cleanup' EXIT
  cd "$work"
}

game_pid=""
x_pid=""
cleanup() {
  if [ -n "$game_pid" ] && kill -0 "$game_pid" 2>/dev/null; then kill "$game_pid" 2>/dev/null || true; fi
  if [ -n "$game_pid" ]; then wait "$game_pid" 2>/dev/null || true; fi
  if [ -n "${wm_pid:-}" ]; then kill "$wm_pid" 2>/dev/null || true; fi
  if [ -n "$x_pid" ]; then
    kill "$x_pid" 2>/dev/null || true
    wait "$x_pid" 2>/dev/null || true
  fi
  cd /
  if [ -n "${E2E_KEEP:-}" ]; then echo "$E2E_NAME: kept $work" >&2; else rm -rf "$work"; fi
}

# Starts an X server with a screen of $1 (WxH) and waits until it accepts connections; sets
# DISPLAY.
start_x() {
  local geometry=$1 fd_file="$work/display"
  : > "$fd_file"
  Xvfb -displayfd 3 -screen 0 "${geometry}x24" -nolisten tcp -noreset 3> "$fd_file" \
    2> "$work/xvfb.err" &
  x_pid=$!
  local i
  for i in $(seq 1 $((E2E_TIMEOUT * 10))); do
    [ -s "$fd_file" ] && break
    kill -0 "$x_pid" 2>/dev/null || die "Xvfb did not start: $(cat "$work/xvfb.err")"
    sleep 0.1
  done
  [ -s "$fd_file" ] || die "Xvfb named no display in $E2E_TIMEOUT s"
  export DISPLAY=":$(head -1 "$fd_file")"
  # It said it is ready; check that a client gets in before the game is started.
  for i in $(seq 1 $((E2E_TIMEOUT * 10))); do
    xdotool getdisplaygeometry > /dev/null 2>&1 && return 0
    sleep 0.1
  done
  die "X server $DISPLAY accepts no connections after $E2E_TIMEOUT s"
}

# Starts `sandfall play ARGS...` and waits until its window is up and has drawn a frame; sets
# $win and $game_pid, and X Y WIDTH HEIGHT to the window's geometry.
start_game() {
  rm -f "$hud_log"
  "$sandfall" play "$@" > "$work/play.out" 2> "$work/play.err" &
  game_pid=$!
  win=""
  local i
  for i in $(seq 1 $((E2E_TIMEOUT * 10))); do
    kill -0 "$game_pid" 2>/dev/null || die "the window did not open: $(cat "$work/play.err")"
    # Only once a frame is drawn: SDL may replace the window it first made when it sets up
    # its renderer. Then this game's window (SDL sets _NET_WM_PID), not one of a game that has
    # just quit.
    if [ -s "$hud_log" ]; then
      win=$(xdotool search --all --onlyvisible --pid "$game_pid" --name '^sandfall$' 2>/dev/null |
        tail -1 || true)
      [ -n "$win" ] && xdotool getwindowgeometry "$win" > /dev/null 2>&1 && break
      win=""
    fi
    sleep 0.1
  done
  [ -n "$win" ] || die "no window drawn after $E2E_TIMEOUT s"
  focus_game
  geometry
}

# X Y WIDTH HEIGHT of the window, on the screen. From xwininfo: under a window manager that
# puts the window in a frame, xdotool's geometry adds the window's place in its frame twice.
geometry() {
  local info
  info=$(xwininfo -id "$win" 2>/dev/null) || die "window $win is gone"
  X=$(sed -n 's/^ *Absolute upper-left X: *//p' <<< "$info")
  Y=$(sed -n 's/^ *Absolute upper-left Y: *//p' <<< "$info")
  WIDTH=$(sed -n 's/^ *Width: *//p' <<< "$info")
  HEIGHT=$(sed -n 's/^ *Height: *//p' <<< "$info")
}

# Starts openbox on the X server and waits until it manages windows; sets wm_pid.
start_wm() {
  openbox > "$work/wm.log" 2>&1 &
  wm_pid=$!
  until_wm '[ -n "$(xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -o "0x[0-9a-f]*")" ]'
}

until_wm() {
  local i
  for i in $(seq 1 $((E2E_TIMEOUT * 10))); do
    eval "$1" && return 0
    kill -0 "$wm_pid" 2>/dev/null || die "openbox did not start: $(cat "$work/wm.log")"
    sleep 0.1
  done
  die "openbox did not take the screen in $E2E_TIMEOUT s"
}

# The value of KEY in the window's log.
hud() {
  sed -n "s/^$1=//p" "$hud_log" 2>/dev/null | head -1
}

# Waits until KEY's value in the log matches the extended regex $2 (whole value).
wait_hud() {
  local key=$1 want=$2 i
  for i in $(seq 1 $((E2E_TIMEOUT * 20))); do
    [[ "$(hud "$key")" =~ ^($want)$ ]] && return 0
    kill -0 "$game_pid" 2>/dev/null || die "the window closed while waiting for $key=$want"
    sleep 0.05
  done
  die "waited $E2E_TIMEOUT s for $key=$want; it is \"$(hud "$key")\""
}

# Waits until a command succeeds, e.g. until_true '[ "$(hud step)" -ge 100 ]'.
until_true() {
  local i
  for i in $(seq 1 $((E2E_TIMEOUT * 20))); do
    eval "$1" && return 0
    kill -0 "$game_pid" 2>/dev/null || die "the window closed while waiting for: $1"
    sleep 0.05
  done
  die "waited $E2E_TIMEOUT s for: $1"
}

# Gives the window the keyboard's focus and waits until the server says it has it.
focus_game() {
  local i
  for i in $(seq 1 $((E2E_TIMEOUT * 10))); do
    [ "$(xdotool getwindowfocus 2>/dev/null || true)" = "$win" ] && return 0
    xdotool windowfocus "$win" 2>/dev/null || true
    sleep 0.1
  done
  die "the window did not get the keyboard's focus in $E2E_TIMEOUT s"
}

# Keys to the window (xdotool names: space, ctrl+s, Return, bracketright, ...), typed on the
# (virtual) keyboard with the window focused: keys sent to a window as events of their own
# lose their modifiers, since SDL checks them against the keyboard's state.
press() {
  focus_game
  xdotool key "$@"
}

# Opens a dialog with $1 (e.g. ctrl+s) and waits until it is $2 and its text field has taken
# the keyboard.
open_dialog() {
  local focus
  focus=$(hud focus)
  press "$1"
  wait_hud dialog "$2"
  took_keyboard "$focus"
}

# Waits until a text field has taken the keyboard since the log said focus=$1.
took_keyboard() {
  until_true "[ \"\$(hud focus)\" -gt $1 ] && [ \"\$(hud typing)\" = 1 ]"
}

# Types text into the field that has the keyboard.
type_text() {
  focus_game
  xdotool type --delay 20 "$1"
}

# A screenshot of the whole screen, after the window has drawn a frame since this was called
# (the log is written after each frame that changed it, and the frame count is in it).
shot() {
  local frame
  frame=$(hud frame)
  until_true "[ \"\$(hud frame)\" != \"$frame\" ]"
  import -window root "$1"
}

# Quits with ctrl+q and waits for the game to end; fails if it does not.
quit_game() {
  press ctrl+q
  local i
  for i in $(seq 1 $((E2E_TIMEOUT * 10))); do
    kill -0 "$game_pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$game_pid" 2>/dev/null; then
    kill "$game_pid"
    die "ctrl+q did not close the window"
  fi
  wait "$game_pid" || die "the game exited with status $?: $(cat "$work/play.err")"
  game_pid=""
  # The server takes the window down once it sees the client gone: wait for that too.
  for i in $(seq 1 $((E2E_TIMEOUT * 10))); do
    xdotool search --name '^sandfall$' > /dev/null 2>&1 || return 0
    sleep 0.1
  done
  die "the window of the game that quit is still there"
}

# The screen position of the middle of cell ($1, $2), as the window draws the world now: sets
# sx and sy.
cell_to_screen() {
  geometry
  read -r wx wy _ _ <<< "$(hud world_rect)"
  local scale
  scale=$(hud scale)
  sx=$(awk -v o="$X" -v w="$wx" -v s="$scale" -v c="$1" 'BEGIN { printf "%d", o + w + (c + 0.5) * s }')
  sy=$(awk -v o="$Y" -v w="$wy" -v s="$scale" -v c="$2" 'BEGIN { printf "%d", o + w + (c + 0.5) * s }')
}

# The world's rectangle on the screen: "left top right bottom", for shotcheck.
world_on_screen() {
  geometry
  local wx wy ww wh
  read -r wx wy ww wh <<< "$(hud world_rect)"
  echo "$((X + wx)) $((Y + wy)) $((X + wx + ww - 1)) $((Y + wy + wh - 1))"
}

# Drags with button $1 through the cells given as "x,y" pairs, moving in small steps.
drag_cells() {
  local button=$1
  shift
  local first=1 p
  for p in "$@"; do
    cell_to_screen "${p%,*}" "${p#*,}"
    if [ "$first" = 1 ]; then
      xdotool mousemove "$sx" "$sy" mousedown "$button"
      first=0
    else
      xdotool mousemove "$sx" "$sy"
    fi
    sleep 0.02
  done
  xdotool mouseup "$button"
}

# Plays the recording $1 headless (with any further arguments, say --out-scene F) and in the
# window, and dies unless both end on the same hash; that hash is left in replay_hash.
same_replay_hash() {
  local file=$1 headless window in_window
  shift
  headless=$("$sandfall" run --replay "$file" --stats "$@")
  window=$(timeout 120 "$sandfall" play --replay "$file" --rate 0 --stats --quit-at-end \
    2> replay.err) || die "the replay in the window failed: $(cat replay.err)"
  replay_hash=$(echo "$headless" | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')
  in_window=$(echo "$window" | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')
  [ -n "$replay_hash" ] && [ "$replay_hash" = "$in_window" ] ||
    die "the replay's hash differs: headless $replay_hash, window $in_window"
}
