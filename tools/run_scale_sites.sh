#!/usr/bin/env bash
# Site-sized warehouses against their size: for each size, generates the warehouse (seed 1, four
# far-apart queries, the robot SYSTEM: treaded or car), builds its roadmap dense and thinned
# (--sparse 1.5) with 2 threads, then
# plans every query with DIRT-RoGuE for each seed, with DIRT's sampling alone (--front 0) and with
# half the selections at the front (--front 0.5), stopping at the first plan. Writes, under OUT:
#   warehouse_S.yaml, dense_S.roadmap, sparse_S.roadmap, build_S_{dense,sparse}.txt (the build's
#   summary line, then /usr/bin/time's "wall s, peak KB"), and runs.jsonl (one run record a line,
#   with "size", "roadmap" and "load_seconds" added). Roadmaps already there are reused.
# Long: about 10 minutes for 50 100 200 on a 2-core machine (the 200 m builds are most of it).
# Progress goes to stderr. Plot with tools/plot_scale_sites.py OUT/runs.jsonl OUT_FIGURE.
#
#   tools/run_scale_sites.sh build/bin/rogue out/scale_sites "50 100 200" 3 treaded
set -euo pipefail
rogue=$1 out=$2 sizes=${3:-"50 100 200"} seeds=${4:-3} system=${5:-treaded}
mkdir -p "$out"
runs=$out/runs.jsonl
: > "$runs.tmp"
for size in $sizes; do
  sc=$out/warehouse_$size.yaml
  "$rogue" world generate --kind warehouse --size "$size" --seed 1 --queries 4 \
    --robot "$system" --out "$sc" >&2
  for kind in dense sparse; do
    rm_file=$out/${kind}_$size.roadmap
    sparse_flag=()
    [ "$kind" = sparse ] && sparse_flag=(--sparse 1.5)
    if [ ! -f "$rm_file" ]; then
      echo "scale: building the ${kind} roadmap of the ${size} m warehouse" >&2
      /usr/bin/time -f "%e s wall, %M KB peak" -o "$out/time.txt" \
        "$rogue" roadmap build --scenario "$sc" --threads 2 "${sparse_flag[@]}" \
        --out "$rm_file" 2> "$out/build_log.txt" > "$out/summary.txt"
      cat "$out/summary.txt" "$out/time.txt" > "$out/build_${size}_${kind}.txt"
    fi
    for front in 0 0.5; do
      for q in 0 1 2 3; do
        for seed in $(seq 1 "$seeds"); do
          log=$("$rogue" plan --scenario "$sc" --planner dirt --expansion rogue \
            --roadmap "$rm_file" "${sparse_flag[@]}" --query "$q" --seed "$seed" --time 20 \
            --first --front "$front" --json 2> "$out/plan_log.txt")
          load=$(sed -n 's/.* in \([0-9.]*\) s$/\1/p' "$out/plan_log.txt" | head -1)
          echo "$log" | python3 -c "
import json, sys
r = json.load(sys.stdin)
r.update(size=$size, roadmap='$kind', load_seconds=float('${load:-nan}'))
print(json.dumps(r))" >> "$runs.tmp"
          echo "scale: ${size} m ${kind} front ${front} query ${q} seed ${seed} done" >&2
        done
      done
    done
  done
done
mv "$runs.tmp" "$runs"
echo "wrote $runs" >&2
