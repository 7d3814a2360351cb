/* prior.c - initial state of every particle (SPEC section 3). */
#include "internal.h"
#include "rng_map.h"

/* The prior's chirp range for a filter starting at f0. */
static void chirp_range(const crpfb_detector *det, crpfb_real f0, crpfb_real *lo, crpfb_real *hi)
{
    const crpfb_config *cfg = &det->cfg;
    crpfb_real cmin = (crpfb_real)cfg->c_min, cmax = (crpfb_real)cfg->c_max;
    if (cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3) {
        /* the line f0 + c t stays inside [f_min, f_max] over the block */
        crpfb_real a = ((crpfb_real)cfg->f_min - f0) / det->T_block;
        crpfb_real b = ((crpfb_real)cfg->f_max - f0) / det->T_block;
        *lo = a > cmin ? a : cmin;
        *hi = b < cmax ? b : cmax;
    } else {
        *lo = cmin;
        *hi = cmax;
    }
}

void crpfb__prior_draw(const crpfb_detector *det, uint32_t block, const crpfb__lanes *ln,
                       crpfb_real *f, crpfb_real *c)
{
    const crpfb_config *cfg = &det->cfg;
    const crpfb_real fmin = (crpfb_real)cfg->f_min;
    const crpfb_real fspan = (crpfb_real)(cfg->f_max - cfg->f_min);
    uint32_t j;
    for (j = 0; j < ln->count; j++) {
        uint32_t i = ln->i0 + j * ln->di, m = ln->m0 + j * ln->dm;
        uint32_t w[4], wf;
        crpfb_real lo, hi, f0;
        crpfb_rng_draw(&det->rng, cfg->seed, i, m, 0, block, CRPFB_STREAM_INIT, w);
        wf = w[0];
        if (cfg->prior != CRPFB_PRIOR_FULL && i != 0) {
            /* one x_val per filter: the f0 of particle 0 */
            uint32_t w0[4];
            crpfb_rng_draw(&det->rng, cfg->seed, 0, m, 0, block, CRPFB_STREAM_INIT, w0);
            wf = w0[0];
        }
        f0 = fmin + fspan * crpfb__uniform(wf);
        chirp_range(det, f0, &lo, &hi);
        f[j] = f0;
        c[j] = lo + (hi - lo) * crpfb__uniform(w[1]);
    }
}
