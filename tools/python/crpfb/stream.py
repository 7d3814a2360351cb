"""Streams of chunks through the C stream layer (include/crpfb/crpfb_stream.h).

    import crpfb
    det = crpfb.Detector(crpfb.Config.sim2())
    for w in det.stream(chunks, pfa=1e-3):          # chunks: complex arrays, any lengths
        print(w.start, w.channel, w.metric, w.detected, w.freq)

A chunk is a 1-D complex array (one channel) or a 2-D array (channels, n).
Windows start every `hop` samples (default a quarter window); the last one
ends at the last sample (the stream's flush). The metric is Psi over the
noise power of the normaliser ("floor" by default, "energy", "none").

    z, rate = crpfb.read_sigmf("rec.sigmf-meta")    # crpfb.recordings, as crpfb-detect reads it

The detected windows of each channel merge into events (crpfb.events, the C
merger of crpfb_events.h, as crpfb-detect writes them):

    s = crpfb.Stream(cfg, threshold=30, frame=crpfb.Frame(rate=1024, mix=60, frequency=1e6))
    for chunk in chunks:
        s.push(chunk)
        events = s.pop_events()                     # closed so far, in closing order
    s.flush(); events += s.pop_events()              # the open ones, closed at the end
    for e in crpfb.stream_events(det, chunks, pfa=1e-3):   # or as a generator
        print(e.time_start, e.time_end, e.freq_low, e.freq_high, e.peak_metric, e.track)

threshold_lookup lives in crpfb.thresholds (re-exported here and from crpfb).
"""

from ctypes import byref, c_size_t, c_void_p
from typing import Iterable, Iterator, List, Optional

import numpy as np

from ._checks import SIZE, U32, UINT, as_int, as_real
from ._lib import STREAM, StreamConfigStruct, aligned_bytes
from .events import Event, Events, Frame
from .thresholds import threshold_lookup  # noqa: F401 (its old home)

NORMALISE = {"none": 0, "energy": 1, "floor": 2}

# the C types of the integer settings (crpfb_stream_config)
_RANGES = {"hop": SIZE, "channels": U32, "floor_hold": U32, "threads": UINT}


class Window:
    """One window of one channel, copied out of the stream: start (its first
    sample's index), channel, status and error (None, or the status name of a
    window the detector refused), metric (Psi / noise_power), psi,
    noise_power, threshold, detected, front_end_linear (the window went
    through the linear front end at the told floor: front_end_known_power),
    and the track's winner, freq, chirp (None when refused)."""

    __slots__ = ("start", "channel", "status", "error", "metric", "psi", "noise_power",
                 "threshold", "detected", "front_end_linear", "winner", "freq", "chirp")

    def __repr__(self):
        if self.error:
            return f"Window(start={self.start}, channel={self.channel}, error={self.error})"
        return (f"Window(start={self.start}, channel={self.channel}, metric={self.metric:.6g}, "
                f"detected={self.detected})")


def chunk_array(chunk, channels: Optional[int] = None) -> np.ndarray:
    """chunk as a (channels, n) complex array: TypeError for what is not an
    array of complex numbers ("abc", reals), ValueError for another shape (a
    scalar, a 0-d or 3-D array, rows other than channels)."""
    if channels is not None:
        channels = as_int(channels, "channels", *U32)
    try:
        z = np.asarray(chunk)
    except (TypeError, ValueError) as e:
        raise TypeError(f"a chunk is a complex array, not {type(chunk).__name__}: {e}") from None
    if z.ndim not in (1, 2):
        raise ValueError(f"a chunk is (n,) for one channel or (channels, n); got shape "
                         f"{z.shape} ({type(chunk).__name__})")
    if z.dtype.kind != "c":
        raise TypeError(f"chunks are complex arrays, not {z.dtype} ({type(chunk).__name__})")
    if z.ndim == 1:
        z = z[None, :]
    if channels is not None and z.shape[0] != channels:
        raise ValueError(f"a chunk is (channels={channels}, n) or (n,) for one channel; "
                         f"got shape {np.shape(chunk)}")
    return z


class Stream:
    """A crpfb_stream in poll mode over its own workspace.

    cfg is a Config; channels, hop (default a quarter window), threads and
    floor_hold are integers of their C types (TypeError/ValueError
    otherwise), normalise one of NORMALISE; threshold (default +inf: metrics
    only), floor_alpha and floor_clip reals. crpfb_stream_config_check judges
    the values (CrpfbError). frame: the input's Frame for the events
    (pop_events; default the detector's rate and baseband Hz)."""

    def __init__(self, cfg, channels: int = 1, hop: Optional[int] = None,
                 normalise: str = "floor", threshold: Optional[float] = None, threads: int = 1,
                 floor_alpha: Optional[float] = None, floor_clip: Optional[float] = None,
                 floor_hold: Optional[int] = None, frame: Optional[Frame] = None) -> None:
        self.lib = lib = cfg._lib
        lib.require(STREAM)
        if normalise not in NORMALISE:
            raise ValueError(f"normalise must be one of {sorted(NORMALISE)}, not {normalise!r}")
        values = {"channels": channels, "threads": threads, "hop": hop, "floor_hold": floor_hold}
        ints = {k: as_int(v, k, *_RANGES[k]) for k, v in values.items() if v is not None}
        reals = {k: as_real(v, k) for k, v in (("threshold", threshold),
                                               ("floor_alpha", floor_alpha),
                                               ("floor_clip", floor_clip)) if v is not None}
        self.cfg = cfg
        sc = StreamConfigStruct()
        lib.dll.crpfb_stream_config_default(byref(sc), byref(cfg.struct))
        sc.normalise = NORMALISE[normalise]
        for k, v in {**ints, **reals}.items():
            setattr(sc, k, v)
        lib.check(lib.dll.crpfb_stream_config_check(byref(cfg.struct), byref(sc)),
                  "crpfb_stream_config_check")
        self.sc = sc
        self.channels = sc.channels
        self.hop = sc.hop
        nbytes = int(lib.dll.crpfb_stream_workspace_size(byref(cfg.struct), byref(sc)))
        self._ws, self._ws_addr = aligned_bytes(nbytes)
        self._s, self._addr = aligned_bytes(int(lib.dll.crpfb_stream_sizeof()))
        lib.check(lib.dll.crpfb_stream_init(self._addr, byref(cfg.struct), byref(sc),
                                            self._ws_addr, nbytes, None, None),
                  "crpfb_stream_init")
        self._events = Events(cfg, self.channels, frame)
        self._closed: List[Event] = []

    def _results(self):
        out = []
        wr = self.lib.WindowResultStruct()
        for c in range(self.channels):
            self.lib.check(self.lib.dll.crpfb_stream_result(self._addr, c, byref(wr)),
                           "crpfb_stream_result")
            self._closed += self._events.push(wr)
            out.append(_copy(wr, self.lib))
        return out

    def push(self, chunk) -> List[Window]:
        """Push one chunk ((n,) or (channels, n) complex); the windows it completed."""
        bufs = self._channels(chunk)
        n = bufs[0].size // 2
        ptrs = (c_void_p * self.channels)()
        used = c_size_t()
        done, out = 0, []
        while done < n:
            for c, b in enumerate(bufs):
                ptrs[c] = b.ctypes.data + 2 * done * b.itemsize
            self.lib.check(self.lib.dll.crpfb_stream_push(self._addr, ptrs, n - done,
                                                          byref(used)), "crpfb_stream_push")
            done += used.value
            if self.lib.dll.crpfb_stream_ready(self._addr):
                out.extend(self._results())
        return out

    def flush(self) -> List[Window]:
        """End of the stream: the last window ending at the last sample, if any
        (the open events close too: pop_events)."""
        self.lib.check(self.lib.dll.crpfb_stream_flush(self._addr), "crpfb_stream_flush")
        out = self._results() if self.lib.dll.crpfb_stream_ready(self._addr) else []
        self._closed += self._events.flush()
        return out

    def pop_events(self) -> List[Event]:
        """The events closed since the last call, in the order they closed (a
        channel's in order of start); flush closes the open ones. They are
        kept until taken: call it as often as push on a long stream."""
        out, self._closed = self._closed, []
        return out

    def _channels(self, chunk):
        z = chunk_array(chunk, self.channels)
        return [np.ascontiguousarray(row, dtype=self.lib.cdtype).view(self.lib.dtype) for row in z]


def _copy(wr, lib):
    w = Window()
    w.start = int(wr.start)
    w.channel = int(wr.channel)
    w.status = int(wr.status)
    w.error = lib.status_name(wr.status) if wr.status != 0 else None
    w.metric = float(wr.metric)
    w.psi = float(wr.psi)
    w.noise_power = float(wr.noise_power)
    w.threshold = float(wr.threshold)
    w.detected = bool(wr.detected)
    w.winner = w.freq = w.chirp = None
    w.front_end_linear = False
    if wr.status == 0:
        r = wr.res.contents
        w.front_end_linear = bool(r.front_end_linear)
        pk = r.blocks * r.subs_per_block
        w.winner = np.ctypeslib.as_array(r.winner, shape=(r.blocks,)).astype(np.int64)
        w.freq = np.ctypeslib.as_array(r.freq, shape=(pk,)).copy()
        w.chirp = np.ctypeslib.as_array(r.chirp, shape=(pk,)).copy()
    return w


def _settings(detector, hop, normalise, threshold, pfa, noise_shape, threads, channels, floor):
    """The checked settings of stream() and stream_events(): (cfg, channels, Stream's keywords)."""
    cfg = detector.cfg
    if channels is not None:
        channels = as_int(channels, "channels", *_RANGES["channels"])
    for k, v in (("hop", hop), ("threads", threads), ("floor_hold", floor.get("floor_hold"))):
        if v is not None:
            as_int(v, k, *_RANGES[k])
    if normalise not in NORMALISE:
        raise ValueError(f"normalise must be one of {sorted(NORMALISE)}, not {normalise!r}")
    unknown = set(floor) - {"floor_alpha", "floor_clip", "floor_hold"}
    if unknown:
        raise TypeError(f"stream() got unexpected settings {sorted(unknown)}")
    if threshold is None and pfa is not None:
        threshold = threshold_lookup(cfg, pfa, noise_shape, method="auto")
    return cfg, channels, dict(hop=hop, normalise=normalise, threshold=threshold,
                               threads=threads, **floor)


def stream(detector, chunks: Iterable, hop: Optional[int] = None, normalise: str = "floor",
           threshold: Optional[float] = None, pfa: Optional[float] = None,
           noise_shape: float = 1.0, threads: int = 1, channels: Optional[int] = None,
           **floor) -> Iterator[Window]:
    """Windows of every channel over an iterable of chunks (a generator).

    The detector's configuration is used; the threshold is `threshold`, or the
    table's for `pfa` (and `noise_shape`), or +inf (metrics only). The number of
    channels is that of the first chunk unless given. The settings are checked
    before the first chunk is read."""
    cfg, channels, settings = _settings(detector, hop, normalise, threshold, pfa, noise_shape,
                                        threads, channels, floor)
    return _windows(cfg, chunks, channels, settings)


def stream_events(detector, chunks: Iterable, hop: Optional[int] = None, normalise: str = "floor",
           threshold: Optional[float] = None, pfa: Optional[float] = None,
           noise_shape: float = 1.0, threads: int = 1, channels: Optional[int] = None,
           frame: Optional[Frame] = None, **floor) -> Iterator[Event]:
    """The events of every channel over an iterable of chunks (a generator),
    each when it closes: the settings of stream(), and frame (the input's
    Frame: its rate, the mix taken off, its centre frequency)."""
    if frame is not None and not isinstance(frame, Frame):
        raise TypeError(f"frame must be a crpfb.Frame, not {type(frame).__name__}")
    cfg, channels, settings = _settings(detector, hop, normalise, threshold, pfa, noise_shape,
                                        threads, channels, floor)
    return _events(cfg, chunks, channels, dict(settings, frame=frame))


def _events(cfg, chunks, channels, settings):
    s = None
    for chunk in chunks:
        if s is None:
            nch = channels if channels is not None else chunk_array(chunk).shape[0]
            s = Stream(cfg, channels=nch, **settings)
        s.push(chunk)
        yield from s.pop_events()
    if s is not None:
        s.flush()
        yield from s.pop_events()


def _windows(cfg, chunks, channels, settings):
    s = None
    for chunk in chunks:
        if s is None:
            nch = channels if channels is not None else chunk_array(chunk).shape[0]
            s = Stream(cfg, channels=nch, **settings)
        windows = s.push(chunk)
        s.pop_events()          # windows only: the events are not kept
        yield from windows
    if s is not None:
        yield from s.flush()
