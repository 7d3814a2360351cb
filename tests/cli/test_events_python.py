"""Events in Python (crpfb.Stream, crpfb.stream_events, crpfb.Events: the C
merger of crpfb_events.h through ctypes) equal crpfb-detect's event lines
for the same input, in the same order and frame (SigMF with one or several
captures, --mix, --rate, two channels, real audio); independently, two
well-separated chirps give two events that hold them, merged as a merge
written here from the window list merges them, with the best window's
track on the chirp's law."""

import json

import numpy as np
import pytest

import crpfb
from crpfb.recordings import RecordingError, mix_down, open_recording

from test_events import ARGS, _all, _calls, _noise, _of, _recording


def _same(got, want):
    """A Python event against an event line, numbers as the CLI prints them."""
    d = got.as_dict()
    assert list(d) == list(want)
    for key in ("type", "channel", "start", "end", "windows", "peak_start"):
        assert d[key] == want[key], key
    for key in ("time_start", "time_end", "freq_low", "freq_high"):
        assert f"{d[key]:.12g}" == f"{want[key]:.12g}", key
    assert f"{d['peak_metric']:.9g}" == f"{want['peak_metric']:.9g}"
    assert [[f"{t:.12g}", f"{f:.12g}"] for t, f in d["track"]] == \
        [[f"{t:.12g}", f"{f:.12g}"] for t, f in want["track"]]


def _python_events(path, cfg, rate_det, mix, hop=None, threshold=30.0, channel=None,
                   chunk=1000):
    """The events of a recording through crpfb.Stream, read and mixed as
    crpfb-detect reads and mixes it."""
    rec = open_recording(path)
    rate = rec.sample_rate if rec.sample_rate == rec.sample_rate else rate_det
    z = rec.read(0, rec.samples).T
    if channel is not None:
        z = z[channel:channel + 1]
    s = crpfb.Stream(cfg, channels=z.shape[0], hop=hop, threshold=threshold,
                     frame=crpfb.Frame(rate=rate, mix=mix, frequency=rec.frequency))
    out = []
    for a in range(0, z.shape[1], chunk):           # chunks that cut windows anywhere
        s.push(mix_down(z[:, a:a + chunk], a, mix / rate))
        out += s.pop_events()
    s.flush()
    return out + s.pop_events()


@pytest.mark.parametrize("captures", ["one", "several"])
def test_stream_events_equal_cli(tmp_path, run, lib, captures):
    path, _, meta = _recording(tmp_path, channels=2, spans=((1500, 3000), (6000, 6900)))
    if captures == "several":       # a call in each of three captures (global one in the middle)
        meta["global"]["core:frequency"] = 5e6
        meta["captures"] = [{"core:sample_start": 0, "core:frequency": 1e6},
                            {"core:sample_start": 2500},
                            {"core:sample_start": 5800, "core:frequency": 2e6}]
        path.write_text(json.dumps(meta))
    r = run(*ARGS, "--hop", 100, "--events-only", path)
    assert r.returncode == 0, r.stderr
    want = _of(_all(r), "event")
    assert len(want) >= 4 and {e["channel"] for e in want} == {0, 1}
    got = _python_events(path, crpfb.Config.sim2(lib=lib, filters=64), 512.0, 60.0, hop=100)
    assert len(got) == len(want)
    for g, w in zip(got, want):                    # the CLI's order: as they close
        _same(g, w)
    if captures == "several":
        centres = {round(e["freq_low"], -5) for e in want}
        assert centres == {1e6, 5e6, 2e6}


def test_real_audio_at_another_rate_equals_cli(tmp_path, run, lib):
    """A WAV file at 4096 Hz read as 512 Hz samples (--rate) less --mix 100:
    times at the file's rate, frequencies stretched back by 8."""
    import scipy.io.wavfile as wavfile

    z = _calls(_noise(3, 4000) * np.float32(2.0), 4096, [(1500, 3000)], f0=340.0)
    src = tmp_path / "a.wav"
    wavfile.write(src, 4096, np.stack([z.real, z.imag], 1).astype(np.float32))
    r = run("--filters", 64, "--threshold", 30, "--rate", 512, "--mix", 100, "--channel", 0,
            "--events-only", src)
    assert r.returncode == 0, r.stderr
    want = _of(_all(r), "event")
    assert want
    got = _python_events(src, crpfb.Config.sim2(lib=lib, filters=64), 512.0, 100.0, channel=0,
                         chunk=777)
    assert len(got) == len(want)
    for g, w in zip(got, want):
        _same(g, w)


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


def test_two_chirps_two_events(lib):
    cfg = crpfb.Config.sim2(lib=lib, filters=64)
    rate, n = 512.0, 12000
    rng = np.random.default_rng(5)
    z = ((rng.normal(size=n) + 1j * rng.normal(size=n)) / np.sqrt(2)).astype(np.complex64)
    chirps = [(2000, 3500, -40.0, 30.0), (7500, 9000, 20.0, -25.0)]   # a, b, f0 Hz, Hz/s
    for a, b, f0, c in chirps:
        t = np.arange(b - a) / rate
        z[a:b] += np.exp(2j * np.pi * (f0 * t + 0.5 * c * t * t)).astype(np.complex64)
    threshold = crpfb.threshold_lookup(cfg, 1e-3)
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


def test_events_refuse_bad_windows(lib):
    cfg = crpfb.Config.sim2(lib=lib, filters=64)
    ev = crpfb.Events(cfg, channels=2)
    w = crpfb.Window()
    w.start, w.channel, w.status, w.metric, w.detected = 1000, 0, 0, 50.0, True
    w.freq = np.zeros(16, np.float32)
    assert ev.push(w) == []
    w.start = 999                                            # before the previous window
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_ARGUMENT"):
        ev.push(w)
    w.channel = 2
    with pytest.raises(ValueError, match="channel 2"):
        ev.push(w)
    w.channel, w.start, w.freq = 0, 2000, np.zeros(15, np.float32)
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


def test_capture_frequencies_as_the_cli_reads_them(tmp_path):
    (tmp_path / "c.sigmf-data").write_bytes(_noise(7, 6000).tobytes())
    meta = {"global": {"core:datatype": "cf32_le", "core:sample_rate": 512,
                       "core:frequency": 5e6},
            "captures": [{"core:sample_start": 100, "core:frequency": 1e6},
                         {"core:sample_start": 2000},
                         {"core:sample_start": 4000, "core:frequency": 2e6}]}
    (tmp_path / "c.sigmf-meta").write_text(json.dumps(meta))
    rec = open_recording(tmp_path / "c.sigmf-meta")
    assert [rec.frequency(n) for n in (0, 100, 1999, 2000, 3999, 4000, 10**9)] == \
        [1e6, 1e6, 1e6, 5e6, 5e6, 2e6, 2e6]
    del meta["captures"]
    (tmp_path / "c.sigmf-meta").write_text(json.dumps(meta))
    assert open_recording(tmp_path / "c.sigmf-meta").frequency(7) == 5e6
    raw = tmp_path / "c.cf32"
    raw.write_bytes(_noise(7, 600).tobytes())
    assert open_recording(raw).frequency(0) == 0.0


@pytest.mark.parametrize("where, value, words", [
    ("global", "\"1e6\"", "core:frequency in \"global\""),
    ("capture", "null", "core:frequency of a capture"),
    ("capture", "1e999", "core:frequency of a capture"),
    ("start", "-1", "core:sample_start"),
    ("order", None, "increasing core:sample_start"),
])
def test_bad_captures_refused_as_the_cli_refuses_them(tmp_path, run, where, value, words):
    (tmp_path / "b.sigmf-data").write_bytes(_noise(1, 2000).tobytes())
    g = '"core:datatype": "cf32_le", "core:sample_rate": 512'
    caps = '[{"core:sample_start": 0}]'
    if where == "global":
        g += ', "core:frequency": %s' % value
    elif where == "capture":
        caps = '[{"core:sample_start": 0, "core:frequency": %s}]' % value
    elif where == "start":
        caps = '[{"core:sample_start": %s}]' % value
    else:
        caps = '[{"core:sample_start": 100}, {"core:sample_start": 100}]'
    (tmp_path / "b.sigmf-meta").write_text('{"global": {%s}, "captures": %s}' % (g, caps))
    r = run("--filters", 64, "--threshold", 30, tmp_path / "b.sigmf-meta")
    assert r.returncode == 1 and words in r.stderr.decode()
    with pytest.raises(RecordingError, match="b.sigmf-meta") as e:
        open_recording(tmp_path / "b.sigmf-meta")
    assert words in str(e.value)
