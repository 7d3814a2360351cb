"""The coherent follow-up (crpfb_config followup_*) against the numpy
reference model (its statistic, and the track it gives: the winning
candidate's refined model), the exported best detector, and the refusals
of bad follow-up settings."""

import numpy as np
import pytest

import crpfb
from crpfb import reference as ref
from crpfb import signals

N_CASES = 25


def random_case(index):
    rng = np.random.default_rng([index, 20261215])
    fs = float(rng.choice([256.0, 512.0]))
    L = int(rng.choice([8, 16, 32]))
    S = int(rng.integers(1, 4))
    levels = int(rng.integers(0, 3))
    K = (S << max(levels - 1, 0)) * int(rng.integers(1, 4))
    P = int(rng.integers(1, 3))
    M = int(rng.integers(1, 70))
    cfg = dict(sample_rate=fs, samples_per_sub=L, subs_per_block=K, blocks=P, filters=M,
               particles=1, f_min=-60.0, f_max=60.0, c_min=-100.0, c_max=100.0,
               prior=crpfb.PRIOR_COND2 if P == 1 else crpfb.PRIOR_COND3,
               sigma_v=float(rng.uniform(0.0, 8.0)), q=5, seed=int(rng.integers(0, 2 ** 40)),
               followup_candidates=int(rng.integers(1, min(M, 8) + 1)), followup_spans=S,
               followup_freq_cells=int(rng.integers(0, 5)),
               followup_chirp_cells=int(rng.integers(0, 5)), followup_levels=levels,
               followup_bank_weight=float(rng.choice([0.0, 0.5, 1.25])),
               followup_whole=int(rng.integers(0, 2)))
    n = P * K * L
    t = np.arange(n) / fs
    z = (rng.normal(size=n) + 1j * rng.normal(size=n)) / np.sqrt(2)
    z = z + 0.7 * np.exp(2j * np.pi * (rng.uniform(-30, 30) * t + 0.5 * rng.uniform(-60, 60) * t * t))
    # (drawn last: the cases before the option are the same windows)
    cfg["followup_keep"] = int(rng.integers(0, cfg["followup_candidates"] + 1))
    return cfg, z


def assert_track_equal(got, want, single):
    """The result's winner, track, local metrics and cost increments against
    the reference's (the follow-up winner's refined model)."""
    assert list(got.winner) == list(want.winner)
    rtol = 1e-4 if single else 1e-9
    assert np.allclose(got.freq, want.freq, rtol=rtol, atol=rtol * 10)
    assert np.allclose(got.chirp, want.chirp, rtol=rtol, atol=rtol * 100)
    e = want.energy
    assert np.allclose(got.local, want.local, rtol=rtol * 10, atol=rtol * 10 * e.max())
    assert np.allclose(got.dcost, want.dcost, rtol=rtol * 10, atol=rtol * 10 * e.max())


@pytest.mark.parametrize("index", range(N_CASES))
def test_followup_matches_reference(any_lib, index):
    lib = any_lib
    cfg, z = random_case(index)
    det = crpfb.Detector(crpfb.Config(lib=lib, **cfg), lib=lib, threshold=np.inf)
    res = det.process(z, if_curve=False)
    want = ref.run(ref.RefConfig(**cfg), z)
    tol = 1e-3 if lib.dtype == np.float32 else 1e-8
    assert res.metric == pytest.approx(want.metric, rel=tol)
    assert_track_equal(res, want, lib.dtype == np.float32)


def chirp_window(seed, snr_db=-10.0):
    """An s1 chirp of sim2 (T = 1 s) in CGG(0.5) noise, and its true IF."""
    rng = np.random.default_rng([seed, 20261223])
    s, f = signals.s1(rng, 1.0, snr_db)
    return s + signals.cgg_noise(rng, s.size, shape=0.5), f


@pytest.mark.parametrize("whole", [1, 0])
def test_if_curve_is_the_refined_model(lib, whole):
    """Best sim2 preset at -10 dB: the IF curve is the follow-up winner's
    refined model (the whole block's cubic, or per half-second span the
    refined quadratic) evaluated on the window by numpy from the
    reference's coefficients, within the tangent's bound
    max|IF''| ((L-1) ts)^2 / 8; the track and local metrics are the
    reference's. The bank's Psi in the metric is the bank winner's."""
    cfg = crpfb.Config.best("sim2", lib=lib, followup_whole=whole)
    rcfg = ref.RefConfig(**cfg.as_dict())
    z, _ = chirp_window(whole)
    res = crpfb.Detector(cfg, lib=lib, threshold=np.inf).process(z)
    want = ref.run(rcfg, z)
    model = want.model[0]
    assert len(model) == ref.model_spans(rcfg) == (1 if whole else 2)
    fs, L = rcfg.sample_rate, rcfg.samples_per_sub
    Ls = 512 // len(model)
    x = np.arange(Ls) / fs - 0.5 * (Ls - 1) / fs
    expect = np.concatenate([a[0] + a[1] * x + a[2] * x * x + a[3] * x ** 3 for a in model])
    curv = max(np.max(np.abs(2 * a[2] + 6 * a[3] * x)) for a in model)
    bound = curv * ((L - 1) / fs) ** 2 / 8 + 1e-3
    assert np.max(np.abs(res.if_curve - expect)) <= bound
    assert np.allclose(ref.model_if(rcfg, model), expect)
    assert_track_equal(res, want, lib.dtype == np.float32)
    assert res.metric == pytest.approx(want.metric, rel=1e-3)


def test_refined_track_beats_bank_winner(lib):
    """Over 36 windows at -10 dB (CGG(0.5)), the result's IF RMSE against the
    truth is far below the bank winner's (its least-cost filter's
    trajectory: the track before the follow-up refined it). Measured: about
    0.5 Hz against 2.6 Hz RMS (docs/results/best/if_rmse.md)."""
    cfg = crpfb.Config.best("sim2", lib=lib)
    det = crpfb.Detector(cfg, lib=lib, threshold=np.inf)
    tau = np.arange(cfg.as_dict()["samples_per_sub"]) / 512.0
    refined, bank = [], []
    for seed in range(100, 136):
        z, f = chirp_window(seed)
        res = det.process(z)
        fk, ck = det.filter_trajectory(0, int(np.argmin(det.filter_costs(0))))
        curve = (fk.astype(float)[:, None] + ck.astype(float)[:, None] * tau).ravel()
        refined.append(np.sqrt(np.mean((res.if_curve - f) ** 2)))
        bank.append(np.sqrt(np.mean((curve - f) ** 2)))
    assert np.mean(refined) < 0.5 * np.mean(bank)
    assert np.median(refined) < 1.0


def test_followup_off_is_the_paper(lib):
    cfg, z = random_case(3)
    off = dict(cfg, followup_candidates=0)
    det = crpfb.Detector(crpfb.Config(lib=lib, **off), lib=lib, threshold=np.inf)
    r = ref.run(ref.RefConfig(**off), z)
    assert det.process(z, if_curve=False).metric == pytest.approx(r.metric, rel=1e-4)
    assert r.metric == pytest.approx(float(np.sum(r.local)))


def test_beyond_paper_preset(lib):
    a = crpfb.Config.sim2(lib=lib, **crpfb.BEYOND_PAPER).as_dict()
    b = crpfb.Config.beyond_paper(lib=lib).as_dict()
    assert a == b
    assert b["followup_candidates"] > 0
    # the follow-up needs its own workspace segment
    assert crpfb.Config.beyond_paper(lib=lib).workspace_size > crpfb.Config.sim2(lib=lib).workspace_size


@pytest.mark.parametrize("bad", [
    dict(followup_spans=0),
    dict(followup_spans=3),                    # does not divide K = 16
    dict(followup_candidates=65),              # above CRPFB_FOLLOWUP_MAX
    dict(filters=4, followup_candidates=5),    # more candidates than filters
    dict(particles=4),                         # the bank's trajectories must be data-free
    dict(followup_freq_cells=1025),
    dict(followup_levels=9),
    dict(followup_spans=16, followup_levels=2),  # 32 spans of a 16-subinterval block
    dict(followup_bank_weight=-1.0),
    dict(followup_bank_weight=float("nan")),
    dict(followup_whole=2),
    dict(followup_keep=9),                     # more kept than the 8 candidates
])
def test_bad_followup_refused(lib, bad):
    cfg = crpfb.Config.sim2(lib=lib, **crpfb.BEYOND_PAPER)
    cfg.update(**bad)
    with pytest.raises(crpfb.CrpfbError) as e:
        cfg.check()
    assert e.value.name == "CRPFB_E_FOLLOWUP"
