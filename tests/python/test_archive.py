"""crpfb.archive on a LocalCluster: splitting files into byte ranges loses no
window and counts none twice, and the table equals a plain window-by-window
loop over each whole file."""

import json
import math
import os

import numpy as np
import pytest

import crpfb
from crpfb import archive, signals
from crpfb.recordings import RecordingError, open_recording

FILTERS = 64            # small bank: the whole module runs in a few seconds
WINDOW = 512            # sim2: K * L


@pytest.fixture(scope="module")
def client(repo, lib):
    from dask.distributed import Client, LocalCluster

    # worker processes import crpfb as this process does (the checkout's
    # package and library, or the installed package)
    env = {}
    if os.environ.get("CRPFB_TEST_INSTALLED") != "1":
        env["PYTHONPATH"] = os.pathsep.join(
            [str(repo / "tools" / "python")] + os.environ.get("PYTHONPATH", "").split(os.pathsep))
    env["CRPFB_LIB"] = str(lib.path)
    os.environ.update(env)
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None, worker_dashboard_address=None)
    c = Client(cluster)
    yield c
    c.close()
    cluster.close()


def noise(rng, n, channels=1):
    return ((rng.standard_normal((n, channels)) + 1j * rng.standard_normal((n, channels)))
            / np.sqrt(2)).astype(np.complex64)


def with_chirp(rng, z, at):
    s, _ = signals.s1(rng, 1.0, -2.0)
    z[at:at + s.size, 0] += s.astype(np.complex64)
    return z


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    """A cf32 file, a two-channel ci16 SigMF recording and a 16-bit WAV file,
    each holding one chirp; lengths that leave a partial window at the end."""
    import sigmf
    import soundfile
    from sigmf import SigMFFile

    d = tmp_path_factory.mktemp("archive")
    rng = np.random.default_rng(14)
    raw = with_chirp(rng, noise(rng, 4133), 1000)
    raw.tofile(d / "a.cf32")

    two = with_chirp(rng, noise(rng, 3001, 2), 2100) * 0.2
    iq = np.clip(np.round(two.view(np.float32) * 32768), -32768, 32767).astype("<i2")
    iq.tofile(d / "b.sigmf-data")
    meta = SigMFFile(data_file=str(d / "b.sigmf-data"), global_info={
        sigmf.DATATYPE_KEY: "ci16_le", sigmf.SAMPLE_RATE_KEY: 512.0,
        sigmf.NUM_CHANNELS_KEY: 2, sigmf.VERSION_KEY: "1.2.0"})
    meta.add_capture(0, metadata={})
    meta.tofile(str(d / "b.sigmf-meta"))

    fs = 4096.0
    n = np.arange(5000)
    tone = 0.05 * np.cos(2 * np.pi * 700.0 * n / fs)
    audio = 0.1 * rng.standard_normal(n.size) + tone
    soundfile.write(str(d / "c.wav"), audio, int(fs), subtype="PCM_16")
    return [str(d / "a.cf32"), str(d / "b.sigmf-meta"), str(d / "c.wav")]


def reference_rows(path, hop, threshold, normalise, mix):
    """Window by window over the whole file, written without the archive's planner."""
    det = crpfb.Detector(crpfb.Config.sim2(filters=FILTERS))
    rec = open_recording(path, mix=mix)
    z = rec.read(0, rec.samples)
    starts = list(range(0, rec.samples - WINDOW + 1, hop))
    if starts and starts[-1] + WINDOW < rec.samples:
        starts.append(rec.samples - WINDOW)
    rows = []
    for s in starts:
        for c in range(z.shape[1]):
            w = z[s:s + WINDOW, c]
            r = det.process(w, if_curve=False)
            power = float(np.sum(np.abs(w.astype(np.complex128)) ** 2)) / WINDOW \
                if normalise == "energy" else 1.0
            m = r.metric / power
            rows.append((path, s, c, m, bool(m > threshold), r.freq.tolist()))
    return rows


def table_rows(table):
    return [(r.file, int(r.start), int(r.channel), float(r.metric), bool(r.detected),
             list(r.freq)) for r in table.itertuples()]


def check_equal(table, want):
    got = table_rows(table)
    assert [g[:3] for g in got] == [w[:3] for w in want]          # same windows, once each
    for g, w in zip(got, want):
        assert g[4] == w[4], g[:3]                                  # same decision
        assert math.isclose(g[3], w[3], rel_tol=1e-6), (g[:3], g[3], w[3])
        np.testing.assert_allclose(g[5], w[5], rtol=0, atol=1e-4)   # same track
    assert table["error"].isna().all()


@pytest.mark.parametrize("hop,cuts", [
    (128, {}),                                             # one task per file
    (128, {"a.cf32": [1, 999, 8 * 128 * 7 + 3, 4096 * 8 - 5], "b.sigmf-meta": [4 * 1023 + 1],
           "c.wav": [2, 2 * 640, 2 * 4000]}),              # bytes inside samples and windows
    (100, {"a.cf32": [8 * 100 * i + 8 * (i % 3) for i in range(1, 40, 3)],
           "b.sigmf-meta": [8 * 2 * 100 * i + 7 for i in range(1, 30)]}),  # cut before each window
])
def test_ranges_equal_whole_files(client, recordings, hop, cuts):
    mix = 700.0
    want = []
    for p in recordings:
        want += reference_rows(p, hop, math.inf, "energy", mix)
    threshold = float(np.median([w[3] for w in want]))     # decisions both ways
    want = [w[:4] + (bool(w[3] > threshold),) + w[5:] for w in want]
    full = {p: cuts.get(os.path.basename(p), []) for p in recordings}
    table = archive.detect(recordings, preset="sim2", filters=FILTERS, hop=hop,
                           threshold=threshold, normalise="energy", mix=mix, cuts=full,
                           client=client)
    check_equal(table, want)
    assert 0 < table["detected"].sum() < len(table)


def test_range_bytes_every_boundary(client, recordings):
    """range_bytes small enough that most ranges hold one window or none."""
    want = []
    for p in recordings[:2]:
        want += reference_rows(p, 128, 40.0, "none", 0.0)
    table = archive.detect(recordings[:2], preset="sim2", filters=FILTERS, hop=128,
                           threshold=40.0, normalise="none", range_bytes=333, client=client)
    check_equal(table, want)


def test_plan_covers_each_window_once():
    """For many cut sets and hops, the tasks' windows are the file's windows, once each."""
    rng = np.random.default_rng(3)

    class Rec:
        path, mix, data_offset = "x", 0.0, 44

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


def test_refused_window_in_the_middle(client, tmp_path):
    """A NaN refuses the windows that hold it; the file goes on, in every range."""
    rng = np.random.default_rng(5)
    z = noise(rng, 3000)
    z[1500, 0] = np.nan
    p = tmp_path / "nan.cf32"
    z.tofile(p)
    table = archive.detect([p], preset="sim2", filters=FILTERS, hop=128, threshold=40.0,
                           normalise="none", range_bytes=5000, client=client)
    bad = table[table["error"].notna()]
    assert set(bad["start"]) == {s for s in range(0, 3000 - WINDOW + 1, 128)
                                 if s <= 1500 < s + WINDOW}
    assert (bad["error"] == "CRPFB_E_NONFINITE_INPUT").all()
    assert bad["metric"].isna().all() and not bad["detected"].any()
    assert table["error"].isna().sum() == len(table) - len(bad) > 0


def test_parquet_round_trip(client, recordings, tmp_path):
    import pandas
    table = archive.detect(recordings[:1], preset="sim2", filters=FILTERS, threshold=40.0,
                           normalise="none", client=client)
    out = tmp_path / "t.parquet"
    archive.to_parquet(table, out)
    back = pandas.read_parquet(out)
    assert list(back.columns) == archive.COLUMNS
    assert table_rows(back) == table_rows(table)


def test_bad_arguments(recordings, tmp_path):
    with pytest.raises(ValueError, match="normalise='energy' or 'none'"):
        archive.detect(recordings, range_bytes=4096, client=object())
    with pytest.raises(ValueError, match="hop"):
        archive.settings("sim2", hop=0)
    with pytest.raises(ValueError, match="hop"):
        archive.settings("sim2", hop=513)
    with pytest.raises(ValueError, match="preset"):
        archive.settings("sim9")
    with pytest.raises(ValueError, match="normalise"):
        archive.settings("sim2", normalise="max")
    with pytest.raises(TypeError, match="no field"):
        archive.settings("sim2", filtres=3)
    with pytest.raises(crpfb.CrpfbError, match="CRPFB_E_FILTERS"):
        archive.settings("sim2", filters=0)
    with pytest.raises(ValueError, match="range_bytes"):
        archive.plan(recordings, WINDOW, 128, range_bytes=0)
    with pytest.raises(RecordingError, match="no such file"):
        archive.plan([tmp_path / "missing.cf32"], WINDOW, 128)
    odd = tmp_path / "odd.cf32"
    odd.write_bytes(b"\0" * 12)
    with pytest.raises(RecordingError, match="whole number"):
        archive.plan([odd], WINDOW, 128)
    meta = tmp_path / "bad.sigmf-meta"
    meta.write_text(json.dumps({"global": {"core:datatype": "ri8"}}))
    with pytest.raises(RecordingError, match="bad.sigmf-meta"):
        archive.plan([meta], WINDOW, 128)
