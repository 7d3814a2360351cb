"""Events: the detected windows of a channel merged, through the C merger
(include/crpfb/crpfb_events.h), the same events crpfb-detect writes.

    s = crpfb.Stream(cfg, frame=crpfb.Frame(rate=1024, mix=60, frequency=1e6))
    for chunk in chunks:
        s.push(chunk)
        for e in s.pop_events():            # the events closed so far
            print(e.time_start, e.time_end, e.freq_low, e.freq_high, e.peak_metric)
    s.flush()
    last = s.pop_events()                    # the open events, closed at the end

Per channel, detected windows whose sample ranges [start, start + window)
overlap or touch merge into one event: its first sample (start), one past
its last (end), the lowest and highest track frequency over its windows,
the best window (the highest metric; the first of equals: peak_start,
peak_metric) and that window's track. An event closes when a window starts
after its end, or at the end of the input (flush).

Times and frequencies are in the input's own frame (Frame): seconds at its
rate, and Hz as crpfb-detect maps them, the detector's Hz times rate /
cfg.sample_rate (a recording read at another rate), plus the mix the caller
took off, plus the input's centre frequency (SigMF core:frequency; a number,
or a function of the sample index for recordings with several captures).
"""

import math
from ctypes import POINTER, byref, c_int, cast
from typing import Callable, List, Optional, Union

import numpy as np

from ._checks import U32, as_int, as_real
from ._lib import EVENTS, aligned_bytes

EVENT_KEYS = ("type", "channel", "start", "end", "time_start", "time_end", "freq_low",
              "freq_high", "peak_metric", "peak_start", "windows", "track")


class Frame:
    """The input's own time and frequency frame of events.

    rate: the input's sample rate in Hz (None: the detector's, cfg.sample_rate);
    mix: Hz the caller mixed the samples down by (crpfb-detect --mix);
    frequency: the input's centre frequency in Hz, or a function of the
    sample index giving it (SigMF captures). A detector frequency f of an
    event starting at sample n maps to f * rate / cfg.sample_rate + mix +
    frequency(n), the arithmetic of crpfb-detect."""

    __slots__ = ("rate", "mix", "frequency")

    def __init__(self, rate: Optional[float] = None, mix: float = 0.0,
                 frequency: Union[float, Callable[[int], float]] = 0.0) -> None:
        if rate is not None and not 0 < as_real(rate, "rate") < math.inf:
            raise ValueError(f"rate must be a positive finite rate in Hz, not {rate}")
        if not math.isfinite(as_real(mix, "mix")):
            raise ValueError(f"mix must be a finite frequency in Hz, not {mix}")
        if not callable(frequency) and not math.isfinite(as_real(frequency, "frequency")):
            raise ValueError(f"frequency must be a finite frequency in Hz or a function of "
                             f"the sample, not {frequency}")
        self.rate = None if rate is None else float(rate)
        self.mix = float(mix)
        self.frequency = frequency if callable(frequency) else float(frequency)

    def centre(self, n: int) -> float:
        """The centre frequency at sample n."""
        n = as_int(n, "n", 0, 2**64 - 1)
        return float(self.frequency(n)) if callable(self.frequency) else self.frequency

    def __repr__(self) -> str:
        return f"Frame(rate={self.rate}, mix={self.mix}, frequency={self.frequency!r})"


class Event:
    """One event of one channel, in the input's frame: channel, start and end
    (samples: the first, one past the last), time_start and time_end
    (seconds), freq_low and freq_high (Hz), peak_metric and peak_start (the
    best window), windows (detected windows merged), track ((k, 2) array of
    seconds and Hz: the best window's frequency at the start of each
    subinterval)."""

    __slots__ = ("channel", "start", "end", "time_start", "time_end", "freq_low", "freq_high",
                 "peak_metric", "peak_start", "windows", "track")

    def as_dict(self) -> dict:
        """The event as crpfb-detect's event line (a JSON object, type "event")."""
        d = {"type": "event"}
        for k in EVENT_KEYS[1:]:
            d[k] = getattr(self, k)
        d["track"] = [[float(t), float(f)] for t, f in self.track]
        return d

    def __repr__(self) -> str:
        return (f"Event(channel={self.channel}, start={self.start}, end={self.end}, "
                f"freq={self.freq_low:.6g}..{self.freq_high:.6g} Hz, "
                f"peak_metric={self.peak_metric:.6g})")


class Events:
    """One C merger (crpfb_events) per channel over windows of cfg.

    push(window) takes a stream's windows in order of start (a crpfb.Window,
    or the C crpfb_window_result a Stream holds) and returns the events
    that closed; flush() closes the open ones (the end of the input) and
    starts afresh. Refused and undetected windows may be pushed or not:
    only detected windows join events. channels: 1..2**32-1; frame: Frame
    (default: the detector's own)."""

    def __init__(self, cfg, channels: int = 1, frame: Optional[Frame] = None) -> None:
        self.lib = lib = cfg._lib
        lib.require(EVENTS)
        channels = as_int(channels, "channels", *U32)
        if channels < 1:
            raise ValueError("channels must be at least 1, not 0")
        if frame is not None and not isinstance(frame, Frame):
            raise TypeError(f"frame must be a crpfb.Frame, not {type(frame).__name__}")
        lib.check(lib.dll.crpfb_config_check(byref(cfg.struct)), "crpfb_config_check")
        self.cfg = cfg
        self.channels = channels
        self.frame = frame if frame is not None else Frame()
        self.window = int(lib.dll.crpfb_window_length(byref(cfg.struct)))
        reals = int(lib.dll.crpfb_events_track_reals(byref(cfg.struct)))
        self.track_len = reals // 2
        self._sub = self.window // self.track_len
        rate = self.frame.rate if self.frame.rate is not None else cfg.sample_rate
        self._rate = float(rate)
        self._scale = self._rate / float(cfg.sample_rate)
        size = int(lib.dll.crpfb_events_sizeof())
        self._state, self._tracks, self._addr = [], [], []
        for c in range(channels):
            state, addr = aligned_bytes(size)
            track = np.zeros(reals, dtype=lib.dtype)
            lib.check(lib.dll.crpfb_events_init(addr, byref(cfg.struct), c,
                                                track.ctypes.data, reals), "crpfb_events_init")
            self._state.append(state)
            self._tracks.append(track)
            self._addr.append(addr)
        self._out = lib.EventStruct()
        self._closed = c_int()
        # a crpfb_window_result (and its crpfb_result) for windows given from Python
        self._wr = lib.WindowResultStruct()
        self._res = lib.ResultStruct()
        self._res.blocks = cfg.blocks
        self._res.subs_per_block = cfg.subs_per_block
        self._freq = np.zeros(self.track_len, dtype=lib.dtype)
        self._res.freq = cast(self._freq.ctypes.data, POINTER(lib.real))

    def push(self, result) -> List["Event"]:
        """Push the next window of its channel (a crpfb.Window or a C
        crpfb_window_result); the events it closed (none or one)."""
        wr = result if isinstance(result, self.lib.WindowResultStruct) else self._struct(result)
        ch = int(wr.channel)
        if ch >= self.channels:
            raise ValueError(f"a window of channel {ch}; these events have {self.channels} "
                             "channel(s)")
        self.lib.check(self.lib.dll.crpfb_events_push(self._addr[ch], byref(wr),
                                                      byref(self._out), byref(self._closed)),
                       "crpfb_events_push")
        return [self._event(self._out)] if self._closed.value else []

    def flush(self) -> List["Event"]:
        """End of the input: the open event of every channel, in channel order."""
        out = []
        for addr in self._addr:
            self.lib.check(self.lib.dll.crpfb_events_flush(addr, byref(self._out),
                                                           byref(self._closed)),
                           "crpfb_events_flush")
            if self._closed.value:
                out.append(self._event(self._out))
        return out

    def _struct(self, w):
        """A crpfb_window_result for a Python window (crpfb.Window or any object
        with start, channel, detected, metric, freq; error/status optional)."""
        wr = self._wr
        wr.start = as_int(w.start, "start", 0, 2**64 - 1)
        wr.channel = as_int(w.channel, "channel", *U32)
        wr.detected = bool(w.detected)
        wr.status = int(getattr(w, "status", 0) or 0)
        wr.metric = float(w.metric) if w.metric is not None else math.nan
        freq = getattr(w, "freq", None)
        if freq is None:
            wr.res = None
            return wr
        f = np.asarray(freq, dtype=self.lib.dtype).reshape(-1)
        if f.size != self.track_len:
            raise ValueError(f"a window's track has {self.track_len} subintervals, not {f.size}")
        self._freq[:] = f
        wr.res = POINTER(self.lib.ResultStruct)(self._res)
        return wr

    def _event(self, e) -> Event:
        fr, rate, scale = self.frame, self._rate, self._scale
        ev = Event()
        ev.channel = int(e.channel)
        ev.start, ev.end = int(e.start), int(e.end)
        ev.windows = int(e.windows)
        ev.peak_start = int(e.peak_start)
        ev.peak_metric = float(e.peak_metric)
        ev.time_start = ev.start / rate
        ev.time_end = ev.end / rate
        # crpfb-detect's arithmetic: f * scale + mix + centre, in doubles, in this order
        centre = fr.centre(ev.start)
        ev.freq_low = float(e.freq_low) * scale + fr.mix + centre
        ev.freq_high = float(e.freq_high) * scale + fr.mix + centre
        n = int(e.track_len)
        f = np.ctypeslib.as_array(e.track, shape=(n,)).astype(np.float64)
        peak_centre = fr.centre(ev.peak_start)
        k = np.arange(n, dtype=np.uint64)
        times = (ev.peak_start + k * np.uint64(self._sub)).astype(np.float64) / rate
        ev.track = np.stack([times, f * scale + fr.mix + peak_centre], axis=1)
        return ev

