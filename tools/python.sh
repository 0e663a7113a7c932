#!/usr/bin/env bash
# Runs a Python script of tools/ with the first python3 that has what the tools import
# (matplotlib, yaml, jsonschema): $ROGUE_PYTHON if set, else Debian's /usr/bin/python3, else the
# python3 first on PATH, else /usr/local/bin/python3. (Some machines put a python3 without
# Debian's packages first on PATH.) CMake searches in the same order when it configures a build
# (the ROGUE_PYTHON cache variable), and the rogue program passes what it found as $ROGUE_PYTHON.
#
#   tools/python.sh tools/plot_suite.py --out out/suite out/suite.jsonl
set -euo pipefail
if [ -n "${ROGUE_PYTHON:-}" ]; then
  "$ROGUE_PYTHON" -c "import matplotlib, yaml, jsonschema" 2>/dev/null && exec "$ROGUE_PYTHON" "$@"
  echo "tools/python.sh: ROGUE_PYTHON=$ROGUE_PYTHON cannot import matplotlib, yaml and" \
       "jsonschema; searching" >&2
fi
for py in /usr/bin/python3 python3 /usr/local/bin/python3; do
  command -v "$py" >/dev/null 2>&1 || continue
  "$py" -c "import matplotlib, yaml, jsonschema" 2>/dev/null && exec "$py" "$@"
done
echo "tools/python.sh: no python3 with matplotlib, yaml and jsonschema; install them with" \
     "apt-get install -y python3-matplotlib python3-yaml python3-jsonschema" >&2
exit 127
