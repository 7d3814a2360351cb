"""The convex-hull H0 region on repeated and collinear points against scipy,
and the held-out choice of its peel depth (crpfb_hull_calibrate)."""

import faulthandler

import numpy as np
import pytest
from scipy.spatial import ConvexHull, QhullError

import crpfb


@pytest.fixture(autouse=True)
def bounded():
    """A peel that does not end (inside C, where no Python signal handler
    runs) ends the run with a traceback instead of hanging it."""
    faulthandler.dump_traceback_later(120, exit=True)
    yield
    faulthandler.cancel_dump_traceback_later()


def outside(hx, hy, px, py):
    """Strictly outside a counter-clockwise polygon (numpy, every edge)."""
    px, py = np.asarray(px, float)[:, None], np.asarray(py, float)[:, None]
    ax, ay = hx[None, :], hy[None, :]
    bx, by = np.roll(hx, -1)[None, :], np.roll(hy, -1)[None, :]
    return ((bx - ax) * (py - ay) - (by - ay) * (px - ax) < 0).any(axis=1)


def scipy_hull(x, y):
    """(area, set of vertex points) of scipy's hull; area 0 when degenerate."""
    pts = np.unique(np.column_stack([x, y]), axis=0)
    try:
        h = ConvexHull(pts)
    except QhullError:
        return 0.0, None
    return h.volume, {tuple(p) for p in pts[h.vertices]}


def heavy_points(rng, n):
    """Coordinates on a coarse dyadic lattice (many repeats; exact cross
    products, so collinearity is exact for both hulls), a share on one line."""
    x = np.round(rng.standard_normal(n) * 8) / 8
    y = np.round(rng.standard_normal(n) * 3, 0)
    line = rng.random(n) < 0.3
    y[line] = 2 * x[line] + 1
    return x, y


def test_six_repeated_points():
    x = np.array([0, 0, 2, 2, 2, 2.0])
    y = np.array([2, 2, 0, 0, 1, 1.0])
    for peel in range(4):
        h = crpfb.hull_learn(x, y, peel=peel)
        assert h.area == pytest.approx(1.0 if peel < 2 else 0.0)


@pytest.mark.parametrize("seed", range(6))
def test_repeated_and_collinear_against_scipy(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(200, 3000))
    x, y = heavy_points(rng, n)
    area, verts = scipy_hull(x, y)
    h0 = crpfb.hull_learn(x, y, peel=0)
    assert h0.area == pytest.approx(area, rel=1e-12)
    assert {(a, b) for a, b in zip(h0.x, h0.y)} == verts
    assert not h0.detect(x, y).any()
    for peel in sorted({1, 5, 30, int(rng.integers(2, 100))}):
        h = crpfb.hull_learn(x, y, peel=peel)
        out = h.detect(x, y)
        assert out.sum() <= peel                       # peeled points may sit on the hull
        assert np.array_equal(out, outside(h.x, h.y, x, y))
        inside_area, inside_verts = scipy_hull(x[~out], y[~out])
        assert h.area == pytest.approx(inside_area, rel=1e-12)   # the hull of what it keeps
        assert {(a, b) for a, b in zip(h.x, h.y)} == inside_verts
        assert h.area <= h0.area


def test_all_collinear_and_all_equal():
    x = np.repeat(np.arange(5.0), 40)
    for peel in (0, 3, 150):
        h = crpfb.hull_learn(x, 3 * x - 1, peel=peel)
        assert h.area == 0 and len(h.x) <= 2
        assert not h.detect(4.0, 11.0) or peel >= 40
    h = crpfb.hull_learn(np.full(50, 2.0), np.full(50, -1.0), peel=47)
    assert len(h.x) == 1 and not h.detect(2.0, -1.0) and h.detect(2.0, -0.5)


# ---- the depth chosen on held-out points -------------------------------------

def gaussian(rng, n):
    return rng.standard_normal(n), rng.gamma(3.0, 1.0, n)


@pytest.mark.parametrize("pfa", [1e-2, 3e-2])
def test_calibrated_depth_is_nearest_on_held_out(pfa):
    rng = np.random.default_rng(7)
    x, y = gaussian(rng, 4000)
    hx, hy = gaussian(rng, 6000)
    h = crpfb.hull_learn(x, y, pfa=pfa, holdout=(hx, hy))
    rate = lambda g: outside(g.x, g.y, hx, hy).mean()   # noqa: E731
    assert h.holdout_pfa == pytest.approx(rate(h), abs=0)
    assert h.holdout_n == hx.size
    # nearest of the depths around pfa, from hulls learned independently at each depth
    rates = [rate(crpfb.hull_learn(x, y, peel=r)) for r in range(0, 2 * int(pfa * 4000) + 20)]
    assert all(np.diff(rates) >= 0)                     # the hulls are nested
    lo = max(r for r, v in enumerate(rates) if v <= pfa)
    best = lo if lo + 1 == len(rates) or pfa - rates[lo] <= rates[lo + 1] - pfa else lo + 1
    assert h.peeled == best
    # fresh H0 points: the realised rate meets pfa within the held-out noise
    fx, fy = gaussian(rng, 40000)
    realised = h.detect(fx, fy).mean()
    assert 0.7 * pfa <= realised <= 1.3 * pfa
    nominal = crpfb.hull_learn(x, y, pfa=pfa)
    assert nominal.detect(fx, fy).mean() > realised    # floor(pfa n) peels too many


def test_calibrate_refusals():
    rng = np.random.default_rng(3)
    x, y = gaussian(rng, 300)
    hx, hy = gaussian(rng, 5000)
    # 300 points: the bare hull already lets ~4% out, far above 1e-3
    with pytest.raises(crpfb.CrpfbError, match="HULL_PFA"):
        crpfb.hull_learn(x, y, pfa=1e-3, holdout=(hx, hy))
    with pytest.raises(ValueError, match="held-out"):
        crpfb.hull_learn(x, y, pfa=1e-3, holdout=(hx[:500], hy[:500]))
    with pytest.raises(ValueError, match="differ"):
        crpfb.hull_learn(x, y, pfa=1e-2, holdout=(hx, hy[:10]))
    with pytest.raises(TypeError, match="pair"):
        crpfb.hull_learn(x, y, pfa=1e-2, holdout=hx)
    with pytest.raises(ValueError, match="needs pfa"):
        crpfb.hull_learn(x, y, peel=2, holdout=(hx, hy))
    hy2 = hy.copy()
    hy2[5] = np.nan
    with pytest.raises(crpfb.CrpfbError, match="NONFINITE"):
        crpfb.hull_learn(x, y, pfa=1e-2, holdout=(hx, hy2))
    with pytest.raises(TypeError, match="peel"):
        crpfb.hull_learn(x, y, peel=2.0)
