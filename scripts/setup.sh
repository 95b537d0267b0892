#!/usr/bin/env bash
# Installs what building and testing Articulate needs: Debian packages (only the missing ones, so a
# ready machine costs well under a second) and the npm devDependencies (only when package-lock.json
# or package.json changed since the last install).
#
# Test hooks (no effect unless set):
#   ARTICULATE_SETUP_DRY_RUN=1          print the commands that would run instead of running them
#   ARTICULATE_SETUP_EXTRA_PACKAGES=".." extra Debian package names to require (e.g. a fake one)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dry_run="${ARTICULATE_SETUP_DRY_RUN:-0}"

say() { printf 'setup: %s\n' "$*"; }

# Debian package names checked with `apt-cache policy` on bookworm. node/npm are deliberately absent:
# the machine ships its own Node (Debian's nodejs would replace it with an older one).
# libclang-rt-14-dev (the sanitizer and libFuzzer runtimes) is only a Recommends of clang, which
# --no-install-recommends skips. nlohmann-json3-dev is for the native tests only (parity_cases_test.cpp
# writes the KDL parity cases with it); the library reads and writes JSON with its own code.
packages=(
  git cmake make g++ clang clang-format libclang-rt-14-dev
  libeigen3-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
  liborocos-kdl-dev librapidxml-dev
  emscripten chromium
)
# shellcheck disable=SC2206  # word splitting is the point: a space-separated list
packages+=(${ARTICULATE_SETUP_EXTRA_PACKAGES:-})

missing=()
for pkg in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done

if ((${#missing[@]} == 0)); then
  say "debian packages: all ${#packages[@]} present"
else
  install_cmd=(apt-get install -y --no-install-recommends "${missing[@]}")
  if [[ "$dry_run" == 1 ]]; then
    say "debian packages missing: ${missing[*]}"
    say "dry run: would run: apt-get update && DEBIAN_FRONTEND=noninteractive ${install_cmd[*]}"
  elif [[ "$(id -u)" != 0 ]]; then
    say "debian packages missing: ${missing[*]}"
    say "not root; run this, then re-run setup:"
    printf '  sudo apt-get update && sudo DEBIAN_FRONTEND=noninteractive %s\n' "${install_cmd[*]}"
    exit 1
  else
    say "debian packages missing: ${missing[*]}"
    say "running: apt-get update"
    apt-get update -qq
    say "running: ${install_cmd[*]}"
    DEBIAN_FRONTEND=noninteractive "${install_cmd[@]}"
  fi
fi

for tool in node npm; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    say "error: '$tool' not found on PATH; install Node.js >= 18 (with npm) first"
    exit 1
  fi
done

# node_modules is current when the stamp matches the manifest and lock it was installed from.
cd "$root"
stamp_file="node_modules/.articulate-setup-stamp"
manifest_hash() { cat package.json package-lock.json 2>/dev/null | sha256sum | cut -d' ' -f1; }
if [[ -f package-lock.json ]]; then npm_cmd=(npm ci); else npm_cmd=(npm install); fi
npm_cmd+=(--no-audit --no-fund)

if [[ -d node_modules && -f "$stamp_file" && "$(cat "$stamp_file")" == "$(manifest_hash)" ]]; then
  say "node_modules: up to date (node $(node --version), npm $(npm --version))"
elif [[ "$dry_run" == 1 ]]; then
  say "dry run: would run: ${npm_cmd[*]}"
else
  say "running: ${npm_cmd[*]}"
  "${npm_cmd[@]}" --loglevel=error >/dev/null  # keep the log to one line per step; errors go to stderr
  # npm does not create node_modules when there are no dependencies; the stamp needs a home anyway.
  mkdir -p node_modules
  manifest_hash >"$stamp_file"
fi
