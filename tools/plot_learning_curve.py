#!/usr/bin/env python3
"""Draws learning curves written by `rogue train` (<out>.curve.csv) as one PNG.

    tools/python.sh tools/plot_learning_curve.py OUT.png CURVE.csv[=label] [CURVE.csv[=label] ...]

Top: success rate of the deterministic policy on the fixed evaluation goals (solid) and of the
last 100 training episodes (dotted) against environment decisions. Bottom: critic loss and the
entropy temperature alpha.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f)]
    col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
    return {k: col(k) for k in rows[0].keys()} if rows else None


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, specs = argv[1], argv[2:]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for spec in specs:
        path, _, label = spec.partition("=")
        label = label or os.path.basename(path).split(".")[0]
        c = read(path)
        if c is None:
            sys.exit(f"{path}: no rows")
        line = top.plot(c["decisions"], [100 * v for v in c["eval_success"]], label=f"{label} (eval)")[0]
        top.plot(c["decisions"], [100 * v for v in c["train_success"]], ":", color=line.get_color(),
                 label=f"{label} (training episodes)")
        bottom.plot(c["decisions"], c["critic_loss"], color=line.get_color(), label=f"{label} Q loss")
        bottom.plot(c["decisions"], c["alpha"], "--", color=line.get_color(), label=f"{label} alpha")
    top.set_ylabel("goals reached [%]")
    top.set_ylim(0, 100)
    top.grid(alpha=0.3)
    top.legend(fontsize=8)
    bottom.set_yscale("log")
    bottom.set_xlabel("environment decisions (controller queries)")
    bottom.grid(alpha=0.3)
    bottom.legend(fontsize=8)
    fig.tight_layout()
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
