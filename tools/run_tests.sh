#!/usr/bin/env bash
# Builds and runs the whole test suite twice: an optimised build (with examples, benchmarks and the
# consumer tests) and a build with AddressSanitizer + UndefinedBehaviorSanitizer; then compiles the
# public headers with clang++ 14 and fuzzes the file loaders (tests/fuzz/run_fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# Formatting first: it takes a second and a mismatch is cheaper to see before a long build.
git ls-files '*.hpp' '*.cpp' | xargs clang-format --dry-run -Werror
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build -j"$jobs" --output-on-failure
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DROGUE_SANITIZE=ON \
  -DROGUE_BUILD_EXAMPLES=OFF -DROGUE_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_FLAGS="-O1"
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize -j"$jobs" --output-on-failure -E consumer
# clang++ 14: every public header compiles on its own (portability: g++ accepts what clang does
# not, e.g. sized deallocation), in a build directory of its own.
cmake -S . -B build-clang -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-14 \
  -DROGUE_BUILD_EXAMPLES=OFF -DROGUE_BUILD_BENCHMARKS=OFF
cmake --build build-clang --target rogue_header_check -j"$jobs"
# The loaders under libFuzzer (clang++ 14, ASan + UBSan), a bounded time each; a crash fails.
tests/fuzz/run_fuzz.sh "${ROGUE_FUZZ_SECONDS:-20}" build-fuzz
echo "all tests passed (release, sanitizer and clang builds, fuzzing)"
