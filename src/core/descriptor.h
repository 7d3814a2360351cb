/*
 * descriptor.h - the tables the detector goes through. Not installed.
 *
 * One descriptor per algorithm (how a block's filters get their costs: the
 * exact bank, the grid bank, CRPFs with resampling, the FB-CRPF, the
 * chirplet chain) and one per stage (the front end before the bank, the
 * follow-up after it), in the manner of the kernel table
 * (kernels/kernels.h). Each owns its configuration check (its own fields
 * only), the bytes of its workspace segments, an optional prepare step and
 * its run functions; the detector (src/detector/) only walks the tables.
 * The registry (detector/registry.c) lists the entries a build carries
 * (CRPFB_WITH_*).
 */
#ifndef CRPFB_DESCRIPTOR_H
#define CRPFB_DESCRIPTOR_H

#include "core/internal.h"

/* flags of an algorithm */
#define CRPFB__ALGO_TRAJECTORIES 1u /* one-particle filters whose trajectories do not depend
                                       on the data (crpfb_filter_trajectory, the follow-up) */
#define CRPFB__ALGO_REPLAY_ALONE 2u /* with one filter the replay alone gives the block's cost */

typedef struct crpfb__algo {
    const char *name; /* which configurations it runs: the registry's table says */
    unsigned flags;
    /* its own options (the geometry is already valid): CRPFB_OK or a status */
    crpfb_status (*check)(const crpfb_config *cfg);
    /* filters whose costs are kept per block (M, or 1 for the chain), and
     * the lanes of one thread's scratch */
    uint32_t (*filters)(const crpfb_config *cfg);
    uint64_t (*lanes)(const crpfb_config *cfg);
    /* bytes of its own segments beyond the core ones (may be NULL) */
    void (*segments)(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT]);
    /* once, after crpfb_init has placed the segments (may be NULL) */
    void (*prepare)(crpfb_detector *det);
    /* filters m0 .. m0 + count - 1 of r's block: cumulated costs into
     * cost[0 .. count-1]. chunk(det) filters at a time, spread over threads;
     * chunk 0: all filters in one call on one thread */
    uint32_t (*chunk)(const crpfb_detector *det);
    void (*run)(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost);
    /* filter m again, recording its estimates into r; returns its cost */
    crpfb_real (*replay)(const crpfb__run *r, uint32_t m);
    /* crpfb_result.tv from the recorded track (may be NULL: 0) */
    double (*feature)(const crpfb_detector *det);
} crpfb__algo;

typedef struct crpfb__stage {
    const char *name;
    /* whether cfg asks for the stage, and the check of its own options
     * (run for every configuration; algo is the configuration's algorithm) */
    int (*active)(const crpfb_config *cfg);
    crpfb_status (*check)(const crpfb_config *cfg, const crpfb__algo *algo);
    void (*segments)(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT]);
    /* before the bank: the window everything after it sees (n complex samples) */
    const crpfb_real *(*before)(crpfb_detector *det, const crpfb_real *z, size_t n);
    /* after the bank: block p's statistic once its winner is known, and the
     * window's metric from their sum and the bank's Psi (summed before any
     * track stage ran) */
    double (*after_block)(const crpfb_detector *det, const crpfb_real *zb, uint32_t p);
    double (*metric)(const crpfb_config *cfg, double stage_sum, double psi);
    /* after after_block (may be NULL): block p's winner, track, local metrics
     * and cost increments replaced by the stage's own (the follow-up's:
     * its best candidate's refined model) */
    void (*track)(crpfb_detector *det, const crpfb_real *zb, uint32_t p);
    /* once, after crpfb_init has placed the segments (may be NULL) */
    void (*prepare)(crpfb_detector *det);
} crpfb__stage;

/* The descriptors (defined beside what they run; listed by the registry). */
extern const crpfb__algo crpfb__algo_bank;     /* algo/bank.c */
extern const crpfb__algo crpfb__algo_grid;     /* algo/bank_grid.c */
extern const crpfb__algo crpfb__algo_crpf;     /* algo/crpf.c */
extern const crpfb__algo crpfb__algo_fb_crpf;  /* algo/crpf_fb.c */
extern const crpfb__algo crpfb__algo_chain;    /* algo/chirplet_chain.c */
extern const crpfb__stage crpfb__stage_front_end; /* model/front_end.c */
extern const crpfb__stage crpfb__stage_followup;  /* algo/followup.c */
extern const crpfb__stage crpfb__stage_whiten;    /* model/whiten.c */

/* Lanes of the bank's scratch for M one-particle filters or N particles. */
static inline uint64_t crpfb__bank_lanes(const crpfb_config *cfg)
{
    const uint64_t n = cfg->particles == 1
                           ? (cfg->filters < CRPFB_CHUNK ? cfg->filters : CRPFB_CHUNK)
                           : cfg->particles;
    return (n + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES;
}

/* chunk(): one filter at a time (filters with their own particles), or the
 * whole bank in one call */
static inline uint32_t crpfb__chunk_one(const crpfb_detector *det)
{
    (void)det;
    return 1;
}

static inline uint32_t crpfb__chunk_all(const crpfb_detector *det)
{
    (void)det;
    return 0;
}

static inline uint32_t crpfb__bank_filters(const crpfb_config *cfg)
{
    return cfg->filters;
}

#endif /* CRPFB_DESCRIPTOR_H */
