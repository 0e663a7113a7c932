"""Writes a copy of a planar scenario with one more box obstacle (a rack put down, say), for
measuring `rogue roadmap update` against a fresh build. Refuses a box that would cover a query's
start or goal position.

    tools/python.sh tools/add_box.py SCENARIO CX CY W H OUT
    tools/python.sh tools/add_box.py warehouse_200.yaml 100 100 8 1.1 warehouse_200_rack.yaml
"""
import sys

import yaml


def main(source, cx, cy, w, h, out):
    cx, cy, w, h = float(cx), float(cy), float(w), float(h)
    sc = yaml.safe_load(open(source))
    queries = list(sc.get("queries") or []) + list(sc.get("robots") or [])
    for q in queries:
        for key in ("start", "goal"):
            if key not in q:  # a robot entry without its own query
                continue
            x, y = q[key][0], q[key][1]
            if abs(x - cx) <= w / 2 + 1 and abs(y - cy) <= h / 2 + 1:
                sys.exit(f"add_box: the box comes within 1 m of a query's {key} ({x}, {y})")
    sc["environment"].setdefault("obstacles", []).append(
        {"type": "box", "center": [cx, cy], "size": [w, h]})
    with open(out, "w") as f:
        yaml.safe_dump(sc, f, sort_keys=False, default_flow_style=None)
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    if len(sys.argv) != 7:
        sys.exit(__doc__)
    main(*sys.argv[1:])
