"""The library against the independent numpy reference model, filter by filter.

For every prior mode and N in {1, 4}: 50 random configurations (small M, K, L,
P so that the run stays short), the same seed in both, and a window of noise
plus an LFM. Per-filter cumulated costs (crpfb_filter_costs) agree within 1e-4
relative for the float build and 1e-9 for the double build; winner, track,
local metrics and Psi agree. A winner may differ only on a near tie, where the
two filters' reference costs agree within the tolerance; the track is then
compared with the reference's estimates of the C winner.
"""

import numpy as np
import pytest

import crpfb
from crpfb import reference as ref

N_CONFIGS = 50
PRIORS = [crpfb.PRIOR_FULL, crpfb.PRIOR_COND1, crpfb.PRIOR_COND2, crpfb.PRIOR_COND3]
TOL = {"float": 1e-4, "double": 1e-9}


def random_case(prior, particles, index):
    rng = np.random.default_rng([prior, particles, index, 20261213])
    fs = float(rng.choice([256.0, 512.0, 1000.0, 2048.0]))
    L = int(rng.choice([1, 3, 8, 16, 32, 32, 33, 64, 70, 128]))
    K = int(rng.integers(1, 7))
    P = int(rng.integers(1, 4))
    if particles == 1:
        M = int(rng.integers(1, 40)) if rng.random() < 0.8 else int(rng.integers(60, 150))
    else:
        M = int(rng.integers(1, 13))
    f_min = float(rng.uniform(-100.0, 20.0))
    f_max = f_min + float(rng.uniform(5.0, 200.0))
    if prior in (crpfb.PRIOR_COND2, crpfb.PRIOR_COND3):
        c_min = -float(rng.uniform(0.0, 300.0))
        c_max = float(rng.uniform(0.0, 300.0))
    else:
        c_min = float(rng.uniform(-300.0, 100.0))
        c_max = c_min + (0.0 if rng.random() < 0.1 else float(rng.uniform(0.0, 400.0)))
    sigma_v = 0.0 if rng.random() < 0.1 else float(rng.uniform(0.0, 20.0))
    fields = dict(sample_rate=fs, samples_per_sub=L, subs_per_block=K, blocks=P, filters=M,
                  particles=particles, f_min=f_min, f_max=f_max, c_min=c_min, c_max=c_max,
                  prior=prior, sigma_v=sigma_v, q=int(rng.integers(1, 11)),
                  seed=int(rng.integers(0, 2 ** 63)) * 2 + int(rng.integers(0, 2)))
    n = P * K * L
    t = np.arange(n) / fs
    amp = float(rng.uniform(0.0, 1.2))
    f0 = rng.uniform(f_min, f_max)
    c0 = rng.uniform(-50, 50)
    z = (rng.standard_normal(n) + 1j * rng.standard_normal(n)) / np.sqrt(2)
    z = z + amp * np.exp(2j * np.pi * (f0 * t + c0 * t * t / 2))
    z *= 10.0 ** rng.uniform(-1, 1)
    return fields, z


def reference_run(fields, z):
    cfg = ref.RefConfig(**fields)
    P, K, L = cfg.blocks, cfg.subs_per_block, cfg.samples_per_sub
    zb = np.asarray(z).reshape(P, K, L)
    return [ref.run_block(cfg, zb[p], p, record_all=True) for p in range(P)]


def compare(lib, fields, z, tol):
    cfg = crpfb.Config.sim2(lib=lib, **fields)
    det = crpfb.Detector(cfg, threshold=np.inf)
    z_in = z.astype(lib.cdtype)
    res = det.process(z_in)
    # the reference sees exactly the samples the library sees
    blocks = reference_run(fields, z_in.astype(np.complex128))
    P, K, L = fields["blocks"], fields["subs_per_block"], fields["samples_per_sub"]
    span_f = fields["f_max"] - fields["f_min"]
    span_c = fields["c_max"] - fields["c_min"] + fields["sigma_v"] * K + 1.0
    metric_ref = 0.0
    energy_total = 0.0
    recs = [b[6] for b in blocks]
    for p, (Ccum, ef, ec, el, ed, energy, _) in enumerate(blocks):
        costs_c = det.filter_costs(p).astype(np.float64)
        # a cost is a difference of energies: its rounding error is a few
        # ulp of the energy whatever the cost (kernels that fuse
        # multiply-adds round it differently), so costs near 0 are compared
        # against the energy
        floor_ = max(tol, 16 * np.finfo(lib.dtype).eps / tol) * np.sum(energy)
        scale = np.maximum(np.abs(Ccum), floor_)
        err = np.abs(costs_c - Ccum) / scale
        assert np.max(err) <= tol, (
            f"block {p}: filter {int(np.argmax(err))} cost C {costs_c[np.argmax(err)]!r} "
            f"vs reference {Ccum[np.argmax(err)]!r} (rel {np.max(err):.3g})")
        m_ref = int(np.argmin(Ccum))
        m_c = int(res.winner[p])
        if m_c != m_ref:
            gap = abs(Ccum[m_c] - Ccum[m_ref]) / max(abs(Ccum[m_ref]), floor_)
            assert gap <= 2 * tol, (f"block {p}: winner C {m_c} vs reference {m_ref}, "
                                    f"reference costs differ by {gap:.3g} relative")
        sl = slice(p * K, (p + 1) * K)
        rec = recs[p]
        for k in range(K):
            # the estimate is the particle of least cost; within the tolerance any
            # particle of (near-)least reference cost is a correct choice
            Ck = rec["C"][m_c, :, k]
            cand = np.nonzero(Ck <= Ck.min() + 2 * tol * max(abs(Ck.min()), floor_))[0]
            fr, cr = rec["f"][m_c, cand, k], rec["c"][m_c, cand, k]
            ok = ((np.abs(res.freq[p * K + k] - fr) <= tol * (np.abs(fr) + span_f)) &
                  (np.abs(res.chirp[p * K + k] - cr) <= tol * (np.abs(cr) + span_c)))
            assert ok.any(), (f"block {p} step {k}: track (f, c) = "
                              f"({res.freq[p * K + k]!r}, {res.chirp[p * K + k]!r}), reference "
                              f"estimate ({ef[m_c, k]!r}, {ec[m_c, k]!r}), candidates {cand}")
            i = cand[np.argmax(ok)]
            el_k = rec["local"][m_c, i, k]
            ed_k = rec["dcost"][m_c, i, k]
            assert abs(res.local[p * K + k] - el_k) <= tol * energy[k] + 1e-300, \
                (f"block {p} step {k} local", res.local[p * K + k], el_k)
            assert abs(res.dcost[p * K + k] - ed_k) <= tol * energy[k] + 1e-300, \
                (f"block {p} step {k} dcost", res.dcost[p * K + k], ed_k)
            metric_ref += float(el_k)
        energy_total += float(np.sum(energy))
    assert abs(res.metric - metric_ref) <= tol * max(abs(metric_ref), 1e-3 * energy_total), \
        ("Psi", res.metric, metric_ref)
    tau = np.arange(L) / fields["sample_rate"]
    curve = (res.freq.astype(np.float64)[:, None] + res.chirp.astype(np.float64)[:, None] * tau)
    assert np.allclose(res.if_curve, curve.ravel(), rtol=tol * 10, atol=tol * span_f)
    # N = 1: every trajectory is a data-free function of the configuration
    if fields["particles"] == 1:
        M = fields["filters"]
        for p in range(P):
            for m in sorted({0, M - 1, M // 2}):
                fc, cc = det.filter_trajectory(p, m)
                fr, cr = ref.trajectory(ref.RefConfig(**fields), p, m)
                assert np.all(np.abs(fc - fr) <= tol * (np.abs(fr) + span_f))
                assert np.all(np.abs(cc - cr) <= tol * (np.abs(cr) + span_c))


def _ids():
    names = {0: "full", 1: "cond1", 2: "cond2", 3: "cond3"}
    return [(p, n, i) for p in PRIORS for n in (1, 4) for i in range(N_CONFIGS)], \
        [f"{names[p]}-N{n}-{i}" for p in PRIORS for n in (1, 4) for i in range(N_CONFIGS)]


CASES, CASE_IDS = _ids()


@pytest.mark.parametrize("prior,particles,index", CASES, ids=CASE_IDS)
def test_float_build_matches_reference(lib, prior, particles, index):
    fields, z = random_case(prior, particles, index)
    compare(lib, fields, z, TOL["float"])


@pytest.mark.parametrize("prior,particles,index", CASES, ids=CASE_IDS)
def test_double_build_matches_reference(lib_double, prior, particles, index):
    fields, z = random_case(prior, particles, index)
    compare(lib_double, fields, z, TOL["double"])


@pytest.mark.parametrize("preset", ["sim1", "sim2", "sim3"])
def test_paper_presets_match_reference(any_lib, preset):
    """A full-size paper configuration (M = 2000) on an s1/s2 window."""
    from crpfb import signals
    lib = any_lib
    cfg = getattr(crpfb.Config, preset)(lib=lib, seed=99)
    fields = cfg.as_dict()
    rng = np.random.default_rng(7)
    T = cfg.window_length / cfg.sample_rate
    s, _ = (signals.s2 if preset == "sim3" else signals.s1)(rng, T, -9.0)
    z = s + signals.cgg_noise(rng, s.size)
    compare(lib, fields, z, TOL["double" if lib.is_double else "float"])
