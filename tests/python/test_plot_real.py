"""crpfb.plot of real input, headless (Agg): a WAV file's spectrum is its own
mirror image, so only f >= 0 is drawn (numpy's one-sided FFT as the
reference), and an event found on the mirrored half is drawn and scored at
the same |f| (its track's pixels in the PNG at +f)."""

import numpy as np
import pytest

pytest.importorskip("matplotlib")
soundfile = pytest.importorskip("soundfile")
import matplotlib  # noqa: E402

matplotlib.use("Agg")
from matplotlib.colors import to_rgb  # noqa: E402
from matplotlib.image import imread  # noqa: E402

from crpfb import plot  # noqa: E402

RATE = 1000.0
N = 4000
TONES = [(1.0, 2.0, 200.0), (2.5, 3.5, 300.0)]      # t0, t1 (s), Hz


def write_wav(tmp_path):
    rng = np.random.default_rng(4)
    t = np.arange(N) / RATE
    x = 0.02 * rng.standard_normal(N)
    for t0, t1, f in TONES:
        on = (t >= t0) & (t < t1)
        x[on] += 0.5 * np.cos(2 * np.pi * f * t[on])
    path = tmp_path / "r.wav"
    soundfile.write(str(path), x.astype(np.float32), int(RATE), subtype="FLOAT")
    return path, x.astype(np.float32)


def event(t0, t1, f_lo, f_hi, track):
    return plot.Event(0, int(t0 * RATE), int(t1 * RATE), t0, t1, f_lo, f_hi, 50.0,
                      int(t0 * RATE), 3, np.array(track, dtype=np.float64))


# the 200 Hz tone found at +200, the 300 Hz one on the mirrored half at -300
UP = event(1.0, 2.0, 195.0, 205.0, [(1.0 + 0.1 * i, 195.0 + i) for i in range(10)])
DOWN = event(2.5, 3.5, -305.0, -295.0, [(2.5 + 0.1 * i, -305.0 + i) for i in range(10)])


def test_one_sided_spectrogram_peaks_at_the_tone(tmp_path):
    _, x = write_wav(tmp_path)
    db, times, freqs = plot.spectrogram(x.astype(np.complex64), RATE, nfft=128, onesided=True)
    assert db.shape[0] == 65 and freqs[0] == 0 and freqs[-1] == RATE / 2
    col = int(np.argmin(np.abs(times - 1.5)))
    seg = x[int(1.5 * RATE) - 64:int(1.5 * RATE) + 64]
    ref = np.fft.rfftfreq(128, 1 / RATE)[np.argmax(np.abs(np.fft.rfft(seg)))]
    assert freqs[np.argmax(db[:, col])] == pytest.approx(ref)
    assert abs(ref - 200.0) <= RATE / 128
    # the two-sided one of the same samples holds the mirror image too
    db2, _, f2 = plot.spectrogram(x.astype(np.complex64), RATE, nfft=128)
    assert f2[np.argmax(db2[:64, col])] == pytest.approx(-ref)


def test_folded_events():
    assert plot.folded(UP) is UP
    d = plot.folded(DOWN)
    assert (d.freq_low, d.freq_high) == (295.0, 305.0)
    np.testing.assert_array_equal(d.track[:, 1], -DOWN.track[:, 1])
    np.testing.assert_array_equal(d.track[:, 0], DOWN.track[:, 0])
    across = plot.folded(event(0.0, 1.0, -20.0, 10.0, [(0.0, -20.0), (0.5, 10.0)]))
    assert (across.freq_low, across.freq_high) == (0.0, 20.0)
    assert list(across.track[:, 1]) == [20.0, 10.0]
    c = plot.folded(event(0.0, 1.0, 900.0, 990.0, [(0.0, 950.0)]), centre=1000.0)
    assert (c.freq_low, c.freq_high) == (1010.0, 1100.0) and c.track[0, 1] == 1050.0


def test_png_of_real_input_shows_f_at_or_above_0(tmp_path):
    path, _ = write_wav(tmp_path)
    truth = [(2.5, 3.5, 290.0, 310.0), (1.0, 2.0, 190.0, 210.0)]
    fig, art = plot.plot(path, [UP, DOWN], truth=truth, nfft=64, figsize=(8, 4), dpi=100)
    ax = art["image"].axes
    assert ax.get_ylim() == pytest.approx((0.0, RATE / 2 + RATE / 64 / 2))
    assert art["image"].get_array().shape[0] == 33            # nfft // 2 + 1 rows
    s = art["score"]
    assert (s.detected, s.missed, s.false) == (2, 0, 0)       # the mirrored one scores at +300
    png = tmp_path / "real.png"
    fig.savefig(png)
    img = imread(png)[:, :, :3]
    h = img.shape[0]
    line = art["tracks"][1]
    xy = line.get_transform().transform(line.get_xydata())
    f = ax.transData.inverted().transform(xy)[:, 1]
    np.testing.assert_allclose(f, -DOWN.track[:, 1], rtol=0, atol=1e-6)
    want = np.array(to_rgb(plot.TRACK_COLOUR))
    for x, y in xy:
        assert np.abs(img[int(h - y), int(x)] - want).max() < 0.2, (x, y)
    box = art["boxes"][1]
    assert (box.get_y(), box.get_y() + box.get_height()) == pytest.approx((295.0, 305.0))


def test_complex_input_and_real_override(tmp_path):
    path, x = write_wav(tmp_path)
    fig, art = plot.plot(path, [DOWN], nfft=64, real=False)       # as complex: both halves
    ax = art["image"].axes
    assert ax.get_ylim()[0] < -RATE / 2 + 1
    assert art["boxes"][0].get_y() == pytest.approx(-305.0)
    raw = tmp_path / "r.cf32"
    raw.write_bytes(x.astype(np.complex64).tobytes())
    fig, art = plot.plot(raw, [], nfft=64, rate=RATE)             # cf32: complex by default
    assert art["image"].axes.get_ylim()[0] < 0
    fig, art = plot.plot(raw, [], nfft=64, rate=RATE, real=True)  # told it is real
    assert art["image"].axes.get_ylim()[0] == 0.0
