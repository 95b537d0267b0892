#!/usr/bin/env bash
# Installs the native library into build/install and builds and runs examples/cpp against it
# with find_package(Articulate), as a C++ user would.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
prefix="$root/build/install"
rm -rf "$prefix" build/example
cmake --install build/native --prefix "$prefix" >/dev/null
cmake -S examples/cpp -B build/example -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build build/example -j"$(nproc)" >/dev/null
./build/example/reach
echo "install: 1 passed, 0 failed"
