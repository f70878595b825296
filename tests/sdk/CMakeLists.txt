# SPDX-License-Identifier: BSD-3-Clause
# The SDK's parameter helpers: the key-to-member table (schema and reader from one list) and
# choices read by name; the explicit integrator (Euler/RK4 steps, tangents, adjoint); sin and
# cos together (nrtrack/sincos.h) against libm.
nrtrack_add_test(sdk_test SOURCES param_table_test.cpp integrator_test.cpp sincos_test.cpp
                 LIBRARIES nrtrack_sdk)
