"""Detector.stream, Stream, threshold_lookup and read_sigmf.

The reference is numpy slicing of the same samples into windows at the hop,
each run through Detector.process, with the normalisers of crpfb_stream.h
written out here."""

import json

import numpy as np
import pytest

import crpfb
from crpfb import binding


@pytest.fixture(scope="module")
def det(lib):
    return crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64), threshold=np.inf)


def _noise(rng, n, power=1.0):
    return np.sqrt(power / 2) * (rng.normal(size=n) + 1j * rng.normal(size=n))


def _reference(det, z, hop, normalise, threshold, alpha=1 / 16, clip=2.0, hold=16):
    W = det.window_length
    starts = list(range(0, z.size - W + 1, hop))
    if starts and starts[-1] + W < z.size:
        starts.append(z.size - W)
    out, floor, run = [], None, 0
    for s in starts:
        w = z[s:s + W].astype(np.complex64)
        e = float(np.sum(np.abs(w.astype(np.complex128)) ** 2) / W)
        if normalise == "energy":
            np_ = e
        elif normalise == "floor":
            np_ = e if floor is None else floor
        else:
            np_ = 1.0
        psi = det.process(w, if_curve=False).metric
        detected = psi > threshold * np_
        if normalise == "floor":
            if floor is None:
                floor, run = e, int(detected)
            else:
                run = run + 1 if detected else 0
                if not detected or run >= hold:
                    floor += alpha * (min(e, clip * floor) - floor)
        out.append((s, psi, psi / np_, detected))
    return out


@pytest.mark.parametrize("normalise", ["none", "energy", "floor"])
def test_stream_equals_windows(det, normalise):
    rng = np.random.default_rng(4)
    t = np.arange(3300) / 512
    z = _noise(rng, t.size) + 0.6 * np.exp(2j * np.pi * (15 * t + 4 * t * t)) * (t > 2)
    ref = _reference(det, z, 128, normalise, 32.0)
    cuts = np.sort(rng.choice(np.arange(1, z.size), 9, replace=False))
    got = list(det.stream(np.split(z, cuts), hop=128, normalise=normalise, threshold=32.0))
    assert [w.start for w in got] == [r[0] for r in ref]
    for w, (s, psi, metric, detected) in zip(got, ref):
        assert w.error is None and w.psi == pytest.approx(psi, rel=1e-6)
        assert w.metric == pytest.approx(metric, rel=1e-5)
        assert w.detected == detected
    assert any(w.detected for w in got) and not all(w.detected for w in got)


def test_two_channels_and_refused(det):
    rng = np.random.default_rng(5)
    z = np.stack([_noise(rng, 1500), _noise(rng, 1500, 100.0)])
    z[1, 700] = np.nan
    got = list(det.stream([z[:, :600], z[:, 600:]], normalise="energy"))
    ch0 = [w for w in got if w.channel == 0]
    ch1 = [w for w in got if w.channel == 1]
    assert [w.start for w in ch0] == [w.start for w in ch1] == [0, 128, 256, 384, 512, 640,
                                                                 768, 896, 988]
    for w, (s, psi, metric, _) in zip(ch0, _reference(det, z[0], 128, "energy", np.inf)):
        assert w.psi == pytest.approx(psi, rel=1e-6)
    errors = [w.start for w in ch1 if w.error]
    assert errors == [256, 384, 512, 640]
    assert all(w.error == "CRPFB_E_NONFINITE_INPUT" for w in ch1 if w.error)
    assert ch1[-1].error is None and ch1[-1].noise_power == pytest.approx(100, rel=0.2)


def test_stream_refuses_bad_settings(det):
    with pytest.raises(binding.CrpfbError) as e:
        list(det.stream([np.zeros(600, complex)], hop=0))
    assert e.value.name == "CRPFB_E_ARGUMENT"
    with pytest.raises(ValueError):
        list(det.stream([np.zeros(600, complex)], normalise="median"))
    s = crpfb.Stream(det.cfg, channels=2)
    with pytest.raises(ValueError):
        s.push(np.zeros(10, complex))
    with pytest.raises(TypeError):
        s.push(np.zeros((2, 10)))


def test_threshold_lookup(lib):
    cfg = crpfb.Config.sim2(lib=lib)
    # the table's sim2/gauss entry: GEV 40.73848 and empirical 41.23029 at 1e-3
    assert crpfb.threshold_lookup(cfg, 1e-3) == pytest.approx(40.73848, rel=1e-6)
    assert crpfb.threshold_lookup(cfg, 1e-3, method="empirical") == pytest.approx(41.23029, rel=1e-6)
    assert crpfb.threshold_lookup(cfg, 1e-2, noise_shape=0.5) == pytest.approx(38.25983, rel=1e-6)
    with pytest.raises(binding.CrpfbError) as e:
        crpfb.threshold_lookup(cfg.replace(filters=100), 1e-3)
    assert e.value.name == "CRPFB_E_NO_TABLE_ENTRY"
    with pytest.raises(binding.CrpfbError) as e:
        crpfb.threshold_lookup(cfg, 1.5)
    assert e.value.name == "CRPFB_E_PFA"


def test_read_sigmf(tmp_path):
    rng = np.random.default_rng(6)
    z = _noise(rng, 2 * 700).astype(np.complex64)
    (tmp_path / "r.sigmf-data").write_bytes(z.tobytes())
    (tmp_path / "r.sigmf-meta").write_text(json.dumps({
        "global": {"core:datatype": "cf32_le", "core:sample_rate": 512, "core:version": "1.0.0",
                   "core:num_channels": 2},
        "captures": [{"core:sample_start": 0}], "annotations": []}))
    got, rate = crpfb.read_sigmf(tmp_path / "r.sigmf-meta")
    assert rate == 512
    np.testing.assert_array_equal(got, z.reshape(-1, 2).T)


@pytest.mark.parametrize("chunk,error", [
    (np.complex64(1), ValueError), (np.array(1 + 1j), ValueError), (1j, ValueError),
    ("abc", (TypeError, ValueError)), (np.zeros((1, 2, 600), complex), ValueError),
    (np.zeros(600), TypeError), ([[1j, 2j], [3j]], TypeError)])
def test_scalar_and_bad_chunks_refused(det, chunk, error):
    """A chunk that is not (n,) or (channels, n) complex: TypeError/ValueError
    (a scalar once reached np.shape(chunk)[0], an IndexError)."""
    with pytest.raises(error):
        list(det.stream([chunk]))
    s = crpfb.Stream(det.cfg)
    with pytest.raises(error):
        s.push(chunk)
    # the stream goes on after the refusal
    z = _noise(np.random.default_rng(8), det.window_length)
    assert [w.start for w in s.push(z)] == [0]


def test_stream_settings_checked_before_the_first_chunk(det):
    def chunks():
        raise AssertionError("read before the settings were checked")
        yield  # pragma: no cover

    with pytest.raises(ValueError, match="hop"):
        det.stream(chunks(), hop=-1)
    with pytest.raises(TypeError, match="unexpected"):
        det.stream(chunks(), floor_holds=3)
