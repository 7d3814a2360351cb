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
#include <string.h>

#include "core/descriptor.h"
#include "model/model.h"
#include "math/mathx.h"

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
/* The same of a real variate of density ~ exp(-(alpha x^2)^s) (real_input:
 * x^2 = (g / alpha)^(1/s), g ~ Gamma(1/(2s))): psi'(1/(2s)) / s^2. */
static const double var_log_of_shape_real[11] = {
    6.5797362673929065, 6.260594994370648, 5.999734755577151, 5.783295363457451,
    5.601413956209848, 5.446889616637717, 5.314348707875638, 5.199704886599082,
    5.099799266781238, 5.012154393303804, 4.934802200544679,
};

double crpfb__front_end_shape_estimate(const crpfb_real *z, size_t n, int real_input,
                                       double *key)
{
    const double *tab = real_input ? var_log_of_shape_real : var_log_of_shape;
    double x0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0, m, var, m4, v;
    size_t i, used = 0;
    int k;
    for (i = 0; i < n; i++) { /* log |z|^2 as 2 log m + log(u^2 + v^2): no under/overflow */
        const double re = (double)z[2 * i], im = (double)z[2 * i + 1];
        const double a = fabs(re) > fabs(im) ? fabs(re) : fabs(im);
        double u, w, d;
        key[i] = -HUGE_VAL;
        if (!(a > 0.0))
            continue; /* a zero has no logarithm; it is left out */
        u = re / a;
        w = im / a;
        d = 2.0 * log(a) + log(u * u + w * w);
        key[i] = d;
        if (used == 0)
            x0 = d; /* moments about the first value: no cancellation at any scale */
        d -= x0;
        s1 += d;
        s2 += d * d;
        s3 += d * d * d;
        s4 += d * d * d * d;
        used++;
    }
    if (used < 8)
        return 1.0; /* too few samples to tell: linear */
    m = s1 / (double)used;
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
    if (!(v < tab[0]))
        return 0.5; /* tails as heavy as CGG(0.5) or heavier: the phase */
    if (!(v > tab[10]))
        return 1.0; /* as light as the Gaussian's or lighter: linear */
    for (k = 1; v < tab[k]; k++)
        ;
    /* v between the values at s = 0.45 + 0.05 k and 0.5 + 0.05 k: linear in s */
    return 0.45 + 0.05 * (double)k + 0.05 * (tab[k - 1] - v) / (tab[k - 1] - tab[k]);
}

/* Phi^-1(t), t in (0, 0.5]: the half-normal amplitude a real Gaussian's
 * |x| exceeds with probability 2t is -Phi^-1(t). Acklam's rational
 * approximation, 1.2e-9 relative: far below what a rank's quantile needs
 * (and no erfc refinement, which would bring 5 KB of libm to an image). */
static double normal_lower_quantile(double t)
{
    static const double a[6] = {-3.969683028665376e+01, 2.209460984245205e+02,
                                -2.759285104469687e+02, 1.383577518672690e+02,
                                -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[5] = {-5.447609879822406e+01, 1.615858368580409e+02,
                                -1.556989798598866e+02, 6.680131188771972e+01,
                                -1.328068155288572e+01};
    static const double c[6] = {-7.784894002430293e-03, -3.223964580411365e-01,
                                -2.400758277161838e+00, -2.549732539343734e+00,
                                4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[4] = {7.784695709041462e-03, 3.224671290700398e-01,
                                2.445134137142996e+00, 3.754408661907416e+00};
    if (t < 0.02425) {
        const double q = sqrt(-2.0 * log(t));
        return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
               ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    } else {
        const double q = t - 0.5, r = q * q;
        return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
               (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
    }
}

/* order: by key, then by index (so equal keys keep the window's order) */
static int before(const double *key, uint32_t a, uint32_t b)
{
    const double ka = key[a], kb = key[b];
    if (ka != kb)
        return ka < kb;
    return a < b; /* (indices of the window, not bounds) */
}

/* After passes that swap src and dst: the sorted indices back in order. */
static void settle(uint32_t *order, const uint32_t *src, size_t used)
{
    size_t i;
    if (src != order)
        for (i = 0; i < used; i++)
            order[i] = src[i];
}

/* order[0 .. used) ascending by before(): a bottom-up merge sort through tmp
 * (used entries); merging costs ~n log2 n sequential compares. */
static void rank_merge(uint32_t *order, uint32_t *tmp, const double *key, size_t used)
{
    uint32_t *src = order, *dst = tmp, *t;
    size_t w, i;
    for (w = 1; w < used; w *= 2) {
        for (i = 0; i < used; i += 2 * w) {
            const size_t am = i + w < used ? i + w : used, bm = i + 2 * w < used ? i + 2 * w : used;
            size_t a = i, b = am, o = i;
            while (a < am && b < bm)
                dst[o++] = before(key, src[b], src[a]) ? src[b++] : src[a++];
            while (a < am)
                dst[o++] = src[a++];
            while (b < bm)
                dst[o++] = src[b++];
        }
        t = src;
        src = dst;
        dst = t;
    }
    settle(order, src, used);
}

/* the key's 24 highest bits as an unsigned integer in the same order (sign,
 * exponent and 12 bits of the mantissa: the cut is monotone; + 0 makes -0
 * the same as +0, as the comparison has it) */
static uint32_t radix_key(double key)
{
    const double k = key + 0.0;
    uint64_t u;
    memcpy(&u, &k, sizeof u);
    u = u >> 63 ? ~u : u | (uint64_t)1 << 63;
    return (uint32_t)(u >> 40);
}

#define RANK_BINS 256u

/* order[0 .. used) ascending by before(): ties go by index and the order is
 * total, so any correct sort gives the same permutation. From 256 entries
 * (tmp holds 2 used uint32: the second half has room for the counts) an LSD
 * radix sort on radix_key, three stable passes of 8 bits without a compare,
 * then runs of one radix key (keys within 2^-12 relative: a few dozen
 * pairs a window) in insertion order by the double keys; below, the merge
 * sort. */
static void rank_sort(uint32_t *order, uint32_t *tmp, const double *key, size_t used)
{
    uint32_t *src = order, *dst = tmp, *const count = tmp + used, *t;
    size_t i, j, run;
    unsigned shift;
    if (used < RANK_BINS) {
        rank_merge(order, tmp, key, used);
        return;
    }
    for (shift = 0; shift < 24; shift += 8) {
        uint32_t sum = 0, c;
        for (i = 0; i < RANK_BINS; i++)
            count[i] = 0;
        for (i = 0; i < used; i++)
            count[radix_key(key[src[i]]) >> shift & 0xffu]++;
        if (count[radix_key(key[src[0]]) >> shift & 0xffu] == used)
            continue; /* one bin: the pass would keep the order */
        for (i = 0; i < RANK_BINS; i++) {
            c = count[i];
            count[i] = sum;
            sum += c;
        }
        for (i = 0; i < used; i++)
            dst[count[radix_key(key[src[i]]) >> shift & 0xffu]++] = src[i];
        t = src;
        src = dst;
        dst = t;
    }
    settle(order, src, used);
    for (i = 0; i < used; i = run) { /* each run of one float key: by the doubles */
        const uint32_t k = radix_key(key[order[i]]);
        for (run = i + 1; run < used && radix_key(key[order[run]]) == k; run++)
            ;
        for (j = i + 1; j < run; j++) {
            const uint32_t x = order[j];
            size_t m = j;
            for (; m > i && before(key, x, order[m - 1]); m--)
                order[m] = order[m - 1];
            order[m] = x;
        }
    }
}

void crpfb__front_end_ranked(double shape, const crpfb_real *z, size_t n, int real_input,
                             const double *key, uint32_t *order, crpfb_real *out)
{
    const double e = 2.0 * shape - 1.0;
    double power = 0.0, scale;
    size_t i, k, used = 0;
    for (i = 0; i < n; i++)
        if (key[i] > -HUGE_VAL)
            order[used++] = (uint32_t)i;
    /* the output's 2n reals (at least n uint32) hold the sort's other half */
    rank_sort(order, (uint32_t *)(void *)out, key, used);
    for (i = 0; i < 2 * n; i++)
        out[i] = 0; /* zeros stay zero */
    if (used == 0)
        return;
    for (k = 0; k < used; k++) {
        const uint32_t j = order[k];
        const double re = (double)z[2 * j], im = (double)z[2 * j + 1];
        const double m = fabs(re) > fabs(im) ? fabs(re) : fabs(im);
        const double u = re / m, v = im / m, a = sqrt(u * u + v * v);
        /* the Rayleigh amplitude of the same rank (|g|^2 ~ Exp(1) quantiles),
         * or of real input the half-normal's */
        const double p = ((double)k + 0.5) / (double)used;
        const double q = real_input ? -normal_lower_quantile(0.5 - 0.5 * p) : sqrt(-log1p(-p));
        /* (s = 1, most Gaussian windows: q^1 is q, exactly, without pow) */
        const double r = e == 0.0 ? 1.0 : e == 1.0 ? q : pow(q, e);
        out[2 * j] = (crpfb_real)(r * u / a);
        out[2 * j + 1] = (crpfb_real)(r * v / a);
        power += r * r;
    }
    scale = sqrt((double)n / power);
    for (i = 0; i < 2 * n; i++)
        out[i] = (crpfb_real)((double)out[i] * scale);
}
#endif

void crpfb__front_end(double shape, const crpfb_real *z, size_t n, crpfb_real *out)
{
    const double e = 2.0 * shape - 1.0; /* |g(z)| = |z|^e, e in [0, 1) */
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

/* shape 0 or 1: none (the paper's detector); [0.5, 1): the front end;
 * adaptive 1 with shape 0: the estimated shape. Without
 * CRPFB_FRONT_END_ANY_SHAPE only 0.5, the phase. */
static crpfb_status front_end_check(const crpfb_config *cfg, const crpfb__algo *algo)
{
    const double s = cfg->front_end.shape;
    (void)algo;
    if (!(s == 0.0 || (s >= 0.5 && s <= 1.0))) /* (NaN fails) */
        return CRPFB_E_FRONT_END;
    if ((cfg->front_end.adaptive | cfg->front_end.real_input | cfg->front_end.known_power) > 1u ||
        (cfg->front_end.adaptive && s != 0.0) ||
        (cfg->front_end.known_power && !cfg->front_end.adaptive))
        return CRPFB_E_FRONT_END; /* flags 0 or 1; one shape or the estimate, not both */
#if CRPFB_FRONT_END_ANY_SHAPE
    { /* the map of a linear window's metric: both set, or neither (NaN fails) */
        const double m = cfg->front_end.h0_mean, d = cfg->front_end.h0_sd;
        if (!(crpfb__finite(m) && crpfb__finite(d) && m >= 0.0 && d >= 0.0) ||
            ((m > 0.0) != (d > 0.0)))
            return CRPFB_E_FRONT_END;
    }
#endif
    if (!CRPFB_FRONT_END_ANY_SHAPE && cfg->front_end.adaptive)
        return CRPFB_E_NOT_BUILT;
    if (!CRPFB_FRONT_END_ANY_SHAPE && crpfb__front_end_active(cfg) && s != 0.5)
        return CRPFB_E_NOT_BUILT;
    return CRPFB_OK;
}

/* CRPFB_FRONT_END_BYTES: the window after the front end; adaptive, also
 * each sample's log |z|^2 and the rank order: CRPFB_FRONT_END_ADAPTIVE_BYTES */
static void front_end_segments(const crpfb_config *cfg, uint64_t bytes[CRPFB_SEG_COUNT])
{
    const uint64_t n = (uint64_t)cfg->blocks * cfg->subs_per_block * cfg->samples_per_sub;
    bytes[CRPFB_SEG_FRONT_END] = 2u * n * sizeof(crpfb_real);
    if (cfg->front_end.adaptive)
        bytes[CRPFB_SEG_FRONT_END] += n * (sizeof(double) + sizeof(uint32_t));
}

#if CRPFB_FRONT_END_ANY_SHAPE
int crpfb__front_end_gaussian_peak(const double *key, size_t n, int real_input, double power)
{
    /* |z|^2 / power beyond t: e^-t per sample of circular Gaussian noise
     * (real input, a chi-square of one degree: below e^-(t/2)), so about
     * 1e-4 per window for t = ln n + 9 */
    const double t = (real_input ? 2.0 : 1.0) * (log((double)n) + 9.0);
    const double limit = log(power) + log(t);
    size_t i;
    for (i = 0; i < n; i++)
        if (key[i] >= limit)
            return 0;
    return 1;
}

int crpfb__front_end_power_agrees(double window_power, size_t n, int real_input, double power)
{
    /* the window's power per sample within 4 standard deviations of the
     * told one's (|z|^2 of Gaussian noise: sd 1 x the power, real input
     * sqrt 2 x), about 6e-5 of Gaussian windows outside: a step in the
     * noise's level, a wrong power, or a signal above about -7.5 dB, which
     * goes by rank instead */
    const double limit = 4.0 * sqrt((real_input ? 2.0 : 1.0) / (double)n);
    return fabs(window_power / power - 1.0) < limit;
}

static void linear_at_power(const crpfb_real *z, size_t n, double power, crpfb_real *out)
{
    const double scale = 1.0 / sqrt(power);
    size_t i;
    for (i = 0; i < 2 * n; i++)
        out[i] = (crpfb_real)((double)z[i] * scale);
}
#endif

static const crpfb_real *front_end_before(crpfb_detector *det, const crpfb_real *z, size_t n)
{
    crpfb_real *out = (crpfb_real *)det->seg[CRPFB_SEG_FRONT_END];
    double shape = det->cfg.front_end.shape;
#if CRPFB_FRONT_END_ANY_SHAPE
    if (det->cfg.front_end.adaptive) {
        /* the window's shape, then its amplitudes by rank (after the output) */
        double *key = (double *)(void *)(out + 2 * n);
        uint32_t *order = (uint32_t *)(void *)(key + n);
        const int real_input = det->cfg.front_end.real_input != 0;
        const double power = det->noise_power;
        shape = crpfb__front_end_shape_estimate(z, n, real_input, key);
        det->front_end_shape = shape;
        det->front_end_linear = 0;
        if (det->cfg.front_end.known_power) /* what a stream's floor learns */
            det->front_end_power = crpfb__energy_per_sample(z, n);
        /* read as Gaussian at a known power: the linear front end at that
         * power, which the window's own signal does not move */
        if (det->cfg.front_end.known_power && shape == 1.0 && power > 0.0 &&
            crpfb__front_end_power_agrees(det->front_end_power, n, real_input, power) &&
            crpfb__front_end_gaussian_peak(key, n, real_input, power)) {
            linear_at_power(z, n, power, out);
            det->front_end_linear = 1;
            return out;
        }
        crpfb__front_end_ranked(shape, z, n, real_input, key, order, out);
        return out;
    }
#endif
    det->front_end_shape = shape;
    crpfb__front_end(shape, z, n, out);
    return out;
}

const crpfb__stage crpfb__stage_front_end = {
    "front_end", crpfb__front_end_active, front_end_check, front_end_segments,
    front_end_before, NULL, NULL, NULL, NULL,
};
