#!/usr/bin/env bash
# Runs every test stage in order and stops at the first failure.
# `bash scripts/test.sh native format` runs only the named stages (still in list order).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

# name:script — append new stages (e.g. wasm, browser) here.
stages=(
  "setup:scripts/setup.sh"
  "format:scripts/check-format.sh"
  "native:scripts/test-native.sh"
  "wasm:scripts/test-wasm.sh"
  "install:scripts/test-install.sh"
  "browser:scripts/test-browser.sh"
  "robustness:scripts/test-robustness.sh"
)

selected=()
for entry in "${stages[@]}"; do
  name="${entry%%:*}"
  if (($# == 0)) || [[ " $* " == *" $name "* ]]; then selected+=("$entry"); fi
done
for want in "$@"; do
  [[ " ${stages[*]} " == *" $want:"* ]] || { echo "test: unknown stage '$want'" >&2; exit 2; }
done

i=0
for entry in "${selected[@]}"; do
  i=$((i + 1))
  name="${entry%%:*}"
  script="${entry#*:}"
  echo "==> [$i/${#selected[@]}] $name ($script)"
  start=$SECONDS
  if ! bash "$script"; then
    echo "==> FAILED: stage '$name' ($script)" >&2
    exit 1
  fi
  echo "==> $name ok ($((SECONDS - start))s)"
done
echo "==> all ${#selected[@]} stages passed"
