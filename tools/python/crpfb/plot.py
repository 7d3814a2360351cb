"""Pictures of detections: a spectrogram of a recording (or a time range of
it) with each event's box and its best window's track, and, given the true
signals, the events scored against them.

    from crpfb import plot
    header, events = plot.read_events("day1.jsonl")    # crpfb-detect's JSON Lines
    fig, art = plot.plot("day1.sigmf-meta", events, start=10.0, end=20.0,
                         truth=[(12.0, 14.5, 1.2e3, 1.6e3)], header=header)
    fig.savefig("day1.png")

    crpfb-plot day1.sigmf-meta day1.jsonl -o day1.png --start 10 --end 20

Events are the "event" lines of crpfb-detect's output (version 2): times in
seconds from the file's first sample, frequencies absolute (Hz, the file's
own frame: baseband + core:frequency), the track [[t, f], ...] the best
window's. The recording is read through crpfb.recordings; the spectrogram is
numpy's (Hann windows, no scipy), its frequency axis baseband + the header's
center_frequency. Drawn with matplotlib's Agg canvas: no display is needed.
matplotlib is the [plot] extra of the package.

Real input (audio files: WAV, FLAC, ...; each channel real): the spectrum is
the mirror image of itself about 0 Hz, so only f >= 0 is drawn (a one-sided
spectrogram) and an event the detector found on the mirrored half (its
frequencies below 0) is drawn, and scored, at the same |f| above 0.

Scoring (score): a true box (t0, t1, f0, f1) is detected when an event's
box overlaps it in time and in frequency (edges touching count); an event
that overlaps no true box is a false event.
"""

import argparse
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Optional, Sequence, Tuple

import numpy as np

from ._checks import as_int, as_real
from .recordings import RecordingError, open_recording

EVENT_KEYS = ("channel", "start", "end", "time_start", "time_end", "freq_low", "freq_high",
              "peak_metric", "peak_start", "windows", "track")
TRACK_COLOUR = "#ff00ff"     # the best window's track
BOX_COLOUR = "#ff3030"       # an event's box
TRUTH_COLOUR = "#30ff30"     # a true signal's box
MAX_COLUMNS = 2000           # spectrogram columns at most (the hop grows past it)


@dataclass(frozen=True)
class Event:
    """One event line of crpfb-detect (EVENT_KEYS); track is an (n, 2) array
    of (time s, frequency Hz)."""

    channel: int
    start: int
    end: int
    time_start: float
    time_end: float
    freq_low: float
    freq_high: float
    peak_metric: float
    peak_start: int
    windows: int
    track: np.ndarray = field(repr=False)


@dataclass(frozen=True)
class Score:
    """Events against true boxes: detected and missed true boxes, false events."""

    detected: int
    missed: int
    false: int

    @property
    def pd(self) -> float:
        """The share of true boxes detected (NaN without any)."""
        n = self.detected + self.missed
        return self.detected / n if n else math.nan

    def __str__(self):
        return (f"Pd {self.detected}/{self.detected + self.missed} = {self.pd:.2f}, "
                f"missed {self.missed}, false events {self.false}")


def _event(obj, where):
    missing = [k for k in EVENT_KEYS if k not in obj]
    if missing:
        raise ValueError(f"{where}: event without {', '.join(missing)}")
    try:
        track = np.asarray(obj["track"], dtype=np.float64).reshape(-1, 2)
    except (TypeError, ValueError):
        raise ValueError(f"{where}: track must be [[t, f], ...], not {obj['track']!r}") from None
    try:
        return Event(int(obj["channel"]), int(obj["start"]), int(obj["end"]),
                     float(obj["time_start"]), float(obj["time_end"]),
                     float(obj["freq_low"]), float(obj["freq_high"]),
                     float(obj["peak_metric"]), int(obj["peak_start"]), int(obj["windows"]),
                     track)
    except (TypeError, ValueError) as e:
        raise ValueError(f"{where}: a field of the event is not a number: {e}") from None


def read_events(path) -> Tuple[Optional[dict], List[Event]]:
    """(header or None, events) of a crpfb-detect JSON Lines file; window
    lines are skipped. ValueError naming the file and line for a line that
    is not a JSON object with a "type", or an event missing a field."""
    p = Path(path)
    header, events = None, []
    try:
        lines = p.read_text().splitlines()
    except OSError as e:
        raise ValueError(f"{path}: cannot read: {e.strerror or e}") from None
    for i, line in enumerate(lines, 1):
        if not line.strip():
            continue
        where = f"{path}:{i}"
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as e:
            raise ValueError(f"{where}: not JSON ({e.msg})") from None
        if not isinstance(obj, dict) or "type" not in obj:
            raise ValueError(f"{where}: not a crpfb-detect line (an object with \"type\"): "
                             f"{line[:60]!r}")
        if obj["type"] == "header":
            header = obj
        elif obj["type"] == "event":
            events.append(_event(obj, where))
    return header, events


def _overlap(a0, a1, b0, b1):
    return a0 <= b1 and b0 <= a1


def _boxes(truth):
    """The true boxes as (t0, t1, f0, f1), each interval in order."""
    boxes = []
    for j, box in enumerate(truth):
        if not hasattr(box, "__len__") or len(box) != 4:
            raise ValueError(f"truth[{j}] must be (t0, t1, f0, f1), not {box!r}")
        t0, t1, f0, f1 = (as_real(v, f"truth[{j}]") for v in box)
        boxes.append((min(t0, t1), max(t0, t1), min(f0, f1), max(f0, f1)))
    return boxes


def score(events: Sequence[Event], truth: Sequence[Sequence[float]]) -> Score:
    """Score events against true boxes (t0, t1, f0, f1) (see the module notes)."""
    boxes = _boxes(truth)

    def hits(e, b):
        return (_overlap(e.time_start, e.time_end, b[0], b[1])
                and _overlap(e.freq_low, e.freq_high, b[2], b[3]))

    detected = sum(any(hits(e, b) for e in events) for b in boxes)
    false = sum(not any(hits(e, b) for b in boxes) for e in events)
    return Score(detected, len(boxes) - detected, false)


def spectrogram(z, rate: float, nfft: int = 256, hop: Optional[int] = None,
                onesided: bool = False):
    """(power dB (nfft x columns), column times s from z[0], baseband
    frequencies Hz ascending) of complex z: Hann windows of nfft samples every
    hop (default nfft // 2, more when the columns would pass MAX_COLUMNS),
    numpy's FFT. onesided: z is real (its real part is taken), and only the
    frequencies 0 .. rate / 2 are given (nfft // 2 + 1 rows)."""
    nfft = as_int(nfft, "nfft", 8, 1 << 20)
    z = np.asarray(z).reshape(-1)
    if z.size < nfft:
        raise ValueError(f"{z.size} samples, fewer than nfft = {nfft}")
    if hop is None:
        hop = max(nfft // 2, -(-(z.size - nfft) // (MAX_COLUMNS - 1)))
    hop = as_int(hop, "hop", 1, 1 << 40)
    starts = np.arange(0, z.size - nfft + 1, hop)
    win = np.hanning(nfft)
    frames = z[starts[:, None] + np.arange(nfft)] * win
    if onesided:
        spec = np.fft.rfft(frames.real, axis=1)
        freqs = np.fft.rfftfreq(nfft, 1.0 / rate)
    else:
        spec = np.fft.fftshift(np.fft.fft(frames, axis=1), axes=1)
        freqs = np.fft.fftshift(np.fft.fftfreq(nfft, 1.0 / rate))
    power = (np.abs(spec) ** 2) / np.sum(win ** 2)
    db = 10.0 * np.log10(power.T + 1e-20)
    return db, (starts + nfft / 2) / rate, freqs


def folded(e: Event, centre: float = 0.0) -> Event:
    """The event of a real input on the half f >= centre: its frequencies
    f mapped to centre + |f - centre| (the spectrum's mirror image)."""
    lo, hi = e.freq_low - centre, e.freq_high - centre
    if lo >= 0:
        return e
    f_lo, f_hi = (-hi, -lo) if hi <= 0 else (0.0, max(-lo, hi))
    track = e.track.copy()
    if len(track):
        track[:, 1] = centre + np.abs(track[:, 1] - centre)
    return Event(e.channel, e.start, e.end, e.time_start, e.time_end, centre + f_lo,
                 centre + f_hi, e.peak_metric, e.peak_start, e.windows, track)


def _rate(rec, header, rate):
    if rate is not None and not 0 < as_real(rate, "rate") < math.inf:
        raise ValueError(f"rate = {rate!r} is not a positive sample rate in Hz")
    for r in (rate, rec.sample_rate, (header or {}).get("sample_rate")):
        if r is not None and isinstance(r, (int, float)) and math.isfinite(r) and r > 0:
            return float(r)
    raise ValueError(f"{rec.path}: the sample rate is not known: give rate=")


def plot(recording, events: Sequence[Event] = (), start: Optional[float] = None,
         end: Optional[float] = None, truth: Optional[Sequence] = None,
         header: Optional[dict] = None, channel: int = 0, rate: Optional[float] = None,
         nfft: int = 256, figsize=(10.0, 5.0), dpi: int = 100, real: Optional[bool] = None):
    """(Figure, artists) of the spectrogram of recording (a path) from start
    to end seconds (default the whole file) of one channel, with its events'
    boxes and tracks, and the truth boxes and score when truth is given.
    artists: {"image", "boxes", "tracks", "truth", "score"} (the score a
    Score or None). The frequency axis is baseband + header's
    center_frequency. real: the samples are real (default: an audio file's
    are): only f >= 0 is drawn, events below 0 folded onto it (folded)."""
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    rec = open_recording(recording)
    channel = as_int(channel, "channel", 0, rec.channels - 1)
    nfft = as_int(nfft, "nfft", 8, 1 << 20)
    dpi = as_int(dpi, "dpi", 1, 10000)
    boxes_true = _boxes(truth) if truth is not None else None
    fs = _rate(rec, header, rate)
    t_lo = 0.0 if start is None else as_real(start, "start")
    t_hi = rec.samples / fs if end is None else as_real(end, "end")
    if not 0.0 <= t_lo < t_hi:
        raise ValueError(f"start = {t_lo!r} and end = {t_hi!r}: need 0 <= start < end")
    a = min(rec.samples, int(math.floor(t_lo * fs)))
    b = min(rec.samples, int(math.ceil(t_hi * fs)))
    if b - a < nfft:
        raise ValueError(f"start = {t_lo!r} .. end = {t_hi!r} holds {b - a} samples of "
                         f"{rec.path}, fewer than nfft = {nfft}")
    z = rec.read(a, b)[:, channel]
    real = rec.format == "audio" if real is None else bool(real)
    db, times, freqs = spectrogram(z, fs, nfft, onesided=real)
    centre = float((header or {}).get("center_frequency") or 0.0)
    df = fs / nfft
    extent = [a / fs, b / fs, centre + freqs[0] - df / 2, centre + freqs[-1] + df / 2]
    # real: from 0 Hz (the bins' centres stay on their frequencies)
    ylim = (centre if real else extent[2], extent[3])
    if real:
        events = [folded(e, centre) for e in events]

    fig = Figure(figsize=figsize, dpi=dpi)
    ax = fig.add_subplot(1, 1, 1)
    lo, hi = np.percentile(db, [5, 99.9])
    image = ax.imshow(db, origin="lower", aspect="auto", extent=extent, cmap="gray_r",
                      vmin=lo, vmax=hi, interpolation="nearest")
    shown = [e for e in events if e.channel == channel
             and _overlap(e.time_start, e.time_end, extent[0], extent[1])]
    boxes, tracks, truth_boxes = [], [], []
    for e in shown:
        r = Rectangle((e.time_start, e.freq_low), e.time_end - e.time_start,
                      e.freq_high - e.freq_low, fill=False, edgecolor=BOX_COLOUR, linewidth=1.2)
        ax.add_patch(r)
        boxes.append(r)
        if len(e.track):
            (line,) = ax.plot(e.track[:, 0], e.track[:, 1], color=TRACK_COLOUR, linewidth=2.5)
            tracks.append(line)
    result = None
    if boxes_true is not None:
        # only the true signals of the time shown are scored
        inside = [t for t in boxes_true if _overlap(t[0], t[1], extent[0], extent[1])]
        result = score(shown, inside)
        for t0, t1, f0, f1 in inside:
            r = Rectangle((t0, f0), t1 - t0, f1 - f0, fill=False,
                          edgecolor=TRUTH_COLOUR, linestyle="--", linewidth=1.2)
            ax.add_patch(r)
            truth_boxes.append(r)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(*ylim)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("frequency (Hz)")
    title = f"{Path(rec.path).name}: {len(shown)} event(s)"
    if result is not None:
        title += f"; {result}"
    ax.set_title(title)
    fig.colorbar(image, ax=ax, label="power (dB)")
    return fig, {"image": image, "boxes": boxes, "tracks": tracks, "truth": truth_boxes,
                 "score": result}


def _truth_arg(text):
    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--truth takes t0,t1,f0,f1, not {text!r}") from None
    if len(v) != 4:
        raise argparse.ArgumentTypeError(f"--truth takes t0,t1,f0,f1, not {text!r}")
    return tuple(v)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """crpfb-plot RECORDING DETECTIONS.jsonl -o out.png [--start T --end T]
    [--truth t0,t1,f0,f1 ...] [--channel C] [--rate HZ] [--nfft N]."""
    ap = argparse.ArgumentParser(
        prog="crpfb-plot",
        description="Spectrogram of a recording with crpfb-detect's events (boxes and tracks).")
    ap.add_argument("recording")
    ap.add_argument("detections", help="crpfb-detect's JSON Lines output")
    ap.add_argument("-o", "--output", required=True, help="the PNG to write")
    ap.add_argument("--start", type=float, help="seconds from the first sample")
    ap.add_argument("--end", type=float, help="seconds from the first sample")
    ap.add_argument("--truth", type=_truth_arg, action="append",
                    help="a true signal's box t0,t1,f0,f1 (s, Hz); repeat for more")
    ap.add_argument("--channel", type=int, default=0)
    ap.add_argument("--rate", type=float, help="sample rate when the file does not say")
    ap.add_argument("--nfft", type=int, default=256)
    args = ap.parse_args(argv)
    try:
        header, events = read_events(args.detections)
        fig, art = plot(args.recording, events, args.start, args.end, truth=args.truth,
                        header=header, channel=args.channel, rate=args.rate, nfft=args.nfft)
        fig.savefig(args.output)
    except (ValueError, TypeError, RecordingError, OSError) as e:
        print(f"crpfb-plot: {e}", file=sys.stderr)
        return 1
    if art["score"] is not None:
        print(art["score"])
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
