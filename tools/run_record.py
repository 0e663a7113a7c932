"""Run records (docs/run_record.md): the JSON lines `rogue plan --json` prints and `rogue bench`
appends, read through their schema, docs/run_record.schema.json, so a tool never guesses at a
field. Needs python3-jsonschema (tools/setup.sh installs it).

    import run_record
    runs = run_record.load_jsonl(["out/suite.jsonl"])      # raises run_record.RecordError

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

SCHEMA_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "docs",
                           "run_record.schema.json")
with open(SCHEMA_PATH, encoding="utf-8") as _f:
    SCHEMA = json.load(_f)
_VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)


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
        print(f"{len(load_jsonl(sys.argv[1:]))} records follow {os.path.normpath(SCHEMA_PATH)}")
    except RecordError as e:
        sys.exit(f"run_record: {e}")
