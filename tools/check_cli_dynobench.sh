#!/usr/bin/env bash
# The program on Dynobench's unicycle2 problems as they are: each file plans with its own robot,
# `rogue check` accepts Dynobench's reference solutions and refuses broken ones (exit 1, naming
# the rule), and a plan written with --plan-out X.yaml under Dynobench's goal passes the check.
# Iteration-capped runs: the outcome does not depend on the machine's speed.
# Usage: check_cli_dynobench.sh ROGUE_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
rogue=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
envs=$src/examples/scenarios/dynobench
refs=$src/tests/data/dynobench
fail() { echo "check_cli_dynobench: $*" >&2; exit 1; }

for p in bugtrap_0 kink_0 parallelpark_0; do
  out=$("$rogue" check --scenario "$envs/$p.yaml" --plan "$refs/${p}_idbastar_v0_solution_v0.yaml") ||
    fail "rogue check refuses Dynobench's reference solution of $p: $out"
  [[ $out == *": feasible" ]] || fail "unexpected check output for $p: $out"
done

# A solution for another problem: refused, with exit code 1 and the broken rules named.
set +e
out=$("$rogue" check --scenario "$envs/kink_0.yaml" --plan "$refs/bugtrap_0_idbastar_v0_solution_v0.yaml")
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "a wrong solution gave exit code $rc, expected 1"
for rule in "start:" "goal:" "collision:"; do
  [[ $out == *"$rule"* ]] || fail "the refusal does not name rule $rule: $out"
done

# The file's robot without --system, Dynobench's goal, the trajectory written and checked.
"$rogue" plan --scenario "$envs/parallelpark_0.yaml" --expansion rogue --goal-state-tolerance 0.03 \
  --iterations 20000 --time 1000 --plan-out "$work/park.yaml" >"$work/plan.txt" 2>"$work/plan.err" ||
  fail "plan failed: $(cat "$work/plan.err")"
grep -q "unicycle2 dirt-rogue" "$work/plan.txt" || fail "parallelpark_0 did not plan with unicycle2: $(cat "$work/plan.txt")"
grep -q "^solved" "$work/plan.txt" || fail "parallelpark_0 not solved in 20000 iterations: $(cat "$work/plan.txt")"
grep -q "wrote $work/park.yaml" "$work/plan.err" || fail "no 'wrote' line: $(cat "$work/plan.err")"
"$rogue" check --scenario "$envs/parallelpark_0.yaml" --plan "$work/park.yaml" >/dev/null ||
  fail "our own plan fails Dynobench's rules: $("$rogue" check --scenario "$envs/parallelpark_0.yaml" --plan "$work/park.yaml")"

# A Dynobench trajectory for a robot Dynobench does not have: refused before planning.
if "$rogue" plan --scenario narrow --plan-out "$work/n.yaml" --iterations 10 2>"$work/n.err"; then
  fail "--plan-out .yaml for treaded was accepted"
fi
grep -q "has no Dynobench model" "$work/n.err" || fail "unclear refusal: $(cat "$work/n.err")"
echo "check_cli_dynobench: ok"
