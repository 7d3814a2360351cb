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
#include "core/limits.h"
#include "math/mathx.h"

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
            if (N > 1)
                crpfb__resample(r, m, k, N, &s);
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

/* The resampler's options; the FB-CRPF resamples the same way. */
crpfb_status crpfb__crpf_check(const crpfb_config *cfg)
{
    const uint64_t steps = cfg->crpf.imh_steps != 0 ? cfg->crpf.imh_steps : CRPFB_IMH_STEPS_DEFAULT;
    if (cfg->crpf.resampler < CRPFB_RESAMPLE_MULTINOMIAL || cfg->crpf.resampler > CRPFB_RESAMPLE_IMH)
        return CRPFB_E_RESAMPLER;
    if (cfg->crpf.groups > cfg->particles)
        return CRPFB_E_GROUPS;
    /* sampler s draws with counters s B + slot .. : all below 2^31 */
    if (cfg->crpf.resampler == CRPFB_RESAMPLE_IMH &&
        (uint64_t)crpfb__groups(cfg) * steps + cfg->particles > CRPFB__INDEX_MAX)
        return CRPFB_E_IMH_STEPS;
    if (!crpfb__finite(cfg->crpf.rna_exchange) || cfg->crpf.rna_exchange < 0.0 ||
        cfg->crpf.rna_exchange > 1.0)
        return CRPFB_E_RNA_EXCHANGE;
    return CRPFB_OK;
}

static void run_filter(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost)
{
    (void)count; /* chunks of one filter */
    cost[0] = crpfb__run_crpf(r, m0);
}

/* M filters of N > 1 particles with resampling (the CRPF-detector: M = 1). */
const crpfb__algo crpfb__algo_crpf = {
    "crpf", CRPFB__ALGO_REPLAY_ALONE,
    crpfb__crpf_check, crpfb__bank_filters, crpfb__bank_lanes, NULL, NULL,
    crpfb__chunk_one, run_filter, crpfb__run_crpf, NULL,
};
