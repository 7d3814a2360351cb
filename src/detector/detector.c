/*
 * detector.c - the track-before-detect detector over one window: the stages
 * before the bank, then per block the configuration's algorithm (its
 * descriptor: core/descriptor.h) gives every filter's cost, the least-cost
 * filter is replayed for the track and the stages after the bank score the
 * block; the metric sums over the blocks and decides (docs/algorithm.md).
 */
#include <math.h>
#include <string.h>

#include "detector/detector.h"
#include "kernels/fpenv.h"
#include "model/model.h"
#include "math/mathx.h"

#ifdef CRPFB_OPENMP
#include <omp.h>
#endif

crpfb_status crpfb_init_abi(crpfb_detector *det, const crpfb_config *cfg, void *ws,
                            size_t ws_bytes, const crpfb_rng *rng, uint32_t abi_tag)
{
    if (abi_tag != CRPFB_ABI_TAG)
        return CRPFB_E_ABI;
    return (crpfb_init)(det, cfg, ws, ws_bytes, rng);
}

crpfb_status (crpfb_init)(crpfb_detector *det, const crpfb_config *cfg, void *ws,
                          size_t ws_bytes, const crpfb_rng *rng)
{
    crpfb__plan plan;
    crpfb_status st;
    unsigned char *base = (unsigned char *)ws;
    uint64_t at = 0;
    int i;
    if (det == NULL || cfg == NULL || ws == NULL)
        return CRPFB_E_NULL;
    st = crpfb__config_plan(cfg, &plan);
    if (st != CRPFB_OK)
        return st;
    if (((uintptr_t)ws & (CRPFB_ALIGN - 1)) != 0)
        return CRPFB_E_WORKSPACE_ALIGN;
    if ((uint64_t)ws_bytes < plan.total)
        return CRPFB_E_WORKSPACE_SMALL;

    /* nothing fails from here on: det is written only now */
    memset(det, 0, sizeof *det);
    det->magic = CRPFB__MAGIC;
    det->cfg = *cfg;
    if (rng != NULL)
        det->rng = *rng;
    det->kernels = crpfb__kernels_get(CRPFB_KERNEL_AUTO);
    det->algo = plan.algo;
    det->front_end = plan.stage[CRPFB__STAGE_FRONT_END];
    det->followup = plan.stage[CRPFB__STAGE_FOLLOWUP];
    det->whiten = plan.stage[CRPFB__STAGE_WHITEN];
    det->threshold = HUGE_VAL; /* +inf: never detect until a threshold is set */
    det->noise_power = 1.0;
    det->threads = 1; /* more only when asked (crpfb_set_threads): the caller owns the cores */
    det->window_len = (size_t)cfg->samples_per_sub * cfg->subs_per_block * cfg->blocks;
    det->filters = plan.filters;
    det->ts = (crpfb_real)(1.0 / cfg->sample_rate);
    det->dT = (crpfb_real)((double)cfg->samples_per_sub / cfg->sample_rate);
    det->T_block = (crpfb_real)((double)cfg->samples_per_sub * cfg->subs_per_block / cfg->sample_rate);
    det->lanes = (size_t)plan.lanes;

    /* every segment placed once, in the layout table's order (core/workspace.c) */
    for (i = 0; i < CRPFB_SEG_COUNT; i++) {
        det->seg[i] = plan.bytes[i] > 0 ? (void *)(base + at) : NULL;
        at += CRPFB__RUP(plan.bytes[i]);
    }
    det->cost = (crpfb_real *)det->seg[CRPFB_SEG_COST];
    det->energy = (crpfb_real *)det->seg[CRPFB_SEG_ENERGY];
    det->freq = (crpfb_real *)det->seg[CRPFB_SEG_FREQ];
    det->chirp = (crpfb_real *)det->seg[CRPFB_SEG_CHIRP];
    det->local = (crpfb_real *)det->seg[CRPFB_SEG_LOCAL];
    det->dcost = (crpfb_real *)det->seg[CRPFB_SEG_DCOST];
    det->winner = (uint32_t *)det->seg[CRPFB_SEG_WINNER];
    det->scratch = (crpfb_real *)det->seg[CRPFB_SEG_SCRATCH];
    det->ws = base;
    det->ws_used = (size_t)plan.total;
    if (det->algo->prepare != NULL)
        det->algo->prepare(det);
    for (i = 0; i < CRPFB__STAGE_COUNT; i++)
        if (plan.stage[i] != NULL && plan.stage[i]->prepare != NULL)
            plan.stage[i]->prepare(det);
    return CRPFB_OK;
}

static int ready(const crpfb_detector *det)
{
    return det != NULL && det->magic == CRPFB__MAGIC;
}

crpfb_status crpfb_set_threshold(crpfb_detector *det, double threshold)
{
    if (det == NULL)
        return CRPFB_E_NULL;
    if (!ready(det))
        return CRPFB_E_NOT_INIT;
    if (threshold != threshold)
        return CRPFB_E_ARGUMENT;
    det->threshold = threshold;
    return CRPFB_OK;
}

crpfb_status crpfb_set_noise_power(crpfb_detector *det, double power)
{
    if (det == NULL)
        return CRPFB_E_NULL;
    if (!ready(det))
        return CRPFB_E_NOT_INIT;
    if (!(power >= 0.0 && power < HUGE_VAL))
        return CRPFB_E_ARGUMENT; /* (NaN fails) */
    det->noise_power = power;
    return CRPFB_OK;
}

crpfb_status crpfb_set_threads(crpfb_detector *det, unsigned threads)
{
    if (det == NULL)
        return CRPFB_E_NULL;
    if (!ready(det))
        return CRPFB_E_NOT_INIT;
    if (threads < 1 || threads > CRPFB_MAX_THREADS)
        return CRPFB_E_THREADS;
    det->threads = threads;
    return CRPFB_OK;
}

/* CRPFB_OK when every real of the window is finite and at most
 * CRPFB_SAMPLE_MAX in magnitude (a NaN fails the comparison too). */
static crpfb_status check_samples(const crpfb_real *z, size_t nreal)
{
    int bad = 0;
    size_t i;
    for (i = 0; i < nreal; i++)
        bad |= !(z[i] <= CRPFB_SAMPLE_MAX && z[i] >= -CRPFB_SAMPLE_MAX);
    if (!bad)
        return CRPFB_OK;
    for (i = 0; i < nreal; i++) /* which refusal: non-finite before too large */
        if (!crpfb__finite((double)z[i]))
            return CRPFB_E_NONFINITE_INPUT;
    return CRPFB_E_INPUT_RANGE;
}

/* The window's 2n reals share a byte with the workspace's used part (the
 * bank would read what it writes). */
static int overlaps_workspace(const crpfb_detector *det, const crpfb_real *z, size_t n)
{
    const uintptr_t z0 = (uintptr_t)z, z1 = z0 + 2 * n * sizeof(crpfb_real);
    const uintptr_t w0 = (uintptr_t)det->ws, w1 = w0 + det->ws_used;
    return z0 < w1 && w0 < z1;
}

crpfb_status crpfb__window_refusal(const crpfb_detector *det, const crpfb_real *z, size_t n)
{
    if (n != det->window_len)
        return CRPFB_E_WINDOW_LENGTH;
    if (overlaps_workspace(det, z, n))
        return CRPFB_E_WINDOW_OVERLAP;
    return check_samples(z, 2 * n);
}

static void run_at(const crpfb_detector *det, const crpfb_real *zb, uint32_t p, crpfb__run *r)
{
    memset(r, 0, sizeof *r);
    r->det = det;
    r->z = zb;
    r->energy = det->energy + (size_t)p * det->cfg.subs_per_block;
    r->p = p;
}

/* Every filter of block p: cumulated costs into det->cost + p*M. Chunks of
 * filters are independent, so threads take whole chunks (dynamically: a
 * thread slowed by other load takes fewer) and the result does not depend on
 * the thread count or the order. An algorithm with chunks of 0 runs the
 * whole bank in one call on this thread. */
static void run_block(const crpfb_detector *det, const crpfb_real *zb, uint32_t p)
{
    const crpfb__algo *a = det->algo;
    const uint32_t M = det->filters, chunk = a->chunk(det);
    crpfb_real *cost = det->cost + (size_t)p * M;
    long nchunks;
    if (chunk == 0) {
        crpfb__run r;
        run_at(det, zb, p, &r);
        r.scratch = crpfb__thread_scratch(det, 0);
        a->run(&r, 0, M, cost);
        return;
    }
    nchunks = (long)((M + chunk - 1) / chunk);
#ifdef CRPFB_OPENMP
#pragma omp parallel num_threads(det->threads)
#endif
    {
        /* every thread flushes subnormals (the mode is per thread) */
        const crpfb__fpenv env = crpfb__fpenv_enter();
        long ch;
#ifdef CRPFB_OPENMP
        const unsigned t = (unsigned)omp_get_thread_num();
#pragma omp for schedule(dynamic, 1)
#else
        const unsigned t = 0;
#endif
        for (ch = 0; ch < nchunks; ch++) {
            crpfb__run r;
            const uint32_t m0 = (uint32_t)ch * chunk;
            run_at(det, zb, p, &r);
            r.scratch = crpfb__thread_scratch(det, t);
            a->run(&r, m0, M - m0 < chunk ? M - m0 : chunk, cost + m0);
        }
        crpfb__fpenv_leave(env);
    }
}

/* Re-run filter m of block p, recording its estimates; returns its cost. */
static crpfb_real replay(const crpfb_detector *det, const crpfb_real *zb, uint32_t p, uint32_t m)
{
    const size_t K = det->cfg.subs_per_block;
    crpfb__run r;
    run_at(det, zb, p, &r);
    r.scratch = crpfb__thread_scratch(det, 0);
    r.freq = det->freq + p * K;
    r.chirp = det->chirp + p * K;
    r.local = det->local + p * K;
    r.dcost = det->dcost + p * K;
    return det->algo->replay(&r, m);
}

#if CRPFB_FRONT_END_ANY_SHAPE
/* A window that went linear at the told noise power keeps its own power's
 * chi-square spread (relative variance v): its metric goes onto the ranks'
 * noise-only distribution, whose spread lacks it (crpfb_front_end_options) */
static double linear_metric(const crpfb_detector *det, double m)
{
    const double mu = det->cfg.front_end.h0_mean, sd = det->cfg.front_end.h0_sd;
    const double v = (det->cfg.front_end.real_input ? 2.0 : 1.0) / (double)det->window_len;
    if (!det->front_end_linear || !(mu > 0.0))
        return m;
    return mu + (m - mu) * sd / sqrt(sd * sd * (1.0 + v) + mu * mu * v);
}
#endif

/* psi: the bank's, summed before the stages after the bank replaced any track */
static void fill_result(const crpfb_detector *det, double stage_sum, double psi, crpfb_result *out)
{
    out->metric = det->followup != NULL ? det->followup->metric(&det->cfg, stage_sum, psi) : psi;
#if CRPFB_FRONT_END_ANY_SHAPE
    out->metric = linear_metric(det, out->metric);
#endif
    out->threshold = det->threshold;
    out->detected = out->metric > det->threshold;
    out->blocks = det->cfg.blocks;
    out->subs_per_block = det->cfg.subs_per_block;
    out->winner = det->winner;
    out->freq = det->freq;
    out->chirp = det->chirp;
    out->local = det->local;
    out->dcost = det->dcost;
    out->tv = det->algo->feature != NULL ? det->algo->feature(det) : 0.0;
    out->front_end_shape = det->front_end != NULL ? det->front_end_shape : 0.0;
    out->front_end_linear = det->front_end_linear;
}

crpfb_status crpfb_process(crpfb_detector *det, const crpfb_real *z, size_t n,
                           crpfb_result *out)
{
    const crpfb_config *cfg;
    crpfb__fpenv env;
    crpfb_status st;
    size_t L, K, M, i;
    uint32_t p;
    double stage_sum = 0, psi = 0;
    if (det == NULL || z == NULL || out == NULL)
        return CRPFB_E_NULL;
    if (!ready(det))
        return CRPFB_E_NOT_INIT;
    cfg = &det->cfg;
    st = crpfb__window_refusal(det, z, n);
    if (st != CRPFB_OK)
        return st;
    if (det->whiten != NULL) /* the front end and everything below see the whitened window */
        z = det->whiten->before(det, z, n);
    if (det->front_end != NULL) /* everything below sees the front end's output */
        z = det->front_end->before(det, z, n);

    L = cfg->samples_per_sub;
    K = cfg->subs_per_block;
    M = det->filters;
    env = crpfb__fpenv_enter();
    for (p = 0; p < cfg->blocks; p++) {
        const crpfb_real *zb = z + 2 * (size_t)p * K * L;
        const crpfb_real *cost = det->cost + (size_t)p * M;
        uint32_t best = 0;
        det->kernels->energies(zb, (uint32_t)L, (uint32_t)K, det->energy + p * K);
        if (M == 1 && (det->algo->flags & CRPFB__ALGO_REPLAY_ALONE)) {
            det->cost[p] = replay(det, zb, p, 0); /* one filter: no bank to choose from */
            det->winner[p] = 0;
            for (i = 0; i < K; i++)
                psi += det->local[p * K + i];
            continue;
        }
        run_block(det, zb, p);
        for (i = 1; i < M; i++) /* least cumulated cost, lowest index on ties */
            if (cost[i] < cost[best])
                best = (uint32_t)i;
        det->winner[p] = best;
        (void)replay(det, zb, p, best);
        for (i = 0; i < K; i++) /* the bank's Psi, in the order of the blocks and subintervals */
            psi += det->local[p * K + i];
        if (det->followup != NULL) {
            stage_sum += det->followup->after_block(det, zb, p);
            if (det->followup->track != NULL)
                det->followup->track(det, zb, p);
        }
    }
    crpfb__fpenv_leave(env);
    det->has_result = 1;
    fill_result(det, stage_sum, psi, out);
    return CRPFB_OK;
}

crpfb_status crpfb_filter_costs(const crpfb_detector *det, uint32_t block,
                                const crpfb_real **costs)
{
    if (det == NULL || costs == NULL)
        return CRPFB_E_NULL;
    if (!ready(det))
        return CRPFB_E_NOT_INIT;
    if (!det->has_result)
        return CRPFB_E_NO_RESULT;
    if (block >= det->cfg.blocks)
        return CRPFB_E_ARGUMENT;
    *costs = det->cost + (size_t)block * det->filters;
    return CRPFB_OK;
}

crpfb_status crpfb_filter_trajectory(const crpfb_detector *det, uint32_t block,
                                     uint32_t filter, crpfb_real *freq,
                                     crpfb_real *chirp)
{
    if (det == NULL || freq == NULL || chirp == NULL)
        return CRPFB_E_NULL;
    if (!ready(det))
        return CRPFB_E_NOT_INIT;
    if (!(det->algo->flags & CRPFB__ALGO_TRAJECTORIES) || block >= det->cfg.blocks ||
        filter >= det->cfg.filters)
        return CRPFB_E_ARGUMENT;
    crpfb__trajectory(det, block, filter, freq, chirp);
    return CRPFB_OK;
}

crpfb_status crpfb_track_ifreq(const crpfb_detector *det, const crpfb_result *res,
                            crpfb_real *out, size_t n_out)
{
    size_t L, s, n;
    if (det == NULL || res == NULL || out == NULL)
        return CRPFB_E_NULL;
    if (!ready(det))
        return CRPFB_E_NOT_INIT;
    if (!det->has_result)
        return CRPFB_E_NO_RESULT;
    if (n_out != crpfb_window_length(&det->cfg) || res->freq == NULL || res->chirp == NULL ||
        res->blocks != det->cfg.blocks || res->subs_per_block != det->cfg.subs_per_block)
        return CRPFB_E_ARGUMENT;
    L = det->cfg.samples_per_sub;
    for (s = 0; s < (size_t)res->blocks * res->subs_per_block; s++)
        for (n = 0; n < L; n++)
            out[s * L + n] = res->freq[s] + res->chirp[s] * ((crpfb_real)n * det->ts);
    return CRPFB_OK;
}
