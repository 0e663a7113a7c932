"""Run records (docs/run_record.md): the JSON lines `rogue plan --json` prints and `rogue bench`
appends, read through their schema, docs/run_record.schema.json, so a tool never guesses at a
field. Needs python3-jsonschema (tools/setup.sh installs it).

    import run_record
    runs = run_record.load_jsonl(["out/suite.jsonl"])      # raises run_record.RecordError
    plan = run_record.load_plan("out/plan.json")           # docs/plan.schema.json

From the shell: `tools/python.sh tools/run_record.py out/suite.jsonl` or `... --plan out/plan.json`.

Each record is a dict as written plus "_file" and "_line". Files written before the
"record_version" field are read as version 1 (the same fields); their missing "anytime" (no
solution) reads as [] and a missing "controller" as "none" for Random and "pose" otherwise (the
CLI's default then), as rogue::run_record_from_json reads them.
"""
import json
import os

try:
    import jsonschema
except ImportError as e:  # pragma: no cover - a setup problem, said plainly
    raise SystemExit("tools/run_record.py needs python3-jsonschema: apt-get install -y "
                     "python3-jsonschema (tools/setup.sh does)") from e

_DOCS = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "docs")
SCHEMA_PATH = os.path.join(_DOCS, "run_record.schema.json")
with open(SCHEMA_PATH, encoding="utf-8") as _f:
    SCHEMA = json.load(_f)
# A record's optional "plan" refers to the plan's own schema, docs/plan.schema.json.
with open(os.path.join(_DOCS, "plan.schema.json"), encoding="utf-8") as _f:
    PLAN_SCHEMA = json.load(_f)
try:  # jsonschema >= 4.18 resolves references through `referencing`
    import referencing
    _REGISTRY = referencing.Registry().with_resource(
        PLAN_SCHEMA["$id"], referencing.Resource.from_contents(PLAN_SCHEMA))
    _VALIDATOR = jsonschema.Draft202012Validator(SCHEMA, registry=_REGISTRY)
except ImportError:  # Debian 12's jsonschema 4.10
    _VALIDATOR = jsonschema.Draft202012Validator(SCHEMA, resolver=jsonschema.RefResolver.from_schema(
        SCHEMA, store={PLAN_SCHEMA["$id"]: PLAN_SCHEMA}))


class RecordError(Exception):
    """A file or record that does not follow the schema; the message names file, line, field."""


def _describe(error):
    where = "".join(f"[{p}]" if isinstance(p, int) else (f".{p}" if i else p)
                    for i, p in enumerate(error.absolute_path))
    if error.validator == "required":
        field = error.message.split("'")[1]
        return f"field '{(where + '.' if where else '') + field}' missing"
    return f"field '{where}': {error.message}" if where else error.message


def validate(record, where):
    """Raises RecordError naming `where` and the first field that breaks the schema."""
    errors = sorted(_VALIDATOR.iter_errors(record), key=lambda e: list(e.absolute_path))
    if errors:
        raise RecordError(f"{where}: {_describe(errors[0])}")


_PLAN_VALIDATOR = jsonschema.Draft202012Validator(PLAN_SCHEMA)


def load_plan(path):
    """A plan file (`rogue plan --plan-out X.json`), validated against docs/plan.schema.json."""
    try:
        with open(path, encoding="utf-8") as f:
            plan = json.load(f)
    except OSError as e:
        raise RecordError(f"{path}: cannot open: {e.strerror}") from None
    except json.JSONDecodeError as e:
        raise RecordError(f"{path}: malformed JSON: {e.msg} (line {e.lineno})") from None
    errors = sorted(_PLAN_VALIDATOR.iter_errors(plan), key=lambda e: list(e.absolute_path))
    if errors:
        raise RecordError(f"{path}: {_describe(errors[0])}")
    return plan


def load_jsonl(paths):
    """Every record of `paths` (blank lines skipped), validated."""
    runs = []
    for path in paths:
        if not os.path.isfile(path):
            raise RecordError(f"{path}: no such file")
        try:
            f = open(path, encoding="utf-8")
        except OSError as e:
            raise RecordError(f"{path}: cannot open: {e.strerror}") from None
        with f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                where = f"{path}:{n}"
                try:
                    r = json.loads(line)
                except json.JSONDecodeError as e:
                    raise RecordError(f"{where}: malformed JSON: {e.msg} (column {e.colno})") from None
                validate(r, where)
                r.setdefault("anytime", [])
                r.setdefault("controller", "none" if r["expansion"] == "random" else "pose")
                r["_file"], r["_line"] = path, n
                runs.append(r)
    return runs


if __name__ == "__main__":
    import sys
    try:
        if sys.argv[1:2] == ["--plan"]:
            for p in sys.argv[2:]:
                load_plan(p)
            sys.exit(print(f"{len(sys.argv) - 2} plans follow docs/plan.schema.json"))
        print(f"{len(load_jsonl(sys.argv[1:]))} records follow {os.path.normpath(SCHEMA_PATH)}")
    except RecordError as e:
        sys.exit(f"run_record: {e}")
