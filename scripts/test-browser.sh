#!/usr/bin/env bash
# Browser stage: drives /usr/bin/chromium through playwright-core against the demo
# (web/demo/) served by scripts/serve.mjs. Builds the WebAssembly module first if it is missing.
# Screenshots of every scene land in build/screenshots/.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

if [[ ! -f build/wasm/articulate_wasm.wasm || ! -f build/wasm/articulate_wasm.mjs ]]; then
  bash scripts/build-wasm.sh
fi
[[ -x "${ARTICULATE_CHROMIUM:-/usr/bin/chromium}" ]] || {
  echo "test-browser: ${ARTICULATE_CHROMIUM:-/usr/bin/chromium} not found (run scripts/setup.sh)" >&2
  exit 1
}
[[ -d node_modules/playwright-core ]] || { echo "test-browser: playwright-core missing (run scripts/setup.sh)" >&2; exit 1; }
mkdir -p build/screenshots
# The bundler examples (esbuild and Vite) are built fresh on every run; examples.test.mjs opens them.
node web/examples/bundle/build.mjs
node --test --test-concurrency=1 e2e-tests/
