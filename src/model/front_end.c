/*
 * front_end.c - the front end matched to the noise (crpfb_config.front_end.shape).
 *
 * For weak signals the locally optimal detector in i.i.d. noise of density
 * p(z) correlates the atoms with g(z) = -grad log p(z) instead of z. Circular
 * CGG noise of shape s has p(z) ~ exp(-(alpha |z|^2)^s), so g(z) is
 * proportional to z |z|^(2s-2): linear for the Gaussian (s = 1), the phase
 * alone for s = 0.5. Its efficacy over the linear detector is the ratio of
 * the noises' Fisher informations (6/4, +1.8 dB, for CGG(0.5);
 * docs/algorithm.md). The output is scaled to unit mean power over the
 * window, so the metric does not depend on the noise power.
 */
#include <math.h>

#include "core/descriptor.h"
#include "model/model.h"

int crpfb__front_end_active(const crpfb_config *cfg)
{
    return cfg->front_end.adaptive != 0 ||
           (cfg->front_end.shape > 0.0 && cfg->front_end.shape < 1.0);
}

#if CRPFB_FRONT_END_ANY_SHAPE
/* Var(log |w|^2) of circular CGG(s) noise, psi'(1/s) / s^2 (trigamma), at
 * s = 0.50, 0.55, ..., 1.00: it falls as s grows (log |w|^2 = log(g) / s +
 * const, g ~ Gamma(1/s)), and it does not depend on the noise's power. */
static const double var_log_of_shape[11] = {
    2.5797362673929065, 2.4051810857300322, 2.2607650259964367, 2.1394927155776595,
    2.0363680983391528, 1.9477282229814996, 1.8708268039173603, 1.8035647167455799,
    1.7443102950517029, 1.6917763502941752, 1.644934066848226,
};

double crpfb__front_end_shape_estimate(const crpfb_real *z, size_t n, double *log_power)
{
    double x0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0, m, var, m4, v;
    size_t i, used = 0;
    int k;
    for (i = 0; i < n; i++) { /* log |z|^2 as 2 log m + log(u^2 + v^2): no under/overflow */
        const double re = (double)z[2 * i], im = (double)z[2 * i + 1];
        const double a = fabs(re) > fabs(im) ? fabs(re) : fabs(im);
        double u, w, d;
        if (!(a > 0.0))
            continue; /* a zero has no logarithm; it is left out */
        u = re / a;
        w = im / a;
        d = 2.0 * log(a) + log(u * u + w * w);
        if (used == 0)
            x0 = d; /* moments about the first value: no cancellation at any scale */
        d -= x0;
        s1 += d;
        s2 += d * d;
        s3 += d * d * d;
        s4 += d * d * d * d;
        used++;
    }
    *log_power = HUGE_VAL; /* (no clipping) */
    if (used < 8)
        return 1.0; /* too few samples to tell: linear */
    m = s1 / (double)used;
    /* E log |w|^2 = log E|w|^2 - Euler's gamma for the Gaussian: a power that
     * impulses barely move (the clipping level's unit) */
    *log_power = x0 + m + 0.57721566490153286;
    var = s2 / (double)used - m * m;
    m4 = s4 / (double)used - 4.0 * m * s3 / (double)used + 6.0 * m * m * s2 / (double)used -
         3.0 * m * m * m * m;
    /* The sample variance less one standard error of it: heavier tails than
     * the Gaussian's are taken only when the window shows them, because a
     * front end below s = 1 costs more in Gaussian noise (0.13 dB at s = 0.8)
     * than one standard error (about 0.15 for 512 samples) costs in heavier
     * tails (0.05 dB in CGG(0.7), 0.01 dB in CGG(0.5)). */
    v = var * (double)used / (double)(used - 1) -
        sqrt((m4 > var * var ? m4 - var * var : 0.0) / (double)used);
    if (!(v < var_log_of_shape[0]))
        return 0.5; /* tails as heavy as CGG(0.5) or heavier: the phase */
    if (!(v > var_log_of_shape[10]))
        return 1.0; /* as light as the Gaussian's or lighter: linear */
    for (k = 1; v < var_log_of_shape[k]; k++)
        ;
    /* v between the values at s = 0.45 + 0.05 k and 0.5 + 0.05 k: linear in s */
    return 0.45 + 0.05 * (double)k +
           0.05 * (var_log_of_shape[k - 1] - v) / (var_log_of_shape[k - 1] - var_log_of_shape[k]);
}
#endif

void crpfb__front_end(double shape, double log_clip2, const crpfb_real *z, size_t n,
                      crpfb_real *out)
{
    const double e = 2.0 * shape - 1.0; /* |g(z)| = |z|^e, e in [0, 1] */
    double power = 0.0, peak = 0.0, scale, clip = HUGE_VAL;
    size_t i;
    /* |z| relative to the window's largest component, so that |g| stays near
     * 1 before the final scaling: a tiny |z|^e would lose its digits as a
     * subnormal real (the result is scale-free anyway) */
    if (CRPFB_FRONT_END_ANY_SHAPE) /* (the phase alone, s = 0.5, needs no peak) */
        for (i = 0; i < 2 * n; i++)
            peak = fabs((double)z[i]) > peak ? fabs((double)z[i]) : peak;
    if (CRPFB_FRONT_END_ANY_SHAPE && log_clip2 < HUGE_VAL && peak > 0.0)
        clip = exp(0.5 * log_clip2 - log(peak)); /* |z| / peak at the clipping level */
    for (i = 0; i < n; i++) {
        const double re = (double)z[2 * i], im = (double)z[2 * i + 1];
        const double m = fabs(re) > fabs(im) ? fabs(re) : fabs(im);
        double a, r, u, v;
        if (!(m > 0.0)) { /* z = 0 (or flushed to 0): no phase, no contribution */
            out[2 * i] = 0;
            out[2 * i + 1] = 0;
            continue;
        }
        u = re / m; /* scaled so that the square cannot under- or overflow */
        v = im / m;
        a = sqrt(u * u + v * v);
#if CRPFB_FRONT_END_ANY_SHAPE
        r = m / peak * a;
        r = e == 0.0 ? 1.0 : pow(r < clip ? r : clip, e);
#else
        r = 1.0; /* shape 0.5 only (the check refuses the others): no pow in the image */
        (void)e;
        (void)peak;
#endif
        out[2 * i] = (crpfb_real)(r * u / a);
        out[2 * i + 1] = (crpfb_real)(r * v / a);
        power += r * r;
    }
    if (!(power > 0.0))
        return; /* an all-zero window stays zero */
    scale = sqrt((double)n / power);
    if (scale == 1.0)
        return; /* unit mean power already (s = 0.5 without zeros) */
    for (i = 0; i < 2 * n; i++)
        out[i] = (crpfb_real)((double)out[i] * scale);
}

/* shape 0 or 1: none (the paper's detector); [0.5, 1): the front end;
 * adaptive 1 with shape 0: the estimated shape. Without
 * CRPFB_FRONT_END_ANY_SHAPE only 0.5, the phase. */
static crpfb_status front_end_check(const crpfb_config *cfg, const crpfb__algo *algo)
{
    const double s = cfg->front_end.shape;
    (void)algo;
    if (!(s == 0.0 || (s >= 0.5 && s <= 1.0))) /* (NaN fails) */
        return CRPFB_E_FRONT_END;
    if (cfg->front_end.adaptive > 1u || (cfg->front_end.adaptive && s != 0.0))
        return CRPFB_E_FRONT_END; /* one shape or the estimate, not both */
    if (!CRPFB_FRONT_END_ANY_SHAPE && cfg->front_end.adaptive)
        return CRPFB_E_NOT_BUILT;
    if (!CRPFB_FRONT_END_ANY_SHAPE && crpfb__front_end_active(cfg) && s != 0.5)
        return CRPFB_E_NOT_BUILT;
    return CRPFB_OK;
}

/* CRPFB_FRONT_END_BYTES: the window after the front end */
static void front_end_segments(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT])
{
    bytes[CRPFB_SEG_FRONT_END] = 2u * (uint64_t)cfg->blocks * cfg->subs_per_block *
                                 cfg->samples_per_sub * sizeof(crpfb_real);
}

static const crpfb_real *front_end_before(crpfb_detector *det, const crpfb_real *z, size_t n)
{
    crpfb_real *out = (crpfb_real *)det->seg[CRPFB_SEG_FRONT_END];
    double shape = det->cfg.front_end.shape, log_power = HUGE_VAL;
#if CRPFB_FRONT_END_ANY_SHAPE
    /* adaptive: the window's shape, and |z| clipped at 3 times the robust
     * rms (9 x the power; a Gaussian sample exceeds it with probability
     * e^-9): impulses beyond it count no more than a sample at the level */
    if (det->cfg.front_end.adaptive) {
        shape = crpfb__front_end_shape_estimate(z, n, &log_power);
        log_power += 2.1972245773362196; /* log 9 */
    }
#endif
    det->front_end_shape = shape;
    crpfb__front_end(shape, log_power, z, n, out);
    return out;
}

const crpfb__stage crpfb__stage_front_end = {
    "front_end", crpfb__front_end_active, front_end_check, front_end_segments,
    front_end_before, NULL, NULL,
};
