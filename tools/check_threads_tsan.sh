#!/usr/bin/env bash
# CI check under ThreadSanitizer (a build with -fsanitize=thread, see tools/run_tests.sh): the
# program's threaded work, small enough to take under a minute when instrumented. Any data
# race or other report stops the program with exit code 66, which fails the check.
#
#   tools/check_threads_tsan.sh build-tsan/bin/rogue OUT_DIR
set -euo pipefail
bin=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
run() {
  local name=$1; shift
  if ! "$bin" "$@" > "$out/$name.log" 2>&1 || grep -q ThreadSanitizer "$out/$name.log"; then
    tail -60 "$out/$name.log" >&2
    echo "check_threads_tsan: 'rogue $*' failed (exit code 66: a ThreadSanitizer report)" >&2
    exit 1
  fi
}
# The roadmap builder: Narrow's milestone pairs shared out to 2 threads, progress lines from the
# workers (~15 s instrumented).
run roadmap roadmap build --scenario narrow --system treaded --threads 2 --out "$out/narrow.roadmap"
# The suite runner: 8 runs on 2 jobs appending to one results file, all sharing one roadmap
# (built by the bench itself on 2 threads), RoGuE and DIRT's random expansion side by side.
run bench bench --scenarios narrow --systems treaded --planners dirt,rrt --expansions rogue,random \
  --queries 0 --seeds 2 --time 0.3 --jobs 2 --threads 2 --spacing 2 --out "$out/suite.jsonl" \
  --roadmap-dir "$out/roadmaps"
[ "$(wc -l < "$out/suite.jsonl")" -eq 8 ] ||
  { echo "check_threads_tsan: expected 8 result lines in $out/suite.jsonl" >&2; exit 1; }
echo "check_threads_tsan: ok (roadmap build with 2 threads, bench with 2 jobs: no report)"
