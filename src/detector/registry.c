/*
 * registry.c - the algorithms and stages this build carries (CRPFB_WITH_*,
 * crpfb_config.h). A left-out entry is still listed, without its
 * descriptor, so a configuration asking for it gets CRPFB_E_NOT_BUILT and
 * the linker never pulls its code into the image.
 */
#include "detector/registry.h"

#if CRPFB_WITH_GRID
#define GRID_BANK (&crpfb__algo_grid)
#else
#define GRID_BANK NULL
#endif
#if CRPFB_WITH_CRPF
#define CRPF (&crpfb__algo_crpf)
#else
#define CRPF NULL
#endif
#if CRPFB_WITH_FB_CRPF
#define FB_CRPF (&crpfb__algo_fb_crpf)
#else
#define FB_CRPF NULL
#endif
#if CRPFB_WITH_CHAIN
#define CHAIN (&crpfb__algo_chain)
#else
#define CHAIN NULL
#endif
#if CRPFB_WITH_FRONT_END
#define FRONT_END (&crpfb__stage_front_end)
#else
#define FRONT_END NULL
#endif
#if CRPFB_WITH_FOLLOWUP
#define FOLLOWUP (&crpfb__stage_followup)
#else
#define FOLLOWUP NULL
#endif
#if CRPFB_WITH_WHITEN
#define WHITEN (&crpfb__stage_whiten)
#else
#define WHITEN NULL
#endif

/* (algorithm, evaluation, particles: 1 one, 2 more than one, 0 any) */
static const struct {
    int32_t algorithm, evaluation, particles;
    const crpfb__algo *algo;
} algos[] = {
    {CRPFB_ALGO_BANK, CRPFB_EVAL_EXACT, 1, &crpfb__algo_bank}, /* the paper's: always built */
    {CRPFB_ALGO_BANK, CRPFB_EVAL_GRID, 1, GRID_BANK},
    {CRPFB_ALGO_BANK, CRPFB_EVAL_EXACT, 2, CRPF},
    {CRPFB_ALGO_FB_CRPF, CRPFB_EVAL_EXACT, 0, FB_CRPF},
    {CRPFB_ALGO_CHIRPLET_CHAIN, CRPFB_EVAL_EXACT, 0, CHAIN},
};

crpfb_status crpfb__algo_find(const crpfb_config *cfg, const crpfb__algo **algo)
{
    const int32_t n = cfg->particles == 1 ? 1 : 2;
    size_t i;
    *algo = NULL;
    if (cfg->algorithm < CRPFB_ALGO_BANK || cfg->algorithm > CRPFB_ALGO_CHIRPLET_CHAIN)
        return CRPFB_E_ALGORITHM;
    if (cfg->evaluation != CRPFB_EVAL_EXACT && cfg->evaluation != CRPFB_EVAL_GRID)
        return CRPFB_E_EVALUATION;
    for (i = 0; i < sizeof algos / sizeof algos[0]; i++)
        if (algos[i].algorithm == cfg->algorithm && algos[i].evaluation == cfg->evaluation &&
            (algos[i].particles == 0 || algos[i].particles == n)) {
            *algo = algos[i].algo;
            return algos[i].algo != NULL ? CRPFB_OK : CRPFB_E_NOT_BUILT;
        }
    return CRPFB_E_EVALUATION; /* the grid runs only the one-particle bank */
}

/* What a configuration asks for, known even when the stage is left out:
 * for the front end any shape but off (0 or 1), so that a shape the built
 * stage refuses is not run as the paper's detector either (NaN too). */
static int asks_front_end(const crpfb_config *cfg)
{
    return cfg->front_end.adaptive != 0 ||
           !(cfg->front_end.shape == 0.0 || cfg->front_end.shape == 1.0);
}

static int asks_followup(const crpfb_config *cfg)
{
    return cfg->followup.candidates > 0;
}

static int asks_whiten(const crpfb_config *cfg)
{
    return cfg->whiten.order > 0;
}

static const struct {
    int (*asks)(const crpfb_config *cfg);
    const crpfb__stage *stage;
} stages[CRPFB__STAGE_COUNT] = {
    {asks_whiten, WHITEN},
    {asks_front_end, FRONT_END},
    {asks_followup, FOLLOWUP},
};

crpfb_status crpfb__stage_find(const crpfb_config *cfg, const crpfb__algo *algo, int i,
                               const crpfb__stage **stage)
{
    crpfb_status st;
    *stage = NULL;
    if (stages[i].stage == NULL)
        return stages[i].asks(cfg) ? CRPFB_E_NOT_BUILT : CRPFB_OK;
    st = stages[i].stage->check(cfg, algo);
    if (st == CRPFB_OK && stages[i].stage->active(cfg))
        *stage = stages[i].stage;
    return st;
}
