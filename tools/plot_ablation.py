#!/usr/bin/env python3
"""Figure and table of a roadmap ablation (tools/run_ablations.sh): one configuration per results
file, DIRT-RoGuE runs only.

    tools/python.sh tools/plot_ablation.py --out PREFIX [--roadmaps DIR] NAME=RUNS.jsonl ...

Writes PREFIX.png (success rate and mean normalised cost over time on a log axis from 1 ms, the
cost's interquartile range shaded; a cost is normalised by the best cost any configuration found
for the query) and PREFIX.md (per
configuration: success, time to first solution, costs, and the roadmap's build statistics read
from DIR/roadmaps_NAME/*.roadmap, the ROGUERMP v1 header of include/rogue/roadmap/roadmap_io.hpp).
"""
import argparse
import collections
import glob
import json
import os
import statistics
import struct
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.dont_write_bytecode = True  # no tools/__pycache__
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_suite  # noqa: E402


def roadmap_stats(path):
    """(milestones, rejected, edges, rollouts, dynamics_steps, controller_calls, seconds); seconds
    is None for version 2 and 3 files, which no longer store the build time (same roadmap, same bytes)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"ROGUERMP":
        sys.exit(f"{path}: not a rogue roadmap file")
    (version,) = struct.unpack_from("<I", data, 8)
    if version not in (1, 2, 3):  # 3 changed the edges' layout only, after the statistics
        sys.exit(f"{path}: roadmap format version {version}, this script reads 1 to 3")
    pos = 24
    (entries,) = struct.unpack_from("<Q", data, pos)
    pos += 8
    for _ in range(2 * entries):
        (n,) = struct.unpack_from("<Q", data, pos)
        pos += 8 + n
    if version == 1:
        return struct.unpack_from("<6Qd", data, pos)
    return struct.unpack_from("<6Q", data, pos) + (None,)


def best_by(run, t):
    best = None
    for imp in run.get("anytime", []):
        if imp["seconds"] <= t:
            best = imp["cost"]
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--roadmaps", default=None)
    ap.add_argument("specs", nargs="+")
    a = ap.parse_args()
    configs = []
    for spec in a.specs:
        name, _, path = spec.partition("=")
        runs = []
        with open(path) as f:
            for i, line in enumerate(f, 1):
                if line.strip():
                    try:
                        runs.append(json.loads(line))
                    except json.JSONDecodeError as e:
                        sys.exit(f"{path}:{i}: {e}")
        configs.append((name, runs))
    best = {}
    for _, runs in configs:
        for r in runs:
            if r["solved"] and r["valid"]:
                k = (r["scenario"], r["system"], r["query"])
                best[k] = min(best.get(k, float("inf")), r["cost"])
    budget = max(r.get("budget", 0) for _, runs in configs for r in runs)
    times = plot_suite.plot_times(budget)  # from 1 ms on a log axis, as the suite's figures
    fig, (top, bottom) = plt.subplots(1, 2, figsize=(12, 4.6))
    markers = "osD^vP*X"
    rows = []
    for i, (name, runs) in enumerate(configs):
        ok = [r for r in runs if r["solved"] and r["valid"]]
        succ, cost, low, high = [], [], [], []
        for t in times:
            solved = [(r, best_by(r, t)) for r in ok if best_by(r, t) is not None]
            succ.append(100.0 * len(solved) / len(runs))
            norm = [c / best[(r["scenario"], r["system"], r["query"])] for r, c in solved]
            cost.append(statistics.mean(norm) if norm else float("nan"))
            q = statistics.quantiles(norm, n=4, method="inclusive") if len(norm) > 1 else None
            low.append(q[0] if q else float("nan"))
            high.append(q[2] if q else float("nan"))
        # Thicker first, so curves on top of each other (all at 100%) stay visible.
        width = 1.0 + 2.0 * (len(configs) - 1 - i) / max(1, len(configs) - 1)
        style = dict(marker=markers[i % len(markers)], markevery=6, markersize=4, linewidth=width)
        line, = top.plot(times, succ, label=name, **style)
        bottom.fill_between(times, low, high, color=line.get_color(), alpha=0.15, linewidth=0)
        bottom.plot(times, cost, label=name, color=line.get_color(), **style)
        first = [r["time_to_first"] if (r["solved"] and r["valid"]) else r.get("budget", budget) for r in runs]
        st = None
        if a.roadmaps:
            files = glob.glob(os.path.join(a.roadmaps, f"roadmaps_{name}", "*.roadmap"))
            if files:
                st = roadmap_stats(files[0])
        rows.append((name, len(runs), 100.0 * len(ok) / len(runs), statistics.median(first),
                     statistics.median(r["cost"] for r in ok) if ok else float("nan"), cost[-1], st))
    top.set_ylabel("runs solved [%]")
    top.set_ylim(-3, 103)
    bottom.set_ylabel("mean cost / best known cost\n(band: interquartile range of the runs)")
    for ax in (top, bottom):
        ax.set_xscale("log")
        ax.set_xlim(times[0], times[-1] * 1.05)
        ax.set_xlabel("time since the start of the run [s] (log scale)")
        ax.grid(True, which="both", alpha=0.25)
    # One legend, outside both panels, so it never hides a curve.
    handles, labels = top.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(4, len(labels)), fontsize=8,
               frameon=False)
    n = len(configs[0][1])
    # Every scenario and system the runs cover, not only the first run's.
    scenarios = ", ".join(sorted({r["scenario"] for r in configs[0][1]}))
    systems = ", ".join(sorted({r["system"] for r in configs[0][1]}))
    fig.suptitle(f"DIRT-RoGuE roadmap ablation: {scenarios}; {systems}; {n} runs per "
                 f"configuration, budget {budget:g} s")
    fig.tight_layout(rect=(0, 0.08 + 0.04 * ((len(configs) - 1) // 4), 1, 1))
    tmp = a.out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, a.out + ".png")
    lines = ["| configuration | runs | success | median first [s] | median cost [s] | mean normalised cost at end "
             "| milestones | edges | rollouts | dynamics steps | build [s] |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, runs, sr, first, med, norm, st in rows:
        build = (f"{st[0]} | {st[2]} | {st[3]} | {st[4]} | {'-' if st[6] is None else f'{st[6]:.2f}'}" if st else "- | - | - | - | -")
        lines.append(f"| {name} | {runs} | {sr:.0f}% | {first:.4f} | {med:.1f} | {norm:.3f} | {build} |")
    tmp = a.out + ".tmp.md"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, a.out + ".md")
    print(f"wrote {a.out}.png and {a.out}.md")


if __name__ == "__main__":
    main()
