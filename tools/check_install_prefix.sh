#!/usr/bin/env bash
# The installed program works on its own: `cmake --install` into a temporary prefix, the prefix
# moved elsewhere, the source tree made unreachable, then the installed `rogue` runs commands that
# need the scenarios, the shipped policies and the plotting tools. (The ctest install_prefix.)
#
#   tools/check_install_prefix.sh BUILD_DIR SOURCE_DIR WORK_DIR [mujoco]
#
# With `mujoco` (the build has the MuJoCo adapter) it also plans in a MuJoCo scene, whose MJCF
# includes the robot from share/rogue/systems/mujoco/.
#
# The program falls back to the source tree's directories compiled into it (for running from the
# build tree), so "unreachable" is done on the copy: every occurrence of SOURCE_DIR in the
# installed binary is overwritten with a path of the same length that does not exist. What still
# works after that finds its data through the installed layout (or ROGUE_DATA_DIR) only.
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd) work=$3 mujoco=${4:-}
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
t0=$SECONDS
step() { echo "install_prefix: $* ($((SECONDS - t0)) s)"; }
fail() { echo "install_prefix: FAILED: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
step "installed into $work/prefix"
# The moved prefix: a copy in a new place, the original deleted.
cp -a "$work/prefix" "$work/moved"
rm -rf "$work/prefix"
prefix=$work/moved
rogue=$prefix/bin/rogue
for f in bin/rogue share/rogue/scenarios/narrow.yaml share/rogue/controllers/treaded.weights \
         share/rogue/controllers/README.md share/rogue/tools/python.sh \
         share/rogue/tools/plot_learning_curve.py share/rogue/tools/run_record.py \
         share/rogue/docs/run_record.schema.json share/rogue/docs/plan.schema.json \
         share/rogue/systems/mujoco/mushr.xml \
         share/pkgconfig/rogue.pc share/doc/rogue/LICENSE share/doc/rogue/NOTICE \
         include/rogue/version.hpp lib/cmake/rogue/rogueConfig.cmake; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done

python3 - "$rogue" "$src" <<'EOF'
import sys
path, src = sys.argv[1], sys.argv[2].encode()
data = open(path, "rb").read()
n = data.count(src)
if n == 0:
    sys.exit(f"install_prefix: {src.decode()} is not in {path}: nothing compiled in to hide?")
gone = (b"/.rogue-source-tree-is-gone" + b"_" * len(src))[: len(src)]
open(path, "wb").write(data.replace(src, gone))
print(f"install_prefix: hid {n} mentions of {src.decode()} in the installed binary")
EOF
grep -q -F "$src" "$rogue" && fail "$src still in $rogue"

# A clean environment: none of the data variables, and not the source tree as working directory.
run_dir=$work/run
mkdir -p "$run_dir"
cd "$run_dir"
unset ROGUE_DATA_DIR ROGUE_SCENARIO_DIR ROGUE_CONTROLLER_DIR ROGUE_PYTHON

"$rogue" --version | grep -qx "rogue [0-9]*\.[0-9]*\.[0-9]*" || fail "rogue --version"

# 1. The demo: a built-in scenario, a roadmap built and saved, six runs, their pictures.
"$rogue" demo --time 0.3 --seeds 1 --out demo >demo.out 2>demo.err || {
  cat demo.err >&2
  fail "rogue demo"
}
grep -q "^wrote demo/narrow_dirt_rogue.svg$" demo.err || fail "demo: no 'wrote' line for its SVG"
grep -q "^wrote out/roadmaps/narrow_treaded_[0-9a-f]*\.roadmap$" demo.err ||
  fail "demo: no 'wrote' line for its roadmap (in the cache bench shares)"
[ "$(grep -c '^wrote .*\.svg$' demo.err)" -eq 6 ] || fail "demo: not six 'wrote ...svg' lines"
[ -s demo/narrow_rrt_random.svg ] || fail "demo: no picture"
step "rogue demo"

# 2. A plan with the shipped learned policy (a roadmap built with it) and a plan file.
"$rogue" plan --scenario narrow --expansion rogue --controller learned --spacing 2 --headings 4 \
  --iterations 300 --plan-out plan.csv --svg plan.svg >plan.out 2>plan.err || {
  cat plan.err >&2
  fail "rogue plan with the learned controller"
}
grep -q "^wrote plan.csv$" plan.err || fail "plan: no 'wrote plan.csv'"
grep -q "^wrote plan.svg$" plan.err || fail "plan: no 'wrote plan.svg'"
grep -q "^# rogue-plan" plan.csv || fail "plan: plan.csv is not a plan"
step "rogue plan --controller learned"

if [ "$mujoco" = mujoco ]; then
  "$rogue" plan --scenario maze --expansion random --iterations 20 >maze.out 2>maze.err || {
    cat maze.err >&2
    fail "rogue plan --scenario maze (MuJoCo)"
  }
  step "rogue plan --scenario maze (the MuJoCo scene and robot from share/rogue)"
fi

# 3. The plotting tools: training writes a learning curve and draws it with the installed
#    plot_learning_curve.py through python.sh, with the interpreter CMake found.
"$rogue" train --system treaded --out policy/tiny.weights --decisions 600 --eval-every 300 \
  --eval-episodes 5 --hidden 8,8 --batch 32 >train.out 2>train.err || {
  cat train.err >&2
  fail "rogue train"
}
for f in policy/tiny.weights policy/tiny.weights.curve.csv policy/tiny.weights.curve.png; do
  [ -s "$f" ] || fail "train: no $f"
  grep -q "^wrote $f$" train.err || fail "train: no 'wrote $f'"
done
step "rogue train (learning curve drawn by the installed tools)"

# 4. ROGUE_DATA_DIR: the data moved away from the program is found through the variable alone.
mv "$prefix/share/rogue" "$work/data"
if "$rogue" plan --scenario narrow --iterations 50 >nodata.out 2>nodata.err; then
  fail "plan found the scenarios with share/rogue moved away and no ROGUE_DATA_DIR"
fi
ROGUE_DATA_DIR=$work/data "$rogue" plan --scenario narrow --expansion rlg --controller learned \
  --iterations 50 >datadir.out 2>datadir.err || {
  cat datadir.err >&2
  fail "plan with ROGUE_DATA_DIR"
}
step "ROGUE_DATA_DIR"
echo "install_prefix: passed in $((SECONDS - t0)) s"
