#!/usr/bin/env bash
# Prints the slowest tests of the last ctest run in a build folder, from ctest's own log, with
# each one's share of its time limit: a test that creeps towards its limit is seen before it
# fails on a busy machine.
# Usage: scripts/slowest-tests.sh BUILD_DIR [COUNT]   (COUNT: 10 unless given)
set -euo pipefail
build=${1:?usage: slowest-tests.sh BUILD_DIR [COUNT]}
count=${2:-10}
log=$build/Testing/Temporary/LastTest.log
if [ ! -r "$log" ]; then
  echo "slowest-tests: no ctest log in $build (run ctest there first)" >&2
  exit 1
fi
# The log holds a block for each test: "N/M Testing: NAME", then "Test time =   S sec".
times=$(awk '/^[0-9]+\/[0-9]+ Testing: / { name = $3 }
             /^Test time = / && name != "" { print $4, name; name = "" }' "$log")
# Each test's time limit (its TIMEOUT), from ctest's listing of the tests as JSON, where a
# test's name stands six spaces in and its properties deeper. Listing the tests leaves a new,
# empty LastTest.log, so the run's is put back.
saved=$(mktemp)
cp "$log" "$saved"
limits=$(cd "$build" && ctest --show-only=json-v1 2>/dev/null |
  awk '/^      "name" : / { test = $3; gsub(/[",]/, "", test) }
       /"name" : "TIMEOUT"/ { timeout = 1; next }
       timeout && /"value" : / { v = $3; gsub(/,/, "", v); print test, v + 0; timeout = 0 }')
mv "$saved" "$log"

echo "the $count slowest tests of $build:"
# awk, not head, takes the first COUNT: it reads to the end, so sort never writes into a closed
# pipe (which, under pipefail, fails the script with SIGPIPE's 141 once the log is long).
sort -k1,1 -rn <<<"$times" | awk -v n="$count" 'NR <= n' |
  while read -r seconds name; do
    limit=$(awk -v n="$name" '$1 == n { print $2; exit }' <<<"$limits")
    if [ -n "$limit" ]; then
      share=$(awk -v s="$seconds" -v l="$limit" 'BEGIN { printf "%d", 100 * s / l }')
      printf '%9.2f s  %3d%% of its %s s  %s\n' "$seconds" "$share" "$limit" "$name"
    else
      printf '%9.2f s  (no time limit)  %s\n' "$seconds" "$name"
    fi
  done
