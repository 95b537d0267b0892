#!/usr/bin/env bash
# Configures, builds and runs the native (GCC, Release) test suite in build/native.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/native"

echo "test-native: configure $build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
echo "test-native: build"
cmake --build "$build" -j"$(nproc)"
echo "test-native: ctest"
# --no-tests=error: a suite that discovered nothing must not pass.
ctest --test-dir "$build" --output-on-failure --no-tests=error -j2
