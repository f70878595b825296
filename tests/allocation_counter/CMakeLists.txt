# SPDX-License-Identifier: BSD-3-Clause
# The allocation counter of the no-allocation tests. An OBJECT library, so its replacement
# operator new is always linked into the test that uses it (a static archive member that only
# defines operator new would not be pulled in).
add_library(nrtrack_allocation_counter OBJECT allocation_counter.cpp)
target_include_directories(nrtrack_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
