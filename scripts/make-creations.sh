#!/usr/bin/env bash
# Makes the starter gallery, scenes/creations/*.png: creations run from the scenes, the
# experiments (scenes/experiments/*.replay) and the few recipes below (a boat, a volcano, a
# bridge over lava, written as replays here), each a few seconds into its story. Run it again
# when the save format or the materials change. Usage: scripts/make-creations.sh [OUT_DIR]
# (default scenes/creations); SANDFALL=path/to/sandfall to use another build.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-scenes/creations}"
bin="${SANDFALL:-build/release/cli/sandfall}"
if [ ! -x "$bin" ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release -j"$(nproc)" --target sandfall >/dev/null
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# recipe NAME: a replay of a world the scenes and experiments lack, on stdin.
recipe() { cat >"$work/$1.replay"; }

recipe boat <<'EOF'
sandfall-replay 1
size 240 140
seed 3
bodies on
0 rect wall 0 134 239 139 1 any
0 rect wall 0 60 3 133 1 any
0 rect wall 236 60 239 133 1 any
0 rect water 4 90 235 133 1 any
0 begin
0 body wood 80 70 150 70 2 square 1 any
0 body wood 80 70 74 58 2 square 1 any
0 body wood 150 70 156 58 2 square 1 any
120 begin
120 line sand 100 20 130 20 3 round 0.6 any
end 400
EOF

recipe volcano <<'EOF'
sandfall-replay 1
size 300 180
seed 5
bodies on
0 rect wall 0 176 299 179 1 any
0 rect stone 60 160 240 175 1 any
0 rect stone 85 140 215 159 1 any
0 rect stone 110 120 190 139 1 any
0 rect stone 130 100 170 119 1 any
0 rect lava 146 100 154 175 1 any
30 begin
30 line lava 140 92 160 92 4 round 0.8 any
60 begin
60 line lava 135 88 165 88 5 round 0.8 any
90 begin
90 line lava 140 90 160 90 4 round 0.8 any
end 240
EOF

recipe bridge_over_lava <<'EOF'
sandfall-replay 1
size 300 140
seed 7
bodies on
0 rect wall 0 136 299 139 1 any
0 rect wall 0 60 3 135 1 any
0 rect wall 296 60 299 135 1 any
0 rect lava 4 105 295 135 1 any
0 rect wall 30 60 45 104 1 any
0 rect wall 255 60 270 104 1 any
0 rect metal 30 55 270 59 1 any
20 begin
20 line sand 120 10 180 10 3 round 0.6 any
end 240
EOF

# make NAME TITLE STEPS SOURCE: SOURCE is a scene or save (run as it is) or a replay.
make() {
  local name=$1 title=$2 steps=$3 source=$4
  local from=("$source")
  [[ $source == *.replay ]] && from=(--replay "$source")
  "$bin" run "${from[@]}" --steps "$steps" --out-creation "$out/$name.png" --title "$title"
}

make demo "the demo: a hut, a pond, a campfire" 120 scenes/demo.png
make switch "a switch turns a lamp on" 200 scenes/experiments/switch_on_and_off.replay
make bridge_over_lava "a bridge over lava" 240 "$work/bridge_over_lava.replay"
make boat "a boat on a pond, loaded with sand" 400 "$work/boat.replay"
make hourglass "an hourglass" 300 scenes/hourglass.png
make volcano "a volcano" 240 "$work/volcano.replay"
make campfire "a campfire under a wooden roof" 300 scenes/experiments/campfire_under_a_roof.replay
make oil_on_water "oil on water" 300 scenes/oil_on_water.png
make cement_pour "cement poured into a tank" 600 scenes/cement_pour.png
make circuit "batteries, wires and lamps" 120 scenes/electric.png
make fans "fans blow smoke four ways" 300 scenes/experiments/fans_blow_smoke.replay
make layers "sand, water and oil settle into layers" 900 scenes/experiments/layers_settle.replay
make lava_into_pool "lava poured into a pool" 600 scenes/experiments/lava_into_pool.replay
make acid_jar "acid in a glass jar" 900 scenes/experiments/acid_in_a_glass_jar.replay
make bodies "rigid bodies fall and float" 240 scenes/bodies.png
make sand_and_water "sand and water" 240 scenes/sand_and_water.png
ls -l "$out"/*.png | awk '{s += $5} END {printf "sandfall: %d creations, %d KB\n", NR, s / 1024}' >&2
