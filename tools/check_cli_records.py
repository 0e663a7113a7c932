#!/usr/bin/env python3
"""Runs the `rogue plan` commands of tests/cli/records/runs.txt and compares each run's record
with the one stored beside it, field by field, leaving out wall-clock times (seconds,
time_to_first, anytime[].seconds). Each run is capped by iterations, so everything else is
exact: a difference means the CLI's results changed.

usage: check_cli_records.py ROGUE_BINARY [--update]
"""
import json
import pathlib
import subprocess
import sys

RECORDS = pathlib.Path(__file__).resolve().parent.parent / "tests" / "cli" / "records"
TIMES = {"seconds", "time_to_first"}


def comparable(record):
    out = {k: v for k, v in record.items() if k not in TIMES}
    if "anytime" in out:
        out["anytime"] = [{k: v for k, v in a.items() if k != "seconds"} for a in out["anytime"]]
    return out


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
        want = comparable(json.loads(path.read_text()))
        got = comparable(got)
        # Fields added since the record was stored are allowed; every stored one must match.
        diff = sorted(k for k in want if want[k] != got.get(k))
        if diff:
            failures += 1
            for k in diff:
                print(f"{name}: {k}: stored {want.get(k)!r}, now {got.get(k)!r}")
        else:
            print(f"{name}: same record")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
