/*
 * crpfb_kernels.h - which compiled kernel runs the bank's hot loops.
 *
 * The LFM correlation, the Philox lanes with their normals and the
 * subinterval energies are compiled once per instruction set the target
 * offers (x86-64: scalar, SSE2, AVX2+FMA, AVX-512F; AArch64: scalar, NEON;
 * Cortex-M with Helium floating point (MVE-F): scalar, MVE; other targets:
 * scalar). crpfb_init probes the CPU once and picks the widest kernel it can
 * run (on M-profile the build says whether it has MVE); crpfb_set_kernel forces another (tests,
 * benchmarks). The workspace size does not depend on the kernel. Results
 * agree across kernels within rounding (fused multiply-adds differ), not bit
 * for bit.
 */
#ifndef CRPFB_KERNELS_H
#define CRPFB_KERNELS_H

#include "crpfb_detector.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum crpfb_kernel {
    CRPFB_KERNEL_AUTO = 0,   /* the widest the CPU runs (crpfb_init's choice) */
    CRPFB_KERNEL_SCALAR = 1, /* portable C, one atom at a time */
    CRPFB_KERNEL_SSE2 = 2,   /* x86-64 baseline, 16-byte vectors */
    CRPFB_KERNEL_AVX2 = 3,   /* AVX2 + FMA, 32-byte vectors */
    CRPFB_KERNEL_AVX512 = 4, /* AVX-512F + FMA, 64-byte vectors */
    CRPFB_KERNEL_NEON = 5,   /* AArch64 Advanced SIMD, 16-byte vectors */
    CRPFB_KERNEL_MVE = 6     /* Arm Helium (MVE-F, Cortex-M55), 16-byte vectors */
} crpfb_kernel;

#define CRPFB_KERNEL_COUNT 7

/* 1 when kernel k is compiled into this library and the CPU runs it
 * (CRPFB_KERNEL_AUTO: always 1), else 0. */
int crpfb_kernel_available(crpfb_kernel k);

/* "auto", "scalar", "sse2", "avx2", "avx512", "neon", "mve"; "unknown" otherwise. */
const char *crpfb_kernel_name(crpfb_kernel k);

/* Run det's later windows with kernel k (CRPFB_KERNEL_AUTO: the default
 * choice again). Errors: CRPFB_E_NULL, CRPFB_E_NOT_INIT, CRPFB_E_KERNEL (k not
 * compiled in, or the CPU lacks its instructions); on error det is left as
 * it was. */
crpfb_status crpfb_set_kernel(crpfb_detector *det, crpfb_kernel k);

/* The kernel det runs (never CRPFB_KERNEL_AUTO); CRPFB_KERNEL_AUTO for a
 * NULL or uninitialised detector. */
crpfb_kernel crpfb_get_kernel(const crpfb_detector *det);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_KERNELS_H */
