#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs nrtrack's Debian packages, then configures and builds it in ./build (Release).
# Safe to run again: it only rebuilds what changed.
#   scripts/setup.sh                 # dependencies + nrtrack and its plugins
#   scripts/setup.sh --tests         # also the test tools (GNU parallel, Chromium, Slurm) and the tests
#   BUILD_DIR=out scripts/setup.sh   # another build folder
#   PORTABLE=1 scripts/setup.sh      # runs on any CPU of this architecture (no -march=native)
#   CMAKE_ARGS="-DNRTRACK_SANITIZE=address,undefined" BUILD_DIR=build-asan scripts/setup.sh --tests
set -euo pipefail
cd "$(dirname "$0")/.."

tests=0
for arg in "$@"; do
  case "$arg" in
    --tests) tests=1 ;;
    *) echo "usage: scripts/setup.sh [--tests]" >&2; exit 2 ;;
  esac
done

# Cyclone DDS (cyclonedds-dev, and idlc from cyclonedds-tools) is the DDS link of `fly` and
# `plant --dds`; a build without it leaves those two commands out (docs/fly.md). pybind11,
# the Python headers and NumPy build the Python module `nrtrack` (docs/python.md; pandas, optional,
# makes its logs DataFrames).
packages=(cmake ninja-build g++ libeigen3-dev libnlopt-cxx-dev libcli11-dev libyaml-cpp-dev
          libspdlog-dev nlohmann-json3-dev cyclonedds-dev cyclonedds-tools
          pybind11-dev python3-dev python3-numpy)
# The tests, and what some of them need: GNU parallel (suite and tune shards), Chromium (the
# report page), the Cortex-M4 and aarch64 cross compilers and QEMU (generated code on targets),
# clang and libFuzzer (scripts/fuzz.sh), Slurm and munge (a one-node cluster for the shipped
# Slurm scripts, tests/slurm), pytest (the Python module's tests, tests/python).
# A test whose tool is missing skips with a message naming the package.
test_packages=(libgtest-dev libbenchmark-dev parallel chromium
               gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user
               clang libfuzzer-14-dev slurm-wlm munge python3-pytest)
[ "$tests" -eq 1 ] && packages+=("${test_packages[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_dir="${BUILD_DIR:-build}"
# Without --tests a first configure leaves the tests out (the app and plugins build in a third
# of the time); an existing build folder keeps its choice.
test_args=()
if [ "$tests" -eq 1 ]; then
  test_args=(-DNRTRACK_BUILD_TESTS=ON -DNRTRACK_BUILD_BENCHMARKS=ON)
elif [ ! -f "$build_dir/CMakeCache.txt" ]; then
  test_args=(-DNRTRACK_BUILD_TESTS=OFF -DNRTRACK_BUILD_BENCHMARKS=OFF)
fi
# This build is for this machine, so it is optimised for its CPU (-march=native; the speed
# figures in docs/nr.md). CMake's own default is portable, for builds that are installed or copied.
native=ON
[ "${PORTABLE:-0}" != 0 ] && native=OFF
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "${test_args[@]}" \
  -DNRTRACK_NATIVE_ARCH="$native" ${CMAKE_ARGS:-} > /dev/null
cmake --build "$build_dir" -j"$(nproc)"
echo "built: $build_dir/bin/nrtrack (plugins in $build_dir/lib/nrtrack/plugins; NRTRACK_NATIVE_ARCH=$native)"
