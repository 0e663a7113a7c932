#!/usr/bin/env python3
"""Self-check of tools/plot_suite.py on small hand-written JSONL files; exit 0 when all pass.

    tools/python.sh tools/test_plot_suite.py
"""
import importlib.util
import json
import math
import os
import re
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # no tools/__pycache__ from importing plot_suite
HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "plot_suite.py")
spec = importlib.util.spec_from_file_location("plot_suite", SCRIPT)
ps = importlib.util.module_from_spec(spec)
spec.loader.exec_module(ps)


def run_line(planner="dirt", expansion="rogue", controller="pose", query=0, seed=1, anytime=(),
             valid=True, seconds=10.003, scenario="toy", system="treaded", **extra):
    """One run as `rogue plan --json` writes it; anytime = [(seconds, cost), ...]."""
    anytime = [{"seconds": s, "cost": c, "dynamics_steps": 100 * (i + 1), "iterations": 10 * (i + 1)}
               for i, (s, c) in enumerate(anytime)]
    solved = bool(anytime)
    r = {"scenario": scenario, "system": system, "planner": planner, "expansion": expansion,
         "controller": controller, "query": query, "seed": seed, "solved": solved,
         "valid": valid if solved else False, "approximate": False,
         "validation": "ok" if valid else "end state differs from the tree's",
         "cost": anytime[-1]["cost"] if solved else None,
         "time_to_first": anytime[0]["seconds"] if solved else None,
         "seconds": seconds, "iterations": 1000, "dynamics_steps": 5000 + seed,
         "controller_calls": 0 if expansion == "random" else 70 + seed,
         "goal_test": "||p - p_goal|| < 0.5 m (heading ignored)", "goal_distance": 0.1,
         "nodes": 100, "nodes_alive": 90}
    if anytime:
        r["anytime"] = anytime  # the CLI leaves the field out of a run that found nothing
    r.update(extra)
    return r


def write_jsonl(path, runs, extra_lines=()):
    with open(path, "w") as f:
        for r in runs:
            f.write(json.dumps(r) + "\n")
        for line in extra_lines:
            f.write(line + "\n")


def cli(*args):
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def close(a, b):
    return abs(a - b) < 1e-9


def summary_rows(path):
    """{label: [cells]} of summary.md's table rows."""
    rows = {}
    for line in open(path):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("| ") and cells[0] not in ("planner",) and not cells[0].startswith("-"):
            rows[cells[0]] = cells
    return rows


def test_metrics(tmp):
    # DIRT-RoGuE: two runs of query 0 (costs 10 and 25 -> 20 -> 15) and one of query 1.
    # RRT-Random: one run of query 0 solved at 1.2 s with cost 40; one of query 1 unsolved.
    runs = [
        run_line(query=0, seed=1, anytime=[(0.2, 10.0)]),
        run_line(query=0, seed=2, anytime=[(0.3, 25.0), (0.8, 20.0), (1.7, 15.0)]),
        run_line(query=1, seed=1, anytime=[(0.1, 8.0), (2.0, 4.0)]),
        run_line("rrt", "random", "none", query=0, seed=1, anytime=[(1.2, 40.0)]),
        run_line("rrt", "random", "none", query=1, seed=1),
    ]
    path = os.path.join(tmp, "toy.jsonl")
    write_jsonl(path, runs)
    out = os.path.join(tmp, "out")
    rc, so, se = cli("--out", out, "--budget", "2", path)
    assert rc == 0, (rc, so, se)
    for name in ("toy_treaded_success.png", "toy_treaded_cost.png", "summary.md"):
        p = os.path.join(out, name)
        assert os.path.getsize(p) > 0, p
    assert sorted(os.listdir(out)) == ["summary.md", "toy_treaded_cost.png",
                                       "toy_treaded_success.png"], os.listdir(out)  # no temp files
    with open(os.path.join(out, "toy_treaded_success.png"), "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"

    # The same arithmetic through the module: best known 10 (query 0) and 4 (query 1).
    loaded = ps.load_runs([path])
    ps.assign_budgets(loaded, 2.0, lambda m: None)
    best = {0: 10.0, 1: 4.0}
    times = ps.sample_times(2.0)
    assert times == [0.5, 1.0, 1.5, 2.0], times
    dirt = [r for r in loaded if r["planner"] == "dirt"]
    s = ps.group_stats(dirt, best, times)
    # t=0.5: 10/10, 25/10, 8/4 -> (1 + 2.5 + 2) / 3; t=1: (1 + 2 + 2) / 3;
    # t=1.5 same; t=2: (1 + 1.5 + 1) / 3 (15 found at 1.7 s, 4 at 2.0 s: "<= t" counts).
    expect = [(1 + 2.5 + 2) / 3, (1 + 2 + 2) / 3, (1 + 2 + 2) / 3, (1 + 1.5 + 1) / 3]
    assert all(close(a, b) for a, b in zip(s["cost"], expect)), (s["cost"], expect)
    assert s["success"] == [100.0] * 4, s["success"]
    # The band: the interquartile range of the normalised costs; at t=2 they are 1, 1.5, 1.
    assert close(s["cost_low"][3], 1.0) and close(s["cost_high"][3], 1.25), s["cost_high"]
    assert close(s["ttf"], 0.2) and close(s["final_cost"], 10.0)
    # The brief's example: two runs of one query, costs 10 and 20 at t = 1, best 10 -> 1.5.
    s0 = ps.group_stats([r for r in dirt if r["query"] == 0], best, [1.0])
    assert close(s0["cost"][0], 1.5), s0["cost"]

    rrt = [r for r in loaded if r["planner"] == "rrt"]
    s = ps.group_stats(rrt, best, times)
    assert s["success"] == [0.0, 0.0, 50.0, 50.0], s["success"]
    assert math.isnan(s["cost"][0]) and math.isnan(s["cost"][1]), s["cost"]
    assert close(s["cost"][2], 4.0) and close(s["cost"][3], 4.0), s["cost"]  # 40 / 10
    assert close(s["ttf"], (1.2 + 2.0) / 2), s["ttf"]  # the unsolved run counts as the budget

    rows = summary_rows(os.path.join(out, "summary.md"))
    assert set(rows) == {"DIRT-RoGuE", "RRT-Random"}, rows
    d = rows["DIRT-RoGuE"]
    assert d[1:7] == ["3", "100.0", "3/3", "0.200", "10.0", f"{(1 + 1.5 + 1) / 3:.3f}"], d
    r = rows["RRT-Random"]
    assert r[1:7] == ["2", "50.0", "1/1", "1.600", "40.0", "4.000"], r
    assert r[8] == "0", r  # controller calls of Random
    text = open(os.path.join(out, "summary.md")).read()
    assert "toy.jsonl" in text and "5 runs" in text, text[:200]
    assert "2 queries x 2 seeds, budget 2 s" in text, text


def test_best_across_planners_and_files(tmp):
    # The best known cost comes from any planner in any input file.
    a = os.path.join(tmp, "a.jsonl")
    b = os.path.join(tmp, "b.jsonl")
    write_jsonl(a, [run_line("rrt", "rlg", query=3, anytime=[(0.4, 30.0)])])
    write_jsonl(b, [run_line("dirt", "rlg", query=3, anytime=[(0.4, 12.0)])])
    out = os.path.join(tmp, "out2")
    rc, so, se = cli("--out", out, a, b)
    assert rc == 0, (rc, so, se)
    rows = summary_rows(os.path.join(out, "summary.md"))
    assert rows["RRT-RLG"][6] == "2.500" and rows["DIRT-RLG"][6] == "1.000", rows


def test_invalid_plan(tmp):
    # solved && !valid: a BUG line, exit 3 after writing outputs, a failure in the metrics, and
    # its (too good) cost is not the best known one.
    runs = [run_line(query=0, seed=1, anytime=[(0.2, 10.0)]),
            run_line(query=0, seed=2, anytime=[(0.1, 1.0)], valid=False),
            run_line("rrt", "rogue", query=0, seed=1, anytime=[(0.3, 20.0)])]
    path = os.path.join(tmp, "bug.jsonl")
    write_jsonl(path, runs)
    out = os.path.join(tmp, "out3")
    rc, so, se = cli("--out", out, "--budget", "1", path)
    assert rc == 3, (rc, so, se)
    bug = [l for l in se.splitlines() if l.startswith("BUG: plan failed re-propagation:")]
    assert len(bug) == 1, se
    for part in ("scenario=toy", "system=treaded", "planner=dirt", "expansion=rogue", "query=0",
                 "seed=2"):
        assert part in bug[0], bug[0]
    rows = summary_rows(os.path.join(out, "summary.md"))
    d = rows["DIRT-RoGuE"]
    assert d[1:7] == ["2", "50.0", "1/2", "0.600", "10.0", "1.000"], d  # ttf: median(0.2, 1)
    assert rows["RRT-RoGuE"][6] == "2.000", rows  # 20 / 10, not 20 / 1
    assert os.path.exists(os.path.join(out, "toy_treaded_cost.png"))


def test_learned_labels_and_budget_inference(tmp):
    runs = [run_line("dirt", "rogue", "learned", anytime=[(0.2, 10.0)], seconds=10.42),
            run_line("dirt", "rogue", "pose", anytime=[(0.2, 11.0)], seconds=10.01),
            run_line("rrt", "random", "none", anytime=[(0.2, 11.0)], seconds=10.0)]
    for r in runs[1:]:
        del r["controller"]  # older files: pose for rogue, none for random
    path = os.path.join(tmp, "old.jsonl")
    write_jsonl(path, runs)
    out = os.path.join(tmp, "out4")
    rc, so, se = cli("--out", out, path)
    assert rc == 0, (rc, so, se)
    assert "using 10 s" in se, se
    text = open(os.path.join(out, "summary.md")).read()
    assert "budget 10 s" in text, text
    assert set(summary_rows(os.path.join(out, "summary.md"))) == {
        "DIRT-RoGuE", "DIRT-RoGuE (learned)", "RRT-Random"}
    # A "budget" field wins over --budget and over inference.
    runs = [run_line(anytime=[(0.2, 10.0)], seconds=3.0, budget=3.0)]
    write_jsonl(path, runs)
    rc, so, se = cli("--out", out, "--budget", "7", path)
    assert rc == 0 and "budget 3 s" in open(os.path.join(out, "summary.md")).read(), (rc, se)
    assert ps.infer_budget(10.0000001) == 10 and ps.infer_budget(10.417) == 10
    assert ps.infer_budget(5.7) == 6 and ps.infer_budget(0.2) == 1
    assert ps.sample_times(1.25) == [0.5, 1.0, 1.25]
    # The figures' grid: from 1 ms, the table's samples included, ending on the budget.
    grid = ps.plot_times(2.0)
    assert grid[0] == 1e-3 and grid[-1] == 2.0 and grid == sorted(grid), grid
    assert {0.5, 1.0, 1.5} <= set(grid) and len(grid) == len(set(grid)), grid
    labels = ps.make_labels([("dirt", "rogue", "learned:a/x.policy"),
                             ("dirt", "rogue", "learned:b/y.policy"), ("rrt", "rlg", "learned")])
    assert labels[("rrt", "rlg", "learned")] == "RRT-RLG (learned)", labels
    assert labels[("dirt", "rogue", "learned:a/x.policy")] == "DIRT-RoGuE (learned:x.policy)", labels


def test_bad_input(tmp):
    missing = os.path.join(tmp, "nope.jsonl")
    rc, so, se = cli("--out", os.path.join(tmp, "out5"), missing)
    assert rc == 2 and missing in se and "no such file" in se, (rc, se)
    path = os.path.join(tmp, "broken.jsonl")
    write_jsonl(path, [run_line(anytime=[(0.2, 10.0)])], ["", '{"scenario": "toy", "system":'])
    rc, so, se = cli("--out", os.path.join(tmp, "out5"), path)
    assert rc == 2 and re.search(re.escape(path) + r":3: malformed JSON", se), (rc, se)
    bad = run_line(anytime=[(0.2, 10.0)])
    del bad["seed"]
    write_jsonl(path, [bad])
    rc, so, se = cli("--out", os.path.join(tmp, "out5"), path)
    assert rc == 2 and f"{path}:1: field 'seed'" in se, (rc, se)
    assert not os.path.exists(os.path.join(tmp, "out5", "summary.md"))


def main():
    tests = [test_metrics, test_best_across_planners_and_files, test_invalid_plan,
             test_learned_labels_and_budget_inference, test_bad_input]
    with tempfile.TemporaryDirectory(prefix="test_plot_suite.") as tmp:
        for t in tests:
            t(tmp)
            print(f"ok {t.__name__}")
    print(f"test_plot_suite: {len(tests)} tests passed")


if __name__ == "__main__":
    main()
