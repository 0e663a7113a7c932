#!/usr/bin/env python3
"""Bar chart of dynamics steps per second from bench_planning's JSON output.

    build/bin/bench_planning --benchmark_out=docs/figures/bench_planning.json --benchmark_out_format=json
    tools/python.sh tools/plot_planning_benchmark.py docs/figures/bench_planning.json docs/figures/bench_planning.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(src, dst):
    with open(src) as f:
        data = json.load(f)
    names, rates, limit = [], [], None
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" or "steps_per_s" not in b:
            continue
        name = b["name"].split("/iterations")[0]
        names.append(name.replace("BM_", ""))
        rates.append(b["steps_per_s"] / 1e6)
        if "limit_steps_per_s" in b:
            limit = b["limit_steps_per_s"] / 1e6
    fig, ax = plt.subplots(figsize=(8, 4))
    bars = ax.barh(names, rates, color="#4a90d9")
    if limit:
        ax.axvline(limit, color="#d62728", linestyle="--",
                   label=f"limit: steps with collision checks, {limit:.2f} M/s")
        for name, bar, r in zip(names, bars, rates):
            if name.startswith(("Dirt", "Rrt")):
                ax.text(r, bar.get_y() + bar.get_height() / 2, f" {100 * r / limit:.0f}% of limit",
                        va="center", fontsize=8)
        ax.legend(loc="lower right", fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("dynamics steps per second (millions, log scale)")
    ax.set_title("Narrow, treaded vehicle: raw dynamics, checked dynamics, planners")
    ax.invert_yaxis()
    fig.tight_layout()
    fig.savefig(dst, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
