/*
 * crpfb_rng.h - counter-based random numbers.
 *
 * Every random number the bank uses is a pure function of
 * (seed, block, filter, particle, step, stream): one call of a counter-based
 * generator with
 *
 *     key  = { seed & 0xffffffff, seed >> 32 }
 *     ctr  = { i, m, k, (p << 2) | stream }
 *
 * i = particle index (0..N-1) or, for resampling, the draw index; m = filter
 * (0..M-1); k = subinterval within the block (0..K-1); p = block (0..P-1);
 * stream = CRPFB_STREAM_INIT, CRPFB_STREAM_PROPAGATE or CRPFB_STREAM_RESAMPLE.
 * The generator returns four 32-bit words w0..w3. The built-in one is
 * Philox4x32-10 (Salmon et al., SC'11); a user may plug in any other
 * counter-based function through crpfb_rng.
 *
 * Mapping of words to numbers (exact in float and in double):
 *
 *     uniform(w)      = ((w >> 9) + 0.5) * 2^-23            in (0, 1)
 *     normal(w0, w1)  = sqrt(-2 ln uniform(w0)) * cos(2 pi uniform(w1))
 *     (and its sine branch, sqrt(-2 ln uniform(w0)) * sin(2 pi uniform(w1)))
 *
 * How the bank uses them (docs/spec.md §3 and §4):
 *
 *   init (k = 0):  f0 = f_min + (f_max - f_min) * uniform(w0)
 *                  with ctr i = 0 for the prior conditions (one x_val per
 *                  filter) and ctr i = particle for CRPFB_PRIOR_FULL;
 *                  c0 = lo + (hi - lo) * uniform(w1) of ctr i = particle,
 *                  where [lo, hi] is the prior's chirp range.
 *   propagate (k >= 1): one block serves four steps. With g = (k-1) >> 2,
 *                  s = (k-1) & 3, the block of ctr (i, m, g, p, PROPAGATE)
 *                  gives the Box-Muller pairs (w0, w1) and (w2, w3):
 *                  v = sigma_v * { r01 cos t01, r01 sin t01, r23 cos t23,
 *                  r23 sin t23 }[s], r = sqrt(-2 ln uniform(wa)),
 *                  t = 2 pi uniform(wb);
 *                  f += dT * c + (dT / 2) * v;  c += v   (f updated first,
 *                  with the old c)
 *   resample (k >= 1, N > 1): draw j uses uniform(w0) of ctr i = j.
 */
#ifndef CRPFB_RNG_H
#define CRPFB_RNG_H

#include "crpfb_types.h"

#ifdef __cplusplus
extern "C" {
#endif

enum {
    CRPFB_STREAM_INIT = 0,
    CRPFB_STREAM_PROPAGATE = 1,
    CRPFB_STREAM_RESAMPLE = 2
};

/* A counter-based generator: out = F(key, ctr). Must be pure. */
typedef void (*crpfb_rng_fn)(void *ctx, const uint32_t key[2],
                                   const uint32_t ctr[4], uint32_t out[4]);

/* Pluggable generator. generate == NULL (or a NULL crpfb_rng pointer) selects
 * the built-in Philox4x32-10, which the bank also runs vectorised inline. */
typedef struct crpfb_rng {
    crpfb_rng_fn generate;
    void *ctx;
} crpfb_rng;

/* Philox4x32-10: out = philox(key, ctr). */
void crpfb_philox4x32_10(const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4]);

/* The word-to-number mappings above. */
crpfb_real crpfb_rng_uniform(uint32_t w);
crpfb_real crpfb_rng_normal(uint32_t w0, uint32_t w1);

/* Four words of the generator r (NULL or r->generate == NULL: Philox). */
void crpfb_rng_draw(const crpfb_rng *r, uint64_t seed, uint32_t i, uint32_t m,
                    uint32_t k, uint32_t p, uint32_t stream, uint32_t out[4]);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_RNG_H */
