/* algo.h - what the detectors of src/algo/ share beyond core/internal.h; not installed. */
#ifndef CRPFB_ALGO_INTERNAL_H
#define CRPFB_ALGO_INTERNAL_H

#include "core/internal.h"

/* Groups of the resampler (config.c): cfg->crpf.groups or the scheme's default. */
uint32_t crpfb__groups(const crpfb_config *cfg);

/* Resample the N particles of filter m before step k (resample.c); k is the
 * counter of the step (the backward pass of the FB-CRPF uses k >= K). */
void crpfb__resample(const crpfb__run *r, uint32_t m, uint32_t k, uint32_t N,
                     const crpfb__scratch *s);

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

/* Nodes nf x nc of the chirplet chain's grid; 0 for bad steps (config.c). */
uint32_t crpfb__chain_nodes(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc);

/* Algorithm dispatch for the detector (one block, one filter / the replay). */
static inline crpfb_real crpfb__algo_run(const crpfb__run *r, uint32_t m)
{
    if (r->det->cfg.algorithm == CRPFB_ALGO_FB_CRPF)
        return crpfb__fb_run(r, m);
    if (r->det->cfg.algorithm == CRPFB_ALGO_CHIRPLET_CHAIN)
        return crpfb__chain_run(r);
    return crpfb__run_crpf(r, m);
}

/* Total variation of a track of S segments (f_s, c_s), L samples each. */
double crpfb__track_tv(int kind, const crpfb_real *f, const crpfb_real *c, size_t S, uint32_t L,
                       double ts);

#endif /* CRPFB_ALGO_INTERNAL_H */
