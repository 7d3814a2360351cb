"""Shared pieces of the paper reproduction scripts (docs/spec.md §8).

Scale: every script has a default scale that runs in minutes and --full for
the paper's (10^5 H0 windows, 2,000 signals per point). Results go to
docs/results/ (PNG + markdown), each stating the scale it was run at.
"""

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "tools" / "python"))

import crpfb  # noqa: E402
from crpfb import signals  # noqa: E402

RESULTS = REPO / "docs" / "results"
CACHE = REPO / "build" / "paper-cache"
SNRS = list(range(-16, -6))          # -16 .. -7 dB
PFA = 1e-3
# the scripts take thresholds from the metrics they collect: a Detector of
# theirs decides nothing (threshold +inf, never detect)
METRICS_ONLY = float("inf")
NOISE_SHAPE = 0.5

# The three experiments: signal, duration, CRPFB preset, CRPF-detector particles
SIMS = {
    "sim1": dict(signal="s1", T=0.5, preset="sim1", crpf_particles=200),
    "sim2": dict(signal="s1", T=1.0, preset="sim2", crpf_particles=400),
    "sim3": dict(signal="s2", T=1.0, preset="sim3", crpf_particles=800),
}
DETECTORS = ("CRPFB", "CRPF-detector")


def parse_args(description, default_h0, default_h1, extra=None):
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--full", action="store_true",
                   help="the paper's scale (10^5 H0 windows, 2,000 signals per point)")
    p.add_argument("--h0", type=int, default=None, help="H0 windows per threshold")
    p.add_argument("--h1", type=int, default=None, help="signals per point")
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--threads", type=int, default=1, help="library threads (default 1)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    if extra:
        extra(p)
    a = p.parse_args()
    if a.h0 is None:
        a.h0 = 100_000 if a.full else default_h0
    if a.h1 is None:
        a.h1 = 2000 if a.full else default_h1
    a.scale = "full (paper)" if a.full else "reduced"
    return a


class Progress:
    """A one-line progress bar on stderr (also written to $CRPFB_PROGRESS_LOG)."""

    def __init__(self, total, label, quiet=False):
        self.total = max(int(total), 1)
        self.label = label
        self.n = 0
        self.t0 = time.time()
        self.quiet = quiet
        self.last = 0.0
        self.log = os.environ.get("CRPFB_PROGRESS_LOG")

    def update(self, k=1):
        self.n += k
        now = time.time()
        if now - self.last < 0.5 and self.n < self.total:
            return
        self.last = now
        frac = self.n / self.total
        el = now - self.t0
        eta = el / frac - el if frac > 0 else 0.0
        bar = "#" * int(30 * frac)
        line = (f"\r{self.label:<28} [{bar:<30}] {100 * frac:5.1f}% "
                f"{self.n}/{self.total} {el:6.0f}s eta {eta:5.0f}s")
        if not self.quiet:
            sys.stderr.write(line)
            if self.n >= self.total:
                sys.stderr.write("\n")
            sys.stderr.flush()
        if self.log and (self.n >= self.total or int(el) % 10 == 0):
            with open(self.log, "a") as f:
                f.write(line.strip() + "\n")


def config(sim, detector, **kw):
    s = SIMS[sim]
    make = getattr(crpfb.Config, s["preset"])
    if detector == "CRPFB":
        return make(**kw)
    # CRPF-detector: one CRPF with many particles, resampling, prior over the whole window
    base = dict(filters=1, particles=s["crpf_particles"], prior=crpfb.PRIOR_FULL)
    if sim == "sim3":
        base.update(blocks=1, subs_per_block=16)
    base.update(kw)
    return make(**base)


def detector(sim, det_name, threads=1, **kw):
    d = crpfb.Detector(config(sim, det_name, **kw), threshold=METRICS_ONLY)
    d.set_threads(threads)
    return d


def signal(sim, rng, snr_db, T=None, b=0.6):
    s = SIMS[sim]
    T = s["T"] if T is None else T
    if s["signal"] == "s1":
        return signals.s1(rng, T, snr_db, b=b)
    return signals.s2(rng, T, snr_db)


def noise(rng, n):
    return signals.cgg_noise(rng, n, shape=NOISE_SHAPE)


def h0_metrics(det, n, rng, progress=None):
    out = np.empty(n)
    L = det.window_length
    for i in range(n):
        out[i] = det.metric(noise(rng, L))
        if progress:
            progress.update()
    return out


def cached_h0(key, det, n, seed, quiet=False):
    """H0 metrics of a detector, cached under build/paper-cache (keyed by config)."""
    CACHE.mkdir(parents=True, exist_ok=True)
    cfg = det.cfg.as_dict()
    tag = "_".join(f"{k}={cfg[k]}" for k in sorted(cfg)) + f"_n={n}_seed={seed}"
    import hashlib
    h = hashlib.sha1(tag.encode()).hexdigest()[:16]
    path = CACHE / f"h0_{key}_{h}.npy"
    if path.exists():
        return np.load(path)
    rng = np.random.default_rng([seed, int(h, 16) % (2 ** 32)])
    x = h0_metrics(det, n, rng, Progress(n, f"H0 {key}", quiet))
    np.save(path, x)
    return x


def empirical_threshold(h0, pfa=PFA):
    """The (1 - pfa) quantile of the H0 metrics (the paper's numerical method)."""
    return float(np.quantile(h0, 1.0 - pfa, method="higher"))


def rmse(f_true, f_hat):
    return float(np.sqrt(np.mean((np.asarray(f_true) - np.asarray(f_hat)) ** 2)))


def write_md(name, title, scale_lines, body):
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / f"{name}.md"
    with open(path, "w") as f:
        f.write(f"# {title}\n\n")
        for s in scale_lines:
            f.write(f"- {s}\n")
        f.write("\n" + body.rstrip() + "\n")
    return path


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join(str(x) for x in r) + " |")
    return "\n".join(out)


def save_json(name, obj):
    RESULTS.mkdir(parents=True, exist_ok=True)
    with open(RESULTS / f"{name}.json", "w") as f:
        json.dump(obj, f, indent=1, default=float)


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as p
    return p


def gev_tools():
    """(fit, threshold, source): the library's GEV when built, else scipy."""
    try:
        if crpfb.gev_available():
            # the estimate is kept when the fit stops at its iteration limit
            def fit(x):
                return crpfb.gev_fit(x, allow_no_convergence=True)
            return fit, crpfb.gev_threshold, "library (crpfb_gev_fit)"
    except Exception:
        pass
    from crpfb import gev
    return gev.scipy_fit, gev.scipy_threshold, "scipy.stats.genextreme (library GEV absent)"
