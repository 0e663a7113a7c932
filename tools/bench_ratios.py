#!/usr/bin/env python3
"""Google Benchmark JSON as a Markdown table: each benchmark family (the name before the first
"/") with its CPU time per iteration (CPU time is less disturbed by other load on the machine),
its ratio to the family's first row (the baseline of the same run), and, for benchmarks that
count items (boxes built or loaded), the time per item.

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
    print("| benchmark | argument | time | ratio to the first | per item |")
    print("|---|---:|---:|---:|---:|")
    first = {}
    for b in runs:
        family, _, arg = b["name"].partition("/")
        t = b["cpu_time"] * UNIT[b["time_unit"]]
        base = first.setdefault(family, t)
        per_item = human(1.0 / b["items_per_second"]) if "items_per_second" in b else ""
        print(f"| {family} | {arg} | {human(t)} | {t / base:.2f} | {per_item} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
