"""ctypes binding of libcrpfb (include/crpfb/*.h).

The library is found in $CRPFB_LIB, else build/libcrpfb.so relative to the
repository. On load the ABI tag (crpfb_abi_get: version, size of crpfb_real,
struct sizes) is checked against the public structs mirrored here
(crpfb_config, crpfb_result); a mismatch is refused with CrpfbAbiError. The
detector itself is opaque: crpfb_detector_sizeof() bytes the binding never
looks into.

    import crpfb
    cfg = crpfb.Config.sim2(filters=500, seed=7)
    det = crpfb.Detector(cfg)
    res = det.process(z)        # z: complex numpy array, crpfb_window_length samples
    res.metric, res.winner, res.freq, res.chirp, res.local, res.if_curve
    many = det.process_many(Z)  # Z: windows x samples; many.metric, .winner, .detected

Arguments are checked before they reach C: a non-integer where C takes an
integer raises TypeError, an integer outside the range of the C type (a
negative seed, filters=2**32+64) raises ValueError, an interleaved real
window of odd length raises CrpfbError (CRPFB_E_WINDOW_LENGTH); values the C
type can hold go to C, which refuses bad ones with its status (CrpfbError).

Threads: one Detector holds one window at a time in its workspace, and ctypes
releases the GIL during the C call, so every call on a Detector takes the
Detector's lock: calls from several Python threads run one after the other,
never interleaved. For windows in parallel use one Detector per thread (or
set_threads, which splits the bank of one window over C threads).
"""

import ctypes
import numbers
import operator
import os
import threading
import weakref
from ctypes import (POINTER, Structure, byref, c_char_p, c_double, c_int, c_int32,
                    c_size_t, c_uint, c_uint32, c_uint64, c_void_p)
from pathlib import Path

import numpy as np

from .constants import (  # noqa: F401 (re-exported)
    PRIOR_FULL, PRIOR_COND1, PRIOR_COND2, PRIOR_COND3,
    EVAL_EXACT, EVAL_GRID, ALGO_BANK, ALGO_FB_CRPF,
    ALGO_CHIRPLET_CHAIN, RESAMPLE_MULTINOMIAL, RESAMPLE_SYSTEMATIC, RESAMPLE_LOCAL,
    RESAMPLE_RNA, RESAMPLE_IMH, BACKWARD_COPY, BACKWARD_GAUSS,
    TV_CURVE, TV_FREQ, TV_CHIRP)

# Mirrors of include/crpfb/crpfb_types.h and crpfb_detector.h
ABI_VERSION = (0 << 16) | (1 << 8) | 0   # CRPFB_VERSION 0.1.0

# CRPFB_SAMPLE_MAX: largest accepted |re|, |im| of a sample, by real size
SAMPLE_MAX = {4: 1e14, 8: 1e148}  # CRPFB_SAMPLE_MAX of crpfb_types.h


STATUS_NAMES = {
    0: "CRPFB_OK", -1: "CRPFB_E_NULL", -2: "CRPFB_E_ARGUMENT", -3: "CRPFB_E_NOT_INIT",
    -10: "CRPFB_E_SAMPLE_RATE", -11: "CRPFB_E_SAMPLES_PER_SUB", -12: "CRPFB_E_SUBS_PER_BLOCK",
    -13: "CRPFB_E_BLOCKS", -14: "CRPFB_E_FILTERS", -15: "CRPFB_E_PARTICLES",
    -16: "CRPFB_E_FREQ_RANGE", -17: "CRPFB_E_CHIRP_RANGE", -18: "CRPFB_E_PRIOR",
    -19: "CRPFB_E_SIGMA_V", -20: "CRPFB_E_Q", -21: "CRPFB_E_SIZE_OVERFLOW", -22: "CRPFB_E_PHASE_RANGE",
    -23: "CRPFB_E_EVALUATION", -24: "CRPFB_E_GRID_STEP", -25: "CRPFB_E_REAL_RANGE",
    -26: "CRPFB_E_FRONT_END",
    -29: "CRPFB_E_FOLLOWUP",
    -30: "CRPFB_E_WORKSPACE_SMALL", -31: "CRPFB_E_WORKSPACE_ALIGN", -32: "CRPFB_E_THREADS",
    -33: "CRPFB_E_KERNEL", -34: "CRPFB_E_ABI",
    -40: "CRPFB_E_WINDOW_LENGTH", -41: "CRPFB_E_NONFINITE_INPUT", -42: "CRPFB_E_NO_RESULT",
    -43: "CRPFB_E_INPUT_RANGE", -44: "CRPFB_E_WINDOW_OVERLAP",
    -50: "CRPFB_E_TOO_FEW", -51: "CRPFB_E_NONFINITE_DATA", -52: "CRPFB_E_GEV_DEGENERATE",
    -53: "CRPFB_E_GEV_PARAM", -54: "CRPFB_E_PFA", -55: "CRPFB_E_WORK_SMALL",
    -56: "CRPFB_E_GEV_NO_CONVERGENCE", -57: "CRPFB_E_GEV_SUPPORT",
    -58: "CRPFB_E_NO_TABLE_ENTRY", -59: "CRPFB_E_CALLBACK",
    -70: "CRPFB_E_ALGORITHM", -71: "CRPFB_E_RESAMPLER", -72: "CRPFB_E_GROUPS",
    -73: "CRPFB_E_IMH_STEPS", -74: "CRPFB_E_RNA_EXCHANGE", -75: "CRPFB_E_BACKWARD",
    -76: "CRPFB_E_TV_KIND", -77: "CRPFB_E_CHAIN_GRID", -80: "CRPFB_E_HULL_WORK_SMALL",
}


class CrpfbError(RuntimeError):
    """A C function returned a negative crpfb_status; .status and .name carry it."""

    def __init__(self, status, name, func=""):
        self.status = int(status)
        self.name = name
        self.func = func
        super().__init__(f"{func}: {name} ({status})" if func else f"{name} ({status})")


class CrpfbAbiError(ImportError):
    """The shared library does not match the structs of this binding."""


class _ConfigStruct(Structure):
    _fields_ = [
        ("sample_rate", c_double),
        ("samples_per_sub", c_uint32),
        ("subs_per_block", c_uint32),
        ("blocks", c_uint32),
        ("filters", c_uint32),
        ("particles", c_uint32),
        ("f_min", c_double),
        ("f_max", c_double),
        ("c_min", c_double),
        ("c_max", c_double),
        ("prior", c_int32),
        ("sigma_v", c_double),
        ("q", c_uint32),
        ("seed", c_uint64),
        ("algorithm", c_int32),
        ("evaluation", c_int32),
        ("front_end_shape", c_double),
        ("grid_df", c_double),
        ("grid_dc", c_double),
        ("followup_candidates", c_uint32),
        ("followup_spans", c_uint32),
        ("followup_freq_cells", c_uint32),
        ("followup_chirp_cells", c_uint32),
        ("followup_levels", c_uint32),
        ("followup_whole", c_uint32),
        ("followup_bank_weight", c_double),
        ("resampler", c_int32),
        ("groups", c_uint32),
        ("imh_steps", c_uint32),
        ("rna_exchange", c_double),
        ("backward", c_int32),
        ("tv_kind", c_int32),
        ("chain_df", c_double),
        ("chain_dc", c_double),
        ("chain_jump_f", c_uint32),
        ("chain_jump_c", c_uint32),
    ]


CONFIG_FIELDS = [name for name, _ in _ConfigStruct._fields_]

# range of each integer ctypes type: what a value must fit before it is stored
_INT_RANGE = {c_uint32: (0, 2**32 - 1), c_int32: (-2**31, 2**31 - 1), c_uint64: (0, 2**64 - 1),
              c_uint: (0, 2**(8 * ctypes.sizeof(c_uint)) - 1), c_size_t: (0, 2**(8 * ctypes.sizeof(c_size_t)) - 1)}
_CONFIG_TYPES = dict(_ConfigStruct._fields_)


def _c_int(value, ctype, name):
    """value as a Python int that fits ctype: TypeError for a non-integer
    (1.7, "3"), ValueError outside the type's range (-1 for unsigned)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral, np.integer)):
        raise TypeError(f"{name} must be an integer, not {type(value).__name__} {value!r}")
    v = operator.index(value)
    lo, hi = _INT_RANGE[ctype]
    if not lo <= v <= hi:
        raise ValueError(f"{name} = {v} does not fit the C type ({lo} .. {hi})")
    return v


def _c_double(value, name):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.floating,
                                                                      np.integer)):
        raise TypeError(f"{name} must be a real number, not {type(value).__name__} {value!r}")
    return float(value)


def _config_value(name, value):
    t = _CONFIG_TYPES[name]
    return _c_double(value, name) if t is c_double else _c_int(value, t, name)

_BLOCK_FN = ctypes.CFUNCTYPE(None, c_void_p, POINTER(c_uint32), POINTER(c_uint32),
                             POINTER(c_uint32))


class _RngStruct(Structure):
    _fields_ = [("generate", c_void_p), ("ctx", c_void_p)]


class _AbiStruct(Structure):
    _fields_ = [(n, c_uint32) for n in ("version", "real_size", "config_size",
                                        "detector_size", "result_size", "max_threads")]


def _structs_for(real):
    """The result struct for a crpfb_real of ctypes type real (crpfb_detector
    is not mirrored: it is opaque to the binding)."""

    class ResultStruct(Structure):
        _fields_ = [
            ("metric", c_double),
            ("threshold", c_double),
            ("detected", c_int),
            ("blocks", c_uint32),
            ("subs_per_block", c_uint32),
            ("winner", POINTER(c_uint32)),
            ("freq", POINTER(real)),
            ("chirp", POINTER(real)),
            ("local", POINTER(real)),
            ("dcost", POINTER(real)),
            ("tv", c_double),
        ]

    return ResultStruct


def _repo_root():
    return Path(__file__).resolve().parents[3]


def default_library_path():
    """$CRPFB_LIB, else the library installed inside the package (pip), else
    build/libcrpfb.so of the repository checkout."""
    env = os.environ.get("CRPFB_LIB")
    if env:
        return Path(env)
    packaged = Path(__file__).resolve().parent / "libcrpfb.so"
    if packaged.exists():
        return packaged
    return _repo_root() / "build" / "libcrpfb.so"


class Library:
    """One loaded libcrpfb with its checked ABI (float or double build)."""

    def __init__(self, path=None):
        self.path = Path(path) if path is not None else default_library_path()
        if not self.path.exists():
            raise OSError(f"crpfb: shared library not found at {self.path} "
                          "(run `make`, or set CRPFB_LIB)")
        self.dll = ctypes.CDLL(str(self.path))
        d = self.dll
        if not hasattr(d, "crpfb_abi_get"):
            raise CrpfbAbiError(f"crpfb: {self.path} exports no crpfb_abi_get; "
                                "not a crpfb library of this version")
        d.crpfb_abi_get.argtypes = [POINTER(_AbiStruct)]
        d.crpfb_abi_get.restype = None
        abi = _AbiStruct()
        d.crpfb_abi_get(byref(abi))
        self.abi = {n: getattr(abi, n) for n, _ in _AbiStruct._fields_}
        self._check_abi()
        self.real = ctypes.c_float if abi.real_size == 4 else ctypes.c_double
        self.dtype = np.float32 if abi.real_size == 4 else np.float64
        self.cdtype = np.complex64 if abi.real_size == 4 else np.complex128
        self.is_double = abi.real_size == 8
        self.max_threads = abi.max_threads
        self.ResultStruct = _structs_for(self.real)
        if not hasattr(d, "crpfb_detector_sizeof"):
            raise CrpfbAbiError(f"crpfb: {self.path} exports no crpfb_detector_sizeof")
        d.crpfb_detector_sizeof.argtypes = []
        d.crpfb_detector_sizeof.restype = c_size_t
        self.detector_size = int(d.crpfb_detector_sizeof())
        self._check_sizes()
        self._declare()

    # -- ABI ---------------------------------------------------------------
    def _check_abi(self):
        a = self.abi
        if a["version"] != ABI_VERSION:
            raise CrpfbAbiError(
                f"crpfb: {self.path} has ABI version {a['version'] >> 16}.{(a['version'] >> 8) & 255}."
                f"{a['version'] & 255}, this binding mirrors {ABI_VERSION >> 16}."
                f"{(ABI_VERSION >> 8) & 255}.{ABI_VERSION & 255}; rebuild or update the binding")
        if a["real_size"] not in (4, 8):
            raise CrpfbAbiError(f"crpfb: {self.path} reports sizeof(crpfb_real) = "
                                f"{a['real_size']}, expected 4 (float) or 8 (double)")

    def _check_sizes(self):
        a = self.abi
        want = {"config_size": ctypes.sizeof(_ConfigStruct),
                "detector_size": self.detector_size,
                "result_size": ctypes.sizeof(self.ResultStruct)}
        bad = [f"{k}: library {a[k]}, binding {v}" for k, v in want.items() if a[k] != v]
        if bad:
            raise CrpfbAbiError(f"crpfb: struct layout of {self.path} differs from the "
                                f"binding (real size {a['real_size']}): " + "; ".join(bad))

    def _declare(self):
        d = self.dll
        R = self.real
        cfgp = POINTER(_ConfigStruct)
        detp = c_void_p  # the opaque crpfb_detector: its address
        resp = POINTER(self.ResultStruct)
        sig = {
            "crpfb_status_str": (c_char_p, [c_int]),
            "crpfb_version": (c_uint32, []),
            "crpfb_config_default": (None, [cfgp]),
            "crpfb_config_sim1": (None, [cfgp]),
            "crpfb_config_sim2": (None, [cfgp]),
            "crpfb_config_sim3": (None, [cfgp]),
            "crpfb_config_check": (c_int, [cfgp]),
            "crpfb_window_length": (c_size_t, [cfgp]),
            "crpfb_workspace_size": (c_size_t, [cfgp]),
            "crpfb_init": (c_int, [detp, cfgp, c_void_p, c_size_t, POINTER(_RngStruct)]),
            "crpfb_set_threshold": (c_int, [detp, c_double]),
            "crpfb_set_threads": (c_int, [detp, c_uint]),
            "crpfb_set_kernel": (c_int, [detp, c_int]),
            "crpfb_get_kernel": (c_int, [detp]),
            "crpfb_kernel_available": (c_int, [c_int]),
            "crpfb_kernel_name": (c_char_p, [c_int]),
            "crpfb_process": (c_int, [detp, c_void_p, c_size_t, resp]),
            "crpfb_filter_costs": (c_int, [detp, c_uint32, POINTER(POINTER(R))]),
            "crpfb_filter_trajectory": (c_int, [detp, c_uint32, c_uint32, POINTER(R), POINTER(R)]),
            "crpfb_track_ifreq": (c_int, [detp, resp, POINTER(R), c_size_t]),
            "crpfb_philox4x32_10": (None, [POINTER(c_uint32), POINTER(c_uint32), POINTER(c_uint32)]),
            "crpfb_rng_uniform": (R, [c_uint32]),
            "crpfb_rng_normal": (R, [c_uint32, c_uint32]),
            "crpfb_rng_draw": (None, [POINTER(_RngStruct), c_uint64, c_uint32, c_uint32, c_uint32,
                                      c_uint32, c_uint32, POINTER(c_uint32)]),
        }
        missing = []
        for name, (res, args) in sig.items():
            if not hasattr(d, name):
                missing.append(name)
                continue
            fn = getattr(d, name)
            fn.restype = res
            fn.argtypes = args
        if missing:
            raise CrpfbAbiError(f"crpfb: {self.path} lacks " + ", ".join(missing))

    # -- helpers -------------------------------------------------------------
    def status_name(self, status):
        s = self.dll.crpfb_status_str(int(status))
        return s.decode() if s else STATUS_NAMES.get(int(status), "CRPFB_E_UNKNOWN")

    def check(self, status, func=""):
        status = int(status)
        if status < 0:
            raise CrpfbError(status, self.status_name(status), func)
        return status

    def version(self):
        return self.dll.crpfb_version()

    # RNG primitives, for testing the reference generator against the C one
    def philox(self, key, ctr):
        k = (c_uint32 * 2)(*(int(x) & 0xFFFFFFFF for x in key))
        c = (c_uint32 * 4)(*(int(x) & 0xFFFFFFFF for x in ctr))
        out = (c_uint32 * 4)()
        self.dll.crpfb_philox4x32_10(k, c, out)
        return tuple(out)

    def rng_draw(self, seed, i, m, k, block, stream):
        out = (c_uint32 * 4)()
        self.dll.crpfb_rng_draw(None, int(seed), i, m, k, block, stream, out)
        return tuple(out)

    def uniform(self, w):
        return self.dll.crpfb_rng_uniform(int(w) & 0xFFFFFFFF)

    def normal(self, w0, w1):
        return self.dll.crpfb_rng_normal(int(w0) & 0xFFFFFFFF, int(w1) & 0xFFFFFFFF)


_default = None


def library():
    """The default library ($CRPFB_LIB or build/libcrpfb.so), loaded once."""
    global _default
    if _default is None:
        _default = Library()
    return _default


def load(path):
    """Load another build (e.g. the double build) as a separate Library."""
    return Library(path)


def _lib(lib):
    return lib if lib is not None else library()


# ---------------------------------------------------------------------------
class Config:
    """A crpfb_config; attributes are the C field names.

    Config.sim1(), .sim2(), .sim3() start from the library's presets and take
    keyword overrides: Config.sim2(filters=1, particles=400, prior=PRIOR_FULL).
    Values are checked against the C field's type (TypeError, ValueError);
    crpfb_config_check judges the rest (Config.check, Detector).
    """

    def __init__(self, lib=None, **overrides):
        self._lib = _lib(lib)
        self._s = _ConfigStruct()
        self._lib.dll.crpfb_config_default(byref(self._s))
        self.update(**overrides)

    @classmethod
    def _preset(cls, fn, lib, overrides):
        self = cls.__new__(cls)
        self._lib = _lib(lib)
        self._s = _ConfigStruct()
        getattr(self._lib.dll, fn)(byref(self._s))
        self.update(**overrides)
        return self

    @classmethod
    def default(cls, lib=None, **kw):
        return cls._preset("crpfb_config_default", lib, kw)

    @classmethod
    def sim1(cls, lib=None, **kw):
        return cls._preset("crpfb_config_sim1", lib, kw)

    @classmethod
    def sim2(cls, lib=None, **kw):
        return cls._preset("crpfb_config_sim2", lib, kw)

    @classmethod
    def sim3(cls, lib=None, **kw):
        return cls._preset("crpfb_config_sim3", lib, kw)

    @classmethod
    def beyond_paper(cls, lib=None, **kw):
        """crpfb_config_beyond_paper: sim2 with the follow-up and the front end
        for CGG(0.5) noise (== sim2(**BEYOND_PAPER))."""
        return cls._preset("crpfb_config_beyond_paper", lib, kw)

    def update(self, **kw):
        for k in kw:
            if k not in CONFIG_FIELDS:
                raise TypeError(f"crpfb_config has no field {k!r}")
        values = {k: _config_value(k, v) for k, v in kw.items()}  # all checked before any is set
        for k, v in values.items():
            setattr(self._s, k, v)
        return self

    def replace(self, **kw):
        new = Config._preset("crpfb_config_default", self._lib, {})
        ctypes.memmove(byref(new._s), byref(self._s), ctypes.sizeof(_ConfigStruct))
        return new.update(**kw)

    def __getattr__(self, name):
        if name in CONFIG_FIELDS:
            return getattr(self._s, name)
        raise AttributeError(name)

    def __setattr__(self, name, value):
        if name in CONFIG_FIELDS:
            setattr(self._s, name, _config_value(name, value))
        else:
            object.__setattr__(self, name, value)

    def as_dict(self):
        return {k: getattr(self._s, k) for k in CONFIG_FIELDS}

    def __repr__(self):
        return "Config(" + ", ".join(f"{k}={v!r}" for k, v in self.as_dict().items()) + ")"

    def check(self):
        """Raise CrpfbError for a bad configuration."""
        self._lib.check(self._lib.dll.crpfb_config_check(byref(self._s)), "crpfb_config_check")
        return self

    @property
    def window_length(self):
        return int(self._lib.dll.crpfb_window_length(byref(self._s)))

    @property
    def workspace_size(self):
        return int(self._lib.dll.crpfb_workspace_size(byref(self._s)))

    @property
    def struct(self):
        return self._s


KERNELS = {"auto": 0, "scalar": 1, "sse2": 2, "avx2": 3, "avx512": 4, "neon": 5}


def kernels_available(lib=None):
    """Names of the kernels the library has and this CPU runs."""
    lib = lib or library()
    return [n for n, k in KERNELS.items() if k != 0 and lib.dll.crpfb_kernel_available(k)]


_RESULT_ARRAYS = ("winner", "freq", "chirp", "local", "dcost", "if_curve")


class Result:
    """Output of one window: metric, tv, threshold, detected; the arrays winner,
    freq, chirp, local, dcost and if_curve (the per-sample IF of the track,
    None when process was asked for none).

    The arrays are read from the workspace when first used (copies: they stay
    valid whatever the Detector does next); a Result still alive when its
    Detector processes the next window takes its copies first. A Result keeps
    its Detector alive.
    """

    __slots__ = ("metric", "tv", "threshold", "detected", "_det", "_want_curve", "_arrays",
                 "__weakref__")

    def __init__(self, det, metric, threshold, detected, want_curve, tv=0.0):
        self.metric = metric
        self.tv = tv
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

    winner = property(lambda self: self._get("winner"))
    freq = property(lambda self: self._get("freq"))
    chirp = property(lambda self: self._get("chirp"))
    local = property(lambda self: self._get("local"))
    dcost = property(lambda self: self._get("dcost"))
    if_curve = property(lambda self: self._get("if_curve"))

    def __repr__(self):
        return (f"Result(metric={self.metric:.6g}, detected={self.detected}, "
                f"winner={self.winner.tolist()})")


class BatchResult:
    """Output of Detector.process_many: per window the metric (float64), the
    decision (bool) and the winner of every block (int64, windows x blocks)."""

    __slots__ = ("metric", "detected", "winner")

    def __init__(self, metric, detected, winner):
        self.metric = metric
        self.detected = detected
        self.winner = winner

    def __len__(self):
        return self.metric.shape[0]

    def __repr__(self):
        return f"BatchResult({len(self)} windows, {int(self.detected.sum())} detected)"


def _aligned_bytes(nbytes, align=64):
    """(owner, address): a zeroed numpy buffer of nbytes at an aligned address."""
    raw = np.zeros(nbytes + align, dtype=np.uint8)
    off = (-raw.ctypes.data) % align
    view = raw[off:off + nbytes]
    return view, raw.ctypes.data + off


class Detector:
    """crpfb_detector with its own workspace (aligned numpy buffers).

    Calls on one Detector are serialised by its lock (see the module notes);
    the window is copied into a buffer of the Detector, converted to the
    library's real type, before the C call.
    """

    def __init__(self, cfg=None, threshold=None, threads=None, lib=None, kernel=None,
                 **overrides):
        if cfg is None:
            cfg = Config.default(lib=lib)
        if overrides:
            cfg = cfg.replace(**overrides)
        self.lib = lib if lib is not None else cfg._lib
        lib = self.lib
        cfg_s = _ConfigStruct()
        ctypes.memmove(byref(cfg_s), byref(cfg.struct), ctypes.sizeof(_ConfigStruct))
        self.cfg = cfg.replace() if cfg._lib is lib else Config._preset(
            "crpfb_config_default", lib, cfg.as_dict())
        lib.check(lib.dll.crpfb_config_check(byref(cfg_s)), "crpfb_config_check")
        nbytes = int(lib.dll.crpfb_workspace_size(byref(cfg_s)))
        if nbytes == 0:
            raise CrpfbError(-2, "CRPFB_E_ARGUMENT", "crpfb_workspace_size")
        self._lock = threading.RLock()
        self._ws, ws_addr = _aligned_bytes(nbytes)
        self._det_mem, self._det = _aligned_bytes(lib.detector_size)  # opaque crpfb_detector
        lib.check(lib.dll.crpfb_init(self._det, byref(cfg_s), ws_addr, nbytes, None),
                  "crpfb_init")
        self.window_length = n = int(lib.dll.crpfb_window_length(byref(cfg_s)))
        self.P = cfg_s.blocks
        self.K = cfg_s.subs_per_block
        self.M = 1 if cfg_s.algorithm == ALGO_CHIRPLET_CHAIN else cfg_s.filters
        self.N = cfg_s.particles
        self.workspace_bytes = nbytes
        # the window buffer: complex and interleaved views of the same memory
        self._zmem, self._zaddr = _aligned_bytes(2 * n * np.dtype(lib.dtype).itemsize)
        self._zr = self._zmem.view(lib.dtype)
        self._zc = self._zmem.view(lib.cdtype)
        self._res = lib.ResultStruct()
        self._res_ref = byref(self._res)
        self._process_fn = lib.dll.crpfb_process
        self._ifreq_fn = lib.dll["crpfb_track_ifreq"]  # (its own handle: the output as an address)
        self._ifreq_fn.argtypes = [c_void_p, POINTER(lib.ResultStruct), c_void_p, c_size_t]
        self._ifreq_fn.restype = c_int
        self._views = None      # numpy views of the result arrays in the workspace
        self._live = None       # weak reference to the last Result
        self._has_result = False
        if threshold is not None:
            self.set_threshold(threshold)
        if threads is not None:
            self.set_threads(threads)
        # kernel=None: $CRPFB_KERNEL when set (the test suite runs once per
        # kernel that way), else crpfb_init's choice
        kernel = kernel if kernel is not None else os.environ.get("CRPFB_KERNEL")
        if kernel:
            self.set_kernel(kernel)

    # -- settings -------------------------------------------------------------------
    def set_threshold(self, v):
        v = _c_double(v, "threshold")
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_set_threshold(self._det, v), "crpfb_set_threshold")

    def set_threads(self, n):
        n = _c_int(n, c_uint, "threads")
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_set_threads(self._det, n), "crpfb_set_threads")

    def set_kernel(self, name):
        """Force the compiled kernel ("scalar", "sse2", "avx2", "avx512",
        "neon", or "auto"); CrpfbError CRPFB_E_KERNEL when it is absent."""
        if name not in KERNELS:
            raise ValueError(f"unknown kernel {name!r}; one of {sorted(KERNELS)}")
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_set_kernel(self._det, KERNELS[name]),
                           "crpfb_set_kernel")

    @property
    def kernel(self):
        """Name of the kernel this detector runs."""
        with self._lock:
            return self.lib.dll.crpfb_kernel_name(self.lib.dll.crpfb_get_kernel(self._det)).decode()

    # -- one window ---------------------------------------------------------------------
    def _load(self, z):
        """Copy window z into the Detector's buffer (caller holds the lock)."""
        z = np.asarray(z)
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
            self.lib.check(self._ifreq_fn(self._det, self._res_ref,
                                          curve.__array_interface__["data"][0], curve.size),
                           "crpfb_track_ifreq")
            return curve
        v = self._result_views()[name]
        return v.astype(np.int64) if name == "winner" else v.copy()

    def process(self, z, if_curve=True):
        """Process one window (complex samples, or interleaved reals); a Result."""
        with self._lock:
            self._load(z)
            self._run()
            r = self._res
            out = Result(self, r.metric, r.threshold, bool(r.detected), if_curve, r.tv)
            self._live = weakref.ref(out)
        return out

    def stream(self, chunks, **kw):
        """Windows over an iterable of chunks (crpfb.stream.stream)."""
        from .stream import stream
        return stream(self, chunks, **kw)

    def metric(self, z):
        """Psi only (fast path for Monte Carlo)."""
        with self._lock:
            self._load(z)
            self._run()
            return self._res.metric

    def features(self, z):
        """(Psi, TV) of one window (fast path for the FB-CRPF's hull)."""
        with self._lock:
            self._load(z)
            self._run()
            return self._res.metric, self._res.tv

    def process_many(self, Z):
        """Process the windows of Z, one per row (complex samples, or
        interleaved reals): a BatchResult of metrics, decisions and winners."""
        Z = np.asarray(Z)
        if Z.ndim != 2:
            raise ValueError(f"process_many takes a 2-D array (windows x samples), not {Z.ndim}-D")
        W = Z.shape[0]
        metric = np.empty(W, dtype=np.float64)
        detected = np.empty(W, dtype=bool)
        winner = np.empty((W, self.P), dtype=np.int64)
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
                winner[i] = views
        return BatchResult(metric, detected, winner)

    def process_raw(self, z):
        """Run crpfb_process; return the C result struct (no copies): its
        arrays point into the workspace and hold until the next window. The
        struct keeps the Detector alive."""
        with self._lock:
            self._load(z)
            self._run()
            res = self.lib.ResultStruct()
            ctypes.memmove(byref(res), self._res_ref, ctypes.sizeof(res))
            res._detector = self
            return res

    # -- the bank after a window ----------------------------------------------------------
    def filter_costs(self, block=0):
        block = _c_int(block, c_uint32, "block")
        ptr = POINTER(self.lib.real)()
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_filter_costs(self._det, block, byref(ptr)),
                           "crpfb_filter_costs")
            return np.ctypeslib.as_array(ptr, shape=(self.M,)).copy()

    def filter_trajectory(self, block, filt):
        block = _c_int(block, c_uint32, "block")
        filt = _c_int(filt, c_uint32, "filter")
        f = np.empty(self.K, dtype=self.lib.dtype)
        c = np.empty(self.K, dtype=self.lib.dtype)
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_filter_trajectory(
                self._det, block, filt,
                f.ctypes.data_as(POINTER(self.lib.real)), c.ctypes.data_as(POINTER(self.lib.real))),
                "crpfb_filter_trajectory")
        return f, c

    def if_curve_raw(self, n_out):
        """crpfb_track_ifreq with a caller-chosen length (to test its checks)."""
        n_out = _c_int(n_out, c_size_t, "n_out")
        curve = np.empty(max(n_out, 1), dtype=self.lib.dtype)
        with self._lock:
            self.lib.check(self.lib.dll.crpfb_track_ifreq(
                self._det, self._res_ref, curve.ctypes.data_as(POINTER(self.lib.real)),
                n_out), "crpfb_track_ifreq")
        return curve[:n_out]
