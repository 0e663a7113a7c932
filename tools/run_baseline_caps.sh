#!/usr/bin/env bash
# The learned baselines trained to the comparison's cap: 5x the offline engine calls RoGuE spends
# on the scene (docs/RESULTS.md's tables), less, for H-SAC+HER, the calls its low-level
# controller's training took (they count toward its offline cost). One run at a time; every run
# resumes from its checkpoint (interrupt with Ctrl-C or SIGINT), and a run whose weights file
# exists is not redone. Progress on stderr goes to OUT_DIR/<scene>_<kind>.err.
#
# Usage: tools/run_baseline_caps.sh ROGUE_BINARY OUT_DIR [SCENE:KIND ...]   (default: every scene,
#        both kinds), e.g. tools/run_baseline_caps.sh build/bin/rogue out/baselines_cap maze:sac-her
set -euo pipefail
rogue=$1 out=$2
shift 2
# RoGuE's offline engine calls: roadmap build plus its controller's training (docs/RESULTS.md).
declare -A rogue_offline=([narrow]=19400000 [warehouse]=18100000 [maze]=8500000
  [friction]=16600000 [terrain]=11500000 [pillars]=4200000)
# The shipped low-level policy's training, which H-SAC+HER's high level drives.
declare -A low_level=([narrow]=3000000 [warehouse]=3000000 [maze]=8000000 [friction]=8000000
  [terrain]=8000000 [pillars]=2200000)
runs=("$@")
if [ ${#runs[@]} -eq 0 ]; then
  for s in narrow warehouse maze friction terrain pillars; do
    for k in sac-her h-sac-her; do runs+=("$s:$k"); done
  done
fi
mkdir -p "$out"
for r in "${runs[@]}"; do
  s=${r%%:*} k=${r#*:}
  if [ -z "${rogue_offline[$s]:-}" ] || { [ "$k" != sac-her ] && [ "$k" != h-sac-her ]; }; then
    echo "run_baseline_caps: $r: expected SCENE:KIND, SCENE one of ${!rogue_offline[*]}," \
      "KIND sac-her or h-sac-her" >&2
    exit 2
  fi
  cap=$((5 * rogue_offline[$s]))
  if [ "$k" = h-sac-her ]; then cap=$((cap - low_level[$s])); fi
  base=$out/${s}_$k
  if [ -s "$base.weights" ]; then
    echo "run_baseline_caps: $base.weights exists, not redone" >&2
    continue
  fi
  echo "run_baseline_caps: $s $k to $cap training engine calls" >&2
  "$rogue" baseline "$k" --scenario "$s" --decisions 1000000000 --engine-calls "$cap" \
    --eval-every 100000 --out "$base.weights" --records "$base.jsonl" >>"$base.out" 2>>"$base.err"
done
