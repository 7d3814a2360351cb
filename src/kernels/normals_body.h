/*
 * normals_body.h - the built-in generator's normals for a set of lanes:
 * Philox4x32-10 words (SIMD where the instruction set has the even/odd
 * 32x32 multiply), then both Box-Muller branches of two pairs (crpfb_rng.h).
 * Included once by each kernels_<isa>.c, which sets CRPFB__ISA_VECTOR_BYTES.
 */
#ifndef CRPFB_NORMALS_BODY_H
#define CRPFB_NORMALS_BODY_H

#include "kernels/kernels.h"
#include "kernels/philox_simd.h"
#include "rng/philox.h"
#include "rng/rng_map.h"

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

/* CRPFB__PHILOX_W lanes per call; the v arrays are padded to CRPFB_LANES (a
 * multiple of the width), so whole groups are stored. */
static void normals4(const crpfb__normals_args *a, crpfb_real *const v[4])
{
    uint32_t j;
    for (j = 0; j < a->count; j += CRPFB__PHILOX_W) {
        uint32_t w0[CRPFB__PHILOX_W], w1[CRPFB__PHILOX_W], w2[CRPFB__PHILOX_W], w3[CRPFB__PHILOX_W];
        crpfb__philox_lanes(a->k0, a->k1, a->i0 + j * a->di, a->di, a->m0 + j * a->dm, a->dm, a->g,
                            a->c3, w0, w1, w2, w3);
        normals_group(w0, w1, w2, w3, a->sigma, v[0] + j, v[1] + j, v[2] + j, v[3] + j);
    }
}
#else
/* Philox inline; restrict parameters and plain locals so the loop can
 * vectorise across lanes. */
static void normals_lanes(uint32_t k0, uint32_t k1, uint32_t i0, uint32_t di, uint32_t m0,
                          uint32_t dm, uint32_t g, uint32_t c3, uint32_t count, crpfb_real sigma,
                          crpfb_real *restrict v0, crpfb_real *restrict v1,
                          crpfb_real *restrict v2, crpfb_real *restrict v3)
{
    uint32_t j;
    for (j = 0; j < count; j++) {
        uint32_t w[4];
        crpfb_real a, b, c, d;
        crpfb__philox(k0, k1, i0 + j * di, m0 + j * dm, g, c3, w);
        crpfb__normal_pair(w[0], w[1], &a, &b);
        crpfb__normal_pair(w[2], w[3], &c, &d);
        v0[j] = sigma * a;
        v1[j] = sigma * b;
        v2[j] = sigma * c;
        v3[j] = sigma * d;
    }
}

static void normals4(const crpfb__normals_args *a, crpfb_real *const v[4])
{
    normals_lanes(a->k0, a->k1, a->i0, a->di, a->m0, a->dm, a->g, a->c3, a->count, a->sigma, v[0],
                  v[1], v[2], v[3]);
}
#endif

#endif /* CRPFB_NORMALS_BODY_H */
