/*
 * bank.c - a chunk of one-particle CRPFs (N = 1), structure of arrays.
 *
 * With one particle there is no resampling: every filter follows its own
 * random trajectory, independent of the data, and its cumulated cost is the
 * sum over the subintervals of ||z_k||^2 - |<z_k, h(f_k, c_k)>|^2.
 */
#include "core/internal.h"

void crpfb__bank_run(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost)
{
    const crpfb_detector *det = r->det;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block;
    const size_t lanes = CRPFB__PAD(count);
    crpfb_real *f = r->scratch, *c = f + lanes, *C = c + lanes, *loc = C + lanes;
    crpfb_real *v[4]; /* normals of four steps, after the kernel's scratch */
    crpfb__lfm_scratch ks;
    crpfb__lanes ln;
    size_t j;
    uint32_t k;

    crpfb__lfm_scratch_at(loc + lanes, lanes, &ks);
    v[0] = loc + 7 * lanes;
    v[1] = v[0] + lanes;
    v[2] = v[1] + lanes;
    v[3] = v[2] + lanes;
    ln.m0 = m0;
    ln.dm = 1;
    ln.i0 = 0;
    ln.di = 0;
    ln.count = count;
    for (j = 0; j < lanes; j++) /* padding lanes stay at f = c = 0 */
        f[j] = c[j] = C[j] = 0;
    crpfb__prior_draw(det, r->p, &ln, f, c);

    for (k = 0; k < K; k++) {
        const crpfb_real E = r->energy[k];
        if (k > 0) {
            if (((k - 1) & 3u) == 0)
                crpfb__normals4(det, r->p, (k - 1) >> 2, &ln, v);
            crpfb__advance(det, count, v[(k - 1) & 3u], f, c);
        }
        crpfb__lfm_correlate(r->z + (size_t)2 * k * L, L, det->ts, f, c, loc, lanes, &ks);
        for (j = 0; j < lanes; j++)
            C[j] += E - loc[j];
        if (r->freq != NULL) {
            r->freq[k] = f[0];
            r->chirp[k] = c[0];
            r->local[k] = loc[0];
            r->dcost[k] = E - loc[0];
        }
    }
    for (j = 0; j < count; j++)
        cost[j] = C[j];
}
