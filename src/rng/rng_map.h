/* rng_map.h - words to uniform and normal numbers (see crpfb_rng.h). */
#ifndef CRPFB_RNG_MAP_H
#define CRPFB_RNG_MAP_H

#include "math/mathx.h"

/* ((w >> 9) + 0.5) * 2^-23: exact, in (0, 1) */
static inline crpfb_real crpfb__uniform(uint32_t w)
{
    return ((crpfb_real)(int32_t)(w >> 9) + (crpfb_real)0.5) * (crpfb_real)1.1920928955078125e-07;
}

/* Box-Muller, cosine branch. cos(2 pi u) with u in (0, 1) is taken as
 * cos(2 pi (u - 1/2)) negated, so the argument lies in [-1/2, 1/2] turns. */
static inline crpfb_real crpfb__normal(uint32_t w0, uint32_t w1)
{
    crpfb_real u0 = crpfb__uniform(w0);
    crpfb_real u1 = crpfb__uniform(w1);
    crpfb_real s, c;
    crpfb__sincos_turns(u1 - (crpfb_real)0.5, &s, &c);
    (void)s;
    return crpfb__sqrt((crpfb_real)-2 * crpfb__log_unit(u0)) * -c;
}

/* Both Box-Muller normals of one pair of words: cosine and sine branch. */
static inline void crpfb__normal_pair(uint32_t w0, uint32_t w1, crpfb_real *vc, crpfb_real *vs)
{
    crpfb_real u0 = crpfb__uniform(w0);
    crpfb_real u1 = crpfb__uniform(w1);
    crpfb_real s, c, r;
    crpfb__sincos_turns(u1 - (crpfb_real)0.5, &s, &c);
    r = crpfb__sqrt((crpfb_real)-2 * crpfb__log_unit(u0));
    *vc = r * -c;
    *vs = r * -s;
}

#endif /* CRPFB_RNG_MAP_H */
