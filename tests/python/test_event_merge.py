"""Events (crpfb.Events: the C merger of crpfb_events.h through ctypes;
Stream.pop_events, crpfb.stream_events) without crpfb-detect, in the float
and the double build: two well-separated chirps give two events that hold
them, merged as a merge written here from the window list merges them,
with the best window's track on the chirp's law; bad windows refused.
Against crpfb-detect's event lines: tests/cli/test_events_python.py."""

import numpy as np
import pytest

import crpfb


def _merge(windows, window):
    """Events written here from the windows: detected windows whose
    [start, start + window) overlap or touch, the best the first of the
    highest metric."""
    out = []
    for w in (w for w in windows if w.detected):
        if out and w.start <= out[-1]["end"]:
            e = out[-1]
            e["end"] = w.start + window
            e["windows"] += 1
            e["lo"], e["hi"] = min(e["lo"], w.freq.min()), max(e["hi"], w.freq.max())
            if w.metric > e["peak_metric"]:
                e.update(peak_metric=w.metric, peak_start=w.start, track=w.freq)
        else:
            out.append(dict(start=w.start, end=w.start + window, windows=1, lo=w.freq.min(),
                            hi=w.freq.max(), peak_metric=w.metric, peak_start=w.start,
                            track=w.freq))
    return out


def test_two_chirps_two_events(any_lib):
    cfg = crpfb.Config.sim2(lib=any_lib, filters=64)
    rate, n = 512.0, 12000
    rng = np.random.default_rng(5)
    z = ((rng.normal(size=n) + 1j * rng.normal(size=n)) / np.sqrt(2)).astype(np.complex64)
    chirps = [(2000, 3500, -40.0, 30.0), (7500, 9000, 20.0, -25.0)]   # a, b, f0 Hz, Hz/s
    for a, b, f0, c in chirps:
        t = np.arange(b - a) / rate
        z[a:b] += np.exp(2j * np.pi * (f0 * t + 0.5 * c * t * t)).astype(np.complex64)
    threshold = 40.0          # about the table's for pfa 1e-3 (37.3; the double build has no table)
    s = crpfb.Stream(cfg, threshold=threshold)
    windows = []
    for a in range(0, n, 777):
        windows += s.push(z[a:a + 777])
    windows += s.flush()
    events = s.pop_events()
    assert len(events) == 2
    W = cfg.window_length
    for e, (a, b, f0, c), m in zip(events, chirps, _merge(windows, W)):
        assert e.start <= a and b <= e.end                  # the event holds its chirp
        assert e.end - e.start < (b - a) + 2 * W            # and not much more
        assert (e.start, e.end, e.windows, e.peak_start) == \
            (m["start"], m["end"], m["windows"], m["peak_start"])
        assert (e.freq_low, e.freq_high, e.peak_metric) == (m["lo"], m["hi"], m["peak_metric"])
        np.testing.assert_array_equal(e.track[:, 1], m["track"])
        # the best window's track on the chirp's law where the window holds the chirp
        t = e.track[:, 0]
        inside = (t * rate >= a) & (t * rate + cfg.samples_per_sub <= b)
        assert inside.sum() >= 8
        law = f0 + c * (t[inside] - a / rate)
        assert np.max(np.abs(e.track[inside, 1] - law)) < 6.0
        assert e.time_start == e.start / rate and e.time_end == e.end / rate
    # the generator gives the same events from other chunks
    det = crpfb.Detector(cfg)
    again = list(crpfb.stream_events(det, [z[:5000], z[5000:]], threshold=threshold))
    assert [x.as_dict() for x in again] == [x.as_dict() for x in events]


def test_events_refuse_bad_windows(any_lib):
    cfg = crpfb.Config.sim2(lib=any_lib, filters=64)
    ev = crpfb.Events(cfg, channels=2)
    w = crpfb.Window()
    w.start, w.channel, w.status, w.metric, w.detected = 1000, 0, 0, 50.0, True
    w.freq = np.zeros(16, any_lib.dtype)
    assert ev.push(w) == []
    w.start = 999                                            # before the previous window
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_ARGUMENT"):
        ev.push(w)
    w.channel = 2
    with pytest.raises(ValueError, match="channel 2"):
        ev.push(w)
    w.channel, w.start, w.freq = 0, 2000, np.zeros(15, any_lib.dtype)
    with pytest.raises(ValueError, match="16 subintervals, not 15"):
        ev.push(w)
    w.freq = None                                            # detected without a track
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_ARGUMENT"):
        ev.push(w)
    (e,) = ev.flush()
    assert (e.start, e.end, e.windows, e.freq_low, e.freq_high) == (1000, 1512, 1, 0.0, 0.0)
    assert ev.flush() == []
    with pytest.raises(ValueError, match="rate"):
        crpfb.Frame(rate=0)
    with pytest.raises(ValueError, match="mix"):
        crpfb.Frame(mix=float("nan"))
    with pytest.raises(TypeError, match="Frame"):
        crpfb.Stream(cfg, frame={"rate": 1})
    with pytest.raises(ValueError, match="channels"):
        crpfb.Events(cfg, channels=0)
