#!/usr/bin/env bash
# Builds and runs the benchmarks: first the native Google Benchmark suite (build/native, Release), whose
# arguments are yours, e.g. `npm run bench -- --benchmark_min_time=0.2 --benchmark_filter=Fk`; then the
# Node benchmark of the WebAssembly build against the native build, three.js CCDIKSolver and
# closed-chain-ik (bench/wasm/run.mjs, docs/benchmarks-wasm.md), which runs its own native subset.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/native"

echo "bench: configure $build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
echo "bench: build articulate_bench"
cmake --build "$build" --target articulate_bench -j"$(nproc)"
echo "bench: run native"
"$build/bench/articulate_bench" "$@"

if command -v emcmake >/dev/null; then
  bash "$root/scripts/build-wasm.sh"
elif [[ ! -f "$root/build/wasm/articulate_wasm.wasm" ]]; then
  echo "bench: emcmake not found and build/wasm/articulate_wasm.wasm missing (run scripts/setup.sh)" >&2
  exit 1
else
  echo "bench: emcmake not found; using the existing build/wasm"
fi
for package in three closed-chain-ik; do
  [[ -d "$root/node_modules/$package" ]] || { echo "bench: node_modules/$package missing (run npm install)" >&2; exit 1; }
done
echo "bench: run Node (WASM vs native and JavaScript peers)"
node --expose-gc "$root/bench/wasm/run.mjs" --native="$build/bench/articulate_bench"
