"""The coherent follow-up (crpfb_config followup_*) against the numpy
reference model, the exported best detector, and the refusals of bad
follow-up settings."""

import numpy as np
import pytest

import crpfb
from crpfb import reference as ref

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
    return cfg, z


@pytest.mark.parametrize("index", range(N_CASES))
def test_followup_matches_reference(any_lib, index):
    lib = any_lib
    cfg, z = random_case(index)
    det = crpfb.Detector(crpfb.Config(lib=lib, **cfg), lib=lib, threshold=np.inf)
    got = det.process(z, if_curve=False).metric
    want = ref.run(ref.RefConfig(**cfg), z).metric
    tol = 1e-3 if lib.dtype == np.float32 else 1e-8
    assert got == pytest.approx(want, rel=tol)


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
])
def test_bad_followup_refused(lib, bad):
    cfg = crpfb.Config.sim2(lib=lib, **crpfb.BEYOND_PAPER)
    cfg.update(**bad)
    with pytest.raises(crpfb.CrpfbError) as e:
        cfg.check()
    assert e.value.name == "CRPFB_E_FOLLOWUP"
