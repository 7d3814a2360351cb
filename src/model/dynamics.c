/*
 * dynamics.c - the piecewise-LFM state model (SPEC section 2, paper eq. 2):
 *   f <- f + dT c + (dT/2) v,   c <- c + v,   v ~ N(0, sigma_v^2).
 *
 * One generator block gives four normals (two Box-Muller pairs, both
 * branches), so it serves four consecutive steps (crpfb_rng.h).
 */
#include "core/internal.h"
#include "rng/philox.h"
#include "kernels/philox_simd.h"
#include "rng/rng_map.h"

/* The four normals of block (i, m, g) from its words. */
static inline void normals_of(const uint32_t w[4], crpfb_real sigma, crpfb_real v[4])
{
    crpfb_real a, b, c, d;
    crpfb__normal_pair(w[0], w[1], &a, &b);
    crpfb__normal_pair(w[2], w[3], &c, &d);
    v[0] = sigma * a;
    v[1] = sigma * b;
    v[2] = sigma * c;
    v[3] = sigma * d;
}

#ifdef CRPFB__HAVE_PHILOX_SIMD
/* The normals of one group of words (a separate function: its restrict
 * parameters let the loop vectorise). */
static void normals_group(const uint32_t *restrict w0, const uint32_t *restrict w1,
                          const uint32_t *restrict w2, const uint32_t *restrict w3,
                          crpfb_real sigma, crpfb_real *restrict v0, crpfb_real *restrict v1,
                          crpfb_real *restrict v2, crpfb_real *restrict v3)
{
    int t;
    for (t = 0; t < CRPFB__PHILOX_W; t++) {
        crpfb_real a, b, c, d;
        crpfb__normal_pair(w0[t], w1[t], &a, &b);
        crpfb__normal_pair(w2[t], w3[t], &c, &d);
        v0[t] = sigma * a;
        v1[t] = sigma * b;
        v2[t] = sigma * c;
        v3[t] = sigma * d;
    }
}

/* Built-in generator, CRPFB__PHILOX_W lanes per call. The v arrays are padded
 * to CRPFB_LANES (a multiple of the width), so whole groups are stored. */
static void normals_philox(uint32_t k0, uint32_t k1, uint32_t i0, uint32_t di, uint32_t m0,
                           uint32_t dm, uint32_t g, uint32_t c3, uint32_t count,
                           crpfb_real sigma, crpfb_real *v0, crpfb_real *v1, crpfb_real *v2,
                           crpfb_real *v3)
{
    uint32_t j;
    for (j = 0; j < count; j += CRPFB__PHILOX_W) {
        uint32_t w0[CRPFB__PHILOX_W], w1[CRPFB__PHILOX_W], w2[CRPFB__PHILOX_W], w3[CRPFB__PHILOX_W];
        crpfb__philox_lanes(k0, k1, i0 + j * di, di, m0 + j * dm, dm, g, c3, w0, w1, w2, w3);
        normals_group(w0, w1, w2, w3, sigma, v0 + j, v1 + j, v2 + j, v3 + j);
    }
}
#else
/* Built-in generator inline; restrict parameters and plain locals so the loop
 * vectorises across lanes. */
static void normals_philox(uint32_t k0, uint32_t k1, uint32_t i0, uint32_t di, uint32_t m0,
                           uint32_t dm, uint32_t g, uint32_t c3, uint32_t count,
                           crpfb_real sigma, crpfb_real *restrict v0, crpfb_real *restrict v1,
                           crpfb_real *restrict v2, crpfb_real *restrict v3)
{
    uint32_t j;
    for (j = 0; j < count; j++) {
        uint32_t w[4];
        crpfb_real v[4];
        crpfb__philox(k0, k1, i0 + j * di, m0 + j * dm, g, c3, w);
        normals_of(w, sigma, v);
        v0[j] = v[0];
        v1[j] = v[1];
        v2[j] = v[2];
        v3[j] = v[3];
    }
}
#endif

/* The four normals of lane j for group g, through the pluggable generator. */
static void lane_normals(const crpfb_detector *det, uint32_t block, uint32_t g,
                         const crpfb__lanes *ln, uint32_t j, crpfb_real sigma, crpfb_real v[4])
{
    uint32_t w[4];
    crpfb_rng_draw(&det->rng, det->cfg.seed, ln->i0 + j * ln->di, ln->m0 + j * ln->dm, g, block,
                   CRPFB_STREAM_PROPAGATE, w);
    normals_of(w, sigma, v);
}

/* One step of the dynamics for one state (f first, with the old c). */
static inline void step(crpfb_real *f, crpfb_real *c, crpfb_real v, crpfb_real dT,
                        crpfb_real half)
{
    *f = *f + dT * *c + half * v;
    *c = *c + v;
}

void crpfb__normals4(const crpfb_detector *det, uint32_t block, uint32_t g,
                     const crpfb__lanes *ln, crpfb_real *const v[4])
{
    const crpfb_real sigma = (crpfb_real)det->cfg.sigma_v;
    uint32_t j;
    if (det->rng.generate == NULL) {
        normals_philox((uint32_t)det->cfg.seed, (uint32_t)(det->cfg.seed >> 32), ln->i0, ln->di,
                       ln->m0, ln->dm, g, (block << 2) | CRPFB_STREAM_PROPAGATE, ln->count,
                       sigma, v[0], v[1], v[2], v[3]);
        return;
    }
    for (j = 0; j < ln->count; j++) {
        crpfb_real x[4];
        lane_normals(det, block, g, ln, j, sigma, x);
        v[0][j] = x[0];
        v[1][j] = x[1];
        v[2][j] = x[2];
        v[3][j] = x[3];
    }
}

void crpfb__advance(const crpfb_detector *det, uint32_t count, const crpfb_real *restrict v,
                    crpfb_real *restrict f, crpfb_real *restrict c)
{
    const crpfb_real dT = det->dT, half = det->dT * (crpfb_real)0.5;
    uint32_t j;
    for (j = 0; j < count; j++)
        step(&f[j], &c[j], v[j], dT, half);
}

void crpfb__propagate(const crpfb_detector *det, uint32_t block, uint32_t k,
                      const crpfb__lanes *ln, crpfb_real *f, crpfb_real *c)
{
    const crpfb_real sigma = (crpfb_real)det->cfg.sigma_v;
    const crpfb_real dT = det->dT, half = det->dT * (crpfb_real)0.5;
    uint32_t j;
    for (j = 0; j < ln->count; j++) {
        crpfb_real v[4];
        lane_normals(det, block, (k - 1) >> 2, ln, j, sigma, v);
        step(&f[j], &c[j], v[(k - 1) & 3u], dT, half);
    }
}
