#!/usr/bin/env python3
"""Tests of tools/run_record.py and the two schemas (ctest run_record_tool), without the program:

- a record with its plan validates with the network made impossible (every socket and urlopen
  raises), and the plan's schema is really applied through the record's relative $ref;
- a plan whose state or control has the wrong length is refused, naming file, line and field;
- the schemas name no URL (no $id, every $ref local or a file beside them), so any validator
  given the two files side by side resolves them offline: jsonschema's own command line with
  --base-uri pointing at docs/ (in a subprocess that cannot open a socket either).

    tools/python.sh tools/test_run_record.py
"""
import copy
import importlib
import json
import os
import pathlib
import socket
import subprocess
import sys
import tempfile
import urllib.request

HERE = pathlib.Path(__file__).resolve().parent
DOCS = HERE.parent / "docs"


def _no_network(*args, **kwargs):
    raise AssertionError(f"network use while validating: {args[:2]}")


# Before run_record is imported: a validator that tried to fetch anything would fail loudly.
socket.socket.connect = _no_network
socket.create_connection = _no_network
socket.getaddrinfo = _no_network
urllib.request.urlopen = _no_network
sys.path.insert(0, str(HERE))
run_record = importlib.import_module("run_record")

PLAN = {
    "format": "rogue-plan", "version": 1, "system": "treaded", "scenario": "narrow", "query": 0,
    "time_step": 0.1, "goal_test": "||p - p_goal|| < 0.5 m (heading ignored)", "solved": True,
    "approximate": False, "valid": True, "validation": "ok", "duration": 0.2,
    "state_components": [{"name": "x", "unit": "m"}, {"name": "y", "unit": "m"}],
    "control_components": [{"name": "a", "unit": "m/s^2"}],
    "controls": [{"t": 0, "duration": 0.2, "u": [1.0]}],
    "states": [{"t": 0, "x": [0.0, 0.0]}, {"t": 0.1, "x": [0.1, 0.0]}, {"t": 0.2, "x": [0.2, 0.0]}],
}
RECORD = {
    "record_version": 1, "scenario": "narrow", "query": 0, "system": "treaded", "planner": "dirt",
    "expansion": "rogue", "controller": "pose", "seed": 1, "goal_test": PLAN["goal_test"],
    "solved": True, "approximate": False, "valid": True, "validation": "ok", "cost": 0.2,
    "goal_distance": 0.1, "time_to_first": 0.5, "seconds": 0.6, "iterations": 10,
    "dynamics_steps": 100, "controller_calls": 5, "nodes": 4, "nodes_alive": 4,
    "anytime": [{"seconds": 0.5, "iterations": 10, "dynamics_steps": 100, "cost": 0.2}],
    "plan": PLAN,
}


def refused(load, path, *expected):
    try:
        load(path)
    except run_record.RecordError as e:
        for part in expected:
            assert part in str(e), f"'{part}' not in the refusal: {e}"
        return str(e)
    raise AssertionError(f"{path} was accepted")


def main():
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="test_run_record_"))

    def jsonl(name, *records):
        path = tmp / name
        path.write_text("".join(json.dumps(r) + "\n" for r in records))
        return str(path)

    def plan_file(name, plan):
        path = tmp / name
        path.write_text(json.dumps(plan, indent=1) + "\n")  # the writer's layout (dump(1))
        return str(path)

    # Valid: a record with its plan, and the plan file alone.
    runs = run_record.load_jsonl([jsonl("good.jsonl", RECORD, RECORD)])
    assert len(runs) == 2 and runs[1]["_line"] == 2 and runs[0]["plan"] == PLAN
    assert run_record.load_plan(plan_file("good.json", PLAN)) == PLAN

    # The record's plan is checked by plan.schema.json through the $ref (not skipped).
    broken = copy.deepcopy(RECORD)
    del broken["plan"]["format"]
    refused(lambda p: run_record.load_jsonl([p]), jsonl("no_format.jsonl", broken),
            "no_format.jsonl:1:", "field 'plan.format' missing")

    # A state with one entry too many, on the second line of the file.
    long_state = copy.deepcopy(RECORD)
    long_state["plan"]["states"][2]["x"].append(5.0)
    refused(lambda p: run_record.load_jsonl([p]), jsonl("long_state.jsonl", RECORD, long_state),
            "long_state.jsonl:2:", "field 'plan.states[2].x'", "3 entries",
            "state_components names 2")
    # The same in a plan file: the line of that state's "x".
    path = plan_file("long_state.json", long_state["plan"])
    x_lines = [n for n, text in enumerate(open(path), 1) if text.strip().startswith('"x"')]
    line = x_lines[2]
    refused(run_record.load_plan, path, f"long_state.json:{line}:", "field 'states[2].x'")
    # A control with no entry at all.
    short_control = copy.deepcopy(PLAN)
    short_control["controls"][0]["u"] = []
    refused(run_record.load_plan, plan_file("short_control.json", short_control),
            "field 'controls[0].u'", "0 entries, but control_components names 1")

    # The schemas name no URL: no $id, and every $ref is within the file or a file beside it.
    for name in ("run_record.schema.json", "plan.schema.json"):
        text = (DOCS / name).read_text()
        schema = json.loads(text)
        assert "$id" not in schema, f"{name} has an $id: a validator would resolve its $ref there"
        refs = []

        def walk(node):
            if isinstance(node, dict):
                if isinstance(node.get("$ref"), str):
                    refs.append(node["$ref"])
                for v in node.values():
                    walk(v)
            elif isinstance(node, list):
                for v in node:
                    walk(v)
        walk(schema)
        for ref in refs:
            assert ref.startswith("#") or (DOCS / ref.split("#")[0]).is_file(), (name, ref)

    # Any validator, the two files side by side: jsonschema's command line, in a process whose
    # sockets fail (sitecustomize below), with --base-uri at docs/. A good record passes; one
    # whose plan lacks "format" fails, so the plan's schema was found and applied.
    guard = tmp / "guard"
    guard.mkdir()
    (guard / "sitecustomize.py").write_text(
        "import socket\n"
        "def _refuse(*a, **k):\n    raise OSError('network disabled by test_run_record.py')\n"
        "socket.socket.connect = socket.create_connection = socket.getaddrinfo = _refuse\n")
    env = dict(os.environ, PYTHONPATH=str(guard), PYTHONWARNINGS="ignore")
    for name, record, want in (("good", RECORD, 0), ("no_format", broken, 1)):
        instance = tmp / f"{name}.instance.json"
        instance.write_text(json.dumps(record))
        result = subprocess.run(
            [sys.executable, "-m", "jsonschema", "--base-uri", DOCS.as_uri() + "/",
             "-i", str(instance), str(DOCS / "run_record.schema.json")],
            capture_output=True, text=True, env=env)
        assert result.returncode == want, (name, result.returncode, result.stdout, result.stderr)
        if want:
            assert "'format' is a required property" in result.stdout + result.stderr, result
    print("test_run_record: ok")


if __name__ == "__main__":
    main()
