/*
 * philox.h - Philox4x32-10 (Salmon, Moraes, Dror, Shaw: "Parallel random
 * numbers: as easy as 1, 2, 3", SC'11), inline so that loops over filters
 * vectorise.
 */
#ifndef CRPFB_PHILOX_H
#define CRPFB_PHILOX_H

#include <stdint.h>

#define CRPFB__PHILOX_M0 0xD2511F53u
#define CRPFB__PHILOX_M1 0xCD9E8D57u
#define CRPFB__PHILOX_W0 0x9E3779B9u
#define CRPFB__PHILOX_W1 0xBB67AE85u

/* one round: two 32x32->64 multiplies, then the key is bumped */
#define CRPFB__PHILOX_ROUND()                                                      \
    do {                                                                           \
        uint64_t p0 = (uint64_t)CRPFB__PHILOX_M0 * c0;                             \
        uint64_t p1 = (uint64_t)CRPFB__PHILOX_M1 * c2;                             \
        uint32_t n0 = (uint32_t)(p1 >> 32) ^ c1 ^ k0;                              \
        uint32_t n2 = (uint32_t)(p0 >> 32) ^ c3 ^ k1;                              \
        c1 = (uint32_t)p1;                                                         \
        c3 = (uint32_t)p0;                                                         \
        c0 = n0;                                                                   \
        c2 = n2;                                                                   \
        k0 += CRPFB__PHILOX_W0;                                                    \
        k1 += CRPFB__PHILOX_W1;                                                    \
    } while (0)

/* The ten rounds are written out: a loop inside would keep the callers'
 * loops over lanes from vectorising. */
static inline void crpfb__philox(uint32_t k0, uint32_t k1, uint32_t c0, uint32_t c1,
                                 uint32_t c2, uint32_t c3, uint32_t out[4])
{
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    CRPFB__PHILOX_ROUND();
    out[0] = c0;
    out[1] = c1;
    out[2] = c2;
    out[3] = c3;
}

#endif /* CRPFB_PHILOX_H */
