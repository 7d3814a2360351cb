/* rng.c - counter-based generator and the word-to-number mappings. */
#include <math.h>

#include "crpfb/crpfb_rng.h"
#include "math/mathx.h"
#include "rng/philox.h"
#include "rng/rng_map.h"

void crpfb_philox4x32_10(const uint32_t key[2], const uint32_t ctr[4], uint32_t out[4])
{
    crpfb__philox(key[0], key[1], ctr[0], ctr[1], ctr[2], ctr[3], out);
}

crpfb_real crpfb_rng_uniform(uint32_t w)
{
    return crpfb__uniform(w);
}

crpfb_real crpfb_rng_normal(uint32_t w0, uint32_t w1)
{
    return crpfb__normal(w0, w1);
}

void crpfb_rng_draw(const crpfb_rng *r, uint64_t seed, uint32_t i, uint32_t m,
                    uint32_t k, uint32_t p, uint32_t stream, uint32_t out[4])
{
    uint32_t key[2], ctr[4];
    key[0] = (uint32_t)seed;
    key[1] = (uint32_t)(seed >> 32);
    ctr[0] = i;
    ctr[1] = m;
    ctr[2] = k;
    ctr[3] = (p << 2) | (stream & 3u);
    if (r != NULL && r->generate != NULL)
        r->generate(r->ctx, key, ctr, out);
    else
        crpfb__philox(key[0], key[1], ctr[0], ctr[1], ctr[2], ctr[3], out);
}
