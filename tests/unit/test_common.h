/* test_common.h - includes and small helpers shared by the CMocka tests. */
#ifndef CRPFB_TEST_COMMON_H
#define CRPFB_TEST_COMMON_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "crpfb/crpfb.h"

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

#endif
