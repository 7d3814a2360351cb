/* internal.h - what the detector's parts share; not installed. */
#ifndef CRPFB_INTERNAL_H
#define CRPFB_INTERNAL_H

#include "crpfb/crpfb_detector.h"
#include "kernels/lfm.h"

#define CRPFB__MAGIC 0x43525046u /* "CRPF" */

/* Lanes of a set of particles: particle i (i0 + j*di) of filter m (m0 + j*dm)
 * for lane j < count. A chunk of one-particle filters is (m0, 1, 0, 0), the
 * N particles of filter m are (m, 0, 0, 1). */
typedef struct crpfb__lanes {
    uint32_t m0, dm, i0, di;
    uint32_t count;
} crpfb__lanes;

/* One bank run over one block of the window. */
typedef struct crpfb__run {
    const crpfb_detector *det;
    const crpfb_real *z;      /* the block's K*L complex samples */
    const crpfb_real *energy; /* the block's ||z_k||^2, K values */
    uint32_t p;               /* the window block, 0..P-1 */
    crpfb_real *scratch;      /* one thread's lanes x CRPFB__SCRATCH_ARRAYS reals */
    /* when not NULL, the estimate of every step is recorded here (K values) */
    crpfb_real *freq, *chirp, *local, *dcost;
} crpfb__run;

/* Initial states of the lanes (prior.c). */
void crpfb__prior_draw(const crpfb_detector *det, uint32_t block, const crpfb__lanes *ln,
                       crpfb_real *f, crpfb_real *c);

/* Dynamics (dynamics.c). The normals of steps k = 4g+1 .. 4g+4 of the lanes
 * into v[0..3] (each count long, sigma_v applied); one step with normals v;
 * or one step k >= 1 drawing its own normals (one block per lane per step:
 * simpler, for filters whose lanes change between steps). */
void crpfb__normals4(const crpfb_detector *det, uint32_t block, uint32_t g,
                     const crpfb__lanes *ln, crpfb_real *const v[4]);
void crpfb__advance(const crpfb_detector *det, uint32_t count, const crpfb_real *v,
                    crpfb_real *f, crpfb_real *c);
void crpfb__propagate(const crpfb_detector *det, uint32_t block, uint32_t k,
                      const crpfb__lanes *ln, crpfb_real *f, crpfb_real *c);

/* N == 1: filters m0 .. m0+count-1, count <= det->lanes; their cumulated
 * costs go to cost[0 .. count-1] (bank.c). With recording, lane 0's
 * trajectory is recorded. */
void crpfb__bank_run(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost);

/* N == 1, CRPFB_EVAL_GRID: the cumulated grid costs of all M filters of
 * the block into cost[0 .. M-1] (bank_grid.c). */
void crpfb__bank_grid_run(const crpfb__run *r, crpfb_real *cost);

/* N > 1: filter m with resampling; returns its cumulated cost (crpf.c). */
crpfb_real crpfb__crpf_run(const crpfb__run *r, uint32_t m);

/* Carve the kernel's scratch out of a lanes-long slice set. */
static inline void crpfb__lfm_scratch_at(crpfb_real *base, size_t lanes, crpfb__lfm_scratch *s)
{
    s->hr = base;
    s->hi = base + lanes;
    s->rr = base + 2 * lanes;
    s->ri = base + 3 * lanes;
    s->dr = base + 4 * lanes;
    s->di = base + 5 * lanes;
}

#endif /* CRPFB_INTERNAL_H */
