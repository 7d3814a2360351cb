/*
 * dynamics.c - the piecewise-LFM state model (docs/algorithm.md, paper eq. 2):
 *   f <- f + dT c + (dT/2) v,   c <- c + v,   v ~ N(0, sigma_v^2).
 *
 * One generator call gives four normals (two Box-Muller pairs, both
 * branches), so it serves four consecutive steps (crpfb_rng.h). The built-in
 * generator's normals come from the detector's kernel table.
 */
#include "model/model.h"
#include "rng/philox.h"
#include "rng/rng_map.h"

/* The four normals of lane j for group g, through the pluggable generator. */
static void lane_normals(const crpfb_detector *det, uint32_t p, uint32_t g,
                         const crpfb__lanes *ln, uint32_t j, crpfb_real sigma, crpfb_real v[4])
{
    uint32_t w[4];
    crpfb_real a, b, c, d;
    crpfb_rng_draw(&det->rng, det->cfg.seed, ln->i0 + j * ln->di, ln->m0 + j * ln->dm, g, p,
                   CRPFB_STREAM_PROPAGATE, w);
    crpfb__normal_pair(w[0], w[1], &a, &b);
    crpfb__normal_pair(w[2], w[3], &c, &d);
    v[0] = sigma * a;
    v[1] = sigma * b;
    v[2] = sigma * c;
    v[3] = sigma * d;
}

/* One step of the dynamics for one state (f first, with the old c). */
static inline void step(crpfb_real *f, crpfb_real *c, crpfb_real v, crpfb_real dT,
                        crpfb_real half)
{
    *f = *f + dT * *c + half * v;
    *c = *c + v;
}

void crpfb__normals4(const crpfb_detector *det, uint32_t p, uint32_t g, const crpfb__lanes *ln,
                     crpfb_real *const v[4])
{
    const crpfb_real sigma = (crpfb_real)det->cfg.sigma_v;
    uint32_t j;
    if (det->rng.generate == NULL) {
        crpfb__normals_args a;
        a.k0 = (uint32_t)det->cfg.seed;
        a.k1 = (uint32_t)(det->cfg.seed >> 32);
        a.i0 = ln->i0;
        a.di = ln->di;
        a.m0 = ln->m0;
        a.dm = ln->dm;
        a.g = g;
        a.c3 = (p << 2) | CRPFB_STREAM_PROPAGATE;
        a.count = ln->count;
        a.sigma = sigma;
        det->kernels->normals4(&a, v);
        return;
    }
    for (j = 0; j < ln->count; j++) {
        crpfb_real x[4];
        lane_normals(det, p, g, ln, j, sigma, x);
        v[0][j] = x[0];
        v[1][j] = x[1];
        v[2][j] = x[2];
        v[3][j] = x[3];
    }
}

#if CRPFB_GRID_SMALL /* (its only caller: the grid in little memory) */
/* The built-in generator's half group: Philox inline and the pair's words
 * picked by value, so the words stay in registers. */
static void normals2_philox(uint32_t k0, uint32_t k1, const crpfb__lanes *ln, uint32_t g,
                            uint32_t c3, uint32_t half, crpfb_real sigma, crpfb_real *restrict va,
                            crpfb_real *restrict vb)
{
    uint32_t j;
    for (j = 0; j < ln->count; j++) {
        uint32_t w[4];
        crpfb_real a, b;
        crpfb__philox(k0, k1, ln->i0 + j * ln->di, ln->m0 + j * ln->dm, g, c3, w);
        crpfb__normal_pair(half ? w[2] : w[0], half ? w[3] : w[1], &a, &b);
        va[j] = sigma * a;
        vb[j] = sigma * b;
    }
}

void crpfb__normals2(const crpfb_detector *det, uint32_t p, uint32_t g, uint32_t half,
                     const crpfb__lanes *ln, crpfb_real *restrict va, crpfb_real *restrict vb)
{
    const crpfb_real sigma = (crpfb_real)det->cfg.sigma_v;
    const uint32_t h = 2 * (half & 1u);
    uint32_t j;
    if (det->rng.generate == NULL) {
        normals2_philox((uint32_t)det->cfg.seed, (uint32_t)(det->cfg.seed >> 32), ln, g,
                        (p << 2) | CRPFB_STREAM_PROPAGATE, half & 1u, sigma, va, vb);
        return;
    }
    for (j = 0; j < ln->count; j++) {
        uint32_t w[4];
        crpfb_real a, b;
        crpfb_rng_draw(&det->rng, det->cfg.seed, ln->i0 + j * ln->di, ln->m0 + j * ln->dm, g, p,
                       CRPFB_STREAM_PROPAGATE, w);
        crpfb__normal_pair(w[h], w[h + 1], &a, &b);
        va[j] = sigma * a;
        vb[j] = sigma * b;
    }
}
#endif

void crpfb__step_with(const crpfb_detector *det, uint32_t count, const crpfb_real *restrict v,
                      crpfb_real *restrict f, crpfb_real *restrict c)
{
    const crpfb_real dT = det->dT, half = det->dT * (crpfb_real)0.5;
    uint32_t j;
    for (j = 0; j < count; j++)
        step(&f[j], &c[j], v[j], dT, half);
}

void crpfb__step_draw(const crpfb_detector *det, uint32_t p, uint32_t k, const crpfb__lanes *ln,
                      crpfb_real *f, crpfb_real *c)
{
    /* a kernel stores whole groups of lanes: room for the widest group */
    crpfb_real buf[4][CRPFB__KERNEL_GROUP_MAX];
    crpfb_real *const v[4] = {buf[0], buf[1], buf[2], buf[3]};
    crpfb__lanes one = *ln;
    uint32_t j;
    one.count = 1;
    for (j = 0; j < ln->count; j++) {
        one.i0 = ln->i0 + j * ln->di;
        one.m0 = ln->m0 + j * ln->dm;
        crpfb__normals4(det, p, (k - 1) >> 2, &one, v);
        crpfb__step_with(det, 1, v[(k - 1) & 3u], f + j, c + j);
    }
}

void crpfb__trajectory(const crpfb_detector *det, uint32_t p, uint32_t m, crpfb_real *f,
                       crpfb_real *c)
{
    crpfb__lanes ln;
    crpfb_real fk, ck;
    uint32_t k;
    ln.m0 = m;
    ln.dm = 1;
    ln.i0 = 0;
    ln.di = 0;
    ln.count = 1;
    crpfb_real buf[4][CRPFB__KERNEL_GROUP_MAX];
    crpfb_real *const v[4] = {buf[0], buf[1], buf[2], buf[3]};
    crpfb__prior_draw(det, p, &ln, &fk, &ck);
    /* one lane: the same normals as the bank's batches (crpfb__step_draw's),
     * each group of four steps' drawn once */
    for (k = 0; k < det->cfg.subs_per_block; k++) {
        if (k > 0) {
            if (((k - 1) & 3u) == 0)
                crpfb__normals4(det, p, (k - 1) >> 2, &ln, v);
            crpfb__step_with(det, 1, v[(k - 1) & 3u], &fk, &ck);
        }
        f[k] = fk;
        c[k] = ck;
    }
}
