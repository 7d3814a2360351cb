/*
 * mathx.h - private elementary functions in plain arithmetic.
 *
 * The bank evaluates ln, sin and cos for every filter at every step. libm
 * calls would stop the compiler from vectorising those loops across filters,
 * so these are branch-free polynomials the compiler can inline and vectorise.
 * Accuracy: a few ulp of crpfb_real over the stated domains.
 */
#ifndef CRPFB_MATHX_H
#define CRPFB_MATHX_H

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "crpfb/crpfb_types.h"

#define CRPFB__PI 3.14159265358979323846
#define CRPFB__TWO_PI 6.28318530717958647692

/* 1 when x is neither NaN nor infinite: one helper for the whole library. A
 * plain comparison (x - x is 0 only for finite x) inlines and vectorises
 * everywhere, where isfinite may not. */
static inline int crpfb__finite(double x)
{
    return x == x && x - x == 0.0;
}

/* Round to nearest integer (ties to even) with the add-and-subtract trick:
 * exact for |x| < 2^22 (float) or 2^51 (double). Vectorises everywhere. */
static inline crpfb_real crpfb__round(crpfb_real x)
{
#ifdef CRPFB_DOUBLE
    const crpfb_real magic = 6755399441055744.0;  /* 1.5 * 2^52 */
#else
    const crpfb_real magic = 12582912.0f;         /* 1.5 * 2^23 */
#endif
    /* IEEE arithmetic forbids folding (x + m) - m to x (no -ffast-math) */
    return (x + magic) - magic;
}

/* x - nearest integer: a phase in turns reduced to [-0.5, 0.5]. */
static inline crpfb_real crpfb__wrap_turns(crpfb_real x)
{
    return x - crpfb__round(x);
}

/*
 * sin and cos of 2*pi*x for x in [-0.5, 0.5] (turns). The quadrant
 * q = round(4x) is split off, the rest t = 2*pi*(x - q/4) lies in
 * [-pi/4, pi/4] where short Taylor polynomials are exact to the real type.
 */
static inline void crpfb__sincos_turns(crpfb_real x, crpfb_real *s, crpfb_real *c)
{
    /* 4x + 2.5 lies in [0.5, 4.5]: truncation is floor, q in -2..2. Callers
     * keep x in the domain: the generator's arguments are in it by
     * construction, and crpfb_config_check bounds the bank's phases so that
     * every wrapped phase is (CRPFB_E_PHASE_RANGE). */
    int q = (int)(x * (crpfb_real)4 + (crpfb_real)2.5) - 2;
    crpfb_real t = (x - (crpfb_real)q * (crpfb_real)0.25) * (crpfb_real)CRPFB__TWO_PI;
    crpfb_real t2 = t * t;
    crpfb_real sp, cp;
#ifdef CRPFB_DOUBLE
    sp = t * (1.0 + t2 * (-1.0 / 6 + t2 * (1.0 / 120 + t2 * (-1.0 / 5040 + t2 * (1.0 / 362880
         + t2 * (-1.0 / 39916800 + t2 * (1.0 / 6227020800.0 + t2 * (-1.0 / 1307674368000.0))))))));
    cp = 1.0 + t2 * (-0.5 + t2 * (1.0 / 24 + t2 * (-1.0 / 720 + t2 * (1.0 / 40320
         + t2 * (-1.0 / 3628800 + t2 * (1.0 / 479001600.0 + t2 * (-1.0 / 87178291200.0
         + t2 * (1.0 / 20922789888000.0))))))));
#else
    sp = t * (1.0f + t2 * (-1.0f / 6 + t2 * (1.0f / 120 + t2 * (-1.0f / 5040 + t2 * (1.0f / 362880)))));
    cp = 1.0f + t2 * (-0.5f + t2 * (1.0f / 24 + t2 * (-1.0f / 720 + t2 * (1.0f / 40320
         + t2 * (-1.0f / 3628800)))));
#endif
    {
        int r = q & 3;          /* quarter turns to add: 0, 1, 2, 3 */
        int swap = r & 1;       /* odd quarter: sin <-> cos */
        crpfb_real ss = swap ? cp : sp;
        crpfb_real cc = swap ? sp : cp;
        *s = (r == 2 || r == 3) ? -ss : ss;
        *c = (r == 1 || r == 2) ? -cc : cc;
    }
}

/*
 * crpfb__sincos_turns in double whatever the real type: the follow-up's
 * phasor chains grow a seed's error as i^4, so their seeds need double, and
 * libm's sin/cos would bring 5 KB of argument reduction into a firmware
 * image. Same domain, |x| <= 0.5; error below 1e-16.
 */
static inline void crpfb__sincos_turns_d(double x, double *s, double *c)
{
    int q = (int)(x * 4.0 + 2.5) - 2;
    double t = (x - (double)q * 0.25) * CRPFB__TWO_PI;
    double t2 = t * t;
    double sp = t * (1.0 + t2 * (-1.0 / 6 + t2 * (1.0 / 120 + t2 * (-1.0 / 5040 + t2 * (1.0 / 362880
                + t2 * (-1.0 / 39916800 + t2 * (1.0 / 6227020800.0 + t2 * (-1.0 / 1307674368000.0))))))));
    double cp = 1.0 + t2 * (-0.5 + t2 * (1.0 / 24 + t2 * (-1.0 / 720 + t2 * (1.0 / 40320
                + t2 * (-1.0 / 3628800 + t2 * (1.0 / 479001600.0 + t2 * (-1.0 / 87178291200.0
                + t2 * (1.0 / 20922789888000.0))))))));
    int r = q & 3;
    double ss = (r & 1) ? cp : sp, cc = (r & 1) ? sp : cp;
    *s = (r == 2 || r == 3) ? -ss : ss;
    *c = (r == 1 || r == 2) ? -cc : cc;
}

/*
 * Natural log for x in (0, 1] (the uniforms of the generator). x = 2^e * m
 * with m in [sqrt(1/2), sqrt(2)); ln m = 2 atanh(s), s = (m - 1)/(m + 1).
 */
static inline crpfb_real crpfb__log_unit(crpfb_real x)
{
    const crpfb_real ln2 = (crpfb_real)0.69314718055994530942;
    crpfb_real m, s, s2, p;
    int e;
#ifdef CRPFB_DOUBLE
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    e = (int)((bits >> 52) & 0x7ff) - 1023;
    bits = (bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull; /* m in [1, 2) */
    memcpy(&m, &bits, sizeof m);
#else
    uint32_t bits;
    memcpy(&bits, &x, sizeof bits);
    e = (int)((bits >> 23) & 0xff) - 127;
    bits = (bits & 0x007fffffu) | 0x3f800000u; /* m in [1, 2) */
    memcpy(&m, &bits, sizeof m);
#endif
    {
        int big = m > (crpfb_real)1.41421356237309504880;
        m = big ? m * (crpfb_real)0.5 : m;
        e += big;
    }
    s = (m - 1) / (m + 1);
    s2 = s * s;
#ifdef CRPFB_DOUBLE
    p = 2.0 * s * (1.0 + s2 * (1.0 / 3 + s2 * (1.0 / 5 + s2 * (1.0 / 7 + s2 * (1.0 / 9 + s2 * (1.0 / 11
        + s2 * (1.0 / 13 + s2 * (1.0 / 15 + s2 * (1.0 / 17 + s2 * (1.0 / 19 + s2 * (1.0 / 21)))))))))));
#else
    p = 2.0f * s * (1.0f + s2 * (1.0f / 3 + s2 * (1.0f / 5 + s2 * (1.0f / 7 + s2 * (1.0f / 9)))));
#endif
    return p + (crpfb_real)e * ln2;
}

/* sqrt through the compiler builtin: one instruction with -fno-math-errno */
#ifdef CRPFB_DOUBLE
#define crpfb__sqrt(x) sqrt(x)
#else
#define crpfb__sqrt(x) sqrtf(x)
#endif

/* Energy per complex sample of n samples (2n reals), in double; not finite
 * when a sample is not (the stream's normaliser, the front end told the
 * noise power). */
static inline double crpfb__energy_per_sample(const crpfb_real *z, size_t n)
{
    double e = 0;
    size_t i;
    for (i = 0; i < 2 * n; i++)
        e += (double)z[i] * (double)z[i];
    return e / (double)n;
}

#endif /* CRPFB_MATHX_H */
