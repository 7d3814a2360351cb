/* internal.h - what the detector's parts share: the private fields, one
 * block's run, one thread's scratch, the workspace's layout table; not
 * installed. Every file of src/ that reads the detector includes it first
 * (it opens the private fields of crpfb_detector to the library). The
 * bottom of the detector: nothing here calls the folders above it. */
#ifndef CRPFB_INTERNAL_H
#define CRPFB_INTERNAL_H

#define CRPFB_ALLOW_PRIVATE_ACCESS
#include "crpfb/crpfb_detector.h"
#include "crpfb/crpfb_kernels.h"
#include "kernels/kernels.h"

#define CRPFB__MAGIC 0x43525046u /* "CRPF" */

/* A function kept out of line: a static function called once is merged into
 * its caller, frames and all; some pairs of frames would exceed the stack
 * budget of the firmware build (512 B a frame) together. */
#if defined(__GNUC__)
#define CRPFB__NOINLINE __attribute__((noinline))
#else
#define CRPFB__NOINLINE
#endif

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

/* Thread t's part of the scratch segment. */
static inline crpfb_real *crpfb__thread_scratch(const crpfb_detector *det, unsigned t)
{
    return det->scratch + (size_t)t * det->lanes * CRPFB__SCRATCH_ARRAYS;
}

/* The layout table (workspace.c). The core segments' bytes for M costs kept
 * per block and `lanes` scratch lanes per thread (every other entry of
 * bytes set to 0); the offsets of all segments in address order from their
 * bytes (either array may be the caller's), and the total. */
void crpfb__core_segments(const crpfb_config *cfg, uint64_t M, uint64_t lanes,
                          uint64_t bytes[CRPFB_SEG_COUNT]);
uint64_t crpfb__workspace_place(const uint64_t bytes[CRPFB_SEG_COUNT],
                                uint64_t off[CRPFB_SEG_COUNT]);
const char *crpfb__segment_name(int id);

#endif /* CRPFB_INTERNAL_H */
