#!/usr/bin/env bash
# The robustness stage of `npm test`: one clang build in build/robust serves both halves.
#  1. The whole GoogleTest suite built with AddressSanitizer + UndefinedBehaviorSanitizer
#     (ARTICULATE_SANITIZE), run by ctest. Any report aborts the test binary (abort_on_error,
#     halt_on_error), and LeakSanitizer checks every test process for leaks at exit.
#  2. The libFuzzer targets (ARTICULATE_BUILD_FUZZERS, fuzz/): corpus and regression replay, then
#     FUZZ_SECONDS (default 30) of fuzzing per target (scripts/run-fuzz.sh).
# -O1 with line tables keeps the build short on two cores while stack traces still name lines.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/robust"

clangxx="$(command -v clang++ || true)"
if [[ -z "$clangxx" ]]; then
  echo "test-robustness: clang++ not found (scripts/setup.sh installs it)" >&2
  exit 1
fi

echo "test-robustness: configure $build (clang, ASan + UBSan, fuzzers)"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DARTICULATE_SANITIZE=ON \
  -DARTICULATE_BUILD_FUZZERS=ON -DARTICULATE_BUILD_BENCHMARKS=OFF >/dev/null
start=$SECONDS
cmake --build "$build" -j"$(nproc)" --target articulate_tests articulate_soak_tests fuzz_skeleton_json fuzz_solver fuzz_urdf
echo "test-robustness: build took $((SECONDS - start))s"
# scripts/fuzz-long.sh only needs the build.
[[ "${ROBUSTNESS_BUILD_ONLY:-0}" == 1 ]] && exit 0

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
echo "test-robustness: ctest under ASan + UBSan (ASAN_OPTIONS=$ASAN_OPTIONS)"
start=$SECONDS
log="$build/ctest.log"
# --no-tests=error: a suite that discovered nothing must not pass.
if ! ctest --test-dir "$build" --output-on-failure --no-tests=error -j"$(nproc)" >"$log" 2>&1; then
  grep -v ' Passed ' "$log" | tail -n 300 >&2
  echo "test-robustness: sanitized tests FAILED (full log: $log)" >&2
  exit 1
fi
tail -n 3 "$log"
echo "test-robustness: sanitized tests took $((SECONDS - start))s"

FUZZ_SECONDS="${FUZZ_SECONDS:-30}" bash "$root/scripts/run-fuzz.sh" "$build"
