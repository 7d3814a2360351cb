/*
 * crpf.c - one cost-reference particle filter with N > 1 particles
 * (the CRPF-detector baseline, and banks of small filters).
 *
 * Per step: resample by mu(C) ~ C^-q, propagate, add the incremental cost,
 * take the least-cost particle as the estimate; the filter's cumulated cost
 * is the sum of the estimates' incremental costs (paper eqs. 10-13).
 */
#include "core/internal.h"
#include "rng/rng_map.h"

static crpfb_real pow_uint(crpfb_real x, uint32_t q)
{
    crpfb_real r = 1;
    while (q) {
        if (q & 1u)
            r *= x;
        x *= x;
        q >>= 1;
    }
    return r;
}

/*
 * Multinomial resampling with weights ((C'min + d) / (C' + d))^q, C' the
 * cost clamped at 0 and d = 1e-6 max(C'max, 1e-30): the paper's C^-q guarded
 * against C = 0, relative to the best particle so nothing overflows (the best
 * weight is 1). Draw j takes the first i whose cumulated weight exceeds u_j
 * times the total.
 */
static void resample(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N, crpfb_real *f,
                     crpfb_real *c, crpfb_real *C, crpfb_real *nf, crpfb_real *nc,
                     crpfb_real *nC, crpfb_real *cw)
{
    const crpfb_detector *det = r->det;
    crpfb_real cmin, cmax, delta, base, total = 0;
    uint32_t i, j;
    cmin = cmax = C[0] > 0 ? C[0] : 0;
    for (i = 1; i < N; i++) {
        crpfb_real x = C[i] > 0 ? C[i] : 0;
        cmin = x < cmin ? x : cmin;
        cmax = x > cmax ? x : cmax;
    }
    delta = (crpfb_real)1e-6 * (cmax > (crpfb_real)1e-30 ? cmax : (crpfb_real)1e-30);
    base = cmin + delta;
    for (i = 0; i < N; i++) {
        crpfb_real x = C[i] > 0 ? C[i] : 0;
        total += pow_uint(base / (x + delta), det->cfg.q);
        cw[i] = total;
    }
    for (j = 0; j < N; j++) {
        uint32_t w[4], lo = 0, hi = N - 1;
        crpfb_real target;
        crpfb_rng_draw(&det->rng, det->cfg.seed, j, m, k, r->p, CRPFB_STREAM_RESAMPLE, w);
        target = crpfb__uniform(w[0]) * total;
        while (lo < hi) { /* first i with cw[i] > target; N - 1 if none */
            uint32_t mid = lo + (hi - lo) / 2;
            if (cw[mid] > target)
                hi = mid;
            else
                lo = mid + 1;
        }
        nf[j] = f[lo];
        nc[j] = c[lo];
        nC[j] = C[lo];
    }
    for (j = 0; j < N; j++) {
        f[j] = nf[j];
        c[j] = nc[j];
        C[j] = nC[j];
    }
}

crpfb_real crpfb__run_crpf(const crpfb__run *r, uint32_t m)
{
    const crpfb_detector *det = r->det;
    const crpfb__kernels *kern = det->kernels;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block;
    const uint32_t N = det->cfg.particles;
    const size_t lanes = CRPFB__PAD(N);
    crpfb_real ccum = 0;
    crpfb__scratch s;
    crpfb__lanes ln;
    size_t j;
    uint32_t k;

    crpfb__scratch_at(r->scratch, lanes, &s);
    ln.m0 = m;
    ln.dm = 0;
    ln.i0 = 0;
    ln.di = 1;
    ln.count = N;
    for (j = 0; j < lanes; j++)
        s.f[j] = s.c[j] = s.C[j] = 0;
    crpfb__prior_draw(det, r->p, &ln, s.f, s.c);

    for (k = 0; k < K; k++) {
        const crpfb_real E = r->energy[k];
        uint32_t best = 0, i;
        if (k > 0) {
            /* the extra arrays hold the resampler's copies, then the normals
             * of steps 4g+1 .. 4g+4 (of which this step takes one) */
            resample(r, m, k, N, s.f, s.c, s.C, s.extra[0], s.extra[1], s.extra[2], s.extra[3]);
            crpfb__normals4(det, r->p, (k - 1) >> 2, &ln, s.extra);
            crpfb__step_with(det, N, s.extra[(k - 1) & 3u], s.f, s.c);
        }
        kern->lfm_correlate(r->z + (size_t)2 * k * L, L, det->ts, s.f, s.c, s.loc, lanes, &s.lfm);
        for (i = 0; i < N; i++) {
            s.C[i] += E - s.loc[i];
            if (s.C[i] < s.C[best])
                best = i;
        }
        ccum += E - s.loc[best];
        if (r->freq != NULL) {
            r->freq[k] = s.f[best];
            r->chirp[k] = s.c[best];
            r->local[k] = s.loc[best];
            r->dcost[k] = E - s.loc[best];
        }
    }
    return ccum;
}
