#!/usr/bin/env bash
# Runs the libFuzzer targets already built in BUILD_DIR (scripts/test-robustness.sh builds them in
# build/robust): replays the seed corpus (fuzz/corpus/<target>/) and the saved crash inputs
# (fuzz/regressions/<target>/), then fuzzes each target for FUZZ_SECONDS (default 30) seconds.
# Fails on any crash, sanitizer report, leak, timeout or out-of-memory. New interesting inputs go
# to BUILD_DIR/corpus/<target>/ and crash inputs to BUILD_DIR/artifacts/, never into the source tree.
#   bash scripts/run-fuzz.sh [BUILD_DIR]
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build/robust}"
seconds="${FUZZ_SECONDS:-30}"
targets=(fuzz_skeleton_json fuzz_solver fuzz_urdf)
for target in "${targets[@]}"; do
  [[ -x "$build/fuzz/$target" ]] || { echo "run-fuzz: $build/fuzz/$target is not built (run scripts/test-robustness.sh)" >&2; exit 1; }
done

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
common=(-rss_limit_mb=2048 -timeout=30 -print_final_stats=1)

for target in "${targets[@]}"; do
  exe="$build/fuzz/$target"
  replay=()
  for dir in "$root/fuzz/corpus/$target" "$root/fuzz/regressions/$target"; do
    while IFS= read -r -d '' f; do replay+=("$f"); done < <(find "$dir" -type f ! -name '.*' -print0 2>/dev/null)
  done
  echo "run-fuzz: $target: replay ${#replay[@]} corpus and regression inputs"
  # Given files (not directories), libFuzzer runs each once and stops at the first crash.
  "$exe" "${common[@]}" "${replay[@]}" >"$build/$target.replay.log" 2>&1 || {
    cat "$build/$target.replay.log" >&2
    echo "run-fuzz: $target: replay FAILED" >&2
    exit 1
  }

  work="$build/corpus/$target"
  mkdir -p "$work" "$build/artifacts"
  echo "run-fuzz: $target: fuzz for ${seconds}s"
  log="$build/$target.fuzz.log"
  if ! "$exe" "${common[@]}" -max_total_time="$seconds" -seed=1 -artifact_prefix="$build/artifacts/$target-" \
    "$work" "$root/fuzz/corpus/$target" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "run-fuzz: $target: CRASH (input saved under $build/artifacts/; add it to fuzz/regressions/$target/ once fixed)" >&2
    exit 1
  fi
  # e.g. "stat::number_of_executed_units: 123456"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  cov="$(grep -Eo 'cov: [0-9]+' "$log" | tail -1)"
  echo "run-fuzz: $target: ok, ${execs:-?} executions in ${seconds}s, ${cov:-cov: ?}, no crashes"
done
