"""Reference model of the CRPFB detector in numpy (double precision).

Written from docs/spec.md §2–6 and docs/algorithm.md, independently of the
C sources, so that the library can be checked filter by filter: with the same
seed the counter-based generator (crpfb.philox) gives the same bank.

Vectorised across the filters of a block (and across particles for N > 1).

    cfg = RefConfig.sim2(filters=64)
    res = run(cfg, z)          # z: complex array of window_length(cfg) samples
    res.costs[p]               # cumulated cost of every filter of block p
    res.metric, res.winner, res.freq, res.chirp, res.local, res.dcost
"""

from dataclasses import dataclass, field, replace, fields

import numpy as np

from . import philox
from .philox import STREAM_INIT, STREAM_PROPAGATE, STREAM_RESAMPLE

PRIOR_FULL = 0
PRIOR_COND1 = 1
PRIOR_COND2 = 2
PRIOR_COND3 = 3


@dataclass
class RefConfig:
    """Same field names and meanings as the C crpfb_config."""
    sample_rate: float = 512.0
    samples_per_sub: int = 32
    subs_per_block: int = 16
    blocks: int = 1
    filters: int = 2000
    particles: int = 1
    f_min: float = -80.0
    f_max: float = 80.0
    c_min: float = -120.0
    c_max: float = 120.0
    prior: int = PRIOR_COND2
    sigma_v: float = 5.0
    q: int = 5
    seed: int = 0

    # The paper's experiments, docs/spec.md §8.
    @classmethod
    def sim1(cls, **kw):
        base = cls(subs_per_block=8, prior=PRIOR_COND1)
        return replace(base, **kw)

    @classmethod
    def sim2(cls, **kw):
        return replace(cls(), **kw)

    @classmethod
    def sim3(cls, **kw):
        base = cls(subs_per_block=4, blocks=4, f_min=-40.0, f_max=40.0,
                   c_min=-260.0, c_max=260.0, prior=PRIOR_COND3)
        return replace(base, **kw)

    @classmethod
    def from_any(cls, cfg):
        """From an object (the binding's Config) or a mapping with these fields."""
        if isinstance(cfg, cls):
            return cfg
        names = [f.name for f in fields(cls)]
        if isinstance(cfg, dict):
            return cls(**{n: cfg[n] for n in names if n in cfg})
        return cls(**{n: getattr(cfg, n) for n in names})

    @property
    def window_length(self):
        return self.blocks * self.subs_per_block * self.samples_per_sub


@dataclass
class RefResult:
    metric: float
    winner: np.ndarray   # [P]
    freq: np.ndarray     # [P*K]
    chirp: np.ndarray    # [P*K]
    local: np.ndarray    # [P*K]
    dcost: np.ndarray    # [P*K]
    costs: np.ndarray    # [P, M]
    energy: np.ndarray   # [P*K]
    if_curve: np.ndarray = field(default=None)  # [P*K*L]


def window_length(cfg):
    return RefConfig.from_any(cfg).window_length


def initial_state(cfg, p):
    """Initial (f, c) of all particles of block p, arrays [M, N]."""
    M, N = cfg.filters, cfg.particles
    m = np.arange(M, dtype=np.uint32)[:, None]
    i = np.arange(N, dtype=np.uint32)[None, :]
    w = philox.draw(cfg.seed, i, m, 0, p, STREAM_INIT)
    span = cfg.f_max - cfg.f_min
    if cfg.prior == PRIOR_FULL:
        f0 = cfg.f_min + span * philox.uniform(w[0])
    else:
        # one exact start value x_val per filter: word 0 of particle counter 0
        w_first = philox.draw(cfg.seed, np.uint32(0), m, 0, p, STREAM_INIT)
        f0 = np.broadcast_to(cfg.f_min + span * philox.uniform(w_first[0]), (M, N))
    if cfg.prior in (PRIOR_FULL, PRIOR_COND1):
        lo = np.full((M, N), float(cfg.c_min))
        hi = np.full((M, N), float(cfg.c_max))
    else:
        # condition 2 (and 3, per block): keep f0 + c0 t inside the view over the block
        T = cfg.subs_per_block * cfg.samples_per_sub / cfg.sample_rate
        lo = np.maximum((cfg.f_min - f0) / T, cfg.c_min)
        hi = np.minimum((cfg.f_max - f0) / T, cfg.c_max)
    c0 = lo + (hi - lo) * philox.uniform(w[1])
    return np.array(f0, dtype=np.float64), np.array(c0, dtype=np.float64)


def propagation_normal(seed, i, m, k, p):
    """The standard normal of particle slot i, filter m, step k >= 1 of block p.

    One generator block serves four steps (docs/algorithm.md): with g = (k-1) >> 2 and
    s = (k-1) & 3, the block of counter (i, m, g, PROPAGATE) gives the Box-Muller pairs
    (w0, w1), (w2, w3) and the normal is
    [r01 cos t01, r01 sin t01, r23 cos t23, r23 sin t23][s],
    r = sqrt(-2 ln uniform(wa)), t = 2 pi uniform(wb).
    """
    g, s = (k - 1) >> 2, (k - 1) & 3
    w = philox.draw(seed, i, m, g, p, STREAM_PROPAGATE)
    a, b = (w[0], w[1]) if s < 2 else (w[2], w[3])
    r = np.sqrt(-2.0 * np.log(philox.uniform(a)))
    t = 2.0 * np.pi * philox.uniform(b)
    return r * (np.cos(t) if s % 2 == 0 else np.sin(t))


def correlate(zk, f, c, fs):
    """|<z_k, h(f, c)>|^2 for arrays f, c of any shape; h unit-norm LFM atom."""
    L = zk.shape[-1]
    tau = np.arange(L) / fs
    # phase in turns: f tau + c tau^2 / 2
    ph = f[..., None] * tau + c[..., None] * (0.5 * tau * tau)
    ph = ph - np.floor(ph)
    h_conj = np.exp(-2j * np.pi * ph)
    a = (h_conj @ zk) / np.sqrt(L)
    return a.real ** 2 + a.imag ** 2


def resample_indices(cost, u, q):
    """Multinomial resampling by inverse CDF, per filter (rows).

    cost [M, N] costs after the previous step, u [M, N] uniforms of draws j.
    With C' = max(C, 0): weights ((C'_min + d) / (C'_i + d))^q, d = 1e-6 max(C'_max, 1e-30).
    Returns indices [M, N]: the first i with cumsum(w)_i > u sum(w), else N-1.
    """
    N = cost.shape[1]
    # costs clamped at zero (rounding can leave a tiny negative cost for a perfect match)
    cost = np.maximum(cost, 0.0)
    cmin = cost.min(axis=1, keepdims=True)
    cmax = cost.max(axis=1, keepdims=True)
    delta = 1e-6 * np.maximum(cmax, 1e-30)
    w = ((cmin + delta) / (cost + delta)) ** int(q)
    cw = np.cumsum(w, axis=1)
    target = u * cw[:, -1:]
    idx = np.sum(cw[:, None, :] <= target[:, :, None], axis=2)
    return np.minimum(idx, N - 1)


def run_block(cfg, zb, p, record_all=False):
    """One block: zb [K, L] complex. Returns per-filter cumulated costs [M],
    the estimate sequences of every filter: f, c, local, dcost, each [M, K], and
    the energies ||z_k||^2 [K]. With record_all, a seventh item: a dict of every
    particle's f, c, cumulated cost C, local and dcost after each step, [M, N, K]."""
    M, N, K = cfg.filters, cfg.particles, cfg.subs_per_block
    fs = float(cfg.sample_rate)
    dT = cfg.samples_per_sub / fs
    energy = np.sum(zb.real ** 2 + zb.imag ** 2, axis=1)
    f, c = initial_state(cfg, p)
    C = np.zeros((M, N))
    Ccum = np.zeros(M)
    est_f = np.empty((M, K))
    est_c = np.empty((M, K))
    est_l = np.empty((M, K))
    est_d = np.empty((M, K))
    m_idx = np.arange(M, dtype=np.uint32)[:, None]
    i_idx = np.arange(N, dtype=np.uint32)[None, :]
    rows = np.arange(M)[:, None]
    if record_all:
        rec = {n: np.empty((M, N, K)) for n in ("f", "c", "C", "local", "dcost")}
    for k in range(K):
        if k >= 1:
            if N > 1:
                wr = philox.draw(cfg.seed, i_idx, m_idx, k, p, STREAM_RESAMPLE)
                idx = resample_indices(C, philox.uniform(wr[0]), cfg.q)
                f, c, C = f[rows, idx], c[rows, idx], C[rows, idx]
            v = cfg.sigma_v * propagation_normal(cfg.seed, i_idx, m_idx, k, p)
            f = f + dT * c + (dT / 2) * v
            c = c + v
        loc = correlate(zb[k], f, c, fs)
        dc = energy[k] - loc
        C = C + dc
        if record_all:
            for n, v in (("f", f), ("c", c), ("C", C), ("local", loc), ("dcost", dc)):
                rec[n][:, :, k] = v
        best = np.argmin(C, axis=1)  # lowest index on ties
        r = np.arange(M)
        Ccum += dc[r, best]
        est_f[:, k] = f[r, best]
        est_c[:, k] = c[r, best]
        est_l[:, k] = loc[r, best]
        est_d[:, k] = dc[r, best]
    if record_all:
        return Ccum, est_f, est_c, est_l, est_d, energy, rec
    return Ccum, est_f, est_c, est_l, est_d, energy


def run(cfg, z):
    """Process one window z (complex, P*K*L samples) like crpfb_process."""
    cfg = RefConfig.from_any(cfg)
    P, K, L = cfg.blocks, cfg.subs_per_block, cfg.samples_per_sub
    z = np.asarray(z, dtype=np.complex128).reshape(P, K, L)
    costs = np.empty((P, cfg.filters))
    winner = np.empty(P, dtype=np.int64)
    freq, chirp, local, dcost, energy = (np.empty(P * K) for _ in range(5))
    for p in range(P):
        Ccum, ef, ec, el, ed, en = run_block(cfg, z[p], p)
        costs[p] = Ccum
        mw = int(np.argmin(Ccum))  # lowest m on ties
        winner[p] = mw
        sl = slice(p * K, (p + 1) * K)
        freq[sl], chirp[sl], local[sl], dcost[sl] = ef[mw], ec[mw], el[mw], ed[mw]
        energy[sl] = en
    metric = float(np.sum(local))
    tau = np.arange(L) / cfg.sample_rate
    if_curve = (freq[:, None] + chirp[:, None] * tau).ravel()
    return RefResult(metric=metric, winner=winner, freq=freq, chirp=chirp,
                     local=local, dcost=dcost, costs=costs, energy=energy,
                     if_curve=if_curve)


def trajectory(cfg, p, m):
    """(f_k, c_k), k = 0..K-1, of filter m of block p for N == 1 (data-free)."""
    cfg = replace(RefConfig.from_any(cfg), filters=int(m) + 1, particles=1)
    K = cfg.subs_per_block
    dT = cfg.samples_per_sub / cfg.sample_rate
    f, c = initial_state(cfg, p)
    f, c = float(f[m, 0]), float(c[m, 0])
    fs, cs = np.empty(K), np.empty(K)
    for k in range(K):
        if k >= 1:
            v = cfg.sigma_v * float(propagation_normal(cfg.seed, 0, m, k, p))
            f = f + dT * c + (dT / 2) * v
            c = c + v
        fs[k], cs[k] = f, c
    return fs, cs
