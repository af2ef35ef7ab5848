#!/usr/bin/env bash
# Installs what cosim needs from Debian's packages (only what is missing, so a second
# run is fast) and configures the build. Used by run.sh, test.sh and CI.
#
#   scripts/setup.sh            configure build/ (RelWithDebInfo)
#   environment: COSIM_BUILD_DIR (default build), COSIM_BUILD_TYPE, COSIM_WERROR=1,
#                COSIM_SANITIZE=1 (AddressSanitizer + UndefinedBehaviorSanitizer),
#                COSIM_EXTRA_PACKAGES (more Debian packages, e.g. clang-format)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
packages=(cmake ninja-build g++ libsundials-dev libeigen3-dev catch2 libyaml-cpp-dev
          libcli11-dev nlohmann-json3-dev libmatio-dev pkg-config libssl-dev gnuplot-nox
          chromium  # the report test renders report.html headless
          ${COSIM_EXTRA_PACKAGES:-})

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

build_dir=${COSIM_BUILD_DIR:-build}
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
cmake -S "$root" -B "$build_dir" -G Ninja \
  -DCMAKE_BUILD_TYPE="${COSIM_BUILD_TYPE:-RelWithDebInfo}" \
  -DCOSIM_WERROR="$([ "${COSIM_WERROR:-0}" = 1 ] && echo ON || echo OFF)" \
  -DCOSIM_SANITIZE="$([ "${COSIM_SANITIZE:-0}" = 1 ] && echo ON || echo OFF)" >/dev/null
echo "setup: configured $build_dir"
