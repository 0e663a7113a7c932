#!/usr/bin/env bash
# rogue-demo is `rogue demo` (the ctest demo_program): the same table, except its wall-clock
# column, and the same pictures, except the time in their titles, for a demo capped by
# iterations; and its --help is demo's.
#
#   tools/check_demo_program.sh build/bin/rogue build/bin/rogue-demo OUT_DIR
set -euo pipefail
rogue=$1; demo=$2; out=$3
fail() { echo "demo_program: FAILED: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out/rogue" "$out/demo"
# Each builds its own roadmap (its own cache folder): the construction is compared too.
args=(--seeds 1 --iterations 2000 --time inf)
"$rogue" demo "${args[@]}" --roadmap-dir "$out/rogue/roadmaps" --out "$out/rogue" > "$out/rogue.txt" 2> "$out/rogue.log" ||
  fail "rogue demo exited $? (see $out/rogue.log)"
"$demo" "${args[@]}" --roadmap-dir "$out/demo/roadmaps" --out "$out/demo" > "$out/demo.txt" 2> "$out/demo.log" ||
  fail "rogue-demo exited $? (see $out/demo.log)"
# Drops the "first [s]" column (a wall-clock time) and the output folder's name.
strip() { sed -E 's/ +([0-9]+\.[0-9]+|-) +([0-9]+\.[0-9]+|-) +([0-9]+) +([0-9]+)$/  \2  \3  \4/' "$1" |
          sed "s|$out/rogue|OUT|g; s|$out/demo|OUT|g"; }
diff <(strip "$out/rogue.txt") <(strip "$out/demo.txt") > "$out/table.diff" ||
  fail "the tables differ ($out/table.diff)"
grep -q -E '^dirt-rogue +1 +yes +yes' "$out/demo.txt" ||
  fail "rogue-demo's DIRT-RoGuE did not solve Narrow in 2000 iterations ($out/demo.txt)"
n=0
for svg in "$out"/rogue/*.svg; do
  other="$out/demo/$(basename "$svg")"
  [ -e "$other" ] || fail "rogue-demo did not write $(basename "$svg")"
  diff <(sed -E 's/first plan after [0-9.e+-]+ s//' "$svg") \
       <(sed -E 's/first plan after [0-9.e+-]+ s//' "$other") > /dev/null ||
    fail "$(basename "$svg") differs"
  n=$((n + 1))
done
[ "$n" -eq 6 ] || fail "expected 6 pictures, found $n"
"$demo" --help | grep -q -- '--seeds' || fail "rogue-demo --help does not show demo's options"
echo "demo_program: rogue-demo's table and $n pictures equal rogue demo's"
