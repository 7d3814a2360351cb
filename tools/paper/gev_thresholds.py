#!/usr/bin/env python3
"""Fig. 13 (GEV diagnostic plots for the sim2 CRPFB metric under H0: probability,
quantile, return level, density) and Fig. 14 (GEV-based against empirical threshold at
Pfa = 1e-2 and 1e-3, against the number of H0 metrics used for the fit).

    PYTHONPATH=tools/python python3 tools/paper/gev_thresholds.py [--full]

The empirical curve uses all H0 metrics of the pool (the paper: 10^5); the GEV of
Fig. 13 is fitted to 1,500 separate H0 metrics. Fig. 14: for each sample size n the
GEV threshold is averaged over --reps fits (the paper: 1,000), each to n metrics drawn
without replacement from the pool.
"""

import numpy as np

import common as C

NS = [100, 200, 300, 500, 1000, 1500, 2000, 3000, 5000]


def extra(p):
    p.add_argument("--reps", type=int, default=None, help="fits per sample size")


def run(a):
    fit, thr_fn, source = C.gev_tools()
    det = C.detector("sim2", "CRPFB", threads=a.threads)
    pool = C.cached_h0("sim2_CRPFB", det, a.h0, a.seed, a.quiet)
    fit_set = C.cached_h0("sim2_CRPFB_fit1500", det, 1500, a.seed + 1, a.quiet)
    g = fit(fit_set)
    out = {"scale": a.scale, "pool": int(pool.size), "gev_source": source,
           "fit": dict(mu=g.mu, sigma=g.sigma, xi=g.xi, nll=g.nll, converged=g.converged),
           "NS": NS, "reps": a.reps}
    gp = fit(pool)
    out["fit_pool"] = dict(mu=gp.mu, sigma=gp.sigma, xi=gp.xi, converged=gp.converged)
    out["gev_pool"] = {str(p): thr_fn(gp, p) for p in (1e-2, 1e-3)}
    out["empirical"] = {str(p): C.empirical_threshold(pool, p) for p in (1e-2, 1e-3)}
    # distribution-free 95% interval of the empirical quantile (order statistics)
    xs = np.sort(pool)
    out["empirical_ci"] = {}
    for p in (1e-2, 1e-3):
        n, q = xs.size, 1 - p
        lo = int(np.floor(n * q - 1.96 * np.sqrt(n * q * p)))
        hi = int(np.ceil(n * q + 1.96 * np.sqrt(n * q * p)))
        out["empirical_ci"][str(p)] = (float(xs[max(lo, 0)]), float(xs[min(hi, n - 1)]))
    out["gev1500"] = {str(p): thr_fn(g, p) for p in (1e-2, 1e-3)}
    rng = np.random.default_rng([a.seed, 14])
    prog = C.Progress(len(NS) * a.reps, "Fig. 14 GEV fits", a.quiet)
    stats = {}
    n_unconverged = 0
    for n in NS:
        v = {1e-2: [], 1e-3: []}
        for _ in range(a.reps):
            x = rng.choice(pool, size=min(n, pool.size), replace=False)
            gi = fit(x)
            n_unconverged += not gi.converged
            for p in v:
                v[p].append(thr_fn(gi, p))
            prog.update()
        stats[n] = {str(p): (float(np.mean(v[p])), float(np.std(v[p]))) for p in v}
    out["fig14"] = {str(n): s for n, s in stats.items()}
    out["unconverged_fits"] = n_unconverged
    return out, pool, fit_set, g


def plot(out, pool, g):
    plt = C.plt()
    from scipy import stats
    dist = stats.genextreme(-g.xi, loc=g.mu, scale=g.sigma)
    x = np.sort(pool)
    n = x.size
    p_emp = np.arange(1, n + 1) / (n + 1)
    sub = np.unique(np.r_[np.linspace(0, n - 1, 2000).astype(int), np.arange(max(n - 200, 0), n)])
    fig, axs = plt.subplots(2, 2, figsize=(10, 8.5))
    ax = axs[0, 0]
    ax.plot(p_emp[sub], dist.cdf(x[sub]), ".", ms=2)
    ax.plot([0, 1], [0, 1], "k-", lw=0.8)
    ax.set_xlabel("empirical")
    ax.set_ylabel("GEV model")
    ax.set_title("(a) probability plot")
    ax = axs[0, 1]
    ax.plot(dist.ppf(p_emp[sub]), x[sub], ".", ms=2)
    lo, hi = x[0], x[-1]
    ax.plot([lo, hi], [lo, hi], "k-", lw=0.8)
    ax.set_xlabel("GEV model quantile")
    ax.set_ylabel("empirical quantile")
    ax.set_title("(b) quantile plot")
    ax = axs[1, 0]
    # return level plot (Coles 2001): z_p against y_p = -log(1 - p) on a log axis
    yp_emp = -np.log(p_emp)
    ax.semilogx(yp_emp[sub], x[sub], ".", ms=2, label="empirical")
    pp = np.logspace(np.log10(0.5 / n), np.log10(0.999), 200)   # exceedance probabilities
    ax.semilogx(-np.log(1 - pp), dist.isf(pp), "r-", label="GEV model")
    ax.invert_xaxis()
    ax.set_xlabel("y_p = -log(1 - p), p = exceedance probability (log scale)")
    ax.set_ylabel("return level")
    ax.set_title("(c) return level plot")
    ax.legend()
    ax = axs[1, 1]
    ax.hist(pool, bins=80, density=True, alpha=0.5, label="empirical (histogram)")
    xs = np.linspace(x[0], x[-1], 400)
    ax.plot(xs, dist.pdf(xs), "r-", label="GEV model")
    ax.set_xlabel("Psi")
    ax.set_ylabel("density")
    ax.set_title("(d) density plot")
    ax.legend()
    fig.suptitle(f"Fig. 13 reproduction: sim2 CRPFB under H0, GEV fitted to 1,500 metrics "
                 f"({out['gev_source']}), empirical from {n} ({out['scale']})", fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig13_gev_diagnostics.png", dpi=110)
    plt.close(fig)

    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    for ax, p, t in zip(axs, ("0.01", "0.001"), ("(a) Pfa = 1e-2", "(b) Pfa = 1e-3")):
        m = np.array([out["fig14"][str(k)][p][0] for k in NS])
        s = np.array([out["fig14"][str(k)][p][1] for k in NS])
        ax.plot(NS, m, "o-", label=f"GEV (mean of {out['reps']} fits)")
        ax.fill_between(NS, m - s, m + s, alpha=0.2, label="GEV +- 1 std")
        ax.axhline(out["empirical"][p], color="k", ls="--",
                   label=f"empirical ({out['pool']} H0)")
        ax.set_xscale("log")
        ax.set_xlabel("H0 metrics used for the GEV fit")
        ax.set_ylabel("threshold V_T")
        ax.set_title(t)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Fig. 14 reproduction: sim2 CRPFB, GEV vs empirical threshold ({out['scale']})",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(C.RESULTS / "fig14_gev_vs_empirical.png", dpi=110)
    plt.close(fig)


def write(out, pool, g):
    from scipy import stats
    lines = [f"scale: {out['scale']}: empirical thresholds from {out['pool']} sim2 CRPFB H0 "
             f"metrics; Fig. 13 GEV fitted to 1,500 separate H0 metrics; Fig. 14 averages "
             f"{out['reps']} fits per sample size, samples drawn without replacement from the pool",
             f"GEV routines: {out['gev_source']}",
             f"fits that stopped without the library's convergence flag (estimate kept): "
             f"{out['unconverged_fits']} of {len(NS) * out['reps']}",
             "produced by `tools/paper/gev_thresholds.py`"]
    f = out["fit"]
    ks = stats.kstest(pool, stats.genextreme(-g.xi, loc=g.mu, scale=g.sigma).cdf)
    body = (f"\n## Fig. 13: GEV fitted to 1,500 H0 metrics\n\n"
            f"mu = {f['mu']:.4f}, sigma = {f['sigma']:.4f}, xi = {f['xi']:.4f} "
            f"(scipy c = {-f['xi']:.4f}), converged = {f['converged']}; Kolmogorov-Smirnov "
            f"distance to the {out['pool']} pooled H0 metrics: {ks.statistic:.4f} "
            f"(p = {ks.pvalue:.3g}).\n\n")
    fp = out["fit_pool"]
    ks_pool = stats.kstest(pool, stats.genextreme(-fp["xi"], loc=fp["mu"], scale=fp["sigma"]).cdf)
    body += (f"GEV fitted to the whole pool instead: mu = {fp['mu']:.4f}, sigma = "
             f"{fp['sigma']:.4f}, xi = {fp['xi']:.4f}; Kolmogorov-Smirnov distance "
             f"{ks_pool.statistic:.4f} (p = {ks_pool.pvalue:.3g}, parameters estimated from "
             f"the same data, so the p-value is optimistic).\n\n")
    rows = [[p, f"{out['empirical'][p]:.3f}", f"{out['gev1500'][p]:.3f}",
             f"{100 * (out['gev1500'][p] / out['empirical'][p] - 1):+.2f}%",
             f"{out['gev_pool'][p]:.3f}",
             f"{100 * (out['gev_pool'][p] / out['empirical'][p] - 1):+.2f}%"]
            for p in ("0.01", "0.001")]
    body += C.md_table(["Pfa", "empirical", "GEV (1,500)", "difference", "GEV (pool)",
                        "difference"], rows) + "\n"
    body += ("\nRealised false-alarm rate on the pool of the GEV (1,500) threshold: " +
             ", ".join(f"nominal {p}: {np.mean(pool > out['gev1500'][p]):.5f}"
                       for p in ("0.01", "0.001")) + ".\n")
    body += "\n## Fig. 14: mean (std) of the GEV threshold against the fit's sample size\n\n"
    rows = []
    for n in NS:
        r = out["fig14"][str(n)]
        rows.append([n] + [f"{r[p][0]:.3f} ({r[p][1]:.3f})" for p in ("0.01", "0.001")])
    rows.append(["empirical"] + [f"{out['empirical'][p]:.3f}" for p in ("0.01", "0.001")])
    rows.append(["empirical, 95% interval"] +
                [f"{out['empirical_ci'][p][0]:.3f} .. {out['empirical_ci'][p][1]:.3f}"
                 for p in ("0.01", "0.001")])
    body += C.md_table(["n", "Pfa = 1e-2", "Pfa = 1e-3"], rows) + "\n"
    C.write_md("gev_thresholds", "Fig. 13 and Fig. 14: GEV model of the H0 metric", lines, body)
    C.save_json("gev_thresholds", out)


def main():
    a = C.parse_args(__doc__, default_h0=20_000, default_h1=0, extra=extra)
    if a.reps is None:
        a.reps = 1000 if a.full else 100
    out, pool, fit_set, g = run(a)
    plot(out, pool, g)
    write(out, pool, g)
    print((C.RESULTS / "gev_thresholds.md").read_text())


if __name__ == "__main__":
    main()
