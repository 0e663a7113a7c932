#!/usr/bin/env bash
# `rogue roadmap update` against a fresh build: Narrow's roadmap updated after a box is added
# (and back after it is removed) holds the same fingerprint, milestones and edges as
# `rogue roadmap build` in the changed world (tools/compare_roadmaps.py), having redone only part
# of it; a change of the world's bounds is refused by name. And the file formats (issue 37):
# roadmap build writes format 5 (`roadmap info` names it) or, with --format 3, format 3, the same
# roadmap either way; plan maps the one and reads the other, to the same plan; an update reads a
# format-3 file; a cut or altered file is refused by plan; a cache file of format 3 is rewritten
# in format 5.
# Usage: check_roadmap_update.sh ROGUE_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
rogue=$1 src=$2 work=$3
python() { bash "$src/tools/python.sh" "$@"; }
rm -rf "$work" && mkdir -p "$work"
fail() { echo "check_roadmap_update: $*" >&2; exit 1; }
narrow=$src/examples/scenarios/narrow.yaml
python "$src/tools/add_box.py" "$narrow" 8.5 8.5 1.5 1 "$work/rack.yaml"
opts=(--system treaded --controller pose --threads 2 --tmax 5)
"$rogue" roadmap build --scenario "$narrow" "${opts[@]}" --out "$work/before.roadmap" 2>/dev/null
"$rogue" roadmap build --scenario "$work/rack.yaml" "${opts[@]}" --out "$work/fresh.roadmap" 2>/dev/null
out=$("$rogue" roadmap update --scenario "$work/rack.yaml" --before "$narrow" \
  --roadmap "$work/before.roadmap" "${opts[@]}" --out "$work/updated.roadmap" 2>&1)
echo "$out"
[[ $out == *"1 boxes changed"* ]] || fail "the update did not find the one added box: $out"
python "$src/tools/compare_roadmaps.py" "$work/updated.roadmap" "$work/fresh.roadmap" ||
  fail "the updated roadmap is not the fresh build's"
# And back: removing the box again gives the first roadmap.
"$rogue" roadmap update --scenario "$narrow" --before "$work/rack.yaml" \
  --roadmap "$work/updated.roadmap" "${opts[@]}" --out "$work/back.roadmap" 2>/dev/null
python "$src/tools/compare_roadmaps.py" "$work/back.roadmap" "$work/before.roadmap" ||
  fail "removing the box again does not give the first roadmap"
# Other bounds: refused, naming both files.
sed 's/max: \[10, 10\]/max: [11, 10]/' "$narrow" >"$work/wider.yaml"
set +e
out=$("$rogue" roadmap update --scenario "$work/wider.yaml" --before "$narrow" \
  --roadmap "$work/before.roadmap" "${opts[@]}" --out "$work/no.roadmap" 2>&1)
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "a change of bounds was accepted"
[[ $out == *"bounds differ"* ]] || fail "unexpected refusal: $out"
[ ! -e "$work/no.roadmap" ] || fail "a refused update wrote a file"
# Formats: 5 by default, 3 on request, the same roadmap; `roadmap info` names each.
"$rogue" roadmap info "$work/before.roadmap" > "$work/info.txt"
grep -q "format version 5 (mapped: used where it lies)" "$work/info.txt" ||
  fail "roadmap build did not write format 5: $(cat "$work/info.txt")"
grep -q "eps=0.5" "$work/info.txt" || fail "roadmap info shows no fingerprint: $(cat "$work/info.txt")"
"$rogue" roadmap build --scenario "$narrow" "${opts[@]}" --format 3 --out "$work/before3.roadmap" 2>/dev/null
"$rogue" roadmap info "$work/before3.roadmap" | grep -q "format version 3 (read" ||
  fail "roadmap build --format 3 did not write format 3"
python "$src/tools/compare_roadmaps.py" "$work/before3.roadmap" "$work/before.roadmap" >/dev/null ||
  fail "--format 3 and format 5 hold different roadmaps"
python "$src/tools/compare_roadmaps.py" --v3 "$work/before.roadmap" "$work/rewritten3.roadmap"
cmp -s "$work/rewritten3.roadmap" "$work/before3.roadmap" ||
  fail "compare_roadmaps.py --v3 of the format-5 file is not the format-3 build"
# plan on either: mapped, or read and made mappable; the same plan, seeded and capped.
plan=(plan --scenario "$narrow" "${opts[@]}" --expansion rogue --query 2 --seed 3 --iterations 400 --time inf --json)
"$rogue" "${plan[@]}" --roadmap "$work/before.roadmap" > "$work/plan5.json" 2> "$work/plan5.err"
"$rogue" "${plan[@]}" --roadmap "$work/before3.roadmap" > "$work/plan3.json" 2> "$work/plan3.err"
grep -q "(format 5, mapped;" "$work/plan5.err" || fail "plan did not map the format-5 file: $(cat "$work/plan5.err")"
grep -q "(format 3, read and made mappable in memory;" "$work/plan3.err" ||
  fail "plan did not read the format-3 file: $(cat "$work/plan3.err")"
python -c "
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
keys = ('solved', 'cost', 'iterations', 'dynamics_steps', 'nodes')
assert all(a[k] == b[k] for k in keys), [(k, a[k], b[k]) for k in keys]" "$work/plan5.json" "$work/plan3.json" ||
  fail "plan on the format-5 and the format-3 file differ"
cmp -s "$work/before3.roadmap" "$work/rewritten3.roadmap" || fail "plan rewrote a roadmap file it was given"
# An update from a format-3 file writes format 5, the same as from format 5.
"$rogue" roadmap update --scenario "$work/rack.yaml" --before "$narrow" \
  --roadmap "$work/before3.roadmap" "${opts[@]}" --out "$work/updated_from3.roadmap" 2>/dev/null
cmp -s "$work/updated_from3.roadmap" "$work/updated.roadmap" || fail "an update from format 3 differs"
# Damaged files: refused by plan, naming the damage.
size=$(stat -c %s "$work/before.roadmap")
head -c $((size - 1)) "$work/before.roadmap" > "$work/cut.roadmap"
set +e
out=$("$rogue" "${plan[@]}" --roadmap "$work/cut.roadmap" 2>&1); rc=$?
set -e
[ "$rc" -ne 0 ] && [[ $out == *"truncated: file ends after"* ]] || fail "a cut file was not refused: $out"
cp "$work/before.roadmap" "$work/altered.roadmap"
printf '\x7f' | dd of="$work/altered.roadmap" bs=1 seek=$((size - 100)) conv=notrunc 2>/dev/null
set +e
out=$("$rogue" "${plan[@]}" --roadmap "$work/altered.roadmap" 2>&1); rc=$?
set -e
[ "$rc" -ne 0 ] && [[ $out == *"arrays checksum mismatch"* ]] || fail "an altered file was not refused: $out"
# The cache: a format-3 file there is read, then rewritten in format 5 (the next run maps it).
"$rogue" demo --scenario "$narrow" --seeds 1 --iterations 20 --time inf --controller pose \
  --tmax 5 --roadmap-dir "$work/cache" --out "$work/demo" > /dev/null 2>&1 || fail "demo failed"
cached=$(find "$work/cache" -name '*.roadmap' | head -n 1)
[ -n "$cached" ] || fail "demo left no roadmap in its cache"
"$rogue" roadmap info "$cached" | grep -q "format version 5" || fail "the cache file is not format 5"
python "$src/tools/compare_roadmaps.py" --v3 "$cached" "$work/cached3.roadmap"
mv "$work/cached3.roadmap" "$cached"
"$rogue" demo --scenario "$narrow" --seeds 1 --iterations 20 --time inf --controller pose \
  --tmax 5 --roadmap-dir "$work/cache" --out "$work/demo" > /dev/null 2> "$work/demo.err" || fail "demo failed on a format-3 cache"
"$rogue" roadmap info "$cached" | grep -q "format version 5" ||
  fail "the format-3 cache file was not rewritten in format 5: $(cat "$work/demo.err")"
echo "check_roadmap_update: passed"
