/*
 * check.c - validation and sizes of a configuration. The geometry (the
 * paper's fields) is checked here; every other field by the descriptor of
 * the algorithm or stage it belongs to (detector/registry.c), and the
 * model's bounds by the model (model/bounds.c). In that order: geometry,
 * which algorithm, the model's bounds, the stages' options, the
 * algorithm's options; so a bad paper field has one status whatever the
 * options around it.
 */
#include <math.h>

#include "detector/detector.h"
#include "algo/algo.h"
#include "core/limits.h"
#include "math/mathx.h"
#include "model/model.h"

static crpfb_status check_geometry(const crpfb_config *cfg)
{
    uint64_t samples;
    if (!crpfb__finite(cfg->sample_rate) || cfg->sample_rate <= 0.0)
        return CRPFB_E_SAMPLE_RATE;
    if (cfg->samples_per_sub == 0)
        return CRPFB_E_SAMPLES_PER_SUB;
    if (cfg->subs_per_block == 0)
        return CRPFB_E_SUBS_PER_BLOCK;
    if (cfg->blocks == 0)
        return CRPFB_E_BLOCKS;
    if (cfg->filters == 0)
        return CRPFB_E_FILTERS;
    if (cfg->particles == 0)
        return CRPFB_E_PARTICLES;
    if (!crpfb__finite(cfg->f_min) || !crpfb__finite(cfg->f_max) || cfg->f_min >= cfg->f_max)
        return CRPFB_E_FREQ_RANGE;
    if (cfg->prior < CRPFB_PRIOR_FULL || cfg->prior > CRPFB_PRIOR_COND3)
        return CRPFB_E_PRIOR;
    if (!crpfb__finite(cfg->c_min) || !crpfb__finite(cfg->c_max) || cfg->c_min > cfg->c_max)
        return CRPFB_E_CHIRP_RANGE;
    /* conditions 2 and 3 intersect [c_min, c_max] with a range around 0 */
    if ((cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3) &&
        (cfg->c_min > 0.0 || cfg->c_max < 0.0))
        return CRPFB_E_CHIRP_RANGE;
    if (!crpfb__finite(cfg->sigma_v) || cfg->sigma_v < 0.0)
        return CRPFB_E_SIGMA_V;
    if (cfg->particles > 1 && cfg->q == 0)
        return CRPFB_E_Q;
    samples = (uint64_t)cfg->samples_per_sub * cfg->subs_per_block; /* (each factor < 2^32) */
    if (samples > CRPFB__INDEX_MAX)
        return CRPFB_E_SIZE_OVERFLOW;
    samples *= cfg->blocks;
    if (2u * samples > CRPFB__INDEX_MAX || cfg->blocks > CRPFB__BLOCK_MAX ||
        (uint64_t)cfg->filters * cfg->blocks > CRPFB__INDEX_MAX ||
        (uint64_t)cfg->filters * cfg->particles > CRPFB__INDEX_MAX ||
        (uint64_t)cfg->particles * CRPFB__SCRATCH_ARRAYS * CRPFB_MAX_THREADS > CRPFB__INDEX_MAX)
        return CRPFB_E_SIZE_OVERFLOW;
    return CRPFB_OK;
}

crpfb_status crpfb__config_plan(const crpfb_config *cfg, crpfb__plan *plan)
{
    crpfb_status st;
    int i, s;
    if (cfg == NULL)
        return CRPFB_E_NULL;
    st = check_geometry(cfg);
    if (st != CRPFB_OK)
        return st;
    st = crpfb__algo_find(cfg, &plan->algo);
    if (st != CRPFB_OK)
        return st;
    /* the model's bounds before any option's: the stages' ranges build on
     * them, and a bad paper field gets its status whatever the options */
    st = crpfb__model_check(cfg);
    if (st != CRPFB_OK)
        return st;
    for (s = 0; s < CRPFB__STAGE_COUNT; s++) {
        st = crpfb__stage_find(cfg, plan->algo, s, &plan->stage[s]);
        if (st != CRPFB_OK)
            return st;
    }
    if (plan->algo->check != NULL) {
        st = plan->algo->check(cfg);
        if (st != CRPFB_OK)
            return st;
    }
    /* the layout: the core segments, then each descriptor's own */
    plan->filters = plan->algo->filters(cfg);
    plan->lanes = plan->algo->lanes(cfg);
    crpfb__core_segments(cfg, plan->filters, plan->lanes, plan->bytes);
    if (plan->algo->segments != NULL)
        plan->algo->segments(cfg, plan->bytes);
    for (s = 0; s < CRPFB__STAGE_COUNT; s++)
        if (plan->stage[s] != NULL && plan->stage[s]->segments != NULL)
            plan->stage[s]->segments(cfg, plan->bytes);
    plan->total = crpfb__workspace_place(plan->bytes, NULL);
    for (i = 0; i < CRPFB_SEG_COUNT; i++)
        if (plan->bytes[i] > (uint64_t)SIZE_MAX)
            return CRPFB_E_SIZE_OVERFLOW;
    if (plan->total > (uint64_t)SIZE_MAX)
        return CRPFB_E_SIZE_OVERFLOW; /* a 32-bit size_t cannot hold the workspace */
    return CRPFB_OK;
}

crpfb_status crpfb_config_check(const crpfb_config *cfg)
{
    crpfb__plan plan;
    return crpfb__config_plan(cfg, &plan);
}

size_t crpfb_window_length(const crpfb_config *cfg)
{
    if (crpfb_config_check(cfg) != CRPFB_OK)
        return 0;
    return (size_t)cfg->samples_per_sub * cfg->subs_per_block * cfg->blocks;
}

size_t crpfb_workspace_size(const crpfb_config *cfg)
{
    crpfb__plan plan;
    if (crpfb__config_plan(cfg, &plan) != CRPFB_OK)
        return 0;
    return (size_t)plan.total;
}

crpfb_status crpfb_workspace_layout(const crpfb_config *cfg, crpfb_segment out[CRPFB_SEG_COUNT])
{
    crpfb__plan plan;
    uint64_t off[CRPFB_SEG_COUNT];
    crpfb_status st;
    int i;
    if (cfg == NULL || out == NULL)
        return CRPFB_E_NULL;
    st = crpfb__config_plan(cfg, &plan);
    if (st != CRPFB_OK)
        return st;
    (void)crpfb__workspace_place(plan.bytes, off);
    for (i = 0; i < CRPFB_SEG_COUNT; i++) { /* (the check keeps the total within size_t) */
        out[i].name = crpfb__segment_name(i);
        out[i].offset = (size_t)off[i];
        out[i].bytes = (size_t)plan.bytes[i];
    }
    return CRPFB_OK;
}

crpfb_status crpfb_chain_grid(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc)
{
    crpfb_status st;
    if (cfg == NULL || nf == NULL || nc == NULL)
        return CRPFB_E_NULL;
    st = crpfb_config_check(cfg);
    if (st != CRPFB_OK)
        return st;
#if CRPFB_WITH_CHAIN
    {
        uint32_t a, b;
        if (crpfb__chain_nodes(cfg, &a, &b) == 0)
            return CRPFB_E_CHAIN_GRID;
        *nf = a;
        *nc = b;
        return CRPFB_OK;
    }
#else
    return CRPFB_E_NOT_BUILT;
#endif
}
