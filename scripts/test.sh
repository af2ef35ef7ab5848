#!/usr/bin/env bash
# Sets up (the packages of the build and of the tests: scripts/setup.sh test), builds
# everything and runs the whole test suite (ctest).
# Same environment as scripts/setup.sh (COSIM_BUILD_DIR, COSIM_WERROR, COSIM_SANITIZE).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" test
build_dir=${COSIM_BUILD_DIR:-build}
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
cmake --build "$build_dir" -j "$(nproc)"
ctest --test-dir "$build_dir" -j "$(nproc)" --output-on-failure
