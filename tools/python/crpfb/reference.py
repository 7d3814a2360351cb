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

import math
from dataclasses import dataclass, field, replace, fields

import numpy as np

from . import philox
from .philox import STREAM_INIT, STREAM_PROPAGATE, STREAM_RESAMPLE
from .constants import (  # noqa: F401 (re-exported)
    PRIOR_FULL, PRIOR_COND1, PRIOR_COND2, PRIOR_COND3,
    EVAL_EXACT, EVAL_GRID, ALGO_BANK, ALGO_FB_CRPF,
    ALGO_CHIRPLET_CHAIN, RESAMPLE_MULTINOMIAL, RESAMPLE_SYSTEMATIC, RESAMPLE_LOCAL,
    RESAMPLE_RNA, RESAMPLE_IMH, BACKWARD_COPY, BACKWARD_GAUSS,
    TV_CURVE, TV_FREQ, TV_CHIRP)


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
    seed: int = 1             # crpfb_config_sim1/2/3's (src/core/config.c)
    followup_candidates: int = 0
    followup_spans: int = 0
    followup_freq_cells: int = 0
    followup_chirp_cells: int = 0
    followup_levels: int = 0
    followup_bank_weight: float = 0.0
    evaluation: int = EVAL_EXACT
    grid_df: float = 0.0
    grid_dc: float = 0.0
    # crpfb_algo.h: which detector and its options; 0 selects each default
    algorithm: int = 0        # ALGO_BANK, ALGO_FB_CRPF, ALGO_CHIRPLET_CHAIN
    resampler: int = 0        # RESAMPLE_*
    groups: int = 0
    imh_steps: int = 0
    rna_exchange: float = 0.0
    backward: int = 0
    tv_kind: int = 0
    chain_df: float = 0.0
    chain_dc: float = 0.0
    chain_jump_f: int = 0
    chain_jump_c: int = 0
    front_end_shape: float = 0.0  # 0 or 1: linear; [0.5, 1): CGG(s) front end
    front_end_adaptive: int = 0   # 1 (with shape 0): the shape estimated per window
    front_end_real_input: int = 0  # 1: samples a real signal times a phasor (audio, mixed)
    front_end_known_power: int = 0  # 1: windows read as Gaussian at the set noise power
    front_end_h0_mean: float = 0.0  # with known power: a linear window's metric mapped
    front_end_h0_sd: float = 0.0    # onto these noise-only moments (linear_metric)
    followup_whole: int = 0       # 1: the follow-up's whole-block level
    followup_keep: int = 0        # candidates past the first level (0: all)
    whiten_order: int = 0         # prediction order of the whitening stage (0: off)
    whiten_memory: int = 0        # windows its background remembers (0: 64)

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
    def beyond_paper(cls, **kw):
        """sim2 with the follow-up and the front end for CGG(0.5) noise
        (crpfb_config_beyond_paper)."""
        base = cls(followup_candidates=8, followup_spans=2, followup_freq_cells=4,
                   followup_chirp_cells=4, followup_levels=3, followup_whole=1,
                   followup_bank_weight=1.0, front_end_shape=0.5)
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
    tv: float = 0.0
    front_end_linear: bool = False  # went linear at the told power (goes_linear)
    model: list = field(default=None)  # per block: the follow-up winner's refined model
                                       # (S' x 4 IF coefficients), or None without it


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


def grid_steps(cfg):
    """(R, df, dc) of the grid evaluation (docs/algorithm.md): f on multiples of
    df = fs / (R L), R = 4 unless grid_df sets it; c on multiples of
    dc = grid_dc, or fs^2 / (2 R L^2)."""
    cfg = RefConfig.from_any(cfg)
    fs, L = float(cfg.sample_rate), cfg.samples_per_sub
    R = 4 if cfg.grid_df == 0 else int(round(fs / (cfg.grid_df * L)))
    dc = cfg.grid_dc if cfg.grid_dc > 0 else fs * fs / (2.0 * R * L * L)
    return R, fs / (R * L), dc


def small_grid_states(cfg, p):
    """States (f [K, M], c [K, M]) of the grid in little memory (CRPFB_GRID_SMALL,
    docs/grid.md) for block p: f in units fs / 2^16 (wrapped at fs), c in units
    dc / 2^s (s the largest <= 15 with (C / dc) 2^s + K + 1 <= 32767, C the
    states' chirp bound); per step the normal rounded to c's unit, c += v and
    f += round(hp (2c + v)), hp = dT (dc / 2^s) / (2 fs / 2^16); one Box-Muller
    pair per two steps (the exact bank's normals). Returned in Hz and Hz/s."""
    cfg = RefConfig.from_any(cfg)
    _, df, dc = grid_steps(cfg)
    M, K = cfg.filters, cfg.subs_per_block
    fs = float(cfg.sample_rate)
    dT = cfg.samples_per_sub / fs
    C, _ = state_bounds(cfg)
    s = 15
    while s > 0 and not (C / dc * 2.0 ** s + K + 1 <= 32767.0):
        s -= 1
    uc, uf = dc / 2.0 ** s, fs / 65536.0
    hp = 0.5 * dT * uc / uf
    f0, c0 = initial_state(cfg, p)
    f16 = np.mod(np.round(f0[:, 0] / uf), 65536).astype(np.int64)
    c16 = np.round(c0[:, 0] / uc).astype(np.int64)
    m_idx = np.arange(M, dtype=np.uint32)
    fk, ck = np.empty((K, M)), np.empty((K, M))
    for k in range(K):
        if k >= 1:
            v = cfg.sigma_v * propagation_normal(cfg.seed, np.uint32(0), m_idx, k, p)
            q = np.round(v / uc).astype(np.int64)
            f16 = np.mod(f16 + np.round(hp * (2 * c16 + q)).astype(np.int64), 65536)
            c16 = c16 + q
        fk[k], ck[k] = f16 * uf, c16 * uc
    return fk, ck


def grid_costs(cfg, zb, p, small=False):
    """Grid costs [M] of the one-particle filters of block p: the sum over k of
    ||z_k||^2 - |<z_k, h(f^, c^)>|^2, (f^, c^) the state rounded to the grid
    (the nearest multiples of df and dc), correlated directly. small: the
    states of the grid in little memory (small_grid_states)."""
    cfg = RefConfig.from_any(cfg)
    _, df, dc = grid_steps(cfg)
    M, K = cfg.filters, cfg.subs_per_block
    fs = float(cfg.sample_rate)
    dT = cfg.samples_per_sub / fs
    energy = np.sum(zb.real ** 2 + zb.imag ** 2, axis=1)
    if small:
        fk, ck = small_grid_states(cfg, p)
        cost = np.zeros(M)
        for k in range(K):
            cost += energy[k] - correlate(zb[k], np.round(fk[k] / df) * df, np.round(ck[k] / dc) * dc, fs)
        return cost
    f, c = initial_state(cfg, p)
    f, c = f[:, 0], c[:, 0]
    m_idx = np.arange(M, dtype=np.uint32)
    cost = np.zeros(M)
    for k in range(K):
        if k >= 1:
            v = cfg.sigma_v * propagation_normal(cfg.seed, np.uint32(0), m_idx, k, p)
            f = f + dT * c + (dT / 2) * v
            c = c + v
        cost += energy[k] - correlate(zb[k], np.round(f / df) * df, np.round(c / dc) * dc, fs)
    return cost


def _weights(cost, q):
    """mu weights of one set of costs, relative to its best (docs/baselines.md §0)."""
    cost = np.maximum(cost, 0.0)
    delta = 1e-6 * max(cost.max(), 1e-30)
    return ((cost.min() + delta) / (cost + delta)) ** int(q)


def _first_above(cw, target):
    """Index of the first cw > target (len(cw) - 1 if none), per target."""
    return np.minimum(np.searchsorted(cw, target, side="right"), cw.size - 1)


def groups_of(cfg):
    """Resampling groups: cfg.groups, or the scheme's default."""
    N = cfg.particles
    if cfg.groups:
        return cfg.groups
    return {RESAMPLE_LOCAL: N, RESAMPLE_RNA: max(N // 4, 1),
            RESAMPLE_IMH: max(N // 2, 1)}.get(cfg.resampler, 1)


def _group_bounds(N, G):
    return [(g * N // G, (g + 1) * N // G) for g in range(G)]


def _u(cfg, i, m, k, p, word=0):
    return philox.uniform(philox.draw(cfg.seed, np.uint32(i), np.uint32(m), k, p,
                                      STREAM_RESAMPLE)[word])


def resample_one(cfg, C, m, k, p):
    """Ancestor of every slot of filter m before step counter k (one row of costs)."""
    N = C.size
    scheme = cfg.resampler
    if scheme == RESAMPLE_MULTINOMIAL:
        return resample_indices(C[None, :], _u(cfg, np.arange(N), m, k, p)[None, :], cfg.q)[0]
    if scheme == RESAMPLE_IMH:
        return _imh(cfg, C, m, k, p)
    G = 1 if scheme == RESAMPLE_SYSTEMATIC else groups_of(cfg)
    idx = np.empty(N, dtype=np.int64)
    for g, (a, b) in enumerate(_group_bounds(N, G)):
        cw = np.cumsum(_weights(C[a:b], cfg.q))
        u = float(_u(cfg, g, m, k, p))
        idx[a:b] = a + _first_above(cw, (np.arange(b - a) + u) / (b - a) * cw[-1])
    if scheme == RESAMPLE_RNA and G > 1:
        idx = _ring_exchange(cfg, idx, G, m, k, p)
    return idx


def _ring_exchange(cfg, idx, G, m, k, p):
    """Group g passes its E slots of least key to the E sent slots of g + 1."""
    N = idx.size
    gmin = N // G
    rho = cfg.rna_exchange or 0.25
    E = min(max(int(rho * gmin + 0.5), 1), gmin)
    keys = _u(cfg, N + np.arange(N), m, k, p)
    sent = []
    for a, b in _group_bounds(N, G):
        order = np.argsort(keys[a:b], kind="stable")[:E]
        sent.append(np.sort(a + order))
    out = idx.copy()
    for g in range(G):
        out[sent[(g + 1) % G]] = idx[sent[g]]
    return out


def _imh(cfg, C, m, k, p):
    """Independent Metropolis-Hastings per sampler: B burn-in steps from its first slot."""
    N = C.size
    B = cfg.imh_steps or 10
    Cc = np.maximum(C, 0.0)
    delta = 1e-6 * max(Cc.max(), 1e-30)
    idx = np.empty(N, dtype=np.int64)
    for s, (a, b) in enumerate(_group_bounds(N, groups_of(cfg))):
        cur = a
        for t in range(B + b - a):
            w = philox.draw(cfg.seed, np.uint32(s * B + a + t), np.uint32(m), k, p,
                            STREAM_RESAMPLE)
            prop = min(int(philox.uniform(w[0]) * N), N - 1)
            cc, cp = Cc[cur] + delta, Cc[prop] + delta
            if cp <= cc or philox.uniform(w[1]) < (cc / cp) ** int(cfg.q):
                cur = prop
            if t >= B:
                idx[a + t - B] = cur
    return idx


def _resample_rows(cfg, C, k, p):
    M, N = C.shape
    if cfg.resampler == RESAMPLE_MULTINOMIAL:
        i_idx = np.arange(N, dtype=np.uint32)[None, :]
        m_idx = np.arange(M, dtype=np.uint32)[:, None]
        wr = philox.draw(cfg.seed, i_idx, m_idx, k, p, STREAM_RESAMPLE)
        return resample_indices(C, philox.uniform(wr[0]), cfg.q)
    return np.stack([resample_one(cfg, C[m], m, k, p) for m in range(M)])


def _forward(cfg, zb, p, record_all=False):
    """The bank / CRPF pass over a block; also returns the final particles."""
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
    rec = {n: np.empty((M, N, K)) for n in ("f", "c", "C", "local", "dcost")} if record_all else None
    for k in range(K):
        if k >= 1:
            if N > 1:
                idx = _resample_rows(cfg, C, k, p)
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
    return (Ccum, est_f, est_c, est_l, est_d, energy, rec), (f, c, C)


def _backward(cfg, zb, p, f, c, Cf, energy, record_all=False):
    """The FB-CRPF's backward CRPF from the forward particles (f, c, Cf) [M, N]."""
    M, N, K = cfg.filters, cfg.particles, cfg.subs_per_block
    fs = float(cfg.sample_rate)
    dT = cfg.samples_per_sub / fs
    m_idx = np.arange(M, dtype=np.uint32)[:, None]
    i_idx = np.arange(N, dtype=np.uint32)[None, :]
    rows = np.arange(M)[:, None]
    r = np.arange(M)
    if cfg.backward == BACKWARD_GAUSS:
        fb = np.argmin(Cf, axis=1)
        w = philox.draw(cfg.seed, i_idx, m_idx, 1, p, STREAM_INIT)
        rad = np.sqrt(-2.0 * np.log(philox.uniform(w[0])))
        t = 2.0 * np.pi * philox.uniform(w[1])
        f = f[r, fb][:, None] + (dT / 2) * cfg.sigma_v * rad * np.cos(t)
        c = c[r, fb][:, None] + cfg.sigma_v * rad * np.sin(t)
    out = [np.zeros(M)] + [np.empty((M, K)) for _ in range(4)]
    rec = {n: np.empty((M, N, K)) for n in ("f", "c", "C", "local", "dcost")} if record_all else None
    C = np.zeros((M, N))
    for k in range(K - 1, -1, -1):
        if k < K - 1:
            kk = 2 * K - 1 - k
            if N > 1:
                idx = _resample_rows(cfg, C, kk, p)
                f, c, C = f[rows, idx], c[rows, idx], C[rows, idx]
            v = cfg.sigma_v * propagation_normal(cfg.seed, i_idx, m_idx, kk, p)
            f = f - dT * c - (dT / 2) * v
            c = c + v
        loc = correlate(zb[k], f, c, fs)
        dc = energy[k] - loc
        C = C + dc
        if record_all:
            for n, v in (("f", f), ("c", c), ("C", C), ("local", loc), ("dcost", dc)):
                rec[n][:, :, k] = v
        best = np.argmin(C, axis=1)
        out[0] += dc[r, best]
        out[1][:, k], out[2][:, k] = f[r, best], c[r, best]
        out[3][:, k], out[4][:, k] = loc[r, best], dc[r, best]
    return tuple(out) + (energy, rec)


def chain_grid(cfg):
    """(f values, c values) of the chirplet chain's grid."""
    dT = cfg.samples_per_sub / cfg.sample_rate
    df = cfg.chain_df or 0.5 / dT
    dc = cfg.chain_dc or 0.5 / dT ** 2

    def points(lo, hi, step):
        if hi <= lo:
            return np.array([float(lo)])
        n = int(np.ceil((hi - lo) / step - 1e-9)) + 1
        return lo + np.arange(n) * ((hi - lo) / (n - 1))
    return points(cfg.f_min, cfg.f_max, df), points(cfg.c_min, cfg.c_max, dc)


def chain_block(cfg, zb):
    """Best admissible chain of grid nodes over a block (Viterbi). Returns its
    cost, f, c, local, dcost [K] and energies [K]."""
    K = cfg.subs_per_block
    dT = cfg.samples_per_sub / cfg.sample_rate
    fg, cg = chain_grid(cfg)
    nf, nc = fg.size, cg.size
    F = np.repeat(fg, nc)
    Cc = np.tile(cg, nf)
    J = np.tile(np.arange(nc), nf)
    energy = np.sum(zb.real ** 2 + zb.imag ** 2, axis=1)
    S = np.stack([correlate(zb[k], F, Cc, float(cfg.sample_rate)) for k in range(K)])
    jf = cfg.chain_jump_f or 2
    jc = cfg.chain_jump_c or 2
    sf = (fg[-1] - fg[0]) / (nf - 1) if nf > 1 else cfg.f_max - cfg.f_min
    tol = jf * sf * (1 + 1e-9)
    ok = ((np.abs(F[None, :] - (F + Cc * dT)[:, None]) <= tol) &
          (np.abs(J[None, :] - J[:, None]) <= jc))          # [source, target]
    V = S[0].copy()
    back = np.zeros((K, F.size), dtype=np.int64)
    for k in range(1, K):
        cand = np.where(ok, V[:, None], -np.inf)
        back[k] = np.argmax(cand, axis=0)
        best = cand[back[k], np.arange(F.size)]
        V = np.where(np.isfinite(best), best + S[k], -np.inf)
    node = int(np.argmax(V))
    path = np.empty(K, dtype=np.int64)
    if np.isfinite(V[node]):
        for k in range(K - 1, -1, -1):
            path[k] = node
            node = back[k, node]
    else:
        path = np.argmax(S, axis=1)
    loc = S[np.arange(K), path]
    return float(np.sum(energy - loc)), F[path], Cc[path], loc, energy - loc, energy


def track_tv(kind, f, c, L, ts):
    """Total variation of the piecewise-LFM track (crpfb_result.tv)."""
    f = np.asarray(f, dtype=np.float64)
    c = np.asarray(c, dtype=np.float64)
    if kind == TV_FREQ:
        return float(np.sum(np.abs(np.diff(f))))
    if kind == TV_CHIRP:
        return float(np.sum(np.abs(np.diff(c))))
    span = (L - 1) * ts
    return float(span * np.sum(np.abs(c)) + np.sum(np.abs(f[1:] - f[:-1] - c[:-1] * span)))


def run_block(cfg, zb, p, record_all=False):
    """One block: zb [K, L] complex. Returns per-filter cumulated costs [M],
    the estimate sequences of every filter: f, c, local, dcost, each [M, K], and
    the energies ||z_k||^2 [K]. With record_all, a seventh item: a dict of every
    particle's f, c, cumulated cost C, local and dcost after each step, [M, N, K]
    (for the FB-CRPF those of the backward pass, whose estimates are returned)."""
    cfg = RefConfig.from_any(cfg)
    if cfg.algorithm == ALGO_CHIRPLET_CHAIN:
        cost, f, c, loc, dc, energy = chain_block(cfg, zb)
        out = (np.array([cost]), f[None], c[None], loc[None], dc[None], energy)
        return out + (None,) if record_all else out
    fwd, (f, c, C) = _forward(cfg, zb, p, record_all and cfg.algorithm == ALGO_BANK)
    if cfg.algorithm == ALGO_FB_CRPF:
        fwd = _backward(cfg, zb, p, f, c, C, fwd[5], record_all)
    return fwd if record_all else fwd[:6]


def shape_estimate(z, real_input=False):
    """The adaptive front end's shape: the CGG shape s in [0.5, 1] whose
    Var(log |w|^2) = trigamma(1/s) / s^2 equals the window's sample variance
    of log |z|^2 (zeros left out) less one standard error of that variance,
    sqrt((m4 - var^2) / n) with m4 the fourth central moment, by bisection on
    scipy's trigamma (the library interpolates a table; they agree to about
    1e-3). real_input: the real family's trigamma(1/(2s)) / s^2 instead.
    Fewer than 8 nonzero samples: 1."""
    from scipy.special import polygamma
    a2 = np.abs(np.asarray(z, dtype=np.complex128)) ** 2
    x = np.log(a2[a2 > 0])
    if x.size < 8:
        return 1.0
    d = x - x.mean()
    var, m4 = float(np.mean(d ** 2)), float(np.mean(d ** 4))
    v = float(np.var(x, ddof=1)) - math.sqrt(max(m4 - var * var, 0.0) / x.size)
    k = 2.0 if real_input else 1.0
    var_of = lambda s: float(polygamma(1, 1.0 / (k * s))) / s ** 2  # noqa: E731
    if v >= var_of(0.5):
        return 0.5
    if v <= var_of(1.0):
        return 1.0
    lo, hi = 0.5, 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if var_of(mid) > v else (lo, mid)
    return 0.5 * (lo + hi)


def gaussian_peak(z, power, real_input=False):
    """True when no |z|^2 reaches t power, t = ln n + 9 (real_input: twice
    that), what Gaussian noise of that power gives about once in 1e4
    windows (front_end_known_power)."""
    t = (2.0 if real_input else 1.0) * (np.log(z.size) + 9.0)
    return bool(np.all(np.abs(z) ** 2 < t * power))


def power_agrees(z, power, real_input=False):
    """True when the window's power per sample is within 4 sqrt(1/n) (real
    input 4 sqrt(2/n)) of power, relative: what Gaussian noise of that power
    gives but about once in 1e4 windows (front_end_known_power)."""
    limit = 4.0 * np.sqrt((2.0 if real_input else 1.0) / z.size)
    return bool(abs(np.mean(np.abs(z) ** 2) / power - 1.0) < limit)


def goes_linear(z, adaptive, real_input, known_power):
    """Whether the adaptive front end told known_power takes window z
    through the linear front end (front_end)."""
    return bool(adaptive and known_power and shape_estimate(z, real_input) == 1.0
                and power_agrees(z, known_power, real_input)
                and gaussian_peak(z, known_power, real_input))


def linear_metric(cfg, m):
    """A linear window's metric m onto the scale-free noise-only moments
    (h0_mean, h0_sd): the window's own power, chi-square with relative
    variance v = 1/n (real input 2/n), adds mean^2 v to the variance, and the
    map takes it out (m itself when the moments are 0)."""
    mu, sd = cfg.front_end_h0_mean, cfg.front_end_h0_sd
    if not mu > 0:
        return m
    v = (2.0 if cfg.front_end_real_input else 1.0) / cfg.window_length
    return mu + (m - mu) * sd / np.sqrt(sd * sd * (1.0 + v) + mu * mu * v)


def front_end(z, shape, adaptive=False, real_input=False, known_power=None):
    """The front end matched to circular CGG noise of this shape
    (crpfb_config.front_end_shape): z |z|^(2 shape - 2), 0 where z = 0,
    scaled to unit mean power over the window; z itself for shape 0 or 1.
    adaptive: shape_estimate(z)'s shape s, 1 included; each nonzero sample's
    phase times q^(2 s - 1), q = sqrt(-log(1 - (k + 0.5) / n_nonzero)) the
    Rayleigh amplitude of its rank k (by |z|, ties by index); real_input:
    the half-normal amplitude -ndtri((1 - (k + 0.5) / n_nonzero) / 2) and
    the real family's shape. known_power (adaptive only; None or 0: not
    known): a window read as s = 1 that power_agrees and gaussian_peak pass
    is z / sqrt(known_power), the linear front end at that power."""
    z = np.asarray(z, dtype=np.complex128)
    a = np.abs(z)
    if adaptive:
        shape = shape_estimate(z, real_input)
        if goes_linear(z, adaptive, real_input, known_power):
            return z / np.sqrt(known_power)
        nz = np.flatnonzero(a > 0)
        order = nz[np.lexsort((nz, np.log(a[nz] ** 2)))]
        p = (np.arange(nz.size) + 0.5) / max(nz.size, 1)
        if real_input:
            from scipy.special import ndtri
            q = -ndtri(0.5 - 0.5 * p)
        else:
            q = np.sqrt(-np.log1p(-p))
        g = np.zeros_like(z)
        g[order] = z[order] / a[order] * q ** (2.0 * shape - 1.0)
    elif not 0.0 < shape < 1.0:
        return z
    else:
        safe = np.where(a > 0, a, 1.0)
        g = np.where(a > 0, z / safe * safe ** (2.0 * shape - 1.0), 0.0)
    power = np.sum(np.abs(g) ** 2)
    return g if power == 0 else g * np.sqrt(z.size / power)


# ---- the whitening stage (crpfb_config.whiten, docs/whiten.md) ---------------------
WHITEN_LOADING = 1e-6        # CRPFB_WHITEN_LOADING: r[0] (1 + loading)
WHITEN_MEMORY_DEFAULT = 64   # CRPFB_WHITEN_MEMORY_DEFAULT


def autocorr(z, p):
    """The biased autocorrelation r[j] = sum_k z[k] conj(z[k-j]) / n, j = 0..p."""
    z = np.asarray(z, dtype=np.complex128).ravel()
    n = z.size
    return np.array([np.vdot(z[:n - j], z[j:]) / n for j in range(p + 1)])


def pef(r):
    """(a, gain): the prediction-error filter of order p = len(r) - 1 by a direct
    solve of the Toeplitz normal equations sum_j a_j r[i-j] = -r[i] (r[0]
    loaded, r[-m] = conj(r[m])), a_0 = 1, and gain sqrt(E_0 / E_p) with E_p
    the prediction error. A zero (or non-finite) r[0]: the identity."""
    r = np.asarray(r, dtype=np.complex128)
    p = r.size - 1
    r0 = float(r[0].real) * (1.0 + WHITEN_LOADING)
    a = np.zeros(p + 1, dtype=np.complex128)
    a[0] = 1.0
    if not (r0 > 0.0 and np.isfinite(r0)):
        return a, 1.0
    if p == 0:
        return a, 1.0
    col = np.concatenate(([r0], r[1:p]))          # T[i, j] = r[i - j], i, j = 1..p
    T = np.empty((p, p), dtype=np.complex128)
    for i in range(p):
        for j in range(p):
            T[i, j] = col[i - j] if i >= j else np.conj(col[j - i])
    a[1:] = np.linalg.solve(T, -r[1:])
    E = r0 + np.sum(a[1:] * np.conj(r[1:]))
    return a, float(np.sqrt(r0 / E.real))


def whiten_with(z, a, gain):
    """e[k] = gain (z[k] + sum_{j=1..p} a_j z[k-j]) for k >= p, and the backward
    error gain (z[k] + sum_j conj(a_j) z[k+j]) for the first p samples."""
    z = np.asarray(z, dtype=np.complex128).ravel()
    p = a.size - 1
    e = np.convolve(z, a)[:z.size]
    if p > 0:
        # backward: correlate the window with conj(a) forwards in time
        e[:p] = [z[k] + np.dot(np.conj(a[1:]), z[k + 1:k + p + 1]) for k in range(p)]
    return gain * e


# lines (src/model/lines.c): found where the PEF notches, removed by their least-squares fit
LINE_DEPTH = 0.25
LINE_RATIO = 100.0
GRID_PER_ORDER = 32
GOLDEN_STEPS = 40
SAME_LINE = 0.25   # bins
LINE_MISSES = 4
LINE_CONFIRM = 8


def periodogram(z, w):
    """|sum_k z[k] e^{-j w k}|^2 / n."""
    z = np.asarray(z, dtype=np.complex128).ravel()
    return float(np.abs(np.sum(z * np.exp(-1j * w * np.arange(z.size)))) ** 2 / z.size)


def pef_response(a, w):
    """|A(e^{jw})|^2 of the filter a[0..p]."""
    return float(np.abs(np.sum(a * np.exp(-1j * w * np.arange(a.size)))) ** 2)


def _wrap(w):
    return w - 2 * np.pi * np.floor((w + np.pi) / (2 * np.pi))


def _peak_near(z, w0, half):
    n = z.size
    step = 2 * np.pi / (2.0 * n)
    steps = int(half / step)
    grid = w0 + np.arange(-steps, steps + 1) * step
    vals = [periodogram(z, w) for w in grid]
    best = grid[int(np.argmax(vals))]   # the first of equal maxima, as C
    g = 0.6180339887498949
    lo, hi = best - step, best + step
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f1, f2 = periodogram(z, x1), periodogram(z, x2)
    for _ in range(GOLDEN_STEPS):
        if f1 > f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - g * (hi - lo)
            f1 = periodogram(z, x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + g * (hi - lo)
            f2 = periodogram(z, x2)
    return 0.5 * (lo + hi)


def lines_find(z, a, maxlines):
    """The lines of window z (rad/sample) where the PEF a notches below
    LINE_DEPTH: at the periodogram's peak nearby, kept when it is LINE_RATIO
    times the periodogram's mean 3..6 bins away; at most maxlines."""
    z = np.asarray(z, dtype=np.complex128).ravel()
    order = a.size - 1
    if maxlines == 0 or order == 0:
        return []
    G = GRID_PER_ORDER * max(order, 2)
    resp = np.array([pef_response(a, 2 * np.pi * g / G) for g in range(-1, G + 1)])
    cands = [(resp[g + 1], 2 * np.pi * g / G) for g in range(G)
             if resp[g + 1] < LINE_DEPTH and resp[g + 1] <= resp[g] and resp[g + 1] < resp[g + 2]]
    cands = sorted(cands, key=lambda c: c[0])[:maxlines]
    n, out = z.size, []
    binw = 2 * np.pi / n
    for _, wc in cands:
        wl = _wrap(_peak_near(z, wc, 0.5 * 2 * np.pi / order))
        if any(abs(_wrap(wl - w)) < 2 * binw for w in out):
            continue
        nb = sum(periodogram(z, wl + k * binw) + periodogram(z, wl - k * binw) for k in range(3, 7))
        if periodogram(z, wl) > LINE_RATIO * nb / 8.0:
            out.append(wl)
    return out


def lines_remove(z, lines):
    """z without each line's least-squares fit, one line at a time."""
    x = np.asarray(z, dtype=np.complex128).ravel().copy()
    k = np.arange(x.size)
    for w in lines:
        e = np.exp(1j * w * k)
        x -= np.vdot(e, x) / x.size * e
    return x


WHITEN_GAIN_MAX = 1e3


def lines_of(z, R, maxlines):
    """The lines of window z where the PEF of R notches, then, while that finds
    more, where the PEF of z without them notches (whiten.c)."""
    z = np.asarray(z, dtype=np.complex128).ravel()
    p = R.size - 1
    lines = lines_find(z, pef(R)[0], maxlines)
    two_bins = 2 * 2 * np.pi / z.size
    while 0 < len(lines) < maxlines:
        res = lines_remove(z, lines)
        more = lines_find(res, pef(autocorr(res, p))[0], maxlines - len(lines))
        added = [w for w in more if all(abs(w - q) >= two_bins for q in lines)]
        if not added:
            break
        lines += added
    return lines


def _design(R, Rres):
    """The filter of the background without its lines, its output of that
    background's power (R, with the lines, does not enter)."""
    a, g = pef(Rres)
    return a, min(g, WHITEN_GAIN_MAX)


class Background:
    """The whitening stage's background (crpfb_background_learn): the mean
    autocorrelation of the first windows learned, then exponential forgetting
    with weight 1/memory, of the windows and of the windows without their
    lines; and the lines, learned when two learned windows in a row (or the
    first) hold them within a quarter bin, their frequency the mean of the
    windows', forgotten after LINE_MISSES learned windows without them.
    real: the library's complex type, to round a window without its lines as
    the C library stores it (None: double)."""

    def __init__(self, order, memory=0, real=None):
        self.order = int(order)
        self.memory = int(memory) if memory else WHITEN_MEMORY_DEFAULT
        self.real = real
        self.reset()

    def reset(self):
        self.R = self.Rres = None
        self.windows = 0
        self.lines, self.seen, self.missed, self.prev = [], [], [], []

    def _round(self, x):
        return x if self.real is None else x.astype(self.real).astype(np.complex128)

    def _acc(self, acc, r):
        if self.windows == 0:
            return r
        return acc + (r - acc) / min(self.windows + 1, self.memory)

    def learn(self, z):
        z = np.asarray(z, dtype=np.complex128).ravel()
        p = self.order
        self.R = self._acc(self.R, autocorr(z, p))
        found = lines_of(z, self.R, p // 2)
        first = self.windows == 0
        tol = SAME_LINE * 2 * np.pi / z.size
        self.missed = [m + 1 for m in self.missed]
        for f in found:
            known = False
            for j, w in enumerate(self.lines):
                if not known and abs(f - w) < tol:
                    s = min(self.seen[j] + 1, self.memory)
                    self.lines[j] = w + (f - w) / s
                    self.seen[j] += 1
                    self.missed[j] = 0
                    known = True
            again = first or any(abs(f - q) < tol for q in self.prev)
            if not known and again and len(self.lines) < p // 2:
                self.lines.append(f)
                self.seen.append(LINE_CONFIRM if first else 2)
                self.missed.append(0)
        keep = [j for j in range(len(self.lines)) if self.missed[j] < LINE_MISSES]
        self.lines = [self.lines[j] for j in keep]
        self.seen = [self.seen[j] for j in keep]
        self.missed = [self.missed[j] for j in keep]
        self.prev = list(found)
        res = self._round(lines_remove(z, self.active()))
        self.Rres = self._acc(self.Rres, autocorr(res, p))
        self.windows += 1

    def active(self):
        """The lines removed from the windows: those LINE_CONFIRM learned windows
        held (or the first one)."""
        return [w for w, s in zip(self.lines, self.seen) if s >= LINE_CONFIRM]

    def filter(self):
        """(a, gain) of the learned background."""
        return _design(self.R, self.Rres)


def whiten(cfg, z, background=None, real=None):
    """The window the whitening stage passes on: without the learned lines and
    filtered by the learned background's filter, or the window's own lines and
    filter when none is learned; z itself when cfg.whiten_order is 0."""
    cfg = RefConfig.from_any(cfg)
    z = np.asarray(z, dtype=np.complex128).ravel()
    p = cfg.whiten_order
    if p == 0:
        return z
    if background is not None and background.windows > 0:
        a, g = background.filter()
        res = background._round(lines_remove(z, background.active()))
        return whiten_with(res, a, g)
    r = autocorr(z, p)
    res = lines_remove(z, lines_of(z, r, p // 2))
    if real is not None:
        res = res.astype(real).astype(np.complex128)
    a, g = _design(r, autocorr(res, p))
    return whiten_with(res, a, g)


def run(cfg, z, background=None, noise_power=1.0):
    """Process one window z (complex, P*K*L samples) like crpfb_process; with
    whiten_order > 0, whitened first (by background, a Background, when it
    has learned a window). noise_power: the power a front_end_known_power
    configuration is told (crpfb_set_noise_power; 1 by default).

    With evaluation == EVAL_GRID (N = 1) the costs, and so the winners, are the
    grid costs (grid_costs); track, local metrics and metric are the exact ones
    of the winners' trajectories."""
    cfg = RefConfig.from_any(cfg)
    P, K, L = cfg.blocks, cfg.subs_per_block, cfg.samples_per_sub
    real = background.real if background is not None else None
    told = noise_power if cfg.front_end_known_power else None
    z = whiten(cfg, z, background, real)
    linear = goes_linear(z, cfg.front_end_adaptive, cfg.front_end_real_input, told)
    z = front_end(z, cfg.front_end_shape, cfg.front_end_adaptive, cfg.front_end_real_input,
                  told).reshape(P, K, L)
    M = 1 if cfg.algorithm == ALGO_CHIRPLET_CHAIN else cfg.filters
    costs = np.empty((P, M))
    winner = np.empty(P, dtype=np.int64)
    freq, chirp, local, dcost, energy = (np.empty(P * K) for _ in range(5))
    for p in range(P):
        Ccum, ef, ec, el, ed, en = run_block(cfg, z[p], p)
        if cfg.evaluation == EVAL_GRID:
            Ccum = grid_costs(cfg, z[p], p)
        costs[p] = Ccum
        mw = int(np.argmin(Ccum))  # lowest m on ties
        winner[p] = mw
        sl = slice(p * K, (p + 1) * K)
        freq[sl], chirp[sl], local[sl], dcost[sl] = ef[mw], ec[mw], el[mw], ed[mw]
        energy[sl] = en
    metric = float(np.sum(local))
    models = None
    if cfg.followup_candidates > 0:
        # the follow-up's winner and refined model replace the bank's track
        stat, models = 0.0, []
        for p in range(P):
            score, m_win, model = followup(cfg, z[p], costs[p], p, with_model=True)
            stat += score
            models.append(model)
            f_new, c_new = model_track(cfg, model) if m_win is not None else (None, None)
            C_abs, F_abs = state_bounds(cfg)
            if m_win is not None and np.all(np.abs(f_new) <= F_abs) and np.all(np.abs(c_new) <= C_abs):
                sl = slice(p * K, (p + 1) * K)
                winner[p] = m_win
                freq[sl], chirp[sl] = f_new, c_new
                local[sl] = [float(correlate(z[p, k], np.array(freq[p * K + k]),
                                             np.array(chirp[p * K + k]), cfg.sample_rate))
                             for k in range(K)]
                dcost[sl] = energy[sl] - local[sl]
        metric = float(stat + cfg.followup_bank_weight * metric)
    if linear:
        metric = float(linear_metric(cfg, metric))
    tau = np.arange(L) / cfg.sample_rate
    if_curve = (freq[:, None] + chirp[:, None] * tau).ravel()
    return RefResult(metric=metric, winner=winner, freq=freq, chirp=chirp,
                     local=local, dcost=dcost, costs=costs, energy=energy,
                     if_curve=if_curve, front_end_linear=linear,
                     tv=(track_tv(cfg.tv_kind, freq, chirp, L, 1.0 / cfg.sample_rate)
                         if cfg.algorithm == ALGO_FB_CRPF else 0.0),
                     model=models)


def hull_peel(x, y, peel):
    """Greedy area peeling by brute force (scipy's hull of every candidate set):
    the vertices, counter-clockwise, of the hull after removing `peel` points."""
    from scipy.spatial import ConvexHull
    pts = np.column_stack([np.asarray(x, float), np.asarray(y, float)])
    keep = np.ones(len(pts), dtype=bool)
    for _ in range(peel):
        idx = np.nonzero(keep)[0]
        h = ConvexHull(pts[idx])
        best, best_loss = None, -np.inf
        for v in sorted(idx[h.vertices], key=lambda i: (pts[i, 0], pts[i, 1])):
            keep[v] = False
            loss = h.volume - ConvexHull(pts[keep]).volume
            keep[v] = True
            if loss > best_loss * (1 + 1e-12) + 1e-300 if best_loss > 0 else loss > best_loss:
                best, best_loss = v, loss
        keep[best] = False
    h = ConvexHull(pts[keep])
    return pts[keep][h.vertices]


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


def _whole_level(cfg, z, fc, cc, i, j):
    """followup_whole: the cubic IF fitted by least squares to the first
    level's refined span centres (values fc, slopes cc weighted by half a
    span; one span: a straight line), the block dechirped by its integral and
    the grid searched over the whole block."""
    fs = float(cfg.sample_rate)
    N = z.size
    S = len(fc)
    Ls = N // S
    ts, tc, w = 1.0 / fs, 0.5 * (N - 1) / fs, 0.5 * Ls / fs
    rows, rhs = [], []
    for s_ in range(S):
        x = (s_ * Ls + 0.5 * (Ls - 1)) * ts - tc
        rows += [[1.0, x, x * x, x ** 3], [0.0, w, 2 * w * x, 3 * w * x * x]]
        rhs += [fc[s_], w * cc[s_]]
    n_par = 2 if S == 1 else 4
    a = np.zeros(4)
    a[:n_par] = np.linalg.lstsq(np.array(rows)[:, :n_par], np.array(rhs), rcond=None)[0]
    big_phi = lambda x: x * (a[0] + x * (a[1] / 2 + x * (a[2] / 3 + x * a[3] / 4)))  # noqa: E731
    x = np.arange(N) * ts - tc
    y = z * np.exp(-2j * np.pi * (big_phi(x) - big_phi(-tc)))
    T = N / fs
    dc, df = np.meshgrid(j / T ** 2, i * 0.5 / T, indexing="ij")
    power = correlate(y, (df - 0.5 * dc * T).ravel(), dc.ravel(), fs)
    b = int(np.argmax(power))
    # the refined cubic about the block's centre sample: the fit plus the best cell
    model = a + np.array([df.ravel()[b] - 0.5 * dc.ravel()[b] / fs, dc.ravel()[b], 0.0, 0.0])
    return float(power[b]), model


NORMAL_MAX = 5.77  # CRPFB__NORMAL_MAX: the largest normal the generator draws


def state_bounds(cfg):
    """(C, F): bounds of |c| and |f| over the bank's trajectories
    (crpfb__state_bounds); a refined track beyond them keeps the bank's."""
    L, K = cfg.samples_per_sub, cfg.subs_per_block
    dT, vmax = L / cfg.sample_rate, NORMAL_MAX * cfg.sigma_v
    fa = max(abs(cfg.f_min), abs(cfg.f_max))
    ca = max(abs(cfg.c_min), abs(cfg.c_max))
    C = ca + K * vmax
    return C, fa + K * dT * C + K * 0.5 * dT * vmax


def model_spans(cfg):
    """Spans of the follow-up's refined model: 1 (the whole block's cubic)
    with followup_whole, else followup_spans (the first level's quadratics)."""
    return 1 if cfg.followup_whole else cfg.followup_spans


def model_if(cfg, model):
    """The refined model's IF at every sample of the block (K L values):
    per span the polynomial model[s] in the time from the span's centre sample."""
    fs = float(cfg.sample_rate)
    S = len(model)
    Ls = cfg.subs_per_block * cfg.samples_per_sub // S
    x = np.arange(Ls) / fs - 0.5 * (Ls - 1) / fs
    return np.concatenate([np.polynomial.Polynomial(np.asarray(a, float))(x) for a in model])


def model_track(cfg, model):
    """(f_k, c_k) of the track from a refined model: the tangent of the
    model's IF at each subinterval's centre sample (f_k its value at the
    subinterval's first sample)."""
    fs = float(cfg.sample_rate)
    K, L, S = cfg.subs_per_block, cfg.samples_per_sub, len(model)
    Ks = K // S
    half = 0.5 * (L - 1) / fs
    f, c = np.empty(K), np.empty(K)
    for k in range(K):
        poly = np.polynomial.Polynomial(np.asarray(model[k // Ks], float))
        x = (k % Ks) * L / fs + half - 0.5 * (Ks * L - 1) / fs
        c[k] = poly.deriv()(x)
        f[k] = poly(x) - c[k] * half
    return f, c


def followup(cfg, zb, costs, p, with_model=False):
    """Follow-up statistic of block p (crpfb_config's followup_* fields).

    The R filters of least cumulated cost (lowest index on ties); for each,
    at every level l < J (J = followup_levels, 0 meaning 1) the block is cut
    into S 2^l spans (S = followup_spans); in each span the trajectory's
    per-sample IF is fitted by a least-squares quadratic, the span is
    multiplied by exp(-j 2 pi phi), phi the fit's integral from the span's
    start, and correlated with the unit atoms of IF df + dc (t - T_s/2) on
    the grid df = i / (2 T_s), dc = j / T_s^2, |i| <= freq_cells,
    |j| <= chirp_cells. The span's largest power is kept; a candidate's
    score is the sum over spans and levels; the statistic is the best
    candidate's score (the bank's weighted Psi is added by run()). With
    followup_keep = P (0 < P < R) only the P candidates of the largest
    first-level sums (ties: the lower cost) compete; the others score 0.

    with_model: returns (statistic, the best candidate's filter index or None
    when no score is above 0, its refined model: model_spans x 4 IF
    coefficients). The model is the whole block's cubic plus its best cell
    with followup_whole, else per first-level span the quadratic fit plus
    its best cell, each in the time from its span's centre sample.
    """
    K, L = cfg.subs_per_block, cfg.samples_per_sub
    fs = float(cfg.sample_rate)
    z = zb.reshape(-1)
    order = np.argsort(costs, kind="stable")[:cfg.followup_candidates]
    i = np.arange(-cfg.followup_freq_cells, cfg.followup_freq_cells + 1)
    j = np.arange(-cfg.followup_chirp_cells, cfg.followup_chirp_cells + 1)
    best, best_m, best_model = 0.0, None, None
    scored = []  # (first level's sum, score, filter, model) per candidate
    for m in order:
        fk, ck = trajectory(cfg, p, int(m))
        ifreq = (fk[:, None] + ck[:, None] * (np.arange(L) / fs)).ravel()
        total = 0.0
        fc, cc = [], []  # the first level's refined IF and chirp at its span centres
        spans_model = []  # the first level's refined quadratics
        for level in range(max(cfg.followup_levels, 1)):  # spans S, 2S, 4S, ...
            S = cfg.followup_spans << level
            Ls = K // S * L
            Ts = Ls / fs
            dc, df = np.meshgrid(j / Ts ** 2, i * 0.5 / Ts, indexing="ij")
            fa, ca = (df - 0.5 * dc * Ts).ravel(), dc.ravel()
            u = np.arange(Ls) / fs - 0.5 * (Ls - 1) / fs
            design = np.stack([np.ones(Ls), u, u * u], axis=1)
            for s_ in range(S):
                seg = ifreq[s_ * Ls:(s_ + 1) * Ls]
                # spans of 1 or 2 samples: a constant or a line (C's rule for a singular fit)
                coef = np.zeros(3)
                width = 1 if Ls == 1 else (2 if Ls == 2 else 3)
                coef[:width] = np.linalg.lstsq(design[:, :width], seg, rcond=None)[0]
                anti = np.polynomial.Polynomial(coef).integ()
                phi = anti(u) - anti(u[0])
                y = z[s_ * Ls:(s_ + 1) * Ls] * np.exp(-2j * np.pi * phi)
                power = correlate(y, fa, ca, fs)
                b = int(np.argmax(power))
                total += float(power[b])
                if level == 0:
                    fc.append(coef[0] + df.ravel()[b] - 0.5 * dc.ravel()[b] / fs)
                    cc.append(coef[1] + dc.ravel()[b])
                    spans_model.append(np.array([fc[-1], cc[-1], coef[2], 0.0]))
            if level == 0:
                first = total
        model = spans_model
        if cfg.followup_whole:
            score, cubic = _whole_level(cfg, z, fc, cc, i, j)
            total += score
            model = [cubic]
        scored.append((first, total, int(m), model))
    keep = cfg.followup_keep
    if 0 < keep < len(scored):
        firsts = np.array([s[0] for s in scored])
        kept = set(np.argsort(-firsts, kind="stable")[:keep].tolist())
        scored = [s for r, s in enumerate(scored) if r in kept]
    for _, total, m, model in scored:
        if total > best:
            best, best_m, best_model = total, m, model
    if with_model:  # best_m None: every score 0, the bank's winner stays unrefined
        return best, best_m, best_model
    return best
