"""The front end matched to the noise (crpfb_config.front_end_shape): its
formula against the CGG density's score, its efficacy against the Fisher
information, the C detector against the numpy reference model, the
invariances that make s = 0.5 CFAR, and the refusals."""

import math

import numpy as np
import pytest

import crpfb
from crpfb import reference as ref
from crpfb import signals


def test_formula_is_the_cgg_score():
    """g(z) is parallel to -grad log p(z) for p ~ exp(-(alpha |z|^2)^s),
    differentiated numerically (independent of the closed form)."""
    rng = np.random.default_rng(1)
    for s in (0.5, 0.6, 0.8, 0.95):
        alpha = signals.cgg_alpha(s)
        z = signals.cgg_noise(rng, 64, s)
        g = ref.front_end(z, s)
        h = 1e-6
        logp = lambda w: -(alpha * np.abs(w) ** 2) ** s  # noqa: E731
        score = -((logp(z + h) - logp(z - h)) + 1j * (logp(z + 1j * h) - logp(z - 1j * h))) / (2 * h)
        ratio = score / g
        assert np.allclose(ratio.imag, 0, atol=1e-5 * np.abs(ratio).max())
        assert np.all(ratio.real > 0)
        assert np.std(ratio.real) < 1e-5 * np.mean(ratio.real)  # one constant for every sample
        assert np.mean(np.abs(g) ** 2) == pytest.approx(1.0)


def test_efficacy_is_the_fisher_information_ratio():
    """Deflection of a known-signal correlator after the front end over the
    linear one, in CGG(0.5) noise: the Fisher information ratio 6 / 4 (the
    score of exp(-sqrt(6)|z|) has E|.|^2 = 6, the unit Gaussian's 4)."""
    rng = np.random.default_rng(2)
    n, trials, a = 512, 4000, 0.05
    s = np.exp(2j * np.pi * rng.random(n))
    defl = {}
    for shape in (0.0, 0.5):
        h0 = np.empty(trials)
        h1 = np.empty(trials)
        for i in range(trials):
            w = signals.cgg_noise(rng, n, 0.5)
            h0[i] = np.real(np.vdot(s, ref.front_end(w, shape)))
            h1[i] = np.real(np.vdot(s, ref.front_end(w + a * s, shape)))
        defl[shape] = (h1.mean() - h0.mean()) ** 2 / h0.var()
    assert defl[0.5] / defl[0.0] == pytest.approx(1.5, rel=0.12)


def random_case(index):
    rng = np.random.default_rng([index, 20261217])
    shape = float(rng.choice([0.5, 0.5, 0.65, 0.8, 0.95]))
    kind = index % 4
    cfg = dict(filters=int(rng.integers(8, 80)), seed=int(rng.integers(0, 2 ** 40)),
               sigma_v=float(rng.uniform(1.0, 8.0)), front_end_shape=shape)
    if kind == 1:
        cfg.update(evaluation=crpfb.EVAL_GRID)
    elif kind == 2:
        cfg.update(followup_candidates=4, followup_spans=2, followup_freq_cells=2,
                   followup_chirp_cells=2, followup_levels=2)
    elif kind == 3:
        cfg.update(algorithm=crpfb.ALGO_FB_CRPF, filters=4, particles=16)
    s, _ = signals.s1(rng, 1.0, -6.0)
    z = s + signals.cgg_noise(rng, 512, 0.5)
    z[rng.integers(0, 512, 3)] = 0  # zeros have no phase: they stay 0
    return cfg, z


@pytest.mark.parametrize("index", range(12))
def test_matches_reference(any_lib, index):
    lib = any_lib
    cfg, z = random_case(index)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **cfg), lib=lib, threshold=np.inf)
    got = det.process(z, if_curve=False)
    want = ref.run(ref.RefConfig.sim2(**cfg), z)
    tol = 2e-4 if lib.dtype == np.float32 else 1e-9
    assert got.metric == pytest.approx(want.metric, rel=tol)
    assert list(got.winner) == list(want.winner)
    np.testing.assert_allclose(got.local, want.local, rtol=50 * tol, atol=1e-3 if tol > 1e-6 else 1e-8)


def test_phase_only_is_cfar(any_lib):
    lib = any_lib
    """s = 0.5 keeps only the phase: any positive per-sample gain (any noise
    power, any amplitude distribution) leaves the metric unchanged."""
    rng = np.random.default_rng(7)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=256, front_end_shape=0.5), lib=lib, threshold=np.inf)
    z = signals.cgg_noise(rng, 512, 0.5)
    base = det.metric(z)
    gain = np.exp(rng.normal(0.0, 3.0, 512)) * 1e3
    tol = 1e-5 if lib.dtype == np.float32 else 1e-12
    assert det.metric(z * gain) == pytest.approx(base, rel=tol)
    lin = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=256), lib=lib, threshold=np.inf)
    assert lin.metric(z * gain) != pytest.approx(lin.metric(z), rel=1e-2)  # the linear one moves


def test_other_shapes_are_scale_free(lib):
    rng = np.random.default_rng(8)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=128, front_end_shape=0.7), lib=lib, threshold=np.inf)
    z = signals.cgg_noise(rng, 512, 0.7)
    tol = 1e-4 if lib.dtype == np.float32 else 1e-10
    for c in (1e-6, 37.0, 1e8):
        assert det.metric(c * z) == pytest.approx(det.metric(z), rel=tol)


def test_shape_one_is_linear(lib):
    rng = np.random.default_rng(9)
    z = signals.cgg_noise(rng, 512, 1.0)
    one = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64, front_end_shape=1.0), lib=lib, threshold=np.inf)
    off = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64), lib=lib, threshold=np.inf)
    assert one.metric(z) == off.metric(z)
    assert crpfb.Config.sim2(lib=lib, front_end_shape=1.0).workspace_size == \
        crpfb.Config.sim2(lib=lib).workspace_size


def test_beyond_paper_has_the_front_end(lib):
    assert crpfb.Config.beyond_paper(lib=lib).front_end_shape == 0.5
    assert crpfb.BEYOND_PAPER["front_end_shape"] == 0.5


@pytest.mark.parametrize("bad", [-0.5, 0.25, 0.4999, 1.0000001, 2.0, math.nan, math.inf])
def test_bad_shape_refused(lib, bad):
    cfg = crpfb.Config.sim2(lib=lib, front_end_shape=bad)
    with pytest.raises(crpfb.CrpfbError) as e:
        cfg.check()
    assert e.value.name == "CRPFB_E_FRONT_END"


# ---- the adaptive front end (front_end_adaptive = 1) ----------------------------------


def _var_log_shape(v):
    """The CGG shape whose Var(log |w|^2) is v, solved with scipy's brentq on
    trigamma (an independent route to the library's table)."""
    from scipy.optimize import brentq
    from scipy.special import polygamma
    f = lambda s: polygamma(1, 1 / s) / s ** 2 - v  # noqa: E731
    if f(0.5) <= 0:
        return 0.5
    if f(1.0) >= 0:
        return 1.0
    return brentq(f, 0.5, 1.0, xtol=1e-12)


def _log_variance_less_se(z, lib):
    """The statistic the estimate reads: the sample variance of log |z|^2 of
    the samples as the library holds them (zeros left out) less one standard
    error of it, sqrt((m4 - var^2) / n)."""
    zz = z.astype(np.complex64 if lib.dtype == np.float32 else np.complex128)
    a2 = np.abs(zz.astype(np.complex128)) ** 2
    x = np.log(a2[a2 > 0])
    se = np.sqrt((np.mean((x - x.mean()) ** 4) - np.var(x) ** 2) / x.size)
    return float(np.var(x, ddof=1) - se)


@pytest.mark.parametrize("shape", [1.0, 0.85, 0.7, 0.5, 0.3])
def test_adaptive_shape_is_the_moment_estimate(any_lib, shape):
    lib = any_lib
    rng = np.random.default_rng([int(shape * 100), 5])
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64, front_end_adaptive=1), lib=lib,
                         threshold=np.inf)
    got = []
    for _ in range(20):
        z = signals.cgg_noise(rng, 512, shape) * 10 ** rng.uniform(-3, 3)
        z[rng.integers(0, 512, 2)] = 0  # zeros are left out of the estimate
        want = _var_log_shape(_log_variance_less_se(z, lib))
        r = det.process(z, if_curve=False)
        # the library interpolates an 11-point table of trigamma linearly
        assert r.front_end_shape == pytest.approx(want, abs=2e-3)
        got.append(r.front_end_shape)
    # over 20 windows the estimate finds the noise (clamped to [0.5, 1]), biased
    # by one standard error (about 0.1 in s) towards the Gaussian
    true = min(max(shape, 0.5), 1.0)
    assert true - 0.03 <= np.median(got) <= true + 0.15


@pytest.mark.parametrize("index", range(6))
def test_adaptive_matches_reference(any_lib, index):
    lib = any_lib
    cfg, z = random_case(index)
    cfg = dict(cfg, front_end_shape=0.0, front_end_adaptive=1)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **cfg), lib=lib, threshold=np.inf)
    got = det.process(z, if_curve=False)
    want = ref.run(ref.RefConfig.sim2(**cfg), z)
    tol = 2e-4 if lib.dtype == np.float32 else 1e-7  # (table against bisection: ~1e-3 in s)
    assert got.front_end_shape == pytest.approx(ref.shape_estimate(z), abs=2e-3)
    assert got.metric == pytest.approx(want.metric, rel=max(tol, 2e-3))
    assert list(got.winner) == list(want.winner)


def test_adaptive_is_scale_free_and_gaussian_linear(lib):
    rng = np.random.default_rng(12)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=128, front_end_adaptive=1), lib=lib,
                         threshold=np.inf)
    z = signals.cgg_noise(rng, 512, 0.6)
    tol = 1e-4 if lib.dtype == np.float32 else 1e-10
    for c in (1e-6, 37.0, 1e8):
        assert det.metric(c * z) == pytest.approx(det.metric(z), rel=tol)


@pytest.mark.parametrize("bad", [dict(front_end_adaptive=2),
                                 dict(front_end_adaptive=1, front_end_shape=0.5)])
def test_adaptive_bad_refused(lib, bad):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.Config.sim2(lib=lib, **bad).check()
    assert e.value.name == "CRPFB_E_FRONT_END"


@pytest.mark.parametrize("seed", range(4))
def test_adaptive_ranks_like_reference(any_lib, seed):
    """Gaussian noise with 1 % impulses 20 dB up (the estimated shape stays
    above 0.5, so the amplitudes' ranks matter): C against numpy."""
    lib = any_lib
    rng = np.random.default_rng([seed, 99])
    z = signals.cgg_noise(rng, 512, 1.0)
    z[rng.random(512) < 0.01] *= 10.0
    s, _ = signals.s1(rng, 1.0, -8.0)
    z = z + s
    z[5] = 0   # a zero stays zero and has no rank
    cfg = dict(filters=48, seed=seed + 3, front_end_adaptive=1)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **cfg), lib=lib, threshold=np.inf)
    got = det.process(z, if_curve=False)
    want = ref.run(ref.RefConfig.sim2(**cfg), z)
    assert got.front_end_shape > 0.5
    tol = 2e-4 if lib.dtype == np.float32 else 1e-7
    assert got.metric == pytest.approx(want.metric, rel=max(tol, 2e-3))
    assert list(got.winner) == list(want.winner)


def test_adaptive_amplitudes_are_rayleigh_scores():
    """The reference's output: the phases kept, the amplitudes the Rayleigh
    quantiles of the ranks raised to 2s - 1, whatever the noise (so the
    noise-only metric depends on s alone), and impulses bounded by the top
    quantile."""
    rng = np.random.default_rng(4)
    for shape in (1.0, 0.7, 0.3):
        z = signals.cgg_noise(rng, 512, shape) * 1e3
        z[:3] *= 1e4   # impulses
        g = ref.front_end(z, 0.0, adaptive=True)
        s = ref.shape_estimate(z)
        np.testing.assert_allclose(np.angle(g * np.conj(z)), 0, atol=1e-9)
        q = np.sqrt(-np.log1p(-(np.arange(512) + 0.5) / 512)) ** (2 * s - 1)
        q *= np.sqrt(512 / np.sum(q ** 2))
        np.testing.assert_allclose(np.sort(np.abs(g)), q, rtol=1e-9)
        assert np.argmax(np.abs(g)) == np.argmax(np.abs(z)) or s == 0.5


# ---- real input (front_end_real_input = 1: audio mixed to baseband) -------------------


def _real_gg_mixed(rng, n, shape, turns=0.1416):
    """A real variate of density ~ exp(-(alpha x^2)^s) (x^2 = g^(1/s), g ~
    Gamma(1/(2s))), times the phasor exp(-2 pi i turns n): what crpfb-detect
    makes of real samples with --mix."""
    x = rng.gamma(0.5 / shape, 1.0, n) ** (0.5 / shape) * rng.choice([-1.0, 1.0], n)
    return x * np.exp(-2j * np.pi * turns * np.arange(n))


def _var_log_shape_real(v):
    """The shape whose real variate has Var(log x^2) = trigamma(1/(2s)) / s^2 = v
    (brentq on scipy's trigamma: independent of the library's table)."""
    from scipy.optimize import brentq
    from scipy.special import polygamma
    f = lambda s: polygamma(1, 1 / (2 * s)) / s ** 2 - v  # noqa: E731
    if f(0.5) <= 0:
        return 0.5
    if f(1.0) >= 0:
        return 1.0
    return brentq(f, 0.5, 1.0, xtol=1e-12)


@pytest.mark.parametrize("shape", [1.0, 0.75, 0.5])
def test_real_input_shape_is_the_moment_estimate(any_lib, shape):
    lib = any_lib
    rng = np.random.default_rng([int(shape * 100), 6])
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64, front_end_adaptive=1,
                                           front_end_real_input=1), lib=lib, threshold=np.inf)
    circ = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64, front_end_adaptive=1), lib=lib,
                          threshold=np.inf)
    got = []
    for _ in range(20):
        z = _real_gg_mixed(rng, 512, shape) * 10 ** rng.uniform(-3, 3)
        want = _var_log_shape_real(_log_variance_less_se(z, lib))
        r = det.process(z, if_curve=False)
        assert r.front_end_shape == pytest.approx(want, abs=2e-3)
        got.append(r.front_end_shape)
        # read as circular noise, any real input looks heavier than CGG(0.5)
        assert circ.process(z, if_curve=False).front_end_shape == 0.5
    # the standard error taken off is larger for a real variate (about 0.55
    # on 512 samples, a third of the table's span): between the ends the
    # estimate leans towards the Gaussian (0.97 at s = 0.75), so only the ends
    # are held to the band
    if shape in (1.0, 0.5):
        assert shape - 0.03 <= np.median(got) <= shape + 0.15


@pytest.mark.parametrize("index", range(4))
def test_real_input_matches_reference(any_lib, index):
    lib = any_lib
    cfg, _ = random_case(index)
    rng = np.random.default_rng([index, 61])
    s, _ = signals.s1(rng, 1.0, -6.0)
    z = _real_gg_mixed(rng, s.size, 0.8) + s
    cfg = dict(cfg, front_end_shape=0.0, front_end_adaptive=1, front_end_real_input=1)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **cfg), lib=lib, threshold=np.inf)
    got = det.process(z, if_curve=False)
    want = ref.run(ref.RefConfig.sim2(**cfg), z)
    tol = 2e-4 if lib.dtype == np.float32 else 1e-7
    assert got.front_end_shape == pytest.approx(ref.shape_estimate(z, True), abs=2e-3)
    assert 0.5 < got.front_end_shape
    assert got.metric == pytest.approx(want.metric, rel=max(tol, 2e-3))
    assert list(got.winner) == list(want.winner)


def test_real_input_amplitudes_are_half_normal_scores():
    """The reference's amplitudes for real input: the half-normal quantiles
    of the ranks (scipy's halfnorm.ppf, another route than ndtri), raised
    to 2s - 1, scaled to unit power; the phases kept."""
    from scipy.stats import halfnorm
    rng = np.random.default_rng(8)
    for shape in (1.0, 0.6):
        z = _real_gg_mixed(rng, 512, shape) * 1e-2
        g = ref.front_end(z, 0.0, adaptive=True, real_input=True)
        s = ref.shape_estimate(z, True)
        np.testing.assert_allclose(np.angle(g * np.conj(z)), 0, atol=1e-9)
        q = halfnorm.ppf((np.arange(512) + 0.5) / 512) ** (2 * s - 1)
        q *= np.sqrt(512 / np.sum(q ** 2))
        np.testing.assert_allclose(np.sort(np.abs(g)), q, rtol=1e-9)


def test_real_input_bad_refused(lib):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.Config.sim2(lib=lib, front_end_adaptive=1, front_end_real_input=2).check()
    assert e.value.name == "CRPFB_E_FRONT_END"


# ---- a known noise power (front_end_known_power = 1) ----------------------------------
def known_cfg(**kw):
    return dict(dict(filters=48, seed=7, front_end_adaptive=1, front_end_known_power=1), **kw)


def gaussian_window(rng, power, snr=-12.0):
    z = np.sqrt(power) * signals.cgg_noise(rng, 512, 1.0)
    s, _ = signals.s1(rng, 1.0, snr)
    return z + np.sqrt(power) * s


def read_as_gaussian(rng, power):
    """A window the estimate reads as s = 1 (about half of Gaussian ones)."""
    for _ in range(50):
        z = gaussian_window(rng, power)
        if ref.shape_estimate(z) == 1.0 and ref.power_agrees(z, power):
            return z
    raise AssertionError("no Gaussian window read as s = 1 in 50")


def test_known_power_gaussian_window_is_linear_at_that_power(any_lib):
    """Read as Gaussian, the window goes through the linear front end at the
    power it is told: the paper's detector (no front end) on z / sqrt(power)."""
    lib = any_lib
    rng = np.random.default_rng(31)
    power = 9.0
    z = read_as_gaussian(rng, power)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **known_cfg()), lib=lib, threshold=np.inf)
    det.set_noise_power(power)
    got = det.process(z, if_curve=False)
    linear = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=48, seed=7), lib=lib,
                            threshold=np.inf).process(z / 3.0, if_curve=False)
    tol = 2e-4 if lib.dtype == np.float32 else 1e-7
    assert got.front_end_shape == 1.0
    assert got.metric == pytest.approx(linear.metric, rel=tol)
    assert list(got.winner) == list(linear.winner)
    want = ref.run(ref.RefConfig.sim2(**known_cfg()), z, noise_power=power)
    assert got.metric == pytest.approx(want.metric, rel=max(tol, 2e-3))
    # not scale-free any more: the same window told a power 5 % higher
    assert ref.power_agrees(z, 1.05 * power)
    det.set_noise_power(1.05 * power)
    assert det.metric(z) == pytest.approx(got.metric / 1.05, rel=tol)


def test_known_power_linear_metric_mapped_onto_the_scale_free_moments(any_lib):
    """With h0_mean and h0_sd a linear window's metric m becomes mu + a (m -
    mu), a = sd / sqrt(sd^2 (1 + 1/n) + mu^2 / n), as in the reference model;
    a window that goes by rank keeps its metric."""
    lib = any_lib
    rng = np.random.default_rng(35)
    mu, sd, n = 30.0, 4.0, 512
    z = read_as_gaussian(rng, 1.0)
    plain = crpfb.Detector(crpfb.Config.sim2(lib=lib, **known_cfg()), lib=lib, threshold=np.inf)
    mapped = crpfb.Detector(crpfb.Config.sim2(lib=lib, **known_cfg(front_end_h0_mean=mu,
                                                                  front_end_h0_sd=sd)),
                            lib=lib, threshold=np.inf)
    m, got = plain.process(z, if_curve=False), mapped.process(z, if_curve=False)
    assert m.front_end_linear and got.front_end_linear
    a = sd / np.sqrt(sd * sd * (1 + 1 / n) + mu * mu / n)
    tol = 2e-4 if lib.dtype == np.float32 else 1e-7
    assert got.metric == pytest.approx(mu + a * (m.metric - mu), rel=tol)
    want = ref.run(ref.RefConfig.sim2(**known_cfg(front_end_h0_mean=mu, front_end_h0_sd=sd)), z)
    assert want.front_end_linear
    assert got.metric == pytest.approx(want.metric, rel=max(tol, 2e-3))
    batch = mapped.process_many(np.stack([z, 37.0 * z]))
    assert list(batch.front_end_linear) == [True, False]  # 37 z: its power disagrees, by rank
    assert batch.metric[1] == pytest.approx(plain.metric(37.0 * z), rel=tol)


@pytest.mark.parametrize("case", ["impulse", "step up", "step down", "unknown", "flag off"])
def test_known_power_falls_back_to_ranks(any_lib, case):
    """An impulse beyond what Gaussian noise of the power gives, a window's
    power 25 % off the told one (a level step), a power of 0 (not known), or
    the flag off: the window goes by rank, as without a known power
    (scale-free)."""
    lib = any_lib
    rng = np.random.default_rng(32)
    z = read_as_gaussian(rng, 1.0)
    power = 1.0
    if case == "impulse":
        z[100] = 6.0  # |z|^2 = 36 > (ln 512 + 9) = 15.2: not Gaussian at power 1
        assert ref.shape_estimate(z) == 1.0
    elif case in ("step up", "step down"):   # the noise 25 % above or below the told power
        power = np.mean(np.abs(z) ** 2) / (1.25 if case == "step up" else 0.75)
        assert ref.gaussian_peak(z, power)
    elif case == "unknown":
        power = 0.0
    kw = known_cfg(front_end_known_power=0) if case == "flag off" else known_cfg()
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **kw), lib=lib, threshold=np.inf)
    det.set_noise_power(power)
    got = det.process(z, if_curve=False)
    ranks = ref.run(ref.RefConfig.sim2(**known_cfg(front_end_known_power=0)), z)
    tol = 2e-4 if lib.dtype == np.float32 else 1e-7
    assert got.metric == pytest.approx(ranks.metric, rel=max(tol, 2e-3))
    assert list(got.winner) == list(ranks.winner)
    det.set_noise_power(power)
    assert det.metric(37.0 * z) == pytest.approx(got.metric, rel=1e-4)


def test_known_power_peak_limit():
    """The reference's limits: e^-t per sample of circular Gaussian noise,
    about 1e-4 of windows of 512 samples with a sample beyond it; the
    window's power within 4 standard deviations (about 6e-5 outside)."""
    rng = np.random.default_rng(33)
    z = signals.cgg_noise(rng, (20000, 512), 1.0)
    t = np.log(512) + 9.0
    assert math.exp(-t) * 512 == pytest.approx(1.2e-4, rel=0.05)
    frac = np.mean(np.any(np.abs(z) ** 2 >= t, axis=1))
    assert frac < 1e-3
    assert ref.gaussian_peak(np.array([np.sqrt(t * 0.99)]) * np.ones(512), 1.0)
    assert not ref.gaussian_peak(np.r_[np.zeros(511), np.sqrt(t * 1.01)], 1.0)
    agree = np.array([ref.power_agrees(w, 1.0) for w in z])
    assert np.mean(agree) > 0.999
    assert ref.power_agrees(np.full(512, np.sqrt(1.17)), 1.0)
    assert not ref.power_agrees(np.full(512, np.sqrt(1.18)), 1.0)


@pytest.mark.parametrize("bad", [-1.0, float("nan"), float("inf")])
def test_known_power_bad_power_refused(lib, bad):
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **known_cfg()), lib=lib, threshold=np.inf)
    with pytest.raises(crpfb.CrpfbError) as e:
        det.set_noise_power(bad)
    assert e.value.name == "CRPFB_E_ARGUMENT"


@pytest.mark.parametrize("bad", [dict(front_end_known_power=2),
                                 dict(front_end_adaptive=0, front_end_known_power=1),
                                 dict(front_end_adaptive=0, front_end_shape=0.5,
                                      front_end_known_power=1),
                                 dict(front_end_h0_mean=5.0),  # both moments or neither
                                 dict(front_end_h0_mean=5.0, front_end_h0_sd=-1.0)])
def test_known_power_bad_config_refused(lib, bad):
    with pytest.raises(crpfb.CrpfbError) as e:
        crpfb.Config.sim2(lib=lib, **known_cfg(**bad)).check()
    assert e.value.name == "CRPFB_E_FRONT_END"


def test_stream_tells_the_front_end_its_floor(lib):
    """A stream with the floor normaliser tells a known-power front end the
    floor: not known for the first window, then the first window's energy
    per sample (the floor's first value), and each window's metric is that
    of a Detector told the same power."""
    rng = np.random.default_rng(34)
    cfg = crpfb.Config.sim2(lib=lib, **known_cfg())
    n = cfg.window_length
    x = 5.0 * signals.cgg_noise(rng, 4 * n, 1.0)
    st = crpfb.Stream(cfg, hop=n)
    wins = st.push(x) + st.flush()
    assert len(wins) == 4
    assert wins[0].noise_power == 0.0
    assert wins[1].noise_power == pytest.approx(np.mean(np.abs(x[:n]) ** 2), rel=1e-6)
    assert 20 < wins[3].noise_power < 30
    det = crpfb.Detector(cfg, lib=lib, threshold=np.inf)
    for k, w in enumerate(wins):
        det.set_noise_power(w.noise_power)
        assert w.metric == pytest.approx(det.metric(x[k * n:(k + 1) * n]), rel=1e-6)
        assert w.front_end_linear == det.process(x[k * n:(k + 1) * n]).front_end_linear
        want = (w.noise_power > 0 and ref.goes_linear(x[k * n:(k + 1) * n], True, False,
                                                      w.noise_power))
        assert w.front_end_linear == want
    assert not wins[0].front_end_linear   # the floor not known yet: by rank
    assert any(w.front_end_linear for w in wins[1:])
