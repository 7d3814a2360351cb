"""The grid evaluation (EVAL_GRID) of the library against the numpy reference
model: the reference rounds every state to the grid and correlates directly
(no FFT), so the C power maps, look-ups and tiles are checked filter by filter;
winner, track and metric must follow."""

import os

import numpy as np
import pytest

import crpfb
from crpfb import reference as ref
from crpfb import signals


def _near_boundary(cfg, p, M):
    """Filters whose state comes within 1e-3 cell of a rounding boundary at
    some step (float and double may round those differently)."""
    _, df, dc = ref.grid_steps(cfg)
    bad = np.zeros(M, dtype=bool)
    for m in range(M):
        f, c = ref.trajectory(cfg, p, m)
        for x in (f / df, c / dc):
            r = x - np.floor(x)
            bad[m] |= np.any(np.abs(r - 0.5) < 1e-3)
    return bad


# CRPFB_GRID_SMALL=1: the library under test (CRPFB_LIB) is a CRPFB_GRID_SMALL
# build (make grid-small-python); its costs follow the reference's 16-bit states
SMALL = os.environ.get("CRPFB_GRID_SMALL") == "1"

CASES = {
    "sim2": dict(preset="sim2", filters=300),
    "sim3-steps": dict(preset="sim3", filters=120, grid_df=8.0, grid_dc=20.0),
    "sim1-L24": dict(preset="sim1", filters=150, sample_rate=384.0, samples_per_sub=24),
    # (the 16-bit states hold chirp steps down to about 1.1 Hz/s for sim2: a
    # narrow prior with a fast walk spreads beyond the map's rows instead)
    "sim2-tiles": (dict(preset="sim2", filters=120, grid_dc=8.0, c_min=-10.0, c_max=10.0, sigma_v=10.0)
                   if SMALL else dict(preset="sim2", filters=120, grid_dc=0.25)),
}


def _near_boundary_small(cfg, p):
    """Filters whose 16-bit state comes within 1e-3 cell plus 2 units of a
    rounding boundary (C rounds the normals in float, the reference in
    double: now and then one unit apart)."""
    _, df, dc = ref.grid_steps(cfg)
    fk, ck = ref.small_grid_states(cfg, p)
    K = cfg.subs_per_block
    C, _ = ref.state_bounds(cfg)
    s = 15
    while s > 0 and not (C / dc * 2.0 ** s + K + 1 <= 32767.0):
        s -= 1
    tol_f = 1e-3 + 2 * (cfg.sample_rate / 65536.0) / df
    tol_c = 1e-3 + 2 / 2.0 ** s
    bad = np.zeros(cfg.filters, dtype=bool)
    for x, tol in ((fk / df, tol_f), (ck / dc, tol_c)):
        r = x - np.floor(x)
        bad |= np.any(np.abs(r - 0.5) < tol, axis=0)
    return bad


@pytest.mark.parametrize("case", sorted(CASES))
def test_grid_matches_reference(any_lib, case):
    if SMALL and any_lib.is_double:
        pytest.skip("CRPFB_GRID_SMALL: the float library under test only")
    kw = dict(CASES[case])
    preset = kw.pop("preset")
    cfg = getattr(crpfb.Config, preset)(lib=any_lib, seed=11, evaluation=crpfb.EVAL_GRID, **kw)
    fields = cfg.as_dict()
    rc = ref.RefConfig(**fields)
    rng = np.random.default_rng(5)
    T = cfg.window_length / cfg.sample_rate
    s, _ = signals.s1(rng, T, -6.0, fs=cfg.sample_rate)
    z = (s + signals.cgg_noise(rng, s.size)).astype(any_lib.cdtype)
    det = crpfb.Detector(cfg, threshold=np.inf)
    res = det.process(z)
    want = ref.run(rc, z.astype(np.complex128))
    P, M = rc.blocks, rc.filters
    tol = 2e-4 if not any_lib.is_double else 1e-9
    for p in range(P):
        got = det.filter_costs(p).astype(np.float64)
        scale = np.sum(want.energy[p * rc.subs_per_block:(p + 1) * rc.subs_per_block])
        if SMALL:
            zb = z.astype(np.complex128).reshape(P, rc.subs_per_block, rc.samples_per_sub)[p]
            costs = ref.grid_costs(rc, zb, p, small=True)
            err = np.abs(got - costs) / scale
            near = _near_boundary_small(rc, p)
            assert np.mean(near) < 0.5
        else:
            err = np.abs(got - want.costs[p]) / scale
            near = _near_boundary(rc, p, M)
        ok = (err < tol) | near
        assert ok.all(), f"block {p}: {np.sum(~ok)} filters differ, worst {err.max():.3g}"
        assert res.winner[p] == want.winner[p]
    assert res.metric == pytest.approx(want.metric, rel=1e-4)
    np.testing.assert_allclose(res.freq, want.freq, rtol=1e-5, atol=1e-3)
    np.testing.assert_allclose(res.chirp, want.chirp, rtol=1e-5, atol=1e-2)
    np.testing.assert_allclose(res.local, want.local, rtol=1e-4, atol=1e-4 * want.metric)


def test_grid_never_beats_exact(lib):
    """The grid winner's exact metric cannot exceed the exact bank's (the exact
    winner maximises it), here and in the reference."""
    rng = np.random.default_rng(3)
    exact = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=400), threshold=np.inf)
    grid = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=400, evaluation=crpfb.EVAL_GRID), threshold=np.inf)
    for _ in range(10):
        s, _ = signals.s1(rng, 1.0, -9.0)
        z = (s + signals.cgg_noise(rng, s.size)).astype(lib.cdtype)
        assert grid.process(z).metric <= exact.process(z).metric * (1 + 1e-6)


@pytest.mark.parametrize("fields, name", [
    (dict(evaluation=2), "CRPFB_E_EVALUATION"),
    (dict(evaluation=crpfb.EVAL_GRID, particles=4), "CRPFB_E_EVALUATION"),
    (dict(evaluation=crpfb.EVAL_GRID, grid_df=5.0), "CRPFB_E_GRID_STEP"),
    (dict(evaluation=crpfb.EVAL_GRID, grid_dc=-1.0), "CRPFB_E_GRID_STEP"),
    (dict(evaluation=crpfb.EVAL_GRID, grid_dc=float("nan")), "CRPFB_E_GRID_STEP"),
])
def test_grid_refusals(lib, fields, name):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.Detector(crpfb.Config.sim2(lib=lib, **fields), threshold=np.inf)
    assert e.value.name == name
