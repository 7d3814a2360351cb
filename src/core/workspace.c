/*
 * workspace.c - the one table of the workspace's layout. crpfb_init carves
 * by it, crpfb_workspace_size sums it, crpfb_workspace_layout reports it,
 * and the test of CRPFB_WORKSPACE_BYTES compares the macro with it.
 */
#include "core/internal.h"
#include "algo/algo.h"
#include "algo/bank_grid.h"

/* The sizes a segment's length depends on, in 64 bits (no overflow for any
 * configuration crpfb_config_check's index limits admit). */
typedef struct sizes {
    uint64_t M, P, PK, lanes, followup, front_end, grid;
    uint64_t K, G; /* chirplet chain: subintervals, grid nodes (G = 0 otherwise) */
} sizes;

static uint64_t n_filters(const sizes *s) { return s->M * s->P; }
static uint64_t n_steps(const sizes *s) { return s->PK; }
static uint64_t n_blocks(const sizes *s) { return s->P; }
static uint64_t n_followup(const sizes *s) { return s->followup; }
static uint64_t n_front_end(const sizes *s) { return s->front_end; }
static uint64_t n_grid(const sizes *s) { return s->grid; }
static uint64_t n_scratch(const sizes *s)
{
    return (uint64_t)CRPFB_MAX_THREADS * s->lanes * CRPFB__SCRATCH_ARRAYS;
}

static uint64_t n_node_scores(const sizes *s)
{
    return s->K * ((s->G + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES);
}
static uint64_t n_node_backs(const sizes *s) { return s->K * s->G; }

typedef struct segment_spec {
    const char *name;
    uint32_t elem_bytes;
    uint64_t (*count)(const sizes *s);
} segment_spec;

/* In address order; the order of crpfb_segment_id and of the macro's terms. */
static const segment_spec layout[CRPFB_SEG_COUNT] = {
    {"cost", sizeof(crpfb_real), n_filters},  {"energy", sizeof(crpfb_real), n_steps},
    {"freq", sizeof(crpfb_real), n_steps},    {"chirp", sizeof(crpfb_real), n_steps},
    {"local", sizeof(crpfb_real), n_steps},   {"dcost", sizeof(crpfb_real), n_steps},
    {"winner", sizeof(uint32_t), n_blocks},   {"scratch", sizeof(crpfb_real), n_scratch},
    {"followup", sizeof(crpfb_real), n_followup},
    {"front_end", sizeof(crpfb_real), n_front_end},
    {"grid", 1, n_grid},
    {"node_score", sizeof(crpfb_real), n_node_scores},
    {"node_back", sizeof(uint32_t), n_node_backs},
};

static uint64_t rup64(uint64_t x)
{
    return (x + (CRPFB_SEGMENT_ALIGN - 1)) & ~(uint64_t)(CRPFB_SEGMENT_ALIGN - 1);
}

/* Grid nodes of the chirplet chain, 0 for the other algorithms. */
static uint64_t chain_nodes(const crpfb_config *cfg)
{
    uint32_t nf, nc;
    return cfg->algorithm == CRPFB_ALGO_CHIRPLET_CHAIN ? crpfb__chain_nodes(cfg, &nf, &nc) : 0;
}

uint64_t crpfb__scratch_lanes(const crpfb_config *cfg)
{
    const uint64_t g = chain_nodes(cfg);
    uint64_t n;
    if (g > 0) /* the chain: one lane per grid node */
        return (g + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES;
    n = cfg->particles == 1 ? (cfg->filters < CRPFB_CHUNK ? cfg->filters : CRPFB_CHUNK)
                                     : cfg->particles;
    return (n + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES;
}

uint64_t crpfb__workspace_carve(const crpfb_config *cfg, uint64_t off[CRPFB_SEG_COUNT],
                                uint64_t bytes[CRPFB_SEG_COUNT])
{
    sizes s;
    uint64_t at = 0;
    int i;
    s.M = crpfb__filters(cfg);
    s.K = cfg->subs_per_block;
    s.G = chain_nodes(cfg);
    s.P = cfg->blocks;
    s.PK = (uint64_t)cfg->blocks * cfg->subs_per_block;
    s.lanes = crpfb__scratch_lanes(cfg);
    /* CRPFB_FOLLOWUP_BYTES: indices and costs of R candidates, and per thread
     * a trajectory, the refined span centres and the longest span (the block
     * with followup_whole) */
    s.followup = cfg->followup.candidates == 0 || cfg->followup.spans == 0
                     ? 0
                     : 2u * (uint64_t)cfg->followup.candidates +
                           (uint64_t)CRPFB_MAX_THREADS *
                               (4u * (uint64_t)cfg->subs_per_block +
                                2u * (uint64_t)cfg->subs_per_block * cfg->samples_per_sub /
                                    (cfg->followup.whole ? 1u : cfg->followup.spans));
    /* CRPFB_FRONT_END_BYTES: the window after the front end */
    s.front_end = crpfb__front_end_active(cfg)
                      ? 2u * s.PK * cfg->samples_per_sub
                      : 0;
    s.grid = 0;
    if (cfg->evaluation == CRPFB_EVAL_GRID) {
        crpfb__grid_plan pl;
        if (crpfb__grid_plan_make(cfg, &pl) == CRPFB_OK)
            s.grid = pl.bytes;
    }
    for (i = 0; i < CRPFB_SEG_COUNT; i++) {
        const uint64_t b = layout[i].count(&s) * layout[i].elem_bytes;
        if (off != NULL)
            off[i] = at;
        if (bytes != NULL)
            bytes[i] = b;
        at += rup64(b);
    }
    return at;
}

crpfb_status crpfb_workspace_layout(const crpfb_config *cfg, crpfb_segment out[CRPFB_SEG_COUNT])
{
    uint64_t off[CRPFB_SEG_COUNT], bytes[CRPFB_SEG_COUNT];
    crpfb_status st;
    int i;
    if (cfg == NULL || out == NULL)
        return CRPFB_E_NULL;
    st = crpfb_config_check(cfg);
    if (st != CRPFB_OK)
        return st;
    (void)crpfb__workspace_carve(cfg, off, bytes);
    for (i = 0; i < CRPFB_SEG_COUNT; i++) { /* (the check keeps the total within size_t) */
        out[i].name = layout[i].name;
        out[i].offset = (size_t)off[i];
        out[i].bytes = (size_t)bytes[i];
    }
    return CRPFB_OK;
}
