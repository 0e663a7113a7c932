#!/usr/bin/env python3
"""The RoGuE paper's table for the physically simulated benchmarks, from `rogue bench` output.

    tools/python.sh tools/engine_calls_table.py --log BENCH.err [--log ...] \
        [--training mushr=STEPS] RUNS.jsonl [RUNS2.jsonl ...]

Per (scenario, system) and planner-expansion[-controller] label, one row:
  * offline engine calls: the roadmap's dynamics steps (RoGuE only; read from the
    "bench: roadmap PATH: ... N dynamics steps" lines `rogue bench` writes to stderr, matched by
    the roadmap file name <scenario>_<system>_<controller>.roadmap) plus the training steps given
    with --training SYSTEM=STEPS for a learned controller;
  * online engine calls to the first solution: median over the solved runs of the dynamics steps
    when the first plan was found (the first "anytime" entry), with the range;
  * success: solved and re-propagated runs / all runs, at the end of each run's budget.
A dynamics step of a MuJoCo system is one mj_step. Prints a Markdown table to stdout.
"""
import argparse
import collections
import os
import re
import statistics
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_record  # noqa: E402  (the records, read through their schema)


def label(run):
    exp = {"rogue": "RoGuE", "rlg": "RLG", "random": "Random"}.get(run["expansion"], run["expansion"])
    name = run["planner"].upper() + "-" + exp
    controller = run.get("controller", "none")
    if controller not in ("none", "pose"):
        name += " (learned)" if controller.startswith("learned") else " (" + controller + ")"
    return name


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--log", action="append", default=[], help="stderr of rogue bench")
    ap.add_argument("--training", action="append", default=[], help="SYSTEM=STEPS of a learned controller")
    a = ap.parse_args()

    roadmap_steps = {}
    pattern = re.compile(r"bench: roadmap (\S+): .* (\d+) dynamics steps")
    for path in a.log:
        with open(path) as f:
            for line in f:
                m = pattern.search(line)
                if m:
                    roadmap_steps[os.path.basename(m.group(1))] = int(m.group(2))
    training = {}
    for t in a.training:
        system, steps = t.split("=")
        training[system] = int(float(steps))

    groups = collections.defaultdict(list)
    try:
        records = run_record.load_jsonl(a.runs)
    except run_record.RecordError as e:
        sys.exit(f"engine_calls_table: {e}")
    for run in records:
        groups[(run["scenario"], run["system"], label(run))].append(run)

    print("| scenario | system | planner | runs | success | offline engine calls | "
          "online engine calls to first solution: median (range) |")
    print("|---|---|---|---|---|---|---|")
    for (scenario, system, name), runs in sorted(groups.items()):
        ok = [r for r in runs if r["solved"] and r["valid"]]
        firsts = [r["anytime"][0]["dynamics_steps"] for r in ok if r.get("anytime")]
        offline = "0"
        if "RoGuE" in name:
            controller = runs[0].get("controller", "pose")
            c = "learned" if controller.startswith("learned") else controller
            rm = roadmap_steps.get(f"{scenario}_{system}_{c}.roadmap")
            train = training.get(system, 0) if c == "learned" else 0
            offline = "?" if rm is None else f"{(rm + train) / 1e6:.1f} M"
            if rm is not None and train:
                offline += f" ({rm / 1e6:.1f} M roadmap + {train / 1e6:.1f} M training)"
        elif "learned" in name:
            offline = f"{training.get(system, 0) / 1e6:.1f} M (training)"
        online = "-"
        if firsts:
            online = f"{statistics.median(firsts) / 1e3:.0f} k ({min(firsts) / 1e3:.0f} k - {max(firsts) / 1e3:.0f} k)"
        print(f"| {scenario} | {system} | {name} | {len(runs)} | {100 * len(ok) / len(runs):.0f}% "
              f"({len(ok)}/{len(runs)}) | {offline} | {online} |")


if __name__ == "__main__":
    main()
