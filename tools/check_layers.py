#!/usr/bin/env python3
"""Fails when a header of include/rogue/ includes one of a higher layer.

The layers, lowest first (docs/architecture.md draws them). A header may include headers of its
own layer and of layers below; the test suite runs this on every build (ctest: layers).
Usage: check_layers.py [REPO]   (default: this script's repository)
"""
import pathlib
import re
import sys

# Each entry: a folder of include/rogue/ or a top-level header. Order is the rule.
LAYERS = [
    "version.hpp", "base", "concepts", "spaces", "nn", "problem", "environment", "systems",
    "controllers", "propagation", "roadmap", "expansions", "planners", "improvement",
    "rogue_tree.hpp", "draw", "learning", "testing", "rogue.hpp", "io", "cli",
    "mujoco", "ompl", "mpi",
]
RANK = {name: i for i, name in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]rogue/([^>"]+)[>"]', re.M)
# rogue::rogue needs Eigen and Boost only: the file-format libraries belong to rogue::io (io/) and
# the command-line parser to rogue::cli (cli/); the adapters bring their own.
FORMAT_LIBRARIES = re.compile(r'^\s*#\s*include\s*[<"](yaml-cpp/|nlohmann/|CLI/)', re.M)


def layer_of(relative: str) -> str:
    head = relative.split("/", 1)[0]
    return head


def main() -> int:
    repo = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[1])
    root = repo / "include" / "rogue"
    problems = []
    headers = sorted(root.rglob("*.hpp"))
    for header in headers:
        own = layer_of(header.relative_to(root).as_posix())
        if own not in RANK:
            problems.append(f"{header.relative_to(repo)}: layer '{own}' is not in tools/check_layers.py")
            continue
        for number, line in enumerate(header.read_text().splitlines(), 1):
            if RANK[own] < RANK["io"] and FORMAT_LIBRARIES.match(line):
                problems.append(f"{header.relative_to(repo)}:{number}: '{own}' is part of "
                                f"rogue::rogue and may not include {line.split()[-1]} (rogue::io's)")
            m = INCLUDE.match(line)
            if not m:
                continue
            target = layer_of(m.group(1))
            if target not in RANK:
                problems.append(f"{header.relative_to(repo)}:{number}: includes unknown layer "
                                f"'{target}' (rogue/{m.group(1)})")
            elif RANK[target] > RANK[own]:
                problems.append(f"{header.relative_to(repo)}:{number}: '{own}' includes "
                                f"rogue/{m.group(1)} from the higher layer '{target}'")
    # The umbrella header names every header of rogue::rogue (the layers below io/).
    umbrella = root / "rogue.hpp"
    if umbrella.exists():
        named = set(INCLUDE.findall(umbrella.read_text()))
        for header in headers:
            rel = header.relative_to(root).as_posix()
            if RANK[layer_of(rel)] < RANK["rogue.hpp"] and rel not in named:
                problems.append(f"include/rogue/rogue.hpp does not include rogue/{rel}")
    for p in problems:
        print(p, file=sys.stderr)
    print(f"check_layers: {len(headers)} headers, {len(problems)} upward or unknown includes")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
