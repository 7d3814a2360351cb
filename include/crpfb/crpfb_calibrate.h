/*
 * crpfb_calibrate.h - thresholds from noise-only windows: run a configured
 * detector on n windows drawn by a noise source, collect the metrics Psi,
 * fit a GEV and give the GEV and empirical thresholds for a list of false
 * alarm probabilities (docs/spec.md §6). No heap: the caller gives the window
 * buffer, the metric buffer and the scratch.
 */
#ifndef CRPFB_CALIBRATE_H
#define CRPFB_CALIBRATE_H

#include "crpfb_types.h"
#include "crpfb_detector.h"
#include "crpfb_gev.h"
#include "crpfb_noise.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Noise source: fill z with n interleaved complex samples of noise-only
 * window number `window`. Any status other than CRPFB_OK stops the
 * calibration with CRPFB_E_CALLBACK. */
typedef crpfb_status (*crpfb_noise_fn)(void *ctx, uint64_t window, crpfb_real *z, size_t n);

/* Progress: called after every progress_every windows and after the last
 * (done == total); a nonzero return stops the calibration with
 * CRPFB_E_CALLBACK. */
typedef int (*crpfb_progress_fn)(void *ctx, size_t done, size_t total);

/* Built-in noise sources. ctx points to a crpfb_cgg_noise: window w is
 * crpfb_noise_cgg(seed, w, shape, z, n); shape 1 is the complex Gaussian,
 * CRPFB_NOISE_MIX (0) the shape family of crpfb_noise_cgg_mix. */
typedef struct crpfb_cgg_noise {
    uint64_t seed;
    double shape;
} crpfb_cgg_noise;

crpfb_status crpfb_noise_cgg_source(void *ctx, uint64_t window, crpfb_real *z, size_t n);
/* complex Gaussian; ctx points to a uint64_t seed */
crpfb_status crpfb_noise_gaussian_source(void *ctx, uint64_t window, crpfb_real *z, size_t n);

typedef struct crpfb_calibration {
    crpfb_noise_fn noise;         /* required */
    void *noise_ctx;
    uint64_t first_window;        /* window number of the first window */
    size_t windows;               /* n: windows to run (>= CRPFB_GEV_MIN_SAMPLES) */
    size_t gev_windows;           /* fit the GEV to the first gev_windows metrics (0: all n) */
    const double *pfa;            /* n_pfa false-alarm probabilities in (0, 1) */
    size_t n_pfa;
    crpfb_progress_fn progress;   /* may be NULL */
    void *progress_ctx;
    size_t progress_every;        /* 0: only at the end */
    /* The thresholds to use: n_pfa values that deliver the false-alarm rate
     * asked for (crpfb_threshold_tail of all n metrics, an exponential tail
     * over their top tail_fraction; realised rate 0.95 x pfa at 1e-3 from
     * 1,500 sim2 windows where the GEV gives 1.9 x). May be NULL. */
    crpfb_real *tail_thr;
    double tail_fraction;         /* 0: CRPFB_TAIL_FRACTION */
} crpfb_calibration;

/* Scratch bytes for crpfb_calibrate with n windows (the GEV fit's, which
 * also holds a copy of the metrics for the selections). */
size_t crpfb_calibrate_work_bytes(size_t n);

/*
 * Run det (initialised by crpfb_init; its threshold is not used) on windows
 * first_window .. first_window + n - 1 of the noise source.
 *
 *   window    buffer of crpfb_window_length(&cfg) complex samples
 *             (2 * window_len reals), for the noise
 *   metrics   n reals: Psi of window i at metrics[i], in order
 *   work      crpfb_calibrate_work_bytes(n) bytes of scratch
 *   gev       the fit (may be NULL to skip the fit; gev_thr is then unused)
 *   gev_thr   n_pfa GEV thresholds (may be NULL)
 *   emp_thr   n_pfa empirical thresholds of all n metrics
 *             (crpfb_threshold_empirical; NaN where n * pfa < 1) (may be NULL)
 *   cal->tail_thr  n_pfa tail thresholds (crpfb_threshold_tail; NaN where it
 *             has too few metrics) (may be NULL)
 *
 * No buffer may alias another or the detector's workspace. The run is
 * deterministic: the same inputs give the same bits, for any thread count
 * of the detector. Windows are processed one after the other with the
 * detector's own thread setting (crpfb_set_threads; one thread after
 * crpfb_init).
 *
 * Errors: CRPFB_E_NULL, CRPFB_E_ARGUMENT (n == 0, or n_pfa > 0 with pfa
 * NULL, or tail_fraction not in [0, 1)), CRPFB_E_TOO_FEW (a fit asked for with fewer than
 * CRPFB_GEV_MIN_SAMPLES metrics), CRPFB_E_PFA (a pfa not in
 * (0, 1)), CRPFB_E_WORK_SMALL, CRPFB_E_CALLBACK (the noise failed or
 * the progress callback asked to stop; metrics holds the windows done), any
 * status of crpfb_process (CRPFB_E_WINDOW_LENGTH when window_len is not
 * the detector's window length), and the status of crpfb_gev_fit (with
 * CRPFB_E_GEV_NO_CONVERGENCE every output is still filled, from the best
 * estimate, flagged by gev->converged == 0), CRPFB_E_THRESHOLD_RANGE (a
 * GEV or tail threshold at some pfa is not finite in crpfb_real: that one
 * is NaN, every other output is filled). A CRPFB_OK never comes with a NaN
 * threshold except the documented too-few ones.
 */
crpfb_status crpfb_calibrate(crpfb_detector *det, const crpfb_calibration *cal,
                             crpfb_real *window, size_t window_len, crpfb_real *metrics,
                             void *work, size_t work_bytes, crpfb_gev *gev,
                             crpfb_real *gev_thr, crpfb_real *emp_thr);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_CALIBRATE_H */
