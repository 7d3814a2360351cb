/*
 * golden.h - golden vectors: input windows and the host's results, written
 * by tools/golden/golden_gen (as C source, so the firmware needs no file
 * system) and checked on the target by golden_runner.c.
 *
 * Samples and expected values are written as C99 hexadecimal floating
 * literals, so they are bit-exact copies of the host's numbers.
 */
#ifndef CRPFB_GOLDEN_H
#define CRPFB_GOLDEN_H

#include "crpfb/crpfb.h"

/* Tolerances of the comparison (target vs host). */
#define GOLDEN_METRIC_RTOL 1e-4   /* metric Psi, relative */
#define GOLDEN_TRACK_RTOL 1e-4    /* f_k, c_k, relative ... */
#define GOLDEN_FREQ_ATOL 1e-3     /* ... or absolute, Hz */
#define GOLDEN_CHIRP_ATOL 1e-2    /* ... or absolute, Hz/s */
#define GOLDEN_LOCAL_RTOL 1e-4    /* local metric: relative to the window's metric */

typedef struct golden_case {
    const char *name;        /* e.g. "sim2_M2000_snr-10" */
    crpfb_config cfg;
    int measure;             /* 1: report instructions and stack for this window */
    size_t n;                /* complex samples handed to crpfb_process */
    const crpfb_real *z;     /* 2n reals (NULL when n == 0) */
    int32_t status;          /* expected status of crpfb_process */
    /* expected results, when status == CRPFB_OK */
    double metric;
    const uint32_t *winner;  /* [P] */
    const crpfb_real *freq;  /* [P*K] */
    const crpfb_real *chirp; /* [P*K] */
    const crpfb_real *local; /* [P*K] */
    double gap;              /* host: (C_2nd - C_min) / C_min, smallest over blocks (a near tie if tiny) */
} golden_case;

extern const golden_case golden_cases[];
extern const size_t golden_case_count;

#endif
