#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer, UndefinedBehaviorSanitizer: the files
# sandfall reads, and the C API driven by a stream of calls) and runs each for SECONDS (default
# 60), starting from the seeds in fuzz/corpus/ plus what earlier runs on this machine found
# (build/fuzz/corpus/), with the words of its format (fuzz/dict/). Fails
# on any finding, leaving the input that caused it as build/fuzz/crash-*; fix it and keep that
# input in fuzz/corpus/TARGET/.
# A longer hunt: scripts/fuzz.sh 3600
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DSANDFALL_FUZZ=ON -DSANDFALL_WERROR=ON -DSANDFALL_TESTS=OFF \
  -DSANDFALL_BENCH=OFF >/dev/null
cmake --build build/fuzz -j"$(nproc)" --target fuzz_scene_png fuzz_sand fuzz_creation fuzz_link fuzz_materials \
  fuzz_replay fuzz_capi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for target in scene_png sand creation link materials replay capi; do
  corpus=build/fuzz/corpus/$target
  mkdir -p "$corpus"
  cp fuzz/corpus/$target/* "$corpus"/
  log=build/fuzz/$target.log
  if ! (cd build/fuzz && ./fuzz/fuzz_$target -max_total_time="$seconds" -rss_limit_mb=3072 \
          -max_len=262144 -timeout=30 -print_final_stats=1 -dict="../../fuzz/dict/$target.dict" \
          "corpus/$target" >"$target.log" 2>&1); then
    grep -E "ERROR|SUMMARY|runtime error|Test unit written" "$log" >&2 || tail -20 "$log" >&2
    echo "fuzz: $target found a problem (log: $log)" >&2
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "fuzz: $target: $runs runs in ${seconds} s, $(ls "$corpus" | wc -l) inputs in the corpus, no findings" >&2
done
