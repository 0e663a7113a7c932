#!/usr/bin/env python3
"""Self-check of tools/dynobench_table.py and docs/data/dynobench_published*.csv on a small
hand-written run folder; exit 0 when all pass.

    tools/python.sh tools/test_dynobench_table.py
"""
import csv
import importlib.util
import json
import os
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True  # no tools/__pycache__ from importing dynobench_table
HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "dynobench_table.py")
SCENARIOS = os.path.join(HERE, "..", "examples", "scenarios", "dynobench")
DATA = os.path.join(HERE, "..", "docs", "data")
spec = importlib.util.spec_from_file_location("dynobench_table", SCRIPT)
dt = importlib.util.module_from_spec(spec)
spec.loader.exec_module(dt)


def write_run(out, base, anytime=(), check=None):
    """One record as tools/run_dynobench.sh leaves it; anytime = [(seconds, cost), ...]; check:
    the verdict written to <base>.check (None: no file)."""
    solved = bool(anytime)
    record = {"solved": solved, "time_to_first": anytime[0][0] if solved else None,
              "cost": anytime[-1][1] if solved else None, "seconds": 120.0}
    if solved:
        record["anytime"] = [{"seconds": s, "cost": c} for s, c in anytime]
    with open(os.path.join(out, base + ".json"), "w") as f:
        json.dump(record, f)
    if check is not None:
        with open(os.path.join(out, base + ".check"), "w") as f:
            f.write(f"{base}.yaml on p.yaml query 0 (model m.yaml): {check}\n")


def cli(*args):
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
    assert p.returncode == 0, (p.returncode, p.stderr)
    return p.stdout


def rows(stdout):
    """[header cells], {problem: [cells]} of a printed table."""
    lines = [l for l in stdout.splitlines() if l.startswith("| ")]
    split = [[c.strip() for c in l.strip().strip("|").split("|")] for l in lines]
    return split[0], {cells[1]: cells for cells in split[1:]}


def fake_out(tmp):
    out = os.path.join(tmp, "out")
    os.makedirs(out)
    # quad2d_v0/empty_0: two seeds; the second's plan refused by rogue check.
    write_run(out, "quad2d_v0__empty_0_rogue_seed1", [(0.02, 2.0), (5.0, 1.5), (30.0, 1.1)],
              "feasible")
    write_run(out, "quad2d_v0__empty_0_rogue_seed2", [(0.04, 3.0), (10.0, 1.7)],
              "infeasible\n  goal: distance 0.5 >= 0.03")
    # Another arm of the same problem, not to be mixed in.
    write_run(out, "quad2d_v0__empty_0_rogue_both_seed1", [(9.0, 99.0)], "feasible")
    # car1_v0/kink_0: one seed solved after 20 s, one unsolved.
    write_run(out, "car1_v0__kink_0_rogue_seed1", [(30.0, 40.0)], "feasible")
    write_run(out, "car1_v0__kink_0_rogue_seed2")
    # unicycle2: bugtrap_0 named as run_dynobench.sh named it first, kink_0 the new way.
    write_run(out, "bugtrap_0_rogue_seed1", [(0.4, 40.0), (15.0, 30.0)], "feasible")
    write_run(out, "unicycle2_v0__kink_0_rogue_seed1", [(0.01, 30.0)], "feasible")
    return out


def test_published_csv(tmp):
    problems = dt.load_published()
    assert len(problems) == 43, len(problems)
    for problem, entry in problems.items():
        assert os.path.isfile(os.path.join(SCENARIOS, problem)), problem
        assert list(entry["planners"]) == ["iDb-A*", "SST*", "RRT*+TO"], (problem, entry)
    # The iDb-A* rows (p / t_first / first cost / final cost), a sample.
    for problem, figures in [("unicycle1_v0/bugtrap_0.yaml", (1.0, 0.5, 22.3, 21.0)),
                             ("car1_v0/parallelpark_0.yaml", (1.0, 0.4, 19.7, 4.6)),
                             ("quadrotor_v1/window.yaml", (1.0, 1.7, 2.6, 2.2))]:
        row = problems[problem]["planners"]["iDb-A*"]
        assert tuple(row[k] for k in dt.FIELDS) == figures, (problem, row)
    sst = problems["quadrotor_v0/window.yaml"]["planners"]["SST*"]
    assert sst["p"] == 0.0 and sst["t_first_s"] is None and sst["text"]["cost_final"] == "-"
    # What tools/plot_dynobench_quality.py imports, as it was hard-coded before.
    assert dt.PUBLISHED == {"bugtrap_0": ("bugtrap", 1.2, 25.0, 0.9, 49.4),
                            "kink_0": ("kink", 0.4, 17.7, 1.7, 38.1),
                            "parallelpark_0": ("park", 0.1, 5.8, 0.2, 5.9)}, dt.PUBLISHED
    later = dt.load_published(os.path.join(DATA, "dynobench_published_2024.csv"))
    assert len(later) == 43 and dt.planners_of(later) == [
        "iDb-A*", "iDb-A*-m", "RRT*+TO", "RRT*+TO-m", "SST*"], dt.planners_of(later)
    for path in ("dynobench_published.csv", "dynobench_published_2024.csv"):
        with open(os.path.join(DATA, path)) as f:
            assert f.readline().startswith("# "), path  # the source, named


def test_table(tmp):
    out = fake_out(tmp)
    header, table = rows(cli(out))
    assert header[:5] == ["system", "problem",
                          "iDb-A* p / first [s] / first cost / final cost",
                          "SST* p / first [s] / first cost / final cost",
                          "RRT*+TO p / first [s] / first cost / final cost"], header
    assert list(table) == ["car1_v0/kink_0", "quad2d_v0/empty_0", "bugtrap_0", "kink_0"], table
    q = dict(zip(header, table["quad2d_v0/empty_0"]))
    assert q["system"] == "quad2d_v0"
    assert q["iDb-A* p / first [s] / first cost / final cost"] == "1.0 / 0.1 / 1.1 / 1.0", q
    assert q["SST* p / first [s] / first cost / final cost"] == "0.9 / 0.4 / 2.1 / 1.1", q
    assert q["ours solved"] == "2/2" and q["ours first [s]"] == "0.030", q
    assert q["ours first cost"] == "2.5", q
    assert q["ours cost at 20 s / 120 s"] == "1.6 / 1.4", q
    assert q["ours at 20 s / iDb-A* final"] == "1.60x", q  # 1.6 / 1.0
    assert q["iDb-A* first / ours first"] == "3.33x", q  # 0.1 / 0.03
    assert q["plans accepted by rogue check"] == "1/2", q
    c = dict(zip(header, table["car1_v0/kink_0"]))
    # The failed seed counts as the budget: median of 30 and 120.
    assert c["ours solved"] == "1/2" and c["ours first [s]"] == "75.000", c
    assert c["ours cost at 20 s / 120 s"] == "- / 40.0" and c["ours at 20 s / iDb-A* final"] == "-"
    assert c["iDb-A* first / ours first"] == "0.0213x", c  # 1.6 / 75
    b = dict(zip(header, table["bugtrap_0"]))
    assert b["system"] == "unicycle2_v0" and b["ours cost at 20 s / 120 s"] == "30.0 / 30.0", b
    assert b["ours at 20 s / iDb-A* final"] == "1.20x", b  # 30 / 25.0
    k = dict(zip(header, table["kink_0"]))
    assert k["iDb-A* first / ours first"] == "40x" and k["plans accepted by rogue check"] == "1/1"
    # Another budget and arm.
    header, table = rows(cli(out, "rogue_both", "20"))
    assert list(table) == ["quad2d_v0/empty_0"], table
    assert dict(zip(header, table["quad2d_v0/empty_0"]))["ours cost at 20 s / 20 s"] == \
        "99.0 / 99.0"


def test_times_table(tmp):
    out = os.path.join(tmp, "out")
    header, table = rows(cli(out, "rogue", "120", "1,10,60"))
    assert header == ["system", "problem", "ours first [s]", "ours median cost at 1 / 10 / 60 s",
                      "iDb-A* final (120 s)", "ours at 60 s / iDb-A*", "solved"], header
    assert table["quad2d_v0/empty_0"][2:] == ["0.030", "2.5 / 1.6 / 1.4", "1.0", "1.40x", "2/2"]
    # No median at a time by which a run has no plan.
    assert table["car1_v0/kink_0"][2:] == ["75.000", "- / - / -", "24.4", "-", "1/2"]
    assert table["bugtrap_0"][3:5] == ["40.0 / 40.0 / 30.0", "25.0"], table["bugtrap_0"]


def test_other_published(tmp):
    out = os.path.join(tmp, "out")
    path = os.path.join(tmp, "pub.csv")
    with open(path, "w", newline="") as f:
        f.write("# a table of our own\n")
        w = csv.writer(f)
        w.writerow(["problem", "system", "planner", *dt.FIELDS, "table_instance"])
        w.writerow(["quad2d_v0/empty_0.yaml", "quad2d_v0", "X", "0.5", "", "", "", "Empty"])
        w.writerow(["quad2d_v0/empty_0.yaml", "quad2d_v0", "iDb-A*", "1.0", "0.1", "3", "2",
                    "Empty"])
    for args in (("--published", path), (f"--published={path}",)):
        header, table = rows(cli(out, *args))
        q = dict(zip(header, table["quad2d_v0/empty_0"]))
        assert list(table) == ["quad2d_v0/empty_0"], table
        assert q["X p / first [s] / first cost / final cost"] == "0.5 / - / - / -", q
        assert q["ours at 20 s / iDb-A* final"] == "0.80x", q  # 1.6 / 2


def test_systems_plot(tmp):
    """tools/plot_dynobench_systems.py: the median curve, and a picture from the fake runs."""
    sys.path.insert(0, HERE)
    import plot_dynobench_systems as plot
    a = {"anytime": [{"seconds": 1.0, "cost": 5.0}, {"seconds": 4.0, "cost": 3.0}]}
    b = {"anytime": [{"seconds": 2.0, "cost": 4.0}]}
    # Until a second run of three has a plan the median is infinite: no point.
    assert plot.median_curve([a, b, {}], [0.5, 1.0, 2.0, 4.0]) == [(2.0, 5.0), (4.0, 4.0)]
    assert plot.median_curve([a, b], [1.0, 4.0]) == [(4.0, 3.5)]
    out = os.path.join(tmp, "out")
    png = os.path.join(tmp, "systems.png")
    p = subprocess.run([sys.executable, os.path.join(HERE, "plot_dynobench_systems.py"), png, out],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    p = subprocess.run([sys.executable, os.path.join(HERE, "plot_dynobench_systems.py"), png, out,
                        "no_such_arm"], capture_output=True, text=True)
    assert p.returncode != 0 and "no runs" in p.stderr, p.stderr


def main():
    tests = [test_published_csv, test_table, test_times_table, test_other_published,
             test_systems_plot]
    with tempfile.TemporaryDirectory(prefix="test_dynobench_table.") as tmp:
        for t in tests:
            t(tmp)
            print(f"ok {t.__name__}")
    print(f"test_dynobench_table: {len(tests)} tests passed")


if __name__ == "__main__":
    main()
