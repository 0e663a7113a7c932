#!/usr/bin/env bash
# The roadmap ablations of the suite, for DIRT-RoGuE on one scenario and vehicle: grid spacing
# (sparser, the default 1 m, denser) and T_max (5, 10, 20, 30 s), planners as the paper runs them
# (no plan improvement, like the suite of docs/RESULTS.md). Each configuration has its own
# roadmap directory and results file, so runs resume; then the figure and the table.
#
#   tools/run_ablations.sh [scenario] [system] [seeds] [budget_s] [controller] [jobs (0: one per core)]
#   tools/run_ablations.sh narrow treaded 3 5 learned
set -euo pipefail
cd "$(dirname "$0")/.."
scenario=${1:-narrow}; system=${2:-treaded}; seeds=${3:-3}; budget=${4:-5}; controller=${5:-learned}
jobs=${6:-0}
bin=${ROGUE_BIN:-build/bin/rogue}
out=out/ablation/${scenario}_${system}
mkdir -p "$out"
specs=()
run() {  # name, roadmap options...
  local name=$1; shift
  "$bin" bench --scenarios "$scenario" --systems "$system" --planners dirt --expansions rogue \
    --controller "$controller" --improve none --seeds "$seeds" --time "$budget" --jobs "$jobs" --roadmap-dir "$out/roadmaps_$name" \
    --out "$out/$name.jsonl" "$@" 2> >(grep -v '^bench: \[' >&2)
  specs+=("$name=$out/$name.jsonl")
}
run spacing_1.5 --spacing 1.5
run spacing_1.0 --spacing 1.0
run spacing_0.75 --spacing 0.75
run tmax_5 --tmax 5
run tmax_20 --tmax 20
run tmax_30 --tmax 30
tools/python.sh tools/plot_ablation.py --out docs/figures/ablation_${scenario}_${system} \
  --roadmaps "$out" "${specs[@]}"
