#!/usr/bin/env bash
# Builds the libFuzzer targets (clang++, -fsanitize=fuzzer,address,undefined, core instrumented
# too) in build/fuzz, replays the seed corpus (fuzz/corpus/<target>/) and the saved crash inputs
# (fuzz/regressions/<target>/), then fuzzes each target for a bounded time. Fails on any crash,
# sanitizer report, leak, timeout or out-of-memory. FUZZ_SECONDS (default 25) sets the time per
# target; new interesting inputs go to build/fuzz/corpus/<target>/, never into the source tree.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/fuzz"
seconds="${FUZZ_SECONDS:-25}"
targets=(fuzz_skeleton_json fuzz_solver)

clangxx="$(command -v clang++ || true)"
if [[ -z "$clangxx" ]]; then
  echo "test-fuzz: clang++ not found" >&2
  exit 1
fi

echo "test-fuzz: configure $build"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DARTICULATE_BUILD_FUZZERS=ON -DARTICULATE_BUILD_TESTS=OFF -DARTICULATE_BUILD_BENCHMARKS=OFF >/dev/null
echo "test-fuzz: build"
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
common=(-rss_limit_mb=2048 -timeout=10 -print_final_stats=1)

for target in "${targets[@]}"; do
  exe="$build/fuzz/$target"
  replay=()
  for dir in "$root/fuzz/corpus/$target" "$root/fuzz/regressions/$target"; do
    while IFS= read -r -d '' f; do replay+=("$f"); done < <(find "$dir" -type f ! -name '.*' -print0 2>/dev/null)
  done
  echo "test-fuzz: $target: replay ${#replay[@]} corpus and regression inputs"
  # Given files (not directories), libFuzzer runs each once and stops at the first crash.
  "$exe" "${common[@]}" "${replay[@]}" >"$build/$target.replay.log" 2>&1 || {
    cat "$build/$target.replay.log" >&2
    echo "test-fuzz: $target: replay FAILED" >&2
    exit 1
  }

  work="$build/corpus/$target"
  mkdir -p "$work" "$build/artifacts"
  echo "test-fuzz: $target: fuzz for ${seconds}s"
  log="$build/$target.fuzz.log"
  if ! "$exe" "${common[@]}" -max_total_time="$seconds" -seed=1 -artifact_prefix="$build/artifacts/$target-" \
    "$work" "$root/fuzz/corpus/$target" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "test-fuzz: $target: CRASH (input saved under $build/artifacts/; add it to fuzz/regressions/$target/ once fixed)" >&2
    exit 1
  fi
  # e.g. "stat::number_of_executed_units: 123456"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  cov="$(grep -Eo 'cov: [0-9]+' "$log" | tail -1)"
  echo "test-fuzz: $target: ok, ${execs:-?} executions in ${seconds}s, ${cov:-cov: ?}, no crashes"
done
