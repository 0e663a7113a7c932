#!/usr/bin/env python3
"""Draws the library's layers (tools/check_layers.py's list, lowest at the bottom) with the
targets that carry them, as an SVG: docs/figures/architecture.svg.

usage: draw_layers.py [OUT.svg]
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from check_layers import LAYERS  # noqa: E402

WHAT = {
    "version.hpp": "the version number",
    "base": "dependency-free helpers: random, finite checks, angles, fingerprints, binary files",
    "concepts": "every role concept, one file each; archetypes.hpp",
    "spaces": "configuration and state metrics",
    "nn": "nearest neighbours: KD-tree, linear scan",
    "problem": "Problem, goal regions, Solution, Budget, PlanPath",
    "environment": "planar and 3-D worlds, collision, site generator, lower bounds",
    "systems": "reference vehicles and Dynobench models",
    "controllers": "pose-reaching laws, MLP policy",
    "propagation": "the propagator (controller rollouts, checked steps), plan replay",
    "roadmap": "Roadmap with Gaps: grid, builder, wavefront, query, file",
    "expansions": "Random, RLG, RoGuE",
    "planners": "tree, RRT, DIRT, compile-time options",
    "improvement": "shortcut, iLQR, trajectory and free-time optimisation",
    "rogue_tree.hpp": "the method: RogueTree over planners, expansions and roadmap",
    "draw": "SVG pictures",
    "learning": "SAC + HER over any System",
    "testing": "the conformance kit for your own System and Controller",
    "rogue.hpp": "umbrella header of rogue::rogue",
    "io": "scenario YAML, Dynobench files, plans, run records",
    "cli": "the command-line program as a library over a robot list",
    "mujoco": "MuJoCo adapter",
    "ompl": "OMPL adapter",
    "mpi": "MPI roadmap builds",
}
TARGET = {"io": "rogue::io", "cli": "rogue::cli", "mujoco": "rogue::mujoco", "ompl": "rogue::ompl",
          "mpi": "rogue::mpi"}
COLOUR = {"rogue::rogue": "#dbe9f6", "rogue::io": "#fde9c9", "rogue::cli": "#f8d5d5",
          "rogue::mujoco": "#e3f1dc", "rogue::ompl": "#e3f1dc", "rogue::mpi": "#e3f1dc"}


def main() -> int:
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else
                       pathlib.Path(__file__).parents[1] / "docs" / "figures" / "architecture.svg")
    row, width, left = 26, 900, 10
    height = row * len(LAYERS) + 60
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'font-family="sans-serif" font-size="13">',
             f'<rect width="{width}" height="{height}" fill="white"/>',
             '<text x="10" y="20" font-size="15">rogue: layers, lowest at the bottom; a header '
             'includes only its own layer and those below</text>']
    for i, name in enumerate(LAYERS):
        y = height - 20 - row * (i + 1)
        target = TARGET.get(name, "rogue::rogue")
        label = f"rogue/{name}" if name.endswith(".hpp") else f"rogue/{name}/"
        parts.append(f'<rect x="{left}" y="{y}" width="{width - 2 * left}" height="{row - 3}" '
                     f'fill="{COLOUR[target]}" stroke="#888"/>')
        parts.append(f'<text x="{left + 8}" y="{y + 17}" font-weight="bold">{label}</text>')
        parts.append(f'<text x="{left + 190}" y="{y + 17}">{WHAT.get(name, "")}</text>')
        parts.append(f'<text x="{width - left - 8}" y="{y + 17}" text-anchor="end" '
                     f'fill="#555">{target}</text>')
    parts.append("</svg>")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(parts) + "\n")
    print(f"draw_layers: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
