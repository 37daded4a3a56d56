#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, docs/fuzzing.md) in build-fuzz/ with clang++ and
# ASan + UBSan, then runs each for a bounded time, one at a time, from its seed corpus in
# fuzz/corpus/<target>/ (new inputs go to build-fuzz/corpus/<target>/, not into the repo).
#   bash scripts/fuzz.sh [SECONDS_PER_TARGET]     default 25 (7 targets: about 3 minutes)
# First each target replays its fuzz/regressions/<target>/ inputs once.
# Exits non-zero if any target finds a crash, a sanitizer report, a leak or an input that
# runs longer than GREMLINS_FUZZ_TIMEOUT seconds (default 20); the input is saved in
# build-fuzz/findings/<target>/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-25}
timeout_s=${GREMLINS_FUZZ_TIMEOUT:-20}
build=${GREMLINS_FUZZ_BUILD:-build-fuzz}
targets=(fuzz_experiment fuzz_sweep fuzz_mac_decode fuzz_deframer fuzz_uart fuzz_gait fuzz_alliance)

# A build folder configured before keeps its other options (e.g. GREMLINS_TESTS=ON, to
# run the unit tests in the same instrumented build); a new one builds only what
# fuzzing needs.
options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DGREMLINS_FUZZ=ON)
[ -f "$build/CMakeCache.txt" ] ||
  options+=(-DGREMLINS_TESTS=OFF -DGREMLINS_BENCHMARKS=OFF -DGREMLINS_MPI=OFF)
command -v ccache >/dev/null && options+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$build" "${options[@]}" >/dev/null
cmake --build "$build" -j"${GREMLINS_JOBS:-2}" --target "${targets[@]}"
[ "$seconds" = 0 ] && exit 0

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  dict=()
  [ -f "fuzz/dict/$t.dict" ] && dict=(-dict="fuzz/dict/$t.dict")
  if [ -d "fuzz/regressions/$t" ]; then
    echo "== $t: regression inputs (fuzz/regressions/$t)"
    if ! "$build/fuzz/$t" -timeout="$timeout_s" -rss_limit_mb=4096 fuzz/regressions/$t/* \
        >"$build/$t.regressions.log" 2>&1; then
      failed+=("$t (regressions)")
      tail -n 40 "$build/$t.regressions.log"
    fi
  fi
  echo "== $t: ${seconds} s"
  if ! "$build/fuzz/$t" "$work" "fuzz/corpus/$t" "${dict[@]}" -max_total_time="$seconds" \
      -timeout="$timeout_s" -rss_limit_mb=4096 -max_len=8192 -print_final_stats=1 \
      -artifact_prefix="$findings/" >"$build/$t.log" 2>&1; then
    failed+=("$t")
    tail -n 40 "$build/$t.log"
  fi
  grep -E '^#[0-9]+.*(DONE|pulse)' "$build/$t.log" | tail -n 1 || true
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$build/$t.log" || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing found problems in: ${failed[*]} (inputs in $build/findings/)" >&2
  exit 1
fi
echo "fuzzing: ${#targets[@]} targets, ${seconds} s each, no findings"
