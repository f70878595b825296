/* nr_core_double.c - the nr plugin's compiled copy of the C core (see nr_core_double.h). */
#include "nr_core_double.h"

#include "nr_core.c"
