/*
 * crpfb_noise.h - deterministic noise for tests, calibration and examples.
 *
 * Circular complex generalized Gaussian (CGG) noise of unit variance,
 * E|w|^2 = 1, of shape s (s = 1: complex Gaussian; s = 0.5: the paper's
 * heavy-tailed noise), docs/spec.md §7:
 *
 *     g ~ Gamma(1/s, 1),   |w|^2 = g^(1/s) / alpha,   alpha = G(2/s) / G(1/s),
 *     arg w ~ U[0, 2 pi)
 *
 * (G = the gamma function). Moments: E|w|^4 = G(1/s) G(3/s) / G(2/s)^2
 * (2 for the complex Gaussian, 10/3 for s = 0.5).
 *
 * Every sample is a pure function of (seed, window, n): no state, any
 * sample can be drawn alone, and threads need no coordination.
 *
 * Exact mapping (so that a numpy model can reproduce it):
 *
 *   Words come from crpfb_rng_draw(NULL, seed, i, m, k, block, stream) with
 *       i = n (complex sample index in the window), m = window & 0xffffffff,
 *       k = window >> 32, block = j (draw round, 0, 1, 2, ...),
 *       stream = CRPFB_NOISE_STREAM (3),
 *   that is Philox4x32-10 with key = {seed lo, seed hi} and
 *   ctr = {n, window lo, window hi, (j << 2) | 3}; words w0..w3.
 *   Uniforms are taken in double, u(w) = (w + 0.5) * 2^-32 in (0, 1) (not
 *   crpfb_rng_uniform: this keeps 32 bits for the tails of heavy noise and
 *   makes the noise independent of the real type).
 *
 *   Let a = 1/s (double division).
 *   Round j = 0:  phase phi = 2 pi u(w3).
 *     a == 1, 2 or 3 (exactly): g = -(ln u(w0) [+ ln u(w1) [+ ln u(w2)]]),
 *                   a terms summed in that order (a sum of exponentials).
 *     otherwise Marsaglia-Tsang (ACM TOMS 26(3), 2000) with b = a (a >= 1)
 *     or b = a + 1 (a < 1): d = b - 1/3, c = 1/sqrt(9 d); for rounds
 *     j = 1, 2, ..., 64:
 *         x = sqrt(-2 ln u(w0)) cos(2 pi u(w1)),  v = (1 + c x)^3,
 *         accept when v > 0 and ln u(w2) < x^2/2 + d - d v + d ln v;
 *         g = d v.  (If no round accepts -- probability below 1e-80 --
 *         g = d.)  For a < 1: g = g * u(w0 of round 0)^(1/a).
 *   |w| = sqrt(g^(1/s) / alpha), computed as pow(g, 0.5/s) * sqrt(1/alpha)
 *   with alpha = tgamma(2/s) / tgamma(1/s);
 *   z[2n] = |w| cos(phi), z[2n+1] = |w| sin(phi), evaluated in double with
 *   libm and rounded once to crpfb_real.
 *
 * The detector draws only streams 0..2, so noise and bank never share a
 * counter, even with the same seed.
 */
#ifndef CRPFB_NOISE_H
#define CRPFB_NOISE_H

#include "crpfb_types.h"
#include "crpfb_rng.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Stream field of the counter used by the noise generator. */
#define CRPFB_NOISE_STREAM ((uint32_t)CRPFB_STREAM_NOISE) /* (crpfb_rng.h) */

/* Accepted range of the shape s. */
#define CRPFB_NOISE_SHAPE_MIN 0.1
#define CRPFB_NOISE_SHAPE_MAX 10.0

/*
 * Fill z with n interleaved complex samples {re, im} of unit-variance CGG
 * noise of the given shape, samples 0..n-1 of window `window` of `seed`.
 * Errors: CRPFB_E_NULL (z NULL with n > 0), CRPFB_E_ARGUMENT (shape not
 * finite or outside [CRPFB_NOISE_SHAPE_MIN, CRPFB_NOISE_SHAPE_MAX], or
 * n > 2^32).
 */
crpfb_status crpfb_noise_cgg(uint64_t seed, uint64_t window, double shape,
                             crpfb_real *z, size_t n);

/*
 * The shape family the adaptive front end's table entries are made on
 * (crpfb_threshold.h: an entry of noise_shape CRPFB_NOISE_MIX): window w is
 * crpfb_noise_cgg(seed, w, crpfb_noise_mix_shape(w)), the
 * CRPFB_NOISE_MIX_SHAPES shapes 1, 0.85, 0.6, 0.45 and 0.35 in turn (from the
 * Gaussian to tails heavier than the front end's 0.5). Errors as
 * crpfb_noise_cgg's.
 */
#define CRPFB_NOISE_MIX 0.0
#define CRPFB_NOISE_MIX_SHAPES 5u
double crpfb_noise_mix_shape(uint64_t window);
crpfb_status crpfb_noise_cgg_mix(uint64_t seed, uint64_t window, crpfb_real *z, size_t n);

/* Complex Gaussian noise, E|w|^2 = 1: crpfb_noise_cgg with shape 1. */
crpfb_status crpfb_noise_gaussian(uint64_t seed, uint64_t window,
                                  crpfb_real *z, size_t n);

/*
 * z[j] += amplitude * s[j] for the 2n reals of n complex samples (adds a
 * scaled signal to noise), with amplitude rounded to crpfb_real first. z and
 * s may be the same array. Errors: CRPFB_E_NULL, CRPFB_E_ARGUMENT (amplitude
 * not finite in crpfb_real -- 1e39 in the float build --, or a z[j] or s[j]
 * not finite, or a sum that could round beyond the real type's range); z is
 * unchanged after an error.
 */
crpfb_status crpfb_noise_add_signal(crpfb_real *z, const crpfb_real *s,
                                    double amplitude, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_NOISE_H */
