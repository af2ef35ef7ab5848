#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, docs/fuzzing.md) with clang in build-fuzz/ and runs
# each one from its seed corpus (fuzz/corpus/<name>/, and the shipped scenarios for the
# scenario and --set harnesses) with the YAML dictionary.
#
#   scripts/fuzz.sh [RUNS] [HARNESS...]   RUNS inputs per harness (default 20000), all
#                                         harnesses unless named
# The fuzzer's seed is fixed (-seed=1), so that a run of RUNS inputs is the same run on every
# machine: CI's verdict does not depend on luck. A crash, a leak, a sanitizer report or an
# input slower than 10 s fails the script; libFuzzer writes the input as crash-*, leak-*
# or timeout-* in build-fuzz/findings/<name>/, for a regression test.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${1:-20000}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(scenario signal set complex results)

"$root/scripts/setup.sh" fuzz
build_dir=${COSIM_BUILD_DIR:-build-fuzz}
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build "$build_dir" -j "$(nproc)" --target "${targets[@]}"

for h in "${harnesses[@]}"; do
  corpus="$build_dir/corpus/$h"    # grows with what the fuzzer finds; the seeds stay as they are
  findings="$build_dir/findings/$h"
  mkdir -p "$corpus" "$findings"
  seeds=("$root/fuzz/corpus/$h")
  case "$h" in
    scenario) seeds+=("$root/scenarios"/*) ;;
  esac
  log="$findings/fuzz.log"
  echo "== fuzz_$h: $runs inputs (log: $log)"
  if ! (cd "$findings" &&
        ASAN_OPTIONS=detect_leaks=1 "$build_dir/fuzz/fuzz_$h" -seed=1 -runs="$runs" \
          -dict="$root/fuzz/yaml.dict" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
          -malloc_limit_mb=1024 -print_final_stats=1 "$corpus" "${seeds[@]}" >"$log" 2>&1); then
    tail -n 60 "$log"
    echo "fuzz_$h: FAILED; the input is in $findings" >&2
    exit 1
  fi
  grep -E "^(INFO: seed corpus|stat::number_of_executed_units|stat::peak_rss_mb)" "$log"
done
