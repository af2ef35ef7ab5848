#!/usr/bin/env bash
# Installs what cosim needs from Debian's packages (only what is missing, so a second
# run is fast) and configures the build. Used by run.sh, test.sh and CI.
#
#   scripts/setup.sh [test]     the build, the command and the tests: build/ with the tests
#   scripts/setup.sh run        only what building and running the command needs (what
#                               scripts/run.sh asks for): no catch2, no chromium; a new
#                               build folder is configured without the tests
#                               (-DCOSIM_BUILD_TESTS=OFF), one that has them keeps them
#   scripts/setup.sh fuzz       the libFuzzer harnesses (scripts/fuzz.sh): clang and its
#                               runtime, build-fuzz/ (COSIM_BUILD_DIR) configured with
#                               clang++ and -DCOSIM_FUZZ=ON, no tests, no benchmarks
#   environment: COSIM_BUILD_DIR (default build), COSIM_BUILD_TYPE, COSIM_WERROR=1,
#                COSIM_SANITIZE=1 (AddressSanitizer + UndefinedBehaviorSanitizer),
#                COSIM_LINE_TABLES=1 (debug information as line tables only: a faster build),
#                COSIM_EXTRA_PACKAGES (more Debian packages, e.g. clang-format),
#                COSIM_FUZZ_CMAKE_ARGS (more CMake options for build-fuzz/, e.g. a compiler launcher)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-test}
case "$mode" in
  run | test | fuzz) ;;
  *) echo "usage: scripts/setup.sh [run|test|fuzz]" >&2; exit 2 ;;
esac

# What the build and the command need (README, "Dependencies").
packages=(cmake ninja-build g++ libsundials-dev libeigen3-dev libyaml-cpp-dev
          libcli11-dev nlohmann-json3-dev libmuparser-dev libmatio-dev pkg-config nettle-dev gnuplot-nox
          libopenmpi-dev openmpi-bin)  # mpirun cosim sweep (COSIM_WITH_MPI)
# What only the tests need.
test_packages=(catch2
               chromium)  # the report test renders report.html headless
if [ "$mode" = test ]; then
  packages+=("${test_packages[@]}")
fi
# What only the fuzzing needs: clang with libFuzzer and the sanitizers' runtime.
if [ "$mode" = fuzz ]; then
  packages+=(clang libclang-rt-14-dev)
fi
packages+=(${COSIM_EXTRA_PACKAGES:-})

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
fi

build_dir=${COSIM_BUILD_DIR:-$([ "$mode" = fuzz ] && echo build-fuzz || echo build)}
case "$build_dir" in /*) ;; *) build_dir="$root/$build_dir" ;; esac
if [ "$mode" = fuzz ]; then
  # -O1 and line tables only, as libFuzzer's documentation advises: fast to build and to
  # run, stack traces with lines; NDEBUG is not set, so Eigen's bounds asserts stay on.
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Fuzz \
    -DCMAKE_CXX_FLAGS_FUZZ="-O1 -gline-tables-only" \
    -DCMAKE_CXX_COMPILER=clang++ -DCOSIM_FUZZ=ON -DCOSIM_BUILD_TESTS=OFF \
    -DCOSIM_BUILD_BENCH=OFF ${COSIM_FUZZ_CMAKE_ARGS:-} >/dev/null
  echo "setup: configured $build_dir (the fuzz harnesses, clang)"
  exit 0
fi
tests=OFF
if [ "$mode" = test ]; then
  tests=ON
elif grep -q '^COSIM_BUILD_TESTS:BOOL=ON$' "$build_dir/CMakeCache.txt" 2>/dev/null &&
     installed catch2; then
  tests=ON  # a build folder that test.sh configured stays as it is
fi
cmake -S "$root" -B "$build_dir" -G Ninja \
  -DCMAKE_BUILD_TYPE="${COSIM_BUILD_TYPE:-RelWithDebInfo}" \
  -DCOSIM_BUILD_TESTS="$tests" \
  -DCOSIM_WERROR="$([ "${COSIM_WERROR:-0}" = 1 ] && echo ON || echo OFF)" \
  -DCOSIM_SANITIZE="$([ "${COSIM_SANITIZE:-0}" = 1 ] && echo ON || echo OFF)" \
  -DCOSIM_LINE_TABLES="$([ "${COSIM_LINE_TABLES:-0}" = 1 ] && echo ON || echo OFF)" >/dev/null
echo "setup: configured $build_dir ($([ "$tests" = ON ] && echo "with" || echo "without") the tests)"
