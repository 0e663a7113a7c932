#!/usr/bin/env python3
"""Cost over time with and without plan improvement, from `rogue bench --improve shortcut,none`
results (JSONL, one record per run). Runs are paired by (scenario, system, planner, expansion,
query, seed): both arms ran in the same bench invocation, so their ratio does not depend on how
busy the machine was.

Prints a Markdown table per (system, planner-expansion): at each time, the runs solved in each
arm, the median normalised cost of each arm (cost / the best cost any run of either arm found for
that query), the median and geometric mean of the paired ratio cost_other / cost_none over the
pairs solved by both, and how many pairs the other arm made cheaper / costlier. With --png, draws
the median normalised cost over time, both arms side by side. With --bounds (the output of
`rogue bound` for the scenarios and systems, JSON lines), costs are normalised by the query's
lower bound on any plan's duration instead of the best cost found; a cost below its bound is
an error. With --by-scenario, each (system, planner-expansion) is split by scenario: one table and
one panel per scenario.

usage: plan_quality.py RESULTS.jsonl [--png OUT.png] [--times 1,5,10] [--bounds BOUNDS.jsonl]
                       [--by-scenario]
"""
import argparse
import collections
import json
import math
import statistics
import sys


def load(paths):
    runs = []
    for p in paths:
        with open(p) as f:
            for line in f:
                if line.strip():
                    runs.append(json.loads(line))
    return runs


def best_by(run, t):
    """Best cost a valid solved run had found by t seconds, or None."""
    if not (run["solved"] and run["valid"]):
        return None
    best = None
    for a in sorted(run.get("anytime", []), key=lambda a: a["seconds"]):
        if a["seconds"] <= t:
            best = a["cost"] if best is None else min(best, a["cost"])
    return best


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="+")
    ap.add_argument("--png")
    ap.add_argument("--times", default="1,5,10")
    ap.add_argument("--bounds", help="rogue bound's JSON lines: normalise by the lower bound")
    ap.add_argument("--by-scenario", action="store_true", help="a table and a panel per scenario")
    args = ap.parse_args(argv)
    runs = load(args.results)
    bounds = None
    if args.bounds:
        bounds = {(b["scenario"], b["system"], b["query"]): b["lower_bound"]
                  for b in load([args.bounds])}
    basis = "lower bound" if bounds else "best known"
    times = [float(t) for t in args.times.split(",")]
    arms = sorted({r.get("improve", "none") for r in runs})
    if "none" not in arms or len(arms) < 2:
        sys.exit("plan_quality.py: need runs with improve=none and another arm, found %s" % arms)
    other = [a for a in arms if a != "none"][0]
    best_known = collections.defaultdict(lambda: math.inf)  # per query: over every run and arm
    pairs = collections.defaultdict(dict)  # (system, pe, scenario, query, seed) -> arm -> run
    for r in runs:
        q = (r["scenario"], r["system"], r["query"])
        if r["solved"] and r["valid"]:
            best_known[q] = min(best_known[q], r["cost"])
        pe = r["planner"] + "-" + r["expansion"]
        pairs[(r["system"], pe, r["scenario"], r["query"], r["seed"])][r.get("improve", "none")] = r
    if bounds is not None:
        missing = sorted({q for q in best_known if q not in bounds})
        if missing:
            sys.exit(f"plan_quality.py: no lower bound for {missing[:3]} (run rogue bound)")
        below = [(q, c, bounds[q]) for q, c in best_known.items() if c < bounds[q] - 1e-9]
        if below:
            sys.exit(f"plan_quality.py: costs below their lower bound: {below[:3]}")
        best_known = collections.defaultdict(lambda: math.inf, bounds)
    groups = collections.defaultdict(list)
    for key, by_arm in pairs.items():
        if "none" in by_arm and other in by_arm:
            groups[key[:3] if args.by_scenario else key[:2]].append((key, by_arm))
    curves = {}
    for group, items in sorted(groups.items()):
        title = ", ".join(group)
        print(f"\n### {title} ({len(items)} paired runs)\n")
        print(f"Costs over the {basis}.\n")
        print(f"| t (s) | solved none | solved {other} | median norm. cost none | "
              f"median norm. cost {other} | median ratio {other}/none | geo. mean ratio | "
              f"cheaper / costlier |")
        print("|---|---|---|---|---|---|---|---|")
        grid = [0.25 * k for k in range(1, int(max(times) / 0.25) + 1)]
        for t in sorted(set(times) | set(grid)):
            norm = {"none": [], other: []}
            solved = {"none": 0, other: 0}
            ratios = []
            for key, by_arm in items:
                q = (key[2], key[0], key[3])
                c = {a: best_by(by_arm[a], t) for a in ("none", other)}
                for a in c:
                    if c[a] is not None:
                        solved[a] += 1
                        norm[a].append(c[a] / best_known[q])
                if c["none"] is not None and c[other] is not None:
                    ratios.append(c[other] / c["none"])
            med = {a: statistics.median(v) if v else float("nan") for a, v in norm.items()}
            curves.setdefault(title, []).append((t, med["none"], med[other]))
            if t in times:
                r = statistics.median(ratios) if ratios else float("nan")
                g = math.exp(statistics.fmean(math.log(x) for x in ratios)) if ratios else float("nan")
                better = sum(1 for x in ratios if x < 1 - 1e-9)
                worse = sum(1 for x in ratios if x > 1 + 1e-9)
                print(f"| {t:g} | {solved['none']}/{len(items)} | {solved[other]}/{len(items)} | "
                      f"{med['none']:.3f} | {med[other]:.3f} | {r:.3f} | {g:.3f} | "
                      f"{better} / {worse} |")
    if args.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        n = len(curves)
        cols = min(n, 3)
        rows = (n + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.5 * cols, 3.6 * rows), squeeze=False)
        for ax in axes.flat[n:]:
            ax.set_visible(False)
        for ax, (title, pts) in zip(axes.flat, sorted(curves.items())):
            ts = [p[0] for p in pts]
            ax.plot(ts, [p[1] for p in pts], label="none", color="#888888")
            ax.plot(ts, [p[2] for p in pts], label=other, color="#d62728")
            ax.set_title(title)
            ax.set_xlabel("seconds")
            ax.set_ylabel(f"median cost / {basis}")
            ax.grid(alpha=0.3)
            ax.legend()
        fig.tight_layout()
        fig.savefig(args.png, dpi=110)
        print(f"\nwrote {args.png}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
