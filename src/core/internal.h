/* internal.h - what the detector's parts share; not installed. Every file of
 * src/ that reads the detector includes it first (it opens the private
 * fields of crpfb_detector to the library). */
#ifndef CRPFB_INTERNAL_H
#define CRPFB_INTERNAL_H

#define CRPFB_ALLOW_PRIVATE_ACCESS
#include "crpfb/crpfb_detector.h"
#include "crpfb/crpfb_kernels.h"
#include "kernels/kernels.h"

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

/* One thread's scratch, named: the CRPFB__SCRATCH_ARRAYS arrays of `lanes`
 * reals each (crpfb__scratch_at carves them in this order). */
typedef struct crpfb__scratch {
    crpfb_real *f, *c, *C, *loc; /* state, cumulated cost, local metric */
    crpfb__lfm_scratch lfm;      /* six arrays of the LFM kernel */
    crpfb_real *extra[4];        /* normals of four steps (N = 1), or the
                                    resampler's copies of f, c, C and its CDF */
} crpfb__scratch;

static inline void crpfb__scratch_at(crpfb_real *base, size_t lanes, crpfb__scratch *s)
{
    crpfb_real *const a[CRPFB__SCRATCH_ARRAYS] = {
        base,             base + lanes,     base + 2 * lanes,  base + 3 * lanes,
        base + 4 * lanes, base + 5 * lanes, base + 6 * lanes,  base + 7 * lanes,
        base + 8 * lanes, base + 9 * lanes, base + 10 * lanes, base + 11 * lanes,
        base + 12 * lanes, base + 13 * lanes};
    s->f = a[0];
    s->c = a[1];
    s->C = a[2];
    s->loc = a[3];
    s->lfm.hr = a[4];
    s->lfm.hi = a[5];
    s->lfm.rr = a[6];
    s->lfm.ri = a[7];
    s->lfm.dr = a[8];
    s->lfm.di = a[9];
    s->extra[0] = a[10];
    s->extra[1] = a[11];
    s->extra[2] = a[12];
    s->extra[3] = a[13];
}

/* The layout table (workspace.c): offsets and used bytes of every segment
 * (either may be NULL); returns the total. */
uint64_t crpfb__workspace_carve(const crpfb_config *cfg, uint64_t off[CRPFB_SEG_COUNT],
                                uint64_t bytes[CRPFB_SEG_COUNT]);
uint64_t crpfb__scratch_lanes(const crpfb_config *cfg);

/* Initial states of the lanes (prior.c). */
void crpfb__prior_draw(const crpfb_detector *det, uint32_t p, const crpfb__lanes *ln,
                       crpfb_real *f, crpfb_real *c);

/* Dynamics (dynamics.c). The normals of steps k = 4g+1 .. 4g+4 of the lanes
 * into v[0..3] (each count long, padded to CRPFB_LANES, sigma_v applied); one
 * step of every lane with normals v; or one step k >= 1 drawing its own
 * normals lane by lane (for filters whose lanes change between steps, and
 * for replaying one trajectory: the same numbers as the batched draw). */
void crpfb__normals4(const crpfb_detector *det, uint32_t p, uint32_t g, const crpfb__lanes *ln,
                     crpfb_real *const v[4]);
void crpfb__step_with(const crpfb_detector *det, uint32_t count, const crpfb_real *v,
                      crpfb_real *f, crpfb_real *c);
/* The K states (f_k, c_k) of one-particle filter m of block p (dynamics.c). */
void crpfb__trajectory(const crpfb_detector *det, uint32_t p, uint32_t m, crpfb_real *f,
                       crpfb_real *c);
void crpfb__step_draw(const crpfb_detector *det, uint32_t p, uint32_t k, const crpfb__lanes *ln,
                      crpfb_real *f, crpfb_real *c);

/* N == 1: filters m0 .. m0+count-1, count <= det->lanes; their cumulated
 * costs go to cost[0 .. count-1] (bank.c). With recording, lane 0's
 * trajectory is recorded. */
void crpfb__run_chunk_n1(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost);

/* N == 1, CRPFB_EVAL_GRID: the cumulated grid costs of all M filters of
 * the block into cost[0 .. M-1] (bank_grid.c). */
void crpfb__run_grid(const crpfb__run *r, crpfb_real *cost);

/* N > 1: filter m with resampling; returns its cumulated cost (crpf.c). */
crpfb_real crpfb__run_crpf(const crpfb__run *r, uint32_t m);

/* Thread t's part of the scratch segment (detector.c). */
crpfb_real *crpfb__thread_scratch(const crpfb_detector *det, unsigned t);

/* Follow-up statistic of block p after its bank run (followup.c): the best
 * candidate's score over the spans and levels. */
crpfb_real crpfb__followup(const crpfb_detector *det, const crpfb_real *zb, uint32_t p);

/* Whether cfg has a front end to apply (front_end_shape in (0, 1)), and the
 * front end itself: n complex samples z into out (front_end.c). */
int crpfb__front_end_active(const crpfb_config *cfg);
void crpfb__front_end(const crpfb_config *cfg, const crpfb_real *z, size_t n, crpfb_real *out);

#endif /* CRPFB_INTERNAL_H */
