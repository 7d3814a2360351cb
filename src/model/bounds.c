/*
 * bounds.c - what the real type must hold for the model.
 *
 * The times ts, dT, T and 1/T must be finite and positive in crpfb_real (T
 * at least the smallest normal, so that the prior's 1/T computed in
 * crpfb_real is finite too). The generator's normals are bounded
 * (CRPFB__NORMAL_MAX), so the states are too:
 *   |c_k| <= C = max(|c_min|, |c_max|) + K V,  V = CRPFB__NORMAL_MAX sigma_v,
 *   |f_k| <= F = max(|f_min|, |f_max|) + K dT C + K (dT/2) V;
 * the phase of an atom inside a subinterval, at most F L ts + C (L ts)^2
 * turns, must stay below CRPFB__PHASE_MAX, where turns are still wrapped
 * exactly (and far from overflow).
 */
#include <math.h>

#include "core/limits.h"
#include "model/model.h"

static int positive_real(double x)
{
    crpfb_real r = (crpfb_real)x;
    return r > 0 && r <= CRPFB__REAL_MAX;
}

int crpfb__real_holds(double x)
{
    return x <= CRPFB__REAL_BIG;
}

void crpfb__state_bounds(const crpfb_config *cfg, double *c_abs, double *f_abs)
{
    const double L = cfg->samples_per_sub, K = cfg->subs_per_block;
    const double dT = L / cfg->sample_rate, vmax = CRPFB__NORMAL_MAX * cfg->sigma_v;
    double fa = fabs(cfg->f_min) > fabs(cfg->f_max) ? fabs(cfg->f_min) : fabs(cfg->f_max);
    double ca = fabs(cfg->c_min) > fabs(cfg->c_max) ? fabs(cfg->c_min) : fabs(cfg->c_max);
    *c_abs = ca + K * vmax;
    *f_abs = fa + K * dT * *c_abs + K * 0.5 * dT * vmax;
}

/*
 * Every other quantity the bank computes in crpfb_real is bounded by one of
 * these (prior.c, dynamics.c, the LFM kernel, the track): the ends of the
 * ranges and their widths (f0 = f_min + (f_max - f_min) u, the same for
 * c0); (f_max - f_min) / T (the chirp limits of conditions 2 and 3);
 * sigma_v times the largest normal; the state's excursion over K steps (C,
 * F) and dT C; dT^2 (tau^2 in the kernel's anchors). Energies and costs are
 * bounded by CRPFB_SAMPLE_MAX.
 */
crpfb_status crpfb__model_check(const crpfb_config *cfg)
{
    const double fs = cfg->sample_rate, L = cfg->samples_per_sub, K = cfg->subs_per_block;
    const double ts = 1.0 / fs, dT = L / fs, T = K * L / fs, V = CRPFB__NORMAL_MAX * cfg->sigma_v;
    const double fa = fabs(cfg->f_min) > fabs(cfg->f_max) ? fabs(cfg->f_min) : fabs(cfg->f_max);
    const double ca = fabs(cfg->c_min) > fabs(cfg->c_max) ? fabs(cfg->c_min) : fabs(cfg->c_max);
    const double fspan = cfg->f_max - cfg->f_min, cspan = cfg->c_max - cfg->c_min;
    const int cond23 = cfg->prior == CRPFB_PRIOR_COND2 || cfg->prior == CRPFB_PRIOR_COND3;
    double C, F, phase;
    if (!positive_real(ts) || !positive_real(dT) || !positive_real(T) ||
        !positive_real(1.0 / T) || !(T >= CRPFB__REAL_TINY))
        return CRPFB_E_SAMPLE_RATE;
    crpfb__state_bounds(cfg, &C, &F);
    phase = F * dT + C * dT * dT;
    if (!(phase <= CRPFB__PHASE_MAX)) /* (false for NaN or Inf too) */
        return CRPFB_E_PHASE_RANGE;
    if (!(crpfb__real_holds(fa) && crpfb__real_holds(ca) && crpfb__real_holds(fspan) &&
          crpfb__real_holds(cspan) && (!cond23 || crpfb__real_holds(fspan / T)) &&
          crpfb__real_holds(V) && crpfb__real_holds(C) && crpfb__real_holds(dT * C) &&
          crpfb__real_holds(F) && crpfb__real_holds(dT * dT)))
        return CRPFB_E_REAL_RANGE;
    return CRPFB_OK;
}
