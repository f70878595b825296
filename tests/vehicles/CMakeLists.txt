# SPDX-License-Identifier: BSD-3-Clause
# The vehicle YAML files against the plugins' defaults (the defaults' one source is each model's
# parameter struct; the files write them out, or say what they change).
nrtrack_add_test(vehicle_configs_test SOURCES vehicle_configs_test.cpp
  LIBRARIES nrtrack_config nrtrack_plugin_loader)
add_dependencies(vehicle_configs_test blimp quadrotor)
