/* bench_signal.h - the bench programs' test signal: s1 with b = 0.6 and
 * a1..a4 ~ U[-20, 20] (docs/spec.md §7), drawn from the benches' own
 * generator stream, so every bench times and detects the same signals. */
#ifndef CRPFB_BENCH_SIGNAL_H
#define CRPFB_BENCH_SIGNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "crpfb/crpfb.h"

#define BENCH_SIGNAL_SEED 0x5161ull

/* uniform in [lo, hi), draw (a, b) of the stream */
static double bench_uniform(uint32_t a, uint32_t b, double lo, double hi)
{
    uint32_t w[4];
    crpfb_rng_draw(NULL, BENCH_SIGNAL_SEED, a, b, 0, 0, 0, w);
    return lo + (hi - lo) * ((double)w[0] + 0.5) * 2.3283064365386962890625e-10;
}

/* signal i: n interleaved complex samples at fs, snr_db per sample */
static void bench_s1(crpfb_real *out, uint32_t i, size_t n, double fs, double snr_db)
{
    const double b = 0.6, two_pi = 6.28318530717958647692;
    const double a = sqrt(pow(10.0, snr_db / 10.0) / (1.0 + b * b / 2.0));
    double c[4];
    size_t j;
    for (j = 0; j < 4; j++)
        c[j] = bench_uniform(i, (uint32_t)j, -20.0, 20.0);
    for (j = 0; j < n; j++) {
        double t = (double)j / fs;
        double ph = two_pi * (c[0] * t + c[1] * t * t / 2 + c[2] * t * t * t / 3 +
                              c[3] * t * t * t * t / 4);
        double amp = a * (1.0 + b * cos(6.0 * two_pi * t));
        out[2 * j] = (crpfb_real)(amp * cos(ph));
        out[2 * j + 1] = (crpfb_real)(amp * sin(ph));
    }
}

#endif /* CRPFB_BENCH_SIGNAL_H */
