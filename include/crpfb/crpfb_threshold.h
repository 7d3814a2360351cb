/*
 * crpfb_threshold.h - detection thresholds V_T for a false-alarm
 * probability: the empirical order statistic of noise-only metrics, and a
 * table of thresholds precomputed for the paper's configurations.
 */
#ifndef CRPFB_THRESHOLD_H
#define CRPFB_THRESHOLD_H

#include "crpfb_types.h"
#include "crpfb_detector.h"
#include "crpfb_gev.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- empirical threshold ------------------------------------------------- */

/*
 * Rank rule. With k = floor(n * pfa), computed exactly in integers (pfa is
 * a binary fraction m 2^-s, and n m is formed in 128 bits), the threshold
 * is the order statistic of rank r = n - k (1-based, ascending), x_(n-k): at
 * most k of the n metrics exceed it (exactly k without ties), so the
 * empirical false alarm rate of "Psi > V_T" is k / n <= pfa. This is the
 * inverse of the empirical distribution function, x_(ceil(n (1 - pfa))).
 * It needs k >= 1.
 *
 * One tolerance: an exact n * pfa below an integer by at most 2^-52 n pfa
 * (the relative rounding of a decimal pfa to a double) and at most 2^-10
 * counts as that integer: 1e-6 is stored as 0.99999999999999995e-6, and
 * 10^6 * 1e-6 gives k = 1, 100 * 0.29 gives 29. Only then does k / n exceed
 * the double pfa, by less than 2^-52 pfa and less than 2^-10 / n: k / n <=
 * pfa holds for the decimal pfa, for any n (n * pfa up to 2^64).
 *
 * crpfb_threshold_rank returns r (0 when k < 1 or the arguments are bad).
 */
size_t crpfb_threshold_rank(size_t n, double pfa);

/*
 * Empirical threshold of the n metrics x for pfa, by selection in x (which
 * is reordered: partitioned around the result): introselect, that is
 * quickselect with a median-of-three pivot, O(n) expected, falling back to
 * a heap selection (O(n log n) worst case) when the partitions stop
 * shrinking. No heap, no recursion.
 * Errors: CRPFB_E_NULL, CRPFB_E_PFA (pfa not in (0, 1)),
 * CRPFB_E_TOO_FEW (n * pfa < 1: no sample can exceed the threshold),
 * CRPFB_E_NONFINITE_DATA (a metric is NaN or infinite; x is then unchanged).
 */
crpfb_status crpfb_threshold_empirical(crpfb_real *x, size_t n, double pfa, crpfb_real *out);

/* ---- tail threshold ----------------------------------------------------- */

/* Share of the largest metrics crpfb_threshold_tail models by default. */
#define CRPFB_TAIL_FRACTION 0.05
/* Fewest exceedances it fits. */
#define CRPFB_TAIL_MIN 10u

/*
 * Threshold for pfa from the upper tail of the n metrics x: peaks over the
 * order statistic u = x_(n-k), k = floor(n * frac) (at least
 * CRPFB_TAIL_MIN), with an exponential tail (a generalised Pareto of
 * shape 0) whose scale is the mean excess over u:
 *
 *     V_T = u + mean(x_i - u | x_i > u) * ln((k / n) / pfa).
 *
 * Why: the maximum of a bank of correlated chi-square-like costs has a tail
 * heavier than the GEV fitted to the bulk of the metrics says (the bulk gives
 * xi < 0), so the GEV quantile is low and the realised false-alarm rate
 * 1.9 x pfa at 1e-3 on sim2 from 1,500 windows; the exponential tail over the
 * top 5 % delivers 0.95 x (docs/results/beyond/calibration.md). For
 * pfa >= k / n the empirical threshold (crpfb_threshold_empirical) is given.
 * frac == 0 means CRPFB_TAIL_FRACTION. x is reordered (partitioned).
 * Any pfa in (0, 1) works, down to the smallest subnormal: the logarithm
 * is formed as ln(k / n) - ln(pfa). Equal top metrics (no excess) give u.
 * Errors: CRPFB_E_NULL, CRPFB_E_PFA, CRPFB_E_ARGUMENT (frac not in
 * [0, 1)), CRPFB_E_TOO_FEW (fewer than CRPFB_TAIL_MIN exceedances, or
 * n * pfa < 1 when pfa >= k / n), CRPFB_E_NONFINITE_DATA (x unchanged),
 * CRPFB_E_THRESHOLD_RANGE (V_T exceeds the largest crpfb_real; *out
 * unchanged, x reordered).
 */
crpfb_status crpfb_threshold_tail(crpfb_real *x, size_t n, double pfa, double frac,
                                  crpfb_real *out);

/* ---- precomputed table ------------------------------------------------------ */

#define CRPFB_TABLE_MAX_PFA 8
#define CRPFB_TABLE_CHECK 8

/*
 * One precomputed entry: the detector configuration, the noise it was run
 * on (crpfb_noise_cgg with noise_seed, windows first_window ...
 * first_window + windows - 1), the GEV fit to the metrics of the first
 * gev_windows of them and the thresholds. Thresholds are crpfb_real values
 * of the generating build (real_size == sizeof(float) for the committed
 * table); emp[i] is NaN where windows * pfa[i] < 100.
 * check[] holds the metrics of the first n_check windows: a test recomputes
 * them to detect a table made by a different detector kernel.
 */
typedef struct crpfb_threshold_entry {
    const char *name;         /* "sim2/cgg0.5", ... */
    crpfb_config cfg;
    double noise_shape;       /* 1: complex Gaussian; CRPFB_NOISE_MIX: crpfb_noise_cgg_mix */
    uint64_t noise_seed;
    uint64_t first_window;
    uint32_t windows;         /* noise-only windows run */
    uint32_t gev_windows;     /* metrics the GEV was fitted to (the first ones) */
    uint32_t real_size;       /* sizeof(crpfb_real) of the generating build */
    float mu, sigma, xi;      /* the GEV fit */
    double nll;
    double cov[3][3];         /* its covariance (mu, sigma, xi) */
    uint32_t n_pfa;
    double pfa[CRPFB_TABLE_MAX_PFA];
    float gev[CRPFB_TABLE_MAX_PFA]; /* GEV thresholds */
    float emp[CRPFB_TABLE_MAX_PFA]; /* empirical thresholds (NaN: not enough windows) */
    uint32_t n_check;
    float check[CRPFB_TABLE_CHECK];
} crpfb_threshold_entry;

/* The committed table (src/threshold_table.c). */
size_t crpfb_threshold_table_size(void);
const crpfb_threshold_entry *crpfb_threshold_table_entry(size_t i); /* NULL past the end */

/*
 * The entry made for exactly this configuration (every field of cfg equal)
 * and noise shape by a build of this build's real type (real_size ==
 * sizeof(crpfb_real)): the metrics, hence the thresholds, of a float and a
 * double build differ in their last bits, so the double build finds none of
 * the committed (float) entries and calibrates instead. Errors:
 * CRPFB_E_NULL, CRPFB_E_NO_TABLE_ENTRY.
 */
crpfb_status crpfb_threshold_find(const crpfb_config *cfg, double noise_shape,
                                  const crpfb_threshold_entry **out);

/* The entry's GEV as a crpfb_gev (with its covariance, so that
 * crpfb_gev_threshold_se works). Errors: CRPFB_E_NULL. */
crpfb_status crpfb_threshold_entry_gev(const crpfb_threshold_entry *e, crpfb_gev *out);

enum {
    CRPFB_THRESHOLD_GEV = 0,      /* from the GEV fit, any pfa in (0, 1) */
    CRPFB_THRESHOLD_EMPIRICAL = 1, /* tabulated pfa values only */
    /* what the tools use: the paper's GEV for configurations without the
     * adaptive front end; with it, the empirical value where the entry has
     * one (windows x pfa >= 100), else the GEV's (the fit to all metrics puts
     * its 1e-3 threshold a little low: realised rates 1.1-1.4 x nominal) */
    CRPFB_THRESHOLD_AUTO = 2
};

/*
 * Threshold for cfg under noise of this shape at pfa, by method
 * CRPFB_THRESHOLD_GEV (the tabulated value when pfa is tabulated, else
 * crpfb_gev_threshold of the entry's fit), CRPFB_THRESHOLD_EMPIRICAL, or
 * CRPFB_THRESHOLD_AUTO (what the tools use: see above).
 * For a configuration with the adaptive front end (front_end.adaptive, made
 * for noise nobody described) noise_shape is not used: the answer is its
 * entry made on the shape family (noise_shape CRPFB_NOISE_MIX,
 * crpfb_noise_cgg_mix; docs/noise.md). With front_end.known_power the
 * same entry, when front_end.h0_mean and h0_sd are that entry's GEV mean
 * and sd (crpfb_gev_moments, within 1e-6; the best presets carry them):
 * the windows that go linear are mapped onto it (crpfb_front_end_options);
 * other moments, or none, CRPFB_E_NO_TABLE_ENTRY.
 * Errors: CRPFB_E_NULL, CRPFB_E_ARGUMENT (method), CRPFB_E_PFA,
 * CRPFB_E_NO_TABLE_ENTRY (no entry for cfg, shape and this build's real
 * type -- crpfb_threshold_find --, or no empirical value for this pfa),
 * CRPFB_E_THRESHOLD_RANGE (the GEV quantile at this pfa is not finite in
 * crpfb_real; *out unchanged). Every CRPFB_OK comes with a finite *out.
 */
crpfb_status crpfb_threshold_lookup(const crpfb_config *cfg, double noise_shape, double pfa,
                                    int method, crpfb_real *out);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_THRESHOLD_H */
