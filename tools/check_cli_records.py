#!/usr/bin/env python3
"""Runs the `rogue plan` commands of tests/cli/records/runs.txt and compares each run's record
with the one stored beside it, field by field, leaving out wall-clock times (seconds,
time_to_first, wavefront_seconds, anytime[].seconds). Each run is capped by iterations, so everything else is
exact: a difference means the CLI's results changed.

usage: check_cli_records.py ROGUE_BINARY [--update]
"""
import json
import pathlib
import subprocess
import sys

RECORDS = pathlib.Path(__file__).resolve().parent.parent / "tests" / "cli" / "records"
TIMES = {"seconds", "time_to_first", "wavefront_seconds"}


def comparable(value):
    """The record without its wall-clock fields, at any depth."""
    if isinstance(value, dict):
        return {k: comparable(v) for k, v in value.items() if k not in TIMES}
    if isinstance(value, list):
        return [comparable(v) for v in value]
    return value


def differences(want, got, path=""):
    """Where got differs from want; fields got has and want lacks (added since) are fine."""
    if isinstance(want, dict) and isinstance(got, dict):
        out = []
        for k in want:
            out += differences(want[k], got.get(k), f"{path}.{k}" if path else k)
        return out
    if isinstance(want, list) and isinstance(got, list) and len(want) == len(got):
        out = []
        for i, (w, g) in enumerate(zip(want, got)):
            out += differences(w, g, f"{path}[{i}]")
        return out
    return [] if want == got else [(path, want, got)]


def main():
    binary, update = sys.argv[1], "--update" in sys.argv[2:]
    failures = 0
    for line in (RECORDS / "runs.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        name, args = (part.strip() for part in line.split("|", 1))
        run = subprocess.run([binary, "plan", *args.split(), "--json"], capture_output=True,
                             text=True)
        if run.returncode != 0:
            print(f"{name}: rogue plan failed ({run.returncode}): {run.stderr.strip()}")
            failures += 1
            continue
        got = json.loads(run.stdout)
        path = RECORDS / f"{name}.json"
        if update:
            path.write_text(json.dumps(got, sort_keys=True) + "\n")
            print(f"{name}: stored")
            continue
        diff = differences(comparable(json.loads(path.read_text())), comparable(got))
        if diff:
            failures += 1
            for where, want, now in diff:
                print(f"{name}: {where}: stored {want!r}, now {now!r}")
        else:
            print(f"{name}: same record")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
