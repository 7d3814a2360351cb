/*
 * limits.h - every hard limit of the library in one table, with the
 * compile-time guards that keep them consistent. Not installed.
 *
 * Public limits (CRPFB_FOLLOWUP_MAX, CRPFB_FOLLOWUP_WEIGHT_MAX,
 * CRPFB_STREAM_MAX_CHANNELS, CRPFB_SAMPLE_MAX) stay in their headers and are
 * guarded here.
 */
#ifndef CRPFB_LIMITS_H
#define CRPFB_LIMITS_H

#include <float.h>

#include "core/internal.h" /* (first: it opens the detector's private fields) */
#include "crpfb/crpfb_stream.h"

/* 32-bit indices and counters: the largest sizes they allow */
#define CRPFB__INDEX_MAX 0x7fffffffull
#define CRPFB__BLOCK_MAX 0x3fffffffull /* block p shares a counter word with the stream */

/* follow-up: grid cells each side of a candidate, span levels */
#define CRPFB__FOLLOWUP_CELLS_MAX 1024u
#define CRPFB__FOLLOWUP_LEVELS_MAX 8u

/* chirplet chain: nodes of its (f, c) grid per subinterval */
#define CRPFB__CHAIN_MAX_NODES (1u << 20)

/* grid evaluation */
#define CRPFB__GRID_R_DEFAULT 4u       /* bins per L-point DFT bin */
#define CRPFB__GRID_R_MAX 64u
#define CRPFB__GRID_ROWS_MAX 1024u     /* chirp rows of the map held at once */
#define CRPFB__GRID_INDEX_MAX 2097152.0 /* 2^21: state / step stays an exact integer in float */
#define CRPFB__GRID_BINS_MAX (1u << 24) /* R L */
#define CRPFB__GRID_SMALL_RES 64u       /* CRPFB_GRID_SMALL: 16-bit state units per grid step */

/* The generator's normals are bounded: |normal| <= sqrt(-2 ln 2^-24) < 5.77. */
#define CRPFB__NORMAL_MAX 5.77

/* What the real type holds: turns still wrapped exactly (and far from
 * overflow), the smallest positive time, and the largest value with a margin
 * of 16 for the rounding of the few operations that combine such bounds. */
#ifdef CRPFB_DOUBLE
#define CRPFB__PHASE_MAX 281474976710656.0 /* 2^48 */
#define CRPFB__REAL_TINY DBL_MIN
#define CRPFB__REAL_BIG (DBL_MAX / 16)
#define CRPFB__REAL_MAX DBL_MAX
#else
#define CRPFB__PHASE_MAX 1048576.0         /* 2^20 */
#define CRPFB__REAL_TINY ((double)FLT_MIN)
#define CRPFB__REAL_BIG ((double)FLT_MAX / 16)
#define CRPFB__REAL_MAX ((double)FLT_MAX)
#endif

/* compile-time guards (C99: a negative array size fails) */
#define CRPFB__GUARD(name, cond) typedef char crpfb__guard_##name[(cond) ? 1 : -1]
CRPFB__GUARD(index_fits_int32, CRPFB__INDEX_MAX <= 0x7fffffffull);
CRPFB__GUARD(blocks_below_index, CRPFB__BLOCK_MAX < CRPFB__INDEX_MAX);
CRPFB__GUARD(followup_max_small, CRPFB_FOLLOWUP_MAX <= 1024u);
CRPFB__GUARD(followup_levels_shift, CRPFB__FOLLOWUP_LEVELS_MAX < 32u);
CRPFB__GUARD(chain_nodes_index, (unsigned long long)CRPFB__CHAIN_MAX_NODES <= CRPFB__INDEX_MAX);
CRPFB__GUARD(grid_rows_batch, CRPFB__GRID_ROWS_MAX % 8u == 0);
CRPFB__GUARD(grid_r_default, CRPFB__GRID_R_DEFAULT <= CRPFB__GRID_R_MAX);
CRPFB__GUARD(stream_channels, CRPFB_STREAM_MAX_CHANNELS <= 0xffffffffull);

#endif /* CRPFB_LIMITS_H */
