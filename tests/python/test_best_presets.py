"""The best presets (crpfb_config_best_sim1/2/3): what they are, their table
thresholds, and the false-alarm rate those thresholds give on fresh noise-only
windows (other seeds than the table's) in noises the table was and was not
made on."""

import math

import numpy as np
import pytest

import crpfb
from crpfb import signals
from crpfb.thresholds import DEFAULT_PFA

GEOMETRIES = ("sim1", "sim2", "sim3")


def binomial_band(n, p, z=3.9):
    """Counts of n Bernoulli(p) trials outside which the chance is about 1e-4."""
    sd = math.sqrt(n * p * (1 - p))
    return max(0, math.floor(n * p - z * sd)), math.ceil(n * p + z * sd)


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_preset_is_its_geometry_behind_the_adaptive_front_end(lib, geometry):
    best = crpfb.Config.best(geometry, lib=lib)
    paper = getattr(crpfb.Config, geometry)(lib=lib)
    assert best.front_end_adaptive == 1 and best.front_end_shape == 0.0
    assert best.followup_candidates > 0 and best.followup_whole == 1
    for name in ("samples_per_sub", "subs_per_block", "blocks", "filters", "f_min", "f_max",
                 "c_min", "c_max", "prior", "seed"):
        assert getattr(best, name) == getattr(paper, name), name
    best.check()


def test_unknown_geometry_refused(lib):
    with pytest.raises(ValueError):
        crpfb.Config.best("sim4", lib=lib)


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_table_has_the_preset(lib, geometry):
    if lib.dtype != np.float32:
        pytest.skip("the table holds the float build's metrics")
    cfg = crpfb.Config.best(geometry, lib=lib)
    # one threshold whatever the noise shape asked for (the shape family's entry)
    v = [crpfb.threshold_lookup(cfg, 1e-3, shape, method="auto") for shape in (1.0, 0.5, 0.3)]
    assert math.isfinite(v[0]) and v[0] == v[1] == v[2]
    assert crpfb.threshold_lookup(cfg, 1e-2, 1.0, method="auto") < v[0]
    # a Detector without a threshold has the table's, as crpfb-detect takes it
    det = crpfb.Detector(cfg, lib=lib)
    assert det.threshold == pytest.approx(
        crpfb.threshold_lookup(cfg, DEFAULT_PFA, 1.0, method="auto"), rel=1e-6)


def _noise(rng, n, kind):
    if kind == "impulsive":   # complex Gaussian, 1 % of samples 20 dB stronger
        w = (rng.standard_normal(n) + 1j * rng.standard_normal(n)) / math.sqrt(2)
        w[rng.random(n) < 0.01] *= 10.0
        return w
    return signals.cgg_noise(rng, n, kind) * 10 ** rng.uniform(-2, 2)   # any power


@pytest.mark.parametrize("geometry,kind,windows", [
    ("sim2", 1.0, 2500), ("sim2", 0.5, 2500), ("sim2", "impulsive", 1500),
    ("sim1", 1.0, 2000), ("sim3", 0.5, 2000)])
def test_table_threshold_holds_on_fresh_noise(lib, geometry, kind, windows):
    """Realised P_fa at the table's nominal 1e-2 (as the tools take it), on
    noise the table never saw (and, for impulses, on noise it was not made for),
    within the binomial band of the nominal rate. The paper's CRPFB at its
    own Gaussian entry, on the impulsive noise, is far outside (checked too,
    so the band can fail)."""
    if lib.dtype != np.float32:
        pytest.skip("the table holds the float build's metrics")
    cfg = crpfb.Config.best(geometry, lib=lib)
    det = crpfb.Detector(cfg, lib=lib, threshold=crpfb.threshold_lookup(cfg, 1e-2, 1.0, "auto"))
    det.set_threads(2)
    rng = np.random.default_rng([windows, 77, int(geometry[-1])])
    n = cfg.window_length
    z = [_noise(rng, n, kind) for _ in range(windows)]
    hits = sum(det.metric(w) > det.threshold for w in z)
    lo, hi = binomial_band(windows, 1e-2)
    assert lo <= hits <= hi, f"{hits} false alarms in {windows} windows"
    if kind == "impulsive":
        paper = crpfb.Config.sim2(lib=lib)
        p = crpfb.Detector(paper, lib=lib, threshold=crpfb.threshold_lookup(paper, 1e-2, 1.0))
        assert sum(p.metric(w) > p.threshold for w in z[:300]) > 100


@pytest.mark.parametrize("kind", [1.0, 0.5])
def test_table_threshold_holds_at_1e3(lib, kind):
    """The same at the table's nominal 1e-3 (the shape family's empirical
    threshold), sim2, Gaussian and CGG(0.5) noise: 60,000 fresh windows, so the
    band (about 1e-4 outside it) is 0.5-1.5 x nominal; docs/results/noise/table_pfa.md
    has 10^5 windows per cell of 7 noises and 3 geometries."""
    if lib.dtype != np.float32:
        pytest.skip("the table holds the float build's metrics")
    cfg = crpfb.Config.best("sim2", lib=lib)
    thr = crpfb.threshold_lookup(cfg, 1e-3, 1.0, "auto")
    det = crpfb.Detector(cfg, lib=lib, threshold=thr)
    det.set_threads(2)
    rng = np.random.default_rng([60000, 78, int(10 * kind)])
    windows, n, hits = 60000, cfg.window_length, 0
    for _ in range(windows // 2000):
        z = signals.cgg_noise(rng, 2000 * n, kind).reshape(2000, n)
        z *= 10 ** rng.uniform(-2, 2, size=(2000, 1))   # any power
        hits += int(np.sum(det.process_many(z).metric > thr))
    lo, hi = binomial_band(windows, 1e-3)
    assert lo <= hits <= hi, f"{hits} false alarms in {windows} windows"


@pytest.mark.parametrize("kind", [1.0, 0.5, "impulsive"])
def test_known_power_table_threshold_holds_in_a_stream(lib, kind):
    """Told the noise power (front_end_known_power) by a stream's running
    floor: the scale-free entry's nominal 1e-2 (its linear windows mapped
    onto that entry by the preset's h0_mean and h0_sd) on 10,000 fresh sim2
    windows of one stream at a random power, within the binomial band."""
    if lib.dtype != np.float32:
        pytest.skip("the table holds the float build's metrics")
    cfg = crpfb.Config.best("sim2", lib=lib, front_end_known_power=1)
    thr = crpfb.threshold_lookup(cfg, 1e-2, 1.0, "auto")
    assert thr == crpfb.threshold_lookup(crpfb.Config.best("sim2", lib=lib), 1e-2, 1.0, "auto")
    assert cfg.front_end_h0_mean > 0 and cfg.front_end_h0_sd > 0
    n, windows = cfg.window_length, 10000
    rng = np.random.default_rng([windows, 79, 0 if kind == "impulsive" else int(10 * kind)])
    s = crpfb.Stream(cfg, hop=n, threshold=thr, threads=2)
    scale, hits = 10 ** rng.uniform(-2, 2), 0
    for _ in range(windows // 2000):   # one power for the whole stream
        z = _noise(rng, 2000 * n, "impulsive") if kind == "impulsive" else \
            signals.cgg_noise(rng, 2000 * n, kind)
        hits += sum(w.detected for w in s.push(scale * z))
    lo, hi = binomial_band(windows, 1e-2)
    assert lo <= hits <= hi, f"{hits} false alarms in {windows} windows"
