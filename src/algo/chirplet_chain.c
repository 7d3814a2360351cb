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
    uint32_t jf = cfg->chain_jump_f != 0 ? cfg->chain_jump_f : CRPFB_CHAIN_JUMP_DEFAULT;
    (void)crpfb__chain_nodes(cfg, &g->nf, &g->nc); /* checked at crpfb_init */
    g->G = g->nf * g->nc;
    g->f0 = cfg->f_min;
    g->c0 = cfg->c_min;
    g->sf = g->nf > 1 ? (cfg->f_max - cfg->f_min) / (g->nf - 1) : 0.0;
    g->sc = g->nc > 1 ? (cfg->c_max - cfg->c_min) / (g->nc - 1) : 0.0;
    /* one frequency: any jump within the field of view */
    g->tol_f = jf * (g->nf > 1 ? g->sf : cfg->f_max - cfg->f_min) * (1.0 + 1e-9);
    g->jump_c = cfg->chain_jump_c != 0 ? cfg->chain_jump_c : CRPFB_CHAIN_JUMP_DEFAULT;
}

/* The chain's segments of the workspace (its base is the first segment's). */
static void segments(const crpfb_detector *det, crpfb_real **score, uint32_t **back)
{
    uint64_t off[CRPFB_SEG_COUNT];
    unsigned char *base = (unsigned char *)det->cost;
    (void)crpfb__workspace_carve(&det->cfg, off, NULL);
    *score = (crpfb_real *)(void *)(base + off[CRPFB_SEG_NODE_SCORE]);
    *back = (uint32_t *)(void *)(base + off[CRPFB_SEG_NODE_BACK]);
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

crpfb_real crpfb__chain_run(const crpfb__run *r)
{
    const crpfb_detector *det = r->det;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block;
    const size_t lanes = det->lanes;
    crpfb__scratch s;
    crpfb_real *f, *c, *V0, *V1, *score, ccum = 0;
    uint32_t *back, n, k, best = 0;
    chain_grid g;

    grid_of(det, &g);
    segments(det, &score, &back);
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
