/* threshold_table.c - precomputed thresholds (bootstrap: empty until generated
 * by tools/threshold_table). */
#include <math.h>

#include "crpfb/crpfb_threshold.h"

const crpfb_threshold_entry crpfb__threshold_table[1] = {{0}};
const size_t crpfb__threshold_table_n = 0;
