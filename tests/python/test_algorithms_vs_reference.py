"""The FB-CRPF, the parallel-resampling CRPFs and the chirplet chain against
the independent numpy reference model (crpfb.reference), and the convex-hull
H0 region against a brute-force greedy peel on scipy's hulls.

Random small configurations per detector / resampler, the same seed in both:
metric Psi, TV and the track agree within 1e-4 relative (float build) or
1e-9 (double build).
"""

import numpy as np
import pytest

import crpfb
from crpfb import reference as ref

TOL = {"float": 1e-4, "double": 1e-9}
N_CASES = 8

VARIANTS = {
    "fb-copy": dict(algorithm=crpfb.ALGO_FB_CRPF),
    "fb-gauss-systematic": dict(algorithm=crpfb.ALGO_FB_CRPF, backward=crpfb.BACKWARD_GAUSS,
                                resampler=crpfb.RESAMPLE_SYSTEMATIC),
    "fb-imh": dict(algorithm=crpfb.ALGO_FB_CRPF, resampler=crpfb.RESAMPLE_IMH),
    "systematic": dict(resampler=crpfb.RESAMPLE_SYSTEMATIC),
    "local-default": dict(resampler=crpfb.RESAMPLE_LOCAL),
    "local-groups": dict(resampler=crpfb.RESAMPLE_LOCAL, groups=3),
    "rna-default": dict(resampler=crpfb.RESAMPLE_RNA),
    "rna-half": dict(resampler=crpfb.RESAMPLE_RNA, groups=2, rna_exchange=0.5),
    "imh-default": dict(resampler=crpfb.RESAMPLE_IMH),
    "imh-b3": dict(resampler=crpfb.RESAMPLE_IMH, imh_steps=3, groups=3),
    "chain": dict(algorithm=crpfb.ALGO_CHIRPLET_CHAIN),
    "chain-fine": dict(algorithm=crpfb.ALGO_CHIRPLET_CHAIN, chain_df=3.0, chain_dc=40.0,
                       chain_jump_f=1, chain_jump_c=1),
    "tv-freq": dict(algorithm=crpfb.ALGO_FB_CRPF, tv_kind=crpfb.TV_FREQ),
    "tv-chirp": dict(algorithm=crpfb.ALGO_FB_CRPF, tv_kind=crpfb.TV_CHIRP),
}


def random_case(name, index):
    rng = np.random.default_rng([index, len(name), sum(map(ord, name)), 20261215])
    fs = float(rng.choice([256.0, 512.0, 1000.0]))
    L = int(rng.choice([4, 8, 16, 32, 33]))
    K = int(rng.integers(1, 7))
    P = int(rng.integers(1, 3))
    N = int(rng.integers(1, 13))
    f_min = float(rng.uniform(-100.0, 20.0))
    f_max = f_min + float(rng.uniform(20.0, 160.0))
    c_min = -float(rng.uniform(0.0, 200.0))
    c_max = float(rng.uniform(0.0, 200.0))
    fields = dict(sample_rate=fs, samples_per_sub=L, subs_per_block=K, blocks=P,
                  filters=int(rng.integers(1, 4)), particles=N, f_min=f_min, f_max=f_max,
                  c_min=c_min, c_max=c_max, prior=int(rng.integers(0, 4)),
                  sigma_v=float(rng.uniform(0.0, 20.0)), q=int(rng.integers(1, 11)),
                  seed=int(rng.integers(0, 2 ** 62)))
    fields.update(VARIANTS[name])
    if fields.get("groups", 0) > N:
        fields["groups"] = N
    n = P * K * L
    t = np.arange(n) / fs
    z = (rng.standard_normal(n) + 1j * rng.standard_normal(n)) / np.sqrt(2)
    z = z + float(rng.uniform(0.0, 1.2)) * np.exp(
        2j * np.pi * (rng.uniform(f_min, f_max) * t + rng.uniform(-50, 50) * t * t / 2))
    return fields, z


def compare(lib, fields, z, tol):
    """C against the reference, block by block and step by step. The estimate
    is the particle of least cost; within the tolerance any particle of
    (near-)least reference cost is a correct choice, and so is a winner
    filter whose reference cost ties the reference winner's."""
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **fields), threshold=np.inf)
    z_in = z.astype(lib.cdtype)
    res = det.process(z_in)
    cfg = ref.RefConfig(**fields)
    P, K, L = cfg.blocks, cfg.subs_per_block, cfg.samples_per_sub
    zb = z_in.astype(np.complex128).reshape(P, K, L)
    energy = float(np.sum(np.abs(zb) ** 2))
    span_f = cfg.f_max - cfg.f_min + cfg.sigma_v
    span_c = cfg.c_max - cfg.c_min + cfg.sigma_v * K + 1
    chain = cfg.algorithm == ref.ALGO_CHIRPLET_CHAIN
    f_ref, c_ref, l_ref = (np.empty(P * K) for _ in range(3))
    for p in range(P):
        Ccum, ef, ec, el, ed, en, rec = ref.run_block(cfg, zb[p], p, record_all=True)
        costs = det.filter_costs(p)
        m_c, m_r = int(res.winner[p]), int(np.argmin(Ccum))
        others = np.arange(costs.size) != m_c
        assert np.allclose(costs[others], Ccum[others], rtol=tol, atol=tol * energy), \
            ("costs", costs, Ccum)
        assert abs(Ccum[m_c] - Ccum[m_r]) <= 2 * tol * max(abs(Ccum[m_r]), 1e-3 * energy), \
            ("winner", m_c, m_r)
        for k in range(K):
            j = p * K + k
            if chain:
                f_ref[j], c_ref[j], l_ref[j] = ef[0, k], ec[0, k], el[0, k]
                continue
            Ck = rec["C"][m_c, :, k]
            cand = np.nonzero(Ck <= Ck.min() + 2 * tol * max(abs(Ck.min()), tol * energy))[0]
            fr, cr = rec["f"][m_c, cand, k], rec["c"][m_c, cand, k]
            ok = ((np.abs(res.freq[j] - fr) <= tol * (np.abs(fr) + span_f)) &
                  (np.abs(res.chirp[j] - cr) <= tol * (np.abs(cr) + span_c)))
            assert ok.any(), (f"block {p} step {k}: track ({res.freq[j]!r}, {res.chirp[j]!r}), "
                              f"reference estimate ({ef[m_c, k]!r}, {ec[m_c, k]!r})")
            i = cand[np.argmax(ok)]
            f_ref[j], c_ref[j], l_ref[j] = fr[np.argmax(ok)], cr[np.argmax(ok)], \
                rec["local"][m_c, i, k]
        sl = slice(p * K, (p + 1) * K)
        assert abs(costs[m_c] - np.sum(en - l_ref[sl])) <= tol * energy, ("winner cost", costs)
    assert np.allclose(res.freq, f_ref, rtol=0, atol=tol * (np.abs(f_ref) + span_f))
    assert np.allclose(res.chirp, c_ref, rtol=0, atol=tol * (np.abs(c_ref) + span_c))
    assert np.allclose(res.local, l_ref, rtol=0, atol=tol * energy), ("local", res.local, l_ref)
    assert abs(res.metric - np.sum(l_ref)) <= tol * max(energy, 1e-3), ("Psi", res.metric)
    # the TV is the FB-CRPF's second feature; the other algorithms report 0
    tv = (ref.track_tv(cfg.tv_kind, f_ref, c_ref, L, 1.0 / cfg.sample_rate)
          if cfg.algorithm == crpfb.ALGO_FB_CRPF else 0.0)
    assert abs(res.tv - tv) <= tol * (abs(tv) + span_f + span_c) * K * P, ("TV", res.tv, tv)
    # and the whole-window reference run agrees when no tie intervened
    r = ref.run(cfg, zb.ravel())
    if np.allclose(r.freq, f_ref, rtol=0, atol=tol * (np.abs(f_ref) + span_f)):
        assert abs(r.metric - res.metric) <= tol * max(energy, 1e-3)


CASES = [(n, i) for n in VARIANTS for i in range(N_CASES)]
IDS = [f"{n}-{i}" for n, i in CASES]


@pytest.mark.parametrize("name,index", CASES, ids=IDS)
def test_float_build_matches_reference(lib, name, index):
    fields, z = random_case(name, index)
    compare(lib, fields, z, TOL["float"])


@pytest.mark.parametrize("name,index", CASES, ids=IDS)
def test_double_build_matches_reference(lib_double, name, index):
    fields, z = random_case(name, index)
    compare(lib_double, fields, z, TOL["double"])


# the per-particle Python loops of the IMH and local references are slow: sim1 only
PAPER_CASES = [(v, s) for v in ("fb-copy", "chain", "rna-default") for s in ("sim1", "sim2", "sim3")]
PAPER_CASES += [("imh-default", "sim1"), ("local-default", "sim1")]


@pytest.mark.parametrize("variant,sim", PAPER_CASES, ids=[f"{v}-{s}" for v, s in PAPER_CASES])
def test_paper_sizes_match_reference(lib_double, sim, variant):
    """The paper's particle counts (200 / 400 / 800) on an s1 / s2 window, in
    the double build: in float, one of the ~10^4 resampling draws of a window
    falls within rounding of a cumulated weight now and then, and from there
    the float cloud legitimately differs from the double-precision reference."""
    from crpfb import signals
    lib = lib_double
    N = {"sim1": 200, "sim2": 400, "sim3": 800}[sim]
    kw = dict(filters=1, particles=N, prior=crpfb.PRIOR_FULL, seed=5, **VARIANTS[variant])
    if sim == "sim3":
        kw.update(blocks=1, subs_per_block=16)
    cfg = getattr(crpfb.Config, sim)(lib=lib, **kw)
    rng = np.random.default_rng(11)
    T = cfg.window_length / cfg.sample_rate
    s, _ = (signals.s2 if sim == "sim3" else signals.s1)(rng, T, -9.0)
    z = s + signals.cgg_noise(rng, s.size)
    compare(lib, cfg.as_dict(), z, TOL["double" if lib.is_double else "float"])


def test_reference_reductions():
    """Schemes that reduce to simpler ones: local / RNA with one group and
    IMH with one particle per sampler from a single-particle set are systematic
    or the identity; LR with one particle per group never resamples."""
    rng = np.random.default_rng(3)
    C = rng.uniform(1, 5, 12)
    base = ref.RefConfig(particles=12, q=3, seed=9)
    sysi = ref.resample_one(ref.RefConfig(**{**base.__dict__, "resampler": 1}), C, 0, 2, 0)
    for scheme in (ref.RESAMPLE_LOCAL, ref.RESAMPLE_RNA):
        cfg = ref.RefConfig(**{**base.__dict__, "resampler": scheme, "groups": 1})
        assert np.array_equal(ref.resample_one(cfg, C, 0, 2, 0), sysi)
    lr = ref.RefConfig(**{**base.__dict__, "resampler": ref.RESAMPLE_LOCAL})
    assert np.array_equal(ref.resample_one(lr, C, 0, 2, 0), np.arange(12))


# ---- convex hull -------------------------------------------------------------

def test_hull_known_square():
    """Unit square corners, interior points and one far outlier: one peel
    removes the outlier and leaves the square."""
    x = np.array([0, 1, 1, 0, 0.5, 0.2, 0.7, 10.0])
    y = np.array([0, 0, 1, 1, 0.5, 0.8, 0.3, 0.5])
    h0 = crpfb.hull_learn(x, y, peel=0)
    assert len(h0.x) == 5 and abs(h0.area - (1 + 9.0 / 2)) < 1e-12   # square + triangle
    h = crpfb.hull_learn(x, y, peel=1)
    assert sorted(zip(h.x.tolist(), h.y.tolist())) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert abs(h.area - 1.0) < 1e-12
    assert h.detect(10.0, 0.5) and h.detect(-0.01, 0.5)
    assert not h.detect(0.5, 0.5) and not h.detect(1.0, 0.5)   # inside, on the boundary
    assert np.array_equal(h.detect([0.5, 2.0], [0.5, 0.5]), [False, True])


@pytest.mark.parametrize("seed", range(8))
def test_hull_matches_brute_force(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(20, 120))
    x = rng.standard_normal(n) * rng.uniform(0.1, 50)
    y = rng.gamma(2.0, 1.0, n) * rng.uniform(0.1, 50)
    peel = int(rng.integers(0, 12))
    h = crpfb.hull_learn(x, y, peel=peel)
    want = ref.hull_peel(x, y, peel)
    got = {(a, b) for a, b in zip(h.x, h.y)}
    assert got == {(a, b) for a, b in want}
    # the peeled points lie outside, the kept ones inside
    out = h.detect(x, y)
    assert out.sum() == peel


def test_hull_pfa_and_errors(lib):
    rng = np.random.default_rng(1)
    x, y = rng.standard_normal(1000), rng.standard_normal(1000)
    h = crpfb.hull_learn(x, y, pfa=0.01)
    assert h.peeled == 10 and h.detect(x, y).sum() == 10
    with pytest.raises(crpfb.CrpfbError, match="NONFINITE"):
        crpfb.hull_learn(np.array([0, 1, np.nan]), np.zeros(3), peel=0)
    with pytest.raises(crpfb.CrpfbError, match="ARGUMENT"):
        crpfb.hull_learn(np.zeros(3), np.zeros(3), peel=1)
    with pytest.raises(ValueError):
        crpfb.hull_learn(x, y, pfa=1.5)


def test_config_statuses(lib):
    # each algorithm checks its own options (the CRPF's with particles > 1)
    bad = [dict(algorithm=3), dict(particles=4, resampler=5), dict(particles=4, groups=5),
           dict(particles=4, rna_exchange=1.5), dict(particles=4, rna_exchange=float("nan")),
           dict(algorithm=1, backward=2), dict(algorithm=1, tv_kind=3),
           dict(algorithm=2, chain_df=-1.0), dict(algorithm=2, chain_df=1e-9),
           dict(particles=4, resampler=4, imh_steps=2 ** 31)]
    names = ["ALGORITHM", "RESAMPLER", "GROUPS", "RNA_EXCHANGE", "RNA_EXCHANGE", "BACKWARD",
             "TV_KIND", "CHAIN_GRID", "CHAIN_GRID", "IMH_STEPS"]
    for kw, name in zip(bad, names):
        with pytest.raises(crpfb.CrpfbError, match=name):
            crpfb.Config.sim2(lib=lib, **kw).check()
