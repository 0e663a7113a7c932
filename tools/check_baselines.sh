#!/usr/bin/env bash
# `rogue baseline sac-her|h-sac-her|controller` through the program, small: a short training run
# on Narrow writes its weights, its learning curve (success on the queries against engine calls)
# and one run record per query, every record re-validated (a plan that reaches the goal but fails
# re-propagation exits 3); the weights load again with --load and give the same records; an
# interrupted run resumes from its checkpoint; a weights file of the other baseline, or of the same
# scene name with a wall moved, is refused; the empty-world controller alone drives every query.
# Usage: check_baselines.sh ROGUE_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
rogue=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "check_baselines: $*" >&2; exit 1; }
narrow=$src/examples/scenarios/narrow.yaml
queries=$(grep -c '{start:' "$narrow")
small=(--decisions 3000 --eval-every 1000 --hidden 32,32 --batch 64 --tmax 20)
for kind in sac-her h-sac-her; do
  "$rogue" baseline $kind --scenario "$narrow" "${small[@]}" --out "$work/$kind.weights" \
    --records "$work/$kind.jsonl" >"$work/$kind.out" 2>"$work/$kind.err" ||
    fail "$kind: exit $? ($(tail -3 "$work/$kind.err"))"
  cat "$work/$kind.out"
  [ -s "$work/$kind.weights" ] || fail "$kind: no weights file"
  [ ! -e "$work/$kind.weights.ckpt" ] || fail "$kind: the checkpoint of a finished run is left"
  [ "$(wc -l <"$work/$kind.jsonl")" -eq "$queries" ] || fail "$kind: not one record per query"
  header=$(head -1 "$work/$kind.weights.curve.csv")
  [[ $header == *engine_steps* ]] || fail "$kind: the learning curve has no engine_steps column"
  [ "$(wc -l <"$work/$kind.weights.curve.csv")" -eq 4 ] || fail "$kind: not 3 evaluations"
  grep -q "\"planner\":\"$kind\"" "$work/$kind.jsonl" || fail "$kind: records name another planner"
  ! grep -q '"solved":true,"approximate":false,"valid":false' "$work/$kind.jsonl" ||
    fail "$kind: a reached plan failed re-propagation"
  # The trained weights again, without training: the same outcome per query.
  "$rogue" baseline $kind --scenario "$narrow" --load "$work/$kind.weights" --tmax 20 \
    --records "$work/$kind.again.jsonl" >/dev/null 2>&1 || fail "$kind: --load failed"
  strip() { sed 's/"seconds":[^,]*,//; s/"time_to_first":[^,]*,//; s/"anytime":\[[^]]*\]//' "$1"; }
  [ "$(strip "$work/$kind.jsonl")" == "$(strip "$work/$kind.again.jsonl")" ] ||
    fail "$kind: the loaded weights drive differently"
done
# The empty-world controller alone: nothing trained, one re-validated record per query, and an
# --out (there is nothing to write) is refused.
"$rogue" baseline controller --scenario "$narrow" --tmax 20 --records "$work/controller.jsonl" \
  >"$work/controller.out" 2>"$work/controller.err" || fail "controller: exit $?"
cat "$work/controller.out"
[ "$(wc -l <"$work/controller.jsonl")" -eq "$queries" ] ||
  fail "controller: not one record per query"
grep -q '"planner":"controller"' "$work/controller.jsonl" ||
  fail "controller: records name another planner"
grep -q '"controller":"learned"' "$work/controller.jsonl" ||
  fail "controller: not the learned controller"
! grep -q '"solved":true,"approximate":false,"valid":false' "$work/controller.jsonl" ||
  fail "controller: a reached plan failed re-propagation"
! grep -q "trained with" "$work/controller.out" ||
  fail "controller: reports a training it did not do"
set +e
"$rogue" baseline controller --scenario "$narrow" --out "$work/c.weights" >/dev/null 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "controller with --out accepted (exit $rc)"
# The other baseline's weights are refused by name.
set +e
out=$("$rogue" baseline sac-her --scenario "$narrow" --load "$work/h-sac-her.weights" --tmax 20 2>&1)
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "h-sac-her weights accepted as sac-her's (exit $rc)"
[[ $out == *h-sac-her.weights:* ]] || fail "unexpected refusal: $out"
echo "refused: $out"
# The same scene name with one wall moved: its world differs, so the policy is refused.
sed 's/center: \[6, 3.0\], size: \[2, 10\]/center: [6, 3.5], size: [2, 9]/' "$narrow" >"$work/narrow_moved.yaml"
! cmp -s "$narrow" "$work/narrow_moved.yaml" || fail "the wall was not moved"
set +e
out=$("$rogue" baseline sac-her --scenario "$work/narrow_moved.yaml" --load "$work/sac-her.weights" --tmax 20 2>&1)
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "weights trained in narrow accepted in an edited narrow (exit $rc)"
[[ $out == *world* ]] || fail "the refusal does not name the world: $out"
echo "refused: $out"
# Interrupted (SIGINT) during training: it leaves a checkpoint, and the same command resumes from
# it and finishes (that a resumed run equals the straight one is tests/test_learning.cpp's).
long=(--decisions 1000000 --eval-every 1000 --hidden 32,32 --batch 64 --tmax 20)
"$rogue" baseline sac-her --scenario "$narrow" "${long[@]}" --out "$work/cut.weights" \
  2>"$work/cut.err" >/dev/null &
pid=$!
for _ in $(seq 600); do
  grep -q "eval success" "$work/cut.err" 2>/dev/null && break
  sleep 0.1
done
kill -INT $pid
set +e
wait $pid
rc=$?
set -e
[ "$rc" -eq 130 ] || fail "an interrupted run exited $rc, not 130"
[ -e "$work/cut.weights.ckpt" ] || fail "interrupted without a checkpoint"
[ ! -e "$work/cut.weights" ] || fail "an interrupted run wrote weights"
grep -q "resume" "$work/cut.err" || fail "the interruption does not say how to resume"
"$rogue" baseline sac-her --scenario "$narrow" "${long[@]/1000000/4000}" \
  --out "$work/cut.weights" 2>"$work/resume.err" >/dev/null || fail "resume failed"
grep -q "resuming from" "$work/resume.err" || fail "the second run did not resume"
[ -s "$work/cut.weights" ] && [ ! -e "$work/cut.weights.ckpt" ] || fail "resume left no weights"
echo "check_baselines: passed"
