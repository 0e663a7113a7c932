#!/usr/bin/env bash
# Dynobench's three unicycle2 problems as they are (examples/scenarios/dynobench/), planned with
# Dynobench's goal (full state at rest, tolerance 0.03) and velocity constraints, one thread per
# run, every plan written in Dynobench's layout and checked by `rogue check`; then the table of
# docs/dynobench.md (tools/dynobench_table.py).
#
# Usage: tools/run_dynobench.sh ROGUE_BINARY OUT_DIR [SEEDS (10)] [BUDGET_S (120)] [EXPANSION (rogue)]
#                              [IMPROVE (the program's default; shortcut or none)] [GOAL_LEG_S (0)]
# e.g.   tools/run_dynobench.sh build/bin/rogue out/dynobench 10 120
# With IMPROVE given, runs are named ..._<expansion>_<improve>_seed<s> and the table is that arm's;
# with GOAL_LEG_S > 0 (rogue plan --goal-leg), ..._leg<GOAL_LEG_S>_seed<s>.
# Runs are resumable: a run whose record exists is not redone.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rogue=$1 out=$2 seeds=${3:-10} budget=${4:-120} expansion=${5:-rogue} improve=${6:-} goal_leg=${7:-0}
arm=$expansion improve_flag=()
if [ -n "$improve" ]; then arm=${expansion}_$improve improve_flag=(--improve "$improve"); fi
if [ "$goal_leg" != 0 ]; then arm=${arm}_leg$goal_leg improve_flag+=(--goal-leg "$goal_leg"); fi
envs=$here/../examples/scenarios/dynobench
mkdir -p "$out"
problems=(bugtrap_0 kink_0 parallelpark_0)
total=$((${#problems[@]} * seeds)) done=0 start=$(date +%s)
for p in "${problems[@]}"; do
  for s in $(seq 1 "$seeds"); do
    base=$out/${p}_${arm}_seed$s
    if [ ! -s "$base.json" ]; then
      "$rogue" plan --scenario "$envs/$p.yaml" --expansion "$expansion" --goal-state-tolerance 0.03 \
        --time "$budget" --seed "$s" --threads 1 "${improve_flag[@]}" --json --plan-out "$base.yaml" \
        >"$base.json.tmp" 2>"$base.err"
      mv "$base.json.tmp" "$base.json"
    fi
    if [ -s "$base.yaml" ]; then
      "$rogue" check --scenario "$envs/$p.yaml" --plan "$base.yaml" >"$base.check" || true
    fi
    done=$((done + 1))
    elapsed=$(($(date +%s) - start))
    echo "run_dynobench: $done/$total ($p seed $s), ${elapsed} s elapsed, ETA $((elapsed * (total - done) / done)) s" >&2
  done
done
bash "$here/python.sh" "$here/dynobench_table.py" "$out" "$arm" "$budget"
