#!/usr/bin/env python3
"""Summary of `rogue plan --json` runs (one JSON object per line), per planner-expansion pair:
success rate, median time to first solution (a failed run counts as the whole budget), median
final cost of the solved runs, median dynamics steps to the first solution.

    tools/python.sh tools/summarize_runs.py out/narrow_treaded.jsonl 10
"""
import collections
import os
import statistics
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_record  # noqa: E402  (the records, read through their schema)


def main(path, budget):
    runs = collections.defaultdict(list)
    try:
        records = run_record.load_jsonl([path])
    except run_record.RecordError as e:
        sys.exit(f"summarize_runs: {e}")
    for r in records:
        runs[(r["planner"], r["expansion"] + (
            f" ({r['controller']})" if r["controller"] not in ("none", "pose") else ""))].append(r)
    print(f"| planner | runs | solved | valid | median first [s] | median cost [s] | "
          f"median steps to first |")
    print("|---|---|---|---|---|---|---|")
    for (planner, expansion), rs in sorted(runs.items()):
        solved = [r for r in rs if r["solved"]]
        invalid = [r for r in solved if not r["valid"]]
        first = [r["time_to_first"] if r["solved"] else budget for r in rs]
        steps = [r["anytime"][0]["dynamics_steps"] for r in solved]
        cost = [r["cost"] for r in solved]
        print(f"| {planner}-{expansion} | {len(rs)} | {100 * len(solved) / len(rs):.0f}% | "
              f"{len(solved) - len(invalid)}/{len(solved)} | {statistics.median(first):.3f} | "
              f"{statistics.median(cost) if cost else float('nan'):.1f} | "
              f"{int(statistics.median(steps)) if steps else '-'} |")
        if invalid:
            print(f"BUG: {len(invalid)} plans of {planner}-{expansion} failed re-propagation",
                  file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) > 2 else 10.0)
