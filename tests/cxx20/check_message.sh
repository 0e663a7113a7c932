#!/usr/bin/env bash
# Below C++20 the library stops with one clear message (include/rogue/base/cxx20.hpp), not with
# hundreds of "'concept' does not name a type": compile a file that includes a planner with
# -std=c++17 and require that it fails and that its FIRST error line says `rogue needs C++20`.
#
#   tests/cxx20/check_message.sh CXX INCLUDE_DIR...   (ctest cxx20_message: the build's compiler,
#                                                      include/ and Eigen's include directories)
set -euo pipefail
cxx=$1; shift
here=$(cd "$(dirname "$0")" && pwd)
includes=()
for dir in "$@"; do includes+=(-I "$dir"); done
if log=$("$cxx" -std=c++17 -fsyntax-only "${includes[@]}" "$here/include_dirt.cpp" 2>&1); then
  echo "cxx20_message: $cxx -std=c++17 compiled rogue/planners/dirt.hpp without an error" >&2
  exit 1
fi
first=$(grep -m1 -E '(^|[ :])(fatal )?error[: ]' <<< "$log" || true)
errors=$(grep -c -E '(^|[ :])(fatal )?error[: ]' <<< "$log" || true)
if ! grep -q 'rogue needs C++20' <<< "$first"; then
  echo "cxx20_message: the first error is not rogue's: ${first:-<none>}" >&2
  head -20 <<< "$log" >&2
  exit 1
fi
echo "cxx20_message: ok ($errors error lines, the first: ${first##*error: })"
