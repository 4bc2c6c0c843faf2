#!/usr/bin/env bash
# End to end, as a player: a world with a pool of lava in the real window under Xvfb. `h` shows
# the heat view (its legend bar appears along the bottom of the world); after lava is taken out
# of the materials file, F5 reloads it and the lava is gone from the world, which is then saved.
# Usage: e2e_heat.sh SANDFALL SHOTCHECK SOURCE_DIR
set -euo pipefail
sandfall=$(realpath "$1")
lib=$(dirname "$(realpath "$0")")/session_lib.sh
shotcheck=$(realpath "$2")
source_dir=$(realpath "$3")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"

fail() { echo "e2e_heat: $*" >&2; exit 1; }

cp "$source_dir/data/materials.toml" mats.toml
printf 'sandfall-replay 1\nsize 300 200\n0 rect wall 0 195 299 199 1 any\n0 rect lava 100 130 200 194 1 any\nend 1\n' > hot.replay
"$sandfall" run --replay hot.replay --save hot.sand > /dev/null

cat > session.sh <<'INNER'
#!/usr/bin/env bash
set -euo pipefail
sandfall=$1
"$sandfall" play hot.sand --materials mats.toml > play.out 2> play.err &
pid=$!
source "$2"
wait_for_window $pid
eval "$(xdotool getwindowgeometry --shell "$win")"   # X Y WIDTH HEIGHT
echo "$((X + 250)) $Y $((X + WIDTH - 1)) $((Y + HEIGHT - 1))" > canvas
xdotool key --window "$win" space          # pause: the lava stays lava while we look
sleep 0.3
import -window root materials.png
xdotool key --window "$win" h
sleep 0.5
import -window root heat.png
xdotool key --window "$win" h
# Lava leaves the materials file (stone, which melted into it, now melts into glass).
python3 - <<'PY'
s = open('mats.toml').read()
i = s.index('[[material]]\nname = "lava"')
j = s.index('[[material]]', i + 1)
s = (s[:i] + s[j:]).replace('hot_into = "lava"', 'hot_into = "glass"')
open('mats.toml', 'w').write(s)
PY
xdotool key --window "$win" F5
sleep 0.5
save_as_offered
quit_window $pid
INNER
chmod +x session.sh
# Displays from :150, apart from e2e.sh's (from :99): a server of the test before may still
# be shutting down when this one starts.
timeout 60 xvfb-run -a -n 150 -s "-screen 0 1280x1024x24" ./session.sh "$sandfall" "$lib" ||
  fail "the session failed: $(cat play.err 2>/dev/null)"

# The heat view's legend starts with the colour of -60 C (#2030c0): a flat band of it at the
# left of the bottom of the world, which the materials view does not have.
read -r cl ct cr cb < canvas
read -r cold x0 y0 x1 y1 < <("$shotcheck" heat.png 2030c0 24 "$cl" "$ct" "$cr" "$cb")
[ "$cold" -gt 100 ] || fail "no legend in the heat view ($cold pixels of its coldest colour)"
[ $((x1 - x0)) -gt $((y1 - y0)) ] || fail "the legend's cold end is not a bar ($x0,$y0 - $x1,$y1)"
[ "$y0" -gt $(((ct + cb) / 2)) ] || fail "the legend is not along the bottom (y=$y0)"
read -r before _ < <("$shotcheck" materials.png 2030c0 24 "$cl" "$ct" "$cr" "$cb")
[ "$before" -lt 20 ] || fail "the materials view already shows the legend's colour ($before)"

# After F5 the world has no lava: the saved world loads under the edited file.
saved=$(ls world-*.sand 2>/dev/null | head -1)
[ -n "$saved" ] || fail "ctrl+s saved nothing"
"$sandfall" run "$saved" --materials mats.toml --steps 0 --stats > saved.json ||
  fail "the saved world does not load under the reloaded materials"
grep -q '"lava"' saved.json && fail "lava is still in the world after F5: $(cat saved.json)"
grep -q '"glass"' saved.json || fail "the reloaded table is not the one saved: $(cat saved.json)"
echo "e2e_heat: ok (legend $cold px; after F5 no lava)"
