"""crpfb-detect: every bad file and option refused with one line on stderr and
a non-zero exit; refused windows reported in the stream; the results equal
the library's on whole windows (Detector.process through the binding); SigMF
reading (cf32, ci16, channels) and annotations."""

import json
import struct

import numpy as np
import pytest
import scipy.io.wavfile as wavfile

import crpfb

W = 512


def _noise(seed, n, amp=0.0, f=20.0):
    rng = np.random.default_rng(seed)
    t = np.arange(n) / 512
    z = (rng.normal(size=n) + 1j * rng.normal(size=n)) / np.sqrt(2)
    return (z + amp * np.exp(2j * np.pi * f * t)).astype(np.complex64)


def _all(r):
    return [json.loads(x) for x in r.stdout.decode().splitlines()]


def _lines(r):
    """The window lines."""
    return [x for x in _all(r) if x["type"] == "window"]


def _sigmf(tmp_path, name, meta, data):
    (tmp_path / f"{name}.sigmf-meta").write_text(meta if isinstance(meta, str) else json.dumps(meta))
    if data is not None:
        (tmp_path / f"{name}.sigmf-data").write_bytes(data)
    return tmp_path / f"{name}.sigmf-meta"


def _meta(**glob):
    g = {"core:datatype": "cf32_le", "core:sample_rate": 512, "core:version": "1.0.0"}
    g.update(glob)
    return {"global": {k: v for k, v in g.items() if v is not None},
            "captures": [{"core:sample_start": 0}], "annotations": []}


def _refused(r, code, *words, streamed=False):
    assert r.returncode == code, r.stderr
    err = r.stderr.decode()
    assert len(err.strip().splitlines()) == 1, err
    assert err.startswith("crpfb-detect: ")
    for w in words:
        assert w in err, err
    if not streamed:  # refused before any window; a pipe is found truncated at its end
        assert r.stdout == b""


GOOD = _noise(1, 3 * W).tobytes()


@pytest.mark.parametrize("name, meta, data, words", [
    ("malformed", '{"global": {"core:datatype": "cf32_le",', GOOD, ["malformed JSON"]),
    ("noglobal", {"captures": []}, GOOD, ['no "global"']),
    ("nodatatype", _meta(**{"core:datatype": None}), GOOD, ["core:datatype"]),
    ("ri8", _meta(**{"core:datatype": "ri8"}), GOOD, ['unsupported core:datatype "ri8"']),
    ("newline", _meta(**{"core:datatype": "ri8\nx\r"}), GOOD, ['unsupported core:datatype "ri8?x?"']),
    ("badrate", _meta(**{"core:sample_rate": -5}), GOOD, ["core:sample_rate"]),
    ("badchannels", _meta(**{"core:num_channels": 1.5}), GOOD, ["core:num_channels"]),
    ("nodata", _meta(), None, ["nodata.sigmf-data", "No such file"]),
    ("truncated", _meta(), GOOD[:-3], ["truncated"]),
    ("truncated2", _meta(**{"core:num_channels": 2}), GOOD[:-8], ["truncated"]),
    ("truncated16", _meta(**{"core:datatype": "ci16_le"}), b"\0" * 4098, ["truncated"]),
])
def test_bad_sigmf(tmp_path, run, name, meta, data, words):
    _refused(run(_sigmf(tmp_path, name, meta, data)), 1, *words)


def test_bad_files(tmp_path, run):
    _refused(run(tmp_path / "missing.cf32"), 1, "missing.cf32", "No such file")
    (tmp_path / "odd.cf32").write_bytes(GOOD[:-1])
    _refused(run(tmp_path / "odd.cf32"), 1, "truncated")
    _refused(run("-", stdin=GOOD[:-5]), 1, "truncated", streamed=True)
    (tmp_path / "short.cf32").write_bytes(GOOD[:8 * 100])
    r = run(tmp_path / "short.cf32")
    assert r.returncode == 1 and b"fewer than one window" in r.stderr
    (tmp_path / "junk.wav").write_bytes(b"RIFF\x10\0\0\0WAVEjunkjunkjunk")
    _refused(run(tmp_path / "junk.wav"), 1, "junk.wav")
    (tmp_path / "text.wav").write_text("not audio\n")
    _refused(run(tmp_path / "text.wav"), 1, "text.wav")
    (tmp_path / "x.dat").write_bytes(GOOD)
    _refused(run(tmp_path / "x.dat"), 1, "--format")
    (tmp_path / "dir.sigmf-meta").mkdir()
    _refused(run(tmp_path / "dir.sigmf-meta"), 1, "Is a directory")
    _refused(run("--format", "cf32", tmp_path), 1, "Is a directory")
    _sigmf(tmp_path, "list", "[1, 2]", GOOD)
    _refused(run(tmp_path / "list.sigmf-meta"), 1, 'no "global"')
    wavfile.write(tmp_path / "fast.wav", 300000, np.zeros(4000, np.int16))
    _refused(run(tmp_path / "fast.wav"), 2, "300000 Hz", "--rate 512")
    _refused(run("--rate", 1000, tmp_path / "fast.wav"), 2, "--rate 1000", "512 Hz",
             "give --rate 512")


@pytest.mark.parametrize("args, words", [
    (["--preset", "sim9"], ["--preset"]),
    (["--pfa", "2"], ["--pfa"]),
    (["--hop", "0"], ["--hop"]),
    (["--hop", "513"], ["--hop is 1..512"]),
    (["--threads", "99"], ["--threads"]),
    (["--rate", "-1"], ["--rate"]),
    (["--normalise", "median"], ["--normalise"]),
    (["--channel", "1"], ["1 channel"]),
    (["--bogus"], ["unknown option"]),
    (["--filters", "100"], ["no table threshold", "--calibrate"]),
])
def test_bad_options(tmp_path, run, args, words):
    (tmp_path / "ok.cf32").write_bytes(GOOD)
    _refused(run(*args, tmp_path / "ok.cf32"), 2, *words)
    r = run(tmp_path / "ok.cf32", tmp_path / "ok.cf32")
    assert r.returncode == 2


def test_help_lists_every_option(run):
    r = run("--help")
    assert r.returncode == 0
    text = r.stdout.decode()
    for opt in ["--preset", "--rate", "--mix", "--hop", "--channel", "--pfa", "--threshold",
                "--calibrate", "--no-normalise", "--normalise", "--annotate", "--noise-shape",
                "--filters", "--threads", "--format", "--help", "--events-only", "--audacity",
                "--raven", "--quiet", "--version", "--whiten"]:
        assert opt in text, opt


def _whole_windows(lib, z, hop=128, **cfg):
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, **cfg))
    starts = list(range(0, z.size - W + 1, hop))
    if starts[-1] + W < z.size:
        starts.append(z.size - W)
    return [(s, det.process(z[s:s + W], if_curve=False)) for s in starts]


def test_beyond_preset_equals_library(tmp_path, run, lib):
    z = _noise(5, 1400, amp=0.6)
    (tmp_path / "b.cf32").write_bytes(z.tobytes())
    r = run("--preset", "beyond", "--no-normalise", "--filters", 64, "--threshold", 60,
            tmp_path / "b.cf32")
    assert r.returncode == 0, r.stderr
    got = _lines(r)
    det = crpfb.Detector(crpfb.Config.beyond_paper(lib=lib, filters=64))
    assert len(got) == len(range(0, z.size - W + 1, 128)) + 1
    for g in got:
        s = g["start"]
        assert g["metric"] == pytest.approx(det.metric(z[s:s + W]), rel=1e-6)
    r = run("--preset", "beyond", tmp_path / "b.cf32")  # no table entry: told what to give
    assert r.returncode == 2 and b"--threshold" in r.stderr


def test_default_preset_is_best_sim2(tmp_path, tool, lib):
    """Without --preset the tool runs best-sim2 (crpfb_config_best_sim2) with
    its table threshold; a real (audio) input is read as real."""
    import subprocess
    z = _noise(7, 1200, amp=0.6)
    (tmp_path / "d.cf32").write_bytes(z.tobytes())
    r = subprocess.run([str(tool), "--no-normalise", "--filters", "64", "--threshold", "60",
                        str(tmp_path / "d.cf32")], capture_output=True, timeout=300)
    assert r.returncode == 0, r.stderr
    head = json.loads(r.stdout.decode().splitlines()[0])
    assert head["settings"]["preset"] == "best-sim2"
    det = crpfb.Detector(crpfb.Config.best("sim2", lib=lib, filters=64))
    got = _lines(r)
    assert got and all(g["metric"] == pytest.approx(det.metric(z[g["start"]:g["start"] + W]),
                                                    rel=1e-6) for g in got)
    r = subprocess.run([str(tool), str(tmp_path / "d.cf32")], capture_output=True, timeout=300)
    assert r.returncode == 0, r.stderr
    want = crpfb.threshold_lookup(crpfb.Config.best("sim2", lib=lib), 1e-3, method="auto")
    head = json.loads(r.stdout.decode().splitlines()[0])
    assert head["settings"]["threshold"] == pytest.approx(want, rel=1e-7)
    x = np.random.default_rng(3).standard_normal(W).astype(np.float32)
    wavfile.write(tmp_path / "a.wav", 512, x)
    r = subprocess.run([str(tool), "--no-normalise", "--filters", "64", "--threshold", "60",
                        str(tmp_path / "a.wav")], capture_output=True, timeout=300)
    assert r.returncode == 0, r.stderr
    real = crpfb.Detector(crpfb.Config.best("sim2", lib=lib, filters=64, front_end_real_input=1))
    assert _lines(r)[0]["metric"] == pytest.approx(real.metric(x.astype(np.complex64)),
                                                   rel=1e-6)


def test_equals_library_and_refused_windows(tmp_path, run, lib):
    z = _noise(2, 3000, amp=0.6)
    (tmp_path / "z.cf32").write_bytes(z.tobytes())
    r = run("--no-normalise", "--filters", 64, "--threshold", 35, tmp_path / "z.cf32")
    assert r.returncode == 0, r.stderr
    got = _lines(r)
    ref = _whole_windows(lib, z, filters=64)
    assert [g["start"] for g in got] == [s for s, _ in ref]
    for g, (s, res) in zip(got, ref):
        assert g["metric"] == pytest.approx(res.metric, rel=1e-7)
        assert g["detected"] == (res.metric > 35)
        np.testing.assert_allclose(g["freq"], res.freq, rtol=1e-6)
        assert g["channel"] == 0 and g["time"] == pytest.approx(s / 512)
    # the same samples through a pipe, with a NaN and an Inf in the middle
    bad = z.copy()
    bad[1100] = np.nan
    bad[2000] = np.inf
    r = run("--no-normalise", "--filters", 64, "--threshold", 35, "-", stdin=bad.tobytes())
    # done, but not every window processed: exit 3 and one line saying so
    assert r.returncode == 3, r.stderr
    assert r.stderr.decode() == ("crpfb-detect: 8 of 21 windows refused (the first at sample "
                                 "640: CRPFB_E_NONFINITE_INPUT); their lines carry \"error\"\n")
    got2 = _lines(r)
    assert [g["start"] for g in got2] == [g["start"] for g in got]
    for g, h in zip(got2, got):
        covers = g["start"] <= 1100 < g["start"] + W or g["start"] <= 2000 < g["start"] + W
        if covers:
            assert g == {"type": "window", "start": g["start"], "end": g["start"] + W,
                         "time": g["start"] / 512, "time_end": (g["start"] + W) / 512,
                         "channel": 0, "error": "CRPFB_E_NONFINITE_INPUT"}
        else:
            assert g == h
    assert sum("error" in g for g in got2) == 8


def test_sigmf_ci16_and_channels(tmp_path, run, lib):
    a, b = _noise(3, 1800, amp=0.8), _noise(4, 1800)
    q = np.stack([a, b], axis=1).reshape(-1)           # frames of two channels
    iq = np.round(np.stack([q.real, q.imag], axis=1) * 8192).astype("<i2")
    meta = _sigmf(tmp_path, "two", _meta(**{"core:datatype": "ci16_le", "core:num_channels": 2}),
                  iq.tobytes())
    r = run("--no-normalise", "--filters", 64, "--threshold", 35, meta)
    assert r.returncode == 0, r.stderr
    got = _lines(r)
    deq = (iq[:, 0] / 32768.0 + 1j * iq[:, 1] / 32768.0).astype(np.complex64).reshape(-1, 2)
    for ch in (0, 1):
        mine = [g for g in got if g["channel"] == ch]
        ref = _whole_windows(lib, deq[:, ch], filters=64)
        assert len(mine) == len(ref)
        for g, (s, res) in zip(mine, ref):
            assert g["start"] == s and g["metric"] == pytest.approx(res.metric, rel=1e-7)
    one = _lines(run("--no-normalise", "--filters", 64, "--threshold", 35, "--channel", 1,
                     tmp_path / "two.sigmf-data"))
    assert [g["metric"] for g in one] == [g["metric"] for g in got if g["channel"] == 1]
    assert {g["channel"] for g in one} == {1}  # the input's channel number


def test_annotations_and_sigmf_package(tmp_path, run, lib):
    from sigmf import sigmffile
    z = _noise(5, 4000) * np.float32(3.0)
    t = np.arange(z.size) / 512
    z[1500:3000] += (1.5 * np.exp(2j * np.pi * 30 * t[1500:3000])).astype(np.complex64)
    meta = _sigmf(tmp_path, "rec", _meta(**{"core:sample_rate": 512}), z.tobytes())
    out = tmp_path / "det.sigmf-meta"
    r = run("--annotate", out, meta)
    assert r.returncode == 0, r.stderr
    got = _lines(r)
    events = [g for g in _all(r) if g["type"] == "event"]
    hits = [g for g in got if g["detected"]]
    assert 6 <= len(hits) and all(1000 < g["start"] < 3000 for g in hits)
    # overlapping windows: one call, one event, one annotation over its windows
    assert len(events) == 1
    ann = json.loads(out.read_text())
    assert ann["global"]["core:sample_rate"] == 512
    assert [(a["core:sample_start"], a["core:sample_count"]) for a in ann["annotations"]] == \
        [(hits[0]["start"], hits[-1]["start"] + W - hits[0]["start"])]
    a = ann["annotations"][0]
    assert a["core:freq_lower_edge"] == min(min(g["freq"]) for g in hits)
    assert a["core:freq_upper_edge"] == max(max(g["freq"]) for g in hits)
    assert a["core:freq_lower_edge"] <= 30 <= a["core:freq_upper_edge"]
    # the annotations beside the data make a recording the sigmf package accepts
    (tmp_path / "det.sigmf-data").write_bytes(z.tobytes())
    f = sigmffile.fromfile(str(out))
    f.validate()
    assert len(f.get_annotations()) == len(events)
    # the Python stream on the same file (read with sigmf) gives the same windows
    zz, rate = crpfb.read_sigmf(meta)
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib))
    py = list(det.stream([zz], pfa=1e-3))
    assert [w.start for w in py] == [g["start"] for g in got]
    for w, g in zip(py, got):
        assert w.metric == pytest.approx(g["metric"], rel=1e-7) and w.detected == g["detected"]


def _tail_threshold(x, pfa, frac=0.05, kmin=10):
    """crpfb_threshold.h's tail threshold, written out with numpy."""
    x = np.sort(np.asarray(x, np.float64))
    n = x.size
    k = int(np.floor(n * frac))
    assert k >= kmin
    if pfa >= k / n:   # the empirical threshold: exceeded by floor(n pfa) of the metrics
        return None
    u = x[n - k - 1]
    return u + np.mean(x[x > u] - u) * (np.log(k / n) - np.log(pfa))


@pytest.mark.parametrize("shape", [1.0, 0.5])
def test_calibrate_is_the_tail_threshold(tmp_path, run, lib, shape):
    """--calibrate N: the tail threshold at --pfa of Psi on windows 0..N-1 of
    crpfb_noise_cgg(0x5eedc0de, w, shape), against numpy (not the GEV fit)."""
    from crpfb.noise import cgg
    (tmp_path / "z.cf32").write_bytes(_noise(6, 1024).tobytes())
    n, pfa = 300, 1e-2
    r = run("--filters", 100, "--calibrate", n, "--pfa", pfa, "--noise-shape", shape,
            tmp_path / "z.cf32")
    assert r.returncode == 0, r.stderr
    head = _all(r)[0]
    thr = {g["threshold"] for g in _lines(r)}
    assert len(thr) == 1
    det = crpfb.Detector(crpfb.Config.sim2(lib=lib, filters=100))
    psi = np.array([det.metric(cgg(0x5EEDC0DE, w, shape, W)) for w in range(n)], np.float32)
    want = _tail_threshold(psi, pfa)
    got = head["settings"]["threshold"]
    assert got == pytest.approx(want, rel=1e-6)
    assert f"{got:.9g}" == f"{thr.pop():.9g}"
    # printed with %.17g: the float threshold exactly
    assert np.float32(got) == got
    assert head["settings"]["calibrate"] == n and head["settings"]["pfa"] == pfa
    # not the GEV quantile (which sits lower on these tails)
    gev = crpfb.gev_threshold(crpfb.gev_fit(psi, allow_no_convergence=True), pfa) \
        if hasattr(crpfb, "gev_fit") else None
    if gev is not None:
        assert abs(gev - got) > 1e-3 * got


def test_whiten_equals_stream_and_holds_a_tone(tmp_path, run, lib):
    """--whiten ORDER runs the whitening stage the stream learns per channel:
    the metrics equal crpfb.Stream's with the same configuration, and a
    stationary tone 10 dB above the noise that fires every window without it
    fires (almost) none with it, at the table's threshold."""
    z = _noise(11, 40 * W, amp=np.sqrt(10.0), f=23.4)
    (tmp_path / "t.cf32").write_bytes(z.tobytes())
    thr = crpfb.threshold_lookup(crpfb.Config.sim2(lib=lib), 1e-2)
    off = run("--pfa", "1e-2", "--hop", W, tmp_path / "t.cf32")
    on = run("--pfa", "1e-2", "--hop", W, "--whiten", 8, tmp_path / "t.cf32")
    assert off.returncode == 0 and on.returncode == 0, on.stderr
    assert _all(on)[0]["settings"]["whiten"] == 8
    got_off, got_on = _lines(off), _lines(on)
    assert np.mean([g["detected"] for g in got_off]) == 1.0
    assert np.mean([g["detected"] for g in got_on]) <= 0.1
    s = crpfb.Stream(crpfb.Config.sim2(lib=lib, whiten_order=8), hop=W, threshold=thr)
    ref = s.push(z) + s.flush()
    assert [g["start"] for g in got_on] == [w.start for w in ref]
    for g, w in zip(got_on, ref):
        assert g["metric"] == pytest.approx(w.metric, rel=1e-6)


def test_known_power_equals_the_stream_told_the_floor(tmp_path, run, lib):
    """--known-power runs the best preset told the running floor: the metrics
    equal crpfb.Stream's with front_end_known_power=1 (and differ from the
    scale-free preset's once windows go linear), the header says so."""
    z = (np.sqrt(3.0) * _noise(12, 12 * W)).astype(np.complex64)  # Gaussian at power 3
    (tmp_path / "g.cf32").write_bytes(z.tobytes())
    on = run("--preset", "best-sim2", "--pfa", "1e-2", "--hop", W, "--known-power",
             tmp_path / "g.cf32")
    assert on.returncode == 0, on.stderr
    assert _all(on)[0]["settings"]["known_power"] == 1
    cfg = crpfb.Config.best("sim2", lib=lib, front_end_known_power=1)
    s = crpfb.Stream(cfg, hop=W, threshold=crpfb.threshold_lookup(cfg, 1e-2, method="auto"))
    ref = s.push(z) + s.flush()
    got = _lines(on)
    assert [g["start"] for g in got] == [w.start for w in ref]
    for g, w in zip(got, ref):
        assert g["metric"] == pytest.approx(w.metric, rel=1e-6)
    plain = crpfb.Stream(crpfb.Config.best("sim2", lib=lib), hop=W, threshold=np.inf)
    other = plain.push(z) + plain.flush()
    assert sum(abs(a.metric - b.metric) > 1e-3 * b.metric for a, b in zip(ref, other)) >= 5


@pytest.mark.parametrize("args,message", [
    (("--preset", "sim2"), "no adaptive front end"),
    (("--preset", "best-sim2", "--normalise", "energy"), "needs --normalise floor"),
    (("--preset", "best-sim2", "--no-normalise"), "needs --normalise floor")])
def test_known_power_refusals(tmp_path, run, args, message):
    (tmp_path / "g.cf32").write_bytes(_noise(13, 2 * W).tobytes())
    r = run(*args, "--known-power", tmp_path / "g.cf32")
    assert r.returncode != 0 and message in r.stderr.decode()
    assert r.stdout == b""


@pytest.mark.parametrize("value", ["-1", "33", "x", "1.5"])
def test_whiten_refused(tmp_path, run, value):
    (tmp_path / "z.cf32").write_bytes(_noise(1, 600).tobytes())
    r = run("--whiten", value, tmp_path / "z.cf32")
    assert r.returncode == 2 and b"--whiten" in r.stderr
