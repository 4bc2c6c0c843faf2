# Shared steps of the end-to-end sessions (e2e.sh, e2e_heat.sh), sourced inside the X server.

# A failing step names itself, so that a failed session says where it stopped.
set -E
trap 'echo "session: \"$BASH_COMMAND\" failed (status $?) at line $LINENO" >&2' ERR

# Waits for the window of the `sandfall play` process $1 and focuses it; sets $win.
wait_for_window() {
  local pid=$1
  win=""
  for i in $(seq 1 100); do
    win=$(xdotool search --onlyvisible --name '^sandfall$' 2>/dev/null | head -1 || true)
    [ -n "$win" ] && break
    kill -0 "$pid" 2>/dev/null || { echo "the window did not open: $(cat play.err)" >&2; exit 1; }
    sleep 0.1
  done
  [ -n "$win" ] || { echo "no window after 10 s" >&2; kill "$pid"; exit 1; }
  xdotool windowactivate --sync "$win" 2>/dev/null || xdotool windowfocus --sync "$win"
  sleep 1
}

# Saves under the name the prompt offers (world-DATE-TIME.sand in the working folder). Each try
# sends ctrl+s and Return: on a loaded machine a key can land before the window is ready for it,
# and ctrl+s in an open prompt only types into its field. Fails, saying so, if nothing is saved.
save_as_offered() {
  for try in $(seq 1 10); do
    xdotool key --window "$win" ctrl+s
    sleep 0.4
    xdotool key --window "$win" Return
    sleep 0.3
    if ls world-*.sand >/dev/null 2>&1; then return 0; fi
  done
  echo "ctrl+s then Return saved nothing in 10 tries" >&2
  return 1
}

# Quits with ctrl+q and waits for the process $1 to end; fails if it does not.
quit_window() {
  local pid=$1
  for try in 1 2 3; do
    xdotool key --window "$win" ctrl+q 2>/dev/null || true
    for i in $(seq 1 30); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null || break
  done
  if kill -0 "$pid" 2>/dev/null; then kill "$pid"; echo "ctrl+q did not close the window" >&2; exit 1; fi
  wait "$pid"
}
