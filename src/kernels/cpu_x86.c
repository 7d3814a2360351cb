/*
 * cpu_x86.c - what the x86-64 CPU and its operating system can run, probed
 * once. __builtin_cpu_supports reads the CPUID bits that libgcc (or
 * compiler-rt) collected at start-up, and reports AVX and AVX-512 only when
 * the OS saves their registers (XGETBV).
 */
#include "kernels/kernels.h"

#ifdef CRPFB__KERNELS_X86

/* 0: not probed yet, else 1 + feature bits. Written once with the same value
 * by whichever thread gets there first (the probe is idempotent). */
static volatile int cpu_bits;

enum { CPU_AVX2_FMA = 1, CPU_AVX512F = 2 };

static int probe(void)
{
    int bits = 0;
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        bits |= CPU_AVX2_FMA;
    if ((bits & CPU_AVX2_FMA) && __builtin_cpu_supports("avx512f"))
        bits |= CPU_AVX512F;
    return bits;
}

static int features(void)
{
    int b = cpu_bits;
    if (b == 0) {
        b = 1 + probe();
        cpu_bits = b;
    }
    return b - 1;
}

int crpfb__cpu_has_avx2_fma(void)
{
    return (features() & CPU_AVX2_FMA) != 0;
}

int crpfb__cpu_has_avx512f(void)
{
    return (features() & CPU_AVX512F) != 0;
}

#else
typedef int crpfb__no_cpu_probe; /* (ISO C forbids an empty file) */
#endif
