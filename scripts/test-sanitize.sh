#!/usr/bin/env bash
# Builds the native test suite with AddressSanitizer + UndefinedBehaviorSanitizer in build/asan
# and runs it with ctest. Any sanitizer report aborts the test binary, so ctest fails.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/asan"

echo "test-sanitize: configure $build"
cmake -S "$root" -B "$build" -DARTICULATE_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DARTICULATE_BUILD_BENCHMARKS=OFF
echo "test-sanitize: build"
cmake --build "$build" -j"$(nproc)" --target articulate_tests
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
echo "test-sanitize: ctest (ASAN_OPTIONS=$ASAN_OPTIONS UBSAN_OPTIONS=$UBSAN_OPTIONS)"
# --no-tests=error: a suite that discovered nothing must not pass.
ctest --test-dir "$build" --output-on-failure --no-tests=error -j2
