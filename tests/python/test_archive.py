"""crpfb.archive on a LocalCluster gives exactly what crpfb-detect prints file by
file, with the files split into byte ranges at awkward offsets: no window lost
or counted twice at a boundary, the same decisions, metrics and tracks."""

import json
import math
import os
import subprocess

import numpy as np
import pytest

import crpfb
from crpfb import archive, signals
from crpfb.recordings import RecordingError, open_recording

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


@pytest.fixture(scope="module")
def client(repo, lib):
    from dask.distributed import Client, LocalCluster

    # worker processes import crpfb as this process does (the checkout's
    # package and library, or the installed package)
    if os.environ.get("CRPFB_TEST_INSTALLED") != "1":
        os.environ["PYTHONPATH"] = os.pathsep.join(
            [str(repo / "tools" / "python")] + os.environ.get("PYTHONPATH", "").split(os.pathsep))
    os.environ["CRPFB_LIB"] = str(lib.path)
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
             pfa=1e-3):
    """crpfb-detect's JSON Lines for one file."""
    args = [cli, "--preset", "sim2", "--filters", str(FILTERS), "--rate", "512",
            "--normalise", normalise, "--mix", repr(mix), "--pfa", repr(pfa)]
    if hop is not None:
        args += ["--hop", str(hop)]
    if threshold is not None:
        args += ["--threshold", repr(threshold)]
    if calibrate is not None:
        args += ["--calibrate", str(calibrate)]
    r = subprocess.run(args + [path], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return [json.loads(line) for line in r.stdout.splitlines()]


def check_equal(table, want, path_of):
    """The table's rows are the CLI's objects, one for one, in order."""
    assert len(table) == len(want)
    for row, w in zip(table.itertuples(), want):
        assert (row.file, row.start, row.channel) == (path_of(w), w["start"], w["channel"])
        assert f"{row.time:.9g}" == f"{w['time']:.9g}"
        if "error" in w:
            assert row.error == w["error"]
            continue
        assert row.error is None
        assert row.detected == w["detected"], (row.file, row.start, row.channel)
        # the same numbers as printed (%.9g for the metrics, %.7g for the track)
        for key in ("metric", "psi", "noise_power", "threshold"):
            assert f"{getattr(row, key):.9g}" == f"{w[key]:.9g}", (key, row.file, row.start)
        for key in ("freq", "chirp"):
            assert [f"{v:.7g}" for v in getattr(row, key)] == [f"{v:.7g}" for v in w[key]]


def run_both(cli, client, paths, cuts=None, range_bytes=None, **opts):
    want = []
    owner = {}
    for p in paths:
        rows = cli_rows(cli, p, hop=opts.get("hop"), threshold=opts.get("threshold"),
                        normalise=opts.get("normalise", "floor"), mix=opts.get("mix", 0.0),
                        calibrate=opts.get("calibrate_windows"), pfa=opts.get("pfa", 1e-3))
        for r in rows:
            owner[id(r)] = open_recording(p).path
        want += rows
    table = archive.detect(paths, cuts=cuts, range_bytes=range_bytes, client=client,
                           **OPTIONS, **opts)
    check_equal(table, want, lambda w: owner[id(w)])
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
    table, want = run_both(cli, client, recordings[:1], calibrate_windows=150, pfa=1e-2)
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
        cuts = rng.integers(-100, rec.samples * rec.frame_bytes + 200, size=rng.integers(0, 12))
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
