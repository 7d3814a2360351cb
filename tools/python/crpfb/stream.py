"""Streams of chunks through the C stream layer (include/crpfb/crpfb_stream.h).

    import crpfb
    det = crpfb.Detector(crpfb.Config.sim2())
    for w in det.stream(chunks, pfa=1e-3):          # chunks: complex arrays, any lengths
        print(w.start, w.channel, w.metric, w.detected, w.freq)

A chunk is a 1-D complex array (one channel) or a 2-D array (channels, n).
Windows start every `hop` samples (default a quarter window); the last one
ends at the last sample (the stream's flush). The metric is Psi over the
noise power of the normaliser ("floor" by default, "energy", "none").

    crpfb.threshold_lookup(cfg, 1e-3)               # the table's threshold
    z, rate = crpfb.read_sigmf("rec.sigmf-meta")    # with the sigmf package
"""

from ctypes import (POINTER, Structure, byref, c_double, c_int, c_int32, c_size_t, c_uint,
                    c_uint32, c_uint64, c_void_p)

import numpy as np

from . import binding

NORMALISE = {"none": 0, "energy": 1, "floor": 2}
_METHODS = {"gev": 0, "empirical": 1}


class _StreamConfig(Structure):
    _fields_ = [("hop", c_size_t), ("channels", c_uint32), ("normalise", c_int32),
                ("threshold", c_double), ("floor_alpha", c_double), ("floor_clip", c_double),
                ("floor_hold", c_uint32), ("threads", c_uint)]


def _structs(lib):
    """The window result with a pointer to the result's leading fields."""
    R = lib.real

    class ResultHead(Structure):  # crpfb_result
        _fields_ = [("metric", c_double), ("threshold", c_double), ("detected", c_int),
                    ("blocks", c_uint32), ("subs_per_block", c_uint32),
                    ("winner", POINTER(c_uint32)), ("freq", POINTER(R)), ("chirp", POINTER(R)),
                    ("local", POINTER(R)), ("dcost", POINTER(R))]

    class WindowResult(Structure):  # crpfb_window_result
        _fields_ = [("start", c_uint64), ("channel", c_uint32), ("status", c_int),
                    ("metric", c_double), ("psi", c_double), ("noise_power", c_double),
                    ("threshold", c_double), ("detected", c_int), ("res", POINTER(ResultHead))]

    return WindowResult


def _declare(lib):
    if getattr(lib, "_stream_declared", False):
        return
    d = lib.dll
    cfgp = POINTER(binding._ConfigStruct)
    scp = POINTER(_StreamConfig)
    lib.WindowResultStruct = _structs(lib)
    sig = {
        "crpfb_stream_config_default": (None, [scp, cfgp]),
        "crpfb_stream_config_check": (c_int, [cfgp, scp]),
        "crpfb_stream_workspace_size": (c_size_t, [cfgp, scp]),
        "crpfb_stream_sizeof": (c_size_t, []),
        "crpfb_stream_init": (c_int, [c_void_p, cfgp, scp, c_void_p, c_size_t, c_void_p,
                                      c_void_p]),
        "crpfb_stream_push": (c_int, [c_void_p, POINTER(c_void_p), c_size_t, POINTER(c_size_t)]),
        "crpfb_stream_ready": (c_int, [c_void_p]),
        "crpfb_stream_result": (c_int, [c_void_p, c_uint32, POINTER(lib.WindowResultStruct)]),
        "crpfb_stream_flush": (c_int, [c_void_p]),
        "crpfb_threshold_lookup": (c_int, [cfgp, c_double, c_double, c_int, POINTER(lib.real)]),
    }
    missing = [n for n in sig if not hasattr(d, n)]
    if missing:
        raise binding.CrpfbAbiError(f"crpfb: {lib.path} lacks " + ", ".join(missing))
    for name, (res, args) in sig.items():
        fn = getattr(d, name)
        fn.restype = res
        fn.argtypes = args
    lib._stream_declared = True


def threshold_lookup(cfg, pfa, noise_shape=1.0, method="gev"):
    """crpfb_threshold_lookup: the precomputed threshold for cfg (a Config) under
    noise of this shape (1 Gaussian, 0.5 CGG) at pfa. CrpfbError
    CRPFB_E_NO_TABLE_ENTRY for a configuration the table does not hold."""
    lib = cfg._lib
    _declare(lib)
    if method not in _METHODS:
        raise ValueError(f"method must be one of {sorted(_METHODS)}")
    out = lib.real()
    lib.check(lib.dll.crpfb_threshold_lookup(byref(cfg.struct), float(noise_shape), float(pfa),
                                             _METHODS[method], byref(out)),
              "crpfb_threshold_lookup")
    return float(out.value)


class Window:
    """One window of one channel, copied out of the stream."""

    __slots__ = ("start", "channel", "status", "error", "metric", "psi", "noise_power",
                 "threshold", "detected", "winner", "freq", "chirp")

    def __repr__(self):
        if self.error:
            return f"Window(start={self.start}, channel={self.channel}, error={self.error})"
        return (f"Window(start={self.start}, channel={self.channel}, metric={self.metric:.6g}, "
                f"detected={self.detected})")


class Stream:
    """A crpfb_stream in poll mode over its own workspace."""

    def __init__(self, cfg, channels=1, hop=None, normalise="floor", threshold=None,
                 threads=1, floor_alpha=None, floor_clip=None, floor_hold=None):
        self.lib = lib = cfg._lib
        _declare(lib)
        if normalise not in NORMALISE:
            raise ValueError(f"normalise must be one of {sorted(NORMALISE)}")
        self.cfg = cfg
        sc = _StreamConfig()
        lib.dll.crpfb_stream_config_default(byref(sc), byref(cfg.struct))
        sc.channels = int(channels)
        sc.normalise = NORMALISE[normalise]
        sc.threads = int(threads)
        if hop is not None:
            sc.hop = int(hop)
        if threshold is not None:
            sc.threshold = float(threshold)
        for name, v in (("floor_alpha", floor_alpha), ("floor_clip", floor_clip),
                        ("floor_hold", floor_hold)):
            if v is not None:
                setattr(sc, name, v)
        lib.check(lib.dll.crpfb_stream_config_check(byref(cfg.struct), byref(sc)),
                  "crpfb_stream_config_check")
        self.sc = sc
        self.channels = sc.channels
        self.hop = sc.hop
        nbytes = int(lib.dll.crpfb_stream_workspace_size(byref(cfg.struct), byref(sc)))
        self._ws = _aligned(nbytes)
        self._s = _aligned(int(lib.dll.crpfb_stream_sizeof()))
        lib.check(lib.dll.crpfb_stream_init(self._s.ctypes.data, byref(cfg.struct), byref(sc),
                                            self._ws.ctypes.data, nbytes, None, None),
                  "crpfb_stream_init")

    def _results(self):
        out = []
        wr = self.lib.WindowResultStruct()
        for c in range(self.channels):
            self.lib.check(self.lib.dll.crpfb_stream_result(self._s.ctypes.data, c, byref(wr)),
                           "crpfb_stream_result")
            out.append(_copy(wr, self.lib))
        return out

    def push(self, chunk):
        """Push one chunk; returns the list of windows it completed."""
        bufs = self._channels(chunk)
        n = bufs[0].size // 2
        ptrs = (c_void_p * self.channels)()
        used = c_size_t()
        done, out = 0, []
        while done < n:
            for c, b in enumerate(bufs):
                ptrs[c] = b.ctypes.data + 2 * done * b.itemsize
            self.lib.check(self.lib.dll.crpfb_stream_push(self._s.ctypes.data, ptrs, n - done,
                                                          byref(used)), "crpfb_stream_push")
            done += used.value
            if self.lib.dll.crpfb_stream_ready(self._s.ctypes.data):
                out.extend(self._results())
        return out

    def flush(self):
        """End of the stream: the last window ending at the last sample, if any."""
        self.lib.check(self.lib.dll.crpfb_stream_flush(self._s.ctypes.data), "crpfb_stream_flush")
        return self._results() if self.lib.dll.crpfb_stream_ready(self._s.ctypes.data) else []

    def _channels(self, chunk):
        z = np.asarray(chunk)
        if z.ndim == 1:
            z = z[None, :]
        if z.ndim != 2 or z.shape[0] != self.channels:
            raise ValueError(f"a chunk is (channels={self.channels}, n) or (n,) for one channel; "
                             f"got shape {np.shape(chunk)}")
        if not np.iscomplexobj(z):
            raise TypeError("chunks are complex arrays")
        return [np.ascontiguousarray(row, dtype=self.lib.cdtype).view(self.lib.dtype) for row in z]


def _aligned(nbytes, align=64):
    raw = np.zeros(nbytes + align, dtype=np.uint8)
    off = (-raw.ctypes.data) % align
    return raw[off:off + nbytes]  # the view keeps raw alive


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
    if wr.status == 0:
        r = wr.res.contents
        pk = r.blocks * r.subs_per_block
        w.winner = np.ctypeslib.as_array(r.winner, shape=(r.blocks,)).astype(np.int64)
        w.freq = np.ctypeslib.as_array(r.freq, shape=(pk,)).copy()
        w.chirp = np.ctypeslib.as_array(r.chirp, shape=(pk,)).copy()
    return w


def stream(detector, chunks, hop=None, normalise="floor", threshold=None, pfa=None,
           noise_shape=1.0, threads=1, channels=None, **floor):
    """Windows of every channel over an iterable of chunks (a generator).

    The detector's configuration is used; the threshold is `threshold`, or the
    table's for `pfa` (and `noise_shape`), or +inf (metrics only). The number of
    channels is that of the first chunk unless given."""
    cfg = detector.cfg
    if threshold is None and pfa is not None:
        threshold = threshold_lookup(cfg, pfa, noise_shape)
    it = iter(chunks)
    s = None
    for chunk in it:
        if s is None:
            nch = channels if channels is not None else (1 if np.ndim(chunk) == 1
                                                         else np.shape(chunk)[0])
            s = Stream(cfg, channels=nch, hop=hop, normalise=normalise, threshold=threshold,
                       threads=threads, **floor)
        yield from s.push(chunk)
    if s is not None:
        yield from s.flush()


def read_sigmf(path):
    """Samples and sample rate of a SigMF recording (the sigmf package):
    (n,) complex for one channel, (channels, n) for more."""
    from sigmf import sigmffile
    f = sigmffile.fromfile(str(path))
    z = np.asarray(f.read_samples())
    rate = f.get_global_field("core:sample_rate")
    nch = f.get_global_field("core:num_channels") or 1
    if nch > 1:
        z = z.reshape(-1, nch).T if z.ndim == 1 else z.T
    return z, rate
