#!/usr/bin/env bash
# locosim — builds the libFuzzer targets (tests/fuzz) with clang++ and runs each in turn.
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET…]     default 300 s, all targets
# Build: build-fuzz/ (clang++, -fsanitize=fuzzer,address,undefined, UB halts). Corpora and
# dictionaries: build-fuzz/fuzz-work/ (seeded from configs/, models/ and
# tests/fuzz/regressions/ by tests/fuzz/make_corpus.sh; corpora grow across runs). Crash
# inputs: build-fuzz/fuzz-work/artifacts/<target>/. A crash becomes a regression input:
# copy it to tests/fuzz/regressions/<target>/ (ctest fuzz.replay.<target> replays it).
# Environment: FUZZ_JOBS=N runs N targets at once (default 1); FUZZ_MAX_LEN (65536);
# FUZZ_KEEP_GOING=1 runs libFuzzer's fork mode, which goes on after a crash (every crash
# input is kept) instead of stopping at the first.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-300}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario_loader model_loader urdf_loader sweep_loader)
max_len=${FUZZ_MAX_LEN:-65536}
jobs=${FUZZ_JOBS:-1}
extra=()
[ "${FUZZ_KEEP_GOING:-0}" = 1 ] && extra=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)

packages=(clang libclang-rt-14-dev cmake ninja-build
          libsimbody-dev liburdfdom-dev libhdf5-dev libdeflate-dev libeigen3-dev libyaml-cpp-dev libcli11-dev)
source scripts/debian_packages.sh
install_missing_packages "locosim fuzz" "${packages[@]}"

# The library is instrumented for coverage (fuzzer-no-link); the targets link libFuzzer.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" -DLOCOSIM_SANITIZE=ON \
  -DLOCOSIM_BUILD_FUZZERS=ON -DLOCOSIM_BUILD_TESTS=OFF -DLOCOSIM_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/%/_fuzz}"

work=build-fuzz/fuzz-work
tests/fuzz/make_corpus.sh "$work"

run_one() {
  local target=$1 log="$work/$1.log"
  mkdir -p "$work/artifacts/$target"
  local start=$SECONDS status=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-fuzz/tests/fuzz/${target}_fuzz" "$work/corpus/$target" \
      -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
      -dict="$work/$target.dict" -artifact_prefix="$work/artifacts/$target/" \
      -print_final_stats=1 "${extra[@]}" > "$log" 2>&1 || status=$?
  local runs   # the final statistics, or in fork mode the last status line "#N: …"
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' | tail -1 || true)
  [ -n "$runs" ] || runs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#' || true)
  [ -n "$runs" ] || runs="?"
  local crashes
  crashes=$(find "$work/artifacts/$target" -type f | wc -l)
  printf 'locosim fuzz: %-16s %s executions in %d s, exit %d, %d crash input(s) in %s (log %s)\n' \
    "$target" "$runs" $((SECONDS - start)) "$status" "$crashes" "$work/artifacts/$target" "$log"
  if [ "$status" -ne 0 ] && [ "${FUZZ_KEEP_GOING:-0}" != 1 ]; then
    echo "locosim fuzz: $target stopped at its first crash (an open regression input in the seeds stops it at once);" \
         "FUZZ_KEEP_GOING=1 goes on past crashes"
  fi
}

running=0
for target in "${targets[@]}"; do
  run_one "$target" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait
