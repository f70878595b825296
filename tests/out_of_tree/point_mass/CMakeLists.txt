# SPDX-License-Identifier: BSD-3-Clause
# An out-of-tree vehicle plugin, built only against an installed nrtrack:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<nrtrack prefix> && cmake --build build
#   nrtrack plugins --plugin-dir build
#   nrtrack --plugin-dir build simulate --vehicle point_mass --controller nr --trajectory square
# FILES ship inside the plugin: nr's defaults for this vehicle and its own trajectory.
cmake_minimum_required(VERSION 3.22)
project(nrtrack_point_mass LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(nrtrack REQUIRED)
nrtrack_add_plugin(point_mass SOURCES point_mass_plugin.cpp
  FILES controllers/nr.yaml trajectories/square.yaml)
