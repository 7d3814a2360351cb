/* bench_common.h - the clocks and the median every bench program uses. */
#ifndef CRPFB_BENCH_COMMON_H
#define CRPFB_BENCH_COMMON_H

#include <stdlib.h>
#include <time.h>

/* seconds on clock id (CLOCK_MONOTONIC, CLOCK_THREAD_CPUTIME_ID, ...) */
static inline double clock_of(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static inline double now(void)
{
    return clock_of(CLOCK_MONOTONIC);
}

static inline int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* the median of v[0 .. n) (sorts v) */
static inline double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof v[0], cmp_double);
    return v[n / 2];
}

#endif /* CRPFB_BENCH_COMMON_H */
