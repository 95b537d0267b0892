#!/usr/bin/env bash
# Builds the WebAssembly module (scripts/build-wasm.sh, Release, build/wasm), refreshes the native
# parity cases (native-tests/parity_cases_test.cpp writes build/native/native-tests/parity_cases.json)
# and runs the Node test-runner suite in js-tests/ (API, bad input and limits, edge cases, memory,
# million-solve soak, determinism, parity, TypeScript declarations, packed-tarball install).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

bash scripts/build-wasm.sh

native="$root/build/native"
echo "test-wasm: native parity cases"
if [[ ! -f "$native/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$native" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$native" -j"$(nproc)" --target articulate_tests >/dev/null
"$native/native-tests/articulate_tests" --gtest_filter='ParityCases.*' --gtest_brief=1

echo "test-wasm: node --test js-tests/"
node --test js-tests/
