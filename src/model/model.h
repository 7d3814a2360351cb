/* model.h - the state-space model: the prior, the piecewise-LFM dynamics,
 * the front end, and the bounds they keep in the real type; not installed. */
#ifndef CRPFB_MODEL_H
#define CRPFB_MODEL_H

#include "core/internal.h"

/* Initial states of the lanes (prior.c). */
void crpfb__prior_draw(const crpfb_detector *det, uint32_t p, const crpfb__lanes *ln,
                       crpfb_real *f, crpfb_real *c);

/* Dynamics (dynamics.c). The normals of steps k = 4g+1 .. 4g+4 of the lanes
 * into v[0..3] (each count long, padded to CRPFB_LANES, sigma_v applied); one
 * step of every lane with normals v; or one step k >= 1 drawing its own
 * normals lane by lane (for filters whose lanes change between steps, and
 * for replaying one trajectory: the same numbers as the batched draw). */
void crpfb__normals4(const crpfb_detector *det, uint32_t p, uint32_t g, const crpfb__lanes *ln,
                     crpfb_real *const v[4]);
/* Half of a group: the normals of steps 4g+1+2h and 4g+2+2h (h = half), the
 * same numbers as crpfb__normals4's v[2h] and v[2h+1] (up to the kernel's
 * rounding), for one Box-Muller pair instead of two. */
void crpfb__normals2(const crpfb_detector *det, uint32_t p, uint32_t g, uint32_t half,
                     const crpfb__lanes *ln, crpfb_real *va, crpfb_real *vb);
void crpfb__step_with(const crpfb_detector *det, uint32_t count, const crpfb_real *v,
                      crpfb_real *f, crpfb_real *c);
/* The K states (f_k, c_k) of one-particle filter m of block p (dynamics.c). */
void crpfb__trajectory(const crpfb_detector *det, uint32_t p, uint32_t m, crpfb_real *f,
                       crpfb_real *c);
void crpfb__step_draw(const crpfb_detector *det, uint32_t p, uint32_t k, const crpfb__lanes *ln,
                      crpfb_real *f, crpfb_real *c);

/* Bounds (bounds.c). |c_k| <= *c_abs and |f_k| <= *f_abs for every
 * trajectory of cfg; x within the real type's range with a margin (false
 * for NaN); and the check that the model's quantities hold in the real type
 * (CRPFB_E_SAMPLE_RATE, CRPFB_E_PHASE_RANGE or CRPFB_E_REAL_RANGE). */
void crpfb__state_bounds(const crpfb_config *cfg, double *c_abs, double *f_abs);
int crpfb__real_holds(double x);
crpfb_status crpfb__model_check(const crpfb_config *cfg);

/* The front end (front_end.c): n complex samples z into out. */
int crpfb__front_end_active(const crpfb_config *cfg);
void crpfb__front_end(double shape, const crpfb_real *z, size_t n, crpfb_real *out);
/* The adaptive front end (CRPFB_FRONT_END_ANY_SHAPE builds only): the shape
 * of circular CGG noise (real_input: of a real variate times a phasor) that
 * best explains the window, in [0.5, 1], with key[i] = log |z_i|^2
 * (-HUGE_VAL for a zero); then each sample's phase times q^(2 shape - 1), q
 * the Rayleigh (real_input: half-normal) quantile of its amplitude's rank
 * (order: n indices of scratch), scaled to unit mean power. */
double crpfb__front_end_shape_estimate(const crpfb_real *z, size_t n, int real_input,
                                       double *key);
void crpfb__front_end_ranked(double shape, const crpfb_real *z, size_t n, int real_input,
                             const double *key, uint32_t *order, crpfb_real *out);
/* 1 when no |z|^2 of the window (key: log |z|^2, as the estimate leaves it)
 * is beyond what Gaussian noise of that power gives (front_end.known_power) */
int crpfb__front_end_gaussian_peak(const double *key, size_t n, int real_input, double power);
/* 1 when the window's power per sample agrees with the told one within
 * what Gaussian noise of n samples gives (front_end.known_power) */
int crpfb__front_end_power_agrees(double window_power, size_t n, int real_input, double power);

/* The whitening stage (whiten.c). The biased autocorrelation r[0..p]
 * (complex, 2(p+1) doubles) of n samples; the prediction-error filter of r
 * by Levinson-Durbin into a[0..2p+1] (a_0 = 1; tmp: 2(p+1) doubles),
 * returning the order reached and *gain = sqrt(E_0 / E_order); a window
 * learned into det's background; the learned filter. */
void crpfb__autocorr(const crpfb_real *z, size_t n, uint32_t p, double *r);
uint32_t crpfb__levinson(const double *r, uint32_t p, double *a, double *tmp, double *gain);
void crpfb__whiten_learn(crpfb_detector *det, const crpfb_real *z, size_t n);
void crpfb__whiten_filter_of(const crpfb_detector *det, double *a, uint32_t *order,
                             double *gain);
void crpfb__whiten_lines_of(const crpfb_detector *det, double *w, uint32_t *count);

/* Lines (lines.c): the periodogram |sum z[k] e^{-jwk}|^2 / n; the lines of
 * window z (at most max, rad/sample into w) where the PEF a[0..order]
 * notches; z without lines w[0..count-1] (each's least-squares fit) into out
 * (out may be z). */
double crpfb__periodogram(const crpfb_real *z, size_t n, double w);
uint32_t crpfb__lines_find(const crpfb_real *z, size_t n, const double *a, uint32_t order,
                           double *w, uint32_t max);
void crpfb__lines_remove(const crpfb_real *z, size_t n, const double *w, uint32_t count,
                         crpfb_real *out);

#endif /* CRPFB_MODEL_H */
