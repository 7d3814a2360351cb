/*
 * philox_simd.h - Philox4x32-10 on W lanes at once with x86 SIMD.
 *
 * Compilers vectorise the 32x32->64-bit products of philox.h through 64-bit
 * lanes and shuffles, several times slower than the even/odd-lane unsigned
 * multiply the instruction sets offer. This file uses it directly where
 * available (AVX-512F, AVX2, SSE2); the output is the same integers as
 * crpfb__philox, lane by lane. The including kernel file picks the width
 * through CRPFB__ISA_VECTOR_BYTES (64, 32, 16 on x86-64; anything else, or
 * CRPFB_NO_SIMD: none, and the caller uses crpfb__philox).
 *
 * crpfb__philox_lanes(k0, k1, i0, di, m0, dm, c2, c3, out0..out3): lane j
 * (j < CRPFB__PHILOX_W) gets counter {i0 + j di, m0 + j dm, c2, c3}.
 */
#ifndef CRPFB_PHILOX_SIMD_H
#define CRPFB_PHILOX_SIMD_H

#include <stdint.h>

#include "crpfb/crpfb_config.h"
#include "kernels/kernels.h"
#include "rng/philox.h"

#if !defined(CRPFB_NO_SIMD) && defined(CRPFB__KERNELS_X86) && CRPFB__ISA_VECTOR_BYTES >= 16
#include <immintrin.h>

#if CRPFB__ISA_VECTOR_BYTES == 64
#define CRPFB__PHILOX_W 16
typedef __m512i crpfb__vu32;
#define CRPFB__SET1(x) _mm512_set1_epi32((int)(x))
#define CRPFB__ADD(a, b) _mm512_add_epi32(a, b)
#define CRPFB__XOR(a, b) _mm512_xor_si512(a, b)
#define CRPFB__IOTA() _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15)
#define CRPFB__MULLO(a, b) _mm512_mullo_epi32(a, b)
#define CRPFB__STORE(p, v) _mm512_storeu_si512((void *)(p), v)
static inline void crpfb__mulhilo_v(crpfb__vu32 a, crpfb__vu32 m, crpfb__vu32 *hi, crpfb__vu32 *lo)
{
    __m512i pe = _mm512_mul_epu32(a, m);                       /* even lanes, 64-bit */
    __m512i po = _mm512_mul_epu32(_mm512_srli_epi64(a, 32), m); /* odd lanes */
    *lo = _mm512_mask_blend_epi32((__mmask16)0xAAAA, pe, _mm512_slli_epi64(po, 32));
    *hi = _mm512_mask_blend_epi32((__mmask16)0xAAAA, _mm512_srli_epi64(pe, 32), po);
}
#elif CRPFB__ISA_VECTOR_BYTES == 32
#define CRPFB__PHILOX_W 8
typedef __m256i crpfb__vu32;
#define CRPFB__SET1(x) _mm256_set1_epi32((int)(x))
#define CRPFB__ADD(a, b) _mm256_add_epi32(a, b)
#define CRPFB__XOR(a, b) _mm256_xor_si256(a, b)
#define CRPFB__IOTA() _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)
#define CRPFB__MULLO(a, b) _mm256_mullo_epi32(a, b)
#define CRPFB__STORE(p, v) _mm256_storeu_si256((__m256i *)(void *)(p), v)
static inline void crpfb__mulhilo_v(crpfb__vu32 a, crpfb__vu32 m, crpfb__vu32 *hi, crpfb__vu32 *lo)
{
    __m256i pe = _mm256_mul_epu32(a, m);
    __m256i po = _mm256_mul_epu32(_mm256_srli_epi64(a, 32), m);
    *lo = _mm256_blend_epi32(pe, _mm256_slli_epi64(po, 32), 0xAA);
    *hi = _mm256_blend_epi32(_mm256_srli_epi64(pe, 32), po, 0xAA);
}
#else /* SSE2 */
#define CRPFB__PHILOX_W 4
typedef __m128i crpfb__vu32;
#define CRPFB__SET1(x) _mm_set1_epi32((int)(x))
#define CRPFB__ADD(a, b) _mm_add_epi32(a, b)
#define CRPFB__XOR(a, b) _mm_xor_si128(a, b)
#define CRPFB__IOTA() _mm_setr_epi32(0, 1, 2, 3)
#define CRPFB__STORE(p, v) _mm_storeu_si128((__m128i *)(void *)(p), v)
/* SSE2 has no 32-bit low multiply: iota * d as shifts-free small products */
static inline __m128i crpfb__mullo_sse2(__m128i a, __m128i b)
{
    __m128i e = _mm_mul_epu32(a, b);
    __m128i o = _mm_mul_epu32(_mm_srli_epi64(a, 32), _mm_srli_epi64(b, 32));
    return _mm_unpacklo_epi32(_mm_shuffle_epi32(e, 0x08), _mm_shuffle_epi32(o, 0x08));
}
#define CRPFB__MULLO(a, b) crpfb__mullo_sse2(a, b)
static inline void crpfb__mulhilo_v(crpfb__vu32 a, crpfb__vu32 m, crpfb__vu32 *hi, crpfb__vu32 *lo)
{
    __m128i pe = _mm_mul_epu32(a, m);                       /* lo0 hi0 lo2 hi2 */
    __m128i po = _mm_mul_epu32(_mm_srli_epi64(a, 32), m);   /* lo1 hi1 lo3 hi3 */
    *lo = _mm_unpacklo_epi32(_mm_shuffle_epi32(pe, 0x08), _mm_shuffle_epi32(po, 0x08));
    *hi = _mm_unpacklo_epi32(_mm_shuffle_epi32(pe, 0x0D), _mm_shuffle_epi32(po, 0x0D));
}
#endif

static inline void crpfb__philox_lanes(uint32_t k0, uint32_t k1, uint32_t i0, uint32_t di,
                                       uint32_t m0, uint32_t dm, uint32_t c2, uint32_t c3,
                                       uint32_t *out0, uint32_t *out1, uint32_t *out2,
                                       uint32_t *out3)
{
    const crpfb__vu32 iota = CRPFB__IOTA();
    const crpfb__vu32 M0 = CRPFB__SET1(CRPFB__PHILOX_M0), M1 = CRPFB__SET1(CRPFB__PHILOX_M1);
    crpfb__vu32 x0 = CRPFB__ADD(CRPFB__SET1(i0), CRPFB__MULLO(iota, CRPFB__SET1(di)));
    crpfb__vu32 x1 = CRPFB__ADD(CRPFB__SET1(m0), CRPFB__MULLO(iota, CRPFB__SET1(dm)));
    crpfb__vu32 x2 = CRPFB__SET1(c2), x3 = CRPFB__SET1(c3);
    int r;
    for (r = 0; r < 10; r++) {
        crpfb__vu32 hi0, lo0, hi1, lo1;
        crpfb__mulhilo_v(x0, M0, &hi0, &lo0);
        crpfb__mulhilo_v(x2, M1, &hi1, &lo1);
        x0 = CRPFB__XOR(CRPFB__XOR(hi1, x1), CRPFB__SET1(k0));
        x2 = CRPFB__XOR(CRPFB__XOR(hi0, x3), CRPFB__SET1(k1));
        x1 = lo1;
        x3 = lo0;
        k0 += CRPFB__PHILOX_W0;
        k1 += CRPFB__PHILOX_W1;
    }
    CRPFB__STORE(out0, x0);
    CRPFB__STORE(out1, x1);
    CRPFB__STORE(out2, x2);
    CRPFB__STORE(out3, x3);
}

/* the bank stores whole groups of lanes: only when its padding is a multiple */
#if (CRPFB_LANES % CRPFB__PHILOX_W) == 0
#define CRPFB__HAVE_PHILOX_SIMD 1
#endif
#endif

#endif /* CRPFB_PHILOX_SIMD_H */
