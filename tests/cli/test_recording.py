"""BM003.wav (mouse ultrasonic calls, 300 kHz) through crpfb-detect: mixed from
72.5 kHz, read as 512 Hz samples, calls buried at -7, -10 and -13 dB in white
noise; detections scored against labels from the clean recording
(tools/paper/recording.py, one noise realisation per SNR here)."""

import hashlib

import pytest

import recording


@pytest.fixture(autouse=True)
def window_lines(monkeypatch):
    """recording.py scores the window lines: the header and event lines aside."""
    detect = recording.detect
    monkeypatch.setattr(recording, "detect",
                        lambda *a, **k: [w for w in detect(*a, **k) if w.get("type") == "window"])

SHA256 = "5fe922bc8bede71708a22261bc3df1c70f2939563d93b98dc8775b07cfbed77b"


def test_file_and_labels():
    assert hashlib.sha256(recording.WAV.read_bytes()).hexdigest() == SHA256
    assert (recording.WAV.parent / "BM003.wav.description.txt").exists()
    fs, x = recording.load()
    assert fs == 300000 and x.size == 120000
    segs = recording.call_segments(x, fs)
    # three calls, seen in the spectrogram at about 33-102, 179-246, 348-371 ms
    ms = [(a / fs * 1e3, b / fs * 1e3) for a, b in segs]
    assert len(ms) == 3
    for (a, b), (ea, eb) in zip(ms, [(33, 102), (179, 246), (348, 371)]):
        assert abs(a - ea) < 6 and abs(b - eb) < 6


@pytest.mark.parametrize("preset", ["sim2", "best-sim2"])
def test_detections_against_labels(tool, preset):
    fs, x, segs, rows = recording.evaluate(1, ("--preset", preset))
    by = {r["snr_db"]: r for r in rows}
    for r in rows:
        assert r["call_windows"] > 300 and r["call_free_windows"] > 400
        # P_fa 1e-3 nominal; the recording's own background is coloured: allow 2 %
        assert r["false_alarms"] <= 0.02 * r["call_free_windows"], r
    assert by[-7]["pd"] > 0.7
    assert by[-10]["pd"] > 0.4
    assert by[-13]["pd"] > 0.15
    assert by[-7]["pd"] > by[-10]["pd"] > by[-13]["pd"]


def test_unmixed_calls_are_out_of_band(tool):
    """Without --mix the calls sit at 100-150 Hz after stretching, outside sim2's
    +-80 Hz: they are not found (the mixing is what brings them in)."""
    fs, x = recording.load()
    segs = recording.call_segments(x, fs)
    y = recording.noisy(x, fs, segs, -7, 5)
    w = recording.detect(y, fs, extra=("--mix", "0"))
    hit, calls, fa, free = recording.score(w, segs, x.size, int(2e-3 * fs))
    assert hit < 0.2 * calls
