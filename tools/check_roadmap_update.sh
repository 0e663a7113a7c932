#!/usr/bin/env bash
# `rogue roadmap update` against a fresh build: Narrow's roadmap updated after a box is added
# (and back after it is removed) holds the same fingerprint, milestones and edges as
# `rogue roadmap build` in the changed world (tools/compare_roadmaps.py), having redone only part
# of it; a change of the world's bounds is refused by name.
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
echo "check_roadmap_update: passed"
