/*
 * bank.c - a chunk of one-particle CRPFs (N = 1), structure of arrays.
 *
 * With one particle there is no resampling: every filter follows its own
 * random trajectory, independent of the data, and its cumulated cost is the
 * sum over the subintervals of ||z_k||^2 - |<z_k, h(f_k, c_k)>|^2.
 */
#include "algo/algo.h"

void crpfb__run_chunk_n1(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost)
{
    const crpfb_detector *det = r->det;
    const crpfb__kernels *kern = det->kernels;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block;
    const size_t lanes = CRPFB__PAD(count);
    crpfb__scratch s;
    crpfb__lanes ln;
    size_t j;
    uint32_t k;

    crpfb__scratch_at(r->scratch, lanes, &s);
    ln.m0 = m0;
    ln.dm = 1;
    ln.i0 = 0;
    ln.di = 0;
    ln.count = count;
    for (j = 0; j < lanes; j++) /* padding lanes stay at f = c = 0 */
        s.f[j] = s.c[j] = s.C[j] = 0;
    crpfb__prior_draw(det, r->p, &ln, s.f, s.c);

    for (k = 0; k < K; k++) {
        const crpfb_real E = r->energy[k];
        if (k > 0) {
            if (((k - 1) & 3u) == 0) /* one draw serves steps 4g+1 .. 4g+4 */
                crpfb__normals4(det, r->p, (k - 1) >> 2, &ln, s.extra);
            crpfb__step_with(det, count, s.extra[(k - 1) & 3u], s.f, s.c);
        }
        kern->lfm_correlate(r->z + (size_t)2 * k * L, L, det->ts, s.f, s.c, s.loc, lanes, &s.lfm);
        for (j = 0; j < lanes; j++)
            s.C[j] += E - s.loc[j];
        if (r->freq != NULL) {
            r->freq[k] = s.f[0];
            r->chirp[k] = s.c[0];
            r->local[k] = s.loc[0];
            r->dcost[k] = E - s.loc[0];
        }
    }
    for (j = 0; j < count; j++)
        cost[j] = s.C[j];
}

crpfb_real crpfb__replay_n1(const crpfb__run *r, uint32_t m)
{
    crpfb_real cost;
    crpfb__run_chunk_n1(r, m, 1, &cost);
    return cost;
}

static uint32_t chunk_lanes(const crpfb_detector *det)
{
    return (uint32_t)det->lanes;
}

/* The paper's detector: M one-particle filters evaluated exactly. Its
 * options are the geometry's, checked by the detector. */
const crpfb__algo crpfb__algo_bank = {
    "bank", CRPFB__ALGO_TRAJECTORIES,
    NULL, crpfb__bank_filters, crpfb__bank_lanes, NULL, NULL,
    chunk_lanes, crpfb__run_chunk_n1, crpfb__replay_n1, NULL,
};
