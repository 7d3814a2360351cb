/* followup_search.h - the follow-up's tabled offset search (followup_search.c); not installed. */
#ifndef CRPFB_FOLLOWUP_SEARCH_H
#define CRPFB_FOLLOWUP_SEARCH_H

#include "core/internal.h"
#include "core/limits.h"

/* Bytes the search adds to the follow-up's segment (its tables and the
 * threads' rows): 0 without a follow-up. */
uint64_t crpfb__followup_search_bytes(const crpfb_config *cfg);

/* Once, after crpfb_init has placed the segment: the phasor tables. */
void crpfb__followup_search_prepare(crpfb_detector *det);

/* The largest |<y, h(df - dc Ts/2, dc)>|^2 / Ls over the follow-up's cells
 * of a span y of Ls (one of the configuration's span lengths) complex
 * samples, planar (Ls real parts, then Ls imaginary parts), with the
 * thread's rows; its cell index (j + nc)(2 nf + 1) + i + nf into *arg, the
 * lowest on ties, the centre when all are 0. */
crpfb_real crpfb__followup_search(const crpfb_detector *det, unsigned thread, const crpfb_real *y,
                                  uint32_t Ls, uint32_t *arg);

#endif /* CRPFB_FOLLOWUP_SEARCH_H */
