/*
 * bank_grid.c - the grid evaluation of a bank of one-particle CRPFs.
 *
 * With N = 1 every filter's trajectory is independent of the data and each
 * step's cost needs only |<z_k, h(f_k, c_k)>|^2. So the subintervals are
 * taken one at a time: all M filters advance one step, the power map of the
 * subinterval over the chirp rows they occupy is computed (one dechirp and
 * a batch of FFTs per row: kernels/powermap.c), and every filter adds
 * ||z_k||^2 minus the map at its state rounded to the grid. Memory: the
 * filters' states and one subinterval's map (rows held at once: the plan's
 * capacity; a wider spread is done in tiles of that many rows).
 *
 * The winner is replayed by the exact bank (detector.c), so the track and
 * the metric are exact; docs/algorithm.md bounds what the rounding can cost.
 */
#include <math.h>
#include <string.h>

#include "algo/algo.h"
#include "algo/bank_grid.h"
#include "core/limits.h"
#include "kernels/powermap.h"
#include "math/mathx.h"

static uint64_t rup64(uint64_t x)
{
    return (x + (CRPFB_SEGMENT_ALIGN - 1)) & ~(uint64_t)(CRPFB_SEGMENT_ALIGN - 1);
}

/* A view of the grid's arrays in the grid segment (placed once by
 * crpfb_init; the exact bank's scratch, which the winner's replay uses, is a
 * segment of its own). The view is rebuilt where it is needed, not kept in
 * the workspace: the segment holds the arrays alone, so its size is the
 * arrays' and does not depend on the pointer width. */
typedef struct grid_arrays {
    crpfb__grid_plan pl;
    crpfb_real *f, *c, *v[4], *map, *work, *tab;
    uint32_t *idx;   /* map index of every filter, one step */
    uint32_t *table; /* CRPFB_GRID_TABLE: [P*K][lanes] map indices */
    int32_t *span;   /* CRPFB_GRID_TABLE: [P*K][2] lowest and highest chirp row */
#if CRPFB_GRID_SMALL
    uint16_t *f16;   /* the states, and the normal of the next step (c's */
    int16_t *c16, *vn; /* units) where a pair was drawn for two steps */
    uint32_t *flag;  /* stored: 0 the moves stored, 1 drawn every window */
    int16_t *span16; /* stored: [P*K][2] lowest and highest chirp row */
    uint16_t *cell;  /* stored: every filter's cell, one step */
    uint32_t *code;  /* stored: [P*(K-1)][ceil(M/11)] the moves' digits */
#endif
} grid_arrays;

#if CRPFB_GRID_SMALL
/*
 * Stored moves (CRPFB_GRID_SMALL). A step moves a filter's chirp row by
 * dr in {-1, 0, 1} (|v| < dc but for a few in 10^9 draws) and its bin by
 * dT (c_k + c_k+1) / (2 df), which with dT dc / df = 1/2 (the derived chirp
 * step) is (r_k + r_k+1) / 4 within 1/4 + the roundings: one of
 * floor((r_k + r_k+1 - 1) / 4) + {0, 1, 2}, and {0, 1} when the row moves.
 * So a step is one of 7 moves, a base-7 digit, 11 filters to a uint32, in
 * step-major order. crpfb_init checks every move against the 16-bit
 * recurrences; a trajectory that leaves these moves (or the cells' rows)
 * makes the grid draw every window instead (the header's flag).
 * The cell of a filter: its bin above its row + 2^(rbits-1) in 16 bits,
 * so a bin moves mod R L = 2^(16-rbits) by the cell's own wrap.
 */
#define SMALL_DIGITS 11u /* 7^11 < 2^31 */

static uint32_t small_stored(const crpfb_config *cfg, const crpfb__grid_plan *pl, double c_abs,
                             uint32_t *rbits)
{
    const double ratio = (double)cfg->samples_per_sub / cfg->sample_rate * pl->dc / pl->df;
    uint32_t b = 0;
    while ((1u << b) < pl->nf)
        b++;
    *rbits = 16 - b;
    return (1u << b) == pl->nf && b >= 1 && b <= 13 && fabs(ratio - 0.5) <= 1e-9 &&
           cfg->subs_per_block >= 2 && c_abs / pl->dc + 2 < (double)(1u << (*rbits - 1));
}

/* uint32 words of the digits: P (K - 1) steps of ceil(M / 11) */
static uint64_t small_code_words(const crpfb_config *cfg)
{
    return (uint64_t)cfg->blocks * (cfg->subs_per_block - 1) *
           ((cfg->filters + SMALL_DIGITS - 1) / SMALL_DIGITS);
}

/* the flag (0: stored, 1: drawn every window) and the lowest and highest
 * row of every step (int16) */
static uint64_t small_header_bytes(const crpfb_config *cfg)
{
    return 4u + (uint64_t)cfg->blocks * cfg->subs_per_block * 2u * 2u;
}
#endif

crpfb_status crpfb__grid_plan_make(const crpfb_config *cfg, crpfb__grid_plan *pl)
{
    const double fs = cfg->sample_rate, L = cfg->samples_per_sub;
    const double K = cfg->subs_per_block;
    double c_abs, f_abs, spread, want, reach;
    uint64_t rows, r = sizeof(crpfb_real);
    memset(pl, 0, sizeof *pl);
    if (!crpfb__finite(cfg->grid.df) || cfg->grid.df < 0 || !crpfb__finite(cfg->grid.dc) ||
        cfg->grid.dc < 0)
        return CRPFB_E_GRID_STEP;
    if (cfg->grid.df == 0) {
        pl->R = CRPFB__GRID_R_DEFAULT;
    } else {
        double R = fs / (cfg->grid.df * L), Ri = floor(R + 0.5);
        if (!(Ri >= 1 && Ri <= CRPFB__GRID_R_MAX) || fabs(R - Ri) > 1e-9 * Ri)
            return CRPFB_E_GRID_STEP;
        pl->R = (uint32_t)Ri;
    }
    if ((uint64_t)pl->R * cfg->samples_per_sub > CRPFB__GRID_BINS_MAX) {
        if (cfg->evaluation == CRPFB_EVAL_GRID)
            return CRPFB_E_GRID_STEP;
        return CRPFB_OK; /* (the exact evaluation never uses the grid) */
    }
    pl->nf = pl->R * cfg->samples_per_sub;
    pl->df = fs / ((double)pl->R * L);
    /* derived chirp step: a rounding error of dc / 2 adds at most a quarter
     * of the frequency grid's phase error over the subinterval */
    pl->dc = cfg->grid.dc > 0 ? cfg->grid.dc : fs * fs / (2.0 * pl->R * L * L);
    crpfb__state_bounds(cfg, &c_abs, &f_abs);
    /* the map's tables hold chirp phases of up to CRPFB__PM_BATCH dc (L ts)^2 / 2
     * turns (and dc itself in crpfb_real): finite and wrapped exactly */
    if (cfg->evaluation == CRPFB_EVAL_GRID &&
        (!crpfb__finite((double)(crpfb_real)pl->dc) ||
         !(CRPFB__PM_BATCH * pl->dc * (L / fs) * (L / fs) <= CRPFB__PHASE_MAX)))
        return CRPFB_E_GRID_STEP;
    /* the states' rows and bins stay exact integers in float, and their map
     * indices (rows spanned x R L) fit 31 bits */
    if (cfg->evaluation == CRPFB_EVAL_GRID &&
        (!(c_abs / pl->dc + 1 < CRPFB__GRID_INDEX_MAX) || !(f_abs / pl->df + 1 < CRPFB__GRID_INDEX_MAX) ||
         !((2 * c_abs / pl->dc + 2 + CRPFB__PM_BATCH) * pl->nf < 2147483648.0)))
        return CRPFB_E_GRID_STEP;
#if CRPFB_GRID_SMALL
    pl->stored = small_stored(cfg, pl, c_abs, &pl->rbits);
#endif
    /* rows held at once: the prior's chirp range widened by 4 standard
     * deviations of the random walk over the block (CRPFB_GRID_SMALL: 2,
     * stored: 1; the rare wider spread is done in tiles), in whole batches */
    spread = cfg->c_max - cfg->c_min + (CRPFB_GRID_SMALL ? (pl->stored ? 2.0 : 4.0) : 8.0) *
                                           cfg->sigma_v * sqrt(K > 1 ? K - 1 : 0);
    want = ceil(spread / pl->dc) + 2;
    reach = floor(2 * c_abs / pl->dc) + 2; /* never more than the states can reach */
    want = want < reach ? want : reach;
    rows = want < CRPFB__GRID_ROWS_MAX ? (uint64_t)want : CRPFB__GRID_ROWS_MAX; /* (NaN: the cap) */
    rows = (rows + CRPFB__PM_BATCH - 1) / CRPFB__PM_BATCH * CRPFB__PM_BATCH;
    if (rows > CRPFB__GRID_ROWS_MAX)
        rows = CRPFB__GRID_ROWS_MAX;
    pl->rows = (uint32_t)rows;
    pl->lanes = CRPFB__PAD(cfg->filters);
    pl->steps = (uint64_t)cfg->blocks * cfg->subs_per_block;
    /* f, c, four steps of normals, the map indices of one step (uint32), the
     * map, the FFT work; with CRPFB_GRID_TABLE the indices of every step and
     * the rows spanned by each step */
    pl->bytes = 7 * rup64((uint64_t)pl->lanes * r) + rup64(rows * pl->nf * r) +
                rup64((uint64_t)CRPFB__PM_WORK_REALS(cfg->samples_per_sub, pl->R) * r) +
                rup64((uint64_t)CRPFB__PM_TABLE_REALS(cfg->samples_per_sub, pl->R) * r);
#if CRPFB_GRID_TABLE
    pl->bytes += rup64(pl->steps * pl->lanes * 4u) + rup64(pl->steps * 2u * 4u);
#endif
#if CRPFB_GRID_SMALL
    {
        /* 16-bit states: f wraps at fs (the map's period) with at least
         * CRPFB__GRID_SMALL_RES units per bin, and its prior and increments,
         * at most f_abs, stay exact integers in float; c in the finest unit
         * dc / 2^s (s <= 15, at least CRPFB__GRID_SMALL_RES units per row)
         * that holds |c| <= c_abs plus K roundings */
        uint32_t s = 15;
        const uint64_t lanes_s = crpfb__bank_lanes(cfg);
        while (s > 0 && !((c_abs / pl->dc) * (double)(1u << s) + K + 1 <= 32767.0))
            s--;
        if (cfg->evaluation == CRPFB_EVAL_GRID &&
            ((1u << s) < CRPFB__GRID_SMALL_RES ||
             (uint64_t)pl->nf * CRPFB__GRID_SMALL_RES > 65536u || !(f_abs / fs * 65536.0 < 2097152.0)))
            return CRPFB_E_GRID_STEP;
        pl->cshift = s;
        /* the FFT work in the bank's scratch, after the two arrays of one
         * batch's prior or normals, when it fits */
        pl->work_in_scratch =
            CRPFB__PM_WORK_REALS(cfg->samples_per_sub, pl->R) <= (CRPFB__SCRATCH_ARRAYS - 2) * lanes_s;
        /* stored: the tables too, after the work, when both fit (made
         * again every window, a small part of one map) */
        pl->tab_in_scratch =
            pl->stored && pl->work_in_scratch &&
            CRPFB__PM_WORK_REALS(cfg->samples_per_sub, pl->R) +
                    CRPFB__PM_TABLE_REALS(cfg->samples_per_sub, pl->R) <=
                (CRPFB__SCRATCH_ARRAYS - 2) * lanes_s;
        /* f, c and the pending normal in 16 bits (stored: the header, and
         * the cells and the moves, or those three arrays if larger), the
         * map, the FFT work and the tables unless they are in the scratch */
        pl->bytes = 3 * rup64((uint64_t)pl->lanes * 2u);
        if (pl->stored) {
            const uint64_t cells = rup64((uint64_t)pl->lanes * 2u) + rup64(small_code_words(cfg) * 4u);
            pl->bytes = rup64(small_header_bytes(cfg)) + (cells > pl->bytes ? cells : pl->bytes);
        }
        pl->bytes += rup64(rows * pl->nf * r) +
                     (pl->work_in_scratch
                          ? 0
                          : rup64((uint64_t)CRPFB__PM_WORK_REALS(cfg->samples_per_sub, pl->R) * r)) +
                     (pl->tab_in_scratch
                          ? 0
                          : rup64((uint64_t)CRPFB__PM_TABLE_REALS(cfg->samples_per_sub, pl->R) * r));
    }
#endif
    return CRPFB_OK;
}


/* The arrays of det's grid segment, in the order the plan counts them. */
static void grid_arrays_of(const crpfb_detector *det, grid_arrays *g)
{
    unsigned char *base = (unsigned char *)det->seg[CRPFB_SEG_GRID];
    size_t seg, i;
    (void)crpfb__grid_plan_make(&det->cfg, &g->pl); /* valid: crpfb_init checked it */
#if CRPFB_GRID_SMALL
    seg = CRPFB__RUP(g->pl.lanes * 2u);
    g->flag = NULL;
    g->span16 = NULL;
    g->cell = NULL;
    g->code = NULL;
    if (g->pl.stored) {
        const size_t cells = seg + CRPFB__RUP((size_t)small_code_words(&det->cfg) * 4u);
        g->flag = (uint32_t *)(void *)base;
        g->span16 = (int16_t *)(void *)(base + 4);
        base += CRPFB__RUP((size_t)small_header_bytes(&det->cfg));
        g->cell = (uint16_t *)(void *)base;
        g->code = (uint32_t *)(void *)(base + seg);
        /* drawn every window instead: the three arrays over the same bytes */
        g->f16 = (uint16_t *)(void *)base;
        g->c16 = (int16_t *)(void *)(base + seg);
        g->vn = (int16_t *)(void *)(base + 2 * seg);
        base += cells > 3 * seg ? cells : 3 * seg;
    } else {
        g->f16 = (uint16_t *)(void *)base;
        g->c16 = (int16_t *)(void *)(base + seg);
        g->vn = (int16_t *)(void *)(base + 2 * seg);
        base += 3 * seg;
    }
    g->map = (crpfb_real *)(void *)base;
    base += CRPFB__RUP((size_t)g->pl.rows * g->pl.nf * sizeof(crpfb_real));
    g->work = NULL; /* (in the scratch: small_scratch places it) */
    if (!g->pl.work_in_scratch) {
        g->work = (crpfb_real *)(void *)base;
        base += CRPFB__RUP(CRPFB__PM_WORK_REALS(det->cfg.samples_per_sub, g->pl.R) * sizeof(crpfb_real));
    }
    g->tab = g->pl.tab_in_scratch ? NULL : (crpfb_real *)(void *)base;
    g->f = g->c = NULL;
    g->v[0] = g->v[1] = g->v[2] = g->v[3] = NULL;
    g->idx = g->table = NULL;
    g->span = NULL;
    (void)i;
    return;
#endif
    seg = CRPFB__RUP(g->pl.lanes * sizeof(crpfb_real));
    g->f = (crpfb_real *)(void *)base;
    g->c = (crpfb_real *)(void *)(base + seg);
    for (i = 0; i < 4; i++)
        g->v[i] = (crpfb_real *)(void *)(base + (2 + i) * seg);
    g->idx = (uint32_t *)(void *)(base + 6 * seg);
    base += 7 * seg;
    g->map = (crpfb_real *)(void *)base;
    base += CRPFB__RUP((size_t)g->pl.rows * g->pl.nf * sizeof(crpfb_real));
    g->work = (crpfb_real *)(void *)base;
    base += CRPFB__RUP(CRPFB__PM_WORK_REALS(det->cfg.samples_per_sub, g->pl.R) * sizeof(crpfb_real));
    g->tab = (crpfb_real *)(void *)base;
    base += CRPFB__RUP(CRPFB__PM_TABLE_REALS(det->cfg.samples_per_sub, g->pl.R) * sizeof(crpfb_real));
    g->table = (uint32_t *)(void *)base;
    base += CRPFB__RUP((size_t)g->pl.steps * g->pl.lanes * 4u);
    g->span = (int32_t *)(void *)base;
}

/* Lowest and highest chirp row round(c / dc) of the states. */
static void chirp_span(const crpfb_real *restrict c, size_t M, crpfb_real inv_dc, int32_t *lo,
                       int32_t *hi)
{
    int32_t a = INT32_MAX, b = INT32_MIN;
    size_t j;
    for (j = 0; j < M; j++) {
        const int32_t i = (int32_t)crpfb__round(c[j] * inv_dc);
        a = i < a ? i : a;
        b = i > b ? i : b;
    }
    *lo = a;
    *hi = b;
}

/* idx[j]: where the map holds the state's grid point, chirp row
 * round(c / dc) - lo and bin round(f / df) mod nf (crpfb__powermap_at) */
static void map_index(const crpfb_real *restrict f, const crpfb_real *restrict c, size_t M,
                      crpfb_real inv_df, crpfb_real inv_dc, uint32_t R, uint32_t L, int32_t lo,
                      uint32_t *restrict idx)
{
    const int32_t n = (int32_t)(R * L);
    size_t j;
    for (j = 0; j < M; j++) {
        int32_t i = (int32_t)crpfb__round(f[j] * inv_df) % n;
        const int32_t t = (int32_t)crpfb__round(c[j] * inv_dc) - lo;
        i += i < 0 ? n : 0;
        idx[j] = (uint32_t)crpfb__powermap_at((uint32_t)t, (uint32_t)i, R, L);
    }
}

/* The states of step k of block p (k = 0: the prior), their chirp rows
 * and map indices. */
static void grid_step(const crpfb_detector *det, grid_arrays *g, uint32_t p, uint32_t k,
                      int32_t *lo, int32_t *hi)
{
    const uint32_t M = det->cfg.filters;
    crpfb__lanes ln;
    size_t j;
    ln.m0 = 0;
    ln.dm = 1;
    ln.i0 = 0;
    ln.di = 0;
    ln.count = M;
    if (k == 0) {
        for (j = 0; j < g->pl.lanes; j++) /* padding lanes stay at f = c = 0 */
            g->f[j] = g->c[j] = 0;
        crpfb__prior_draw(det, p, &ln, g->f, g->c);
    } else {
        if (((k - 1) & 3u) == 0)
            crpfb__normals4(det, p, (k - 1) >> 2, &ln, g->v);
        crpfb__step_with(det, M, g->v[(k - 1) & 3u], g->f, g->c);
    }
    chirp_span(g->c, M, (crpfb_real)(1.0 / g->pl.dc), lo, hi);
    map_index(g->f, g->c, M, (crpfb_real)(1.0 / g->pl.df), (crpfb_real)(1.0 / g->pl.dc), g->pl.R,
              det->cfg.samples_per_sub, *lo, g->idx);
}

/* cost += E - map[idx - base] for the indices inside [base, base + span);
 * all of them when `all` (one tile: the common, branch-free case). */
static void look_up(const crpfb_detector *det, const uint32_t *restrict idx, size_t M,
                    const crpfb_real *restrict map, uint32_t base, uint32_t span, int all,
                    crpfb_real E, crpfb_real *restrict cost)
{
    size_t j;
    if (all) {
        det->kernels->map_costs(idx, M, map, E, cost);
        return;
    }
    for (j = 0; j < M; j++) {
        const uint32_t t = idx[j] - base; /* (wraps for indices below the tile) */
        cost[j] += t < span ? E - map[t] : 0;
    }
}

#if CRPFB_GRID_SMALL
static void small_store(const crpfb_detector *det, const grid_arrays *g);
#endif

static void grid_prepare(crpfb_detector *det)
{
    const crpfb_config *cfg = &det->cfg;
    grid_arrays g;
#if CRPFB_GRID_TABLE
    uint32_t p, k;
#endif
    grid_arrays_of(det, &g);
#if CRPFB_GRID_SMALL
    if (g.pl.stored)
        small_store(det, &g);
    if (g.tab == NULL)
        return; /* (the tables in the scratch: made every window) */
#endif
    crpfb__powermap_tables(cfg->samples_per_sub, g.pl.R, det->ts, (crpfb_real)g.pl.dc, g.tab);
#if CRPFB_GRID_TABLE
    for (p = 0; p < cfg->blocks; p++)
        for (k = 0; k < cfg->subs_per_block; k++) {
            const size_t s = (size_t)p * cfg->subs_per_block + k;
            grid_step(det, &g, p, k, &g.span[2 * s], &g.span[2 * s + 1]);
            memcpy(g.table + s * g.pl.lanes, g.idx, (size_t)cfg->filters * sizeof(uint32_t));
        }
#endif
}

#if CRPFB_GRID_SMALL
/* The 16-bit states (CRPFB_GRID_SMALL). f in units of fs / 2^16 wraps with
 * the map's period, so its bin is a product and a shift; c in units of
 * dc / 2^s, so its row is a shift. Every step adds the rounding of one
 * increment (at most half a unit), far below the grid step. */
typedef struct small_units {
    crpfb_real inv_uc, inv_uf, hp;
    uint32_t s, nf;
} small_units;

/* round(c / dc) of a 16-bit chirp (ties up), an arithmetic shift without a
 * signed one */
static inline int32_t small_row(int32_t c, uint32_t s)
{
    return (int32_t)((uint32_t)(c + 32768 + (int32_t)(1u << (s - 1))) >> s) - (int32_t)(32768u >> s);
}

/* round(f / df) mod nf of a 16-bit frequency */
static inline uint32_t small_bin(uint32_t f, uint32_t nf)
{
    const uint32_t b = (f * nf + 32768u) >> 16;
    return b >= nf ? b - nf : b;
}

/* The states of lanes j0 .. j0+n-1 from the prior's f0, c0. */
static void small_set(const small_units *u, const crpfb_real *restrict f0,
                      const crpfb_real *restrict c0, uint32_t n, uint16_t *restrict f16,
                      int16_t *restrict c16, int32_t *lo, int32_t *hi)
{
    int32_t a = *lo, b = *hi;
    uint32_t j;
    for (j = 0; j < n; j++) {
        const int32_t c = (int32_t)crpfb__round(c0[j] * u->inv_uc);
        const int32_t t = small_row(c, u->s);
        f16[j] = (uint16_t)(uint32_t)(int32_t)crpfb__round(f0[j] * u->inv_uf);
        c16[j] = (int16_t)c;
        a = t < a ? t : a;
        b = t > b ? t : b;
    }
    *lo = a;
    *hi = b;
}

/*
 * One step of the dynamics (dynamics.c) on the 16-bit states, the normals
 * in c's units: c <- c + v, f <- f + dT c + (dT/2) v, that is
 * f + (dT uc / uf) (c + v/2) = f + hp (2c + v) in f's units (hp: half the
 * step's f units per c unit). The normals come rounded to c's unit (the
 * rounding c gets anyway; in f it adds at most dT uc / 4 a step). vq: this
 * step's normals; when fresh (not NULL), the next step's (fresh[j] in
 * reals) are rounded into vn too.
 */
static void small_step(const small_units *u, const crpfb_real *restrict v,
                       const crpfb_real *restrict next, int16_t *restrict vn, uint32_t n,
                       uint16_t *restrict f16, int16_t *restrict c16, int32_t *lo, int32_t *hi)
{
    const crpfb_real hp = u->hp, inv_uc = u->inv_uc;
    const uint32_t s = u->s;
    int32_t a = *lo, b = *hi;
    uint32_t j;
    for (j = 0; j < n; j++) {
        int32_t q, inc, cn, t;
        const int32_t c = c16[j];
        if (next != NULL) { /* a pair drawn: this step's normal, the next one's kept */
            q = (int32_t)crpfb__round(v[j] * inv_uc);
            vn[j] = (int16_t)(int32_t)crpfb__round(next[j] * inv_uc);
        } else {
            q = vn[j];
        }
        inc = (int32_t)crpfb__round(hp * (crpfb_real)(2 * c + q));
        cn = c + q;
        t = small_row(cn, s);
        f16[j] = (uint16_t)((uint32_t)f16[j] + (uint32_t)inc);
        c16[j] = (int16_t)cn;
        a = t < a ? t : a;
        b = t > b ? t : b;
    }
    *lo = a;
    *hi = b;
}

/* Step k of block p for every filter, batch by batch of the scratch's
 * lanes (a0, a1: two of its arrays); the rows the states span. */
static void small_advance(const crpfb_detector *det, const grid_arrays *g, const small_units *u,
                          uint32_t p, uint32_t k, crpfb_real *a0, crpfb_real *a1, int32_t *lo,
                          int32_t *hi)
{
    const uint32_t M = det->cfg.filters, B = (uint32_t)det->lanes;
    uint32_t j0;
    *lo = INT32_MAX;
    *hi = INT32_MIN;
    for (j0 = 0; j0 < M; j0 += B) {
        crpfb__lanes ln;
        ln.m0 = j0;
        ln.dm = 1;
        ln.i0 = 0;
        ln.di = 0;
        ln.count = M - j0 < B ? M - j0 : B;
        if (k == 0) {
            crpfb__prior_draw(det, p, &ln, a0, a1);
            small_set(u, a0, a1, ln.count, g->f16 + j0, g->c16 + j0, lo, hi);
            continue;
        }
        /* one Box-Muller pair serves steps 2i+1 and 2i+2: the second's
         * normal waits in vn */
        if (((k - 1) & 1u) == 0) {
            crpfb__normals2(det, p, (k - 1) >> 2, ((k - 1) >> 1) & 1u, &ln, a0, a1);
            small_step(u, a0, a1, g->vn + j0, ln.count, g->f16 + j0, g->c16 + j0, lo, hi);
        } else {
            small_step(u, NULL, NULL, g->vn + j0, ln.count, g->f16 + j0, g->c16 + j0, lo, hi);
        }
    }
}

/* cost += E - map at every state whose row lies in [j0, j0 + nrows), for
 * rows t = (c + off) >> s - j0 (small_row). Out of line: the loop keeps its
 * constants in registers. */
static CRPFB__NOINLINE void small_look_up(const uint16_t *restrict f16, const int16_t *restrict c16,
                                          size_t M, const crpfb_real *restrict map, uint32_t s,
                                          int32_t j0, uint32_t nrows, uint32_t R, uint32_t L,
                                          crpfb_real E, crpfb_real *restrict cost)
{
    const uint32_t nf = R * L, off = 32768u + (1u << (s - 1));
    const uint32_t base = (32768u >> s) + (uint32_t)j0; /* (mod 2^32) */
    size_t j;
    for (j = 0; j < M; j++) {
        const uint32_t t = (((uint32_t)((int32_t)c16[j] + (int32_t)off)) >> s) - base;
        if (t < nrows) {
            const uint32_t i = small_bin(f16[j], nf);
#if CRPFB__PM_BATCH == 1
            cost[j] += E - map[(size_t)t * nf + i];
#else
            cost[j] += E - map[crpfb__powermap_at(t, i, R, L)];
#endif
        }
    }
}

static void small_units_of(const crpfb_detector *det, const crpfb__grid_plan *pl, small_units *u)
{
    u->s = pl->cshift;
    u->nf = pl->nf;
    u->inv_uc = (crpfb_real)((double)(1u << u->s) / pl->dc);
    u->inv_uf = (crpfb_real)(65536.0 / det->cfg.sample_rate);
    u->hp = (crpfb_real)(0.5 * (double)det->dT * (pl->dc / (double)(1u << u->s)) *
                         (65536.0 / det->cfg.sample_rate));
}

/* The 16-bit cell of a state: its bin above its row + 2^(rbits-1). */
static inline uint32_t small_cell(uint32_t f, int32_t c, uint32_t s, uint32_t nf, uint32_t rbits)
{
    return (small_bin(f, nf) << rbits) | (uint32_t)(small_row(c, s) + (int32_t)(1u << (rbits - 1)));
}

/* A move's digit from the cells before and after it, or 7 if it is none
 * of the seven (small_stored). */
static uint32_t small_digit(uint32_t a, uint32_t b, uint32_t rbits)
{
    const uint32_t rmask = (1u << rbits) - 1, nf = 1u << (16 - rbits), half = 1u << (rbits - 2);
    const int32_t dr = (int32_t)(b & rmask) - (int32_t)(a & rmask);
    uint32_t base, e;
    if (dr < -1 || dr > 1)
        return 7;
    /* floor((r_a + r_b - 1) / 4) + half: as the decoder forms it */
    base = ((2u * (a & rmask) + (uint32_t)(dr + 3)) >> 2) - 1u - half;
    e = ((b >> rbits) - (a >> rbits) - base) & (nf - 1);
    if (e > (dr == 0 ? 2u : 1u))
        return 7;
    return dr < 0 ? e : dr == 0 ? 2 + e : 5 + e;
}

/* The decoder's table: for the row's parity p and digit d, the cell's move
 * less (r >> 1) bins (added by the decoder), mod 2^16. */
static void small_moves(uint32_t rbits, uint32_t T[16])
{
    static const int8_t dr[7] = {-1, -1, 0, 0, 0, 1, 1}, e[7] = {0, 1, 0, 1, 2, 0, 1};
    const int32_t half = (int32_t)(1u << (rbits - 2));
    uint32_t p, d;
    for (p = 0; p < 2; p++) {
        for (d = 0; d < 8; d++) {
            const int32_t i = d < 7 ? (int32_t)d : 2; /* (no digit 7) */
            const int32_t db = (((int32_t)(2 * p) + dr[i] + 3) >> 2) - 1 - half + e[i];
            T[2 * d + p] = ((uint32_t)db << rbits) + (uint32_t)dr[i];
        }
    }
}

/*
 * The moves of every filter and step, at crpfb_init: block by block, the
 * lanes of the scratch at a time through all K steps (the generator is
 * counter-based: the same numbers as step by step), the 16-bit recurrences
 * of small_advance, each move's digit against its cells. A move none of the
 * seven sets the flag: the grid draws every window instead.
 */
static void small_store(const crpfb_detector *det, const grid_arrays *g)
{
    const uint32_t M = det->cfg.filters, K = det->cfg.subs_per_block, B = (uint32_t)det->lanes;
    const uint32_t W = (M + SMALL_DIGITS - 1) / SMALL_DIGITS, rb = g->pl.rbits;
    const int32_t rlim = (int32_t)(1u << (rb - 1)) - 2;
    crpfb_real *a0 = det->scratch, *a1 = det->scratch + B;
    uint16_t *f16 = (uint16_t *)(void *)(det->scratch + 2 * B), *prev = f16 + B;
    int16_t *c16 = (int16_t *)(void *)(prev + B), *vn = c16 + B;
    small_units u;
    uint32_t p, j0, j, k, ok = 1;
    small_units_of(det, &g->pl, &u);
    memset(g->code, 0, (size_t)small_code_words(&det->cfg) * 4u);
    for (p = 0; p < det->cfg.blocks; p++) {
        int16_t *span = g->span16 + (size_t)2 * p * K;
        for (k = 0; k < K; k++) {
            span[2 * k] = INT16_MAX;
            span[2 * k + 1] = INT16_MIN;
        }
        for (j0 = 0; j0 < M; j0 += B) {
            crpfb__lanes ln;
            int32_t lo, hi;
            ln.m0 = j0;
            ln.dm = 1;
            ln.i0 = 0;
            ln.di = 0;
            ln.count = M - j0 < B ? M - j0 : B;
            for (k = 0; k < K; k++) {
                uint32_t *code = g->code + ((size_t)p * (K - 1) + (k > 0 ? k - 1 : 0)) * W;
                lo = INT32_MAX;
                hi = INT32_MIN;
                if (k == 0) {
                    crpfb__prior_draw(det, p, &ln, a0, a1);
                    small_set(&u, a0, a1, ln.count, f16, c16, &lo, &hi);
                } else if (((k - 1) & 1u) == 0) {
                    crpfb__normals2(det, p, (k - 1) >> 2, ((k - 1) >> 1) & 1u, &ln, a0, a1);
                    small_step(&u, a0, a1, vn, ln.count, f16, c16, &lo, &hi);
                } else {
                    small_step(&u, NULL, NULL, vn, ln.count, f16, c16, &lo, &hi);
                }
                ok &= lo >= -rlim && hi <= rlim;
                span[2 * k] = (int16_t)(lo < span[2 * k] ? (lo < -rlim ? -rlim : lo) : span[2 * k]);
                span[2 * k + 1] =
                    (int16_t)(hi > span[2 * k + 1] ? (hi > rlim ? rlim : hi) : span[2 * k + 1]);
                for (j = 0; j < ln.count; j++) {
                    const uint32_t m = j0 + j;
                    const uint32_t cell = small_cell(f16[j], c16[j], u.s, u.nf, rb) & 0xFFFFu;
                    if (k > 0) {
                        const uint32_t d = small_digit(prev[j], cell, rb);
                        static const uint32_t pow7[SMALL_DIGITS] = {
                            1u, 7u, 49u, 343u, 2401u, 16807u, 117649u, 823543u, 5764801u,
                            40353607u, 282475249u};
                        ok &= d < 7;
                        code[m / SMALL_DIGITS] += (d < 7 ? d : 0) * pow7[m % SMALL_DIGITS];
                    }
                    prev[j] = (uint16_t)cell;
                }
            }
        }
    }
    *g->flag = ok ? 0 : 1;
}

/* The scratch during a window (B lanes an array): two arrays of the
 * prior, then the FFT work and the tables where the plan puts them. */
static void small_scratch(const crpfb_detector *det, grid_arrays *g, crpfb_real *scratch)
{
    const size_t B = det->lanes;
    if (g->pl.work_in_scratch)
        g->work = scratch + 2 * B;
    if (g->pl.tab_in_scratch) {
        g->tab = scratch + 2 * B + CRPFB__PM_WORK_REALS(det->cfg.samples_per_sub, g->pl.R);
        crpfb__powermap_tables(det->cfg.samples_per_sub, g->pl.R, det->ts, (crpfb_real)g->pl.dc, g->tab);
    }
}

/* One filter's move by digit d and the look-up of the first tile: cost +=
 * E - map at the cell when its row field lies in [base, base + nrows). */
#if defined(__GNUC__)
#define SMALL_INLINE static inline __attribute__((always_inline))
#else
#define SMALL_INLINE static inline
#endif
SMALL_INLINE void small_move1(uint32_t d, const uint32_t *restrict T, uint32_t rb,
                              uint16_t *restrict cell, const crpfb_real *restrict map, uint32_t base,
                              uint32_t nrows, int all, uint32_t R, uint32_t L, crpfb_real E,
                              crpfb_real *restrict cost)
{
    const uint32_t rmask = (1u << rb) - 1;
    uint32_t s = *cell, t;
    s = (s + ((s & (rmask & ~1u)) << (rb - 1)) + T[(d << 1) | (s & 1u)]) & 0xFFFFu;
    *cell = (uint16_t)s;
    t = (s & rmask) - base;
#if CRPFB__PM_BATCH == 1
    (void)R;
    (void)L;
    if (all || t < nrows)
        *cost += E - map[(size_t)(t << (16 - rb)) + (s >> rb)];
#else
    if (all || t < nrows)
        *cost += E - map[crpfb__powermap_at(t, s >> rb, R, L)];
#endif
}

/* One step's moves, eleven digits a word (q = w / 7 exactly for w < 2^31). */
SMALL_INLINE void small_move_body(const uint32_t *restrict code, uint32_t M,
                                  const uint32_t *restrict T, uint32_t rb, uint16_t *restrict cell,
                                  const crpfb_real *restrict map, uint32_t base, uint32_t nrows,
                                  int all, uint32_t R, uint32_t L, crpfb_real E,
                                  crpfb_real *restrict cost)
{
    const uint32_t full = M / SMALL_DIGITS;
    uint32_t i, n, w;
    for (i = 0; i < full; i++) {
        w = code[i];
        for (n = 0; n < SMALL_DIGITS; n++) {
            const uint32_t q = (uint32_t)(((uint64_t)w * 2454267027u) >> 34);
            small_move1(w - 7u * q, T, rb, cell + n, map, base, nrows, all, R, L, E, cost + n);
            w = q;
        }
        cell += SMALL_DIGITS;
        cost += SMALL_DIGITS;
    }
    w = code[full];
    for (n = 0; n < M - full * SMALL_DIGITS; n++) {
        const uint32_t q = (uint32_t)(((uint64_t)w * 2454267027u) >> 34);
        small_move1(w - 7u * q, T, rb, cell + n, map, base, nrows, all, R, L, E, cost + n);
        w = q;
    }
}

/* Out of line: the loop keeps its constants in registers; R L = 128 (rb =
 * 9, the paper's sim2) with constant shifts, and without the row test when
 * the map holds the whole step (the common case). */
static CRPFB__NOINLINE void small_move_128(const uint32_t *restrict code, uint32_t M,
                                           const uint32_t *restrict T, uint16_t *restrict cell,
                                           const crpfb_real *restrict map, uint32_t base,
                                           uint32_t nrows, uint32_t R, uint32_t L, crpfb_real E,
                                           crpfb_real *restrict cost)
{
    small_move_body(code, M, T, 9, cell, map, base, nrows, 0, R, L, E, cost);
}

static CRPFB__NOINLINE void small_move_128_all(const uint32_t *restrict code, uint32_t M,
                                               const uint32_t *restrict T, uint16_t *restrict cell,
                                               const crpfb_real *restrict map, uint32_t base,
                                               uint32_t R, uint32_t L, crpfb_real E,
                                               crpfb_real *restrict cost)
{
    small_move_body(code, M, T, 9, cell, map, base, 0, 1, R, L, E, cost);
}

static CRPFB__NOINLINE void small_move_any(const uint32_t *restrict code, uint32_t M,
                                           const uint32_t *restrict T, uint32_t rb,
                                           uint16_t *restrict cell, const crpfb_real *restrict map,
                                           uint32_t base, uint32_t nrows, uint32_t R, uint32_t L,
                                           crpfb_real E, crpfb_real *restrict cost)
{
    small_move_body(code, M, T, rb, cell, map, base, nrows, 0, R, L, E, cost);
}

static void small_move(const uint32_t *restrict code, uint32_t M, const uint32_t *restrict T,
                       uint32_t rb, uint16_t *restrict cell, const crpfb_real *restrict map,
                       uint32_t base, uint32_t nrows, int all, uint32_t R, uint32_t L, crpfb_real E,
                       crpfb_real *restrict cost)
{
    if (rb == 9 && all)
        small_move_128_all(code, M, T, cell, map, base, R, L, E, cost);
    else if (rb == 9)
        small_move_128(code, M, T, cell, map, base, nrows, R, L, E, cost);
    else
        small_move_any(code, M, T, rb, cell, map, base, nrows, R, L, E, cost);
}

/* The look-up of a further tile on the cells (small_move's, no move). */
static CRPFB__NOINLINE void small_cell_look_up(const uint16_t *restrict cell, uint32_t M, uint32_t rb,
                                               const crpfb_real *restrict map, uint32_t base,
                                               uint32_t nrows, uint32_t R, uint32_t L, crpfb_real E,
                                               crpfb_real *restrict cost)
{
    const uint32_t rmask = (1u << rb) - 1;
    uint32_t j;
#if CRPFB__PM_BATCH == 1
    (void)R;
    (void)L;
#endif
    for (j = 0; j < M; j++) {
        const uint32_t s = cell[j], t = (s & rmask) - base;
        if (t < nrows) {
#if CRPFB__PM_BATCH == 1
            cost[j] += E - map[(size_t)(t << (16 - rb)) + (s >> rb)];
#else
            cost[j] += E - map[crpfb__powermap_at(t, s >> rb, R, L)];
#endif
        }
    }
}

/* The prior's cells of block p, batch by batch, and the look-up of the
 * first tile (small_move's for step 0). */
static void small_prior(const crpfb_detector *det, const grid_arrays *g, const small_units *u,
                        uint32_t p, crpfb_real *a0, crpfb_real *a1, uint32_t base, uint32_t nrows,
                        crpfb_real E, crpfb_real *cost)
{
    const uint32_t M = det->cfg.filters, B = (uint32_t)det->lanes, rb = g->pl.rbits;
    const uint32_t rmask = (1u << rb) - 1;
    uint32_t j0, j;
    for (j0 = 0; j0 < M; j0 += B) {
        crpfb__lanes ln;
        ln.m0 = j0;
        ln.dm = 1;
        ln.i0 = 0;
        ln.di = 0;
        ln.count = M - j0 < B ? M - j0 : B;
        crpfb__prior_draw(det, p, &ln, a0, a1);
        for (j = 0; j < ln.count; j++) {
            /* small_set's rounding */
            const int32_t c = (int32_t)crpfb__round(a1[j] * u->inv_uc);
            const uint32_t f = (uint32_t)(int32_t)crpfb__round(a0[j] * u->inv_uf) & 0xFFFFu;
            const uint32_t s = small_cell(f, (int16_t)c, u->s, u->nf, rb) & 0xFFFFu;
            const uint32_t t = (s & rmask) - base;
            g->cell[j0 + j] = (uint16_t)s;
            if (t < nrows)
                cost[j0 + j] += E - g->map[crpfb__powermap_at(t, s >> rb, g->pl.R, det->cfg.samples_per_sub)];
        }
    }
}

/* A window on the stored moves: per step the map of its rows (the stored
 * span) in tiles, the moves and first tile's look-up in one pass. */
static void run_stored(const crpfb__run *r, const grid_arrays *g, const small_units *u,
                       crpfb_real *cost)
{
    const crpfb_detector *det = r->det;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block, M = det->cfg.filters;
    const uint32_t W = (M + SMALL_DIGITS - 1) / SMALL_DIGITS, rb = g->pl.rbits;
    const uint32_t roff = 1u << (rb - 1);
    const int16_t *span = g->span16 + (size_t)2 * r->p * K;
    crpfb_real *a0 = r->scratch, *a1 = r->scratch + det->lanes;
    uint32_t T[16], k;
    small_moves(rb, T);
    for (k = 0; k < K; k++) {
        const int32_t lo = span[2 * k], hi = span[2 * k + 1];
        int32_t j0;
        for (j0 = lo; j0 <= hi; j0 += (int32_t)g->pl.rows) {
            const uint32_t left = (uint32_t)(hi - j0 + 1);
            const uint32_t nrows = left < g->pl.rows ? left : g->pl.rows;
            const uint32_t base = (uint32_t)(j0 + (int32_t)roff);
            det->kernels->powermap(r->z + (size_t)2 * k * L, L, g->pl.R, det->ts,
                                   (crpfb_real)g->pl.dc, j0, nrows, g->tab, g->map, g->work);
            if (j0 != lo)
                small_cell_look_up(g->cell, M, rb, g->map, base, nrows, g->pl.R, L, r->energy[k], cost);
            else if (k == 0)
                small_prior(det, g, u, r->p, a0, a1, base, nrows, r->energy[k], cost);
            else
                small_move(g->code + ((size_t)r->p * (K - 1) + k - 1) * W, M, T, rb, g->cell, g->map,
                           base, nrows, left <= g->pl.rows, g->pl.R, L, r->energy[k], cost);
        }
    }
}

static void run_small(const crpfb__run *r, crpfb_real *cost)
{
    const crpfb_detector *det = r->det;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block, M = det->cfg.filters;
    const size_t B = det->lanes;
    crpfb_real *a0 = r->scratch, *a1 = r->scratch + B;
    grid_arrays g;
    small_units u;
    size_t j;
    uint32_t k;

    grid_arrays_of(det, &g);
    small_scratch(det, &g, r->scratch);
    small_units_of(det, &g.pl, &u);
    for (j = 0; j < M; j++)
        cost[j] = 0;
    if (g.pl.stored && *g.flag == 0) {
        run_stored(r, &g, &u, cost);
        return;
    }
    for (k = 0; k < K; k++) {
        int32_t lo, hi, j0;
        small_advance(det, &g, &u, r->p, k, a0, a1, &lo, &hi);
        for (j0 = lo; j0 <= hi; j0 += (int32_t)g.pl.rows) {
            const uint32_t left = (uint32_t)(hi - j0 + 1);
            const uint32_t nrows = left < g.pl.rows ? left : g.pl.rows;
            det->kernels->powermap(r->z + (size_t)2 * k * L, L, g.pl.R, det->ts,
                                   (crpfb_real)g.pl.dc, j0, nrows, g.tab, g.map, g.work);
            small_look_up(g.f16, g.c16, M, g.map, u.s, j0, nrows, g.pl.R, L, r->energy[k], cost);
        }
    }
}
#endif

static void run_grid(const crpfb__run *r, uint32_t m0, uint32_t count, crpfb_real *cost)
{
    const crpfb_detector *det = r->det;
    const uint32_t L = det->cfg.samples_per_sub, K = det->cfg.subs_per_block, M = det->cfg.filters;
    grid_arrays g;
    size_t j;
    uint32_t k;

#if CRPFB_GRID_SMALL
    (void)m0;
    (void)count;
    (void)j;
    (void)k;
    (void)g;
    (void)L;
    (void)K;
    (void)M;
    run_small(r, cost);
    return;
#endif
    grid_arrays_of(det, &g);
    (void)m0;
    (void)count; /* all M filters at once */
    for (j = 0; j < M; j++)
        cost[j] = 0;
    for (k = 0; k < K; k++) {
        const crpfb_real E = r->energy[k];
        const uint32_t tile = g.pl.rows * g.pl.nf;
        const uint32_t *idx;
        int32_t lo, hi, j0;
#if CRPFB_GRID_TABLE
        const size_t s = (size_t)r->p * K + k;
        idx = g.table + s * g.pl.lanes;
        lo = g.span[2 * s];
        hi = g.span[2 * s + 1];
#else
        grid_step(det, &g, r->p, k, &lo, &hi);
        idx = g.idx;
#endif
        for (j0 = lo; j0 <= hi; j0 += (int32_t)g.pl.rows) {
            const uint32_t left = (uint32_t)(hi - j0 + 1);
            const uint32_t nrows = left < g.pl.rows ? left : g.pl.rows;
            det->kernels->powermap(r->z + (size_t)2 * k * L, L, g.pl.R, det->ts,
                                   (crpfb_real)g.pl.dc, j0, nrows, g.tab, g.map, g.work);
            look_up(det, idx, M, g.map, (uint32_t)(j0 - lo) * g.pl.nf, tile, j0 == lo && left <= g.pl.rows,
                    E, cost);
        }
    }
}

/* Its own options: the steps, the map's phases and indices (the plan), and
 * the chirp rows of the map, up to dc / 2 beyond the states. */
static crpfb_status grid_check(const crpfb_config *cfg)
{
    crpfb__grid_plan pl;
    double C, F, dT = (double)cfg->samples_per_sub / cfg->sample_rate;
    crpfb__state_bounds(cfg, &C, &F);
    if (cfg->grid.dc > 0 && crpfb__finite(cfg->grid.dc))
        C += 0.5 * cfg->grid.dc;
    if (!(F * dT + C * dT * dT <= CRPFB__PHASE_MAX))
        return CRPFB_E_PHASE_RANGE;
    if (!crpfb__real_holds(C) || !crpfb__real_holds(dT * C))
        return CRPFB_E_REAL_RANGE;
    return crpfb__grid_plan_make(cfg, &pl);
}

static void grid_segments(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT])
{
    crpfb__grid_plan pl;
    (void)crpfb__grid_plan_make(cfg, &pl); /* (checked) */
    bytes[CRPFB_SEG_GRID] = pl.bytes;
}

/* The bank on the grid evaluation: the winner is chosen on the power maps
 * and replayed by the exact bank. */
const crpfb__algo crpfb__algo_grid = {
    "grid-bank", CRPFB__ALGO_TRAJECTORIES,
    grid_check, crpfb__bank_filters, crpfb__bank_lanes, grid_segments, grid_prepare,
    crpfb__chunk_all, run_grid, crpfb__replay_n1, NULL,
};
