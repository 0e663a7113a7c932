#!/usr/bin/env python3
"""The table of docs/dynobench.md from the runs of tools/run_dynobench.sh: per problem, our
median time to the first plan and median cost at 20 s and at the budget (from each run's anytime
curve), beside the published iDb-A* and SST* figures; success rate and how many written plans
`rogue check` accepted.

    tools/python.sh tools/dynobench_table.py OUT_DIR [EXPANSION (rogue)] [BUDGET_S (120)] [TIMES]

With TIMES (e.g. 1,5,20) the table has the median cost at each of those times instead, and its
ratio to iDb-A*'s final cost at the last of them.
"""
import glob
import json
import os
import statistics
import sys

# Ortiz-Haro et al., iDb-A*, arXiv 2311.03553: 120 s budget, median over 10 trials, EPYC 7502.
PUBLISHED = {  # problem: (iDb-A* first, iDb-A* final cost, SST* first, SST* final cost)
    "bugtrap_0": ("bugtrap", 1.2, 25.0, 0.9, 49.4),
    "kink_0": ("kink", 0.4, 17.7, 1.7, 38.1),
    "parallelpark_0": ("park", 0.1, 5.8, 0.2, 5.9),
}


def cost_at(record, t):
    """The best cost found by time t (None when none was)."""
    best = None
    for point in record.get("anytime", []):
        if point["seconds"] <= t:
            best = point["cost"]
    return best


def median_or_dash(values, fmt):
    return fmt.format(statistics.median(values)) if values else "-"


def main(out, expansion="rogue", budget=120.0, times=None):
    budget = float(budget)
    if times:
        return times_table(out, expansion, budget, [float(t) for t in times.split(",")])
    print("| problem | iDb-A* first [s] | iDb-A* final cost [s] | SST* first [s] | "
          "SST* final cost [s] | ours first [s] | ours cost at 20 s / "
          f"{budget:g} s | solved | plans accepted by rogue check |")
    print("|---|---|---|---|---|---|---|---|---|")
    for problem, (label, i_first, i_cost, s_first, s_cost) in PUBLISHED.items():
        runs = []
        for path in sorted(glob.glob(os.path.join(out, f"{problem}_{expansion}_seed*.json"))):
            with open(path) as f:
                runs.append((path, json.load(f)))
        if not runs:
            continue
        solved = [r for _, r in runs if r["solved"]]
        accepted = 0
        for path, r in runs:
            check = path[:-len(".json")] + ".check"
            if r["solved"] and os.path.exists(check):
                with open(check) as f:
                    accepted += f.read().rstrip().endswith(": feasible")
        # A failed run counts as the whole budget for the first-plan median.
        firsts = [r["time_to_first"] if r["solved"] else budget for _, r in runs]
        at20 = [c for c in (cost_at(r, 20.0) for r in solved) if c is not None]
        at_end = [r["cost"] for r in solved]
        print(f"| {label} | {i_first} | {i_cost} | {s_first} | {s_cost} | "
              f"{statistics.median(firsts):.3f} | {median_or_dash(at20, '{:.1f}')} / "
              f"{median_or_dash(at_end, '{:.1f}')} | {len(solved)}/{len(runs)} | "
              f"{accepted}/{len(solved)} |")


def load_runs(out, problem, expansion):
    runs = []
    for path in sorted(glob.glob(os.path.join(out, f"{problem}_{expansion}_seed*.json"))):
        with open(path) as f:
            runs.append(json.load(f))
    return runs


def times_table(out, expansion, budget, times):
    labels = " / ".join(f"{t:g}" for t in times)
    print(f"| problem | ours first [s] | ours median cost at {labels} s | iDb-A* final (120 s) | "
          f"ours at {times[-1]:g} s / iDb-A* | solved |")
    print("|---|---|---|---|---|---|")
    for problem, (label, _, i_cost, _, _) in PUBLISHED.items():
        runs = load_runs(out, problem, expansion)
        if not runs:
            continue
        solved = [r for r in runs if r["solved"]]
        firsts = [r["time_to_first"] if r["solved"] else budget for r in runs]
        medians = []
        for t in times:
            costs = [c for c in (cost_at(r, t) for r in solved) if c is not None]
            # A run without a plan by time t counts as unsolved there: no median unless all have.
            medians.append(statistics.median(costs) if len(costs) == len(runs) else None)
        cells = " / ".join("-" if m is None else f"{m:.1f}" for m in medians)
        ratio = "-" if medians[-1] is None else f"{medians[-1] / i_cost:.2f}x"
        print(f"| {label} | {statistics.median(firsts):.3f} | {cells} | {i_cost} | {ratio} | "
              f"{len(solved)}/{len(runs)} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(*sys.argv[1:])
