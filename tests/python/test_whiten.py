"""The whitening stage (crpfb_config.whiten; docs/whiten.md): the C detector
against the numpy reference model (a direct Toeplitz solve, not Levinson) on
random windows, with and without a learned background; the refusals; and the
stream's realised false-alarm rate on coloured and tonal backgrounds at the
table threshold, with the stage on and off."""

import math

import numpy as np
import pytest
from scipy.signal import lfilter

import crpfb
from crpfb import reference as ref
from crpfb.thresholds import table_threshold

W = 512


def _white(rng, n):
    return (rng.standard_normal(n) + 1j * rng.standard_normal(n)) / math.sqrt(2.0)


def _ar1(rng, n, pole):
    w = _white(rng, n) * math.sqrt(1.0 - pole * pole)
    x, _ = lfilter([1.0], [1.0, -pole], w, zi=[pole * _white(rng, 1)[0]])
    return x


def _tone(rng, n, db, f=23.4):
    t = np.arange(n) / 512.0
    return _white(rng, n) + math.sqrt(10 ** (db / 10)) * np.exp(2j * np.pi * f * t + 1j * rng.uniform(0, 6.3))


def _background(rng, kind, n):
    if kind == "ar":  # a random stable complex AR(2)
        poles = rng.uniform(0.3, 0.95, 2) * np.exp(1j * rng.uniform(-np.pi, np.pi, 2))
        x = lfilter([1.0], np.poly(poles), _white(rng, n))
        return x / np.sqrt(np.mean(np.abs(x) ** 2))
    if kind == "tone":
        return _tone(rng, n, rng.uniform(0, 12), f=rng.uniform(-200, 200))
    return _white(rng, n)


@pytest.mark.parametrize("case", range(6))
def test_c_equals_reference(lib, case):
    """Random windows of random backgrounds and orders: the learned filter
    and every metric equal the numpy model's, before anything is learned (the
    window's own autocorrelation), after a few windows and after reset."""
    rng = np.random.default_rng([case, 20261222])
    kind = ("white", "ar", "tone")[case % 3]
    order = int(rng.choice([1, 3, 8, 16, 32]))
    cfg = crpfb.Config.sim2(lib=lib, filters=int(rng.integers(8, 64)),
                            seed=int(rng.integers(0, 2 ** 40)), whiten_order=order,
                            whiten_memory=int(rng.choice([0, 3])))
    rcfg = ref.RefConfig.from_any(cfg)
    det = crpfb.Detector(cfg, threshold=float("inf"))
    bg = ref.Background(order, cfg.whiten_memory, lib.cdtype)
    z = _background(rng, kind, 8 * W).astype(lib.cdtype)
    windows = z.reshape(8, W)
    for i, w in enumerate(windows):
        got = det.metric(w)
        want = ref.run(rcfg, w.astype(np.complex128), bg).metric
        assert got == pytest.approx(want, rel=2e-4), (kind, order, i)
        det.background_learn(w)
        bg.learn(w.astype(np.complex128))
        a, gain, n = det.background_filter()
        a_ref, gain_ref = bg.filter()
        assert n == i + 1
        np.testing.assert_allclose(a, a_ref, rtol=0, atol=1e-7)
        assert gain == pytest.approx(gain_ref, rel=1e-7)
        lines = det.background_lines()
        np.testing.assert_allclose(np.sort(lines), np.sort(np.array(bg.active()) * 512 / (2 * np.pi)),
                                   rtol=0, atol=1e-6)
        if kind == "tone" and order >= 2 and i > 0:
            assert lines.size == 1
    det.background_reset()
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_NO_RESULT"):
        det.background_filter()
    assert det.metric(windows[0]) == pytest.approx(
        ref.run(rcfg, windows[0].astype(np.complex128)).metric, rel=2e-4)


def test_whitened_window_is_white(lib):
    """The reference model's output after 64 learned windows keeps the power
    of the background without its lines (the AR(1)'s, the white noise's under
    the tone) and is white (lag-1..8 autocorrelation below 0.03 of the power)
    on AR(1) pole 0.9 (0.9 before) and on a tone 10 dB above white noise,
    whose line is gone from the periodogram."""
    rng = np.random.default_rng(4)
    for kind, z in (("ar", _ar1(rng, 80 * W, 0.9)), ("tone", _tone(rng, 80 * W, 10.0))):
        bg = ref.Background(8)
        for w in z[:64 * W].reshape(64, W):
            bg.learn(w)
        rc = ref.RefConfig(whiten_order=8)
        e = np.concatenate([ref.whiten(rc, w, bg) for w in z[64 * W:].reshape(16, W)])
        r = ref.autocorr(e, 8)
        assert r[0].real == pytest.approx(1.0 if kind == "tone" else np.mean(np.abs(z) ** 2),
                                          rel=0.1)
        assert np.all(np.abs(r[1:]) < 0.03 * r[0].real)
        assert abs(ref.autocorr(z, 1)[1]) > 0.8 * ref.autocorr(z, 1)[0].real
        spec = np.abs(np.fft.fft(e.reshape(16, W), axis=1)) ** 2 / W
        before = np.abs(np.fft.fft(z[64 * W:].reshape(16, W), axis=1)) ** 2 / W
        if kind == "tone":
            assert before.mean(0).max() > 100 * before.mean()
            assert spec.mean(0).max() < 3 * spec.mean()


def test_refusals(lib):
    cfg = crpfb.Config.sim2(lib=lib, filters=16, whiten_order=4)
    det = crpfb.Detector(cfg, threshold=float("inf"))
    z = _white(np.random.default_rng(1), W).astype(lib.cdtype)
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_NO_RESULT"):
        det.background_filter()
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_WINDOW_LENGTH"):
        det.background_learn(z[:-1])
    bad = z.copy()
    bad[3] = np.nan
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_NONFINITE_INPUT"):
        det.background_learn(bad)
    plain = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=16), threshold=float("inf"))
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_WHITEN"):
        plain.background_learn(z)
    for order in (33, 2 ** 32 - 1):
        with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_WHITEN"):
            crpfb.Config.sim2(lib=lib, whiten_order=order).check()
    with pytest.raises(ValueError):
        crpfb.Config.sim2(lib=lib, whiten_order=-1)
    # off in every preset: the paper's detector is unchanged
    for preset in (crpfb.Config.default, crpfb.Config.sim1, crpfb.Config.sim2,
                   crpfb.Config.sim3, crpfb.Config.beyond_paper):
        c = preset(lib=lib)
        assert c.whiten_order == 0 and c.whiten_memory == 0


PRESETS = {"sim2": crpfb.Config.sim2, "best-sim2": lambda **kw: crpfb.Config.best("sim2", **kw)}


@pytest.mark.parametrize("preset", ["sim2", "best-sim2"])
@pytest.mark.parametrize("kind", ["ar1 0.9", "tone 10 dB"])
def test_stream_false_alarms(lib, kind, preset):
    """H0 streams of AR(1) pole 0.9 and of white noise plus a constant tone 10
    dB above it, the paper's sim2 and the best detector at the table threshold
    for P_fa 1e-2 (the best detector's: its shape family's entry), the running
    noise floor, disjoint windows: with whitening the realised false-alarm rate
    is at most 1.5e-2 (1,200 windows); without it every window fires."""
    rng = np.random.default_rng(7 if kind.startswith("ar") else 8)
    n = 1200
    z = _ar1(rng, n * W, 0.9) if kind.startswith("ar") else _tone(rng, n * W, 10.0)
    make = PRESETS[preset]
    thr = table_threshold(make(lib=lib), 1e-2)
    if thr is None:  # (the table holds the float build's entries)
        pytest.skip(f"no table entry for {preset} in this build's real type")
    on = crpfb.Stream(make(lib=lib, whiten_order=8), hop=W, threshold=thr)
    rate_on = np.mean([w.detected for w in on.push(z)])
    off = crpfb.Stream(make(lib=lib), hop=W, threshold=thr)
    rate_off = np.mean([w.detected for w in off.push(z[:100 * W])])
    assert rate_on <= 1.5e-2, rate_on
    assert rate_off > 0.9, rate_off


def test_stream_learns_between_dense_chirps(lib):
    """s1 chirps at -10 dB in every 4th window of white noise, the table
    threshold for P_fa 1e-2, disjoint windows: the stream learns the noise
    windows more than 4 window lengths after a detection, or all of a run of
    detections once it has lasted `memory` window lengths; with chirps this
    dense only the run rule keeps the background learning (with the guard
    alone it kept the three windows before the first chirp, and the noise
    windows realised 0.087). The noise windows' rate stays at most 1.5e-2 and
    the chirps' Pd within 0.03 of that without the stage."""
    from crpfb import signals
    thr = table_threshold(crpfb.Config.sim2(lib=lib), 1e-2)
    if thr is None:
        pytest.skip("no table entry for sim2 in this build's real type")
    rng = np.random.default_rng(12)
    n = 300
    z = _white(rng, 4 * n * W)
    for j in range(n):
        s, _ = signals.s1(rng, T=W / 512.0, snr_db=-10)
        z[(4 * j + 3) * W:(4 * j + 4) * W] += s
    d = np.array([w.detected for w in crpfb.Stream(crpfb.Config.sim2(lib=lib, whiten_order=8),
                                                   hop=W, threshold=thr).push(z)]).reshape(n, 4)
    off = np.array([w.detected for w in crpfb.Stream(crpfb.Config.sim2(lib=lib), hop=W,
                                                     threshold=thr).push(z)]).reshape(n, 4)
    assert d[:, :3].mean() <= 1.5e-2, d[:, :3].mean()
    assert d[:, 3].mean() >= off[:, 3].mean() - 0.03, (d[:, 3].mean(), off[:, 3].mean())
