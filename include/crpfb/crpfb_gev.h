/*
 * crpfb_gev.h - generalized extreme value (GEV) distribution: cdf, pdf,
 * negative log-likelihood, threshold (quantile) and maximum-likelihood fit
 * (docs/spec.md §6).
 *
 * Parameters: location mu (paper rho), scale sigma > 0 (paper eta), shape xi
 * (paper kappa), support 1 + xi (x - mu) / sigma > 0:
 *
 *     G(x) = exp(-[1 + xi (x - mu) / sigma]^(-1/xi)),
 *     xi -> 0 (Gumbel): exp(-exp(-(x - mu) / sigma)).
 *
 * Sign conventions: MATLAB gevfit's k = xi; scipy's genextreme c = -xi.
 *
 * Numerics: everything is evaluated in double, also in the float build, with
 * y = log1p(xi z) / xi (z = (x - mu) / sigma; y = z for xi == 0), which is
 * exact to rounding for every xi, so there is no switch to the Gumbel form
 * and no loss of accuracy near xi = 0. No heap; the fit takes caller scratch.
 */
#ifndef CRPFB_GEV_H
#define CRPFB_GEV_H

#include "crpfb_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Fewest samples crpfb_gev_fit accepts. */
#define CRPFB_GEV_MIN_SAMPLES 10u

/* Iteration limit of the fit. */
#define CRPFB_GEV_MAX_ITER 200u

/* How the fit was started (crpfb_gev.start). */
enum {
    CRPFB_GEV_START_LMOMENTS = 0, /* Hosking's L-moment estimate */
    CRPFB_GEV_START_GUMBEL = 1    /* Gumbel moment estimate (xi = 0) */
};

/*
 * A GEV distribution. Only mu, sigma and xi are needed by the cdf, pdf,
 * nll and threshold functions (set them and zero the rest to use your own
 * parameters); crpfb_gev_fit fills every field.
 */
typedef struct crpfb_gev {
    crpfb_real mu, sigma, xi;
    double nll;             /* negative log-likelihood at the estimate (fit) */
    double se_mu, se_sigma, se_xi; /* observed-information standard errors, NaN if unavailable */
    double cov[3][3];       /* inverse observed information of (mu, sigma, xi) */
    int32_t cov_ok;         /* 1 when cov and the standard errors are valid */
    int32_t converged;      /* 1 when the fit converged; 0: best estimate so far */
    int32_t start;          /* CRPFB_GEV_START_* */
    uint32_t iterations;    /* Newton iterations used */
    uint32_t n;             /* samples fitted */
} crpfb_gev;

/*
 * Distribution function G(x). Outside the support G is 0 (below the lower
 * end, xi > 0) or 1 (above the upper end, xi < 0), status CRPFB_OK.
 * Errors: CRPFB_E_NULL, CRPFB_E_GEV_PARAM (sigma <= 0 or a parameter not
 * finite), CRPFB_E_NONFINITE_DATA (x not finite).
 */
crpfb_status crpfb_gev_cdf(const crpfb_gev *g, crpfb_real x, crpfb_real *out);

/*
 * Density g(x). Outside the support *out = 0 and the status is
 * CRPFB_E_GEV_SUPPORT (informative, not an error of the arguments).
 * Other errors as crpfb_gev_cdf.
 */
crpfb_status crpfb_gev_pdf(const crpfb_gev *g, crpfb_real x, crpfb_real *out);

/*
 * Negative log-likelihood of the n samples x (n >= 1), summed in double.
 * A sample outside the support gives *out = +inf and CRPFB_E_GEV_SUPPORT.
 * Errors: CRPFB_E_NULL, CRPFB_E_ARGUMENT (n == 0), CRPFB_E_GEV_PARAM,
 * CRPFB_E_NONFINITE_DATA.
 */
crpfb_status crpfb_gev_nll(const crpfb_gev *g, const crpfb_real *x, size_t n, crpfb_real *out);

/*
 * Threshold V_T = G^-1(1 - pfa), the value exceeded with probability pfa:
 *
 *     y = -log1p(-pfa),  V_T = mu + sigma * expm1(-xi ln y) / xi   (xi != 0)
 *                        V_T = mu - sigma ln y                       (xi == 0)
 *
 * accurate to a few ulp of double for every xi (including |xi| ~ 1e-12)
 * and pfa down to the smallest double, then rounded to crpfb_real (which
 * may overflow to +inf for large xi and tiny pfa).
 * Errors: CRPFB_E_NULL, CRPFB_E_GEV_PARAM, CRPFB_E_PFA (pfa not in (0, 1)).
 */
crpfb_status crpfb_gev_threshold(const crpfb_gev *g, double pfa, crpfb_real *out);

/*
 * Mean and standard deviation of the GEV, with g_k = Gamma(1 - k xi):
 *
 *     mean = mu + sigma (g_1 - 1) / xi,  sd = sigma sqrt(g_2 - g_1^2) / |xi|
 *
 * (the Gumbel's mu + 0.5772 sigma and sigma pi / sqrt 6 for |xi| < 1e-6).
 * Errors: CRPFB_E_NULL, CRPFB_E_GEV_PARAM (also xi >= 1/2: no finite sd).
 */
crpfb_status crpfb_gev_moments(const crpfb_gev *g, double *mean, double *sd);

/*
 * Delta-method standard error of crpfb_gev_threshold (Coles 2001, 3.3.3):
 * se^2 = grad(V)^T cov grad(V), grad(V) = (1, dV/dsigma, dV/dxi), evaluated
 * without cancellation near xi = 0. Needs g->cov_ok (a converged fit).
 * Errors: CRPFB_E_NULL, CRPFB_E_GEV_PARAM (bad parameters or no valid
 * covariance), CRPFB_E_PFA.
 */
crpfb_status crpfb_gev_threshold_se(const crpfb_gev *g, double pfa, double *se);

/* Bytes of scratch crpfb_gev_fit needs for n samples (any alignment):
 * (n + 1) * sizeof(double); 0 if that overflows size_t. */
size_t crpfb_gev_fit_work_bytes(size_t n);

/*
 * Maximum-likelihood fit of a GEV to the n samples x.
 *
 * Method: the samples are copied to the scratch in double, divided by the
 * power of two 2^e just above max |x| (exact; the mean and variance of
 * samples near DBL_MAX cannot overflow, nor those near DBL_MIN underflow),
 * and standardised (mean 0, sd 1); start from Hosking's L-moment estimate (Hosking, Wallis
 * and Wood 1985) when it puts every sample inside the support and has
 * |xi| < 1, else from the Gumbel moment estimate (sigma = sqrt(6) s / pi,
 * mu = mean - 0.5772 sigma, xi = 0); then damped Newton (Levenberg-
 * Marquardt) on (mu, ln sigma, xi) with the analytic gradient and Hessian.
 * Steps leaving the support, or reaching xi <= -1 where the likelihood is
 * unbounded, are rejected. Converged when the Newton decrement
 * g^T H^-1 g falls below 1e-20 n (the parameters are then at the optimum
 * to about 1e-10 relative), or below 1e-12 n and no longer shrinking (the
 * rounding floor of the gradient). Near the optimum, where f cannot resolve
 * the predicted decrease, the undamped Newton step is taken unless f rises
 * by more than 1e-12 (|f| + n). Standard errors: inverse of the observed
 * information (the analytic Hessian at the estimate), mapped to
 * (mu, sigma, xi).
 *
 * x is not modified. work/work_bytes: scratch of crpfb_gev_fit_work_bytes(n)
 * bytes, not aliasing x or out.
 *
 * Errors: CRPFB_E_NULL (x or out NULL), CRPFB_E_TOO_FEW
 * (n < CRPFB_GEV_MIN_SAMPLES), CRPFB_E_WORK_SMALL (work NULL or too
 * small), CRPFB_E_NONFINITE_DATA (a sample not finite),
 * CRPFB_E_GEV_DEGENERATE (all samples equal, or a fitted mu or sigma that
 * crpfb_real cannot represent: a spread so small that sigma rounds to 0, or
 * samples so large that mu or sigma exceed the largest real). cov_ok is 0
 * when the covariance overflows (samples near DBL_MAX). xi may round to exactly -1 in the
 * float build although the fit keeps xi > -1 in double. CRPFB_E_GEV_NO_CONVERGENCE:
 * the iteration limit was reached or no step could improve the likelihood;
 * *out then holds the best estimate found with converged = 0 (its standard
 * errors, when cov_ok, are those of that point). On the other errors *out
 * is left as it was.
 */
crpfb_status crpfb_gev_fit(const crpfb_real *x, size_t n, void *work, size_t work_bytes,
                           crpfb_gev *out);

#ifdef __cplusplus
}
#endif

#endif /* CRPFB_GEV_H */
