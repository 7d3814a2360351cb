/* calibrate.c - metrics of noise-only windows, GEV fit and thresholds
 * (see crpfb_calibrate.h). */
#include <math.h>

#include "crpfb/crpfb_calibrate.h"
#include "crpfb/crpfb_threshold.h"

crpfb_status crpfb_noise_cgg_source(void *ctx, uint64_t window, crpfb_real *z, size_t n)
{
    const crpfb_cgg_noise *c = (const crpfb_cgg_noise *)ctx;
    if (c == NULL) return CRPFB_E_NULL;
    return c->shape == CRPFB_NOISE_MIX ? crpfb_noise_cgg_mix(c->seed, window, z, n)
                                       : crpfb_noise_cgg(c->seed, window, c->shape, z, n);
}

crpfb_status crpfb_noise_gaussian_source(void *ctx, uint64_t window, crpfb_real *z, size_t n)
{
    const uint64_t *seed = (const uint64_t *)ctx;
    if (seed == NULL) return CRPFB_E_NULL;
    return crpfb_noise_gaussian(*seed, window, z, n);
}

size_t crpfb_calibrate_work_bytes(size_t n)
{
    size_t a = crpfb_gev_fit_work_bytes(n), b;
    if (a == 0 || n > (size_t)-1 / sizeof(crpfb_real) - sizeof(double)) return 0;
    b = n * sizeof(crpfb_real) + sizeof(double); /* the copy, with room to align it */
    return a > b ? a : b;
}

crpfb_status crpfb_calibrate(crpfb_detector *det, const crpfb_calibration *cal,
                             crpfb_real *window, size_t window_len, crpfb_real *metrics,
                             void *work, size_t work_bytes, crpfb_gev *gev,
                             crpfb_real *gev_thr, crpfb_real *emp_thr)
{
    size_t n, i, nfit, need;
    crpfb_status st, fit_st = CRPFB_OK, range_st = CRPFB_OK;
    crpfb_real *copy;

    if (det == NULL || cal == NULL || window == NULL || metrics == NULL || cal->noise == NULL)
        return CRPFB_E_NULL;
    n = cal->windows;
    if (n == 0) return CRPFB_E_ARGUMENT;
    if (cal->n_pfa > 0 && cal->pfa == NULL) return CRPFB_E_ARGUMENT;
    for (i = 0; i < cal->n_pfa; i++)
        if (!(cal->pfa[i] > 0.0 && cal->pfa[i] < 1.0)) return CRPFB_E_PFA;
    if (!(cal->tail_fraction >= 0.0 && cal->tail_fraction < 1.0)) return CRPFB_E_ARGUMENT;
    nfit = cal->gev_windows == 0 || cal->gev_windows > n ? n : cal->gev_windows;
    if (gev != NULL && nfit < CRPFB_GEV_MIN_SAMPLES) return CRPFB_E_TOO_FEW;
    need = crpfb_calibrate_work_bytes(n);
    if ((gev != NULL || emp_thr != NULL || cal->tail_thr != NULL) &&
        (work == NULL || need == 0 || work_bytes < need))
        return CRPFB_E_WORK_SMALL;

    for (i = 0; i < n; i++) {
        crpfb_result res;
        if (cal->noise(cal->noise_ctx, cal->first_window + (uint64_t)i, window, window_len) !=
            CRPFB_OK)
            return CRPFB_E_CALLBACK;
        st = crpfb_process(det, window, window_len, &res);
        if (st != CRPFB_OK) return st;
        metrics[i] = (crpfb_real)res.metric;
        if (cal->progress != NULL &&
            ((cal->progress_every != 0 && (i + 1) % cal->progress_every == 0) || i + 1 == n))
            if (cal->progress(cal->progress_ctx, i + 1, n) != 0) return CRPFB_E_CALLBACK;
    }

    if (gev != NULL) {
        fit_st = crpfb_gev_fit(metrics, nfit, work, work_bytes, gev);
        if (fit_st != CRPFB_OK && fit_st != CRPFB_E_GEV_NO_CONVERGENCE) return fit_st;
        if (gev_thr != NULL)
            for (i = 0; i < cal->n_pfa; i++) {
                st = crpfb_gev_threshold(gev, cal->pfa[i], &gev_thr[i]);
                if (st != CRPFB_OK) return st;
                if (!(gev_thr[i] - gev_thr[i] == 0)) { /* overflowed: said by status */
                    gev_thr[i] = (crpfb_real)NAN;
                    range_st = CRPFB_E_THRESHOLD_RANGE;
                }
            }
    }

    if (emp_thr != NULL || cal->tail_thr != NULL) {
        /* selections on a copy, so that metrics stays in window order; the
         * fit's scratch is free again. The value of an order statistic, and
         * of the tail threshold, does not depend on the order the previous
         * selections left. */
        uintptr_t addr = ((uintptr_t)work + (sizeof(double) - 1u)) & ~(uintptr_t)(sizeof(double) - 1u);
        copy = (crpfb_real *)addr;
        for (i = 0; i < n; i++) copy[i] = metrics[i];
        for (i = 0; emp_thr != NULL && i < cal->n_pfa; i++) {
            st = crpfb_threshold_empirical(copy, n, cal->pfa[i], &emp_thr[i]);
            if (st == CRPFB_E_TOO_FEW)
                emp_thr[i] = (crpfb_real)NAN;
            else if (st != CRPFB_OK)
                return st;
        }
        for (i = 0; cal->tail_thr != NULL && i < cal->n_pfa; i++) {
            st = crpfb_threshold_tail(copy, n, cal->pfa[i], cal->tail_fraction, &cal->tail_thr[i]);
            if (st == CRPFB_E_TOO_FEW) {
                cal->tail_thr[i] = (crpfb_real)NAN;
            } else if (st == CRPFB_E_THRESHOLD_RANGE) {
                cal->tail_thr[i] = (crpfb_real)NAN;
                range_st = st;
            } else if (st != CRPFB_OK) {
                return st;
            }
        }
    }
    return range_st != CRPFB_OK ? range_st : fit_st;
}
