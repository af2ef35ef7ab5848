#!/usr/bin/env bash
# Sets up (only the packages that building and running need: scripts/setup.sh run), builds
# the cosim command and runs it: scripts/run.sh FILE [cosim run options]
# e.g. scripts/run.sh scenarios/antenna/state_feedback.yaml --set controller.period=0.05
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ $# -lt 1 ]; then
  echo "usage: scripts/run.sh SCENARIO.yaml [--out DIR] [--set key.path=value]..." >&2
  exit 2
fi
"$root/scripts/setup.sh" run >/dev/null
build_dir=${COSIM_BUILD_DIR:-build}
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
cmake --build "$build_dir" --target cosim -j "$(nproc)" >/dev/null
exec "$build_dir/app/cosim" run "$@"
