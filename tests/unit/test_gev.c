/* test_gev.c - GEV distribution, threshold and fit against independent references:
 * Coles (2001) Port Pirie known answer and scipy vectors (tools/gev_vectors.py). */
#include "test_common.h"

#include "crpfb/crpfb_gev.h"
#include "gev_vectors.h"

#define NV(a) (sizeof(a) / sizeof((a)[0]))

/* Port Pirie annual maximum sea levels (m), 1923-1987: Coles (2001),
 * R package ismev, data set portpirie. */
static const double portpirie[65] = {
    4.03, 3.83, 3.65, 3.88, 4.01, 4.08, 4.18, 3.80, 4.36, 3.96, 3.98, 4.69, 3.85,
    3.96, 3.85, 3.93, 3.75, 3.63, 3.57, 4.25, 3.97, 4.05, 4.24, 4.22, 3.73, 4.37,
    4.06, 3.71, 3.96, 4.06, 4.55, 3.79, 3.89, 4.11, 3.85, 3.86, 3.86, 4.21, 4.01,
    4.11, 4.24, 3.96, 4.21, 3.74, 3.85, 3.88, 3.66, 4.11, 3.71, 4.18, 3.90, 3.78,
    3.91, 3.72, 4.00, 3.66, 3.62, 4.33, 4.55, 3.75, 4.08, 3.90, 3.88, 3.94, 4.33};

static crpfb_real xbuf[10000];
static double work[10001];

static crpfb_gev make_gev(double mu, double sigma, double xi)
{
    crpfb_gev g;
    memset(&g, 0, sizeof g);
    g.mu = (crpfb_real)mu;
    g.sigma = (crpfb_real)sigma;
    g.xi = (crpfb_real)xi;
    return g;
}

static void test_port_pirie(void **state)
{
    crpfb_gev g;
    crpfb_real nll, v10, v100;
    double se10, se100;
    size_t i;
    (void)state;
    for (i = 0; i < 65; i++) xbuf[i] = (crpfb_real)portpirie[i];
    assert_int_equal(crpfb_gev_fit(xbuf, 65, work, sizeof work, &g), CRPFB_OK);
    assert_int_equal(g.converged, 1);
    assert_int_equal(g.n, 65);
    /* docs/spec.md §6: mu = 3.874750, sigma = 0.198044, xi = -0.050110, NLL = -4.339058 */
    assert_close(g.mu, 3.874750, 1e-4);
    assert_close(g.sigma, 0.198044, 1e-4);
    assert_close(g.xi, -0.050110, 1e-4);
    if (fabs(g.nll - -4.339058) > 1e-6) fail_msg("NLL %.9f vs -4.339058", g.nll);
    /* the nll function at the estimate agrees with the fit's own value */
    assert_int_equal(crpfb_gev_nll(&g, xbuf, 65, &nll), CRPFB_OK);
    if (fabs((double)nll - g.nll) > 2e-6) fail_msg("nll() %.9f vs fit %.9f", (double)nll, g.nll);
    /* Coles (2001) p. 59: standard errors 0.028, 0.020, 0.098 */
    assert_int_equal(g.cov_ok, 1);
    if (fabs(g.se_mu - 0.028) > 0.0005 || fabs(g.se_sigma - 0.020) > 0.0005 ||
        fabs(g.se_xi - 0.098) > 0.0005)
        fail_msg("se %.5f %.5f %.5f", g.se_mu, g.se_sigma, g.se_xi);
    /* Coles (2001) p. 60: 10-year return level 4.30 [4.19, 4.41], 100-year 4.69 [4.38, 5.00]
     * (95% delta-method intervals, +-1.96 se) */
    assert_int_equal(crpfb_gev_threshold(&g, 0.1, &v10), CRPFB_OK);
    assert_int_equal(crpfb_gev_threshold(&g, 0.01, &v100), CRPFB_OK);
    assert_int_equal(crpfb_gev_threshold_se(&g, 0.1, &se10), CRPFB_OK);
    assert_int_equal(crpfb_gev_threshold_se(&g, 0.01, &se100), CRPFB_OK);
    if (fabs(v10 - 4.30) > 0.005 || fabs(v100 - 4.69) > 0.005)
        fail_msg("return levels %.4f %.4f", (double)v10, (double)v100);
    if (fabs(1.96 * se10 - 0.11) > 0.006 || fabs(1.96 * se100 - 0.31) > 0.006)
        fail_msg("return level half-widths %.4f %.4f", 1.96 * se10, 1.96 * se100);
}

static void check_rel(const char *what, size_t k, double got, double ref, double tol, double floor_)
{
    if (!crpfb_test_close(got, ref, tol, floor_))
        fail_msg("vector %zu %s: %.10g vs scipy %.10g (tol %g)", k, what, got, ref, tol);
}

static void test_fit_vectors(void **state)
{
    size_t k, i;
    (void)state;
    for (k = 0; k < NV(gev_fit_vectors); k++) {
        const gev_fit_vector *v = &gev_fit_vectors[k];
        crpfb_gev g;
        crpfb_real nll;
        double se3, se6;
        crpfb_status st;
        for (i = 0; i < v->n; i++) xbuf[i] = (crpfb_real)v->x[i];
        st = crpfb_gev_fit(xbuf, v->n, work, crpfb_gev_fit_work_bytes(v->n), &g);
        if (st != CRPFB_OK) fail_msg("vector %zu: %s", k, crpfb_status_str(st));
        assert_int_equal(g.converged, 1);
        /* at least as good as scipy's tight MLE */
        if (g.nll > v->nll + 1e-6 * (double)v->n)
            fail_msg("vector %zu: nll %.10f > scipy %.10f", k, g.nll, v->nll);
        check_rel("mu", k, g.mu, v->mu, 1e-3, 0);
        check_rel("sigma", k, g.sigma, v->sigma, 1e-3, 0);
        /* xi relative to max(|xi|, 0.01): an absolute 1e-5 near xi = 0 */
        check_rel("xi", k, g.xi, v->xi, 1e-3, 0.01);
        check_rel("se_mu", k, g.se_mu, v->se_mu, 2e-3, 0);
        check_rel("se_sigma", k, g.se_sigma, v->se_sigma, 2e-3, 0);
        check_rel("se_xi", k, g.se_xi, v->se_xi, 2e-3, 0);
        assert_int_equal(crpfb_gev_threshold_se(&g, 1e-3, &se3), CRPFB_OK);
        assert_int_equal(crpfb_gev_threshold_se(&g, 1e-6, &se6), CRPFB_OK);
        check_rel("se_thr(1e-3)", k, se3, v->se_thr_1e3, 2e-3, 0);
        check_rel("se_thr(1e-6)", k, se6, v->se_thr_1e6, 2e-3, 0);
        /* the nll function at scipy's parameters reproduces scipy's NLL */
        {
            crpfb_gev r = make_gev(v->mu, v->sigma, v->xi);
            assert_int_equal(crpfb_gev_nll(&r, xbuf, v->n, &nll), CRPFB_OK);
            check_rel("nll(scipy params)", k, nll, v->nll, 1e-6, 0);
        }
    }
}

static void test_threshold_vectors(void **state)
{
    size_t k;
    (void)state;
    for (k = 0; k < NV(gev_thr_vectors); k++) {
        const gev_thr_vector *v = &gev_thr_vectors[k];
        crpfb_gev g = make_gev(v->mu, v->sigma, v->xi);
        crpfb_real t;
        assert_int_equal(crpfb_gev_threshold(&g, v->pfa, &t), CRPFB_OK);
        if (!crpfb_test_close(t, v->isf, 1e-6, 1e-30))
            fail_msg("xi %g pfa %g: %.10g vs isf %.10g", v->xi, v->pfa, (double)t, v->isf);
    }
}

/* Mean and sd against scipy.stats.genextreme(-xi, mu, sigma).stats('mv'),
 * and the Gumbel's own for xi = 0; no finite sd from xi = 1/2 on */
static void test_moments(void **state)
{
    static const struct { double mu, sigma, xi, mean, sd; } v[] = {
        {97.84232, 10.21531, -0.1258801, 102.59604925313408, 11.409550708487714},
        {1.0, 2.0, 0.3, 2.987035550983718, 4.868090646206748},
        {0.0, 1.0, -0.6, 0.17747441785384943, 0.9180789294726753},
        {0.0, 1.0, 0.0, 0.57721566490153286, 1.2825498301618641},
    };
    size_t k;
    double mean, sd;
    crpfb_gev g;
    (void)state;
    for (k = 0; k < NV(v); k++) {
        g = make_gev(v[k].mu, v[k].sigma, v[k].xi);
        assert_int_equal(crpfb_gev_moments(&g, &mean, &sd), CRPFB_OK);
        if (!crpfb_test_close(mean, v[k].mean, 1e-5, 1e-6) || !crpfb_test_close(sd, v[k].sd, 1e-5, 1e-6))
            fail_msg("xi %g: mean %.10g sd %.10g vs %.10g %.10g", v[k].xi, mean, sd, v[k].mean, v[k].sd);
    }
    g = make_gev(0.0, 1.0, 0.5);
    assert_int_equal(crpfb_gev_moments(&g, &mean, &sd), CRPFB_E_GEV_PARAM);
    g = make_gev(0.0, -1.0, 0.1);
    assert_int_equal(crpfb_gev_moments(&g, &mean, &sd), CRPFB_E_GEV_PARAM);
    g = make_gev(0.0, 1.0, 0.1);
    assert_int_equal(crpfb_gev_moments(NULL, &mean, &sd), CRPFB_E_NULL);
    assert_int_equal(crpfb_gev_moments(&g, NULL, &sd), CRPFB_E_NULL);
    assert_int_equal(crpfb_gev_moments(&g, &mean, NULL), CRPFB_E_NULL);
}

static void test_threshold_near_gumbel(void **state)
{
    /* continuous through xi = 0: +-1e-12 and 0 agree to double rounding */
    crpfb_gev g0 = make_gev(5, 2, 0), gp = make_gev(5, 2, 1e-12), gm = make_gev(5, 2, -1e-12);
    double p;
    (void)state;
    for (p = 1e-2; p > 1e-10; p *= 0.1) {
        crpfb_real a, b, c;
        assert_int_equal(crpfb_gev_threshold(&g0, p, &a), CRPFB_OK);
        assert_int_equal(crpfb_gev_threshold(&gp, p, &b), CRPFB_OK);
        assert_int_equal(crpfb_gev_threshold(&gm, p, &c), CRPFB_OK);
        assert_close(a, 5.0 - 2.0 * log(-log1p(-p)), 1e-6);
        assert_close(b, a, 1e-6);
        assert_close(c, a, 1e-6);
    }
}

static void test_dist_vectors(void **state)
{
    size_t k;
    (void)state;
    for (k = 0; k < NV(gev_dist_vectors); k++) {
        const gev_dist_vector *v = &gev_dist_vectors[k];
        crpfb_gev g = make_gev(v->mu, v->sigma, v->xi);
        crpfb_real c, d;
        assert_int_equal(crpfb_gev_cdf(&g, (crpfb_real)v->x, &c), CRPFB_OK);
        assert_int_equal(crpfb_gev_pdf(&g, (crpfb_real)v->x, &d), CRPFB_OK);
        check_rel("cdf", k, c, v->cdf, 1e-6, 1e-30);
        check_rel("pdf", k, d, v->pdf, 1e-6, 1e-30);
    }
}

static void test_support(void **state)
{
    /* xi > 0: lower end mu - sigma/xi; xi < 0: upper end mu - sigma/xi */
    crpfb_gev gp = make_gev(0, 1, 0.5), gm = make_gev(0, 1, -0.5);
    crpfb_real out, x[3] = {0, 1, -3};
    (void)state;
    assert_int_equal(crpfb_gev_cdf(&gp, -3, &out), CRPFB_OK);
    assert_true(out == 0);
    assert_int_equal(crpfb_gev_cdf(&gm, 3, &out), CRPFB_OK);
    assert_true(out == 1);
    assert_int_equal(crpfb_gev_pdf(&gp, -3, &out), CRPFB_E_GEV_SUPPORT);
    assert_true(out == 0);
    assert_int_equal(crpfb_gev_pdf(&gm, 3, &out), CRPFB_E_GEV_SUPPORT);
    assert_int_equal(crpfb_gev_nll(&gp, x, 3, &out), CRPFB_E_GEV_SUPPORT);
    assert_true(isinf(out) && out > 0);
    assert_int_equal(crpfb_gev_nll(&gp, x, 2, &out), CRPFB_OK);
    assert_true(isfinite(out));
    /* threshold stays below the upper end for xi < 0 */
    assert_int_equal(crpfb_gev_threshold(&gm, 1e-9, &out), CRPFB_OK);
    assert_true(out < 2.0);
}

static void test_bad_input(void **state)
{
    crpfb_gev g = make_gev(0, 1, 0.1), bad, out;
    crpfb_real v;
    double se;
    size_t i;
    (void)state;
    for (i = 0; i < 100; i++) xbuf[i] = (crpfb_real)portpirie[i % 65];
    /* parameters */
    bad = make_gev(0, 0, 0);
    assert_int_equal(crpfb_gev_threshold(&bad, 0.01, &v), CRPFB_E_GEV_PARAM);
    bad = make_gev(0, -1, 0);
    assert_int_equal(crpfb_gev_cdf(&bad, 0, &v), CRPFB_E_GEV_PARAM);
    bad = make_gev(NAN, 1, 0);
    assert_int_equal(crpfb_gev_pdf(&bad, 0, &v), CRPFB_E_GEV_PARAM);
    bad = make_gev(0, 1, INFINITY);
    assert_int_equal(crpfb_gev_nll(&bad, xbuf, 10, &v), CRPFB_E_GEV_PARAM);
    /* pfa outside (0, 1) */
    assert_int_equal(crpfb_gev_threshold(&g, 0.0, &v), CRPFB_E_PFA);
    assert_int_equal(crpfb_gev_threshold(&g, 1.0, &v), CRPFB_E_PFA);
    assert_int_equal(crpfb_gev_threshold(&g, -0.1, &v), CRPFB_E_PFA);
    assert_int_equal(crpfb_gev_threshold(&g, NAN, &v), CRPFB_E_PFA);
    /* no covariance in a hand-made struct */
    assert_int_equal(crpfb_gev_threshold_se(&g, 0.01, &se), CRPFB_E_GEV_PARAM);
    /* NULLs */
    assert_int_equal(crpfb_gev_threshold(NULL, 0.01, &v), CRPFB_E_NULL);
    assert_int_equal(crpfb_gev_threshold(&g, 0.01, NULL), CRPFB_E_NULL);
    assert_int_equal(crpfb_gev_cdf(&g, 0, NULL), CRPFB_E_NULL);
    assert_int_equal(crpfb_gev_nll(&g, NULL, 3, &v), CRPFB_E_NULL);
    assert_int_equal(crpfb_gev_nll(&g, xbuf, 0, &v), CRPFB_E_ARGUMENT);
    assert_int_equal(crpfb_gev_fit(NULL, 100, work, sizeof work, &out), CRPFB_E_NULL);
    assert_int_equal(crpfb_gev_fit(xbuf, 100, work, sizeof work, NULL), CRPFB_E_NULL);
    /* non-finite x */
    assert_int_equal(crpfb_gev_cdf(&g, NAN, &v), CRPFB_E_NONFINITE_DATA);
    assert_int_equal(crpfb_gev_pdf(&g, INFINITY, &v), CRPFB_E_NONFINITE_DATA);
    /* too few samples */
    memset(&out, 0x5a, sizeof out);
    bad = out;
    assert_int_equal(crpfb_gev_fit(xbuf, CRPFB_GEV_MIN_SAMPLES - 1, work, sizeof work, &out),
                     CRPFB_E_TOO_FEW);
    assert_memory_equal(&out, &bad, sizeof out); /* left as it was */
    assert_int_equal(crpfb_gev_fit(xbuf, CRPFB_GEV_MIN_SAMPLES, work, sizeof work, &out), CRPFB_OK);
    /* work too small, or missing */
    assert_int_equal(crpfb_gev_fit_work_bytes(100), 101 * sizeof(double));
    assert_int_equal(crpfb_gev_fit(xbuf, 100, work, crpfb_gev_fit_work_bytes(100) - 1, &out),
                     CRPFB_E_WORK_SMALL);
    assert_int_equal(crpfb_gev_fit(xbuf, 100, NULL, sizeof work, &out), CRPFB_E_WORK_SMALL);
    /* misaligned work of the stated size is fine */
    assert_int_equal(crpfb_gev_fit(xbuf, 100, (char *)work + 1, crpfb_gev_fit_work_bytes(100), &out),
                     CRPFB_OK);
    /* a non-finite sample */
    xbuf[50] = (crpfb_real)NAN;
    assert_int_equal(crpfb_gev_fit(xbuf, 100, work, sizeof work, &out), CRPFB_E_NONFINITE_DATA);
    xbuf[50] = (crpfb_real)INFINITY;
    assert_int_equal(crpfb_gev_fit(xbuf, 100, work, sizeof work, &out), CRPFB_E_NONFINITE_DATA);
    /* all samples equal */
    for (i = 0; i < 100; i++) xbuf[i] = 3.5f;
    assert_int_equal(crpfb_gev_fit(xbuf, 100, work, sizeof work, &out), CRPFB_E_GEV_DEGENERATE);
    /* a spread of denormal size: sigma would round to 0 in float */
    for (i = 0; i < 12; i++) xbuf[i] = 0;
    xbuf[8] = xbuf[9] = xbuf[10] = (crpfb_real)-1e-45f;
    xbuf[11] = (crpfb_real)5e-39f;
    {
        crpfb_status st = crpfb_gev_fit(xbuf, 12, work, sizeof work, &out);
        /* whatever the outcome, a returned fit has a usable scale */
        assert_true(st == CRPFB_E_GEV_DEGENERATE || st == CRPFB_OK ||
                    st == CRPFB_E_GEV_NO_CONVERGENCE);
        if (st != CRPFB_E_GEV_DEGENERATE) assert_true(out.sigma > 0 && isfinite(out.mu));
    }
}

/* Samples crowding at an upper end (quantiles of a density 30 x^29 on
 * [0, 1]): the likelihood keeps growing as xi falls to -1, beyond which it
 * is unbounded, so there is no interior maximum and the fit must say so. */
static void test_no_convergence(void **state)
{
    crpfb_gev g;
    size_t i;
    crpfb_status st;
    (void)state;
    for (i = 0; i < 200; i++) xbuf[i] = (crpfb_real)pow((i + 0.5) / 200.0, 1.0 / 30.0);
    st = crpfb_gev_fit(xbuf, 200, work, sizeof work, &g);
    assert_int_equal(st, CRPFB_E_GEV_NO_CONVERGENCE);
    assert_int_equal(g.converged, 0);
    assert_true(isfinite(g.mu) && g.sigma > 0 && g.xi >= -1 && g.xi < -0.9);
    assert_true(isfinite(g.nll));
    /* evenly spaced data, by contrast, has an interior maximum (xi ~ -0.44) */
    for (i = 0; i < 200; i++) xbuf[i] = (crpfb_real)i;
    assert_int_equal(crpfb_gev_fit(xbuf, 200, work, sizeof work, &g), CRPFB_OK);
    assert_true(g.xi > -0.5 && g.xi < -0.4);
}

/* The fit does not depend on the order of the samples and leaves x alone. */
static void test_order_and_const(void **state)
{
    crpfb_gev a, b;
    size_t i, n = gev_fit_vectors[4].n;
    (void)state;
    for (i = 0; i < n; i++) xbuf[i] = (crpfb_real)gev_fit_vectors[4].x[i];
    assert_int_equal(crpfb_gev_fit(xbuf, n, work, sizeof work, &a), CRPFB_OK);
    for (i = 0; i < n; i++) assert_true(xbuf[i] == (crpfb_real)gev_fit_vectors[4].x[i]);
    for (i = 0; i < n; i++) xbuf[i] = (crpfb_real)gev_fit_vectors[4].x[n - 1 - i];
    assert_int_equal(crpfb_gev_fit(xbuf, n, work, sizeof work, &b), CRPFB_OK);
    assert_close(a.mu, b.mu, 1e-6);
    assert_close(a.sigma, b.sigma, 1e-6);
    assert_close(a.xi, b.xi, 1e-5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_port_pirie),
        cmocka_unit_test(test_fit_vectors),
        cmocka_unit_test(test_threshold_vectors),
        cmocka_unit_test(test_threshold_near_gumbel),
        cmocka_unit_test(test_moments),
        cmocka_unit_test(test_dist_vectors),
        cmocka_unit_test(test_support),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_no_convergence),
        cmocka_unit_test(test_order_and_const),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
