#!/usr/bin/env python3
"""Picture of a scenario file: the world, its boxes, and each query as an arrow start -> goal.

    tools/python.sh tools/plot_scenario.py examples/scenarios/indoor.yaml docs/figures/scenario_indoor.png

Starts and goals are drawn as the treaded vehicle's 0.9 x 0.6 m body at the query heading (start
filled, goal outlined), with the query number next to the start. Obstacles no larger than 1 m
(crates) are brown, the others (walls, shelves) grey.
"""
import math
import os
import sys

import matplotlib
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon, Rectangle  # noqa: E402

BODY_LENGTH, BODY_WIDTH = 0.9, 0.6  # the treaded vehicle


def body(x, y, heading):
    """Corners of the vehicle's rectangle at (x, y, heading)."""
    c, s = math.cos(heading), math.sin(heading)
    hl, hw = BODY_LENGTH / 2, BODY_WIDTH / 2
    return [(x + c * a - s * b, y + s * a + c * b)
            for a, b in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw))]


def main(src, dst):
    with open(src) as f:
        sc = yaml.safe_load(f)
    env = sc["environment"]
    (x0, y0), (x1, y1) = env["min"], env["max"]
    queries = sc.get("queries") or [sc["robots"][0]]
    name = sc.get("name", os.path.splitext(os.path.basename(src))[0])

    width = 9.0
    fig, ax = plt.subplots(figsize=(width, width * (y1 - y0) / (x1 - x0) + 0.8))
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="black", linewidth=2))
    for o in env.get("obstacles") or []:
        (cx, cy), (w, h) = o["center"], o["size"]
        small = max(w, h) <= 1.0  # crates and the like, in brown; walls and shelves in grey
        ax.add_patch(Rectangle((cx - w / 2, cy - h / 2), w, h,
                               facecolor="#a0703a" if small else "#555555",
                               edgecolor="#333333", linewidth=0.5))

    # tab10 without its grey and brown, which the obstacles use
    colours = [plt.get_cmap("tab10")(k) for k in (0, 1, 2, 3, 4, 6, 8, 9)]
    for i, q in enumerate(queries):
        colour = colours[i % len(colours)]
        (sx, sy, sh), (gx, gy, gh) = q["start"][:3], q["goal"][:3]
        ax.add_patch(Polygon(body(sx, sy, sh), closed=True, facecolor=colour, edgecolor=colour,
                             alpha=0.9))
        ax.add_patch(Polygon(body(gx, gy, gh), closed=True, fill=False, edgecolor=colour,
                             linewidth=1.5))
        ax.annotate("", xy=(gx, gy), xytext=(sx, sy),
                    arrowprops=dict(arrowstyle="-|>", color=colour, linewidth=1.2,
                                    linestyle=(0, (4, 2)), shrinkA=4, shrinkB=4, alpha=0.8))
        ax.text(sx + 0.35, sy + 0.35, str(i), color=colour, fontsize=10, fontweight="bold")

    ax.set_xlim(x0 - 0.3, x1 + 0.3)
    ax.set_ylim(y0 - 0.3, y1 + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{name}: {len(env.get('obstacles') or [])} boxes, {len(queries)} queries "
                 "(start filled, goal outlined; dashed arrows are not paths)", fontsize=10)
    ax.grid(True, linewidth=0.3, alpha=0.5)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
