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
    return cfg->front_end.shape > 0.0 && cfg->front_end.shape < 1.0;
}

void crpfb__front_end(const crpfb_config *cfg, const crpfb_real *z, size_t n, crpfb_real *out)
{
    const double e = 2.0 * cfg->front_end.shape - 1.0; /* |g(z)| = |z|^e, e in [0, 1) */
    double power = 0.0, peak = 0.0, scale;
    size_t i;
    /* |z| relative to the window's largest component, so that |g| stays near
     * 1 before the final scaling: a tiny |z|^e would lose its digits as a
     * subnormal real (the result is scale-free anyway) */
    if (CRPFB_FRONT_END_ANY_SHAPE) /* (the phase alone, s = 0.5, needs no peak) */
        for (i = 0; i < 2 * n; i++)
            peak = fabs((double)z[i]) > peak ? fabs((double)z[i]) : peak;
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
        r = e == 0.0 ? 1.0 : pow(m / peak * a, e);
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

/* shape 0 or 1: none (the paper's detector); [0.5, 1): the front end.
 * Without CRPFB_FRONT_END_ANY_SHAPE only 0.5, the phase. */
static crpfb_status front_end_check(const crpfb_config *cfg, const crpfb__algo *algo)
{
    const double s = cfg->front_end.shape;
    (void)algo;
    if (!(s == 0.0 || (s >= 0.5 && s <= 1.0))) /* (NaN fails) */
        return CRPFB_E_FRONT_END;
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
    crpfb__front_end(&det->cfg, z, n, out);
    return out;
}

const crpfb__stage crpfb__stage_front_end = {
    "front_end", crpfb__front_end_active, front_end_check, front_end_segments,
    front_end_before, NULL, NULL,
};
