#!/usr/bin/env python3
"""Records what a `rogue` program computes, without its wall-clock times, so that two builds
(before and after a refactoring) can be compared with `diff -r`: the demo capped by iterations
(its table without the time column, its pictures) and the planar suite's matrix (scenario x
vehicle x planner x expansion x seed, query 0) as `rogue plan --json` records capped by
iterations, with the wall-clock fields removed. Every run is seeded, so the files are exact.

usage: record_results.py ROGUE_BINARY OUT_DIR [--iterations N]
       diff -r OUT_DIR_BEFORE OUT_DIR_AFTER   (no output: the same results)
"""
import argparse
import json
import pathlib
import re
import subprocess
import sys

TIMES = {"seconds", "time_to_first", "wavefront_seconds", "elapsed", "roadmap_seconds"}


def without_times(value):
    if isinstance(value, dict):
        # A plan's step times are printed from the step index (0.3, not 0.30000000000000004):
        # compared at 1e-9 s so that records from before and after that change compare equal.
        return {k: (round(v, 9) if k in ("t", "duration") and isinstance(v, float)
                    else without_times(v)) for k, v in value.items() if k not in TIMES}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("rogue")
    ap.add_argument("out", type=pathlib.Path)
    ap.add_argument("--iterations", type=int, default=2000)
    a = ap.parse_args()
    out = a.out
    (out / "demo").mkdir(parents=True, exist_ok=True)
    cache = out / "roadmaps"
    cache.mkdir(exist_ok=True)
    its = str(a.iterations)
    demo = subprocess.run([a.rogue, "demo", "--iterations", its, "--time", "inf", "--out",
                           str(out / "demo")], capture_output=True, text=True, check=True)
    # The table's "first [s]" column is a wall-clock time: dropped.
    lines = [re.sub(r"\s+(\d+\.\d+|-)\s+(\d+\.\d+|-)\s+(\d+)\s+(\d+)$", r"  \2  \3  \4", l)
             for l in demo.stdout.splitlines()]
    lines = [l.replace(str(out), "OUT") for l in lines]
    (out / "demo" / "table.txt").write_text("\n".join(lines) + "\n")
    for svg in (out / "demo").glob("*.svg"):  # the title names the time to the first plan
        svg.write_text(re.sub(r"first plan after [0-9.e+-]+ s", "first plan after T s",
                              svg.read_text()))
    for roadmap in (out / "demo").glob("*.roadmap"):
        roadmap.unlink()  # compared through the plans it gives; its bytes hold a build time
    runs = []
    for scenario in ("narrow", "indoor", "warehouse"):
        for system in ("treaded", "car"):
            for planner in ("dirt", "rrt"):
                for expansion in ("rogue", "rlg", "random"):
                    for seed in (1, 2):
                        runs.append((scenario, system, planner, expansion, seed))
    with open(out / "suite.jsonl", "w") as f:
        for i, (scenario, system, planner, expansion, seed) in enumerate(runs):
            cmd = [a.rogue, "plan", "--scenario", scenario, "--system", system, "--planner",
                   planner, "--expansion", expansion, "--seed", str(seed), "--iterations", its,
                   "--time", "inf", "--json", "--with-plan", "--roadmap",
                   str(cache / f"{scenario}_{system}.roadmap")]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode not in (0, 1):
                print(" ".join(cmd), r.stderr, file=sys.stderr)
                return 1
            record = without_times(json.loads(r.stdout))
            f.write(json.dumps(record, sort_keys=True) + "\n")
            if (i + 1) % 12 == 0:
                print(f"record_results: {i + 1}/{len(runs)} runs", file=sys.stderr)
    print(f"record_results: {len(runs)} runs and the demo in {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
