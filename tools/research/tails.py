"""Tail estimators for the detection threshold, judged by the false-alarm rate
they deliver.

A pool of H0 metrics (raw float32, window order, as gen_threshold_table
--psi-dir writes them) is cut into disjoint groups of n windows. Every
estimator turns one group into a threshold for P_fa = pfa; its realised false
alarm rate is the fraction of the pool *outside* that group above the
threshold. The table gives the mean realised rate over the groups, the
fraction of groups whose realised rate is <= pfa (coverage) and the spread of
the threshold.

    python3 tools/research/tails.py POOL.f32 [POOL2.f32 ...] [--n 1500] [--pfa 1e-3]
"""

import argparse
import sys
from pathlib import Path

import numpy as np
from scipy import stats

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import gev as cgev  # noqa: E402


def gev_plain(x, pfa):
    g = cgev.gev_fit(x, allow_no_convergence=True)
    return cgev.gev_threshold(g, pfa), g


def gev_paper(x, pfa):
    return gev_plain(x, pfa)[0]


gev_paper.__name__ = "GEV (paper)"


def gev_ucl(z):
    def f(x, pfa):
        v, g = gev_plain(x, pfa)
        return v + z * cgev.gev_threshold_se(g, pfa)
    f.__name__ = f"GEV + {z:g} se"
    return f


def gpd_pot(frac):
    """Peaks over the (1 - frac) order statistic, generalised Pareto by ML."""
    def f(x, pfa):
        xs = np.sort(x)
        k = int(round(frac * x.size))
        u = xs[x.size - k - 1]
        exc = xs[x.size - k:] - u
        c, _, s = stats.genpareto.fit(exc, floc=0.0)
        return float(u + stats.genpareto.isf(pfa / frac, c, scale=s))
    f.__name__ = f"GPD, top {100 * frac:g}%"
    return f


def empirical(x, pfa):
    return float(np.quantile(x, 1.0 - pfa, method="higher"))


def evaluate(pool, n, pfa, estimators):
    G = pool.size // n
    rows = []
    order = np.sort(pool)
    for est in estimators:
        thr = np.empty(G)
        real = np.empty(G)
        for g in range(G):
            grp = pool[g * n:(g + 1) * n]
            v = est(grp, pfa)
            v = v[0] if isinstance(v, tuple) else v
            thr[g] = v
            above_all = order.size - np.searchsorted(order, v, side="right")
            above_grp = int(np.sum(grp > v))
            real[g] = (above_all - above_grp) / (pool.size - n)
        rows.append(dict(name=getattr(est, "__name__", str(est)), mean_pfa=float(real.mean()),
                         sem_pfa=float(real.std(ddof=1) / np.sqrt(G)),
                         coverage=float(np.mean(real <= pfa)),
                         thr_mean=float(thr.mean()), thr_sd=float(thr.std(ddof=1)), groups=G))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("pools", nargs="+")
    ap.add_argument("--n", type=int, default=1500)
    ap.add_argument("--pfa", type=float, default=1e-3)
    ap.add_argument("--json", help="write the rows there")
    a = ap.parse_args()
    rows = []
    ests = [gev_paper, gev_ucl(1.0), gev_ucl(2.0), gpd_pot(0.05), gpd_pot(0.1), gpd_pot(0.2),
            exp_pot(0.02), exp_pot(0.05), exp_pot(0.1), gumbel, empirical]
    for path in a.pools:
        pool = np.fromfile(path, dtype=np.float32).astype(np.float64)
        emp = empirical(pool, a.pfa)
        rows.append((path, pool.size, evaluate(pool, a.n, a.pfa, ests)))
        print(f"# {path}: {pool.size} windows, empirical threshold {emp:.3f}")
        for r in rows[-1][2]:
            print(f"{r['name']:<18} realised/pfa={r['mean_pfa'] / a.pfa:6.3f} "
                  f"(sem {r['sem_pfa'] / a.pfa:.3f}) coverage={r['coverage']:.2f} "
                  f"thr={r['thr_mean']:.3f} sd={r['thr_sd']:.3f} groups={r['groups']}")
    if a.json:
        import json
        with open(a.json, "w") as f:
            json.dump(dict(n=a.n, pfa=a.pfa, pools=[dict(pool=Path(p).name, windows=w, rows=r)
                                                    for p, w, r in rows]), f, indent=1)
        plot(rows, a.pfa, a.n, Path(a.json).with_suffix(".png"))


def plot(rows, pfa, n, path):
    """Realised / asked false-alarm rate per estimator and pool, with the band."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = [r["name"] for r in rows[0][2]]
    fig, ax = plt.subplots(figsize=(9, 4))
    w = 0.8 / len(rows)
    for i, (p, _, rr) in enumerate(rows):
        x = np.arange(len(names)) + (i - (len(rows) - 1) / 2) * w
        ax.bar(x, [r["mean_pfa"] / pfa for r in rr], w,
               yerr=[2 * r["sem_pfa"] / pfa for r in rr], label=Path(p).stem)
    ax.axhspan(0.7, 1.2, color="green", alpha=0.12, label="band [0.7, 1.2]")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xticks(np.arange(len(names)))
    ax.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
    ax.set_ylim(0, 2.2)
    ax.set_ylabel("realised P_fa / asked")
    ax.set_title(f"Thresholds from {n} H0 windows at P_fa {pfa:g}: mean over disjoint groups (+-2 s.e.)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def exp_pot(frac):
    """Peaks over the (1 - frac) order statistic with an exponential tail
    (generalised Pareto with xi = 0): u + mean excess * ln(frac / pfa)."""
    def f(x, pfa):
        xs = np.sort(x)
        k = int(round(frac * x.size))
        u = xs[x.size - k - 1]
        return float(u + np.mean(xs[x.size - k:] - u) * np.log(frac / pfa))
    f.__name__ = f"exp tail, top {100 * frac:g}%"
    return f


def gumbel(x, pfa):
    """Gumbel (GEV with xi = 0) fitted to all metrics."""
    loc, sc = stats.gumbel_r.fit(x)
    return float(stats.gumbel_r.isf(pfa, loc, sc))


if __name__ == "__main__":
    main()
