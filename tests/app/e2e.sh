#!/usr/bin/env bash
# End to end, as a player: starts the real `sandfall` window under Xvfb, drives it with xdotool
# (select sand, drag a stroke, wait, pause, save, quit), and checks the screenshots, the saved
# scene and the recording: the window and `sandfall run --replay` must give the same hash.
# Usage: e2e.sh SANDFALL SHOTCHECK
set -euo pipefail
sandfall=$(realpath "$1")
lib=$(dirname "$(realpath "$0")")/session_lib.sh
shotcheck=$(realpath "$2")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"

fail() { echo "e2e: $*" >&2; exit 1; }

# The session, inside one X server.
cat > session.sh <<'INNER'
#!/usr/bin/env bash
set -euo pipefail
sandfall=$1
"$sandfall" play --size 300x200 --record rec.replay > play.out 2> play.err &
pid=$!
source "$2"
wait_for_window $pid
eval "$(xdotool getwindowgeometry --shell "$win")"   # X Y WIDTH HEIGHT
# The world fills the window right of the 250-pixel sidebar; stroke across its upper middle.
left=$((X + 250)); span=$((WIDTH - 250))
echo "$left $Y $((X + WIDTH - 1)) $((Y + HEIGHT - 1))" > canvas   # for the checks outside
y=$((Y + HEIGHT * 30 / 100))
xdotool key --window "$win" space          # pause, so the stroke can be seen where it was drawn
xdotool key --window "$win" 1              # sand
xdotool mousemove $((left + span * 30 / 100)) $y mousedown 1
for i in $(seq 1 20); do xdotool mousemove $((left + span * (30 + 2 * i) / 100)) $y; sleep 0.02; done
xdotool mouseup 1
sleep 0.5
import -window root stroke.png
xdotool key --window "$win" space          # let it fall
sleep 3
xdotool key --window "$win" space          # pause again
sleep 0.3
import -window root fallen.png
save_as_offered
quit_window $pid
INNER
chmod +x session.sh
timeout 60 xvfb-run -a -s "-screen 0 1280x1024x24" ./session.sh "$sandfall" "$lib" ||
  fail "the session failed: $(cat play.err 2>/dev/null)"

# The stroke shows sand where it was drawn: a wide, flat band of sand-coloured pixels (in the
# world, right of the sidebar with its sand swatch).
read -r cl ct cr cb < canvas
read -r n x0 y0 x1 y1 < <("$shotcheck" stroke.png e6c878 40 "$cl" "$ct" "$cr" "$cb")
[ "$n" -gt 200 ] || fail "no sand where the stroke was drawn ($n pixels)"
[ $((x1 - x0)) -gt $((3 * (y1 - y0))) ] || fail "the stroke is not a horizontal band ($x0,$y0 - $x1,$y1)"
stroke_bottom=$y1
# After three seconds it has fallen to the floor: the sand's lowest pixel is far lower.
read -r n2 fx0 fy0 fx1 fy1 < <("$shotcheck" fallen.png e6c878 40 "$cl" "$ct" "$cr" "$cb")
[ "$n2" -gt 200 ] || fail "the sand has gone ($n2 pixels)"
[ "$fy1" -gt $((stroke_bottom + 200)) ] || fail "the sand did not fall (lowest pixel $fy1, stroke at $stroke_bottom)"
[ "$fy0" -gt "$stroke_bottom" ] || fail "sand is still up where it was drawn"

# The saved world loads in `sandfall run` and holds the sand.
saved=$(ls world-*.sand 2>/dev/null | head -1)
[ -n "$saved" ] || fail "ctrl+s saved nothing"
"$sandfall" run "$saved" --steps 0 --stats > saved.json
sand=$(sed -n 's/.*"sand":\([0-9]*\).*/\1/p' saved.json)
[ "${sand:-0}" -gt 100 ] || fail "the saved world has no sand ($sand)"

# The recording replays to the same world headless and in the window.
[ -f rec.replay ] || fail "no recording"
headless=$("$sandfall" run --replay rec.replay --stats)
window=$(timeout 60 xvfb-run -a -s "-screen 0 1280x1024x24" "$sandfall" play --replay rec.replay \
  --rate 0 --stats --quit-at-end)
h1=$(echo "$headless" | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')
h2=$(echo "$window" | sed -n 's/.*"hash":"\([0-9a-f]*\)".*/\1/p')
[ -n "$h1" ] && [ "$h1" = "$h2" ] || fail "the replay's hash differs: headless $h1, window $h2"
# The frame's parts can be timed in the window.
timing=$(timeout 60 xvfb-run -a -s "-screen 0 1280x1024x24" "$sandfall" bench --app 30 --scene mix \
  --size 200x150 --threads 1)
for part in step render upload ui present total; do
  echo "$timing" | grep -q "\"$part\":[0-9]" || fail "bench --app gives no $part time: $timing"
done
echo "$timing" | grep -q '"frames":30,' || fail "bench --app did not time 30 frames: $timing"
echo "e2e: ok (stroke $n px, fallen to y=$fy1, saved sand $sand, replay hash $h1)"
