"""Tiles a planar scenario k x k into one larger world, for measurements against world area.

The tiles sit side by side (tile (i, j) shifted by (i w, j h), w x h the scenario's world), their
obstacles copied; the world bounds stop being walls between tiles, so the robot crosses from tile
to tile wherever the tiles' own borders were free. Two queries: 0 from the first tile's query-0
start to the last tile's query-0 goal (far apart), 1 the first tile's query 0 (near).

    tools/python.sh tools/tile_scenario.py examples/scenarios/narrow.yaml 4 out/scale/tiled_4.yaml
"""
import sys

import yaml


def main(source, k, out):
    sc = yaml.safe_load(open(source))
    env = sc["environment"]
    (x0, y0), (x1, y1) = env["min"], env["max"]
    w, h = x1 - x0, y1 - y0
    obstacles = []
    for i in range(k):
        for j in range(k):
            for o in env.get("obstacles", []):
                c = o["center"]
                obstacles.append({"type": o["type"], "center": [c[0] + i * w, c[1] + j * h],
                                  "size": list(o["size"])})
    q = sc["queries"][0] if sc.get("queries") else sc["robots"][0]
    far_goal = [q["goal"][0] + (k - 1) * w, q["goal"][1] + (k - 1) * h] + list(q["goal"][2:])
    robot = dict(sc["robots"][0])
    robot["start"], robot["goal"] = list(q["start"]), far_goal
    tiled = {
        "name": f"{sc['name']}_tiled_{k}",
        "environment": {"min": [x0, y0], "max": [x0 + k * w, y0 + k * h], "obstacles": obstacles},
        "robots": [robot],
        "eps": sc.get("eps", 0.5),
        "queries": [{"start": list(q["start"]), "goal": far_goal},
                    {"start": list(q["start"]), "goal": list(q["goal"])}],
    }
    with open(out, "w") as f:
        f.write(f"# {source} tiled {k} x {k} by tools/tile_scenario.py\n")
        yaml.safe_dump(tiled, f, default_flow_style=None, sort_keys=False)
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: tile_scenario.py SCENARIO.yaml K OUT.yaml")
    main(sys.argv[1], int(sys.argv[2]), sys.argv[3])
