#!/usr/bin/env bash
# The records `rogue plan --json` prints follow docs/run_record.schema.json: a RoGuE run (with
# its query connection) and a Random run, one solved and one not.
#
#   tools/check_run_record_schema.sh build/bin/rogue OUT_DIR
set -euo pipefail
bin=$1; out=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$out"; mkdir -p "$out"
"$bin" plan --scenario narrow --expansion rogue --iterations 3000 --json > "$out/runs.jsonl" 2> "$out/log"
"$bin" plan --scenario narrow --expansion random --iterations 50 --json >> "$out/runs.jsonl" 2>> "$out/log"
"$here/python.sh" "$here/run_record.py" "$out/runs.jsonl"
# And the schema is not vacuous: a record without its seed is refused, by name.
sed '1s/"seed":[0-9]*,//' "$out/runs.jsonl" > "$out/broken.jsonl"
if msg=$("$here/python.sh" "$here/run_record.py" "$out/broken.jsonl" 2>&1); then
  echo "check_run_record_schema: a record without 'seed' was accepted" >&2; exit 1
fi
grep -q "field 'seed' missing" <<< "$msg" || { echo "unexpected: $msg" >&2; exit 1; }
echo "check_run_record_schema: ok"
