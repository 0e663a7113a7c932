#!/usr/bin/env bash
# Runs a Python script of tools/ with the first python3 that has what the tools import
# (matplotlib, yaml, jsonschema): $ROGUE_PYTHON if set, the python3 first on PATH, else the
# system's. Some machines put a python3 without Debian's packages first on PATH.
#
#   tools/python.sh tools/plot_suite.py --out out/suite out/suite.jsonl
set -euo pipefail
for py in ${ROGUE_PYTHON:-} python3 /usr/bin/python3 /usr/local/bin/python3; do
  command -v "$py" >/dev/null 2>&1 || continue
  "$py" -c "import matplotlib, yaml, jsonschema" 2>/dev/null && exec "$py" "$@"
done
echo "tools/python.sh: no python3 with matplotlib, yaml and jsonschema; install them with" \
     "apt-get install -y python3-matplotlib python3-yaml python3-jsonschema" >&2
exit 127
