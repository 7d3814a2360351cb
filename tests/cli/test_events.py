"""crpfb-detect's lines for a person and a plotter: the header with the
settings, window lines in the input's own time and frequency frame, event
lines (the detected windows of a channel that overlap or touch, merged)
checked against a merge written here from the window lines; the events as
SigMF annotations (read back with the sigmf package), an Audacity label
track and a Raven selection table (read back with crowsetta); --version,
--events-only, progress only on a terminal."""

import hashlib
import json
import os
import pty
import subprocess

import numpy as np
import pytest
import scipy.io.wavfile as wavfile

import crpfb

W = 512


def _noise(seed, n):
    rng = np.random.default_rng(seed)
    return ((rng.normal(size=n) + 1j * rng.normal(size=n)) / np.sqrt(2)).astype(np.complex64)


def _calls(z, rate, spans, f0=30.0, amp=1.5):
    """Tones at f0 Hz (at the rate the detector reads the samples) over spans."""
    t = np.arange(z.size) / rate
    for a, b in spans:
        z[a:b] += (amp * np.exp(2j * np.pi * f0 * t[a:b])).astype(np.complex64)
    return z


def _all(r):
    return [json.loads(x) for x in r.stdout.decode().splitlines()]


def _of(lines, kind):
    return [x for x in lines if x["type"] == kind]


def _merge(windows, channel):
    """Events from the window lines: detected windows whose [start, end)
    overlap or touch, the best the first of the highest metric."""
    out = []
    for w in windows:
        if w["channel"] != channel or not w.get("detected"):
            continue
        if out and w["start"] <= out[-1]["end"]:
            e = out[-1]
            e["end"] = w["end"]
            e["windows"] += 1
            e["freq_low"] = min(e["freq_low"], min(w["freq"]))
            e["freq_high"] = max(e["freq_high"], max(w["freq"]))
            if w["metric"] > e["peak_metric"]:
                e.update(peak_metric=w["metric"], peak_start=w["start"], best=w)
        else:
            out.append(dict(channel=channel, start=w["start"], end=w["end"], windows=1,
                            freq_low=min(w["freq"]), freq_high=max(w["freq"]),
                            peak_metric=w["metric"], peak_start=w["start"], best=w))
    return out


def _recording(tmp_path, rate=1024.0, center=1e6, spans=((1500, 3000), (6000, 6900)),
               channels=1):
    """A SigMF cf32 recording at rate with a core:frequency, the calls at
    120 Hz of its own frame (30 Hz at the detector's, after --mix 60 and
    --rate 512)."""
    n = 9000
    zs = []
    for c in range(channels):
        z = _noise(10 + c, n) * np.float32(2.0)
        zs.append(_calls(z, rate, spans, f0=120.0))  # 30 Hz at 512 Hz after --mix 60
    data = np.stack(zs, axis=1).reshape(-1)
    (tmp_path / "rec.sigmf-data").write_bytes(data.tobytes())
    sha = hashlib.sha512(data.tobytes()).hexdigest()
    meta = {"global": {"core:datatype": "cf32_le", "core:sample_rate": rate,
                       "core:version": "1.0.0", "core:description": "two calls",
                       "core:sha512": sha, "core:author": "crpfb tests",
                       "core:num_channels": channels},
            "captures": [{"core:sample_start": 0, "core:frequency": center,
                          "core:datetime": "2026-01-02T03:04:05Z"}],
            "annotations": [{"core:sample_start": 5, "core:sample_count": 9,
                             "core:label": "the recorder's own"}]}
    (tmp_path / "rec.sigmf-meta").write_text(json.dumps(meta))
    return tmp_path / "rec.sigmf-meta", np.stack(zs, axis=1), meta


ARGS = ("--rate", 512, "--mix", 60, "--filters", 64, "--threshold", 30)


def test_header_windows_and_events(tmp_path, run, lib):
    path, z, meta = _recording(tmp_path)
    r = run(*ARGS, "--hop", 100, path)
    assert r.returncode == 0, r.stderr
    lines = _all(r)
    head = lines[0]
    assert head["type"] == "header" and _of(lines, "header") == [head]
    version = run("--version")
    assert version.returncode == 0 and version.stdout.decode().split() == \
        ["crpfb-detect", head["version"]]
    assert head["tool"] == "crpfb-detect" and head["input"] == str(path)
    assert head["sample_rate"] == 1024 and head["center_frequency"] == 1e6
    assert head["settings"] == {"preset": "sim2", "filters": 64, "whiten": 0, "known_power": 0,
                                "hop": 100,
                                "threshold": 30,
                                "pfa": 1e-3, "normalise": "floor", "mix": 60, "rate": 512,
                                "channel": None, "calibrate": None, "noise_shape": 1}
    windows = _of(lines, "window")
    events = _of(lines, "event")
    assert len(windows) + len(events) + 1 == len(lines)

    # windows: samples of the input, seconds at its own rate, its own Hz
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=64))
    n = np.arange(z.shape[0])
    y = (z[:, 0] * np.exp(-2j * np.pi * (60 / 1024) * n)).astype(np.complex64)
    for w in windows[::7]:
        s = w["start"]
        assert w["end"] == s + W
        assert w["time"] == pytest.approx(s / 1024) and w["time_end"] == pytest.approx((s + W) / 1024)
        res = det.process(y[s:s + W], if_curve=False)
        np.testing.assert_allclose(w["freq"], np.asarray(res.freq, np.float64) * 2 + 60 + 1e6,
                                   rtol=0, atol=1e-3)
    # the calls at 1e6 + 120 Hz in the input's own frame
    inside = [w for w in windows if w["detected"] and (1500 <= w["start"] <= 3000 - W or
                                                         6000 <= w["start"] <= 6900 - W)]
    assert inside and all(abs(np.median(w["freq"]) - (1e6 + 120)) < 25 for w in inside)

    # events against the merge of the window lines
    want = _merge(windows, 0)
    assert len(want) == len(events) >= 2
    for e, m in zip(events, want):
        for key in ("channel", "start", "end", "windows", "peak_start", "peak_metric",
                    "freq_low", "freq_high"):
            assert e[key] == m[key], key
        assert e["time_start"] == pytest.approx(e["start"] / 1024)
        assert e["time_end"] == pytest.approx(e["end"] / 1024)
        k = np.arange(len(e["track"]))
        assert [p[0] for p in e["track"]] == pytest.approx((e["peak_start"] + k * 32) / 1024)
        assert [p[1] for p in e["track"]] == m["best"]["freq"]
    # each call one event (1500..3000, 6000..6900)
    for a, b in [(1500, 3000), (6000, 6900)]:
        assert sum(e["start"] < b and a < e["end"] for e in events) == 1
    # an event line comes when its event closes: before the first window after its end
    for e in events:
        i = lines.index(e)
        later = [x for x in lines[i + 1:] if x["type"] == "window"]
        assert not later or later[0]["start"] > e["end"] or e is events[-1]


def test_events_only_and_channels(tmp_path, run):
    path, _, _ = _recording(tmp_path, channels=2, spans=((1500, 3000),))
    full = _all(run(*ARGS, path))
    short = run(*ARGS, "--events-only", path)
    assert short.returncode == 0, short.stderr
    lines = _all(short)
    assert lines[0] == full[0] and {x["type"] for x in lines[1:]} == {"event"}
    assert lines[1:] == _of(full, "event")
    for c in (0, 1):
        assert len(_merge(_of(full, "window"), c)) == len([e for e in lines if e.get("channel") == c])
    one = _all(run(*ARGS, "--events-only", "--channel", 1, path))
    assert [e for e in one[1:]] == [e for e in lines[1:] if e["channel"] == 1]
    assert one[0]["settings"]["channel"] == 1


def test_annotate_keeps_the_meta(tmp_path, run):
    from sigmf import sigmffile
    path, z, meta = _recording(tmp_path)
    out = tmp_path / "det.sigmf-meta"
    r = run(*ARGS, "--annotate", out, path)
    assert r.returncode == 0, r.stderr
    events = _of(_all(r), "event")
    ann = json.loads(out.read_text())
    assert ann["global"] == meta["global"] and ann["captures"] == meta["captures"]
    assert [(a["core:sample_start"], a["core:sample_count"], a["core:freq_lower_edge"],
             a["core:freq_upper_edge"]) for a in ann["annotations"]] == \
        [(e["start"], e["end"] - e["start"], e["freq_low"], e["freq_high"]) for e in events]
    assert all(abs(a["core:freq_lower_edge"] - 1e6) < 300 for a in ann["annotations"])  # absolute
    # beside the same samples: the sigmf package reads it, checksum and all
    (tmp_path / "det.sigmf-data").write_bytes((tmp_path / "rec.sigmf-data").read_bytes())
    f = sigmffile.fromfile(str(out))
    f.validate()
    assert f.get_global_field("core:description") == "two calls"
    assert f.get_capture_info(0)["core:frequency"] == 1e6
    got = f.get_annotations()
    assert [(a["core:sample_start"], a["core:sample_count"]) for a in got] == \
        [(e["start"], e["end"] - e["start"]) for e in events]
    assert [a["core:freq_upper_edge"] for a in got] == [e["freq_high"] for e in events]


@pytest.mark.parametrize("spell", ["rec.sigmf-meta", "./sub/../rec.sigmf-meta", "link.sigmf-meta",
                                   "rec.sigmf-data"])
def test_annotate_never_overwrites_the_input(tmp_path, run, spell):
    path, _, _ = _recording(tmp_path)
    (tmp_path / "sub").mkdir()
    os.symlink(path, tmp_path / "link.sigmf-meta")
    before = path.read_bytes(), (tmp_path / "rec.sigmf-data").read_bytes()
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        r = run(*ARGS, "--annotate", spell, path)
    finally:
        os.chdir(cwd)
    assert r.returncode == 1
    err = r.stderr.decode()
    assert err.startswith("crpfb-detect: --annotate ") and len(err.splitlines()) == 1
    assert "input's own" in err and "rec.sigmf-" in err
    assert r.stdout == b""
    assert (path.read_bytes(), (tmp_path / "rec.sigmf-data").read_bytes()) == before
    for opt in ("--audacity", "--raven"):
        r = run(*ARGS, opt, path, path)
        assert r.returncode == 1 and r.stdout == b"" and opt.encode() in r.stderr
        assert path.read_bytes() == before[0]


@pytest.mark.parametrize("kind", ["wav", "cf32"])
def test_annotate_other_inputs_conforming(tmp_path, run, kind):
    from sigmf import sigmffile
    # audio: read as 512 Hz samples (--rate), so 340 Hz at 4096 Hz less --mix 100 is 30 Hz
    rate = 4096 if kind == "wav" else 512
    z = _calls(_noise(3, 4000) * np.float32(2.0), rate, [(1500, 3000)],
               f0=340.0 if kind == "wav" else 30.0)
    if kind == "wav":
        src = tmp_path / "a.wav"
        wavfile.write(src, rate, np.stack([z.real, z.imag], 1).astype(np.float32))
        args = ("--rate", 512, "--mix", 100, "--channel", 0)
    else:
        src = tmp_path / "a.cf32"
        src.write_bytes(z.tobytes())
        args = ()
    out = tmp_path / "ev.sigmf-meta"
    r = run("--filters", 64, "--threshold", 30, *args, "--annotate", out, src)
    assert r.returncode == 0, r.stderr
    events = _of(_all(r), "event")
    assert events
    ann = json.loads(out.read_text())
    g = ann["global"]
    assert g["core:sample_rate"] == rate and g["core:metadata_only"] is True
    assert g["core:datatype"] == ("rf32_le" if kind == "wav" else "cf32_le")
    assert src.name in g["core:description"]
    if kind == "wav":
        assert g["core:num_channels"] == 2
    f = sigmffile.fromfile(str(out))
    f.validate()
    assert [(a["core:sample_start"], a["core:sample_count"]) for a in f.get_annotations()] == [(e["start"], e["end"] - e["start"]) for e in events]
    if kind == "wav":  # the real input's frequencies: the tone at +-340 Hz (30 x 8 + 100)
        assert any(e["freq_low"] < f < e["freq_high"] for e in events for f in (340, -340))


def test_audacity_and_raven_with_crowsetta(tmp_path, run):
    crowsetta = pytest.importorskip("crowsetta")
    path, _, _ = _recording(tmp_path, channels=2)
    aud, rav = tmp_path / "ev.txt", tmp_path / "ev.selections.txt"
    r = run(*ARGS, "--audacity", aud, "--raven", rav, path)
    assert r.returncode == 0, r.stderr
    events = sorted(_of(_all(r), "event"), key=lambda e: (e["start"], e["channel"]))
    assert len(events) >= 4
    a = crowsetta.formats.bbox.AudBBox.from_file(aud)
    assert list(a.df.begin_time_s) == pytest.approx([e["time_start"] for e in events], abs=1e-9)
    assert list(a.df.end_time_s) == pytest.approx([e["time_end"] for e in events], abs=1e-9)
    assert list(a.df.low_freq_hz) == pytest.approx([e["freq_low"] for e in events], abs=1e-4)
    assert list(a.df.high_freq_hz) == pytest.approx([e["freq_high"] for e in events], abs=1e-4)
    assert all(f"channel {e['channel']}" in lab for lab, e in zip(a.df.label, events))
    assert len(a.to_bbox()) == len(events)
    v = crowsetta.formats.bbox.Raven.from_file(rav, annot_col="Peak Metric")
    assert list(v.df.columns[:3]) == ["Selection", "View", "Channel"]
    assert list(v.df.Selection) == list(range(1, len(events) + 1))
    assert list(v.df.Channel) == [e["channel"] + 1 for e in events]
    assert list(v.df.begin_time_s) == pytest.approx([e["time_start"] for e in events], abs=1e-9)
    assert list(v.df.end_time_s) == pytest.approx([e["time_end"] for e in events], abs=1e-9)
    assert list(v.df.low_freq_hz) == pytest.approx([e["freq_low"] for e in events], abs=1e-4)
    assert list(v.df.high_freq_hz) == pytest.approx([e["freq_high"] for e in events], abs=1e-4)
    assert [float(x) for x in v.df.annotation] == pytest.approx([e["peak_metric"] for e in events],
                                                               rel=1e-8)
    assert len(v.to_bbox()) == len(events)


def test_no_events_gives_empty_tables(tmp_path, run):
    p = tmp_path / "n.cf32"
    p.write_bytes(_noise(1, 3000).tobytes())
    aud, rav, ann = tmp_path / "a.txt", tmp_path / "r.txt", tmp_path / "n2.sigmf-meta"
    r = run("--filters", 64, "--threshold", "inf", "--audacity", aud, "--raven", rav,
            "--annotate", ann, p)
    assert r.returncode == 0, r.stderr
    assert _of(_all(r), "event") == [] and _all(r)[0]["settings"]["threshold"] is None
    assert aud.read_text() == ""
    assert rav.read_text().splitlines() == ["\t".join(
        ["Selection", "View", "Channel", "Begin Time (s)", "End Time (s)", "Low Freq (Hz)",
         "High Freq (Hz)", "Peak Metric"])]
    assert json.loads(ann.read_text())["annotations"] == []


def _on_a_terminal(tool, *args):
    """stderr on a pseudo-terminal: what a person sees."""
    master, slave = pty.openpty()
    try:
        r = subprocess.run([str(tool), *map(str, args)], stdout=subprocess.PIPE, stderr=slave,
                           timeout=300)
        os.close(slave)
        slave = None
        chunks = []
        while True:
            try:
                b = os.read(master, 65536)
            except OSError:
                break
            if not b:
                break
            chunks.append(b)
        return r, b"".join(chunks).decode()
    finally:
        if slave is not None:
            os.close(slave)
        os.close(master)


def test_progress_only_on_a_terminal(tmp_path, run, tool):
    p = tmp_path / "p.cf32"
    p.write_bytes(_noise(2, 5000).tobytes())
    windows = len(range(0, 5000 - W + 1, 128)) + 1
    r, err = _on_a_terminal(tool, "--filters", 64, "--threshold", 30, p)
    assert r.returncode == 0
    assert f"{windows} / {windows} windows" in err and "5000 samples" in err
    r, err = _on_a_terminal(tool, "--quiet", "--filters", 64, "--threshold", 30, p)
    assert r.returncode == 0 and err == ""
    r2 = run("--filters", 64, "--threshold", 30, p)
    assert r2.returncode == 0 and r2.stderr == b""   # not a terminal: nothing


def test_progress_from_a_pipe(tool, tmp_path):
    z = _noise(4, 3000).tobytes()
    master, slave = pty.openpty()
    r = subprocess.run([str(tool), "--filters", "64", "--threshold", "30", "-"], input=z,
                       stdout=subprocess.PIPE, stderr=slave, timeout=300)
    os.close(slave)
    err = os.read(master, 65536).decode()
    os.close(master)
    assert r.returncode == 0
    windows = len(range(0, 3000 - W + 1, 128)) + 1
    assert f"3000 samples, {windows} windows" in err and "/" not in err


def test_version_alone(run):
    r = run("--version")
    assert r.returncode == 0 and r.stderr == b""
    name, v = r.stdout.decode().split()
    assert name == "crpfb-detect" and [int(x) for x in v.split(".")] and len(v.split(".")) == 3


def test_frequency_of_each_capture(tmp_path, run):
    """Each window's frequencies take the core:frequency of the capture
    holding its first sample (the global one where a capture has none)."""
    z = _noise(7, 6000)
    (tmp_path / "c.sigmf-data").write_bytes(z.tobytes())
    meta = {"global": {"core:datatype": "cf32_le", "core:sample_rate": 512, "core:version": "1.0.0",
                       "core:frequency": 5e6},
            "captures": [{"core:sample_start": 0, "core:frequency": 1e6},
                         {"core:sample_start": 2000},
                         {"core:sample_start": 4000, "core:frequency": 2e6}]}
    (tmp_path / "c.sigmf-meta").write_text(json.dumps(meta))
    flat = tmp_path / "c.cf32"
    flat.write_bytes(z.tobytes())
    args = ("--filters", 64, "--threshold", "inf")
    r = run(*args, tmp_path / "c.sigmf-meta")
    assert r.returncode == 0, r.stderr
    lines = _all(r)
    assert lines[0]["center_frequency"] == 1e6
    base = _of(_all(run(*args, flat)), "window")
    windows = _of(lines, "window")
    assert [w["start"] for w in windows] == [w["start"] for w in base]
    for w, b in zip(windows, base):
        f = 1e6 if w["start"] < 2000 else 5e6 if w["start"] < 4000 else 2e6
        np.testing.assert_allclose(w["freq"], np.array(b["freq"]) + f, rtol=0, atol=1e-4)


@pytest.mark.parametrize("where, value, words", [
    ("global", "\"1e6\"", "core:frequency in \"global\""),
    ("capture", "null", "core:frequency of a capture"),
    ("capture", "1e999", "core:frequency of a capture"),
    ("start", "-1", "core:sample_start"),
    ("order", None, "increasing core:sample_start"),
])
def test_bad_frequencies_and_captures(tmp_path, run, where, value, words):
    """crpfb-detect refuses them with one line naming the file (exit 1), and
    crpfb.recordings refuses them the same way (RecordingError)."""
    from crpfb.recordings import RecordingError, open_recording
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
    assert r.returncode == 1 and r.stdout == b""
    err = r.stderr.decode()
    assert len(err.splitlines()) == 1 and "b.sigmf-meta" in err and words in err, err
    with pytest.raises(RecordingError, match="b.sigmf-meta") as e:
        open_recording(tmp_path / "b.sigmf-meta")
    assert words in str(e.value)
