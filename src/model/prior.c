/* prior.c - initial state of every particle (docs/spec.md §3). */
#include "model/model.h"
#include "rng/philox.h"
#include "rng/rng_map.h"

/* What the lanes' initial draw needs, hoisted out of the configuration. */
typedef struct prior_params {
    crpfb_real fmin, fspan;  /* f0 = fmin + fspan * u */
    crpfb_real cmin, cmax;   /* chirp range of the configuration */
    crpfb_real fmax, inv_T;  /* conditions 2, 3: the line stays in the field of view */
    int cond2;
} prior_params;

static crpfb_real draw_f0(const prior_params *pp, uint32_t w)
{
    return pp->fmin + pp->fspan * crpfb__uniform(w);
}

/* c0 = lo + (hi - lo) u, [lo, hi] the prior's chirp range for a filter at f0 */
static crpfb_real draw_c0(const prior_params *pp, crpfb_real f0, uint32_t w)
{
    crpfb_real lo = pp->cmin, hi = pp->cmax;
    if (pp->cond2) {
        crpfb_real a = (pp->fmin - f0) * pp->inv_T, b = (pp->fmax - f0) * pp->inv_T;
        lo = a > lo ? a : lo;
        hi = b < hi ? b : hi;
    }
    return lo + (hi - lo) * crpfb__uniform(w);
}

void crpfb__prior_draw(const crpfb_detector *det, uint32_t p, const crpfb__lanes *ln,
                       crpfb_real *f, crpfb_real *c)
{
    const crpfb_config *cfg = &det->cfg;
    const uint32_t k0 = (uint32_t)cfg->seed, k1 = (uint32_t)(cfg->seed >> 32);
    const uint32_t c3 = (p << 2) | CRPFB_STREAM_INIT;
    /* one x_val per filter (the f0 of particle 0) unless every particle draws its own */
    const int own_f0 = cfg->prior == CRPFB_PRIOR_FULL || ln->di == 0;
    prior_params pp;
    crpfb_real shared_f0 = 0;
    uint32_t j;

    pp.fmin = (crpfb_real)cfg->f_min;
    pp.fmax = (crpfb_real)cfg->f_max;
    pp.fspan = (crpfb_real)(cfg->f_max - cfg->f_min);
    pp.cmin = (crpfb_real)cfg->c_min;
    pp.cmax = (crpfb_real)cfg->c_max;
    pp.inv_T = (crpfb_real)1 / det->T_block;
    pp.cond2 = cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3;
    if (!own_f0) {
        uint32_t w[4];
        crpfb_rng_draw(&det->rng, cfg->seed, 0, ln->m0, 0, p, CRPFB_STREAM_INIT, w);
        shared_f0 = draw_f0(&pp, w[0]);
    }
    if (det->rng.generate == NULL && own_f0) { /* the common case, vectorised */
        for (j = 0; j < ln->count; j++) {
            uint32_t w[4];
            crpfb_real f0;
            crpfb__philox(k0, k1, ln->i0 + j * ln->di, ln->m0 + j * ln->dm, 0, c3, w);
            f0 = draw_f0(&pp, w[0]);
            f[j] = f0;
            c[j] = draw_c0(&pp, f0, w[1]);
        }
        return;
    }
    for (j = 0; j < ln->count; j++) {
        uint32_t w[4];
        crpfb_real f0;
        crpfb_rng_draw(&det->rng, cfg->seed, ln->i0 + j * ln->di, ln->m0 + j * ln->dm, 0, p,
                       CRPFB_STREAM_INIT, w);
        f0 = own_f0 ? draw_f0(&pp, w[0]) : shared_f0;
        f[j] = f0;
        c[j] = draw_c0(&pp, f0, w[1]);
    }
}
