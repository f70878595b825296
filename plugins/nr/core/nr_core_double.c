/* SPDX-License-Identifier: BSD-3-Clause */
/* nr_core_double.c - the nr plugin's compiled copies of the C core (see nr_core_double.h): the
 * generic one, for any vehicle, and fixed-size variants of step and predict for the shapes of
 * the shipped vehicles, whose passes over the block the compiler unrolls and vectorizes. */
#include "nr_core_double.h"

#define NR_CORE_KEEP
#include "nr_core.c"

#define NR_CORE_VARIANT(n) nrtrack_nr_core_12x4_##n /* blimp, rate term off or at the end state */
#define NR_CORE_FIXED_NX 12
#define NR_CORE_FIXED_NU 4
#define NR_CORE_FIXED_NY 4
#define NR_CORE_FIXED_NT 4
#include "nr_core.c"

#define NR_CORE_VARIANT(n) nrtrack_nr_core_12x5_##n /* blimp, rate term by sensitivity */
#define NR_CORE_FIXED_NX 12
#define NR_CORE_FIXED_NU 4
#define NR_CORE_FIXED_NY 4
#define NR_CORE_FIXED_NT 5
#include "nr_core.c"

#define NR_CORE_VARIANT(n) nrtrack_nr_core_9x4_##n /* quadrotor */
#define NR_CORE_FIXED_NX 9
#define NR_CORE_FIXED_NU 4
#define NR_CORE_FIXED_NY 4
#define NR_CORE_FIXED_NT 4
#include "nr_core.c"

#undef NR_CORE_KEEP
#define NR_CORE_VARIANT(n) nrtrack_nr_core_9x5_##n /* quadrotor, rate term by sensitivity */
#define NR_CORE_FIXED_NX 9
#define NR_CORE_FIXED_NU 4
#define NR_CORE_FIXED_NY 4
#define NR_CORE_FIXED_NT 5
#include "nr_core.c"
