/*
 * crpf.c - one cost-reference particle filter with N > 1 particles
 * (the CRPF-detector baseline, the parallel-resampling CRPFs, and banks of
 * small filters).
 *
 * Per step: resample by mu(C) ~ C^-q (resample.c, the configured scheme),
 * propagate, add the incremental cost, take the least-cost particle as the
 * estimate; the filter's cumulated cost is the sum of the estimates'
 * incremental costs (paper eqs. 10-13).
 */
#include "algo/algo.h"

crpfb_real crpfb__crpf_run(const crpfb__run *r, uint32_t m)
{
    const crpfb_detector *det = r->det;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block;
    const uint32_t N = det->cfg.particles;
    crpfb_real ccum = 0;
    crpfb__cloud cl;
    crpfb__lanes ln;
    size_t j;
    uint32_t k;

    crpfb__cloud_at(r->scratch, N, &cl);
    ln.m0 = m;
    ln.dm = 0;
    ln.i0 = 0;
    ln.di = 1;
    ln.count = N;
    for (j = 0; j < cl.lanes; j++)
        cl.f[j] = cl.c[j] = cl.C[j] = 0;
    crpfb__prior_draw(det, r->p, &ln, cl.f, cl.c);

    for (k = 0; k < K; k++) {
        const crpfb_real E = r->energy[k];
        uint32_t best = 0, i;
        if (k > 0) {
            if (N > 1)
                crpfb__resample(r, m, k, N, &cl);
            crpfb__propagate(det, r->p, k, &ln, cl.f, cl.c);
        }
        crpfb__lfm_correlate(r->z + (size_t)2 * k * L, L, det->ts, cl.f, cl.c, cl.loc, cl.lanes,
                             &cl.ks);
        for (i = 0; i < N; i++) {
            cl.C[i] += E - cl.loc[i];
            if (cl.C[i] < cl.C[best])
                best = i;
        }
        ccum += E - cl.loc[best];
        if (r->freq != NULL) {
            r->freq[k] = cl.f[best];
            r->chirp[k] = cl.c[best];
            r->local[k] = cl.loc[best];
            r->dcost[k] = E - cl.loc[best];
        }
    }
    return ccum;
}
