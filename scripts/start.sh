#!/usr/bin/env bash
# `npm start`: builds what is missing, then serves the repository on 127.0.0.1 and prints the demo
# URL. Runs scripts/setup.sh (fast when nothing is missing), rebuilds the WebAssembly module when
# build/wasm/articulate_wasm.wasm is missing or older than any C++ source, then runs
# scripts/serve.mjs in the foreground (PORT=... to choose the port; Ctrl-C stops it).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

bash scripts/setup.sh

wasm="build/wasm/articulate_wasm.wasm"
needs_build=0
if [[ ! -f "$wasm" || ! -f build/wasm/articulate_wasm.mjs ]]; then
  needs_build=1
else
  newer="$(find core bindings CMakeLists.txt cmake -newer "$wasm" -type f \
    \( -name '*.h' -o -name '*.cpp' -o -name '*.txt' -o -name '*.cmake' \) -print -quit 2>/dev/null || true)"
  [[ -n "$newer" ]] && needs_build=1
fi
if ((needs_build)); then
  echo "start: building the WebAssembly module"
  bash scripts/build-wasm.sh
else
  echo "start: $wasm is up to date"
fi

echo "start: serving; open the one URL printed below (Ctrl-C stops the server)"
exec node scripts/serve.mjs
