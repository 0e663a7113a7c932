#!/usr/bin/env bash
# The whole Dynobench benchmark as its files are (examples/scenarios/dynobench/<robot>/<problem>.yaml,
# unicycle2_v0's three at the top): every problem planned by `rogue plan` with its own robot and
# the program's defaults (Dynobench's goal: the full goal state within 0.03; RoGuE with the robot's
# controller and a roadmap it builds, cached per problem), one thread per run, every plan written
# in Dynobench's layout and checked by `rogue check`; then the table of docs/dynobench.md
# (tools/dynobench_table.py).
#
# Usage: [JOBS=N] tools/run_dynobench.sh ROGUE_BINARY OUT_DIR [SEEDS (10)] [BUDGET_S (120)]
#                                        [FILTER (.)] [-- EXTRA rogue plan FLAGS...]
# e.g.   JOBS=2 tools/run_dynobench.sh build/bin/rogue out/dynobench 10 120
#        tools/run_dynobench.sh build/bin/rogue out/quad 3 20 quad2d_v0 -- --improve none
# FILTER is an extended regular expression on the problem's path (e.g. 'quad2d_v0|car1');
# runs are named OUT/<robot>__<problem>_<arm>_seed<s> (arm: "rogue", or "rogue" and the extra
# flags' words joined by '_'). JOBS (default 1) runs that many at once, each on one thread: on a
# machine of C cores, JOBS=C keeps each run on a core of its own (the published figures are of
# one core per run). Runs go seed by seed (every problem's seed 1 first), so that a problem's
# roadmap is built by its first run and loaded by the others. Resumable: a run whose record
# exists is not redone; a run killed midway leaves only a .tmp, which the next run replaces.
# Progress with an ETA on stderr.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
rogue=$1 out=$2 seeds=${3:-10} budget=${4:-120} filter=${5:-.}
shift $(($# < 5 ? $# : 5))
[ "${1:-}" = "--" ] && shift
jobs=${JOBS:-1}
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "run_dynobench: JOBS must be a positive integer, got '$jobs'" >&2; exit 1; }
arm=rogue
for w in "$@"; do arm+="_${w#--}"; done
arm=${arm//[^A-Za-z0-9_.]/_}
envs=$here/../examples/scenarios/dynobench
mkdir -p "$out/roadmaps"
problems=()
while IFS= read -r f; do problems+=("$f"); done < <(
  cd "$envs" && find . -name '*.yaml' ! -path './models/*' | sed 's|^\./||' | sort |
    grep -E -- "$filter" || true)
[ ${#problems[@]} -gt 0 ] || { echo "run_dynobench: no problem matches '$filter'" >&2; exit 1; }

# One run: plan (unless its record exists), then check its plan (unless checked).
run_one() {
  local p=$1 s=$2 dir name base
  eval "local -a extra=($extra_words)"
  dir=$(dirname "$p") name=$(basename "$p" .yaml)
  [ "$dir" = . ] && dir=unicycle2_v0
  base=$out/${dir}__${name}_${arm}_seed$s
  if [ ! -s "$base.json" ]; then
    # The roadmap is built once per problem and reused by its other seeds (the file's
    # fingerprint is checked on loading: a change of robot, world or options rebuilds it).
    "$rogue" plan --scenario "$envs/$p" --time "$budget" --seed "$s" --threads 1 \
      --roadmap "$out/roadmaps/${dir}__${name}.roadmap" "${extra[@]}" --json \
      --plan-out "$base.yaml" >"$base.json.tmp" 2>"$base.err" || true
    if [ -s "$base.json.tmp" ]; then mv "$base.json.tmp" "$base.json"; fi
    echo ran >>"$out/.progress"
  fi
  if [ -s "$base.yaml" ] && [ ! -s "$base.check" ]; then
    "$rogue" check --scenario "$envs/$p" --plan "$base.yaml" >"$base.check.tmp" 2>&1 || true
    mv "$base.check.tmp" "$base.check"
  fi
  local done ran elapsed eta
  {
    flock 9  # one line of progress at a time, counted in order
    echo "$dir/$name seed $s" >>"$out/.progress"
    done=$(grep -vc '^ran$' "$out/.progress" || true) ran=$(grep -c '^ran$' "$out/.progress" || true)
    elapsed=$(($(date +%s) - start))
    # The time per run is that of the runs planned now (those resumed cost nothing).
    eta=$((ran > 0 ? elapsed * (total - done) / ran : 0))
    echo "run_dynobench: $done/$total ($dir/$name seed $s), ${elapsed} s elapsed, ETA ${eta} s" >&2
  } 9>>"$out/.progress.lock"
}
extra_words=  # the extra flags, quoted for the runs' shells
[ $# -gt 0 ] && extra_words=$(printf '%q ' "$@")
total=$((${#problems[@]} * seeds)) start=$(date +%s)
export out arm envs rogue budget total start extra_words
export -f run_one
: >"$out/.progress"
for s in $(seq 1 "$seeds"); do
  for p in "${problems[@]}"; do printf '%s\0%s\0' "$p" "$s"; done
done | xargs -0 -n 2 -P "$jobs" bash -c 'run_one "$1" "$2"' _
rm -f "$out/.progress" "$out/.progress.lock"
bash "$here/python.sh" "$here/dynobench_table.py" "$out" "$arm" "$budget"
