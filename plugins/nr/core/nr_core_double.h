/* SPDX-License-Identifier: BSD-3-Clause */
/* nr_core_double.h - the nr plugin's instantiation of the C core (nr_core.h): double, external
 * names nrtrack_nr_core_*, capacities for any vehicle the plugin accepts. */
#ifndef NRTRACK_NR_CORE_DOUBLE_H
#define NRTRACK_NR_CORE_DOUBLE_H

#include <nrtrack/abi.h>

#define NR_CORE_FLOAT 0
#define NR_CORE_NAME(n) nrtrack_nr_core_##n
#define NR_CORE_API
/* Largest state a vehicle may have (blimp 12, quadrotor 9; raising it only costs memory), and
 * inputs and outputs: the input directions plus the rate direction travel in one jvp call of at
 * most NRTRACK_MAX_TANGENTS tangents. */
#define NR_CORE_MAX_NX 32
#define NR_CORE_MAX_NU (NRTRACK_MAX_TANGENTS - 1)
#define NR_CORE_MAX_NT NRTRACK_MAX_TANGENTS

#ifdef __cplusplus
extern "C" {
#endif
#include "nr_core.h"

/* The fixed-size variants: the same setup and work, sizes nx x nt tangents, nu = ny = 4. */
#define NRTRACK_NR_CORE_VARIANT(v)                                                              \
  int nrtrack_nr_core_##v##_step(const nrtrack_nr_core_setup* s, nrtrack_nr_core_work* w,      \
                                 const double* x, const double* r, const double* rdot,         \
                                 double* u);                                                   \
  int nrtrack_nr_core_##v##_predict(const nrtrack_nr_core_setup* s, nrtrack_nr_core_work* w,   \
                                    const double* x, const double* u);
NRTRACK_NR_CORE_VARIANT(12x4)
NRTRACK_NR_CORE_VARIANT(12x5)
NRTRACK_NR_CORE_VARIANT(9x4)
NRTRACK_NR_CORE_VARIANT(9x5)
#undef NRTRACK_NR_CORE_VARIANT
#ifdef __cplusplus
}
#endif

#endif /* NRTRACK_NR_CORE_DOUBLE_H */
