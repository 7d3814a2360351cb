"""Events in Python (crpfb.Stream, crpfb.stream_events, crpfb.Events: the C
merger of crpfb_events.h through ctypes) equal crpfb-detect's event lines
for the same input, in the same order and frame (SigMF with one or several
captures, --mix, --rate, two channels, real audio); SigMF captures'
frequencies read and refused as crpfb-detect reads and refuses them. The
check without crpfb-detect: tests/python/test_event_merge.py."""

import json

import numpy as np
import pytest

import crpfb
from crpfb.recordings import mix_down, open_recording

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
