/* noise.c - deterministic circular complex generalized Gaussian noise
 * (the mapping is documented in crpfb_noise.h). */
#include <float.h>
#include <math.h>

#include "crpfb/crpfb_noise.h"
#include "math/mathx.h"

#define NOISE_MT_ROUNDS 64u

/* (w + 0.5) * 2^-32: exact in double, in (0, 1) */
static double noise_u(uint32_t w)
{
    return ((double)w + 0.5) * 2.3283064365386962890625e-10;
}

static uint32_t noise_integer_order(double a)
{
    if (a == 1.0) return 1u;
    if (a == 2.0) return 2u;
    if (a == 3.0) return 3u;
    return 0u;
}

/* Gamma(a, 1) of sample n; w0 holds the words of round 0. */
static double noise_gamma(uint64_t seed, uint32_t n, uint32_t mlo, uint32_t khi,
                          double a, uint32_t order, const uint32_t w0[4])
{
    uint32_t w[4];
    uint32_t j;
    double b, d, c, g;

    if (order >= 1u) {
        double s = log(noise_u(w0[0]));
        if (order >= 2u) s += log(noise_u(w0[1]));
        if (order >= 3u) s += log(noise_u(w0[2]));
        return -s;
    }
    b = a >= 1.0 ? a : a + 1.0;
    d = b - 1.0 / 3.0;
    c = 1.0 / sqrt(9.0 * d);
    g = d;
    for (j = 1u; j <= NOISE_MT_ROUNDS; j++) {
        double x, v, lu;
        crpfb_rng_draw(NULL, seed, n, mlo, khi, j, CRPFB_NOISE_STREAM, w);
        x = sqrt(-2.0 * log(noise_u(w[0]))) * cos(CRPFB__TWO_PI * noise_u(w[1]));
        v = 1.0 + c * x;
        if (v <= 0.0) continue;
        v = v * v * v;
        lu = log(noise_u(w[2]));
        if (lu < 0.5 * x * x + d - d * v + d * log(v)) {
            g = d * v;
            break;
        }
    }
    if (a < 1.0) g *= pow(noise_u(w0[0]), 1.0 / a);
    return g;
}

crpfb_status crpfb_noise_cgg(uint64_t seed, uint64_t window, double shape,
                             crpfb_real *z, size_t n)
{
    double a, inv_sqrt_alpha, half_inv_s;
    uint32_t order, mlo, khi;
    size_t i;

    if (!(shape >= CRPFB_NOISE_SHAPE_MIN && shape <= CRPFB_NOISE_SHAPE_MAX))
        return CRPFB_E_ARGUMENT;
    {
        const uint64_t n64 = n; /* (a 32-bit size_t can never exceed the counter range) */
        if (n64 > (uint64_t)0xffffffffu + 1u) return CRPFB_E_ARGUMENT;
    }
    if (n == 0) return CRPFB_OK;
    if (z == NULL) return CRPFB_E_NULL;

    a = 1.0 / shape;
    order = noise_integer_order(a);
    inv_sqrt_alpha = sqrt(tgamma(a) / tgamma(2.0 * a)); /* sqrt(1/alpha) */
    half_inv_s = 0.5 / shape;
    mlo = (uint32_t)window;
    khi = (uint32_t)(window >> 32);

    for (i = 0; i < n; i++) {
        uint32_t w0[4];
        double g, r, phi;
        crpfb_rng_draw(NULL, seed, (uint32_t)i, mlo, khi, 0u, CRPFB_NOISE_STREAM, w0);
        g = noise_gamma(seed, (uint32_t)i, mlo, khi, a, order, w0);
        r = pow(g, half_inv_s) * inv_sqrt_alpha;
        phi = CRPFB__TWO_PI * noise_u(w0[3]);
        z[2 * i] = (crpfb_real)(r * cos(phi));
        z[2 * i + 1] = (crpfb_real)(r * sin(phi));
    }
    return CRPFB_OK;
}

double crpfb_noise_mix_shape(uint64_t window)
{
    static const double shapes[CRPFB_NOISE_MIX_SHAPES] = {1.0, 0.85, 0.6, 0.45, 0.35};
    return shapes[window % CRPFB_NOISE_MIX_SHAPES];
}

crpfb_status crpfb_noise_cgg_mix(uint64_t seed, uint64_t window, crpfb_real *z, size_t n)
{
    return crpfb_noise_cgg(seed, window, crpfb_noise_mix_shape(window), z, n);
}

crpfb_status crpfb_noise_gaussian(uint64_t seed, uint64_t window, crpfb_real *z, size_t n)
{
    return crpfb_noise_cgg(seed, window, 1.0, z, n);
}

/* Largest |z + a s| bound that rounds to a finite crpfb_real: the sum and the
 * product each round once, by at most a relative 2^-24 (float). */
#ifdef CRPFB_DOUBLE
#define NOISE_REAL_LIMIT (DBL_MAX * (1.0 - 0x1p-40))
#else
#define NOISE_REAL_LIMIT ((double)FLT_MAX * (1.0 - 0x1p-20))
#endif

crpfb_status crpfb_noise_add_signal(crpfb_real *z, const crpfb_real *s, double amplitude,
                                    size_t n)
{
    size_t i;
    crpfb_real a;
    double abs_a;
    if (n == 0) return CRPFB_OK;
    if (z == NULL || s == NULL) return CRPFB_E_NULL;
    a = (crpfb_real)amplitude;
    if (!crpfb__finite((double)a)) return CRPFB_E_ARGUMENT; /* (NaN, Inf, or beyond the real type) */
    /* every sum finite before anything is written (false for NaN too) */
    abs_a = fabs((double)a);
    for (i = 0; i < 2 * n; i++)
        if (!(fabs((double)z[i]) + abs_a * fabs((double)s[i]) <= NOISE_REAL_LIMIT))
            return CRPFB_E_ARGUMENT;
    for (i = 0; i < 2 * n; i++) z[i] += a * s[i];
    return CRPFB_OK;
}
