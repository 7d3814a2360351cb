/*
 * fuzz_common.h - helpers shared by the libFuzzer targets: a byte reader,
 * "interesting" values, status checks. A violated property aborts (libFuzzer
 * then saves the input as a crash).
 */
#ifndef CRPFB_FUZZ_COMMON_H
#define CRPFB_FUZZ_COMMON_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crpfb/crpfb.h"

typedef struct fz_reader {
    const uint8_t *p;
    size_t n;
} fz_reader;

static inline uint8_t fz_u8(fz_reader *r)
{
    uint8_t v = 0;
    if (r->n > 0) { v = r->p[0]; r->p++; r->n--; }
    return v;
}

static inline uint32_t fz_u32(fz_reader *r)
{
    uint32_t v = 0;
    size_t i;
    for (i = 0; i < 4; i++) v |= (uint32_t)fz_u8(r) << (8 * i);
    return v;
}

static inline uint64_t fz_u64(fz_reader *r)
{
    uint64_t lo = fz_u32(r);
    return lo | (uint64_t)fz_u32(r) << 32;
}

static inline double fz_f64_raw(fz_reader *r)
{
    uint64_t b = fz_u64(r);
    double d;
    memcpy(&d, &b, sizeof d);
    return d;
}

static inline float fz_f32_raw(fz_reader *r)
{
    uint32_t b = fz_u32(r);
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

/* Doubles at the edges of every check and of float conversion. */
static inline double fz_interesting_double(uint8_t k)
{
    static const double v[] = {
        0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 512.0, 80.0, -80.0, 120.0, -120.0, 40.0, -40.0, 260.0,
        -260.0, 5.0, 1e-3, 1e3, 1e6, 1e9, 1e-6, 1e-30, 1e-38, 1e-45, 4.9e-324, 2.2250738585072014e-308,
        3.4028234663852886e38, 3.5e38, 1e300, -1e300, 1.7976931348623157e308, -1.7976931348623157e308,
        16777216.0, 16777217.0, 4294967296.0, 1e15, -1e15, 0.1, 1.0 / 3.0, 6.283185307179586};
    size_t nv = sizeof v / sizeof v[0];
    if (k == 250) return NAN;
    if (k == 251) return -NAN;
    if (k == 252) return INFINITY;
    if (k == 253) return -INFINITY;
    return v[k % nv];
}

static inline float fz_interesting_float(uint8_t k)
{
    static const float v[] = {0.0f, -0.0f, 1.0f, -1.0f, 1e-45f, -1e-45f, 1.17549435e-38f, 5e-39f,
                              3.4028235e38f, -3.4028235e38f, 1e30f, -1e30f, 1e19f, 1e15f, 65504.0f,
                              16777216.0f, 0.5f, 1e-20f};
    size_t nv = sizeof v / sizeof v[0];
    if (k == 250) return NAN;
    if (k == 251) return -NAN;
    if (k == 252) return INFINITY;
    if (k == 253) return -INFINITY;
    return v[k % nv];
}

/* A double: raw bits, an interesting value, or a small integer (by a tag byte). */
static inline double fz_double(fz_reader *r)
{
    uint8_t tag = fz_u8(r);
    switch (tag & 3u) {
    case 0: return fz_f64_raw(r);
    case 1: return fz_interesting_double(fz_u8(r));
    case 2: return (double)(int8_t)fz_u8(r);
    default: return (double)(int16_t)(fz_u32(r) & 0xffffu) * 0.25;
    }
}

#define FZ_CHECK(cond, ...)                                                                    \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "property violated: %s (%s:%d)\n", #cond, __FILE__, __LINE__);   \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fputc('\n', stderr);                                                               \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

/* A status the header defines (0 or a named negative value). */
static inline int fz_status_defined(crpfb_status s)
{
    return (int)s <= 0 && strcmp(crpfb_status_str(s), "CRPFB_E_UNKNOWN") != 0;
}

static inline void fz_print_config(const crpfb_config *c)
{
    fprintf(stderr,
            "cfg: fs=%.17g L=%u K=%u P=%u M=%u N=%u f=[%.17g, %.17g] c=[%.17g, %.17g] prior=%d "
            "sigma_v=%.17g q=%u seed=%llu\n",
            c->sample_rate, (unsigned)c->samples_per_sub, (unsigned)c->subs_per_block,
            (unsigned)c->blocks, (unsigned)c->filters, (unsigned)c->particles, c->f_min, c->f_max,
            c->c_min, c->c_max, (int)c->prior, c->sigma_v, (unsigned)c->q,
            (unsigned long long)c->seed);
    fprintf(stderr,
            "     followup R=%u S=%u cells=%ux%u levels=%u whole=%u weight=%.17g "
            "front_end_shape=%.17g evaluation=%d\n",
            (unsigned)c->followup.candidates, (unsigned)c->followup.spans,
            (unsigned)c->followup.freq_cells, (unsigned)c->followup.chirp_cells,
            (unsigned)c->followup.levels, (unsigned)c->followup.whole, c->followup.bank_weight,
            c->front_end.shape, (int)c->evaluation);
}

/*
 * Known, reported problems that would otherwise stop every fuzzing run at
 * the first hit. Built with -DCRPFB_FUZZ_SKIP_KNOWN=1 for long local
 * campaigns only; CI builds without it, so the regression inputs fail until
 * src/ is fixed.
 *
 *   K1: crpfb_config_check accepts configurations whose derived times or
 *       phases overflow crpfb_real or the phase reduction (|phase| >= 2^22
 *       turns), e.g. sample_rate = 1e-321: ts = inf, NaN phases, and the
 *       float->int conversion in crpfb__sincos_turns is undefined.
 */
static inline int fz_known_issue_config(const crpfb_config *c)
{
#if defined(CRPFB_FUZZ_SKIP_KNOWN) && CRPFB_FUZZ_SKIP_KNOWN
    double T = (double)c->samples_per_sub * c->subs_per_block / c->sample_rate;
    double fmax = fabs(c->f_min) > fabs(c->f_max) ? fabs(c->f_min) : fabs(c->f_max);
    double cmax = fabs(c->c_min) > fabs(c->c_max) ? fabs(c->c_min) : fabs(c->c_max);
    double v = c->sigma_v * (double)c->subs_per_block * 8.0; /* generous bound on the walk */
    if (!(c->sample_rate >= 1e-3 && c->sample_rate <= 1e9)) return 1;
    if (!(T <= 1e4)) return 1;
    if (!((fmax + (cmax + v) * T) * T < 1e6 && (cmax + v) * T * T < 1e6)) return 1;
    return 0;
#else
    (void)c;
    return 0;
#endif
}

/*
 *   K2: crpfb_gev_fit on samples of denormal scale (range < ~1e-30) returns
 *       CRPFB_OK or CRPFB_E_GEV_NO_CONVERGENCE with sigma rounded to 0 in
 *       crpfb_real, a GEV every other function refuses (CRPFB_E_GEV_PARAM).
 */
static inline int fz_known_issue_gev(const crpfb_real *x, size_t n)
{
#if defined(CRPFB_FUZZ_SKIP_KNOWN) && CRPFB_FUZZ_SKIP_KNOWN
    double lo = INFINITY, hi = -INFINITY;
    size_t i;
    for (i = 0; i < n; i++) {
        if ((double)x[i] < lo) lo = (double)x[i];
        if ((double)x[i] > hi) hi = (double)x[i];
    }
    return !(hi - lo >= 1e-30);
#else
    (void)x;
    (void)n;
    return 0;
#endif
}

#endif
