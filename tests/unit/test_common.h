/* test_common.h - includes and small helpers shared by the CMocka tests. */
#ifndef CRPFB_TEST_COMMON_H
#define CRPFB_TEST_COMMON_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "crpfb/crpfb.h"

/* The kernel every detector of a test binary runs: $CRPFB_KERNEL ("scalar",
 * "sse2", "avx2", "avx512", "neon", "mve") when set, else crpfb_init's choice.
 * `make unit-kernels` runs the unit tests once per kernel the CPU has. */
static inline crpfb_kernel crpfb_test_kernel(void)
{
    const char *want = getenv("CRPFB_KERNEL");
    int k;
    if (want == NULL || *want == 0)
        return CRPFB_KERNEL_AUTO;
    for (k = 1; k < CRPFB_KERNEL_COUNT; k++)
        if (strcmp(want, crpfb_kernel_name((crpfb_kernel)k)) == 0)
            return (crpfb_kernel)k;
    fprintf(stderr, "CRPFB_KERNEL=%s: no such kernel\n", want);
    exit(2);
}

static inline crpfb_status crpfb_test_init(crpfb_detector *det, const crpfb_config *cfg, void *ws,
                                           size_t bytes, const crpfb_rng *rng)
{
    crpfb_status st = crpfb_init_abi(det, cfg, ws, bytes, rng, CRPFB_ABI_TAG);
    crpfb_kernel k = crpfb_test_kernel();
    if (st == CRPFB_OK && k != CRPFB_KERNEL_AUTO && crpfb_set_kernel(det, k) != CRPFB_OK) {
        fprintf(stderr, "CRPFB_KERNEL=%s: not available on this CPU or build\n",
                crpfb_kernel_name(k));
        exit(2);
    }
    return st;
}
#undef crpfb_init
#define crpfb_init(det, cfg, ws, bytes, rng) crpfb_test_init((det), (cfg), (ws), (bytes), (rng))

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* |a - b| <= tol * max(|a|, |b|, floor) */
static inline int crpfb_test_close(double a, double b, double tol, double floor_)
{
    double s = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    if (s < floor_) s = floor_;
    return fabs(a - b) <= tol * s;
}

#define assert_close(a, b, tol)                                                        \
    do {                                                                               \
        double a_ = (double)(a), b_ = (double)(b);                                     \
        if (!crpfb_test_close(a_, b_, (tol), 1e-30)) {                                 \
            fail_msg("%s = %.9g vs %s = %.9g (rel tol %g)", #a, a_, #b, b_, (double)(tol)); \
        }                                                                              \
    } while (0)

/* A chirp f0 + chirp*t of amplitude amp in unit-variance complex Gaussian
 * noise (a 64-bit LCG and Box-Muller: independent of the library's
 * generator), n samples at sample rate fs. */
static inline void crpfb_test_chirp_window(crpfb_real *z, size_t n, double fs, uint64_t seed,
                                           double f0, double chirp, double amp)
{
    uint64_t s = seed;
    size_t i;
    for (i = 0; i < n; i++) {
        double t = (double)i / fs;
        double ph = 6.283185307179586 * (f0 * t + 0.5 * chirp * t * t);
        double u1, u2, r;
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        u1 = ((double)(s >> 11) + 0.5) / 9007199254740992.0;
        s = s * 6364136223846793005ull + 1442695040888963407ull;
        u2 = ((double)(s >> 11) + 0.5) / 9007199254740992.0;
        r = sqrt(-log(u1));
        z[2 * i] = (crpfb_real)(amp * cos(ph) + r * cos(6.283185307179586 * u2));
        z[2 * i + 1] = (crpfb_real)(amp * sin(ph) + r * sin(6.283185307179586 * u2));
    }
}

#endif
