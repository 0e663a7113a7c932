#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz/ with clang++ 14 (-fsanitize=fuzzer,address,
# undefined; a UB report aborts) and runs each for a bounded time on a copy of its checked-in
# corpus (tests/fuzz/corpus/<name>/: our real files). Fails when a harness crashes, reports, leaks,
# exceeds the memory cap or hangs; the crashing input is left in OUT_DIR/<name>/.
#
#   tests/fuzz/run_fuzz.sh [SECONDS_PER_HARNESS (20)] [OUT_DIR (build-fuzz)]
#
# It prints one line per harness: executions, seconds, corpus size before and after.
# Its build directory shares nothing with the g++ builds.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-20}
out=${2:-build-fuzz}
cxx=${ROGUE_FUZZ_CXX:-clang++-14}
mkdir -p "$out"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -Iinclude -Itests/fuzz -isystem /usr/include/eigen3 -DNDEBUG)
summary=()
for name in scenario roadmap weights; do
  bin="$out/fuzz_$name"
  if [ ! -x "$bin" ] || [ -n "$(find include tests/fuzz -newer "$bin" -name '*.hpp' -o -newer "$bin" -name '*.cpp' | head -1)" ]; then
    echo "run_fuzz: building $bin" >&2
    nice "$cxx" "${flags[@]}" "tests/fuzz/fuzz_$name.cpp" -o "$bin" -lyaml-cpp
  fi
  work="$out/$name"
  rm -rf "$work"; mkdir -p "$work/corpus" "$work/crashes"
  cp tests/fuzz/corpus/"$name"/* "$work/corpus/"
  before=$(ls "$work/corpus" | wc -l)
  # -rss_limit_mb: an allocation a small file cannot justify is a failure, not a slow machine.
  if ! UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
       nice "$bin" -max_total_time="$seconds" -rss_limit_mb=1024 -malloc_limit_mb=512 -timeout=10 \
       -max_len=65536 -artifact_prefix="$work/crashes/" -print_final_stats=1 \
       "$work/corpus" > "$work/log.txt" 2>&1; then
    tail -40 "$work/log.txt"
    echo "run_fuzz: fuzz_$name FAILED; the input is in $work/crashes/" >&2
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log.txt" | grep -o '[0-9]*$')
  after=$(ls "$work/corpus" | wc -l)
  summary+=("fuzz_$name: $runs executions in $seconds s, corpus $before -> $after inputs, no crash")
done
printf 'run_fuzz: %s\n' "${summary[@]}"
