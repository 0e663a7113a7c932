#!/usr/bin/env python3
"""Google Benchmark JSON as a Markdown table: each benchmark family (the name before the first
"/") with its CPU time per iteration (robust to other load on the machine) and its ratio to the family's first row (the baseline of the
same run).

    build/bin/bench_collision --benchmark_format=json > collision.json
    tools/python.sh tools/bench_ratios.py collision.json
"""
import json
import sys

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def human(seconds):
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


def main(path):
    with open(path) as f:
        runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
    print("| benchmark | argument | time | ratio to the first |")
    print("|---|---:|---:|---:|")
    first = {}
    for b in runs:
        family, _, arg = b["name"].partition("/")
        t = b["cpu_time"] * UNIT[b["time_unit"]]
        base = first.setdefault(family, t)
        print(f"| {family} | {arg} | {human(t)} | {t / base:.2f} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
