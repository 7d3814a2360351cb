/* bank_grid.h - the grid evaluation of a one-particle bank; not installed. */
#ifndef CRPFB_BANK_GRID_H
#define CRPFB_BANK_GRID_H

#include "crpfb/crpfb_detector.h"

/* CRPFB_GRID_TABLE (crpfb_config.h): the grid index of every filter and
 * step stored once at crpfb_init, or drawn again every window.
 * CRPFB_GRID_SMALL: each step's move stored once at crpfb_init in a base-7
 * digit per filter (stored), else drawn every window into 16-bit states. */

/* What a configuration's grid evaluation needs. */
typedef struct crpfb__grid_plan {
    uint32_t R;     /* frequency bins per L-point DFT bin: R L bins over one period 1/ts */
    uint32_t nf;    /* R L */
    double df, dc;  /* grid steps (Hz, Hz/s), configured or derived */
    uint32_t rows;  /* chirp rows of the map held at once (more are done in tiles) */
    size_t lanes;   /* filters padded to CRPFB_LANES */
    uint64_t steps; /* P K */
    uint64_t bytes; /* workspace bytes of the grid's arrays */
    /* CRPFB_GRID_SMALL: f in units of fs / 2^16 (it wraps with the map's
     * period), c in units of dc / 2^cshift; the FFT work in the bank's
     * scratch when it fits there (work_in_scratch); stored: the moves
     * stored (rbits: the row's field in the 16-bit cell, the bin above it),
     * the FFT tables in the scratch too when they fit (tab_in_scratch) */
    uint32_t cshift, work_in_scratch, stored, rbits, tab_in_scratch;
} crpfb__grid_plan;

/*
 * The plan of cfg (whose other fields are already valid): CRPFB_OK, or
 * CRPFB_E_GRID_STEP for a bad grid.df or grid.dc, or (CRPFB_EVAL_GRID) a grid so fine that the indices of the states (bounded by
 * crpfb__state_bounds) do not fit 2^21, or (CRPFB_GRID_SMALL) whose
 * states do not fit 16 bits at a resolution of 1/64 of the grid step.
 */
crpfb_status crpfb__grid_plan_make(const crpfb_config *cfg, crpfb__grid_plan *pl);

#endif /* CRPFB_BANK_GRID_H */
