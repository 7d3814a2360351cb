"""crpfb.archive on a LocalCluster gives exactly what crpfb-detect prints file by
file, with the files split into byte ranges at awkward offsets: no window lost
or counted twice at a boundary, the same decisions, metrics and tracks."""

import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys

import numpy as np
import pytest

import crpfb
from crpfb import archive, signals
from crpfb.recordings import RecordingError, mix_down, open_recording

FILTERS = 64            # small bank (the threshold table has sim2 at M = 64)
WINDOW = 512            # sim2: K * L
OPTIONS = dict(preset="sim2", filters=FILTERS, rate=512.0)


@pytest.fixture(scope="module")
def cli(repo):
    """crpfb-detect: $CRPFB_DETECT, else build/bin/crpfb-detect (make cli)."""
    path = os.environ.get("CRPFB_DETECT") or str(repo / "build" / "bin" / "crpfb-detect")
    if not os.access(path, os.X_OK):
        pytest.fail(f"crpfb-detect not found at {path} (run `make cli`, or set CRPFB_DETECT)",
                    pytrace=False)
    return path


def worker_environment(repo, lib):
    """Worker processes import crpfb as this process does (the checkout's
    package and library, or the installed package)."""
    if os.environ.get("CRPFB_TEST_INSTALLED") != "1":
        os.environ["PYTHONPATH"] = os.pathsep.join(
            [str(repo / "tools" / "python")] + os.environ.get("PYTHONPATH", "").split(os.pathsep))
    os.environ["CRPFB_LIB"] = str(lib.path)


@pytest.fixture(scope="module")
def client(repo, lib):
    from dask.distributed import Client, LocalCluster

    worker_environment(repo, lib)
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def noise(rng, n, channels=1):
    return ((rng.standard_normal((n, channels)) + 1j * rng.standard_normal((n, channels)))
            / np.sqrt(2)).astype(np.complex64)


def with_chirp(rng, z, at, snr_db=-2.0):
    s, _ = signals.s1(rng, 1.0, snr_db)
    z[at:at + s.size, 0] += s.astype(np.complex64)
    return z


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    """A cf32 file, a two-channel ci16 SigMF recording and a two-channel
    16-bit WAV file at 4096 Hz; chirps in the first two, a noise level that
    drifts in the second; lengths that leave a partial window at the end."""
    import sigmf
    import soundfile
    from sigmf import SigMFFile

    d = tmp_path_factory.mktemp("archive")
    rng = np.random.default_rng(14)
    raw = with_chirp(rng, noise(rng, 4133), 1000)
    raw.tofile(d / "a.cf32")

    two = (with_chirp(rng, noise(rng, 3001, 2), 2100)
           * np.linspace(0.1, 0.3, 3001)[:, None]).astype(np.complex64)
    iq = np.clip(np.round(two.view(np.float32) * 32768), -32768, 32767).astype("<i2")
    iq.tofile(d / "b.sigmf-data")
    meta = SigMFFile(data_file=str(d / "b.sigmf-data"), global_info={
        sigmf.DATATYPE_KEY: "ci16_le", sigmf.SAMPLE_RATE_KEY: 512.0,
        sigmf.NUM_CHANNELS_KEY: 2, sigmf.VERSION_KEY: "1.2.0"})
    meta.add_capture(0, metadata={})
    meta.tofile(str(d / "b.sigmf-meta"))

    fs = 4096
    n = np.arange(2900)
    audio = 0.1 * rng.standard_normal((n.size, 2))
    audio[:, 0] += 0.05 * np.cos(2 * np.pi * 700.0 * n / fs)
    soundfile.write(str(d / "c.wav"), audio, fs, subtype="PCM_16")
    return [str(d / "a.cf32"), str(d / "b.sigmf-meta"), str(d / "c.wav")]


def cli_rows(cli, path, hop=None, threshold=None, normalise="floor", mix=0.0, calibrate=None,
             pfa=1e-3, preset="sim2", events=None):
    """crpfb-detect's JSON Lines for one file (its event lines appended to
    events when given)."""
    args = [cli, "--preset", preset, "--filters", str(FILTERS), "--rate", "512",
            "--normalise", normalise, "--mix", repr(mix), "--pfa", repr(pfa)]
    if hop is not None:
        args += ["--hop", str(hop)]
    if threshold is not None:
        args += ["--threshold", repr(threshold)]
    if calibrate is not None:
        args += ["--calibrate", str(calibrate)]
    r = subprocess.run(args + [path], capture_output=True, text=True, timeout=120)
    lines = [json.loads(line) for line in r.stdout.splitlines()]
    # the window lines, each with the header's map from the detector's Hz to the
    # input's own (the CLI prints the latter; the table holds the former)
    assert lines and lines[0]["type"] == "header", r.stderr
    head = lines[0]
    frame = dict(scale=head["sample_rate"] / head["settings"]["rate"],
                 mix=head["settings"]["mix"], center=head["center_frequency"])
    rows = [dict(row, frame=frame) for row in lines if row["type"] == "window"]
    if events is not None:
        events += sorted((e for e in lines if e["type"] == "event"),
                         key=lambda e: (e["start"], e["channel"]))
    # exit 3: every window written, some refused (their lines carry "error")
    refused = any("error" in row for row in rows)
    assert r.returncode == (3 if refused else 0), r.stderr
    return rows


def check_equal(table, want, path_of):
    """The table's rows are the CLI's objects, one for one, in order."""
    assert len(table) == len(want)
    for row, w in zip(table.itertuples(), want):
        assert (row.file, row.start, row.channel) == (path_of(w), w["start"], w["channel"])
        assert f"{row.time:.12g}" == f"{w['time']:.12g}"
        if "error" in w:
            assert row.error == w["error"]
            continue
        assert row.error is None
        assert row.detected == w["detected"], (row.file, row.start, row.channel)
        # the same numbers as printed (%.9g for the metrics, %.7g for the chirps; the
        # frequencies %.12g in the input's frame, mapped there as the CLI does)
        for key in ("metric", "psi", "noise_power", "threshold"):
            assert f"{getattr(row, key):.9g}" == f"{w[key]:.9g}", (key, row.file, row.start)
        fr = w["frame"]
        assert [f"{float(v) * fr['scale'] + fr['mix'] + fr['center']:.12g}" for v in row.freq] \
            == [f"{v:.12g}" for v in w["freq"]]
        assert [f"{v:.7g}" for v in row.chirp] == [f"{v:.7g}" for v in w["chirp"]]


def cli_all(cli, paths, events=None, **opts):
    """crpfb-detect's objects for every file, in order, and the file of each
    (the event lines, with their "file", appended to events when given)."""
    want = []
    owner = {}
    for p in paths:
        mine = [] if events is not None else None
        rows = cli_rows(cli, p, hop=opts.get("hop"), threshold=opts.get("threshold"),
                        normalise=opts.get("normalise", "floor"), mix=opts.get("mix", 0.0),
                        calibrate=opts.get("calibrate_windows"), pfa=opts.get("pfa", 1e-3),
                        preset=opts.get("preset", "sim2"), events=mine)
        if events is not None:
            events += [dict(e, file=open_recording(p).path) for e in mine]
        for r in rows:
            owner[id(r)] = open_recording(p).path
        want += rows
    return want, lambda w: owner[id(w)]


def check_events(got, want):
    """The archive's events are crpfb-detect's event lines, one for one, in
    order (file, start, channel), with the numbers as printed."""
    assert len(got) == len(want)
    for g, w in zip(got, want):
        assert g["type"] == "event"
        for key in ("file", "channel", "start", "end", "windows", "peak_start"):
            assert g[key] == w[key], (key, g["file"], g["start"])
        for key in ("time_start", "time_end", "freq_low", "freq_high"):
            assert f"{g[key]:.12g}" == f"{w[key]:.12g}", (key, g["file"], g["start"])
        assert f"{g['peak_metric']:.9g}" == f"{w['peak_metric']:.9g}"
        assert [[f"{t:.12g}", f"{f:.12g}"] for t, f in g["track"]] == \
            [[f"{t:.12g}", f"{f:.12g}"] for t, f in w["track"]]


def run_both(cli, client, paths, cuts=None, range_bytes=None, **opts):
    events = []
    want, path_of = cli_all(cli, paths, events=events, **opts)
    table = archive.detect(paths, cuts=cuts, range_bytes=range_bytes, client=client,
                           **{**OPTIONS, **opts})
    check_equal(table, want, path_of)
    assert table.attrs["failures"] == []
    check_events(table.attrs["events"], events)
    return table, want


def median_threshold(cli, paths, **opts):
    """A threshold that splits the windows' metrics in two (decisions both ways)."""
    m = [r["metric"] for p in paths for r in cli_rows(cli, p, threshold=math.inf, **opts)
         if "metric" in r]
    return float(np.median(m))


@pytest.mark.parametrize("hop,cuts", [
    (128, {}),                                                  # one task per file
    (128, {"a.cf32": [1, 999, 8 * 128 * 7 + 3, 4096 * 8 - 5], "b.sigmf-meta": [4 * 1023 + 1],
           "c.wav": [2, 4 * 640, 4 * 2000 + 3]}),               # inside samples and windows
    (100, {"a.cf32": [8 * 100 * i + 8 * (i % 3) for i in range(1, 40, 3)],
           "b.sigmf-meta": [8 * 100 * i - 1 for i in range(1, 30)]}),  # a byte before a window
])
def test_ranges_equal_cli(cli, client, recordings, hop, cuts):
    opts = dict(hop=hop, normalise="energy", mix=100.0)
    threshold = median_threshold(cli, recordings, **opts)
    full = {p: cuts.get(os.path.basename(p), []) for p in recordings}
    table, _ = run_both(cli, client, recordings, cuts=full, threshold=threshold, **opts)
    assert 0 < table["detected"].sum() < len(table)
    assert table["error"].isna().all()


def test_range_bytes_at_every_window_equal_cli(cli, client, recordings):
    """range_bytes small enough that most ranges hold one window or none."""
    run_both(cli, client, recordings, range_bytes=333, hop=128, threshold=20.0,
             normalise="none")


def test_files_with_running_floor_equal_cli(cli, client, recordings):
    """The default normalisation, one task per file, the table's threshold."""
    table, want = run_both(cli, client, recordings)
    assert f"{table['threshold'].iloc[0]:.9g}" == f"{want[0]['threshold']:.9g}"


def test_calibrated_threshold_equals_cli(cli, client, recordings):
    """Both make crpfb_calibrate's call (the tail threshold of windows 0..N-1)."""
    import subprocess
    if "GEV fit" in subprocess.run([cli, "--help"], capture_output=True, text=True).stdout:
        pytest.xfail("this crpfb-detect still calibrates by a GEV fit (its --help says so)")
    table, want = run_both(cli, client, recordings[:1], calibrate_windows=200, pfa=1e-2)
    assert math.isfinite(want[0]["threshold"])


def test_refused_windows_in_the_middle_equal_cli(cli, client, tmp_path):
    """A NaN refuses the windows that hold it; the file goes on, in every range."""
    rng = np.random.default_rng(5)
    z = noise(rng, 3000)
    z[1500, 0] = np.nan
    p = tmp_path / "nan.cf32"
    z.tofile(p)
    table, _ = run_both(cli, client, [str(p)], range_bytes=5000, hop=128, threshold=20.0,
                        normalise="none")
    bad = table[table["error"].notna()]
    assert set(bad["start"]) == {s for s in range(0, 3000 - WINDOW + 1, 128)
                                 if s <= 1500 < s + WINDOW}
    assert (bad["error"] == "CRPFB_E_NONFINITE_INPUT").all()
    assert bad["metric"].isna().all() and not bad["detected"].any()
    assert table["error"].isna().sum() == len(table) - len(bad) > 0


def test_windows_equal_a_plain_loop(client, recordings):
    """Independently of crpfb-detect: Psi of every window by crpfb_process on the
    samples read whole (no normalisation, no mixing)."""
    det = crpfb.Detector(crpfb.Config.sim2(filters=FILTERS))
    want = []
    for p in recordings:
        rec = open_recording(p)
        z = rec.read(0, rec.samples)
        starts = list(range(0, rec.samples - WINDOW + 1, 96))
        if starts[-1] + WINDOW < rec.samples:
            starts.append(rec.samples - WINDOW)
        for s in starts:
            for c in range(rec.channels):
                want.append((rec.path, s, c, det.process(z[s:s + WINDOW, c]).metric))
    table = archive.detect(recordings, hop=96, threshold=math.inf, normalise="none",
                           range_bytes=1000, client=client, **OPTIONS)
    assert [(r.file, r.start, r.channel, r.psi) for r in table.itertuples()] == want
    assert (table["metric"] == table["psi"]).all() and not table["detected"].any()


def test_plan_covers_each_window_once():
    """For many cut sets and hops, the tasks' windows are the file's windows, once each."""
    rng = np.random.default_rng(3)

    class Rec:
        path, data_offset = "x", 44

    for _ in range(300):
        rec = Rec()
        rec.samples = int(rng.integers(0, 5000))
        rec.frame_bytes = int(rng.choice([4, 8, 16]))
        window = int(rng.integers(1, 700))
        hop = int(rng.integers(1, window + 1))
        cuts = rng.integers(0, rec.samples * rec.frame_bytes + 200, size=rng.integers(0, 12))
        tasks = archive.plan_file(rec, window, hop, cuts.tolist())
        got = []
        for t in tasks:
            got += [j * hop for j in range(t.first, t.stop)]
        if tasks and tasks[-1].tail:
            got.append(rec.samples - window)
        want = list(range(0, rec.samples - window + 1, hop))
        if want and want[-1] + window < rec.samples:
            want.append(rec.samples - window)
        assert got == want
        assert sum(t.tail for t in tasks) <= 1 and all(not t.tail for t in tasks[:-1])


def test_parquet_round_trip(client, recordings, tmp_path):
    import pandas

    table = archive.detect(recordings[1:2], threshold=40.0, normalise="none", client=client,
                           **OPTIONS)
    out = tmp_path / "t.parquet"
    archive.to_parquet(table, out)
    back = pandas.read_parquet(out)
    assert list(back.columns) == archive.COLUMNS
    for a, b in zip(back.itertuples(), table.itertuples()):
        assert a[1:9] == b[1:9] and list(a.freq) == b.freq and list(a.chirp) == b.chirp


def test_bad_arguments(recordings, tmp_path):
    """Each bad argument or file is refused before any task runs (client unused)."""
    nobody = object()
    with pytest.raises(ValueError, match="normalise='energy' or 'none'"):
        archive.detect(recordings, range_bytes=4096, client=nobody, **OPTIONS)
    with pytest.raises(RecordingError, match="give rate=512"):
        archive.detect(recordings[2:], preset="sim2", filters=FILTERS, client=nobody)
    with pytest.raises(RecordingError, match="channel 2: the file has 2"):
        archive.detect(recordings[1:], channel=2, client=nobody, **OPTIONS)
    short = tmp_path / "short.cf32"
    noise(np.random.default_rng(0), 100).tofile(short)
    with pytest.raises(RecordingError, match="fewer than one window"):
        archive.detect([short], client=nobody, **OPTIONS)
    with pytest.raises(RecordingError, match="no such file"):
        archive.detect([tmp_path / "missing.cf32"], client=nobody, **OPTIONS)
    (tmp_path / "x.dat").write_bytes(b"\0" * 8192)
    with pytest.raises(RecordingError, match="cannot tell the format"):
        archive.detect([tmp_path / "x.dat"], client=nobody, **OPTIONS)
    odd = tmp_path / "odd.cf32"
    odd.write_bytes(b"\0" * 12)
    with pytest.raises(RecordingError, match="truncated"):
        archive.detect([odd], client=nobody, **OPTIONS)
    meta = tmp_path / "bad.sigmf-meta"
    meta.write_text(json.dumps({"global": {"core:datatype": "ri8"}}))
    with pytest.raises(RecordingError, match="bad.sigmf-meta"):
        archive.detect([meta], client=nobody, **OPTIONS)
    for kw, match in [(dict(hop=0), "hop"), (dict(hop=513), "hop"), (dict(preset="sim9"), "preset"),
                      (dict(normalise="max"), "normalise"), (dict(filtres=3), "no field"),
                      (dict(pfa=1.5), "pfa"), (dict(rate=-1), "rate"), (dict(mix=math.inf), "mix"),
                      (dict(threshold=math.nan), "NaN"), (dict(calibrate_windows=10), "100")]:
        with pytest.raises((ValueError, TypeError), match=match):
            archive.settings(**{"preset": "sim2", **kw})
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_FILTERS"):
        archive.settings("sim2", filters=0)
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_NO_TABLE_ENTRY"):
        archive.settings("sim2", filters=77)
    with pytest.raises(ValueError, match="range_bytes"):
        archive.plan([open_recording(recordings[0])], WINDOW, 128, range_bytes=0)


def test_parts_on_the_workers_equal_the_table(client, recordings, tmp_path):
    """detect_to_parquet: each task writes its part; read back, the parts are the table."""
    import pandas

    kw = dict(hop=128, threshold=20.0, normalise="energy", range_bytes=2000, **OPTIONS)
    table = archive.detect(recordings, client=client, **kw)
    parts = archive.detect_to_parquet(recordings, tmp_path / "out", client=client, **kw)
    assert parts == sorted(parts) and len(parts) > len(recordings)
    back = pandas.concat([pandas.read_parquet(p) for p in parts], ignore_index=True)
    assert len(back) == len(table)
    for a, b in zip(back.itertuples(), table.itertuples()):
        assert a[1:9] == b[1:9] and list(a.freq) == b.freq and list(a.chirp) == b.chirp


# -- presets by crpfb-detect's names ------------------------------------------------
def test_beyond_preset_equals_cli(cli, client, recordings):
    """preset="beyond" is crpfb-detect --preset beyond (the table has no entry:
    the threshold is given), in byte ranges."""
    opts = dict(preset="beyond", hop=128, normalise="energy")
    threshold = median_threshold(cli, recordings, **opts)
    table, _ = run_both(cli, client, recordings, range_bytes=3000, threshold=threshold, **opts)
    assert 0 < table["detected"].sum() < len(table)
    sim2, _ = cli_all(cli, recordings[:1], threshold=threshold, hop=128, normalise="energy")
    assert [r["metric"] for r in sim2] != list(table["metric"][:len(sim2)])
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_NO_TABLE_ENTRY"):
        archive.settings("beyond", filters=FILTERS)
    for bad in ("beyond_paper", "SIM2", "", None, 2, "best-sim4", "best-"):
        with pytest.raises(ValueError, match="preset must be one of sim1, sim2, sim3, best, "):
            archive.settings(bad)


def test_best_preset_reads_audio_as_real(cli, client, recordings):
    """best-sim2 (the adaptive front end): crpfb-detect and the archive both
    tell it that the audio file's samples are real (front_end_real_input) and
    the complex files' not, so their tables agree; and the audio's first
    window is what a Detector told so computes, not what one read as circular
    noise does (there the shape would be 0.5 in every window)."""
    opts = dict(preset="best-sim2", hop=128, normalise="none", mix=100.0, threshold=1e6)
    table, want = run_both(cli, client, recordings, **opts)
    wav = [p for p in recordings if p.endswith(".wav")][0]
    rec = open_recording(wav)
    z = mix_down(rec.read(0, 512)[:, 0], 0, 100.0 / rec.sample_rate)
    first = [w for w in want if w["channel"] == 0 and w["start"] == 0
             and w["frame"]["scale"] == rec.sample_rate / 512][0]
    told = crpfb.Detector(crpfb.Config.best("sim2", filters=FILTERS, front_end_real_input=1),
                          threshold=np.inf).process(z, if_curve=False)
    circ = crpfb.Detector(crpfb.Config.best("sim2", filters=FILTERS),
                          threshold=np.inf).process(z, if_curve=False)
    assert told.metric == pytest.approx(first["metric"], rel=1e-6)
    assert circ.front_end_shape == 0.5 and told.front_end_shape > 0.5
    assert circ.metric != pytest.approx(first["metric"], rel=1e-3)


# -- the integer rule ------------------------------------------------------------------
BAD_INTS = [2**32 + 1, 2**64 + 1, -1, 1.5, True]


def refused(value, name, fn, *args, **kw):
    """fn refuses value with TypeError (not an integer) or ValueError (out of
    range) naming the parameter and its range."""
    kind = TypeError if isinstance(value, (bool, float)) else ValueError
    with pytest.raises(kind, match=rf"{name}\b.* -?\d+ \.\. \d+"):
        fn(*args, **kw)


@pytest.mark.parametrize("value", BAD_INTS)
@pytest.mark.parametrize("name", ["hop", "channel", "threads", "filters", "calibrate_windows",
                                  "workers"])
def test_integer_options_refused(recordings, name, value):
    nobody = object()
    kw = {**OPTIONS, "threshold": 20.0, name: value}
    if name == "calibrate_windows":
        kw.pop("threshold")
    refused(value, name, archive.detect, recordings, client=nobody, **kw)
    refused(value, name, archive.detect_to_parquet, recordings, "/nonexistent/out",
            client=nobody, **kw)
    if name != "workers":
        refused(value, name, archive.settings, **kw)


@pytest.mark.parametrize("value", BAD_INTS)
@pytest.mark.parametrize("name", ["seed", "particles", "blocks"])
def test_integer_config_fields_refused(name, value):
    """crpfb_config fields given to the archive: the binding's check (not cut to the C type)."""
    kind = TypeError if isinstance(value, (bool, float)) else ValueError
    if value == 2**32 + 1 and name == "seed":   # a 64-bit field
        assert archive.settings(**OPTIONS, threshold=20.0, seed=value)["config"]["seed"] == value
        return
    with pytest.raises(kind, match=rf"^{name}\b"):
        archive.settings(**OPTIONS, threshold=20.0, **{name: value})


@pytest.mark.parametrize("value", BAD_INTS)
def test_integer_arguments_refused(recordings, value):
    nobody = object()
    kw = dict(OPTIONS, threshold=20.0, normalise="energy", client=nobody)
    rec = open_recording(recordings[0])
    if value != 2**32 + 1:      # a byte count or offset of 4 GB is one
        refused(value, "range_bytes", archive.detect, recordings, range_bytes=value, **kw)
        refused(value, "cuts", archive.detect, recordings, cuts={recordings[0]: [value]}, **kw)
        refused(value, "range_bytes", archive.plan, [rec], WINDOW, 128, range_bytes=value)
        refused(value, "cuts", archive.plan_file, rec, WINDOW, 128, [value])
        refused(value, "samples", archive.window_starts, value, WINDOW, 128)
    else:
        # beyond the file: one task for the file, as without cuts
        assert archive.plan([rec], WINDOW, 128, range_bytes=value) == \
            archive.plan_file(rec, WINDOW, 128) == archive.plan_file(rec, WINDOW, 128, [value])
        assert archive.window_starts(value, WINDOW, 128) == ((value - WINDOW) // 128 + 1,
                                                             value - WINDOW)
        assert archive.window_starts(5000, value, 1) == (0, None)
    if value != 2**32 + 1:
        refused(value, "window", archive.window_starts, 5000, value, 1)
    refused(value, "hop", archive.window_starts, 5000, WINDOW, value)
    refused(value, "hop", archive.plan_file, rec, WINDOW, value)
    refused(value, "windows", archive.calibrate, crpfb.Config.sim2(filters=FILTERS),
            value)
    refused(value, "start", rec.read, value, rec.samples)
    refused(value, "stop", rec.read, 0, value)


def test_integers_at_their_bounds(recordings):
    """The ends of each range are taken: numpy integers too."""
    spec = archive.settings(**OPTIONS, hop=np.int64(WINDOW), channel=np.uint32(65535),
                            threads=crpfb.library().max_threads, threshold=20.0)
    assert (spec["hop"], spec["channel"], type(spec["hop"])) == (WINDOW, 65535, int)
    assert archive.settings(**OPTIONS, hop=1, threads=1, threshold=20.0)["hop"] == 1
    with pytest.raises(ValueError, match="threads = 5 is outside 1 .. 4|threads = 2 is outside"):
        archive.settings(**OPTIONS, threads=crpfb.library().max_threads + 1, threshold=20.0)
    assert archive.window_starts(0, 1, 1) == (0, None)


# -- faults ----------------------------------------------------------------------------
def kill_once(marker):
    """In a worker: run_task kills its own process on the first task past
    the start of b.sigmf-meta, once (the marker tells the task run again)."""
    import crpfb.archive as a

    run = a.__dict__.setdefault("_run_task", a.run_task)

    def dying(task, spec):
        if task.path.endswith("b.sigmf-meta") and task.first > 0 and not os.path.exists(marker):
            open(marker, "w").close()
            os.kill(os.getpid(), signal.SIGKILL)
        return run(task, spec)

    a.run_task = dying
    return os.getpid()


def unpatch():
    import crpfb.archive as a

    a.run_task = a.__dict__.pop("_run_task", a.run_task)


@pytest.mark.parametrize("workers", [1, 2])
def test_worker_killed_in_a_run_equals_cli(cli, repo, lib, client, recordings, tmp_path,
                                           workers):
    """A worker process dies in the middle of a run (SIGKILL from its own
    task); the scheduler runs its tasks again, on its replacement (one
    worker) or the other worker (two), and the table is still crpfb-detect's,
    every window once."""
    import contextlib

    import cloudpickle
    from dask.distributed import Client, LocalCluster

    opts = dict(hop=128, threshold=20.0, normalise="energy")
    want, path_of = cli_all(cli, recordings, **opts)
    marker = str(tmp_path / "killed")
    with contextlib.ExitStack() as stack:
        c = client
        if workers == 1:
            cluster = stack.enter_context(LocalCluster(n_workers=1, threads_per_worker=1,
                                                       processes=True, dashboard_address=":0"))
            c = stack.enter_context(Client(cluster))
        # the functions travel by value (workers cannot import this module)
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
        try:
            before = set(c.run(kill_once, marker).values())
            table = archive.detect(recordings, range_bytes=1500, client=c, **OPTIONS, **opts)
            after = set(c.run(os.getpid).values())
            c.run(unpatch)
        finally:
            cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
    assert os.path.exists(marker) and before - after      # a worker did die
    keys = list(zip(table["file"], table["start"], table["channel"]))
    assert len(keys) == len(set(keys))
    check_equal(table, want, path_of)


def copies(recordings, d):
    """The recordings copied into d (SigMF with its data), in the same order."""
    d.mkdir()
    out = []
    for p in recordings:
        src = open_recording(p)
        for f in {src.path, src.data_path}:
            shutil.copy(f, d / os.path.basename(f))
        out.append(str(d / os.path.basename(p)))
    return out


def truncate(path):
    with open(path, "r+b") as f:
        f.truncate(1000)


def as_directory(path):
    os.remove(path)
    os.mkdir(path)


@pytest.mark.parametrize("which,damage", [(0, truncate), (1, os.remove), (2, as_directory),
                                          (2, truncate), (0, os.remove), (1, as_directory)])
def test_file_broken_after_planning(cli, client, recordings, tmp_path, monkeypatch, which,
                                    damage):
    """A file deleted, truncated or replaced by a directory after the run was
    planned: a RecordingError naming it; with on_error="skip" every other
    file's rows as crpfb-detect prints them and the file in the failures."""
    paths = copies(recordings, tmp_path / "rec")
    opts = dict(OPTIONS, hop=128, threshold=20.0, normalise="energy", range_bytes=3000)
    want, path_of = cli_all(cli, [p for i, p in enumerate(paths) if i != which], **opts)
    bad = open_recording(paths[which])
    kept = tmp_path / "kept"
    shutil.copy(bad.data_path, kept)
    plan = archive._prepare
    planned = []

    def plan_then_break(*args):
        out = plan(*args)
        planned.append(len(out[1]))
        if os.path.isdir(bad.data_path):
            os.rmdir(bad.data_path)
        shutil.copy(kept, bad.data_path)
        damage(bad.data_path)
        return out

    monkeypatch.setattr(archive, "_prepare", plan_then_break)
    with pytest.raises(RecordingError, match=re.escape(bad.data_path)):
        archive.detect(paths, client=client, **opts)
    # with a file missing when planned, after it: the failures in the order given
    missing = str(tmp_path / "rec" / "missing.cf32")
    table = archive.detect(paths + [missing], client=client, on_error="skip", **opts)
    assert planned[-1] > len(paths)                    # the bad file's ranges were planned
    check_equal(table, want, path_of)
    failure, gone = table.attrs["failures"]
    assert failure.file == bad.path and bad.data_path in failure.error
    assert gone == archive.Failure(missing, f"{missing}: no such file")
    # the parts of the bad file are left out as well
    parts = archive.detect_to_parquet(paths + [missing], tmp_path / "out", client=client,
                                      on_error="skip", **opts)
    assert [f.file for f in parts.failures] == [bad.path, missing]
    import pandas
    back = pandas.concat([pandas.read_parquet(p) for p in parts], ignore_index=True)
    assert list(back["start"]) == list(table["start"]) and bad.path not in set(back["file"])
    assert sorted(os.listdir(tmp_path / "out")) == sorted(os.path.basename(p) for p in parts)


def test_skip_at_planning(client, recordings, tmp_path):
    """Files refused when the run is planned are skipped in the same way."""
    missing = str(tmp_path / "missing.cf32")
    short = tmp_path / "short.cf32"
    noise(np.random.default_rng(0), 100).tofile(short)
    kw = dict(OPTIONS, threshold=20.0, normalise="none", client=client)
    table = archive.detect([missing, recordings[0], str(short)], on_error="skip", **kw)
    alone = archive.detect(recordings[:1], **kw)
    assert table.drop(columns=["freq", "chirp"]).equals(alone.drop(columns=["freq", "chirp"]))
    assert [f.file for f in table.attrs["failures"]] == [missing, str(short)]
    assert "no such file" in table.attrs["failures"][0].error
    assert "fewer than one window" in table.attrs["failures"][1].error
    empty = archive.detect([missing], on_error="skip", **kw)
    assert len(empty) == 0 and list(empty.columns) == archive.COLUMNS
    with pytest.raises(ValueError, match="on_error"):
        archive.detect(recordings, on_error="ignore", **kw)
    with pytest.raises(TypeError, match="list of paths"):
        archive.detect(recordings[0], **kw)


# -- the sample rate of a SigMF file ---------------------------------------------------
@pytest.mark.parametrize("text", ["0", "-512", "1e999", "Infinity", "NaN", '"512"', "null",
                                  "true", "[512]"])
def test_bad_sigmf_rate_refused(cli, tmp_path, text):
    """A core:sample_rate that is not a positive finite number: refused by the
    archive (before any task) as by crpfb-detect, the message naming the
    file and the value."""
    noise(np.random.default_rng(1), 2000).tofile(tmp_path / "r.sigmf-data")
    meta = tmp_path / "r.sigmf-meta"
    meta.write_text('{"global": {"core:datatype": "cf32_le", "core:version": "1.2.0", '
                    f'"core:sample_rate": {text}}}, "captures": [], "annotations": []}}')
    shown = {"1e999": "Infinity"}.get(text, text)
    with pytest.raises(RecordingError, match=re.escape(f"{meta}: core:sample_rate is {shown},")):
        archive.detect([meta], client=object(), **OPTIONS, threshold=20.0)
    if text != "1e999":
        r = subprocess.run([cli, "--filters", str(FILTERS), "--rate", "512", "--threshold", "20",
                            str(meta)], capture_output=True, text=True, timeout=60)
        assert r.returncode == 1 and str(meta) in r.stderr


def test_known_power_is_the_callers_choice():
    """The tools keep the best preset scale-free (front_end_known_power 0, its
    scale-free entry); a caller who asks for the known power gets the same
    entry (its linear windows mapped onto it), and the stream tells it the
    floor."""
    def lookup(cfg):
        return crpfb.threshold_lookup(cfg, 1e-3, method="auto")
    plain = archive.settings("best-sim2")
    known = archive.settings("best-sim2", front_end_known_power=1)
    assert plain["config"]["front_end_known_power"] == 0
    assert known["config"]["front_end_known_power"] == 1
    assert plain["threshold"] == pytest.approx(lookup(crpfb.Config.best("sim2")), rel=1e-7)
    assert known["threshold"] == pytest.approx(
        lookup(crpfb.Config.best("sim2", front_end_known_power=1)), rel=1e-7)
    assert known["threshold"] == plain["threshold"]
