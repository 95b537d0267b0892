#!/usr/bin/env bash
# Builds the WebAssembly module (Emscripten, Release) into build/wasm:
# build/wasm/articulate_wasm.mjs + build/wasm/articulate_wasm.wasm, loaded by web/src/articulate.mjs.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/wasm"

command -v emcmake >/dev/null || { echo "build-wasm: emcmake not found (run scripts/setup.sh)" >&2; exit 1; }
echo "build-wasm: configure $build"
emcmake cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
echo "build-wasm: build"
cmake --build "$build" -j"$(nproc)" --target articulate_wasm
ls -l "$build/articulate_wasm.wasm" "$build/articulate_wasm.mjs" | awk '{print "build-wasm: " $5 " bytes " $9}'
