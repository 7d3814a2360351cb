/*
 * crpf_fb.c - the FB-CRPF (docs/baselines.md §1): a forward CRPF over the
 * block, then a backward CRPF over k = K-1 .. 0 started from the forward
 * output; the backward estimates are the track, so the detector's metric is
 * their GLR Psi and crpfb_result.tv their total variation.
 *
 * Backward step, the exact inverse of the dynamics with the state meaning
 * unchanged (f_k the frequency at the start of subinterval k):
 *     f_k = f_{k+1} - dT c_{k+1} - (dT/2) v,   c_k = c_{k+1} + v.
 * Random words: the backward step from k+1 to k draws as forward step
 * 2K - 1 - k would (counters K+1 .. 2K-1, never used by the forward pass),
 * for both its resampling and its normals; the Gaussian start draws its
 * normals from counter (particle, m, step 1, INIT).
 */
#include "algo/algo.h"
#include "rng/rng_map.h"

/* Normal of particle i for the (virtual) forward step kk >= 1, as crpfb__propagate draws it. */
static crpfb_real step_normal(const crpfb__run *r, uint32_t i, uint32_t m, uint32_t kk)
{
    uint32_t w[4];
    crpfb_real v[4];
    crpfb_rng_draw(&r->det->rng, r->det->cfg.seed, i, m, (kk - 1) >> 2, r->p,
                   CRPFB_STREAM_PROPAGATE, w);
    crpfb__normal_pair(w[0], w[1], &v[0], &v[1]);
    crpfb__normal_pair(w[2], w[3], &v[2], &v[3]);
    return v[(kk - 1) & 3u];
}

/* Backward start around the forward estimate (fe, ce). */
static void gauss_start(const crpfb__run *r, uint32_t m, uint32_t N, crpfb_real fe, crpfb_real ce,
                        const crpfb__scratch *cl)
{
    const crpfb_real sigma = (crpfb_real)r->det->cfg.sigma_v;
    uint32_t i;
    for (i = 0; i < N; i++) {
        uint32_t w[4];
        crpfb_real a, b;
        crpfb_rng_draw(&r->det->rng, r->det->cfg.seed, i, m, 1, r->p, CRPFB_STREAM_INIT, w);
        crpfb__normal_pair(w[0], w[1], &a, &b);
        cl->f[i] = fe + r->det->dT * (crpfb_real)0.5 * sigma * a;
        cl->c[i] = ce + sigma * b;
    }
}

/* Costs C = Delta C(x; z_k) (add = 0) or C += Delta C; returns the best particle. */
static uint32_t score(const crpfb__run *r, uint32_t k, uint32_t N, int add, const crpfb__scratch *cl)
{
    const uint32_t L = r->det->cfg.samples_per_sub;
    const crpfb_real E = r->energy[k];
    uint32_t i, best = 0;
    r->det->kernels->lfm_correlate(r->z + (size_t)2 * k * L, L, r->det->ts, cl->f, cl->c, cl->loc,
                                   CRPFB__PAD(N), &cl->lfm);
    for (i = 0; i < N; i++) {
        cl->C[i] = (add ? cl->C[i] : 0) + (E - cl->loc[i]);
        if (cl->C[i] < cl->C[best])
            best = i;
    }
    return best;
}

static void record(const crpfb__run *r, uint32_t k, uint32_t best, const crpfb__scratch *cl)
{
    if (r->freq == NULL)
        return;
    r->freq[k] = cl->f[best];
    r->chirp[k] = cl->c[best];
    r->local[k] = cl->loc[best];
    r->dcost[k] = r->energy[k] - cl->loc[best];
}

/* Filter m: forward CRPF, backward CRPF from its final cloud; records the
 * backward estimates; returns their cumulated cost. */
static crpfb_real crpfb__fb_run(const crpfb__run *r, uint32_t m)
{
    const crpfb_detector *det = r->det;
    const uint32_t K = det->cfg.subs_per_block, N = det->cfg.particles;
    const crpfb_real dT = det->dT, half = det->dT * (crpfb_real)0.5;
    const crpfb_real sigma = (crpfb_real)det->cfg.sigma_v;
    crpfb__run fwd = *r;
    crpfb__scratch cl;
    crpfb_real ccum;
    uint32_t i, best, k;

    fwd.freq = fwd.chirp = fwd.local = fwd.dcost = NULL; /* the forward pass only starts the backward one */
    (void)crpfb__run_crpf(&fwd, m);
    crpfb__scratch_at(r->scratch, CRPFB__PAD(N), &cl);
    if (det->cfg.fb.backward == CRPFB_BACKWARD_GAUSS) {
        uint32_t fbest = 0;
        for (i = 1; i < N; i++)
            if (cl.C[i] < cl.C[fbest])
                fbest = i;
        gauss_start(r, m, N, cl.f[fbest], cl.c[fbest], &cl);
    }
    /* costs reset: z_K would otherwise count twice */
    best = score(r, K - 1, N, 0, &cl);
    record(r, K - 1, best, &cl);
    ccum = r->energy[K - 1] - cl.loc[best];
    for (k = K - 1; k-- > 0;) {
        const uint32_t kk = 2 * K - 1 - k;
        if (N > 1)
            crpfb__resample(r, m, kk, N, &cl);
        for (i = 0; i < N; i++) {
            crpfb_real v = sigma * step_normal(r, i, m, kk);
            cl.f[i] = cl.f[i] - dT * cl.c[i] - half * v;
            cl.c[i] = cl.c[i] + v;
        }
        best = score(r, k, N, 1, &cl);
        record(r, k, best, &cl);
        ccum += r->energy[k] - cl.loc[best];
    }
    return ccum;
}

static crpfb_status fb_check(const crpfb_config *cfg)
{
    if (cfg->fb.backward < CRPFB_BACKWARD_COPY || cfg->fb.backward > CRPFB_BACKWARD_GAUSS)
        return CRPFB_E_BACKWARD;
    if (cfg->fb.tv_kind < CRPFB_TV_CURVE || cfg->fb.tv_kind > CRPFB_TV_CHIRP)
        return CRPFB_E_TV_KIND;
    return crpfb__crpf_check(cfg);
}

static void run_filter(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost)
{
    (void)count; /* chunks of one filter */
    cost[0] = crpfb__fb_run(r, m0);
}

/* The FB-CRPF's second feature: the total variation of its (backward) track. */
static double fb_tv(const crpfb_detector *det)
{
    return crpfb__track_tv(det->cfg.fb.tv_kind, det->freq, det->chirp,
                           (size_t)det->cfg.blocks * det->cfg.subs_per_block,
                           det->cfg.samples_per_sub, (double)det->ts);
}

const crpfb__algo crpfb__algo_fb_crpf = {
    "fb-crpf", CRPFB__ALGO_REPLAY_ALONE,
    fb_check, crpfb__bank_filters, crpfb__bank_lanes, NULL, NULL,
    crpfb__chunk_one, run_filter, crpfb__fb_run, fb_tv,
};
