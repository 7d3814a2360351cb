"""Config and Detector: the detector of libcrpfb (include/crpfb/crpfb_detector.h).

    import crpfb
    cfg = crpfb.Config.sim2(filters=500, seed=7)
    det = crpfb.Detector(cfg)   # threshold: the table's for cfg at pfa 1e-3, Gaussian noise
    res = det.process(z)        # z: complex numpy array, crpfb_window_length samples
    res.metric, res.winner, res.freq, res.chirp, res.local, res.if_curve
    many = det.process_many(Z)  # Z: windows x samples; many.metric, .winner, .detected

The library handle, its ABI and struct checks and the C signatures live in
crpfb._lib (re-exported here: Library, library, load, CrpfbError, ...). The
detector itself is opaque: crpfb_detector_sizeof() bytes the binding never
looks into.

Config keeps flat keyword names (front_end_shape, grid_df, followup_candidates,
resampler, backward, chain_df, ...) over the nested C option structs
(front_end.shape, grid.df, followup.candidates, crpf.resampler, fb.backward,
chain.df, ...): CONFIG_C_NAMES maps one to the other.

Thresholds: a decision needs a threshold. Detector(threshold=V) sets one
(float("inf"): never detect, metrics only); without one the Detector takes
the table's for its configuration (crpfb_threshold_lookup at `pfa`, default
1e-3, and `noise_shape`, default 1: Gaussian, as crpfb-detect does); when the
table has none, process, process_many and process_raw raise
NoThresholdError until set_threshold is called. metric and features need no
threshold.

Arguments are checked before they reach C: integers go through
crpfb._checks.as_int (TypeError for a bool, a float or a string; ValueError
outside the C type's range), reals through as_real; values the C type can
hold go to C, which refuses bad ones with its status (CrpfbError).

Threads: one Detector holds one window at a time in its workspace, and ctypes
releases the GIL during the C call, so every call on a Detector takes the
Detector's lock: calls from several Python threads run one after the other,
never interleaved. For windows in parallel use one Detector per thread (or
set_threads, which splits the bank of one window over C threads).
"""

import ctypes
import os
import threading
import weakref
from ctypes import POINTER, byref, c_void_p
from typing import Dict, List, Optional, Union

import numpy as np

from ._checks import U32, UINT, SIZE, as_int, as_real
from ._lib import (  # noqa: F401 (re-exported: the binding's old home of these names)
    ABI_VERSION, CONFIG_SPEC, SAMPLE_MAX, STATUS_NAMES, F64, KIND_RANGE, ConfigStruct,
    CrpfbAbiError, CrpfbError, Library, aligned_bytes, default_library_path, flat_names,
    library, load, lib_or_default)
from .constants import (  # noqa: F401 (re-exported)
    PRIOR_FULL, PRIOR_COND1, PRIOR_COND2, PRIOR_COND3,
    EVAL_EXACT, EVAL_GRID, ALGO_BANK, ALGO_FB_CRPF,
    ALGO_CHIRPLET_CHAIN, RESAMPLE_MULTINOMIAL, RESAMPLE_SYSTEMATIC, RESAMPLE_LOCAL,
    RESAMPLE_RNA, RESAMPLE_IMH, BACKWARD_COPY, BACKWARD_GAUSS,
    TV_CURVE, TV_FREQ, TV_CHIRP)
from .stream import stream
from .thresholds import DEFAULT_NOISE_SHAPE, DEFAULT_PFA, table_threshold

_ConfigStruct = ConfigStruct  # its old name
_lib = lib_or_default         # its old name (crpfb.hull imports it from here)


class NoThresholdError(CrpfbError):
    """A decision was asked of a Detector that has no threshold."""

    def __init__(self, what: str) -> None:
        RuntimeError.__init__(
            self, f"{what}: the Detector has no threshold and the table has none for its "
            "configuration; set one with Detector(cfg, threshold=V) or det.set_threshold(V), "
            "from the table with Detector(cfg, pfa=P, noise_shape=S), or "
            "threshold=float('inf') for metrics only (never detect)")
        self.status = -58
        self.name = "CRPFB_E_NO_TABLE_ENTRY"
        self.func = what


# The C name of every flat Config field: the C struct nests the options.
_NESTED_FLAT = {"front_end": "front_end_", "grid": "grid_", "followup": "followup_",
                "crpf": "", "fb": "", "chain": "chain_", "whiten": "whiten_"}


def _flat(c_name):
    if "." not in c_name:
        return c_name
    group, leaf = c_name.split(".", 1)
    return _NESTED_FLAT[group] + leaf


def _kinds(spec, prefix=""):
    out = {}
    for entry in spec:
        if isinstance(entry[1], tuple):
            out.update(_kinds(entry[1], f"{prefix}{entry[0]}."))
        else:
            out[prefix + entry[0]] = entry[1]
    return out


CONFIG_C_NAMES: Dict[str, str] = {_flat(n): n for n in flat_names(CONFIG_SPEC)}
CONFIG_FIELDS: List[str] = list(CONFIG_C_NAMES)
_CONFIG_KINDS = {_flat(n): k for n, k in _kinds(CONFIG_SPEC).items()}


def _config_value(name, value):
    kind = _CONFIG_KINDS[name]
    return as_real(value, name) if kind == F64 else as_int(value, name, *KIND_RANGE[kind])


def _get(s, c_name):
    for part in c_name.split(".")[:-1]:
        s = getattr(s, part)
    return getattr(s, c_name.rsplit(".", 1)[-1])


def _set(s, c_name, value):
    for part in c_name.split(".")[:-1]:
        s = getattr(s, part)
    setattr(s, c_name.rsplit(".", 1)[-1], value)


class Config:
    """A crpfb_config; attributes are the flat field names (CONFIG_FIELDS).

    Config.sim1(), .sim2(), .sim3(), .beyond_paper() start from the library's
    presets and take keyword overrides: Config.sim2(filters=1, particles=400,
    prior=PRIOR_FULL). Values are checked against the C field's type
    (TypeError, ValueError); crpfb_config_check judges the rest (Config.check,
    Detector).
    """

    def __init__(self, lib: Optional[Library] = None, **overrides) -> None:
        self._lib = lib_or_default(lib)
        self._s = ConfigStruct()
        self._lib.dll.crpfb_config_default(byref(self._s))
        self.update(**overrides)

    @classmethod
    def _preset(cls, fn, lib, overrides):
        self = cls.__new__(cls)
        self._lib = lib_or_default(lib)
        self._s = ConfigStruct()
        getattr(self._lib.dll, fn)(byref(self._s))
        self.update(**overrides)
        return self

    @classmethod
    def default(cls, lib: Optional[Library] = None, **kw) -> "Config":
        """crpfb_config_default (sim2) with keyword overrides."""
        return cls._preset("crpfb_config_default", lib, kw)

    @classmethod
    def sim1(cls, lib: Optional[Library] = None, **kw) -> "Config":
        """crpfb_config_sim1: the paper's first experiment, with keyword overrides."""
        return cls._preset("crpfb_config_sim1", lib, kw)

    @classmethod
    def sim2(cls, lib: Optional[Library] = None, **kw) -> "Config":
        """crpfb_config_sim2: the paper's second experiment, with keyword overrides."""
        return cls._preset("crpfb_config_sim2", lib, kw)

    @classmethod
    def sim3(cls, lib: Optional[Library] = None, **kw) -> "Config":
        """crpfb_config_sim3: the paper's third experiment, with keyword overrides."""
        return cls._preset("crpfb_config_sim3", lib, kw)

    @classmethod
    def best(cls, geometry: str = "sim2", lib: Optional[Library] = None, **kw) -> "Config":
        """crpfb_config_best_sim1/2/3: the library's best detector for the
        geometry ("sim1", "sim2" or "sim3"), needing no noise model (adaptive
        front end, bank, follow-up); its table thresholds need no calibration."""
        if geometry not in ("sim1", "sim2", "sim3"):
            raise ValueError(f"geometry must be 'sim1', 'sim2' or 'sim3', not {geometry!r}")
        return cls._preset(f"crpfb_config_best_{geometry}", lib, kw)

    @classmethod
    def beyond_paper(cls, lib: Optional[Library] = None, **kw) -> "Config":
        """crpfb_config_beyond_paper: sim2 with the follow-up and the front end
        for CGG(0.5) noise (== sim2(**BEYOND_PAPER))."""
        return cls._preset("crpfb_config_beyond_paper", lib, kw)

    def update(self, **kw) -> "Config":
        """Set fields by flat name; all are checked before any is set."""
        for k in kw:
            if k not in CONFIG_C_NAMES:
                raise TypeError(f"crpfb_config has no field {k!r}")
        values = {k: _config_value(k, v) for k, v in kw.items()}
        for k, v in values.items():
            _set(self._s, CONFIG_C_NAMES[k], v)
        return self

    def replace(self, **kw) -> "Config":
        """A copy with some fields changed."""
        new = Config._preset("crpfb_config_default", self._lib, {})
        ctypes.memmove(byref(new._s), byref(self._s), ctypes.sizeof(ConfigStruct))
        return new.update(**kw)

    def __getattr__(self, name):
        if name in CONFIG_C_NAMES:
            return _get(self._s, CONFIG_C_NAMES[name])
        raise AttributeError(name)

    def __setattr__(self, name, value):
        if name in CONFIG_C_NAMES:
            _set(self._s, CONFIG_C_NAMES[name], _config_value(name, value))
        else:
            object.__setattr__(self, name, value)

    def as_dict(self) -> Dict[str, Union[int, float]]:
        """Every field by its flat name."""
        return {k: _get(self._s, c) for k, c in CONFIG_C_NAMES.items()}

    def __repr__(self):
        return "Config(" + ", ".join(f"{k}={v!r}" for k, v in self.as_dict().items()) + ")"

    def check(self) -> "Config":
        """Raise CrpfbError for a bad configuration."""
        self._lib.check(self._lib.dll.crpfb_config_check(byref(self._s)), "crpfb_config_check")
        return self

    @property
    def window_length(self) -> int:
        """crpfb_window_length: complex samples per window (0 for a bad configuration)."""
        return int(self._lib.dll.crpfb_window_length(byref(self._s)))

    @property
    def workspace_size(self) -> int:
        """crpfb_workspace_size: bytes of workspace (0 for a bad configuration)."""
        return int(self._lib.dll.crpfb_workspace_size(byref(self._s)))

    @property
    def struct(self) -> ConfigStruct:
        """The C struct (ctypes) this Config holds."""
        return self._s


KERNELS = {"auto": 0, "scalar": 1, "sse2": 2, "avx2": 3, "avx512": 4, "neon": 5, "mve": 6}


def kernels_available(lib: Optional[Library] = None) -> List[str]:
    """Names of the kernels the library has and this CPU runs."""
    lib = lib or library()
    return [n for n, k in KERNELS.items() if k != 0 and lib.dll.crpfb_kernel_available(k)]


_RESULT_ARRAYS = ("winner", "freq", "chirp", "local", "dcost", "if_curve")


class Result:
    """Output of one window: metric, tv, threshold, detected, front_end_shape
    (the front end's shape for the window, estimated when adaptive; 0 without
    a front end), front_end_linear (True: the window went through the linear
    front end at the told noise power, front_end_known_power); the arrays winner,
    freq, chirp, local, dcost and if_curve (the per-sample IF of the track,
    None when process was asked for none).

    The arrays are read from the workspace when first used (copies: they stay
    valid whatever the Detector does next); a Result still alive when its
    Detector processes the next window takes its copies first. A Result keeps
    its Detector alive.
    """

    __slots__ = ("metric", "tv", "threshold", "detected", "front_end_shape",
                 "front_end_linear", "_det", "_want_curve", "_arrays", "__weakref__")

    def __init__(self, det, metric, threshold, detected, want_curve, tv=0.0, front_end_shape=0.0,
                 front_end_linear=False):
        self.metric = metric
        self.tv = tv
        self.front_end_shape = front_end_shape
        self.front_end_linear = front_end_linear
        self.threshold = threshold
        self.detected = detected
        self._det = det
        self._want_curve = want_curve
        self._arrays = {}

    def _take(self):
        """Copy the arrays not copied yet out of the workspace (the caller holds
        the lock, and the workspace still holds this result)."""
        for name in _RESULT_ARRAYS:
            if name not in self._arrays:
                self._arrays[name] = self._det._copy_array(name, self._want_curve)

    def _get(self, name):
        a = self._arrays.get(name)
        if a is None and name not in self._arrays:
            with self._det._lock:
                # still the Detector's current result: a Result older than that
                # was given all its copies before the next window
                if name not in self._arrays:
                    self._arrays[name] = self._det._copy_array(name, self._want_curve)
                a = self._arrays[name]
        return a

    winner = property(lambda self: self._get("winner"),
                      doc="The winning filter of every block (int64, blocks): the bank's least "
                          "cost, or with the follow-up its best candidate (crpfb_result).")
    freq = property(lambda self: self._get("freq"),
                    doc="The track's frequency per subinterval (Hz, blocks x subintervals); "
                        "with the follow-up, its best candidate's refined model.")
    chirp = property(lambda self: self._get("chirp"),
                     doc="The track's chirp rate per subinterval (Hz/s).")
    local = property(lambda self: self._get("local"),
                     doc="|<z_k, h(f_k, c_k)>|^2 along the track per subinterval (without "
                         "the follow-up Psi is their sum).")
    dcost = property(lambda self: self._get("dcost"),
                     doc="The track's cost increment per subinterval (||z_k||^2 - local).")
    if_curve = property(lambda self: self._get("if_curve"),
                        doc="The track's per-sample IF (None when process was asked for none).")

    def __repr__(self):
        return (f"Result(metric={self.metric:.6g}, detected={self.detected}, "
                f"winner={self.winner.tolist()})")


class BatchResult:
    """Output of Detector.process_many: per window the metric (float64), the
    decision (bool), the winner of every block (int64, windows x blocks) and
    front_end_linear (bool: Result.front_end_linear)."""

    __slots__ = ("metric", "detected", "winner", "front_end_linear")

    def __init__(self, metric, detected, winner, front_end_linear=None):
        self.metric = metric
        self.detected = detected
        self.winner = winner
        self.front_end_linear = (np.zeros(metric.shape[0], dtype=bool)
                                 if front_end_linear is None else front_end_linear)

    def __len__(self):
        return self.metric.shape[0]

    def __repr__(self):
        return f"BatchResult({len(self)} windows, {int(self.detected.sum())} detected)"


_aligned_bytes = aligned_bytes  # its old name


class Detector:
    """crpfb_detector with its own workspace (aligned numpy buffers).

    Detector(cfg, threshold=None, threads=None, lib=None, kernel=None,
    pfa=1e-3, noise_shape=1.0, **overrides): cfg (default Config.default())
    with overrides; the threshold V_T (float("inf"): never detect), else the
    table's for the configuration at pfa under noise of noise_shape (see the
    module notes); threads for set_threads; kernel for set_kernel (default
    $CRPFB_KERNEL, else crpfb_init's choice).

    Calls on one Detector are serialised by its lock (see the module notes);
    the window is copied into a buffer of the Detector, converted to the
    library's real type, before the C call.
    """

    def __init__(self, cfg: Optional[Config] = None, threshold: Optional[float] = None,
                 threads: Optional[int] = None, lib: Optional[Library] = None,
                 kernel: Optional[str] = None, pfa: Optional[float] = None,
                 noise_shape: float = DEFAULT_NOISE_SHAPE, **overrides) -> None:
        if threshold is not None:
            threshold = as_real(threshold, "threshold")
        if threads is not None:
            threads = as_int(threads, "threads", *UINT)
        if cfg is None:
            cfg = Config.default(lib=lib)
        if overrides:
            cfg = cfg.replace(**overrides)
        self.lib = lib if lib is not None else cfg._lib
        lib = self.lib
        cfg_s = ConfigStruct()
        ctypes.memmove(byref(cfg_s), byref(cfg.struct), ctypes.sizeof(ConfigStruct))
        self.cfg = cfg.replace() if cfg._lib is lib else Config._preset(
            "crpfb_config_default", lib, cfg.as_dict())
        lib.check(lib.dll.crpfb_config_check(byref(cfg_s)), "crpfb_config_check")
        nbytes = int(lib.dll.crpfb_workspace_size(byref(cfg_s)))
        if nbytes == 0:
            raise CrpfbError(-2, "CRPFB_E_ARGUMENT", "crpfb_workspace_size")
        self._lock = threading.RLock()
        self._ws, ws_addr = aligned_bytes(nbytes)
        self._det_mem, self._det = aligned_bytes(lib.detector_size)  # opaque crpfb_detector
        lib.check(lib.dll.crpfb_init(self._det, byref(cfg_s), ws_addr, nbytes, None),
                  "crpfb_init")
        self.window_length = n = int(lib.dll.crpfb_window_length(byref(cfg_s)))
        self.P = cfg_s.blocks
        self.K = cfg_s.subs_per_block
        self.M = 1 if cfg_s.algorithm == ALGO_CHIRPLET_CHAIN else cfg_s.filters
        self.N = cfg_s.particles
        self.workspace_bytes = nbytes
        # the window buffer: complex and interleaved views of the same memory
        self._zmem, self._zaddr = aligned_bytes(2 * n * np.dtype(lib.dtype).itemsize)
        self._zr = self._zmem.view(lib.dtype)
        self._zc = self._zmem.view(lib.cdtype)
        self._res = lib.ResultStruct()
        self._res_ref = byref(self._res)
        self._process_fn = lib.dll.crpfb_process
        self._views = None      # numpy views of the result arrays in the workspace
        self._live = None       # weak reference to the last Result
        self._has_result = False
        self._threshold = None  # None: no threshold, decisions refused
        if threshold is None:
            # the table's, as crpfb-detect: a pfa asked for must be in the table
            threshold = table_threshold(self.cfg, DEFAULT_PFA if pfa is None else pfa,
                                        noise_shape)
            if threshold is None and pfa is not None:
                raise NoThresholdError(f"Detector(pfa={pfa}, noise_shape={noise_shape})")
        if threshold is not None:
            self.set_threshold(threshold)
        if threads is not None:
            self.set_threads(threads)
        # kernel=None: $CRPFB_KERNEL when set (the test suite runs once per
        # kernel that way), else crpfb_init's choice
        kernel = kernel if kernel is not None else os.environ.get("CRPFB_KERNEL")
        if kernel:
            self.set_kernel(kernel)

    # Settings
    def set_threshold(self, v: float) -> None:
        """Set V_T: a window is detected when its metric exceeds it
        (float("inf"): never; NaN is refused by C)."""
        v = as_real(v, "threshold")
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_set_threshold(self._det, v), "crpfb_set_threshold")
            self._threshold = v

    def set_noise_power(self, p: float) -> None:
        """The noise power per sample of the windows that follow, for a
        configuration with front_end_known_power=1 (ignored otherwise): > 0,
        or 0 for not known (every window by rank); 1 after construction.
        Negative, NaN or inf: CrpfbError (CRPFB_E_ARGUMENT)."""
        p = as_real(p, "noise power")
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_set_noise_power(self._det, p),
                           "crpfb_set_noise_power")

    @property
    def threshold(self) -> Optional[float]:
        """The threshold V_T, or None when none is set (decisions refused)."""
        return self._threshold

    def set_threads(self, threads: int) -> None:
        """Split the bank of one window over this many C threads
        (CRPFB_E_THREADS beyond the build's maximum)."""
        threads = as_int(threads, "threads", *UINT)
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_set_threads(self._det, threads),
                           "crpfb_set_threads")

    def set_kernel(self, name: str) -> None:
        """Force the compiled kernel ("scalar", "sse2", "avx2", "avx512",
        "neon", "mve", or "auto"); CrpfbError CRPFB_E_KERNEL when it is absent."""
        if name not in KERNELS:
            raise ValueError(f"unknown kernel {name!r}; one of {sorted(KERNELS)}")
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_set_kernel(self._det, KERNELS[name]),
                           "crpfb_set_kernel")

    @property
    def kernel(self) -> str:
        """Name of the kernel this detector runs."""
        with self._lock:
            return self.lib.dll.crpfb_kernel_name(self.lib.dll.crpfb_get_kernel(self._det)).decode()

    def _decision(self, what):
        if self._threshold is None:
            raise NoThresholdError(what)

    # One window
    def _load(self, z):
        """Copy window z into the Detector's buffer (caller holds the lock)."""
        z = np.asarray(z)
        if z.dtype.kind not in "cfiu":
            raise TypeError(f"a window is complex samples or interleaved reals, not {z.dtype}")
        if z.ndim != 1:
            z = z.reshape(-1)
        n = self.window_length
        if z.dtype.kind == "c":
            if z.size != n:
                self._length_error(f"{z.size} complex samples, expected {n}")
            np.copyto(self._zc, z, casting="same_kind")
        else:
            if z.size % 2:
                self._length_error(f"an odd number ({z.size}) of interleaved reals")
            if z.size != 2 * n:
                self._length_error(f"{z.size // 2} complex samples, expected {n}")
            np.copyto(self._zr, z, casting="same_kind")

    def _length_error(self, what):
        raise CrpfbError(-40, self.lib.status_name(-40), f"Detector.process ({what})")

    def _run(self):
        """crpfb_process on the loaded window (caller holds the lock)."""
        live = self._live() if self._live is not None else None
        if live is not None:
            live._take()  # the next window overwrites what it has not copied yet
        self._live = None
        st = self._process_fn(self._det, self._zaddr, self.window_length, self._res_ref)
        if st < 0:
            raise CrpfbError(st, self.lib.status_name(st), "crpfb_process")
        self._has_result = True

    def _result_views(self):
        """numpy views of the result arrays inside the workspace (the pointers
        of crpfb_result are fixed for a detector)."""
        if self._views is None:
            r, ws = self._res, self._ws
            base = ws.ctypes.data
            PK = self.P * self.K

            def view(ptr, count, dtype):
                off = ctypes.cast(ptr, c_void_p).value - base
                nb = count * np.dtype(dtype).itemsize
                if not (0 <= off and off + nb <= ws.size):
                    raise CrpfbAbiError("crpfb: a result array lies outside the workspace")
                return ws[off:off + nb].view(dtype)

            self._views = {"winner": view(r.winner, self.P, np.uint32),
                           "freq": view(r.freq, PK, self.lib.dtype),
                           "chirp": view(r.chirp, PK, self.lib.dtype),
                           "local": view(r.local, PK, self.lib.dtype),
                           "dcost": view(r.dcost, PK, self.lib.dtype)}
        return self._views

    def _copy_array(self, name, want_curve):
        """A copy of one array of the current result (caller holds the lock)."""
        if name == "if_curve":
            if not want_curve:
                return None
            curve = np.empty(self.window_length, dtype=self.lib.dtype)
            self.lib.check(self.lib.dll.crpfb_track_ifreq(
                self._det, self._res_ref, curve.__array_interface__["data"][0], curve.size),
                           "crpfb_track_ifreq")
            return curve
        v = self._result_views()[name]
        return v.astype(np.int64) if name == "winner" else v.copy()

    def process(self, z, if_curve: bool = True) -> "Result":
        """Process one window (complex samples, or interleaved reals); a Result.
        NoThresholdError when the Detector has no threshold (see set_threshold)."""
        self._decision("Detector.process")
        with self._lock:
            self._load(z)
            self._run()
            r = self._res
            out = Result(self, r.metric, r.threshold, bool(r.detected), if_curve, r.tv,
                         r.front_end_shape, bool(r.front_end_linear))
            self._live = weakref.ref(out)
        return out

    def stream(self, chunks, **kw):
        """Windows over an iterable of chunks (crpfb.stream.stream, whose
        keywords it takes: hop, normalise, threshold, pfa, noise_shape,
        threads, channels, floor_alpha, floor_clip, floor_hold)."""
        return stream(self, chunks, **kw)

    def metric(self, z) -> float:
        """Psi only (fast path for Monte Carlo; needs no threshold)."""
        with self._lock:
            self._load(z)
            self._run()
            return self._res.metric

    def features(self, z) -> tuple:
        """(Psi, TV) of one window (fast path for the FB-CRPF's hull; needs no threshold)."""
        with self._lock:
            self._load(z)
            self._run()
            return self._res.metric, self._res.tv

    # The whitening stage's background (whiten_order > 0; docs/whiten.md)
    def background_learn(self, z) -> None:
        """crpfb_background_learn: add noise-only window z (complex samples, or
        interleaved reals) to the background every later window is whitened
        by. CrpfbError CRPFB_E_WHITEN when the configuration has no
        whitening, and crpfb_process's refusals of a bad window."""
        with self._lock:
            self._load(z)
            self.lib.check(self.lib.dll.crpfb_background_learn(self._det, self._zaddr,
                                                               self.window_length),
                           "crpfb_background_learn")

    def background_reset(self) -> None:
        """crpfb_background_reset: forget the learned background (each window is
        then whitened by its own autocorrelation)."""
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_background_reset(self._det),
                           "crpfb_background_reset")

    def background_filter(self) -> tuple:
        """(a, gain, windows): the learned prediction-error filter a_0 = 1, a_1 ..
        a_order (complex, order as Levinson-Durbin reached it), its output gain
        and the windows learned. CrpfbError CRPFB_E_NO_RESULT before any."""
        p = int(self.cfg.whiten_order)
        a = np.zeros(2 * (p + 1), dtype=np.float64)
        order = ctypes.c_uint32()
        gain = ctypes.c_double()
        windows = ctypes.c_uint32()
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_background_filter(
                self._det, a.ctypes.data_as(POINTER(ctypes.c_double)), a.size, byref(order),
                byref(gain), byref(windows)), "crpfb_background_filter")
        a = a[0::2] + 1j * a[1::2]
        return a[:order.value + 1], gain.value, windows.value

    def background_lines(self) -> np.ndarray:
        """The stationary lines (Hz) the stage removes from every window, from the
        learned background. CrpfbError CRPFB_E_NO_RESULT before any."""
        n = max(int(self.cfg.whiten_order) // 2, 1)
        f = np.zeros(n, dtype=np.float64)
        count = ctypes.c_uint32()
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_background_lines(
                self._det, f.ctypes.data_as(POINTER(ctypes.c_double)), f.size, byref(count)),
                "crpfb_background_lines")
        return f[:count.value].copy()

    def process_many(self, Z) -> "BatchResult":
        """Process the windows of Z, one per row (complex samples, or
        interleaved reals): a BatchResult of metrics, decisions and winners.
        NoThresholdError when the Detector has no threshold."""
        self._decision("Detector.process_many")
        Z = np.asarray(Z)
        if Z.ndim != 2:
            raise ValueError(f"process_many takes a 2-D array (windows x samples), not {Z.ndim}-D")
        W = Z.shape[0]
        metric = np.empty(W, dtype=np.float64)
        detected = np.empty(W, dtype=bool)
        winner = np.empty((W, self.P), dtype=np.int64)
        linear = np.empty(W, dtype=bool)
        with self._lock:
            if W:
                self._load(Z[0])  # checks the length before anything runs
            views = None
            for i in range(W):
                if i:
                    self._load(Z[i])
                self._run()
                if views is None:
                    views = self._result_views()["winner"]
                metric[i] = self._res.metric
                detected[i] = self._res.detected
                linear[i] = bool(self._res.front_end_linear)
                winner[i] = views
        return BatchResult(metric, detected, winner, linear)

    def process_raw(self, z):
        """Run crpfb_process; return the C result struct (no copies): its
        arrays point into the workspace and hold until the next window. The
        struct keeps the Detector alive. NoThresholdError without a threshold."""
        self._decision("Detector.process_raw")
        with self._lock:
            self._load(z)
            self._run()
            res = self.lib.ResultStruct()
            ctypes.memmove(byref(res), self._res_ref, ctypes.sizeof(res))
            res._detector = self
            return res

    # The bank after a window
    def filter_costs(self, block: int = 0) -> np.ndarray:
        """The cumulated cost of every filter of a block after the last window."""
        block = as_int(block, "block", *U32)
        ptr = POINTER(self.lib.real)()
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_filter_costs(self._det, block, byref(ptr)),
                           "crpfb_filter_costs")
            return np.ctypeslib.as_array(ptr, shape=(self.M,)).copy()

    def filter_trajectory(self, block: int, filt: int) -> tuple:
        """(freq, chirp) per subinterval of one filter of a block after the last window."""
        block = as_int(block, "block", *U32)
        filt = as_int(filt, "filt", *U32)
        f = np.empty(self.K, dtype=self.lib.dtype)
        c = np.empty(self.K, dtype=self.lib.dtype)
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_filter_trajectory(
                self._det, block, filt,
                f.ctypes.data_as(POINTER(self.lib.real)), c.ctypes.data_as(POINTER(self.lib.real))),
                "crpfb_filter_trajectory")
        return f, c

    def if_curve_raw(self, n_out: int) -> np.ndarray:
        """crpfb_track_ifreq with a caller-chosen length (to test its checks)."""
        n_out = as_int(n_out, "n_out", *SIZE)
        curve = np.empty(max(min(n_out, self.window_length + 1), 1), dtype=self.lib.dtype)
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_track_ifreq(
                self._det, self._res_ref, curve.ctypes.data, n_out), "crpfb_track_ifreq")
        return curve[:n_out]
