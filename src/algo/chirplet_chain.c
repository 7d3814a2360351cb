/*
 * chirplet_chain.c - the chirplet-chain detector (docs/baselines.md §3; the
 * assumed reading of the paper's "CCM-detector").
 *
 * Per block: every node (f_i, c_j) of an evenly spaced grid over
 * [f_min, f_max] x [c_min, c_max] scores |<z_k, h(f_i, c_j)>|^2 on every
 * subinterval k; a dynamic programme (Viterbi) finds the chain of nodes, one
 * per subinterval, of largest total score among the chains that keep
 *     |f_{k+1} - f_k - c_k dT| <= jump_f grid steps of f,
 *     |c_{k+1} - c_k|         <= jump_c grid steps of c.
 * The chain is the track and its score Psi maximised over admissible chains
 * is the metric. Ties go to the lowest node index (node n = i nc + j).
 */
#include <math.h>

#include "algo/algo.h"
#include "core/limits.h"
#include "math/mathx.h"

/* Grid points of [lo, hi] at a step of at most `step` (ends included). */
static uint32_t grid_points(double lo, double hi, double step)
{
    double n = (hi - lo) / step;
    if (hi <= lo)
        return 1;
    if (!(n <= (double)CRPFB__CHAIN_MAX_NODES))
        return 0; /* too many (or NaN) */
    return (uint32_t)ceil(n - 1e-9) + 1u;
}

uint32_t crpfb__chain_nodes(const crpfb_config *cfg, uint32_t *nf, uint32_t *nc)
{
    const double dT = (double)cfg->samples_per_sub / cfg->sample_rate;
    double df = cfg->chain.df, dc = cfg->chain.dc;
    *nf = *nc = 0;
    if (!crpfb__finite(df) || !crpfb__finite(dc) || df < 0.0 || dc < 0.0)
        return 0;
    if (df == 0.0)
        df = 0.5 / dT;
    if (dc == 0.0)
        dc = 0.5 / (dT * dT);
    *nf = grid_points(cfg->f_min, cfg->f_max, df);
    *nc = grid_points(cfg->c_min, cfg->c_max, dc);
    if (*nf == 0 || *nc == 0 || (uint64_t)*nf * *nc > CRPFB__CHAIN_MAX_NODES)
        return 0;
    return *nf * *nc;
}

/* Unreachable node (scores are >= 0). */
#define UNREACHED ((crpfb_real)-1)

typedef struct chain_grid {
    uint32_t nf, nc, G;
    double f0, sf, c0, sc; /* f_i = f0 + i sf, c_j = c0 + j sc */
    double tol_f;          /* allowed |f_{k+1} - f_k - c_k dT| */
    uint32_t jump_c;
} chain_grid;

static void grid_of(const crpfb_detector *det, chain_grid *g)
{
    const crpfb_config *cfg = &det->cfg;
    uint32_t jf = cfg->chain.jump_f != 0 ? cfg->chain.jump_f : CRPFB_CHAIN_JUMP_DEFAULT;
    (void)crpfb__chain_nodes(cfg, &g->nf, &g->nc); /* checked at crpfb_init */
    g->G = g->nf * g->nc;
    g->f0 = cfg->f_min;
    g->c0 = cfg->c_min;
    g->sf = g->nf > 1 ? (cfg->f_max - cfg->f_min) / (g->nf - 1) : 0.0;
    g->sc = g->nc > 1 ? (cfg->c_max - cfg->c_min) / (g->nc - 1) : 0.0;
    /* one frequency: any jump within the field of view */
    g->tol_f = jf * (g->nf > 1 ? g->sf : cfg->f_max - cfg->f_min) * (1.0 + 1e-9);
    g->jump_c = cfg->chain.jump_c != 0 ? cfg->chain.jump_c : CRPFB_CHAIN_JUMP_DEFAULT;
}

/* One DP step: V1[t] = S[t] + max over admissible sources s of V0[s]. */
static void dp_step(const chain_grid *g, double dT, const crpfb_real *V0, const crpfb_real *S,
                    crpfb_real *V1, uint32_t *back)
{
    uint32_t s, t;
    for (t = 0; t < g->G; t++)
        V1[t] = UNREACHED;
    for (s = 0; s < g->G; s++) {
        const uint32_t i = s / g->nc, j = s % g->nc;
        const uint32_t j0 = j > g->jump_c ? j - g->jump_c : 0;
        const uint32_t j1 = g->nc - 1 - j > g->jump_c ? j + g->jump_c : g->nc - 1;
        const double pred = g->f0 + i * g->sf + (g->c0 + j * g->sc) * dT;
        double lo_i, hi_i;
        uint32_t i0, i1, a, b;
        if (V0[s] < 0)
            continue;
        if (g->nf > 1) {
            lo_i = ceil((pred - g->tol_f - g->f0) / g->sf);
            hi_i = floor((pred + g->tol_f - g->f0) / g->sf);
        } else {
            lo_i = hi_i = fabs(pred - g->f0) <= g->tol_f ? 0.0 : -1.0;
        }
        if (hi_i < 0 || lo_i > (double)(g->nf - 1) || lo_i > hi_i)
            continue;
        i0 = lo_i < 0 ? 0 : (uint32_t)lo_i;
        i1 = hi_i > (double)(g->nf - 1) ? g->nf - 1 : (uint32_t)hi_i;
        for (a = i0; a <= i1; a++)
            for (b = j0; b <= j1; b++) {
                t = a * g->nc + b;
                if (V0[s] > V1[t]) {
                    V1[t] = V0[s];
                    back[t] = s;
                }
            }
    }
    for (t = 0; t < g->G; t++)
        if (V1[t] >= 0)
            V1[t] += S[t];
}

static crpfb_real chain_run(const crpfb__run *r)
{
    const crpfb_detector *det = r->det;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block;
    const size_t lanes = det->lanes;
    crpfb__scratch s;
    crpfb_real *f, *c, *V0, *V1, *score, ccum = 0;
    uint32_t *back, n, k, best = 0;
    chain_grid g;

    grid_of(det, &g);
    score = (crpfb_real *)det->seg[CRPFB_SEG_NODE_SCORE];
    back = (uint32_t *)det->seg[CRPFB_SEG_NODE_BACK];
    crpfb__scratch_at(r->scratch, lanes, &s);
    f = s.f;
    c = s.c;
    V0 = s.extra[0];
    V1 = s.extra[1];
    for (n = 0; n < lanes; n++)
        f[n] = c[n] = 0;
    for (n = 0; n < g.G; n++) {
        const uint32_t i = n / g.nc, j = n % g.nc; /* node n = i nc + j */
        f[n] = (crpfb_real)(g.f0 + i * g.sf);
        c[n] = (crpfb_real)(g.c0 + j * g.sc);
    }
    for (k = 0; k < K; k++)
        det->kernels->lfm_correlate(r->z + (size_t)2 * k * L, L, det->ts, f, c, score + k * lanes,
                                    lanes, &s.lfm);
    for (n = 0; n < g.G; n++)
        V0[n] = score[n];
    for (k = 1; k < K; k++) {
        crpfb_real *tmp;
        dp_step(&g, (double)det->dT, V0, score + k * lanes, V1, back + (size_t)k * g.G);
        tmp = V0;
        V0 = V1;
        V1 = tmp;
    }
    for (n = 1; n < g.G; n++)
        if (V0[n] > V0[best])
            best = n;
    for (k = K; k-- > 0;) {
        const crpfb_real *Sk = score + k * lanes;
        uint32_t node = best;
        if (V0[best] < 0) { /* no admissible chain: each subinterval's best node */
            node = 0;
            for (n = 1; n < g.G; n++)
                if (Sk[n] > Sk[node])
                    node = n;
        }
        ccum += r->energy[k] - Sk[node];
        if (r->freq != NULL) {
            r->freq[k] = f[node];
            r->chirp[k] = c[node];
            r->local[k] = Sk[node];
            r->dcost[k] = r->energy[k] - Sk[node];
        }
        if (k > 0 && V0[best] >= 0)
            best = back[(size_t)k * g.G + best];
    }
    return ccum;
}

static crpfb_status chain_check(const crpfb_config *cfg)
{
    uint32_t nf, nc;
    if (cfg->chain.jump_f > CRPFB__CHAIN_MAX_NODES || cfg->chain.jump_c > CRPFB__CHAIN_MAX_NODES)
        return CRPFB_E_CHAIN_GRID;
    if (crpfb__chain_nodes(cfg, &nf, &nc) == 0 ||
        (uint64_t)nf * nc * cfg->subs_per_block > CRPFB__INDEX_MAX)
        return CRPFB_E_CHAIN_GRID;
    return CRPFB_OK;
}

/* One chain per block: one cost kept, one lane per grid node. */
static uint32_t chain_filters(const crpfb_config *cfg)
{
    (void)cfg;
    return 1;
}

static uint64_t chain_lanes(const crpfb_config *cfg)
{
    uint32_t nf, nc;
    const uint64_t g = crpfb__chain_nodes(cfg, &nf, &nc);
    return (g + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES;
}

/* K x padded G node scores and K x G back-pointers */
static void chain_segments(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT])
{
    uint32_t nf, nc;
    const uint64_t g = crpfb__chain_nodes(cfg, &nf, &nc), K = cfg->subs_per_block;
    bytes[CRPFB_SEG_NODE_SCORE] = K * ((g + CRPFB_LANES - 1) / CRPFB_LANES * CRPFB_LANES) *
                                  sizeof(crpfb_real);
    bytes[CRPFB_SEG_NODE_BACK] = K * g * sizeof(uint32_t);
}

static void run_block(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost)
{
    (void)m0;
    (void)count;
    cost[0] = chain_run(r);
}

static crpfb_real replay(const crpfb__run *r, uint32_t m)
{
    (void)m;
    return chain_run(r);
}

const crpfb__algo crpfb__algo_chain = {
    "chirplet-chain", CRPFB__ALGO_REPLAY_ALONE,
    chain_check, chain_filters, chain_lanes, chain_segments, NULL,
    crpfb__chunk_all, run_block, replay, NULL,
};
