/* dynamics.c - the piecewise-LFM state model (SPEC section 2, paper eq. 2):
 *   f <- f + dT c + (dT/2) v,   c <- c + v,   v ~ N(0, sigma_v^2). */
#include "internal.h"
#include "philox.h"
#include "rng_map.h"

/* Built-in generator inline; restrict parameters and plain locals so the loop
 * vectorises across lanes. */
static void propagate_philox(uint32_t k0, uint32_t k1, uint32_t i0, uint32_t di, uint32_t m0,
                             uint32_t dm, uint32_t k, uint32_t c3, uint32_t count,
                             crpfb_real sigma, crpfb_real dT, crpfb_real half,
                             crpfb_real *restrict f, crpfb_real *restrict c)
{
    uint32_t j;
    for (j = 0; j < count; j++) {
        uint32_t w[4];
        crpfb_real v;
        crpfb__philox(k0, k1, i0 + j * di, m0 + j * dm, k, c3, w);
        v = sigma * crpfb__normal(w[0], w[1]);
        f[j] = f[j] + dT * c[j] + half * v;
        c[j] = c[j] + v;
    }
}

void crpfb__propagate(const crpfb_detector *det, uint32_t block, uint32_t k,
                      const crpfb__lanes *ln, crpfb_real *f, crpfb_real *c)
{
    const crpfb_real sigma = (crpfb_real)det->cfg.sigma_v;
    const crpfb_real dT = det->dT, half = det->dT * (crpfb_real)0.5;
    uint32_t j;
    if (det->rng.block == NULL) {
        propagate_philox((uint32_t)det->cfg.seed, (uint32_t)(det->cfg.seed >> 32), ln->i0, ln->di,
                         ln->m0, ln->dm, k, (block << 2) | CRPFB_STREAM_PROPAGATE, ln->count,
                         sigma, dT, half, f, c);
        return;
    }
    for (j = 0; j < ln->count; j++) {
        uint32_t w[4];
        crpfb_real v;
        crpfb_rng_draw(&det->rng, det->cfg.seed, ln->i0 + j * ln->di, ln->m0 + j * ln->dm, k,
                       block, CRPFB_STREAM_PROPAGATE, w);
        v = sigma * crpfb__normal(w[0], w[1]);
        f[j] = f[j] + dT * c[j] + half * v;
        c[j] = c[j] + v;
    }
}
