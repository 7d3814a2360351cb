/* algo.h - what the detectors of src/algo/ share beyond core/internal.h; not installed. */
#ifndef CRPFB_ALGO_INTERNAL_H
#define CRPFB_ALGO_INTERNAL_H

#include "core/internal.h"

/* A CRPF's particle arrays inside one thread's scratch (N lanes padded to
 * CRPFB_LANES): state, cost, the kernel's output and scratch, and the
 * resampler's buffers. */
typedef struct crpfb__cloud {
    size_t lanes;
    crpfb_real *f, *c, *C, *loc;
    crpfb_real *nf, *nc, *nC, *cw; /* resampling: new states, then weights/keys */
    crpfb__lfm_scratch ks;
} crpfb__cloud;

static inline void crpfb__cloud_at(crpfb_real *scratch, uint32_t N, crpfb__cloud *cl)
{
    const size_t lanes = CRPFB__PAD(N);
    cl->lanes = lanes;
    cl->f = scratch;
    cl->c = cl->f + lanes;
    cl->C = cl->c + lanes;
    cl->loc = cl->C + lanes;
    crpfb__lfm_scratch_at(cl->loc + lanes, lanes, &cl->ks);
    cl->nf = cl->loc + 7 * lanes;
    cl->nc = cl->nf + lanes;
    cl->nC = cl->nc + lanes;
    cl->cw = cl->nC + lanes;
}

/* Groups of the resampler (config.c): cfg->groups or the scheme's default. */
uint32_t crpfb__groups(const crpfb_config *cfg);

/* Resample the N particles of filter m before step k (resample.c); k is the
 * counter of the step (the backward pass of the FB-CRPF uses k >= K). */
void crpfb__resample(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N,
                     const crpfb__cloud *cl);

/* FB-CRPF filter m: forward CRPF, backward CRPF from its final cloud; records
 * the backward estimates; returns their cumulated cost (crpf_fb.c). */
crpfb_real crpfb__fb_run(const crpfb__run *r, uint32_t m);

/* Chirplet chain over the block of r: records the best chain and returns its
 * cost Sum_k (||z_k||^2 - score) (chirplet_chain.c). Uses the detector's
 * chain segments after the scratch. */
crpfb_real crpfb__chain_run(const crpfb__run *r);

/* Filters per block the detector keeps costs for (the chain ignores cfg->filters). */
static inline uint32_t crpfb__filters(const crpfb_config *cfg)
{
    return cfg->algorithm == CRPFB_ALGO_CHIRPLET_CHAIN ? 1u : cfg->filters;
}

/* Scratch lanes per thread. */
static inline size_t crpfb__lanes_of(const crpfb_config *cfg)
{
    uint32_t nf = 0, nc = 0;
    if (cfg->algorithm != CRPFB_ALGO_CHIRPLET_CHAIN)
        return CRPFB__LANES_FOR(cfg->filters, cfg->particles);
    (void)crpfb_chain_grid(cfg, &nf, &nc);
    return CRPFB__LANES_FOR(1, (size_t)nf * nc);
}

/* Algorithm dispatch for the detector (one block, one filter / the replay). */
static inline crpfb_real crpfb__algo_run(const crpfb__run *r, uint32_t m)
{
    if (r->det->cfg.algorithm == CRPFB_ALGO_FB_CRPF)
        return crpfb__fb_run(r, m);
    if (r->det->cfg.algorithm == CRPFB_ALGO_CHIRPLET_CHAIN)
        return crpfb__chain_run(r);
    return crpfb__crpf_run(r, m);
}

/* Total variation of a track of S segments (f_s, c_s), L samples each. */
double crpfb__track_tv(int kind, const crpfb_real *f, const crpfb_real *c, size_t S, uint32_t L,
                       double ts);

#endif /* CRPFB_ALGO_INTERNAL_H */
