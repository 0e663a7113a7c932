#!/usr/bin/env bash
# CI check of the benchmark-suite pipeline (not of planner quality or speed): `rogue bench --quick`
# runs a handful of 0.5 s runs, a second call resumes with nothing left to do, and
# tools/plot_suite.py draws the figures and the summary from the results.
#
#   tools/check_suite_quick.sh build/bin/rogue OUT_DIR
set -euo pipefail
bin=$1; out=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"; mkdir -p "$out"
"$bin" bench --quick --jobs 2 --out "$out/suite.jsonl" --roadmap-dir "$out/roadmaps" 2> "$out/bench.log" \
  || { tail -20 "$out/bench.log"; echo "check_suite_quick: rogue bench --quick failed" >&2; exit 1; }
# Every file written is announced: the results file and each roadmap built.
grep -qx "wrote $out/suite.jsonl" "$out/bench.log" ||
  { echo "check_suite_quick: no 'wrote $out/suite.jsonl' on stderr" >&2; exit 1; }
[ "$(grep -c "^wrote $out/roadmaps/.*" "$out/bench.log")" -eq "$(ls "$out/roadmaps" | wc -l)" ] ||
  { echo "check_suite_quick: not one 'wrote' line per roadmap built" >&2; exit 1; }
runs=$(wc -l < "$out/suite.jsonl")
[ "$runs" -eq 24 ] || { echo "check_suite_quick: expected 24 result lines, got $runs" >&2; exit 1; }
# A cut-off last line (what kill -9 or a power loss during a write leaves): the first resume
# removes it and redoes that one run; the file is then whole lines again.
last=$(tail -n 1 "$out/suite.jsonl")
truncate -s -$(( ${#last} / 2 + 1 )) "$out/suite.jsonl"
"$bin" bench --quick --jobs 2 --out "$out/suite.jsonl" --roadmap-dir "$out/roadmaps" 2> "$out/cut.log"
grep -q "removed a cut-off last line" "$out/cut.log" && grep -q "23 already in" "$out/cut.log" ||
  { cat "$out/cut.log"; echo "check_suite_quick: the resume did not repair a cut-off last line" >&2; exit 1; }
"$here/python.sh" -c 'import json, sys; [json.loads(l) for l in open(sys.argv[1])]' "$out/suite.jsonl" ||
  { echo "check_suite_quick: a damaged line after the repair" >&2; exit 1; }
"$bin" bench --quick --jobs 2 --out "$out/suite.jsonl" --roadmap-dir "$out/roadmaps" 2> "$out/resume.log"
grep -q "24 already in" "$out/resume.log" || { cat "$out/resume.log"; echo "check_suite_quick: resume did not skip the finished runs" >&2; exit 1; }
[ "$(wc -l < "$out/suite.jsonl")" -eq 24 ] || { echo "check_suite_quick: resume ran finished runs again" >&2; exit 1; }
"$here/python.sh" "$here/plot_suite.py" --out "$out/figures" "$out/suite.jsonl"
for f in narrow_treaded_success.png narrow_treaded_cost.png indoor_car_success.png summary.md; do
  [ -s "$out/figures/$f" ] || { echo "check_suite_quick: $out/figures/$f missing" >&2; exit 1; }
done
"$here/python.sh" "$here/test_plot_suite.py"
echo "check_suite_quick: ok ($runs runs, resume, figures)"
