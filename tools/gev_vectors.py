#!/usr/bin/env python3
"""Write tests/unit/gev_vectors.h: independent reference vectors for the GEV
routines of crpfb, computed with numpy/scipy.

    python3 tools/gev_vectors.py [--out tests/unit/gev_vectors.h]

Contents
- fit vectors: synthetic GEV samples, xi in {-0.3, -0.1, 0, 0.1, 0.3} x
  n in {100, 1500, 10000} (float32 values), with scipy's maximum-likelihood
  fit at tight tolerance (Nelder-Mead on (mu, ln sigma, xi) from
  genextreme.fit, xatol 1e-11, fatol 1e-13, then restarted until it no longer
  improves), the NLL there (sum of genextreme.logpdf in double) and standard
  errors from a central-difference Hessian of that NLL in (mu, sigma, xi),
  and the delta-method standard error of the threshold at pfa 1e-3 and 1e-6
  (central-difference gradient of genextreme.isf);
- threshold vectors: genextreme.isf(pfa, c=-xi, loc=mu, scale=sigma) for
  float32-exact parameters, xi in {-0.4, -0.3, -0.1, -1e-6, -1e-12, 0,
  1e-12, 1e-6, 0.1, 0.3, 0.5}, pfa from 1e-1 to 1e-9 (and 0.5);
- distribution vectors: genextreme.cdf and .pdf at points inside the support.

Sign convention: scipy's genextreme shape c = -xi.
"""
import argparse

import numpy as np
from scipy.optimize import minimize
from scipy.stats import genextreme

SEED = 20261213
FIT_XI = [-0.3, -0.1, 0.0, 0.1, 0.3]
FIT_N = [100, 1500, 10000]
FIT_MU, FIT_SIGMA = 50.0, 3.0


def nll(x, mu, sigma, xi):
    if not sigma > 0:
        return np.inf
    lp = genextreme.logpdf(x, -xi, loc=mu, scale=sigma)
    s = -np.sum(lp)
    return s if np.isfinite(s) else np.inf


def tight_mle(x):
    c, loc, scale = genextreme.fit(x)
    p = np.array([loc, np.log(scale), -c])
    f = lambda q: nll(x, q[0], np.exp(q[1]), q[2])
    best = f(p)
    for _ in range(20):
        r = minimize(f, p, method="Nelder-Mead",
                     options=dict(xatol=1e-11, fatol=1e-13, maxiter=40000, maxfev=80000))
        if r.fun < best - 1e-13:
            best, p = r.fun, r.x
        else:
            break
    return p[0], np.exp(p[1]), p[2], best


def fd_se(x, mu, sigma, xi):
    th = np.array([mu, sigma, xi])
    h = np.array([1e-4 * sigma, 1e-4 * sigma, 1e-4])
    f = lambda t: nll(x, t[0], t[1], t[2])
    H = np.zeros((3, 3))
    for a in range(3):
        for b in range(3):
            ea = np.zeros(3); ea[a] = h[a]
            eb = np.zeros(3); eb[b] = h[b]
            H[a, b] = (f(th + ea + eb) - f(th + ea - eb) - f(th - ea + eb) + f(th - ea - eb)) / (4 * h[a] * h[b])
    cov = np.linalg.inv(H)
    se_v = []
    for p in (1e-3, 1e-6):
        q = lambda t: genextreme.isf(p, -t[2], loc=t[0], scale=t[1])
        g = np.array([(q(th + e) - q(th - e)) / (2 * e.sum()) for e in np.diag(h)])
        se_v.append(np.sqrt(g @ cov @ g))
    return np.concatenate([np.sqrt(np.diag(cov)), se_v])


def cfloat(v):
    """float32 value as a C float literal that round-trips."""
    t = "%.9g" % v
    if "." not in t and "e" not in t and "n" not in t:
        t += ".0"
    return t + "f"


def fmt(v):
    return repr(float(v))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="tests/unit/gev_vectors.h")
    args = ap.parse_args()
    rng = np.random.default_rng(SEED)
    out = []
    w = out.append
    w("/* gev_vectors.h - reference vectors for the GEV tests, written by")
    w(" *     python3 tools/gev_vectors.py --out tests/unit/gev_vectors.h")
    w(" * (numpy %s, scipy %s). Do not edit. scipy genextreme c = -xi. */" % (np.__version__, __import__("scipy").__version__))
    w("#ifndef CRPFB_GEV_VECTORS_H")
    w("#define CRPFB_GEV_VECTORS_H")
    w("")
    w("typedef struct { double xi_true; size_t n; const float *x;")
    w("                 double mu, sigma, xi, nll, se_mu, se_sigma, se_xi;")
    w("                 double se_thr_1e3, se_thr_1e6; /* delta-method SE of the threshold */")
    w("} gev_fit_vector;")
    w("typedef struct { double mu, sigma, xi, pfa, isf; } gev_thr_vector;")
    w("typedef struct { double mu, sigma, xi, x, cdf, pdf; } gev_dist_vector;")
    w("")
    fits = []
    k = 0
    for xi in FIT_XI:
        for n in FIT_N:
            x = genextreme.rvs(-xi, loc=FIT_MU, scale=FIT_SIGMA, size=n, random_state=rng)
            x = x.astype(np.float32).astype(np.float64)
            mu, sg, xh, f = tight_mle(x)
            se = fd_se(x, mu, sg, xh)
            name = "gev_data_%d" % k
            w("static const float %s[%d] = {" % (name, n))
            for i in range(0, n, 8):
                w("    " + ", ".join(cfloat(v) for v in x[i:i + 8]) + ",")
            w("};")
            fits.append((xi, n, name, mu, sg, xh, f, se))
            print("xi %+.1f n %5d: mu %.8f sigma %.8f xi %+.8f nll %.8f se %s" % (xi, n, mu, sg, xh, f, se))
            k += 1
    w("")
    w("static const gev_fit_vector gev_fit_vectors[] = {")
    for xi, n, name, mu, sg, xh, f, se in fits:
        w("    {%s, %d, %s, %s, %s, %s, %s, %s, %s, %s, %s, %s}," % (
            fmt(xi), n, name, fmt(mu), fmt(sg), fmt(xh), fmt(f), fmt(se[0]), fmt(se[1]), fmt(se[2]),
            fmt(se[3]), fmt(se[4])))
    w("};")
    w("")
    thr = []
    pfas = [0.5, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9]
    for xi in [-0.4, -0.3, -0.1, -1e-6, -1e-12, 0.0, 1e-12, 1e-6, 0.1, 0.3, 0.5]:
        for mu, sg in [(50.0, 3.0), (0.125, 0.75)]:
            mu32, sg32, xi32 = (float(np.float32(v)) for v in (mu, sg, xi))
            for p in pfas:
                thr.append((mu32, sg32, xi32, p, genextreme.isf(p, -xi32, loc=mu32, scale=sg32)))
    w("static const gev_thr_vector gev_thr_vectors[] = {")
    for t in thr:
        w("    {%s}," % ", ".join(fmt(v) for v in t))
    w("};")
    w("")
    dist = []
    for xi in [-0.3, -1e-12, 0.0, 1e-9, 0.2]:
        mu32, sg32, xi32 = (float(np.float32(v)) for v in (10.0, 2.0, xi))
        for q in [1e-6, 0.01, 0.2, 0.5, 0.8, 0.99, 1 - 1e-6]:
            xq = float(np.float32(genextreme.ppf(q, -xi32, loc=mu32, scale=sg32)))
            dist.append((mu32, sg32, xi32, xq, genextreme.cdf(xq, -xi32, loc=mu32, scale=sg32),
                         genextreme.pdf(xq, -xi32, loc=mu32, scale=sg32)))
    w("static const gev_dist_vector gev_dist_vectors[] = {")
    for t in dist:
        w("    {%s}," % ", ".join(fmt(v) for v in t))
    w("};")
    w("")
    w("#endif")
    with open(args.out, "w") as fh:
        fh.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
