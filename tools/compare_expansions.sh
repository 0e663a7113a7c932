#!/usr/bin/env bash
# Runs every query of a scenario x seeds for each planner-expansion pair with `rogue plan --json`,
# two runs at a time, one JSON line per run into OUT (appended: an interrupted comparison keeps
# what finished), then prints the summary table.
#
#   tools/compare_expansions.sh [scenario] [system] [seeds] [budget_s] [out.jsonl] [pairs...]
#   tools/compare_expansions.sh narrow treaded 10 10 out/narrow_treaded.jsonl dirt:rogue dirt:random
#   ROGUE_CONTROLLER=learned tools/compare_expansions.sh ...   # the controller of rlg and rogue
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-narrow}; system=${2:-treaded}; seeds=${3:-10}; budget=${4:-10}
out=${5:-out/${scenario}_${system}.jsonl}
shift $(( $# < 5 ? $# : 5 ))
pairs=("$@")
[ ${#pairs[@]} -gt 0 ] || pairs=(dirt:rogue dirt:rlg dirt:random rrt:rogue rrt:rlg rrt:random)
bin=${ROGUE_BIN:-build/bin/rogue}
mkdir -p "$(dirname "$out")"
controller=${ROGUE_CONTROLLER:-pose}
# One roadmap file per (scenario, system, controller); "learned:FILE" becomes learned_FILE.
roadmap=out/${scenario}_${system}$( [ "$controller" = pose ] || echo "_${controller//[^A-Za-z0-9]/_}" ).roadmap
mkdir -p out
[ -f "$roadmap" ] || $bin roadmap build --scenario "$scenario" --system "$system" \
  --controller "$controller" --out "$roadmap"
# Query count: the first query index the program refuses.
nq=0
while $bin plan --scenario "$scenario" --system "$system" --query $nq --iterations 1 --json \
      >/dev/null 2>&1; do nq=$((nq + 1)); done
# One short run through the same command line, so a broken binary stops here, not 480 times.
$bin plan --scenario "$scenario" --system "$system" --roadmap "$roadmap" --controller "$controller" --iterations 1 --json \
  >/dev/null || { echo "compare: '$bin plan ... --roadmap $roadmap' fails; nothing run" >&2; exit 1; }
jobs=()
for pair in "${pairs[@]}"; do
  for ((q = 0; q < nq; q++)); do
    for ((s = 1; s <= seeds; s++)); do
      jobs+=("--planner ${pair%%:*} --expansion ${pair##*:} --query $q --seed $s")
    done
  done
done
echo "compare: ${#jobs[@]} runs of ${budget} s, 2 at a time, into $out" >&2
run_one() {  # one run; its line is appended under a lock so parallel runs never interleave
  local tmp; tmp=$(mktemp)
  if $bin plan --scenario "$scenario" --system "$system" --roadmap "$roadmap" \
       --controller "$controller" --time "$budget" \
       --json $1 > "$tmp" 2>/dev/null; then
    flock "$out.lock" cat "$tmp" >> "$out"; echo -n . >&2
  else
    echo "compare: run failed: $1" >&2
  fi
  rm -f "$tmp"
}
export -f run_one; export bin scenario system roadmap controller budget out
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} bash -c 'run_one "{}"'
echo >&2
tools/python.sh tools/summarize_runs.py "$out" "$budget"
