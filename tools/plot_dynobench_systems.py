#!/usr/bin/env python3
"""Cost over time on every Dynobench problem run by tools/run_dynobench.sh, one row of panels per
system, one panel per problem: the median over the seeds of the best cost found by each time (a
seed without a plan yet counts as infinite, so the curve starts once more than half the seeds
have one), beside iDb-A*'s published median first time and final cost (docs/data/
dynobench_published.csv), and the share of seeds solved in the panel's title.

    tools/python.sh tools/plot_dynobench_systems.py OUT.png OUT_DIR [ARM (rogue)] [BUDGET_S]

OUT_DIR and ARM as for tools/dynobench_table.py (runs OUT_DIR/<robot>__<problem>_<ARM>_seed<s>.json);
BUDGET_S (default: the longest run) is the right end of the time axis.
"""
import math
import statistics
import sys

from dynobench_table import REFERENCE, cost_at, label, load_published, load_runs


def median_curve(records, times):
    """[(t, median best cost by t)] over the times where more than half the runs have a plan."""
    points = []
    for t in times:
        costs = [cost_at(r, t) for r in records]
        costs = [math.inf if c is None else c for c in costs]
        m = statistics.median(costs)
        if math.isfinite(m):
            points.append((t, m))
    return points


def main(out_png, out_dir, arm="rogue", budget=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    systems = {}  # system: [(problem, published entry, records)] in the published order
    for problem, entry in load_published().items():
        runs = load_runs(out_dir, problem, entry["system"], arm)
        if runs:
            systems.setdefault(entry["system"], []).append((problem, entry, [r for _, r in runs]))
    if not systems:
        sys.exit(f"plot_dynobench_systems.py: no runs *_{arm}_seed*.json in {out_dir}")
    end = float(budget) if budget else max(r["seconds"] for rows in systems.values()
                                           for _, _, records in rows for r in records)
    first = min(1e-3, end / 1e3)  # our first plans come in milliseconds
    times = [first * (end / first) ** (k / 200.0) for k in range(201)]  # log-spaced
    columns = max(len(rows) for rows in systems.values())
    fig, axes = plt.subplots(len(systems), columns, figsize=(3.2 * columns, 2.6 * len(systems)),
                             squeeze=False)
    for row, (system, problems) in zip(axes, systems.items()):
        for ax in row[len(problems):]:
            ax.axis("off")
        for ax, (problem, entry, records) in zip(row, problems):
            solved = sum(1 for r in records if r["solved"])
            pts = median_curve(records, times)
            if pts:
                ax.step([p[0] for p in pts], [p[1] for p in pts], where="post", color="C0",
                        label="ours, median")
            ref = entry["planners"].get(REFERENCE) or {}
            if ref.get("cost_final") is not None:
                ax.axhline(ref["cost_final"], color="black", linestyle="--", linewidth=1,
                           label=f"{REFERENCE} final (120 s)")
            if ref.get("t_first_s") is not None and ref.get("cost_first") is not None:
                ax.plot([ref["t_first_s"]], [ref["cost_first"]], "kx",
                        label=f"{REFERENCE} first (median)")
            ax.set_xscale("log")
            ax.set_xlim(times[0], end)
            ax.set_title(f"{label(problem).split('/')[-1]} ({solved}/{len(records)})", fontsize=9)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
        row[0].set_ylabel(f"{system}\ncost [s]", fontsize=8)
    axes[0][0].legend(fontsize=6)
    for ax in axes[-1]:
        ax.set_xlabel("seconds (log)", fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=100)
    print(f"wrote {out_png}", file=sys.stderr)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
