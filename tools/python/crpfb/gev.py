"""GEV fit and threshold of the library (include/crpfb/crpfb_gev.h).

    g = crpfb.gev_fit(x)                # maximum likelihood; g.mu, g.sigma, g.xi
    v = crpfb.gev_threshold(g, 1e-3)    # V_T = G^-1(1 - pfa)

Sign convention: xi is MATLAB's k; scipy.stats.genextreme uses c = -xi.
"""

from ctypes import byref, c_double
from typing import Optional

import numpy as np

from ._checks import as_real
from ._lib import GEV, CrpfbError, Library, lib_or_default

GEV_MIN_SAMPLES = 10
START_LMOMENTS = 0
START_GUMBEL = 1


class Gev:
    """GEV parameters (and, from a fit, its diagnostics)."""

    def __init__(self, mu: float, sigma: float, xi: float, **extra) -> None:
        self.mu = float(mu)
        self.sigma = float(sigma)
        self.xi = float(xi)
        self.nll = extra.get("nll", float("nan"))
        self.se_mu = extra.get("se_mu", float("nan"))
        self.se_sigma = extra.get("se_sigma", float("nan"))
        self.se_xi = extra.get("se_xi", float("nan"))
        self.cov = extra.get("cov")
        self.cov_ok = bool(extra.get("cov_ok", False))
        self.converged = bool(extra.get("converged", False))
        self.start = extra.get("start", -1)
        self.iterations = extra.get("iterations", 0)
        self.n = extra.get("n", 0)

    def __repr__(self):
        return (f"Gev(mu={self.mu:.9g}, sigma={self.sigma:.9g}, xi={self.xi:.9g}, "
                f"nll={self.nll:.9g}, converged={self.converged})")

    def scipy(self):
        """The same distribution as a frozen scipy.stats.genextreme (c = -xi)."""
        from scipy import stats
        return stats.genextreme(-self.xi, loc=self.mu, scale=self.sigma)


def _declare(lib):
    """The library's crpfb_gev mirror; CrpfbError when it has no GEV."""
    if not lib.has(GEV):
        raise CrpfbError(-2, "CRPFB_E_ARGUMENT", f"{lib.path} has no crpfb_gev_fit (GEV not built)")
    return lib.GevStruct


def gev_available(lib: Optional[Library] = None) -> bool:
    """True when the library has the GEV functions (crpfb_gev.h)."""
    return lib_or_default(lib).has(GEV)


def _to_struct(lib, g):
    S = _declare(lib)
    s = S()
    s.mu, s.sigma, s.xi = g.mu, g.sigma, g.xi
    return s


def _from_struct(s):
    return Gev(s.mu, s.sigma, s.xi, nll=s.nll, se_mu=s.se_mu, se_sigma=s.se_sigma,
               se_xi=s.se_xi, cov=np.array([[s.cov[i][j] for j in range(3)] for i in range(3)]),
               cov_ok=s.cov_ok, converged=s.converged, start=s.start,
               iterations=s.iterations, n=s.n)


def gev_fit(x, lib: Optional[Library] = None, allow_no_convergence: bool = False) -> "Gev":
    """Maximum-likelihood GEV fit (crpfb_gev_fit). Raises CrpfbError on errors;
    CRPFB_E_GEV_NO_CONVERGENCE too unless allow_no_convergence (the error then
    carries the best estimate as .gev)."""
    lib = lib_or_default(lib)
    S = _declare(lib)
    xa = np.ascontiguousarray(np.asarray(x, dtype=np.float64).ravel(), dtype=lib.dtype)
    n = xa.size
    wb = int(lib.dll.crpfb_gev_fit_work_bytes(n))
    work = np.empty(max(wb, 1), dtype=np.uint8)
    out = S()
    st = lib.dll.crpfb_gev_fit(xa.ctypes.data if n else None, n, work.ctypes.data, wb,
                               byref(out))
    if st == -56 and allow_no_convergence:
        return _from_struct(out)
    try:
        lib.check(st, "crpfb_gev_fit")
    except CrpfbError as e:
        if st == -56:
            e.gev = _from_struct(out)
        raise
    return _from_struct(out)


def gev_threshold(g: "Gev", pfa: float, lib: Optional[Library] = None) -> float:
    """V_T = G^-1(1 - pfa) (crpfb_gev_threshold)."""
    lib = lib_or_default(lib)
    s = _to_struct(lib, g)
    out = lib.real()
    lib.check(lib.dll.crpfb_gev_threshold(byref(s), as_real(pfa, "pfa"), byref(out)),
              "crpfb_gev_threshold")
    return float(out.value)


def gev_threshold_se(g: "Gev", pfa: float, lib: Optional[Library] = None) -> float:
    """Standard error of V_T from the fit's covariance (crpfb_gev_threshold_se)."""
    lib = lib_or_default(lib)
    S = _declare(lib)
    s = S()
    s.mu, s.sigma, s.xi = g.mu, g.sigma, g.xi
    if g.cov is not None:
        for i in range(3):
            for j in range(3):
                s.cov[i][j] = float(g.cov[i][j])
        s.cov_ok = int(g.cov_ok)
        s.converged = int(g.converged)
    out = c_double()
    lib.check(lib.dll.crpfb_gev_threshold_se(byref(s), as_real(pfa, "pfa"), byref(out)),
              "crpfb_gev_threshold_se")
    return out.value


def gev_cdf(g: "Gev", x: float, lib: Optional[Library] = None) -> float:
    """G(x) (crpfb_gev_cdf)."""
    lib = lib_or_default(lib)
    s = _to_struct(lib, g)
    out = lib.real()
    lib.check(lib.dll.crpfb_gev_cdf(byref(s), as_real(x, "x"), byref(out)), "crpfb_gev_cdf")
    return float(out.value)


def gev_pdf(g: "Gev", x: float, lib: Optional[Library] = None) -> float:
    """Density; 0.0 outside the support (CRPFB_E_GEV_SUPPORT is informative)."""
    lib = lib_or_default(lib)
    s = _to_struct(lib, g)
    out = lib.real()
    st = lib.dll.crpfb_gev_pdf(byref(s), as_real(x, "x"), byref(out))
    if st != -57:
        lib.check(st, "crpfb_gev_pdf")
    return float(out.value)


def gev_nll(g: "Gev", x, lib: Optional[Library] = None) -> float:
    """Negative log-likelihood; +inf when a sample is outside the support."""
    lib = lib_or_default(lib)
    s = _to_struct(lib, g)
    xa = np.ascontiguousarray(np.asarray(x, dtype=np.float64).ravel(), dtype=lib.dtype)
    out = lib.real()
    st = lib.dll.crpfb_gev_nll(byref(s), xa.ctypes.data if xa.size else None, xa.size,
                               byref(out))
    if st != -57:
        lib.check(st, "crpfb_gev_nll")
    return float(out.value)


def gev_quantile(g: "Gev", p: float, lib: Optional[Library] = None) -> float:
    """G^-1(p) = gev_threshold(g, 1 - p)."""
    return gev_threshold(g, 1.0 - p, lib=lib)


# ---- scipy stand-in (used by the paper scripts when the C GEV is absent) -----
def scipy_fit(x) -> "Gev":
    """Tight MLE with scipy (c = -xi), for use when the library has no GEV."""
    from scipy import optimize, stats
    x = np.asarray(x, dtype=np.float64)
    c0, loc0, sc0 = stats.genextreme.fit(x)

    def nll(theta):
        c, loc, lsc = theta
        v = stats.genextreme.logpdf(x, c, loc=loc, scale=np.exp(lsc))
        return -np.sum(v) if np.all(np.isfinite(v)) else np.inf

    r = optimize.minimize(nll, [c0, loc0, np.log(sc0)], method="Nelder-Mead",
                          options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 20000})
    c, loc, lsc = r.x
    return Gev(loc, np.exp(lsc), -c, nll=float(r.fun), converged=bool(r.success), n=x.size)


def scipy_threshold(g: "Gev", pfa: float) -> float:
    """V_T of g at pfa with scipy (the stand-in of gev_threshold)."""
    from scipy import stats
    return float(stats.genextreme.isf(pfa, -g.xi, loc=g.mu, scale=g.sigma))
