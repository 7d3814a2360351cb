"""crpfb.plot, headless (Agg): the events of a crpfb-detect JSON Lines file
(written here in the format of its version 2) drawn on a numpy spectrogram
of a SigMF recording; the track's pixels in the saved PNG lie on the event's
frequencies, and the score counts detected, missed and false events."""

import json
import math

import numpy as np
import pytest

pytest.importorskip("matplotlib")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
from matplotlib.colors import to_rgb  # noqa: E402
from matplotlib.image import imread  # noqa: E402

from crpfb import plot  # noqa: E402

RATE = 1000.0
CENTRE = 1.0e4      # core:frequency: absolute Hz = baseband + CENTRE
N = 4000
TONE = (1.0, 2.0, 200.0)   # t0, t1 (s), baseband Hz


def write_recording(tmp_path):
    rng = np.random.default_rng(3)
    t = np.arange(N) / RATE
    z = 0.05 * (rng.standard_normal(N) + 1j * rng.standard_normal(N))
    on = (t >= TONE[0]) & (t < TONE[1])
    z[on] += 3.0 * np.exp(2j * np.pi * TONE[2] * t[on])
    (tmp_path / "r.sigmf-data").write_bytes(z.astype(np.complex64).tobytes())
    meta = {"global": {"core:datatype": "cf32_le", "core:sample_rate": RATE,
                       "core:version": "1.0.0"},
            "captures": [{"core:sample_start": 0, "core:frequency": CENTRE}], "annotations": []}
    path = tmp_path / "r.sigmf-meta"
    path.write_text(json.dumps(meta))
    return path


def event(t0, t1, f_lo, f_hi, track, channel=0):
    return {"type": "event", "channel": channel, "start": int(t0 * RATE), "end": int(t1 * RATE),
            "time_start": t0, "time_end": t1, "freq_low": f_lo, "freq_high": f_hi,
            "peak_metric": 50.0, "peak_start": int(t0 * RATE), "windows": 3,
            "track": [[float(a), float(b)] for a, b in track]}


def write_events(tmp_path, events, windows=()):
    lines = [{"type": "header", "tool": "crpfb-detect", "version": "0.1.0", "input": "r",
              "sample_rate": RATE, "center_frequency": CENTRE,
              "settings": {"preset": "sim2"}}]
    lines += [{"type": "window", "start": w, "end": w + 512, "time": w / RATE, "metric": 1.0,
               "detected": 0, "freq": []} for w in windows]
    lines += events
    path = tmp_path / "d.jsonl"
    path.write_text("".join(json.dumps(x) + "\n" for x in lines))
    return path


# the tone's track, absolute: 195 .. 205 Hz baseband over 1.0 .. 1.9 s
TRACK = [(1.0 + 0.1 * i, CENTRE + 195.0 + 1.1 * i) for i in range(10)]
EVENT = event(1.0, 2.0, CENTRE + 195.0, CENTRE + 205.0, TRACK)


def test_reader_takes_header_and_events(tmp_path):
    path = write_events(tmp_path, [EVENT], windows=[0, 128])
    header, events = plot.read_events(path)
    assert header["center_frequency"] == CENTRE
    assert len(events) == 1
    e = events[0]
    assert (e.time_start, e.time_end, e.freq_low, e.freq_high) == (1.0, 2.0, CENTRE + 195,
                                                                   CENTRE + 205)
    np.testing.assert_array_equal(e.track, np.array(TRACK))


@pytest.mark.parametrize("line,match", [
    ("{not json", r"d\.jsonl:2: not JSON"),
    ('[1, 2]', r"d\.jsonl:2: not a crpfb-detect line"),
    ('{"type": "event", "channel": 0}', r"d\.jsonl:2: event without start, end"),
])
def test_reader_names_the_bad_line(tmp_path, line, match):
    path = tmp_path / "d.jsonl"
    path.write_text('{"type": "header"}\n' + line + "\n")
    with pytest.raises(ValueError, match=match):
        plot.read_events(path)


def test_spectrogram_peaks_at_the_tone(tmp_path):
    rec = write_recording(tmp_path)
    from crpfb.recordings import read_samples
    z, rate = read_samples(rec)
    db, times, freqs = plot.spectrogram(z, rate, nfft=128)
    col = int(np.argmin(np.abs(times - 1.5)))
    # the reference: the peak of numpy's FFT of the same stretch, without the window
    seg = z[int(1.5 * RATE) - 64:int(1.5 * RATE) + 64]
    ref = np.fft.fftshift(np.fft.fftfreq(128, 1 / RATE))[np.argmax(np.abs(np.fft.fftshift(
        np.fft.fft(seg))))]
    assert freqs[np.argmax(db[:, col])] == pytest.approx(ref)
    assert abs(ref - TONE[2]) <= RATE / 128


def _pixels(fig, art, png):
    """The saved PNG (rows top-down), and the track's vertices in its pixels."""
    img = imread(png)[:, :, :3]
    h = img.shape[0]
    assert h == int(round(fig.get_figheight() * fig.dpi))
    line = art["tracks"][0]
    xy = line.get_transform().transform(line.get_xydata())   # display: origin bottom left
    return img, xy, h


def test_png_track_lies_on_the_event_frequencies(tmp_path):
    rec = write_recording(tmp_path)
    header, events = plot.read_events(write_events(tmp_path, [EVENT]))
    fig, art = plot.plot(rec, events, header=header, nfft=64, figsize=(8, 4), dpi=100)
    png = tmp_path / "out.png"
    fig.savefig(png)
    assert png.stat().st_size > 0
    img, xy, h = _pixels(fig, art, png)
    box = art["boxes"][0].get_window_extent()
    # the track's data -> pixel positions fall inside the event's box
    assert np.all((xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1))
    assert np.all((xy[:, 1] >= box.y0) & (xy[:, 1] <= box.y1))
    # and the box is at the event's frequencies on the axis: invert the transform
    ax = art["image"].axes
    f = ax.transData.inverted().transform(xy)[:, 1]
    np.testing.assert_allclose(f, [p[1] for p in TRACK], rtol=0, atol=1e-6)
    # the saved pixels there are the track's colour
    want = np.array(to_rgb(plot.TRACK_COLOUR))
    for x, y in xy:
        got = img[int(h - y), int(x)]
        assert np.abs(got - want).max() < 0.2, (x, y, got)
    # a pixel of the tone below the track's frequencies is not
    below = ax.transData.transform((1.5, CENTRE + 150.0))
    assert np.abs(img[int(h - below[1]), int(below[0])] - want).max() > 0.5


def test_time_range_and_score(tmp_path):
    rec = write_recording(tmp_path)
    false_event = event(2.5, 2.8, CENTRE - 300.0, CENTRE - 280.0,
                        [(2.5, CENTRE - 290.0), (2.7, CENTRE - 290.0)])
    other_channel = event(1.0, 2.0, CENTRE + 195.0, CENTRE + 205.0, TRACK, channel=1)
    late = event(3.6, 3.9, CENTRE, CENTRE + 10, [(3.6, CENTRE + 5)])
    header, events = plot.read_events(write_events(tmp_path, [EVENT, false_event,
                                                              other_channel, late]))
    truth = [(1.0, 2.0, CENTRE + 190.0, CENTRE + 210.0),   # the tone: detected
             (3.0, 3.4, CENTRE + 400.0, CENTRE + 420.0),   # nothing there: missed
             (3.8, 3.9, CENTRE, CENTRE + 10)]              # after end: not scored
    fig, art = plot.plot(rec, events, start=0.5, end=3.5, truth=truth, header=header, nfft=64)
    s = art["score"]
    assert (s.detected, s.missed, s.false) == (1, 1, 1)
    assert s.pd == 0.5
    assert len(art["boxes"]) == 2 and len(art["truth"]) == 2
    ax = art["image"].axes
    assert ax.get_xlim() == pytest.approx((0.5, 3.5))
    assert "Pd 1/2" in ax.get_title() and "false events 1" in ax.get_title()


def test_score_counts(tmp_path):
    e = plot.read_events(write_events(tmp_path, [EVENT]))[1]
    assert str(plot.score(e, [])) .startswith("Pd 0/0")
    assert math.isnan(plot.score(e, []).pd)
    s = plot.score(e, [(1.9, 3.0, CENTRE + 205.0, CENTRE + 300.0)])  # edges touch
    assert (s.detected, s.missed, s.false) == (1, 0, 0)
    s = plot.score(e, [(1.0, 2.0, CENTRE + 206.0, CENTRE + 300.0)])  # above the event
    assert (s.detected, s.missed, s.false) == (0, 1, 1)
    with pytest.raises(ValueError, match=r"truth\[0\]"):
        plot.score(e, [(1.0, 2.0, 3.0)])


def test_bad_arguments_name_the_value(tmp_path):
    rec = write_recording(tmp_path)
    with pytest.raises(ValueError, match=r"start = 3\.0 and end = 2\.0"):
        plot.plot(rec, [], start=3.0, end=2.0)
    with pytest.raises(ValueError, match="channel = 1"):
        plot.plot(rec, [], channel=1)
    with pytest.raises(ValueError, match=r"rate = -1"):
        plot.plot(rec, [], rate=-1.0)


def test_command_writes_the_png(tmp_path, capsys):
    rec = write_recording(tmp_path)
    det = write_events(tmp_path, [EVENT])
    out = tmp_path / "cmd.png"
    assert plot.main([str(rec), str(det), "-o", str(out), "--start", "0.5", "--end", "2.5",
                      "--truth", f"1,2,{CENTRE + 190},{CENTRE + 210}", "--nfft", "64"]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "Pd 1/1" in capsys.readouterr().out
    assert plot.main([str(rec), str(tmp_path / "none.jsonl"), "-o", str(out)]) == 1
    assert "none.jsonl" in capsys.readouterr().err
