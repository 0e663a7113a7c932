#!/usr/bin/env python3
"""Figures and tables of the planning benchmark suite, from `rogue plan --json` / `rogue bench` runs.

    tools/python.sh tools/plot_suite.py [--out DIR] [--budget S] RUNS.jsonl [RUNS2.jsonl ...]
    tools/python.sh tools/plot_suite.py --out out/suite out/narrow_treaded_10s10.jsonl

Input: JSONL files, one planning run per line (blank lines are skipped). A run belongs to the
label planner-expansion[-controller], e.g. "DIRT-RoGuE", "RRT-Random", "DIRT-RoGuE (learned)"
(" (learned)" when the controller starts with "learned"; any other controller but "pose" and
"none" is appended the same way). Files from before the "controller" field count "pose" for RLG
and RoGuE (the CLI default then) and "none" for Random.

Metrics (the RoGuE paper's), per (scenario, system) and label, sampled at t = 0.5, 1.0, ...,
budget (the budget itself is the last sample when it is not a multiple of 0.5 s); the figures
add samples from 1 ms on, on a log time axis, and shade the interquartile range of the cost:
  * success rate: fraction of runs whose first solution came at <= t s;
  * mean normalised cost: over the runs solved by t, the best cost found by t (the last anytime
    entry at <= t s) divided by the best cost any run of any label in the input found for that
    (scenario, system, query); not plotted at a t where no run is solved.
A run with solved=true and valid=false is a planner bug: it counts as a failure everywhere (its
cost never enters a best-known cost), a "BUG: plan failed re-propagation: ..." line goes to
stderr, and the exit code is 3 once all outputs are written.

Budget: a run's "budget" field (seconds); for runs without one, --budget; without that, the
largest "seconds" of the file's runs that lack the field, rounded up to a whole number after
forgiving an overshoot of up to 0.5 s (a time-budgeted run stops a little after its budget:
10.42 s has been seen for 10 s). Runs of one (scenario, system) with different budgets are
sampled up to the largest one; what a run found after its own budget does not count.

Outputs in DIR (default out/suite), each written to a temporary name and renamed into place:
  * <scenario>_<system>_success.png: success rate [%] against time [s], one curve per label;
  * <scenario>_<system>_cost.png: mean normalised cost against time [s], one curve per label;
    colour by expansion (RoGuE green, RLG orange, Random blue; a learned controller in a darker
    shade with triangle markers), line style by planner (DIRT solid, RRT dashed);
  * summary.md: the input files and run counts, then one table per (scenario, system): label,
    runs, success at end (%), valid/solved, median time to first solution [s] (an unsolved or
    invalid run counts as its budget), median final cost [s] of the valid solved runs, mean
    normalised cost at end, median dynamics steps and median controller calls (whole runs), and
    median dynamics steps to the first solution (solved runs). "At end" is the sample at t =
    budget, the last point of the curves.

Exit codes: 0 ok, 2 bad usage, missing file, malformed line (file and line number named), no runs
or an output that cannot be written, 3 a plan failed re-propagation (outputs still written).
"""
import argparse
import collections
import json
import math
import os
import statistics
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.dont_write_bytecode = True  # no tools/__pycache__ from importing run_record
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_record  # noqa: E402

SAMPLE_PERIOD = 0.5  # s, as in the paper
BUDGET_SLACK = 0.5   # s a run may overshoot its budget when the budget is inferred

PLANNER_NAMES = {"dirt": "DIRT", "rrt": "RRT"}
EXPANSION_NAMES = {"rogue": "RoGuE", "rlg": "RLG", "random": "Random"}
PLANNER_STYLE = {"dirt": "-", "rrt": "--"}
# One colour family per expansion: [pose/none, learned, anything else].
EXPANSION_COLOURS = {
    "rogue": ["#2ca02c", "#0b5d1e", "#98df8a"],
    "rlg": ["#ff7f0e", "#a64d00", "#ffbb78"],
    "random": ["#1f77b4", "#0b3c63", "#aec7e8"],
}
OTHER_COLOURS = ["#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]


class InputError(Exception):
    """A missing file or a malformed line; the message names the file (and line)."""


def load_runs(paths):
    """All runs of `paths` (read through the run-record schema, tools/run_record.py), each a dict
    with extra keys _file, _line. Raises InputError."""
    try:
        return run_record.load_jsonl(paths)
    except run_record.RecordError as e:
        raise InputError(str(e)) from None


def infer_budget(max_seconds):
    """The whole-number budget of runs whose longest one took `max_seconds`."""
    return max(1, math.ceil(max_seconds - BUDGET_SLACK))


def assign_budgets(runs, cli_budget, warn):
    """Sets r["_budget"] for every run: its own "budget", else cli_budget, else inferred per file."""
    missing = collections.defaultdict(list)
    for r in runs:
        if r.get("budget") is not None:
            r["_budget"] = float(r["budget"])
        elif cli_budget is not None:
            r["_budget"] = float(cli_budget)
        else:
            missing[r["_file"]].append(r)
    for path, rs in missing.items():
        longest = max(r["seconds"] for r in rs)
        b = infer_budget(longest)
        warn(f"note: {len(rs)} runs of {path} have no 'budget' field: using {b} s "
             f"(longest run {longest:.3f} s); pass --budget to override")
        for r in rs:
            r["_budget"] = float(b)


def controller_of(r):
    c = r.get("controller")
    if c is None:  # files from before the field: the CLI default
        return "none" if r["expansion"] == "random" else "pose"
    return c


def is_bug(r):
    return r["solved"] and not r["valid"]


def is_success(r):
    return r["solved"] and r["valid"]


def improvements(r):
    """[(seconds, best cost so far)] of a valid solved run, in time order; [] otherwise."""
    if not is_success(r):
        return []
    anytime = r.get("anytime") or []
    if not anytime:  # should not happen: a solved run records its first solution
        return [(float(r["time_to_first"]), float(r["cost"]))]
    out, best = [], math.inf
    for a in sorted(anytime, key=lambda a: a["seconds"]):
        best = min(best, float(a["cost"]))
        out.append((float(a["seconds"]), best))
    return out


def best_cost_by(r, t):
    """The best cost `r` had found by t seconds (within its budget), or None."""
    if t > r["_budget"] + 1e-9:
        t = r["_budget"]
    best = None
    for s, c in improvements(r):
        if s <= t:
            best = c
        else:
            break
    return best


def sample_times(budget):
    """0.5, 1.0, ..., budget (budget appended when it is not on the 0.5 s grid)."""
    n = int(math.floor(budget / SAMPLE_PERIOD + 1e-9))
    ts = [SAMPLE_PERIOD * k for k in range(1, n + 1)]
    if not ts or budget - ts[-1] > 1e-9:
        ts.append(budget)
    return ts


def plot_times(budget, first=1e-3, points=48):
    """The figures' time grid: geometric from 1 ms (most first plans come in milliseconds, which
    a 0.5 s grid would hide) to the budget, with the 0.5 s grid of the table merged in."""
    if budget <= first:
        return sample_times(budget)
    ratio = (budget / first) ** (1.0 / (points - 1))
    ts = {first * ratio ** k for k in range(points - 1)} | set(sample_times(budget))
    return sorted(t for t in ts if t < budget - 1e-9) + [budget]


def label_key(r):
    # Runs with plan improvement (rogue bench --improve shortcut,none) are a series of their own.
    improve = r.get("improve", "none")
    return (r["planner"], r["expansion"], controller_of(r) + ("" if improve == "none" else "+" + improve))


def make_labels(keys):
    """{(planner, expansion, controller): display label}, learned controllers told apart."""
    def base(p, e):
        return f"{PLANNER_NAMES.get(p, p.upper())}-{EXPANSION_NAMES.get(e, e)}"

    def suffix(c, unique):
        if c in ("none", "pose"):
            return ""
        if c.startswith("learned"):
            if unique:
                return " (learned)"
            return f" ({c if ':' not in c else 'learned:' + os.path.basename(c.split(':', 1)[1])})"
        return f" ({c})"

    learned_per_pair = collections.Counter((p, e) for p, e, c in keys if c.startswith("learned"))
    labels = {}
    for p, e, c in keys:
        labels[(p, e, c)] = base(p, e) + suffix(c, learned_per_pair[(p, e)] <= 1)
    return labels


def sort_key(k):
    p, e, c = k
    order_e = {"rogue": 0, "rlg": 1, "random": 2}
    order_p = {"dirt": 0, "rrt": 1}
    return (order_p.get(p, 9), p, order_e.get(e, 9), e, c.startswith("learned"), c)


def curve_style(keys):
    """{key: dict(color, linestyle, marker)}: colour by expansion, line style by planner."""
    styles, variants, spare = {}, {}, iter(OTHER_COLOURS * 10)
    for k in keys:
        p, e, c = k
        variant = 0 if c in ("none", "pose") else 1 if c.startswith("learned") else 2
        fam = EXPANSION_COLOURS.get(e)
        if fam is None:
            fam = variants.setdefault(e, [next(spare)] * 3)
        styles[k] = {"color": fam[variant], "linestyle": PLANNER_STYLE.get(p, ":"),
                     "marker": "o^s"[variant]}
    return styles


def median(xs):
    return statistics.median(xs) if xs else None


def group_stats(runs, best_known, times):
    """Curves and summary numbers of one label's runs."""
    success, cost, cost_low, cost_high = [], [], [], []
    for t in times:
        solved = []
        for r in runs:
            c = best_cost_by(r, t)
            if c is not None:
                solved.append(c / best_known[r["query"]])
        success.append(100.0 * len(solved) / len(runs))
        cost.append(sum(solved) / len(solved) if solved else math.nan)
        q = statistics.quantiles(solved, n=4, method="inclusive") if len(solved) > 1 else None
        cost_low.append(q[0] if q else math.nan)
        cost_high.append(q[2] if q else math.nan)
    ok = [r for r in runs if is_success(r)]
    return {
        "runs": len(runs),
        "success": success,
        "cost": cost,
        "cost_low": cost_low,    # the interquartile range of the solved runs' normalised costs
        "cost_high": cost_high,
        "solved": sum(r["solved"] for r in runs),
        "valid": len(ok),
        "ttf": median([min(r["time_to_first"], r["_budget"]) if is_success(r) else r["_budget"]
                       for r in runs]),
        "final_cost": median([r["cost"] for r in ok]),
        "steps": median([r["dynamics_steps"] for r in runs]),
        "calls": median([r["controller_calls"] for r in runs]),
        "steps_to_first": median([r["anytime"][0]["dynamics_steps"] for r in ok
                                  if r.get("anytime") and "dynamics_steps" in r["anytime"][0]]),
    }


def atomic_write(path, write):
    """Calls write(file object) on a temporary file next to `path`, then renames it to `path`."""
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def describe_runs(runs):
    queries = sorted({r["query"] for r in runs})
    seeds = sorted({r["seed"] for r in runs})
    return f"{len(queries)} {'query' if len(queries) == 1 else 'queries'} x {len(seeds)} " \
           f"{'seed' if len(seeds) == 1 else 'seeds'}"


def fmt_budget(b):
    return f"{b:g} s"


def plot(path, title, times, series, ylabel, ylim=None, reference=None, bands=None):
    """One figure: a curve per series (label, style, ys) on a log time axis; `bands`, when given,
    holds a (low, high) pair per series drawn as a shaded band behind its curve."""
    fig, ax = plt.subplots(figsize=(9, 4.5))
    # Thicker first, so curves lying on top of each other (e.g. all at 100%) stay visible.
    n = len(series)
    for i, (label, style, ys) in enumerate(series):
        if bands is not None:
            low, high = bands[i]
            ax.fill_between(times, low, high, color=style["color"], alpha=0.15, linewidth=0)
        ax.plot(times, ys, label=label, linewidth=1.2 + 1.6 * (n - 1 - i) / max(1, n - 1),
                markersize=3, markevery=4, alpha=0.9, **style)
    if reference is not None:
        ax.axhline(reference, color="#999999", linewidth=0.8, linestyle=":", zorder=0)
    ax.set_xscale("log")
    ax.set_xlim(times[0], times[-1] * 1.05)
    if ylim:
        ax.set_ylim(*ylim)
    ax.set_xlabel("time since the start of the run [s] (log scale)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.25)
    # Outside the axes, so it never hides a curve.
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    atomic_write(path, lambda f: fig.savefig(f, format="png", dpi=120))
    plt.close(fig)


def fmt(x, spec):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def run(argv, out=sys.stdout, err=sys.stderr):
    """The command line; returns the exit code."""
    try:
        return _run(argv, out, err)
    except OSError as e:  # e.g. an output directory that cannot be written
        print(f"plot_suite: {e}", file=err)
        return 2


def _run(argv, out, err):
    ap = argparse.ArgumentParser(
        prog="plot_suite.py", description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="out/suite", help="output directory (default out/suite)")
    ap.add_argument("--budget", type=float, default=None,
                    help="budget [s] of runs without a 'budget' field (default: inferred)")
    ap.add_argument("runs", nargs="+", metavar="RUNS.jsonl")
    args = ap.parse_args(argv)
    if args.budget is not None and not (math.isfinite(args.budget) and args.budget > 0):
        ap.error("--budget must be a positive number of seconds")

    def warn(msg):
        print(msg, file=err)

    try:
        runs = load_runs(args.runs)
    except InputError as e:
        warn(f"plot_suite: {e}")
        return 2
    if not runs:
        warn(f"plot_suite: no runs in {', '.join(args.runs)}")
        return 2
    assign_budgets(runs, args.budget, warn)

    bugs = [r for r in runs if is_bug(r)]
    for r in bugs:
        warn(f"BUG: plan failed re-propagation: scenario={r['scenario']} system={r['system']} "
             f"planner={r['planner']} expansion={r['expansion']} controller={controller_of(r)} "
             f"query={r['query']} seed={r['seed']} ({r['_file']}:{r['_line']}: "
             f"{r.get('validation', '')!s})")

    seen = collections.Counter((r["scenario"], r["system"]) + label_key(r) + (r["query"], r["seed"])
                               for r in runs)
    repeats = sum(v - 1 for v in seen.values() if v > 1)
    if repeats:
        warn(f"note: {repeats} runs repeat the (scenario, system, planner, expansion, controller, "
             f"query, seed) of another run; all are kept")

    # Best cost any valid run found, per (scenario, system, query).
    best_known = collections.defaultdict(lambda: math.inf)
    for r in runs:
        for _, c in improvements(r):
            k = (r["scenario"], r["system"], r["query"])
            best_known[k] = min(best_known[k], c)

    groups = collections.defaultdict(lambda: collections.defaultdict(list))
    for r in runs:
        groups[(r["scenario"], r["system"])][label_key(r)].append(r)

    os.makedirs(args.out, exist_ok=True)
    per_file = collections.Counter(r["_file"] for r in runs)
    md = [f"Planning suite: {len(runs)} runs from "
          + ", ".join(f"`{p}` ({per_file[p]})" for p in args.runs) + ".", ""]
    if bugs:
        md += [f"**{len(bugs)} plans failed re-propagation (planner bugs), counted as failures.**", ""]
    written = []
    for (scenario, system) in sorted(groups):
        by_label = groups[(scenario, system)]
        keys = sorted(by_label, key=sort_key)
        labels = make_labels(keys)
        styles = curve_style(keys)
        all_runs = [r for k in keys for r in by_label[k]]
        budgets = sorted({r["_budget"] for r in all_runs})
        budget = budgets[-1]
        times = plot_times(budget)
        bk = {q: c for (s, y, q), c in best_known.items() if (s, y) == (scenario, system)}
        for r in all_runs:
            bk.setdefault(r["query"], math.inf)
        stats = {k: group_stats(by_label[k], bk, times) for k in keys}
        counts = {stats[k]["runs"] for k in keys}
        show_n = len(counts) > 1

        def name(k):
            return labels[k] + (f" (n={stats[k]['runs']})" if show_n else "")

        budget_text = ("budget " + fmt_budget(budget) if len(budgets) == 1 else
                       "budgets " + ", ".join(fmt_budget(b) for b in budgets))
        title = f"{scenario}, {system}: {describe_runs(all_runs)}, {budget_text}"
        stem = os.path.join(args.out, f"{scenario}_{system}")
        plot(stem + "_success.png", "Success rate — " + title, times,
             [(name(k), styles[k], stats[k]["success"]) for k in keys],
             "runs solved [%]", ylim=(-3, 103))
        plot(stem + "_cost.png", "Normalised cost — " + title, times,
             [(name(k), styles[k], stats[k]["cost"]) for k in keys],
             "mean cost / best known cost of the query\n(band: interquartile range of the runs)",
             reference=1.0, bands=[(stats[k]["cost_low"], stats[k]["cost_high"]) for k in keys])
        written += [stem + "_success.png", stem + "_cost.png"]

        md += [f"## {scenario}, {system}", "",
               f"{describe_runs(all_runs)}, {budget_text}; metrics at the end are sampled at "
               f"t = {fmt_budget(budget)}; costs are plan durations.", "",
               "| planner | runs | success at end (%) | valid/solved | median time to first [s] "
               "| median final cost [s] | mean normalised cost at end | median dynamics steps "
               "| median controller calls | median dynamics steps to first |",
               "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for k in keys:
            s = stats[k]
            md.append(f"| {labels[k]} | {s['runs']} | {fmt(s['success'][-1], '.1f')} | "
                      f"{s['valid']}/{s['solved']} | {fmt(s['ttf'], '.3f')} | "
                      f"{fmt(s['final_cost'], '.1f')} | {fmt(s['cost'][-1], '.3f')} | "
                      f"{fmt(s['steps'], '.0f')} | {fmt(s['calls'], '.0f')} | "
                      f"{fmt(s['steps_to_first'], '.0f')} |")
        md.append("")
    summary = os.path.join(args.out, "summary.md")
    atomic_write(summary, lambda f: f.write("\n".join(md).encode("utf-8")))
    written.append(summary)
    print(f"plot_suite: {len(runs)} runs, {len(groups)} scenario-system pairs; wrote "
          + ", ".join(written), file=out)
    if bugs:
        warn(f"plot_suite: {len(bugs)} plans failed re-propagation (see BUG lines); exit 3")
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(run(sys.argv[1:]))
