#!/usr/bin/env python3
"""Cost over time on Dynobench's unicycle2 problems, one panel per problem: the median over the
seeds of the best cost found by each time, for each set of runs of tools/run_dynobench.sh given,
beside iDb-A*'s published final cost (120 s). A curve starts when every run of its set has a
plan.

    tools/python.sh tools/plot_dynobench_quality.py OUT.png DIR:ARM=LABEL [DIR:ARM=LABEL ...]

DIR is a run_dynobench.sh output folder, ARM the runs' arm as in their file names
(<problem>_<ARM>_seed<s>.json, e.g. rogue_both_leg10), LABEL the legend's text.
"""
import glob
import json
import os
import statistics
import sys

from dynobench_table import PUBLISHED, cost_at


def curve(runs, times):
    points = []
    for t in times:
        costs = [cost_at(r, t) for r in runs]
        if costs and all(c is not None for c in costs):
            points.append((t, statistics.median(costs)))
    return points


def main(out, *sets):
    if not sets:
        sys.exit(__doc__)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    parsed = []
    for spec in sets:
        where, label = spec.split("=", 1)
        folder, arm = where.rsplit(":", 1)
        parsed.append((folder, arm, label))
    fig, axes = plt.subplots(1, len(PUBLISHED), figsize=(4.6 * len(PUBLISHED), 3.6))
    for ax, (problem, (name, _, idb_cost, _, _)) in zip(axes, PUBLISHED.items()):
        budget = 0.0
        for folder, arm, label in parsed:
            runs = []
            for path in sorted(glob.glob(os.path.join(folder, f"{problem}_{arm}_seed*.json"))):
                with open(path) as f:
                    runs.append(json.load(f))
            if not runs:
                sys.exit(f"plot_dynobench_quality.py: no runs {problem}_{arm}_seed*.json in {folder}")
            budget = max(budget, max(r["seconds"] for r in runs))
            times = [0.05 * k for k in range(1, int(budget / 0.05) + 1)]
            pts = curve(runs, times)
            if pts:
                ax.step([p[0] for p in pts], [p[1] for p in pts], where="post",
                        label=f"{label} ({len(runs)} seeds)")
        ax.axhline(idb_cost, color="black", linestyle="--", linewidth=1,
                   label="iDb-A* final (120 s)")
        ax.set_xscale("log")
        ax.set_title(name)
        ax.set_xlabel("seconds (log)")
        ax.set_ylabel("median cost [s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main(*sys.argv[1:])
