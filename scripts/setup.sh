#!/usr/bin/env bash
# Installs nrtrack's build dependencies (Debian packages), then configures and builds it in
# ./build (Release). Safe to run again: it only rebuilds what changed.
#   scripts/setup.sh                 # dependencies + build
#   BUILD_DIR=out scripts/setup.sh   # another build folder
#   CMAKE_ARGS="-DNRTRACK_SANITIZE=address,undefined" BUILD_DIR=build-asan scripts/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake ninja-build g++ libeigen3-dev libnlopt-cxx-dev libcli11-dev libyaml-cpp-dev
          libspdlog-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev)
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
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" ${CMAKE_ARGS:-} > /dev/null
cmake --build "$build_dir" -j"$(nproc)"
echo "built: $build_dir/bin/nrtrack (plugins in $build_dir/lib/nrtrack/plugins)"
