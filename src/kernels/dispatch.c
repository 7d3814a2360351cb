/*
 * dispatch.c - choose the kernel table: the widest the CPU runs, or the one
 * a caller forces (crpfb_set_kernel). Mbed TLS's AES-NI ladder in spirit:
 * try the hardware paths in order, fall back to portable C.
 */
#include "kernels/kernels.h"

const crpfb__kernels *crpfb__kernels_get(crpfb_kernel k)
{
    switch (k) {
    case CRPFB_KERNEL_AUTO:
#ifdef CRPFB__KERNELS_X86
        if (crpfb__cpu_has_avx512f())
            return &crpfb__kernels_avx512;
        if (crpfb__cpu_has_avx2_fma())
            return &crpfb__kernels_avx2;
        return &crpfb__kernels_sse2;
#elif defined(CRPFB__KERNELS_NEON)
        return &crpfb__kernels_neon;
#elif defined(CRPFB__KERNELS_MVE)
        return &crpfb__kernels_mve; /* M-profile: the build has it, no probe */
#else
        return &crpfb__kernels_scalar;
#endif
    case CRPFB_KERNEL_SCALAR:
        return &crpfb__kernels_scalar;
#ifdef CRPFB__KERNELS_X86
    case CRPFB_KERNEL_SSE2:
        return &crpfb__kernels_sse2;
    case CRPFB_KERNEL_AVX2:
        return crpfb__cpu_has_avx2_fma() ? &crpfb__kernels_avx2 : NULL;
    case CRPFB_KERNEL_AVX512:
        return crpfb__cpu_has_avx512f() ? &crpfb__kernels_avx512 : NULL;
#endif
#ifdef CRPFB__KERNELS_NEON
    case CRPFB_KERNEL_NEON:
        return &crpfb__kernels_neon;
#endif
#ifdef CRPFB__KERNELS_MVE
    case CRPFB_KERNEL_MVE:
        return &crpfb__kernels_mve;
#endif
    default:
        return NULL;
    }
}

int crpfb_kernel_available(crpfb_kernel k)
{
    return crpfb__kernels_get(k) != NULL;
}

const char *crpfb_kernel_name(crpfb_kernel k)
{
    static const char *const names[CRPFB_KERNEL_COUNT] = {"auto", "scalar", "sse2", "avx2",
                                                          "avx512", "neon",   "mve"};
    if ((unsigned)k >= CRPFB_KERNEL_COUNT)
        return "unknown";
    return names[k];
}
