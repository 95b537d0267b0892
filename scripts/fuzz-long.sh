#!/usr/bin/env bash
# Long fuzzing run, for a nightly job or before a release (not part of `npm test`).
#   bash scripts/fuzz-long.sh [seconds-per-target] [target...]
# Defaults: 3600 s for each of fuzz_skeleton_json and fuzz_solver, one job per core
# (libFuzzer -fork), the growing corpus kept in build/robust/corpus/<target>/ between runs.
# Crash inputs land in build/robust/artifacts/; once the bug is fixed, copy the input into
# fuzz/regressions/<target>/ so scripts/run-fuzz.sh replays it on every `npm test`.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/robust"
seconds="${1:-3600}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_skeleton_json fuzz_solver)

# Build the targets (without running the sanitized test suite), then replay corpus and regressions.
ROBUSTNESS_BUILD_ONLY=1 bash "$root/scripts/test-robustness.sh"
FUZZ_SECONDS=1 bash "$root/scripts/run-fuzz.sh" "$build"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for target in "${targets[@]}"; do
  work="$build/corpus/$target"
  mkdir -p "$work" "$build/artifacts"
  log="$build/$target.long.log"
  echo "fuzz-long: $target for ${seconds}s with $(nproc) jobs (log $log)"
  if ! "$build/fuzz/$target" -fork="$(nproc)" -ignore_crashes=1 -max_total_time="$seconds" \
    -rss_limit_mb=2048 -timeout=30 -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    "$work" "$root/fuzz/corpus/$target" >"$log" 2>&1; then
    status=1
  fi
  tail -n 5 "$log"
done
crashes="$(find "$build/artifacts" -type f \( -name '*crash-*' -o -name '*leak-*' -o -name '*timeout-*' -o -name '*oom-*' \) | wc -l)"
echo "fuzz-long: $crashes crash/leak/timeout/oom input(s) in $build/artifacts"
((crashes == 0 && status == 0))
