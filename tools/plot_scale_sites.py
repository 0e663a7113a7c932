"""Figures and table of tools/run_scale_sites.sh: time to a first plan against the plan's length
and against the warehouse's size, dense and sparse roadmaps, with and without front selection;
with a third argument, also the roadmaps against the warehouse's size (edges, build time, file,
peak memory, load, preparation, and, when tools/run_scale_mpi.sh wrote OUT/mpi.csv, the dense
build on 1 and 2 threads and 2 MPI ranks with the speed-ups).

    tools/python.sh tools/plot_scale_sites.py out/scale_sites docs/figures/scale_sites.png \
        [docs/figures/scale_sites_roadmaps.png]

Prints a Markdown table per size and roadmap: milestones, edges, build wall time and peak memory,
file size, load, preparation (median), and for each front share the first plans (median and
worst, the preparation included) and their median cost. Every plan must have passed re-validation
(the program's `valid`); a run that did not is reported and fails the script.
"""
import csv
import json
import os
import re
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def build_info(out, size, kind):
    text = open(os.path.join(out, f"build_{size}_{kind}.txt")).read()
    m = re.search(r"(\d+) milestones .*?, (\d+) edges", text)
    t = re.search(r"([0-9.]+) s wall, (\d+) KB peak", text)
    file_mb = os.path.getsize(os.path.join(out, f"{kind}_{size}.roadmap")) / 1e6
    return int(m.group(1)), int(m.group(2)), float(t.group(1)), int(t.group(2)) / 1e3, file_mb


def main(out, figure, roadmap_figure=None):
    runs = [json.loads(line) for line in open(os.path.join(out, "runs.jsonl"))]
    bad = [r for r in runs if not (r["solved"] and r["valid"])]
    for r in bad:
        print(f"unsolved or invalid: {r['size']} m {r['roadmap']} front {r.get('front_share', 0)}"
              f" query {r['query']} seed {r['seed']}", file=sys.stderr)
    sizes = sorted({r["size"] for r in runs})
    print("| warehouse | roadmap | milestones | edges | build (2 threads) | peak memory | file |"
          " load | preparation | first plan, sampling only | first plan, front 0.5 |"
          " cost, sampling only | cost, front 0.5 |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for size in sizes:
        for kind in ("dense", "sparse"):
            sel = [r for r in runs if r["size"] == size and r["roadmap"] == kind and r["solved"]]
            if not sel:
                continue
            ms, es, wall, peak, mb = build_info(out, size, kind)
            prep = statistics.median(r["query_connection"]["seconds"] for r in sel)
            load = statistics.median(r["load_seconds"] for r in sel)
            cells = []
            costs = []
            for front in (0, 0.5):
                f = [r for r in sel if r.get("front_share", 0) == front]
                firsts = [r["time_to_first"] for r in f]
                cells.append(f"{1e3 * statistics.median(firsts):.0f} ms"
                             f" (worst {1e3 * max(firsts):.0f}, {len(f)} runs)")
                costs.append(f"{statistics.median(r['cost'] for r in f):.0f} s")
            print(f"| {size} x {size} m | {kind} | {ms} | {es} | {wall:.{0 if wall >= 10 else 1}f} s | {peak:.0f} MB |"
                  f" {mb:.1f} MB | {1e3 * load:.0f} ms | {1e3 * prep:.0f} ms | {cells[0]} |"
                  f" {cells[1]} | {costs[0]} | {costs[1]} |")

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    markers = {s: m for s, m in zip(sizes, "os^Dv")}
    for front, colour in ((0, "tab:red"), (0.5, "tab:blue")):
        for size in sizes:
            sel = [r for r in runs if r["size"] == size and r["solved"]
                   and r.get("front_share", 0) == front]
            a.scatter([r["cost"] for r in sel], [r["time_to_first"] for r in sel], s=14,
                      marker=markers[size], color=colour, alpha=0.7,
                      label=f"{size} m, " + ("front 0.5" if front else "sampling only"))
        for kind, style in (("dense", "--"), ("sparse", "-")):
            med = []
            for size in sizes:
                sel = [r["time_to_first"] for r in runs if r["size"] == size and r["solved"]
                       and r["roadmap"] == kind and r.get("front_share", 0) == front]
                med.append(statistics.median(sel) if sel else float("nan"))
            b.plot(sizes, med, style, marker="o", color=colour,
                   label=f"{kind}, " + ("front 0.5" if front else "sampling only"))
    a.set_xscale("log")
    a.set_yscale("log")
    a.set_xlabel("first plan's duration, s")
    a.set_ylabel("time to the first plan, s (preparation included)")
    a.legend(fontsize=7)
    b.set_yscale("log")
    b.set_xlabel("warehouse side, m")
    b.set_ylabel("median time to the first plan, s")
    b.legend(fontsize=7, handlelength=3.5)
    systems = ", ".join(sorted({r["system"] for r in runs}))
    fig.suptitle(f"DIRT-RoGuE in generated warehouses ({systems}, pose controller)")
    fig.tight_layout()
    fig.savefig(figure, dpi=120)
    print(f"wrote {figure}", file=sys.stderr)
    if roadmap_figure:
        plot_roadmaps(out, runs, sizes, systems, roadmap_figure)
    sys.exit(1 if bad else 0)


def plot_roadmaps(out, runs, sizes, systems, figure):
    """Six panels against the warehouse's side, dense and sparse side by side (eight with MPI)."""
    panels = [("milestones (dotted) and edges", lambda i, sel: i[1], "count"),
              ("build, 2 threads", lambda i, sel: i[2], "s"),
              ("file", lambda i, sel: i[4], "MB"),
              ("peak memory of the build", lambda i, sel: i[3], "MB"),
              ("load", lambda i, sel: statistics.median(r["load_seconds"] for r in sel), "s"),
              ("query preparation",
               lambda i, sel: statistics.median(r["query_connection"]["seconds"] for r in sel),
               "s")]
    mpi_csv = os.path.join(out, "mpi.csv")  # tools/run_scale_mpi.sh, when it was run
    mpi = list(csv.DictReader(open(mpi_csv))) if os.path.exists(mpi_csv) else []
    fig, axes = plt.subplots(2, 4 if mpi else 3, figsize=(16 if mpi else 12, 6.5))
    if mpi:
        plot_mpi(mpi, axes[0][3], axes[1][3])
    for (title, value, unit), ax in zip(panels, [a for row in axes for a in row[:3]]):
        for kind, style in (("dense", "--"), ("sparse", "-")):
            ys = []
            for size in sizes:
                sel = [r for r in runs if r["size"] == size and r["roadmap"] == kind]
                ys.append(value(build_info(out, size, kind), sel))
            ax.plot(sizes, ys, style, marker="o", color="tab:gray" if kind == "dense" else "k",
                    label=kind)
        if title.startswith("milestones"):  # the same for both roadmaps
            ax.plot(sizes, [build_info(out, size, "dense")[0] for size in sizes], ":", marker="s",
                    color="k", label="milestones")
        ax.set_yscale("log")
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("warehouse side, m")
        ax.set_ylabel(unit)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, handlelength=3.5)
    fig.suptitle(f"Roadmaps of generated warehouses ({systems}, pose controller; sparse: stretch 1.5)")
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    print(f"wrote {figure}", file=sys.stderr)


def plot_mpi(rows, wall_ax, speedup_ax):
    """The dense roadmap's build on 1 thread, 2 threads and 2 MPI ranks, and the speed-ups."""
    sizes = [int(r["size"]) for r in rows]
    arms = (("threads1_s", "1 thread", ":"), ("threads2_s", "2 threads", "--"),
            ("ranks2_s", "2 MPI ranks x 1 thread", "-"))
    for key, label, style in arms:
        wall_ax.plot(sizes, [float(r[key]) for r in rows], style, marker="o", color="k",
                     label=label)
        if key != "threads1_s":
            speedup_ax.plot(sizes, [float(r["threads1_s"]) / float(r[key]) for r in rows], style,
                            marker="o", color="k", label=label)
    wall_ax.set_yscale("log")
    wall_ax.set_title("dense build: threads and MPI ranks", fontsize=10)
    wall_ax.set_ylabel("s")
    speedup_ax.set_title("speed-up over 1 thread", fontsize=10)
    speedup_ax.set_ylim(0, 2.2)
    speedup_ax.axhline(2, color="tab:gray", lw=0.8)
    for ax in (wall_ax, speedup_ax):
        ax.set_xlabel("warehouse side, m")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, handlelength=3.5)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
