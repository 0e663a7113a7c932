#!/usr/bin/env bash
# Builds and runs the whole test suite: an optimised build (the program and its tests, the
# consumer tests, the benchmarks) and a build of the library's tests with AddressSanitizer +
# UndefinedBehaviorSanitizer (they are built once, there: building them in both cost about 6
# minutes); runs the program's threaded work under ThreadSanitizer; then compiles the public
# headers (together and each on its own) and the tests with clang++ 14 and fuzzes the file
# loaders (tests/fuzz/run_fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# Where CI's time goes: each stage's end, from the start, on stderr, with the CPU time of every
# command so far (user + system, from bash's `times`: unlike the wall clock it does not grow when
# something else shares the machine).
cpu_times=$(mktemp)
trap 'rm -f "$cpu_times"' EXIT
stage() {
  times >"$cpu_times"  # the builtin in this shell: its second line is the children's
  local cpu
  cpu=$(awk 'NR == 2 { t = 0; for (i = 1; i <= 2; i++) { split($i, a, "m"); t += a[1] * 60 + a[2] }
                       printf "%.0f", t }' "$cpu_times")
  echo "run_tests: $1 done after $((SECONDS / 60)) min $((SECONDS % 60)) s, CPU $((cpu / 60)) min $((cpu % 60)) s" >&2
}
# Formatting first: it takes a second and a mismatch is cheaper to see before a long build.
git ls-files '*.hpp' '*.cpp' | xargs clang-format --dry-run -Werror
# Release's own -O3: at -O2 (16% less compile time) one stored CLI record, the learned
# controller's, came out otherwise (docs/reliability.md, "What CI pays for this").
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DROGUE_LIBRARY_TESTS=OFF
cmake --build build -j"$jobs"
stage "release build"
ctest --test-dir build -j"$jobs" --output-on-failure
stage "release tests"
# The OMPL adapter's tests run in the Release build only (under the sanitizers they passed when
# written, and they would add ~2.5 min to CI).
# clang++ 14 (it compiles the library's tests in 40% of g++'s time, and so they are built by
# both compilers: g++ in the build above) at -O1 with line tables only (-g1: enough for the
# sanitizers' reports; full -g took 40% longer). Seeded tests give the same results under both:
# no test or library draw depends on the unspecified order of a call's arguments
# (docs/reliability.md, "What CI pays for this").
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DROGUE_SANITIZE=ON \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DROGUE_BUILD_EXAMPLES=OFF -DROGUE_BUILD_BENCHMARKS=OFF -DROGUE_WITH_OMPL=OFF -DROGUE_WITH_MPI=OFF
cmake --build build-sanitize -j"$jobs"
stage "sanitizer build"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize -j"$jobs" --output-on-failure -E consumer
stage "sanitizer tests"
# ThreadSanitizer (g++): the multi-threaded roadmap builder and the suite runner's parallel runs,
# through the program: a roadmap built with 2 threads, then a small bench with 2 jobs (whose own
# roadmap build also uses 2 threads). Its own folder, the program alone, without the optional
# adapters, over the treaded robot only (the threaded code is the same for every robot: a third of
# the units); -g1 (line tables, enough for the reports) compiles in 2/3 of -g's time. Any report
# fails the job (halt_on_error, exit code 66). ~2 min on 2 cores (docs/reliability.md).
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DCMAKE_CXX_FLAGS=-fsanitize=thread -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
  -DROGUE_BUILD_TESTS=OFF -DROGUE_BUILD_BENCHMARKS=OFF -DROGUE_WITH_OMPL=OFF -DROGUE_WITH_MPI=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON -DROGUE_CLI_ROBOTS=Treaded
cmake --build build-tsan -j"$jobs" --target rogue_cli
tools/check_threads_tsan.sh build-tsan/bin/rogue build-tsan/runs
stage "thread sanitizer"
# clang++ 14 compiles the library (portability: g++ 12 accepts what clang rejects, e.g. sized
# deallocation without -fsized-deallocation): the sanitizer build above compiled the library's
# tests (which instantiate the templates); here, syntax and semantics only, every public header
# in one translation unit, the tests the sanitizer build leaves out, and each header on its own
# (tools/check_headers.sh; the build checks the optional adapters' headers, which need their
# packages, and the umbrella with g++). Its directory shares nothing with g++.
mkdir -p build-clang
(cd include && find rogue -name '*.hpp' ! -path 'rogue/mujoco/*' ! -path 'rogue/ompl/*' ! -path 'rogue/mpi/*' | sort | sed 's|.*|#include <&>|') \
  > build-clang/all_headers.cpp
clang_check=(clang++-14 -std=c++20 -fsyntax-only -Wall -Wextra -Iinclude -Itests
             -isystem /usr/include/eigen3 -DROGUE_TEST_DATA_DIR='"tests/data"'
             -DROGUE_SCENARIO_DIR='"examples/scenarios"')
{ echo build-clang/all_headers.cpp; echo tests/test_dynobench_planning.cpp; } |
  xargs -P"$jobs" -I{} "${clang_check[@]}" {}
tools/check_headers.sh build-clang/headers "$jobs"
stage "clang++ check"
# The loaders under libFuzzer (clang++ 14, ASan + UBSan), a bounded time each; a crash fails.
tests/fuzz/run_fuzz.sh "${ROGUE_FUZZ_SECONDS:-10}" build-fuzz
stage "fuzzing"
echo "all tests passed (release, sanitizer and clang builds, fuzzing)"
