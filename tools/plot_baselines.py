#!/usr/bin/env python3
"""Draws the learned baselines' learning curves (`rogue baseline ... --out W` writes W.curve.csv):
success on the scene's queries of the deterministic policy (solid) and of the last 100 training
episodes (dotted) against training engine calls, one panel per scene, with RoGuE's offline
engine calls as a vertical line and the empty-world controller alone (`rogue baseline controller
--records R.jsonl`: no training) as a horizontal line when given.

    tools/python.sh tools/plot_baselines.py OUT.png SCENE:CURVE.csv=label [...]
        [--rogue SCENE=CALLS ...] [--alone SCENE=RECORDS.jsonl ...]
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "engine_steps" not in rows[0]:
        sys.exit(f"{path}: no rows with an engine_steps column (not written by rogue baseline?)")
    return ([float(r["engine_steps"]) for r in rows], [100 * float(r["eval_success"]) for r in rows],
            [100 * float(r["train_success"]) for r in rows])


def reached_percent(path):
    """Share of a baseline's records (one per query) that reached their goal with a valid plan."""
    with open(path) as f:
        records = [json.loads(line) for line in f if line.strip()]
    if not records:
        sys.exit(f"{path}: no run records")
    return 100 * sum(bool(r.get("solved")) and bool(r.get("valid")) for r in records) / len(records)


def main(argv):
    args = argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    out, rogue, alone, curves = args[0], {}, {}, {}
    i = 1
    while i < len(args):
        if args[i] in ("--rogue", "--alone"):
            if i + 1 == len(args):
                sys.exit(f"{args[i]}: expected SCENE=VALUE after it")
            scene, _, value = args[i + 1].partition("=")
            if args[i] == "--rogue":
                rogue[scene] = float(value)
            else:
                alone[scene] = reached_percent(value)
            i += 2
            continue
        scene, _, rest = args[i].partition(":")
        path, _, label = rest.partition("=")
        curves.setdefault(scene, []).append((path, label or os.path.basename(path)))
        i += 1
    scenes = list(curves)
    fig, axes = plt.subplots(1, len(scenes), figsize=(5.5 * len(scenes), 4), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        for path, label in curves[scene]:
            x, y, train = read(path)
            line = ax.plot([v / 1e6 for v in x], y, marker=".", label=f"{label}: the queries")[0]
            ax.plot([v / 1e6 for v in x], train, ":", color=line.get_color(),
                    label=f"{label}: last 100 training episodes")
        if scene in rogue:
            ax.axvline(rogue[scene] / 1e6, color="k", ls="--", lw=1, label="RoGuE offline")
        if scene in alone:
            ax.axhline(alone[scene], color="0.4", ls="-.", lw=1,
                       label="empty-world controller alone")
        ax.set_title(scene)
        ax.set_xlabel("training engine calls [M]")
        ax.set_ylabel("reached [%]")
        ax.set_ylim(-3, 103)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
