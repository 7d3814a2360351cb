"""The binding under misuse: lifetimes of results, integers C cannot hold, odd
windows, one Detector shared by threads; process_many; and the C limits seen
from Python (configurations beyond the real type, the GEV fit near DBL_MAX
against scipy, the empirical rank against exact fractions)."""

import ctypes
import gc
import math
import threading
import weakref
from fractions import Fraction

import numpy as np
import pytest
from scipy import stats

import crpfb
from crpfb import binding


def small_cfg(lib, **kw):
    fields = dict(filters=64, subs_per_block=8, samples_per_sub=16)
    fields.update(kw)
    return crpfb.Config.sim2(lib=lib, **fields)


def window(det, seed):
    rng = np.random.default_rng(seed)
    n = det.window_length
    t = np.arange(n) / 512.0
    return 0.7 * np.exp(2j * np.pi * (20 * t + 15 * t * t)) + (
        rng.standard_normal(n) + 1j * rng.standard_normal(n)) / np.sqrt(2)


# ---- lifetimes -------------------------------------------------------------------

def test_raw_result_keeps_detector_alive(lib):
    det = crpfb.Detector(small_cfg(lib), threshold=np.inf)
    z = window(det, 1)
    expect = det.process(z).freq
    alive = weakref.ref(det)
    raw = det.process_raw(z)
    del det
    gc.collect()
    assert alive() is not None, "the raw result's arrays point into a freed workspace"
    PK = raw.blocks * raw.subs_per_block
    assert np.array_equal(np.ctypeslib.as_array(raw.freq, shape=(PK,)), expect)


def test_result_keeps_detector_alive(lib):
    det = crpfb.Detector(small_cfg(lib), threshold=np.inf)
    z = window(det, 2)
    alive = weakref.ref(det)
    res = det.process(z)
    del det
    gc.collect()
    assert alive() is not None
    fresh = crpfb.Detector(small_cfg(lib), threshold=np.inf).process(z)
    for name in ("winner", "freq", "chirp", "local", "dcost", "if_curve"):
        assert np.array_equal(getattr(res, name), getattr(fresh, name)), name


def test_result_arrays_survive_next_window(lib):
    """Arrays read lazily: a Result kept while its Detector goes on holds its
    own window's values (compared with a Detector that saw only that window)."""
    det = crpfb.Detector(small_cfg(lib), threshold=np.inf)
    zs = [window(det, s) for s in (3, 4, 5)]
    kept = [det.process(z) for z in zs]
    for z, r in zip(zs, kept):
        ref = crpfb.Detector(small_cfg(lib), threshold=np.inf).process(z)
        assert r.metric == ref.metric
        for name in ("winner", "freq", "chirp", "local", "dcost", "if_curve"):
            assert np.array_equal(getattr(r, name), getattr(ref, name)), name
    assert kept[0].freq is kept[0].freq  # copied once
    no_curve = det.process(zs[0], if_curve=False)
    assert no_curve.if_curve is None and no_curve.freq.size == det.P * det.K


# ---- integers C cannot hold -----------------------------------------------------------

@pytest.mark.parametrize("field,value,error", [
    ("filters", 2**32 + 64, ValueError),
    ("filters", -1, ValueError),
    ("seed", -1, ValueError),
    ("seed", 2**64, ValueError),
    ("prior", 2**31, ValueError),
    ("samples_per_sub", 32.0, TypeError),
    ("blocks", 1.5, TypeError),
    ("filters", "64", TypeError),
    ("sample_rate", "512", TypeError),
])
def test_config_integers_checked(lib, field, value, error):
    with pytest.raises(error):
        crpfb.Config.sim2(lib=lib, **{field: value})
    cfg = crpfb.Config.sim2(lib=lib)
    before = cfg.as_dict()
    with pytest.raises(error):
        cfg.update(**{"q": 3, field: value})  # nothing set when one value is bad
    assert cfg.as_dict() == before
    with pytest.raises(error):
        setattr(cfg, field, value)
    assert cfg.as_dict() == before


def test_config_accepts_numpy_and_extremes(lib):
    cfg = crpfb.Config.sim2(lib=lib, filters=np.uint32(100), seed=2**64 - 1, sigma_v=np.float32(2))
    assert (cfg.filters, cfg.seed, cfg.sigma_v) == (100, 2**64 - 1, 2.0)


def test_call_integers_checked(lib):
    det = crpfb.Detector(small_cfg(lib), threshold=np.inf)
    det.process(window(det, 6))
    with pytest.raises(ValueError):
        det.set_threads(2**32 + 2)
    with pytest.raises(TypeError):
        det.set_threads(1.7)
    with pytest.raises(ValueError):
        det.set_threads(-1)
    with pytest.raises(ValueError):
        det.filter_costs(2**32)
    with pytest.raises(ValueError):
        det.filter_costs(-1)
    with pytest.raises(TypeError):
        det.filter_costs(0.0)
    with pytest.raises(ValueError):
        det.filter_trajectory(0, 2**32 + 1)
    with pytest.raises(TypeError):
        det.set_threshold("3")
    # values the type holds still reach C and its status
    with pytest.raises(crpfb.CrpfbError) as e:
        det.set_threads(2**32 - 1)
    assert e.value.name == "CRPFB_E_THREADS"
    with pytest.raises(crpfb.CrpfbError) as e:
        det.filter_costs(2**32 - 1)
    assert e.value.name == "CRPFB_E_ARGUMENT"


def test_odd_interleaved_window_raises(lib):
    det = crpfb.Detector(small_cfg(lib), threshold=np.inf)
    z = window(det, 7).astype(lib.cdtype).view(lib.dtype)
    before = det.process(z).metric
    for bad in (z[:-1], np.concatenate([z, z[:1]])):
        with pytest.raises(crpfb.CrpfbError) as e:
            det.process(bad)
        assert e.value.name == "CRPFB_E_WINDOW_LENGTH" and "odd" in str(e.value)
    assert det.process(z).metric == before


# ---- one Detector, several threads ----------------------------------------------------------

def test_threads_share_one_detector(lib):
    """ctypes releases the GIL during crpfb_process: without the Detector's
    lock, threads overwrite each other's window and result."""
    det = crpfb.Detector(small_cfg(lib, filters=256), threshold=np.inf)
    zs = [window(det, 10 + t) for t in range(4)]
    expect = [crpfb.Detector(small_cfg(lib, filters=256), threshold=np.inf).process(z) for z in zs]
    bad = []

    def work(t):
        for _ in range(25):
            r = det.process(zs[t])
            if r.metric != expect[t].metric or not np.array_equal(r.freq, expect[t].freq):
                bad.append(t)
            m = det.process_many(np.stack([zs[t], zs[t]]))
            if not np.all(m.metric == expect[t].metric):
                bad.append(t)

    threads = [threading.Thread(target=work, args=(t,)) for t in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not bad


# ---- process_many -------------------------------------------------------------------------

def test_process_many_matches_process(lib):
    det = crpfb.Detector(small_cfg(lib, blocks=2, prior=crpfb.PRIOR_COND3), threshold=0.0)
    Z = np.stack([window(det, s) for s in range(6)])
    one = [det.process(z) for z in Z]
    det.set_threshold(float(np.median([r.metric for r in one])))
    one = [det.process(z) for z in Z]
    many = det.process_many(Z)
    assert len(many) == 6 and many.winner.shape == (6, 2)
    assert np.array_equal(many.metric, [r.metric for r in one])
    assert np.array_equal(many.detected, [r.detected for r in one])
    assert 0 < many.detected.sum() < 6
    assert np.array_equal(many.winner, np.stack([r.winner for r in one]))
    # interleaved reals, complex128 converted like process does
    real = Z.astype(lib.cdtype).view(lib.dtype)
    assert np.array_equal(det.process_many(real).metric, many.metric)
    assert len(det.process_many(Z[:0])) == 0


def test_process_many_refusals(lib):
    det = crpfb.Detector(small_cfg(lib), threshold=np.inf)
    Z = np.stack([window(det, s) for s in range(3)])
    with pytest.raises(ValueError):
        det.process_many(Z[0])
    with pytest.raises(crpfb.CrpfbError) as e:
        det.process_many(Z[:, :-1])
    assert e.value.name == "CRPFB_E_WINDOW_LENGTH"
    Z[1, 3] = np.nan
    with pytest.raises(crpfb.CrpfbError) as e:
        det.process_many(Z)
    assert e.value.name == "CRPFB_E_NONFINITE_INPUT"


# ---- C limits seen from Python -------------------------------------------------------------

def test_config_beyond_the_real_type(any_lib):
    cfg = crpfb.Config.sim2(lib=any_lib, sample_rate=3e38, samples_per_sub=2, subs_per_block=2,
                            filters=4, f_min=-1.0, f_max=1.0, c_min=-1.0, c_max=1.0, sigma_v=1e39)
    if not any_lib.is_double:
        with pytest.raises(crpfb.CrpfbError) as e:
            crpfb.Detector(cfg, threshold=np.inf)
        assert e.value.name == "CRPFB_E_REAL_RANGE"
    else:
        det = crpfb.Detector(cfg, threshold=np.inf)
        r = det.process(window(det, 1))
        assert math.isfinite(r.metric) and np.all(np.isfinite(r.freq)) and np.all(np.isfinite(r.chirp))
    wide = crpfb.Config.sim2(lib=any_lib, filters=4, sample_rate=1e300, f_min=-1e308, f_max=1e308)
    with pytest.raises(crpfb.CrpfbError) as e:
        wide.check()
    assert e.value.name == ("CRPFB_E_REAL_RANGE" if any_lib.is_double else "CRPFB_E_SAMPLE_RATE")


def test_gev_fit_near_dbl_max_against_scipy(lib_double):
    """Samples near DBL_MAX: the fit of x equals scipy's fit of x / 2^1000
    scaled back (scipy sees moderate numbers; c = -xi)."""
    rng = np.random.default_rng(5)
    y = stats.genextreme.rvs(-0.1, loc=60.0, scale=4.0, size=600, random_state=rng)
    x = np.ldexp(y, 1017)  # up to ~1e308
    assert np.all(np.isfinite(x)) and x.max() > 1e307
    with np.errstate(over="ignore"):
        assert not np.isfinite(np.sum(x))
    g = crpfb.gev_fit(x, lib=lib_double)
    c, loc, scale = stats.genextreme.fit(y, -0.1, loc=60.0, scale=4.0)
    assert g.mu == pytest.approx(math.ldexp(loc, 1017), rel=1e-4)
    assert g.sigma == pytest.approx(math.ldexp(scale, 1017), rel=2e-3)
    assert g.xi == pytest.approx(-c, abs=5e-3)


def _rank_exact(n, pfa):
    """crpfb_threshold.h's rule in exact fractions."""
    p = Fraction(pfa) * n
    k = math.floor(p)
    d = (k + 1) - p
    if d <= p * Fraction(1, 2**52) and d <= Fraction(1, 2**10):
        k += 1
    return 0 if k < 1 or k >= n else n - k


def test_threshold_rank_against_fractions(lib):
    fn = lib.dll.crpfb_threshold_rank
    fn.argtypes = [ctypes.c_size_t, ctypes.c_double]
    fn.restype = ctypes.c_size_t
    rng = np.random.default_rng(11)
    bits = 8 * ctypes.sizeof(ctypes.c_size_t)
    cases = [(10**13, 0.1), (2**62, 2.0**-20), (10**6, 1e-6), (10**18, 1e-6), (100, 0.29),
             (2**bits - 1, 0.5), (10**5, 1e-3), (999, 1e-3)]
    for _ in range(3000):
        n = int(rng.integers(1, 2**63)) >> int(rng.integers(0, 63))
        pfa = float(10.0 ** rng.uniform(-18, -0.01))
        if rng.integers(0, 2):
            pfa = float(rng.integers(1, 1000)) * 10.0 ** -int(rng.integers(1, 15))  # decimal-like
        cases.append((max(n, 1), min(pfa, 0.999)))
    for n, pfa in cases:
        r = fn(n, pfa)
        assert r == _rank_exact(n, pfa), (n, pfa)
        if r:
            k = n - r  # k / n never exceeds pfa by a whole sample
            assert Fraction(k) < Fraction(pfa) * n + 1
            if Fraction(pfa) * n >= 10**12:
                assert Fraction(k, n) <= Fraction(pfa) * (1 + Fraction(1, 2**52))
