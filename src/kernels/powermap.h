/* powermap.h - power of one subinterval against a grid of LFM atoms. */
#ifndef CRPFB_POWERMAP_H
#define CRPFB_POWERMAP_H

#include "kernels/kernels.h"

/* Chirp rows transformed together. Their R residues form the lanes of one
 * batch of FFTs (R * CRPFB__PM_BATCH lanes), so the inner loops run across
 * vector registers; on targets without vector kernels one row at a time.
 * The same for every kernel of a build (the map's layout, and so the
 * workspace, cannot depend on the kernel chosen). */
#if defined(CRPFB__KERNELS_X86) || defined(CRPFB__KERNELS_NEON)
#ifdef CRPFB_DOUBLE
#define CRPFB__PM_BATCH 4
#else
#define CRPFB__PM_BATCH 8
#endif
#else
#define CRPFB__PM_BATCH 1
#endif

/* CRPFB_WITH_CMSIS_FFT: arm_cfft_f32 for the maps of that many samples,
 * one transform per residue (it has no lanes), so only where a batch is
 * one row, and only in float. */
#if CRPFB_WITH_CMSIS_FFT
#if CRPFB__PM_BATCH != 1 || defined(CRPFB_DOUBLE)
#error "CRPFB_WITH_CMSIS_FFT: float builds without vector kernels only"
#endif
#include "arm_const_structs.h"
#define CRPFB__PM_CAT2(a, b) a##b
#define CRPFB__PM_CAT(a, b) CRPFB__PM_CAT2(a, b)
/* S: the instance of that length alone (its tables are the only ones
 * linked). CMSIS-DSP's Helium (MVE) code has no constant instances: its
 * length's init function fills a local one (a few instructions per map). */
#if defined(ARM_MATH_MVEF) && !defined(ARM_MATH_AUTOVECTORIZE)
#define CRPFB__PM_CMSIS_INSTANCE(S)                                                         \
    arm_cfft_instance_f32 S##_filled;                                                       \
    const arm_cfft_instance_f32 *const S =                                                  \
        (CRPFB__PM_CAT(CRPFB__PM_CAT(arm_cfft_init_, CRPFB_WITH_CMSIS_FFT), _f32)(&S##_filled), \
         &S##_filled)
#else
#define CRPFB__PM_CMSIS_INSTANCE(S) \
    const arm_cfft_instance_f32 *const S = &CRPFB__PM_CAT(arm_cfft_sR_f32_len, CRPFB_WITH_CMSIS_FFT)
#endif
#endif

/* Reals of the constant tables (crpfb__powermap_tables) and of the work
 * space of crpfb__powermap, for L samples and R residues. */
#define CRPFB__PM_TABLE_REALS(L, R) \
    ((size_t)2 * (L) * (R) * CRPFB__PM_BATCH + (size_t)3 * (L))
#define CRPFB__PM_WORK_REALS(L, R) \
    ((size_t)2 * (L) * (R) * CRPFB__PM_BATCH + (size_t)2 * (R) * CRPFB__PM_BATCH + (size_t)2 * (L))

/* The tables of (L, R, ts, dc): per sample n and lane r B + b, the chirp
 * step of row b times the residue twiddle, exp(-j 2 pi (b dc tau_n^2 / 2 +
 * r n / (R L))); and the L-point DFT's roots of unity. With
 * CRPFB_WITH_CMSIS_FFT == L, the permutation slot holds where arm_cfft_f32
 * leaves bin q without its bit-reversal pass (the map reads the bins from
 * there, so the pass is not run). */
void crpfb__powermap_tables(uint32_t L, uint32_t R, crpfb_real ts, crpfb_real dc,
                            crpfb_real *tab);

/*
 * The kernel table's powermap (kernels/powermap_body.h): the map of `rows` chirp rows (rounded up to whole batches of
 * CRPFB__PM_BATCH) and R L frequency bins, in the layout the FFTs leave it:
 * row t, bin i = R q + r is at crpfb__powermap_at(t, i, R, L);
 * |<z, h(i * df, (j0 + t) * dc)>|^2 with df = 1 / (R L ts): the power of the
 * subinterval z (L complex samples, sample period ts) against the unit-norm
 * atoms h_n(f, c) = exp(j 2 pi (f tau_n + c tau_n^2 / 2)) / sqrt(L) on a
 * grid of R L frequencies (the whole period 1/ts) and `rows` chirp values.
 * Per chirp value: dechirp, then R FFTs of length L of the residues
 * (bin i = R q + r of the zero-padded R L-point DFT is bin q of the L-point
 * DFT of z_n exp(-j 2 pi r n / (R L))); a direct DFT when L is not a power
 * of two. tab: from crpfb__powermap_tables with the same (L, R, ts, dc);
 * work: CRPFB__PM_WORK_REALS(L, R) reals; neither overlaps z or map.
 */
static inline size_t crpfb__powermap_at(uint32_t t, uint32_t i, uint32_t R, uint32_t L)
{
    const size_t B = CRPFB__PM_BATCH, tb = t / B; /* batch, and row inside it */
    return tb * B * R * L + (size_t)(i / R) * R * B + (size_t)(i % R) * B + (t - tb * B);
}

/* 1 when L is a power of two (the FFT; else a direct DFT). */
int crpfb__is_pow2(uint32_t x);

#endif /* CRPFB_POWERMAP_H */
