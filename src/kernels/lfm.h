/* lfm.h - correlation of one subinterval with a set of LFM atoms. */
#ifndef CRPFB_LFM_H
#define CRPFB_LFM_H

#include "crpfb/crpfb_types.h"

/* Per-lane scratch of the kernel, each array `lanes` long. */
typedef struct crpfb__lfm_scratch {
    crpfb_real *hr, *hi; /* atom at the anchor */
    crpfb_real *rr, *ri; /* phase step at the anchor */
    crpfb_real *dr, *di; /* chirp step, constant per subinterval */
} crpfb__lfm_scratch;

/*
 * loc[j] = |<z, h(f[j], c[j])>|^2, j < lanes, for one subinterval z of L
 * complex samples with sample period ts. lanes is a multiple of CRPFB_LANES;
 * f, c, loc and the scratch arrays must not overlap. Lane j's result depends
 * only on f[j], c[j] and z (not on the other lanes or on lanes).
 */
void crpfb__lfm_correlate(const crpfb_real *z, uint32_t L, crpfb_real ts,
                          const crpfb_real *f, const crpfb_real *c, crpfb_real *loc,
                          size_t lanes, const crpfb__lfm_scratch *s);

#endif /* CRPFB_LFM_H */
