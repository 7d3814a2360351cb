/* gev.c - GEV distribution, threshold and maximum-likelihood fit (see crpfb_gev.h). */
#include <float.h>
#include <math.h>

#include "crpfb/crpfb_gev.h"
#include "math/heap.h"
#include "math/mathx.h"

#define GEV_EULER 0.57721566490153286061
#define GEV_SERIES_U 1e-2

/* ---- small helpers -------------------------------------------------------- */

static int gev_params_ok(const crpfb_gev *g)
{
    double mu = (double)g->mu, s = (double)g->sigma, xi = (double)g->xi;
    return crpfb__finite(mu) && crpfb__finite(s) && crpfb__finite(xi) && s > 0.0;
}

/* y = log1p(xi z) / xi, z for xi == 0; t = 1 + xi z must be > 0 */
static double gev_y(double z, double xi)
{
    if (xi == 0.0) return z;
    return log1p(xi * z) / xi;
}

/* A(u) = (u / (1 + u) - log1p(u)) / u^2 = -1/2 + 2u/3 - 3u^2/4 + ...
 * so that dy/dxi = z^2 A(xi z). */
static double gev_A(double u)
{
    if (fabs(u) < GEV_SERIES_U) {
        /* sum_k (-1)^(k+1) (k+1)/(k+2) u^k, k = 0..8 (error < 1e-18) */
        double s = 0.0;
        int k;
        for (k = 8; k >= 0; k--) {
            double c = (double)(k + 1) / (double)(k + 2);
            s = s * u + ((k & 1) ? c : -c);
        }
        return s;
    }
    return (u / (1.0 + u) - log1p(u)) / (u * u);
}

/* B(u) = (1 / (1 + u)^2 + 2 A(u)) / u = -2/3 + 3u/2 - 12u^2/5 + ...
 * so that d2y/dxi2 = -z^3 B(xi z). */
static double gev_B(double u)
{
    if (fabs(u) < GEV_SERIES_U) {
        /* sum_{k>=1} (-1)^k k (k+1)/(k+2) u^(k-1), k = 1..9 */
        double s = 0.0;
        int k;
        for (k = 9; k >= 1; k--) {
            double c = (double)k * (double)(k + 1) / (double)(k + 2);
            s = s * u + ((k & 1) ? -c : c);
        }
        return s;
    }
    {
        double t = 1.0 + u;
        return (1.0 / (t * t) + 2.0 * gev_A(u)) / u;
    }
}

/* ---- distribution --------------------------------------------------------- */

crpfb_status crpfb_gev_cdf(const crpfb_gev *g, crpfb_real x, crpfb_real *out)
{
    double z, t, xi;
    if (g == NULL || out == NULL) return CRPFB_E_NULL;
    if (!gev_params_ok(g)) return CRPFB_E_GEV_PARAM;
    if (!crpfb__finite((double)x)) return CRPFB_E_NONFINITE_DATA;
    xi = (double)g->xi;
    z = ((double)x - (double)g->mu) / (double)g->sigma;
    t = 1.0 + xi * z;
    if (t <= 0.0) {
        *out = xi > 0.0 ? (crpfb_real)0 : (crpfb_real)1;
        return CRPFB_OK;
    }
    *out = (crpfb_real)exp(-exp(-gev_y(z, xi)));
    return CRPFB_OK;
}

crpfb_status crpfb_gev_pdf(const crpfb_gev *g, crpfb_real x, crpfb_real *out)
{
    double z, t, xi, y, s;
    if (g == NULL || out == NULL) return CRPFB_E_NULL;
    if (!gev_params_ok(g)) return CRPFB_E_GEV_PARAM;
    if (!crpfb__finite((double)x)) return CRPFB_E_NONFINITE_DATA;
    xi = (double)g->xi;
    s = (double)g->sigma;
    z = ((double)x - (double)g->mu) / s;
    t = 1.0 + xi * z;
    if (t <= 0.0) {
        *out = 0;
        return CRPFB_E_GEV_SUPPORT;
    }
    y = gev_y(z, xi);
    *out = (crpfb_real)(exp(-(1.0 + xi) * y - exp(-y)) / s);
    return CRPFB_OK;
}

crpfb_status crpfb_gev_nll(const crpfb_gev *g, const crpfb_real *x, size_t n, crpfb_real *out)
{
    double mu, s, xi, acc = 0.0;
    size_t i;
    int outside = 0;
    if (g == NULL || x == NULL || out == NULL) return CRPFB_E_NULL;
    if (n == 0) return CRPFB_E_ARGUMENT;
    if (!gev_params_ok(g)) return CRPFB_E_GEV_PARAM;
    mu = (double)g->mu;
    s = (double)g->sigma;
    xi = (double)g->xi;
    for (i = 0; i < n; i++) {
        double z, y;
        if (!crpfb__finite((double)x[i])) return CRPFB_E_NONFINITE_DATA;
        z = ((double)x[i] - mu) / s;
        if (1.0 + xi * z <= 0.0) {
            outside = 1;
            continue;
        }
        y = gev_y(z, xi);
        acc += (1.0 + xi) * y + exp(-y);
    }
    if (outside) {
        *out = (crpfb_real)INFINITY;
        return CRPFB_E_GEV_SUPPORT;
    }
    *out = (crpfb_real)((double)n * log(s) + acc);
    return CRPFB_OK;
}

/* ---- threshold ------------------------------------------------------------ */

static int gev_pfa_ok(double pfa)
{
    return pfa > 0.0 && pfa < 1.0; /* false for NaN */
}

crpfb_status crpfb_gev_threshold(const crpfb_gev *g, double pfa, crpfb_real *out)
{
    double L, xi, v;
    if (g == NULL || out == NULL) return CRPFB_E_NULL;
    if (!gev_params_ok(g)) return CRPFB_E_GEV_PARAM;
    if (!gev_pfa_ok(pfa)) return CRPFB_E_PFA;
    L = log(-log1p(-pfa)); /* ln y, y = -ln(1 - pfa) */
    xi = (double)g->xi;
    if (xi == 0.0)
        v = (double)g->mu - (double)g->sigma * L;
    else
        v = (double)g->mu + (double)g->sigma * (expm1(-xi * L) / xi);
    *out = (crpfb_real)v;
    return CRPFB_OK;
}

crpfb_status crpfb_gev_moments(const crpfb_gev *g, double *mean, double *sd)
{
    const double euler_gamma = 0.57721566490153286;
    double mu, s, xi, g1, g2;
    if (g == NULL || mean == NULL || sd == NULL) return CRPFB_E_NULL;
    if (!gev_params_ok(g) || !((double)g->xi < 0.5)) return CRPFB_E_GEV_PARAM;
    mu = (double)g->mu;
    s = (double)g->sigma;
    xi = (double)g->xi;
    if (fabs(xi) < 1e-6) { /* (g_1 - 1) / xi would lose its digits */
        *mean = mu + s * euler_gamma;
        *sd = s * 3.14159265358979324 / sqrt(6.0);
        return CRPFB_OK;
    }
    g1 = tgamma(1.0 - xi);
    g2 = tgamma(1.0 - 2.0 * xi);
    *mean = mu + s * (g1 - 1.0) / xi;
    *sd = s * sqrt(g2 - g1 * g1) / fabs(xi);
    return CRPFB_OK;
}

/* E'(w) for E(w) = expm1(w) / w: (w e^w - expm1(w)) / w^2 = sum k w^(k-1) / (k+1)! */
static double gev_dE(double w)
{
    if (fabs(w) < GEV_SERIES_U) {
        double s = 0.0, f = 1.0;
        double c[8];
        int k;
        for (k = 1; k <= 8; k++) {
            f *= (double)(k + 1); /* (k+1)! */
            c[k - 1] = (double)k / f;
        }
        for (k = 8; k >= 1; k--) s = s * w + c[k - 1];
        return s;
    }
    return (w * exp(w) - expm1(w)) / (w * w);
}

crpfb_status crpfb_gev_threshold_se(const crpfb_gev *g, double pfa, double *se)
{
    double L, xi, s, w, gr[3], v = 0.0;
    int a, b;
    if (g == NULL || se == NULL) return CRPFB_E_NULL;
    if (!gev_params_ok(g) || g->cov_ok != 1) return CRPFB_E_GEV_PARAM;
    if (!gev_pfa_ok(pfa)) return CRPFB_E_PFA;
    L = log(-log1p(-pfa));
    xi = (double)g->xi;
    s = (double)g->sigma;
    w = -xi * L;
    gr[0] = 1.0;
    gr[1] = xi == 0.0 ? -L : expm1(w) / xi; /* dV/dsigma = q(xi) */
    gr[2] = s * L * L * gev_dE(w);          /* dV/dxi = sigma q'(xi) */
    for (a = 0; a < 3; a++)
        for (b = 0; b < 3; b++) v += gr[a] * g->cov[a][b] * gr[b];
    if (!(v >= 0.0) || !crpfb__finite(v)) return CRPFB_E_GEV_PARAM;
    *se = sqrt(v);
    return CRPFB_OK;
}

/* ---- fit ------------------------------------------------------------------- */

size_t crpfb_gev_fit_work_bytes(size_t n)
{
    if (n >= (size_t)-1 / sizeof(double) - 1u) return 0;
    return (n + 1u) * sizeof(double);
}

CRPFB__HEAP_SIFT(gev, double)
CRPFB__HEAP_SORT(gev, double)

/*
 * Negative log-likelihood of standardised samples at th = (mu, ln sigma, xi);
 * with grad/hess non-NULL also its gradient and Hessian (hess: 00 01 02 11
 * 12 22). Returns +inf outside the support or for xi <= -1.
 */
static double gev_eval(const double *x, size_t n, const double th[3], double grad[3],
                       double hess[6])
{
    double mu = th[0], tau = th[1], xi = th[2];
    double s = exp(tau), is = 1.0 / s, acc = 0.0;
    double g0 = 0, g1 = 0, g2 = 0, h00 = 0, h01 = 0, h02 = 0, h11 = 0, h12 = 0, h22 = 0;
    size_t i;
    if (!(xi > -1.0) || !crpfb__finite(mu) || !crpfb__finite(tau) || !crpfb__finite(xi)) return INFINITY;
    for (i = 0; i < n; i++) {
        double z = (x[i] - mu) * is;
        double u = xi * z, t = 1.0 + u, y, e;
        if (!(t > 0.0)) return INFINITY;
        y = xi == 0.0 ? z : log1p(u) / xi;
        e = exp(-y);
        acc += (1.0 + xi) * y + e;
        if (grad != NULL) {
            double it = 1.0 / t, it2 = it * it;
            double d1 = (1.0 + xi) - e; /* df/dy */
            double ym = -is * it, yt = -z * it, yx = z * z * gev_A(u);
            double ymm = -xi * is * is * it2, ymt = is * it2, ytt = z * it2;
            double ymx = z * is * it2, ytx = z * z * it2, yxx = -z * z * z * gev_B(u);
            g0 += d1 * ym;
            g1 += d1 * yt;
            g2 += y + d1 * yx;
            h00 += d1 * ymm + e * ym * ym;
            h01 += d1 * ymt + e * ym * yt;
            h02 += d1 * ymx + e * ym * yx + ym;
            h11 += d1 * ytt + e * yt * yt;
            h12 += d1 * ytx + e * yt * yx + yt;
            h22 += d1 * yxx + e * yx * yx + 2.0 * yx;
        }
    }
    if (grad != NULL) {
        grad[0] = g0;
        grad[1] = (double)n + g1;
        grad[2] = g2;
        hess[0] = h00;
        hess[1] = h01;
        hess[2] = h02;
        hess[3] = h11;
        hess[4] = h12;
        hess[5] = h22;
    }
    return (double)n * tau + acc;
}

/* Cholesky of the symmetric 3x3 (h: 00 01 02 11 12 22) + lambda I; solve
 * (H + lambda I) d = b. Returns 0 when not positive definite. */
static int gev_solve(const double h[6], double lambda, const double b[3], double d[3])
{
    double l00, l10, l20, l11, l21, l22, y0, y1, y2, a;
    a = h[0] + lambda;
    if (!(a > 0.0)) return 0;
    l00 = sqrt(a);
    l10 = h[1] / l00;
    l20 = h[2] / l00;
    a = h[3] + lambda - l10 * l10;
    if (!(a > 0.0)) return 0;
    l11 = sqrt(a);
    l21 = (h[4] - l20 * l10) / l11;
    a = h[5] + lambda - l20 * l20 - l21 * l21;
    if (!(a > 0.0)) return 0;
    l22 = sqrt(a);
    y0 = b[0] / l00;
    y1 = (b[1] - l10 * y0) / l11;
    y2 = (b[2] - l20 * y0 - l21 * y1) / l22;
    d[2] = y2 / l22;
    d[1] = (y1 - l21 * d[2]) / l11;
    d[0] = (y0 - l10 * d[1] - l20 * d[2]) / l00;
    return crpfb__finite(d[0]) && crpfb__finite(d[1]) && crpfb__finite(d[2]);
}

/* Hosking's L-moment start on sorted standardised x (xi = -k) */
static int gev_lmoment_start(const double *x, size_t n, double th[3])
{
    double b0 = 0, b1 = 0, b2 = 0, l1, l2, l3, t3, c, k, sg, mu, nn = (double)n;
    size_t i;
    for (i = 0; i < n; i++) {
        double r = (double)i; /* i - 1 in 1-based ranks */
        b0 += x[i];
        b1 += r / (nn - 1.0) * x[i];
        b2 += r * (r - 1.0) / ((nn - 1.0) * (nn - 2.0)) * x[i];
    }
    b0 /= nn;
    b1 /= nn;
    b2 /= nn;
    l1 = b0;
    l2 = 2.0 * b1 - b0;
    l3 = 6.0 * b2 - 6.0 * b1 + b0;
    if (!(l2 > 0.0)) return 0;
    t3 = l3 / l2;
    c = 2.0 / (3.0 + t3) - log(2.0) / log(3.0);
    k = 7.8590 * c + 2.9554 * c * c;
    if (!(fabs(k) < 1.0)) return 0;
    if (fabs(k) < 1e-8) {
        sg = l2 / log(2.0);
        mu = l1 - GEV_EULER * sg;
    } else {
        double gk = tgamma(1.0 + k);
        sg = l2 * k / ((1.0 - pow(2.0, -k)) * gk);
        mu = l1 - sg * (1.0 - gk) / k;
    }
    if (!(sg > 0.0) || !crpfb__finite(mu)) return 0;
    th[0] = mu;
    th[1] = log(sg);
    th[2] = -k;
    return 1;
}

/* inverse of the Hessian in (mu, tau, xi) mapped to (mu, sigma, xi) of the
 * original scale: J = diag(scale, sigma, 1) */
static int gev_covariance(const double h[6], double scale, double sigma, double cov[3][3])
{
    static const double e[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    double col[3], j[3];
    int a, b;
    j[0] = scale;
    j[1] = sigma;
    j[2] = 1.0;
    for (b = 0; b < 3; b++) {
        if (!gev_solve(h, 0.0, e[b], col)) return 0;
        for (a = 0; a < 3; a++) cov[a][b] = j[a] * col[a] * j[b];
    }
    /* symmetrise rounding */
    for (a = 0; a < 3; a++)
        for (b = a + 1; b < 3; b++) {
            double m = 0.5 * (cov[a][b] + cov[b][a]);
            cov[a][b] = cov[b][a] = m;
        }
    return cov[0][0] > 0.0 && cov[1][1] > 0.0 && cov[2][2] > 0.0;
}

/* damped Newton from th; returns 1 when converged */
static int gev_newton(const double *x, size_t n, double th[3], double *f_out, double h[6],
                      uint32_t *iters)
{
    double g[3] = {0, 0, 0}, d[3], trial[3], nb[3];
    double f, nn = (double)n, prev_dec = INFINITY;
    uint32_t it;
    int converged = 0;
    h[0] = h[1] = h[2] = h[3] = h[4] = h[5] = 0.0;
    f = gev_eval(x, n, th, g, h);
    if (!crpfb__finite(f)) { /* a start outside the support: nothing to iterate from */
        *f_out = f;
        *iters = 0;
        return 0;
    }
    for (it = 0; it < CRPFB_GEV_MAX_ITER; it++) {
        double lambda = 0.0, dec = INFINITY, scale_h = (fabs(h[0]) + fabs(h[3]) + fabs(h[5])) / 3.0;
        int tries, accepted = 0;
        nb[0] = -g[0];
        nb[1] = -g[1];
        nb[2] = -g[2];
        if (gev_solve(h, 0.0, nb, d)) {
            dec = -(g[0] * d[0] + g[1] * d[1] + g[2] * d[2]);
            if (!(dec >= 0.0)) dec = INFINITY;
            /* converged: the Newton decrement is negligible, or it is small and
             * no longer shrinks (the rounding floor of the gradient) */
            if (dec < 1e-20 * nn || (dec < 1e-12 * nn && dec > 0.25 * prev_dec)) {
                converged = 1;
                break;
            }
        }
        prev_dec = dec;
        if (!(scale_h > 0.0) || !crpfb__finite(scale_h)) scale_h = 1.0;
        for (tries = 0; tries < 60; tries++) {
            double m, ft;
            if (gev_solve(h, lambda, nb, d)) {
                /* cap the step: at most 1 in mu (sd units), ln sigma and 0.25 in xi */
                m = fabs(d[0]);
                if (fabs(d[1]) > m) m = fabs(d[1]);
                if (4.0 * fabs(d[2]) > m) m = 4.0 * fabs(d[2]);
                if (m > 1.0) {
                    d[0] /= m;
                    d[1] /= m;
                    d[2] /= m;
                }
                trial[0] = th[0] + d[0];
                trial[1] = th[1] + d[1];
                trial[2] = th[2] + d[2];
                ft = gev_eval(x, n, trial, NULL, NULL);
                /* near the optimum f cannot resolve the predicted decrease
                 * dec / 2: take the undamped Newton step unless f visibly rises */
                if (ft <= f || (lambda == 0.0 && dec < 1e-8 * nn &&
                                ft <= f + 1e-12 * (fabs(f) + nn))) {
                    th[0] = trial[0];
                    th[1] = trial[1];
                    th[2] = trial[2];
                    accepted = 1;
                    break;
                }
            }
            lambda = lambda == 0.0 ? 1e-6 * scale_h : lambda * 10.0;
        }
        if (!accepted) break;
        f = gev_eval(x, n, th, g, h);
    }
    *iters = it;
    *f_out = f;
    return converged;
}

/* 2^e with 2^(e-1) <= a < 2^e for a > 0: the fit works on x / 2^e, whose
 * mean and variance cannot overflow (samples near DBL_MAX) or underflow
 * (samples near DBL_MIN); the scaling by a power of two is exact. */
static int gev_scale_exponent(double xmin, double xmax)
{
    double a = fabs(xmin) > fabs(xmax) ? fabs(xmin) : fabs(xmax);
    int e = 0;
    if (a > 0.0) (void)frexp(a, &e);
    return e;
}

crpfb_status crpfb_gev_fit(const crpfb_real *x, size_t n, void *work, size_t work_bytes,
                           crpfb_gev *out)
{
    double *w, mean = 0.0, var = 0.0, sd, xmin, xmax, th[3], h[6], f, mu, sigma, log_sd;
    size_t i, need;
    uintptr_t addr;
    uint32_t iters = 0;
    int start = CRPFB_GEV_START_LMOMENTS, converged, e;

    if (x == NULL || out == NULL) return CRPFB_E_NULL;
    if (n < CRPFB_GEV_MIN_SAMPLES) return CRPFB_E_TOO_FEW;
    need = crpfb_gev_fit_work_bytes(n);
    if (work == NULL || need == 0 || work_bytes < need) return CRPFB_E_WORK_SMALL;
    addr = (uintptr_t)work;
    addr = (addr + (sizeof(double) - 1u)) & ~(uintptr_t)(sizeof(double) - 1u);
    w = (double *)addr;

    xmin = xmax = (double)x[0];
    for (i = 0; i < n; i++) {
        double v = (double)x[i];
        if (!crpfb__finite(v)) return CRPFB_E_NONFINITE_DATA;
        if (v < xmin) xmin = v;
        if (v > xmax) xmax = v;
    }
    if (xmin == xmax) return CRPFB_E_GEV_DEGENERATE;
    /* mean and sd of x / 2^e (|x| / 2^e < 1), so mu = 2^e (mean + sd th0) */
    e = gev_scale_exponent(xmin, xmax);
    for (i = 0; i < n; i++) {
        w[i] = ldexp((double)x[i], -e);
        mean += w[i];
    }
    mean /= (double)n;
    for (i = 0; i < n; i++) var += (w[i] - mean) * (w[i] - mean);
    sd = sqrt(var / (double)(n - 1));
    if (!(sd > 0.0) || !crpfb__finite(sd)) return CRPFB_E_GEV_DEGENERATE;
    for (i = 0; i < n; i++) w[i] = (w[i] - mean) / sd;
    gev_heap_sort(w, n);

    if (!gev_lmoment_start(w, n, th) || !crpfb__finite(gev_eval(w, n, th, NULL, NULL))) {
        /* Gumbel moments of the standardised sample: sd 1, mean 0 */
        double sg = sqrt(6.0) / CRPFB__PI;
        th[0] = -GEV_EULER * sg;
        th[1] = log(sg);
        th[2] = 0.0;
        start = CRPFB_GEV_START_GUMBEL;
    }

    converged = gev_newton(w, n, th, &f, h, &iters);

    /* back to the samples' scale; a location or scale that crpfb_real cannot
     * represent (samples of denormal spread, or a spread near the largest
     * real) has no usable fit */
    mu = ldexp(mean + sd * th[0], e);
    sigma = ldexp(sd * exp(th[1]), e);
    {
        crpfb_real s_r = (crpfb_real)sigma, mu_r = (crpfb_real)mu;
        if (!(s_r > 0) || !crpfb__finite((double)s_r) || !crpfb__finite((double)mu_r))
            return CRPFB_E_GEV_DEGENERATE;
    }
    log_sd = log(ldexp(sd, e));
    if (!crpfb__finite(log_sd)) log_sd = log(sd) + (double)e * 0.69314718055994530942;

    out->mu = (crpfb_real)mu;
    out->sigma = (crpfb_real)sigma;
    out->xi = (crpfb_real)th[2];
    out->nll = f + (double)n * log_sd;
    out->start = start;
    out->iterations = iters;
    out->n = n > 0xffffffffu ? 0xffffffffu : (uint32_t)n;
    out->converged = converged;
    out->cov_ok = gev_covariance(h, ldexp(sd, e), sigma, out->cov);
    if (out->cov_ok) {
        out->se_mu = sqrt(out->cov[0][0]);
        out->se_sigma = sqrt(out->cov[1][1]);
        out->se_xi = sqrt(out->cov[2][2]);
        out->cov_ok = crpfb__finite(out->se_mu) && crpfb__finite(out->se_sigma) &&
                      crpfb__finite(out->se_xi);
    }
    if (!out->cov_ok) { /* (also when the covariance overflows: samples near DBL_MAX) */
        int a, b;
        for (a = 0; a < 3; a++)
            for (b = 0; b < 3; b++) out->cov[a][b] = NAN;
        out->se_mu = out->se_sigma = out->se_xi = NAN;
    }
    return converged ? CRPFB_OK : CRPFB_E_GEV_NO_CONVERGENCE;
}
