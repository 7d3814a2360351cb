/*
 * fpenv.h - subnormal numbers flushed to zero while the bank runs.
 *
 * x86 cores take a microcode assist (about a hundred cycles) for every
 * operation that reads or produces a subnormal: noise scaled by 1e-40 made a
 * window 33 times slower. A detector in a real-time loop must not have its
 * worst case set by the data, so the hot loops run with FTZ and DAZ set
 * (AArch64: FPCR.FZ) and the caller's mode is restored on the way out. The
 * results of windows whose numbers stay normal are unchanged. Cortex-M4's
 * FPU handles subnormals at full speed, so elsewhere this is a no-op.
 */
#ifndef CRPFB_FPENV_H
#define CRPFB_FPENV_H

#if (defined(__x86_64__) || defined(_M_X64)) && defined(__SSE2__)
#include <xmmintrin.h>

typedef unsigned int crpfb__fpenv;

static inline crpfb__fpenv crpfb__fpenv_enter(void)
{
    const unsigned int old = _mm_getcsr();
    _mm_setcsr(old | 0x8040u); /* FTZ (bit 15) and DAZ (bit 6) */
    return old;
}

static inline void crpfb__fpenv_leave(crpfb__fpenv old)
{
    _mm_setcsr(old);
}

#elif defined(__aarch64__) && defined(__GNUC__)

typedef unsigned long crpfb__fpenv;

static inline crpfb__fpenv crpfb__fpenv_enter(void)
{
    unsigned long old;
    __asm__ __volatile__("mrs %0, fpcr" : "=r"(old));
    __asm__ __volatile__("msr fpcr, %0" : : "r"(old | (1ul << 24))); /* FZ */
    return old;
}

static inline void crpfb__fpenv_leave(crpfb__fpenv old)
{
    __asm__ __volatile__("msr fpcr, %0" : : "r"(old));
}

#else

typedef int crpfb__fpenv;

static inline crpfb__fpenv crpfb__fpenv_enter(void)
{
    return 0;
}

static inline void crpfb__fpenv_leave(crpfb__fpenv old)
{
    (void)old;
}

#endif

#endif /* CRPFB_FPENV_H */
