/* config.c - the paper's configurations, validation, sizes. */
#include <math.h>

#include "core/internal.h"
#include "math/mathx.h"

/* Common to the paper's experiments (docs/spec.md §8): ts = 1/512 s, L = 32
 * (subinterval 1/16 s), M = 2000 one-particle filters, q = 5. */
static void config_common(crpfb_config *cfg)
{
    cfg->sample_rate = 512.0;
    cfg->samples_per_sub = 32;
    cfg->subs_per_block = 16;
    cfg->blocks = 1;
    cfg->filters = 2000;
    cfg->particles = 1;
    cfg->f_min = -80.0;
    cfg->f_max = 80.0;
    cfg->c_min = -120.0;
    cfg->c_max = 120.0;
    cfg->prior = CRPFB_PRIOR_COND2;
    cfg->sigma_v = 5.0;
    cfg->q = 5;
    cfg->seed = 1;
}

void crpfb_config_sim1(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg);
    cfg->subs_per_block = 8; /* T = 0.5 s */
    cfg->prior = CRPFB_PRIOR_COND1;
}

void crpfb_config_sim2(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg); /* T = 1 s, condition 2 */
}

void crpfb_config_sim3(crpfb_config *cfg)
{
    if (cfg == NULL)
        return;
    config_common(cfg);
    cfg->subs_per_block = 4; /* 4 blocks x 4 subintervals, T = 1 s */
    cfg->blocks = 4;
    cfg->f_min = -40.0;
    cfg->f_max = 40.0;
    cfg->c_min = -260.0;
    cfg->c_max = 260.0;
    cfg->prior = CRPFB_PRIOR_COND3;
}

void crpfb_config_default(crpfb_config *cfg)
{
    crpfb_config_sim2(cfg);
}

/* largest sizes the 32-bit indices and counters allow */
#define CRPFB__INDEX_MAX 0x7fffffffull
#define CRPFB__BLOCK_MAX 0x3fffffffull /* block p shares a counter word with the stream */


static int positive_real(double x)
{
    crpfb_real r = (crpfb_real)x;
    return r > 0 && crpfb__finite((double)r);
}

/*
 * What the real type must hold. The times ts, dT, T and 1/T must be finite
 * and positive in crpfb_real. The generator's normals are bounded
 * (|normal| <= sqrt(-2 ln 2^-24) < 5.77), so the states are too:
 *   |c_k| <= C = max|c_min|, |c_max| + K * 5.77 sigma_v,
 *   |f_k| <= F = max|f_min|, |f_max| + K dT C + K (dT/2) 5.77 sigma_v;
 * the phase of an atom inside a subinterval, at most F L ts + C (L ts)^2
 * turns, must stay below CRPFB__PHASE_MAX, where turns are still wrapped
 * exactly (and far from overflow).
 */
#ifdef CRPFB_DOUBLE
#define CRPFB__PHASE_MAX 281474976710656.0 /* 2^48 */
#else
#define CRPFB__PHASE_MAX 1048576.0         /* 2^20 */
#endif

static crpfb_status check_ranges(const crpfb_config *cfg)
{
    const double fs = cfg->sample_rate, L = cfg->samples_per_sub, K = cfg->subs_per_block;
    const double ts = 1.0 / fs, dT = L / fs, T = K * L / fs, vmax = 5.77 * cfg->sigma_v;
    double fa = fabs(cfg->f_min) > fabs(cfg->f_max) ? fabs(cfg->f_min) : fabs(cfg->f_max);
    double ca = fabs(cfg->c_min) > fabs(cfg->c_max) ? fabs(cfg->c_min) : fabs(cfg->c_max);
    double C, F, phase;
    if (!positive_real(ts) || !positive_real(dT) || !positive_real(T) || !positive_real(1.0 / T))
        return CRPFB_E_SAMPLE_RATE;
    C = ca + K * vmax;
    F = fa + K * dT * C + K * 0.5 * dT * vmax;
    phase = F * dT + C * dT * dT;
    if (!(phase <= CRPFB__PHASE_MAX)) /* (false for NaN or Inf too) */
        return CRPFB_E_PHASE_RANGE;
    return CRPFB_OK;
}

crpfb_status crpfb_config_check(const crpfb_config *cfg)
{
    uint64_t samples;
    if (cfg == NULL)
        return CRPFB_E_NULL;
    if (!crpfb__finite(cfg->sample_rate) || cfg->sample_rate <= 0.0)
        return CRPFB_E_SAMPLE_RATE;
    if (cfg->samples_per_sub == 0)
        return CRPFB_E_SAMPLES_PER_SUB;
    if (cfg->subs_per_block == 0)
        return CRPFB_E_SUBS_PER_BLOCK;
    if (cfg->blocks == 0)
        return CRPFB_E_BLOCKS;
    if (cfg->filters == 0)
        return CRPFB_E_FILTERS;
    if (cfg->particles == 0)
        return CRPFB_E_PARTICLES;
    if (!crpfb__finite(cfg->f_min) || !crpfb__finite(cfg->f_max) || cfg->f_min >= cfg->f_max)
        return CRPFB_E_FREQ_RANGE;
    if (cfg->prior < CRPFB_PRIOR_FULL || cfg->prior > CRPFB_PRIOR_COND3)
        return CRPFB_E_PRIOR;
    if (!crpfb__finite(cfg->c_min) || !crpfb__finite(cfg->c_max) || cfg->c_min > cfg->c_max)
        return CRPFB_E_CHIRP_RANGE;
    /* conditions 2 and 3 intersect [c_min, c_max] with a range around 0 */
    if ((cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3) &&
        (cfg->c_min > 0.0 || cfg->c_max < 0.0))
        return CRPFB_E_CHIRP_RANGE;
    if (!crpfb__finite(cfg->sigma_v) || cfg->sigma_v < 0.0)
        return CRPFB_E_SIGMA_V;
    if (cfg->particles > 1 && cfg->q == 0)
        return CRPFB_E_Q;
    samples = (uint64_t)cfg->samples_per_sub * cfg->subs_per_block; /* (each factor < 2^32) */
    if (samples > CRPFB__INDEX_MAX)
        return CRPFB_E_SIZE_OVERFLOW;
    samples *= cfg->blocks;
    if (2u * samples > CRPFB__INDEX_MAX || cfg->blocks > CRPFB__BLOCK_MAX ||
        (uint64_t)cfg->filters * cfg->blocks > CRPFB__INDEX_MAX ||
        (uint64_t)cfg->filters * cfg->particles > CRPFB__INDEX_MAX ||
        (uint64_t)cfg->particles * CRPFB__SCRATCH_ARRAYS * CRPFB_MAX_THREADS > CRPFB__INDEX_MAX)
        return CRPFB_E_SIZE_OVERFLOW;
    if (crpfb__workspace_carve(cfg, NULL, NULL) > (uint64_t)SIZE_MAX)
        return CRPFB_E_SIZE_OVERFLOW; /* a 32-bit size_t cannot hold the workspace */
    return check_ranges(cfg);
}

size_t crpfb_window_length(const crpfb_config *cfg)
{
    if (crpfb_config_check(cfg) != CRPFB_OK)
        return 0;
    return (size_t)cfg->samples_per_sub * cfg->subs_per_block * cfg->blocks;
}

size_t crpfb_workspace_size(const crpfb_config *cfg)
{
    if (crpfb_config_check(cfg) != CRPFB_OK)
        return 0;
    return (size_t)crpfb__workspace_carve(cfg, NULL, NULL);
}
