#!/usr/bin/env python3
"""Before/after for Google Benchmark programs: runs the same benchmark binary of two builds in
turns (before, after, before, after, ...) in one script, so both see the same machine state, and
prints a Markdown table of median times and the after/before ratio per benchmark.

usage: compare_benchmarks.py BEFORE_BIN_DIR AFTER_BIN_DIR PROGRAM [--rounds N] [--filter REGEX]
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys


def run(binary, regex):
    args = [str(binary), "--benchmark_format=json"]
    if regex:
        args.append(f"--benchmark_filter={regex}")
    out = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    return {b["name"]: b["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
            for b in json.loads(out)["benchmarks"] if b.get("run_type", "iteration") == "iteration"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("program")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--filter", default="")
    a = ap.parse_args()
    times = {"before": {}, "after": {}}
    for r in range(a.rounds):
        for side, d in (("before", a.before), ("after", a.after)):
            print(f"round {r + 1}/{a.rounds}: {side}", file=sys.stderr)
            for name, t in run(pathlib.Path(d) / a.program, a.filter).items():
                times[side].setdefault(name, []).append(t)
    print("| benchmark | before | after | after / before |\n|---|---|---|---|")
    for name in times["before"]:
        if name not in times["after"]:
            continue
        b = statistics.median(times["before"][name])
        f = statistics.median(times["after"][name])
        unit = min((u for u in ((1e-9, "ns"), (1e-6, "us"), (1e-3, "ms"), (1.0, "s")) if b >= u[0]),
                   key=lambda u: -u[0], default=(1e-9, "ns"))
        print(f"| {name} | {b / unit[0]:.3g} {unit[1]} | {f / unit[0]:.3g} {unit[1]} | {f / b:.2f} |")


if __name__ == "__main__":
    main()
