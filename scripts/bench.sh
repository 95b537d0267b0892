#!/usr/bin/env bash
# Builds the benchmarks in build/native (Release) and runs them; arguments go to Google Benchmark,
# e.g. `npm run bench -- --benchmark_min_time=0.2 --benchmark_filter=Fk`.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/native"

echo "bench: configure $build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
echo "bench: build articulate_bench"
cmake --build "$build" --target articulate_bench -j"$(nproc)"
echo "bench: run"
exec "$build/bench/articulate_bench" "$@"
