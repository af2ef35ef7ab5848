#!/usr/bin/env bash
# Installs a configured and built cosim build folder into a temporary prefix and builds
# and runs against it tests/install_consumer and then examples/custom_controller, programs
# that see the package through CMAKE_PREFIX_PATH only (find_package(cosim), cosim::cosim).
# Used by CI (.ci/run).
#
#   scripts/check_install.sh [BUILD_DIR]     default: build
#   environment: COSIM_KEEP_INSTALL=1 keeps the temporary folder (its path is printed)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-build}
case "$build_dir" in /*) ;; *) build_dir="$PWD/$build_dir" ;; esac
if [ ! -f "$build_dir/cmake_install.cmake" ]; then
  echo "check_install: $build_dir is not a configured cosim build folder" >&2
  exit 2
fi

work=$(mktemp -d)
if [ "${COSIM_KEEP_INSTALL:-0}" = 1 ]; then
  echo "check_install: keeping $work"
else
  trap 'rm -rf "$work"' EXIT
fi
prefix="$work/prefix"
libdir=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:PATH=//p' "$build_dir/CMakeCache.txt")

layers=(core lti engine models controllers assembly analysis)
# The libraries, usually up to date already.
cmake --build "$build_dir" --target "${layers[@]/#/cosim_}" >"$work/build.log" ||
  { cat "$work/build.log" >&2; exit 1; }
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
expected=(include/cosim/cosim.hpp include/cosim/version.hpp include/cosim/engine/simulator.hpp
          "$libdir/cmake/cosim/cosimConfig.cmake" "$libdir/cmake/cosim/cosimConfigVersion.cmake"
          "$libdir/cmake/cosim/cosimTargets.cmake" "$libdir/cmake/cosim/cosimArchives.cmake")
for layer in "${layers[@]}"; do
  expected+=("$libdir/libcosim_$layer.a")
done
expected+=("$libdir/cosim/libcosim_expr.so")
for f in "${expected[@]}"; do
  [ -f "$prefix/$f" ] || { echo "check_install: $f is not installed" >&2; exit 1; }
done
# The package is the libraries only: nothing of app/ (its headers, cosim_app, the command).
if [ -e "$prefix/include/app" ] || [ -e "$prefix/$libdir/libcosim_app.a" ] || [ -e "$prefix/bin" ]
then
  echo "check_install: the package holds parts of the app" >&2
  exit 1
fi
files=$(grep -c -E '^-- (Installing|Up-to-date):' "$work/install.log")
echo "check_install: installed $files files into $prefix"

# Configures, builds and runs one consumer project against nothing but the prefix: no
# package registry, its own build folder. $1: its source folder; $2: its build folder name
# under $work; $3: the program to run, with the arguments that follow.
consume() {
  local source=$1 name=$2 build="$work/$2" program=$3
  shift 3
  if ! cmake -S "$source" -B "$build" -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/$name-configure.log" 2>&1; then
    cat "$work/$name-configure.log" >&2
    echo "check_install: $name does not configure against the package" >&2
    exit 1
  fi
  local found
  found=$(sed -n 's/^cosim_DIR:PATH=//p' "$build/CMakeCache.txt")
  if [ "$found" != "$prefix/$libdir/cmake/cosim" ]; then
    echo "check_install: $name found cosim in '$found', not in the prefix" >&2
    exit 1
  fi
  grep -- '-- cosim ' "$work/$name-configure.log" || true
  cmake --build "$build"
  "$build/$program" "$@" | tee "$work/$name-run.log"
}

# With a scenario of an `ode` component: the expression module must come from the prefix.
consume "$root/tests/install_consumer" consumer install_consumer \
  "$root/scenarios/pendulum/swing_up_and_balance.yaml"
module=$(sed -n 's/^expression module: //p' "$work/consumer-run.log")
if [ "$module" != "$prefix/$libdir/cosim/libcosim_expr.so" ]; then
  echo "check_install: the consumer loaded the expression module '$module', not the prefix's" >&2
  exit 1
fi
echo "check_install: the consumer built against the package and ran"
# A program with its own controller and component types, checked against built-in ones.
consume "$root/examples/custom_controller" custom_controller custom_controller
echo "check_install: examples/custom_controller built against the package and ran"
