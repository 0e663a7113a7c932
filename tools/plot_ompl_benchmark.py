#!/usr/bin/env python3
"""Table and figure from OMPL benchmark logs (ompl::tools::Benchmark::saveResultsToFile, the format
Planner Arena reads), as benchmarks/ompl_benchmark writes them. Debian does not ship OMPL's
ompl_benchmark_statistics.py, so this reads the log itself.

    tools/python.sh tools/plot_ompl_benchmark.py --out PREFIX LOG ...

Writes PREFIX.md (per log and planner: runs, exact successes, median time to first solution over
the solved runs, median and best plan duration at the budget over the solved runs) and PREFIX.png
(per log: success rate and the plan durations, one box per planner).
"""
import argparse
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def parse_log(path):
    """{"name", "seconds", "planners": [(planner, [run dict])]} of one OMPL benchmark log."""
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f]
    out = {"name": os.path.basename(path), "seconds": None, "planners": []}
    i = 0

    def fail(msg):
        sys.exit(f"{path}:{i + 1}: {msg}")

    while i < len(lines):
        line = lines[i]
        if line.startswith("Experiment "):
            out["name"] = line[len("Experiment "):]
        elif line.endswith(" seconds per run"):
            out["seconds"] = float(line.split()[0])
        elif line.endswith(" planners") and line.split()[0].isdigit():
            count = int(line.split()[0])
            i += 1
            for _ in range(count):
                planner = lines[i]
                i += 1
                common = int(lines[i].split()[0])
                i += 1 + common
                if not lines[i].endswith("properties for each run"):
                    fail("expected 'N properties for each run'")
                nprops = int(lines[i].split()[0])
                props = [" ".join(p.split()[:-1]) for p in lines[i + 1:i + 1 + nprops]]
                i += 1 + nprops
                if not lines[i].endswith(" runs"):
                    fail("expected 'N runs'")
                nruns = int(lines[i].split()[0])
                runs = []
                for r in range(nruns):
                    values = [v.strip() for v in lines[i + 1 + r].split(";")][:nprops]
                    runs.append(dict(zip(props, values)))
                i += 1 + nruns
                # OMPL may add progress properties; skip to the planner's closing '.'.
                while i < len(lines) and lines[i] != ".":
                    i += 1
                i += 1
                out["planners"].append((planner.removeprefix("control_"), runs))
            continue
        i += 1
    if not out["planners"]:
        sys.exit(f"{path}: no planners found: not an OMPL benchmark log?")
    return out


def number(run, key):
    try:
        v = float(run.get(key, "nan"))
    except ValueError:
        return math.nan
    return v


def summarize(runs):
    exact = [r for r in runs if r.get("solved") == "1" and r.get("approximate solution") == "0"]
    first = [number(r, "time to first solution") for r in exact]
    durations = [number(r, "plan duration") for r in exact]
    first = [v for v in first if not math.isnan(v)]
    durations = [v for v in durations if not math.isnan(v)]
    return {
        "runs": len(runs),
        "solved": len(exact),
        "first": statistics.median(first) if first else math.nan,
        "duration": statistics.median(durations) if durations else math.nan,
        "best": min(durations) if durations else math.nan,
        "durations": durations,
    }


def fmt(v, digits=1):
    return "-" if math.isnan(v) else f"{v:.{digits}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True, help="output prefix (PREFIX.md, PREFIX.png)")
    ap.add_argument("logs", nargs="+")
    args = ap.parse_args()
    logs = [parse_log(p) for p in args.logs]

    md = []
    for log in logs:
        md.append(f"### {log['name']} ({fmt(log['seconds'] or math.nan, 0)} s per run)\n")
        md.append("| planner | solved | time to first solution, s (median) | "
                  "plan duration at the budget, s (median) | best plan duration, s |")
        md.append("|---|---|---|---|---|")
        for planner, runs in log["planners"]:
            s = summarize(runs)
            md.append(f"| {planner} | {s['solved']}/{s['runs']} | {fmt(s['first'], 2)} | "
                      f"{fmt(s['duration'])} | {fmt(s['best'])} |")
        md.append("")
    with open(args.out + ".md", "w") as f:
        f.write("\n".join(md))

    fig, axes = plt.subplots(2, len(logs), figsize=(5.5 * len(logs), 6.5), squeeze=False)
    for col, log in enumerate(logs):
        names = [p for p, _ in log["planners"]]
        sums = [summarize(runs) for _, runs in log["planners"]]
        ax = axes[0][col]
        ax.bar(range(len(names)), [s["solved"] / max(1, s["runs"]) for s in sums],
               color=["tab:red" if n.startswith("rogue") else "tab:gray" for n in names])
        ax.set_xticks(range(len(names)), names, rotation=30, ha="right")
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("exact solutions (fraction of runs)")
        ax.set_title(f"{log['name']}: {fmt(log['seconds'] or math.nan, 0)} s per run")
        ax = axes[1][col]
        data = [s["durations"] for s in sums]
        positions = [k for k, d in enumerate(data) if d]
        if positions:
            ax.boxplot([data[k] for k in positions], positions=positions)
        ax.set_xticks(range(len(names)), names, rotation=30, ha="right")
        ax.set_ylabel("plan duration at the budget, s (solved runs)")
    fig.tight_layout()
    fig.savefig(args.out + ".png", dpi=110)
    print(f"wrote {args.out}.md and {args.out}.png")


if __name__ == "__main__":
    main()
