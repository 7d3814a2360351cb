"""crpfb.calibrate (crpfb_calibrate) against independent references: the
metrics are Detector.metric of crpfb.noise windows, and the threshold is
numpy's own reading of crpfb_threshold_tail (src/stats/threshold.c) on them."""

import io
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import crpfb
from crpfb import archive, calibration, noise

SEED = 0x5EEDC0DE
FILTERS = 64


def tail_reference(metrics, pfa, frac=0.05):
    """crpfb_threshold_tail in numpy: u = x_(n-k), k = floor(n frac), V = u +
    mean excess over u x (ln(k/n) - ln pfa); the empirical order statistic
    for pfa >= k / n."""
    x = np.sort(np.asarray(metrics, dtype=np.float64))
    n = x.size
    k = int(n * frac)
    share = k / n
    if pfa >= share:
        return x[n - int(math.floor(n * pfa)) - 1]
    u = x[n - k - 1]
    return u + np.mean(x[n - k:] - u) * (math.log(share) - math.log(pfa))


@pytest.fixture(scope="module")
def cfg(lib):
    return crpfb.Config.sim2(lib=lib, filters=FILTERS)


@pytest.mark.parametrize("shape,windows,pfa", [(1.0, 400, 1e-3), (0.5, 300, 1e-2),
                                               (1.0, 240, 1e-6), (1.0, 200, 0.1)])
def test_threshold_and_metrics_match_references(lib, cfg, shape, windows, pfa):
    thr, psi = crpfb.calibrate(cfg, windows, pfa, noise_shape=shape, return_metrics=True)
    det = crpfb.Detector(cfg, threshold=math.inf)
    W = det.window_length
    want = np.array([det.metric(noise.cgg(SEED, w, shape, W, lib=lib)) for w in range(windows)],
                    dtype=lib.dtype)
    np.testing.assert_array_equal(psi, want)
    ref = tail_reference(want, pfa)
    assert thr == pytest.approx(float(ref), rel=2e-7)
    assert thr == float(lib.dtype(thr))            # a crpfb_real, as C gives it
    assert thr > np.max(want) if pfa * windows < 1 else True


def test_detector_or_config_give_the_same_bits(lib, cfg):
    det = crpfb.Detector(cfg, threshold=3.0, threads=2)
    z = noise.gaussian(9, 0, det.window_length, lib=lib)
    before = det.process(z).metric
    a = crpfb.calibrate(cfg, 220, 1e-3)
    b = crpfb.calibrate(det, 220, 1e-3)
    assert a == b
    assert det.threshold == 3.0                    # the Detector's own threshold is kept
    assert det.process(z).metric == before         # and it still works


def test_archive_calibrates_with_the_same_call(lib, cfg):
    assert archive.calibrate(cfg, 260, 1e-3, quiet=True) == crpfb.calibrate(cfg, 260, 1e-3)
    s = archive.settings("sim2", filters=FILTERS, calibrate_windows=260, pfa=1e-3)
    assert s["threshold"] == crpfb.calibrate(cfg, 260, 1e-3)


@pytest.mark.parametrize("args,kw,error,match", [
    ((100, 1e-3), {}, ValueError, r"windows = 100"),
    ((300, 1.5), {}, ValueError, r"pfa = 1\.5"),
    ((300, 0.0), {}, ValueError, r"pfa = 0\.0"),
    ((300, "x"), {}, TypeError, r"pfa"),
    ((300, 1e-3), {"noise_shape": 20.0}, ValueError, r"noise_shape = 20\.0"),
    ((300, 1e-3), {"noise_shape": True}, TypeError, r"noise_shape"),
    ((0, 1e-3), {}, ValueError, r"windows = 0"),
    ((2.0, 1e-3), {}, TypeError, r"windows"),
])
def test_bad_arguments_name_the_value(cfg, args, kw, error, match):
    with pytest.raises(error, match=match):
        crpfb.calibrate(cfg, *args, **kw)


def test_not_a_detector_is_named(cfg):
    with pytest.raises(TypeError, match=r"detector_or_config .* str 'sim2'"):
        crpfb.calibrate("sim2", 300, 1e-3)


def test_empirical_too_few_is_named(cfg):
    # pfa >= 5 %: the empirical order statistic, which needs windows * pfa >= 1
    with pytest.raises(ValueError, match=r"windows = 5 .*pfa = 0\.1"):
        crpfb.calibrate(cfg, 5, 0.1)


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_progress_only_on_a_terminal(cfg, monkeypatch):
    pytest.importorskip("tqdm")
    monkeypatch.setattr(sys, "stderr", io.StringIO())
    crpfb.calibrate(cfg, 200, 1e-2)
    assert sys.stderr.getvalue() == ""             # not a terminal: no bar
    tty = _Tty()
    monkeypatch.setattr(sys, "stderr", tty)
    crpfb.calibrate(cfg, 200, 1e-2, quiet=True)
    assert tty.getvalue() == ""                    # quiet
    crpfb.calibrate(cfg, 200, 1e-2)
    text = tty.getvalue()
    assert "200/200" in text and "calibration windows" in text


def test_cli_calibrate_agrees_bit_for_bit(lib, cfg, tmp_path):
    """crpfb-detect --calibrate N makes the same call (windows 0..N-1, seed
    0x5eedc0de, the tail threshold)."""
    cli = os.environ.get("CRPFB_DETECT") or str(Path(__file__).resolve().parents[2]
                                                / "build" / "bin" / "crpfb-detect")
    if not Path(cli).is_file():
        pytest.skip(f"no crpfb-detect at {cli}")
    det = crpfb.Detector(cfg, threshold=math.inf)
    path = tmp_path / "z.cf32"
    noise.gaussian(3, 0, det.window_length, lib=lib).astype(np.complex64).tofile(path)
    out = subprocess.run([cli, "--preset", "sim2", "--filters", str(FILTERS), "--calibrate",
                          "300", "--pfa", "1e-3", str(path)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    rows = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
    got = next(r["threshold"] for r in rows if "threshold" in r and "metric" in r)
    helptext = subprocess.run([cli, "--help"], capture_output=True, text=True).stdout
    if "GEV fit" in helptext and f"{got:.9g}" != f"{crpfb.calibrate(cfg, 300, 1e-3):.9g}":
        pytest.xfail("this crpfb-detect still calibrates by a GEV fit (its --help says so)")
    assert f"{got:.9g}" == f"{crpfb.calibrate(cfg, 300, 1e-3):.9g}"


def test_archive_run_shows_its_tasks_on_a_terminal(lib, tmp_path, monkeypatch):
    """The archive run's bar counts its tasks to their total (on a terminal)."""
    pytest.importorskip("tqdm")
    distributed = pytest.importorskip("dask.distributed")
    cfg = crpfb.Config.sim2(lib=lib, filters=FILTERS)
    W = cfg.window_length
    path = tmp_path / "a.cf32"
    noise.gaussian(5, 0, 6 * W, lib=lib).astype(np.complex64).tofile(path)
    tty = _Tty()
    monkeypatch.setattr(sys, "stderr", tty)
    with distributed.Client(processes=False, n_workers=1, threads_per_worker=1,
                            dashboard_address=":0") as client:
        table = archive.detect([path], filters=FILTERS, threshold=50.0, normalise="energy",
                               rate=cfg.sample_rate, range_bytes=2 * W * 8, client=client)
        n_tasks = len(archive.plan([crpfb.open_recording(path)], W, W // 4,
                                   range_bytes=2 * W * 8))
        assert n_tasks > 1
        assert f"{n_tasks}/{n_tasks}" in tty.getvalue() and "archive tasks" in tty.getvalue()
        before = tty.getvalue()
        archive.detect([path], filters=FILTERS, threshold=50.0, normalise="energy",
                       rate=cfg.sample_rate, range_bytes=2 * W * 8, client=client, quiet=True)
        assert "archive tasks" not in tty.getvalue()[len(before):]
    assert len(table) > 0
