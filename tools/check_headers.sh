#!/usr/bin/env bash
# Every public header compiles on its own, and twice in a row (its include guard works): one
# translation unit per header, compiled syntax-only by clang++ 14, JOBS at a time. The optional
# adapters (rogue/mujoco, rogue/ompl, rogue/mpi), which need their packages' headers, are left to
# the build's own check (tests/CMakeLists.txt, when the package is found). Fails listing every
# header that does not compile, with its first errors.
#
#   tools/check_headers.sh OUT_DIR [JOBS (nproc)]
#
# (run_tests.sh runs it. Syntax-only clang takes about half of what g++ takes to compile the
# same units: parsing is nearly all of a header's compile.)
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1 jobs=${2:-$(nproc)}
mkdir -p "$out"
rm -f "$out"/*.cpp "$out"/*.log
headers=()
while IFS= read -r h; do headers+=("$h"); done < <(
  cd include && find rogue -name '*.hpp' ! -path 'rogue/mujoco/*' ! -path 'rogue/ompl/*' \
    ! -path 'rogue/mpi/*' | sort)
[ ${#headers[@]} -gt 0 ] || { echo "check_headers: no header under include/rogue" >&2; exit 1; }
for h in "${headers[@]}"; do
  id=${h//[^A-Za-z0-9]/_}
  printf '#include <%s>\n#include <%s>  // include guard works\n' "$h" "$h" >"$out/$id.cpp"
done
check() {
  clang++-14 -std=c++20 -fsyntax-only -Wall -Wextra -Werror -Iinclude -isystem /usr/include/eigen3 \
    "$1" >"${1%.cpp}.log" 2>&1 || echo "$1"
}
export -f check
failed=$(printf '%s\0' "$out"/*.cpp | xargs -0 -n 1 -P "$jobs" bash -c 'check "$1"' _)
if [ -n "$failed" ]; then
  for f in $failed; do
    echo "check_headers: $(head -1 "$f" | sed 's/#include <\(.*\)>/\1/') does not compile on its own:" >&2
    head -20 "${f%.cpp}.log" >&2
  done
  exit 1
fi
echo "check_headers: ${#headers[@]} headers compile on their own"
