#!/usr/bin/env bash
# The demo's pictures read on their own (the ctest demo_pictures): each SVG is under 300 kB, has
# its title above the world, axes in metres, a scale bar and a legend naming what is drawn; and,
# where rsvg-convert is installed (librsvg2-bin; tools/setup.sh installs it), each renders to a
# PNG (the screenshot in docs/rogue_narrow.md is made the same way).
#
#   tools/check_demo_pictures.sh build/bin/rogue OUT_DIR
set -euo pipefail
bin=$1; out=$2
fail() { echo "demo_pictures: FAILED: $*" >&2; exit 1; }
rm -rf "$out"; mkdir -p "$out"
"$bin" demo --seeds 1 --time 0.5 --out "$out" > "$out/demo.txt" 2> "$out/demo.log" ||
  fail "rogue demo exited $? (see $out/demo.log)"
n=0
for svg in "$out"/narrow_*.svg; do
  [ -e "$svg" ] || fail "the demo wrote no pictures in $out"
  n=$((n + 1))
  size=$(stat -c %s "$svg")
  [ "$size" -lt 300000 ] || fail "$svg is $size bytes (limit 300 kB)"
  for label in '>obstacle<' '>start<' '>goal region<' '>plan<' '>tree: ' '>x [m]<' '>y [m]<' \
               ' m</text>' 'clip-path="url(#world)"'; do
    grep -q -F "$label" "$svg" || fail "$svg lacks $label"
  done
  case $svg in
    *_rogue.svg) for label in '>roadmap edge (' '>successor path (wavefront)<' \
                              '>milestone near the goal (wavefront)<'; do
                   grep -q -F "$label" "$svg" || fail "$svg lacks $label"
                 done ;;
  esac
  # The title is drawn before (above) the world's group.
  title_at=$(grep -n -m1 'y="22"' "$svg" | cut -d: -f1)
  world_at=$(grep -n -m1 'clip-path="url(#world)"' "$svg" | cut -d: -f1)
  [ -n "$title_at" ] && [ "$title_at" -lt "$world_at" ] || fail "$svg: no title above the world"
  if command -v rsvg-convert > /dev/null; then
    png=${svg%.svg}.png
    rsvg-convert -w 900 "$svg" -o "$png" || fail "rsvg-convert could not render $svg"
    head -c 8 "$png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || fail "$png is no PNG"
  fi
  echo "demo_pictures: $svg: $size bytes"
done
[ "$n" -eq 6 ] || fail "expected 6 pictures (DIRT and RRT x RoGuE, RLG, Random), found $n"
echo "demo_pictures: ok"
