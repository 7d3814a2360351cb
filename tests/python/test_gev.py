"""The library's GEV routines against scipy.stats.genextreme (c = -xi) and a known answer."""

import math

import numpy as np
import pytest
from scipy import optimize, stats

import crpfb
from crpfb import gev as G

# Coles (2001), Port Pirie annual maximum sea levels (m), 1923-1987 (R packages evd/ismev)
PORT_PIRIE = [
    4.03, 3.83, 3.65, 3.88, 4.01, 4.08, 4.18, 3.80, 4.36, 3.96, 3.98, 4.69, 3.85, 3.96, 3.85,
    3.93, 3.75, 3.63, 3.57, 4.25, 3.97, 4.05, 4.24, 4.22, 3.73, 4.37, 4.06, 3.71, 3.96, 4.06,
    4.55, 3.79, 3.89, 4.11, 3.85, 3.86, 3.86, 4.21, 4.01, 4.11, 4.24, 3.96, 4.21, 3.74, 3.85,
    3.88, 3.66, 4.11, 3.71, 4.18, 3.90, 3.78, 3.91, 3.72, 4.00, 3.66, 3.62, 4.33, 4.55, 3.75,
    4.08, 3.90, 3.88, 3.94, 4.33,
]


@pytest.fixture(scope="module")
def glib(any_lib):
    if not G.gev_available(any_lib):
        pytest.fail(f"{any_lib.path} has no crpfb_gev_fit", pytrace=False)
    return any_lib


def scipy_nll(x, mu, sigma, xi):
    return -np.sum(stats.genextreme.logpdf(np.asarray(x, float), -xi, loc=mu, scale=sigma))


def scipy_tight_fit(x):
    """scipy's MLE polished with tight tolerances (its default stops early, docs/spec.md §6)."""
    x = np.asarray(x, float)
    c, loc, sc = stats.genextreme.fit(x)
    f = lambda th: scipy_nll(x, th[0], math.exp(th[1]), th[2])  # noqa: E731
    r = optimize.minimize(f, [loc, math.log(sc), -c], method="Nelder-Mead",
                          options={"xatol": 1e-12, "fatol": 1e-13, "maxiter": 40000})
    return r.x[0], math.exp(r.x[1]), r.x[2], r.fun


def test_port_pirie_known_answer(glib):
    g = crpfb.gev_fit(PORT_PIRIE, lib=glib)
    assert g.converged and g.n == 65
    tol = 2e-5 if not glib.is_double else 1e-6
    assert g.mu == pytest.approx(3.874750, abs=tol * 4)
    assert g.sigma == pytest.approx(0.198044, abs=tol)
    assert g.xi == pytest.approx(-0.050110, abs=tol * 5)
    assert g.nll == pytest.approx(-4.339058, abs=1e-5)


@pytest.mark.parametrize("xi", [-0.3, -0.1, 0.0, 0.05, 0.2, 0.4, 0.45])
@pytest.mark.parametrize("n", [50, 1500])
def test_fit_matches_scipy_mle(glib, xi, n):
    rng = np.random.default_rng([int(1000 * xi) + 500, n])
    x = stats.genextreme.rvs(-xi, loc=30.0, scale=2.5, size=n, random_state=rng)
    g = crpfb.gev_fit(x, lib=glib)
    assert g.converged
    mu, sigma, xi_s, nll_s = scipy_tight_fit(x)
    # the C maximum is at least as good as scipy's (likelihoods compared, docs/spec.md §6)
    nll_c = scipy_nll(x.astype(glib.dtype).astype(float), g.mu, g.sigma, g.xi)
    assert nll_c <= nll_s + 1e-6 * max(1.0, abs(nll_s)) + (1e-3 if not glib.is_double else 0)
    assert g.nll == pytest.approx(nll_c, rel=1e-5, abs=1e-5)
    rel = 2e-4 if not glib.is_double else 2e-5
    assert g.mu == pytest.approx(mu, rel=rel, abs=rel * sigma)
    assert g.sigma == pytest.approx(sigma, rel=rel * 10)
    assert g.xi == pytest.approx(xi_s, abs=rel * 20)
    for pfa in (1e-2, 1e-3):
        v_c = crpfb.gev_threshold(g, pfa, lib=glib)
        v_s = stats.genextreme.isf(pfa, -xi_s, loc=mu, scale=sigma)
        assert v_c == pytest.approx(v_s, rel=5e-4)


@pytest.mark.parametrize("xi", [-0.6, -0.2, -1e-9, 0.0, 1e-12, 0.1, 0.5, 1.0])
@pytest.mark.parametrize("pfa", [0.5, 1e-2, 1e-3, 1e-6, 1e-12])
def test_threshold_and_cdf_against_scipy(glib, xi, pfa):
    g = crpfb.Gev(12.5, 1.75, xi)
    v = crpfb.gev_threshold(g, pfa, lib=glib)
    v_s = stats.genextreme.isf(pfa, -xi, loc=12.5, scale=1.75)
    rtol = 1e-6 if not glib.is_double else 1e-12
    assert v == pytest.approx(v_s, rel=rtol)
    # round trip through the distribution function
    p = crpfb.gev_cdf(g, v, lib=glib)
    if not glib.is_double:
        assert 1 - p == pytest.approx(pfa, rel=1e-2, abs=1e-7)
    else:
        assert 1 - p == pytest.approx(pfa, rel=1e-6, abs=1e-15)


@pytest.mark.parametrize("xi", [-0.4, 0.0, 0.3])
def test_cdf_pdf_nll_against_scipy(glib, xi):
    g = crpfb.Gev(-2.0, 0.5, xi)
    dist = g.scipy()
    xs = dist.ppf(np.linspace(0.001, 0.999, 41))
    tol = 1e-5 if not glib.is_double else 1e-11
    for x in xs:
        x_r = float(np.asarray(x, dtype=glib.dtype))
        assert crpfb.gev_cdf(g, x_r, lib=glib) == pytest.approx(dist.cdf(x_r), rel=tol, abs=tol)
        assert crpfb.gev_pdf(g, x_r, lib=glib) == pytest.approx(dist.pdf(x_r), rel=tol * 10)
    xr = xs.astype(glib.dtype).astype(float)
    assert crpfb.gev_nll(g, xr, lib=glib) == pytest.approx(-np.sum(dist.logpdf(xr)), rel=tol * 10)


def test_outside_support(glib):
    g = crpfb.Gev(0.0, 1.0, 0.5)          # lower end mu - sigma/xi = -2
    assert crpfb.gev_cdf(g, -3.0, lib=glib) == 0.0
    assert crpfb.gev_pdf(g, -3.0, lib=glib) == 0.0
    assert math.isinf(crpfb.gev_nll(g, [-3.0, 0.0], lib=glib))
    g = crpfb.Gev(0.0, 1.0, -0.5)         # upper end 2
    assert crpfb.gev_cdf(g, 3.0, lib=glib) == 1.0


def test_standard_errors_against_numeric_hessian(glib):
    rng = np.random.default_rng(11)
    x = stats.genextreme.rvs(0.1, loc=5.0, scale=1.0, size=400, random_state=rng)
    g = crpfb.gev_fit(x, lib=glib)
    assert g.cov_ok
    xr = x.astype(glib.dtype).astype(float)
    th = np.array([g.mu, g.sigma, g.xi])
    h = np.array([1e-4, 1e-4, 1e-4])
    f = lambda t: scipy_nll(xr, t[0], t[1], t[2])  # noqa: E731
    H = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            ei, ej = np.eye(3)[i] * h[i], np.eye(3)[j] * h[j]
            H[i, j] = (f(th + ei + ej) - f(th + ei - ej) - f(th - ei + ej) + f(th - ei - ej)) / (
                4 * h[i] * h[j])
    se = np.sqrt(np.diag(np.linalg.inv(H)))
    assert np.allclose([g.se_mu, g.se_sigma, g.se_xi], se, rtol=0.02)


@pytest.mark.parametrize("x,name", [
    (np.arange(5.0), "CRPFB_E_TOO_FEW"),
    (np.full(20, 3.0), "CRPFB_E_GEV_DEGENERATE"),
    (np.r_[np.arange(19.0), np.nan], "CRPFB_E_NONFINITE_DATA"),
])
def test_fit_errors_carry_status_name(glib, x, name):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.gev_fit(x, lib=glib)
    assert e.value.name == name
    assert name in str(e.value)


@pytest.mark.parametrize("pfa", [0.0, 1.0, -0.1, float("nan")])
def test_threshold_bad_pfa(glib, pfa):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.gev_threshold(crpfb.Gev(0, 1, 0), pfa, lib=glib)
    assert e.value.name == "CRPFB_E_PFA"


def test_threshold_bad_param(glib):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.gev_threshold(crpfb.Gev(0, -1, 0), 1e-3, lib=glib)
    assert e.value.name == "CRPFB_E_GEV_PARAM"


# 50 float32 values drawn from GEV(mu=30, sigma=2.5, xi=0.4), on which the fit once
# reached the maximum but reported CRPFB_E_GEV_NO_CONVERGENCE at CRPFB_GEV_MAX_ITER
# (the Newton decrement stayed above 1e-20 n at the rounding floor).
FLOAT_SAMPLE = [
    47.04685592651367, 31.196977615356445, 28.802616119384766, 34.83417892456055,
    31.377105712890625, 28.176525115966797, 35.73081970214844, 39.841556549072266,
    28.052671432495117, 30.11301612854004, 28.293806076049805, 30.994220733642578,
    33.3038444519043, 30.02519989013672, 29.20530891418457, 28.15752410888672,
    29.31246566772461, 31.30899429321289, 32.345890045166016, 29.589677810668945,
    38.31919479370117, 28.414264678955078, 34.52431869506836, 27.99967384338379,
    30.053054809570312, 28.119165420532227, 28.31869888305664, 29.099058151245117,
    31.12531089782715, 28.99006462097168, 29.822189331054688, 29.661624908447266,
    33.78881072998047, 38.86878204345703, 33.86101150512695, 29.36432647705078,
    30.34320640563965, 29.329988479614258, 28.620811462402344, 30.41560173034668,
    30.44755744934082, 32.503089904785156, 28.398487091064453, 28.262054443359375,
    32.85961151123047, 27.41567611694336, 39.36567306518555, 32.691959381103516,
    32.130859375, 29.733579635620117,
]


def test_fit_converges_on_float_sample(glib):
    g = crpfb.gev_fit(FLOAT_SAMPLE, lib=glib)
    assert g.converged


@pytest.mark.parametrize("seed", range(20))
def test_fit_converges_on_h0_like_samples(glib, seed):
    """1,500 samples, as the paper's threshold fit uses: the fit must converge."""
    rng = np.random.default_rng(seed)
    x = stats.genextreme.rvs(0.1, loc=40.0, scale=3.0, size=1500, random_state=rng)
    g = crpfb.gev_fit(x, lib=glib)
    assert g.converged
