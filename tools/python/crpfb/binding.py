"""ctypes binding of libcrpfb (include/crpfb/*.h).

The library is found in $CRPFB_LIB, else build/libcrpfb.so relative to the
repository. On load the ABI tag (crpfb_abi_get: version, size of crpfb_real,
struct sizes) is checked against the structs mirrored here; a mismatch is
refused with CrpfbAbiError.

    import crpfb
    cfg = crpfb.Config.sim2(filters=500, seed=7)
    det = crpfb.Detector(cfg)
    res = det.process(z)        # z: complex numpy array, crpfb_window_length samples
    res.metric, res.winner, res.freq, res.chirp, res.local, res.if_curve
"""

import ctypes
import os
from ctypes import (POINTER, Structure, byref, c_char_p, c_double, c_int, c_int32,
                    c_size_t, c_uint, c_uint32, c_uint64, c_void_p)
from pathlib import Path

import numpy as np

# Mirrors of include/crpfb/crpfb_types.h and crpfb_detector.h
ABI_VERSION = (0 << 16) | (1 << 8) | 0   # CRPFB_VERSION 0.1.0

# CRPFB_SAMPLE_MAX: largest accepted |re|, |im| of a sample, by real size
SAMPLE_MAX = {4: 1e14, 8: 1e148}  # CRPFB_SAMPLE_MAX of crpfb_types.h

PRIOR_FULL = 0
PRIOR_COND1 = 1
PRIOR_COND2 = 2
PRIOR_COND3 = 3

# crpfb_evaluation: exact correlations (the reference) or power maps on a grid
EVAL_EXACT = 0
EVAL_GRID = 1
# crpfb_algo.h
ALGO_BANK = 0
ALGO_FB_CRPF = 1
ALGO_CHIRPLET_CHAIN = 2
RESAMPLE_MULTINOMIAL = 0
RESAMPLE_SYSTEMATIC = 1
RESAMPLE_LOCAL = 2
RESAMPLE_RNA = 3
RESAMPLE_IMH = 4
BACKWARD_COPY = 0
BACKWARD_GAUSS = 1
TV_CURVE = 0
TV_FREQ = 1
TV_CHIRP = 2

STATUS_NAMES = {
    0: "CRPFB_OK", -1: "CRPFB_E_NULL", -2: "CRPFB_E_ARGUMENT", -3: "CRPFB_E_NOT_INIT",
    -10: "CRPFB_E_SAMPLE_RATE", -11: "CRPFB_E_SAMPLES_PER_SUB", -12: "CRPFB_E_SUBS_PER_BLOCK",
    -13: "CRPFB_E_BLOCKS", -14: "CRPFB_E_FILTERS", -15: "CRPFB_E_PARTICLES",
    -16: "CRPFB_E_FREQ_RANGE", -17: "CRPFB_E_CHIRP_RANGE", -18: "CRPFB_E_PRIOR",
    -19: "CRPFB_E_SIGMA_V", -20: "CRPFB_E_Q", -21: "CRPFB_E_SIZE_OVERFLOW", -22: "CRPFB_E_PHASE_RANGE",
    -29: "CRPFB_E_FOLLOWUP",
    -23: "CRPFB_E_EVALUATION", -24: "CRPFB_E_GRID_STEP",
    -30: "CRPFB_E_WORKSPACE_SMALL", -31: "CRPFB_E_WORKSPACE_ALIGN", -32: "CRPFB_E_THREADS", -33: "CRPFB_E_KERNEL", -34: "CRPFB_E_ABI",
    -40: "CRPFB_E_WINDOW_LENGTH", -41: "CRPFB_E_NONFINITE_INPUT", -42: "CRPFB_E_NO_RESULT",
    -43: "CRPFB_E_INPUT_RANGE",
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
        ("followup_candidates", c_uint32),
        ("followup_spans", c_uint32),
        ("followup_freq_cells", c_uint32),
        ("followup_chirp_cells", c_uint32),
        ("followup_levels", c_uint32),
        ("followup_bank_weight", c_double),
        ("evaluation", c_int32),
        ("grid_df", c_double),
        ("grid_dc", c_double),
        ("algorithm", c_int32),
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

_BLOCK_FN = ctypes.CFUNCTYPE(None, c_void_p, POINTER(c_uint32), POINTER(c_uint32),
                             POINTER(c_uint32))


class _RngStruct(Structure):
    _fields_ = [("generate", c_void_p), ("ctx", c_void_p)]


class _AbiStruct(Structure):
    _fields_ = [(n, c_uint32) for n in ("version", "real_size", "config_size",
                                        "detector_size", "result_size", "max_threads")]


def _structs_for(real, detector_size):
    """ctypes mirrors of the public structs; the detector is opaque bytes of
    crpfb_detector_sizeof() (its fields are private)."""

    class DetectorStruct(Structure):
        _fields_ = [("opaque", c_uint64 * ((detector_size + 7) // 8))]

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

    return DetectorStruct, ResultStruct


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
        self.DetectorStruct, self.ResultStruct = _structs_for(self.real, abi.detector_size)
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
                "result_size": ctypes.sizeof(self.ResultStruct)}
        bad = [f"{k}: library {a[k]}, binding {v}" for k, v in want.items() if a[k] != v]
        if bad:
            raise CrpfbAbiError(f"crpfb: struct layout of {self.path} differs from the "
                                f"binding (real size {a['real_size']}): " + "; ".join(bad))

    def _declare(self):
        d = self.dll
        R = self.real
        cfgp = POINTER(_ConfigStruct)
        detp = POINTER(self.DetectorStruct)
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
        """crpfb_config_beyond_paper: sim2 with the follow-up (== sim2(**BEYOND_PAPER))."""
        return cls._preset("crpfb_config_beyond_paper", lib, kw)

    def update(self, **kw):
        for k, v in kw.items():
            if k not in CONFIG_FIELDS:
                raise TypeError(f"crpfb_config has no field {k!r}")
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
            setattr(self._s, name, value)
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


class Result:
    """Output of one window, copied out of the workspace."""

    def __init__(self, metric, threshold, detected, winner, freq, chirp, local, dcost, if_curve,
                 tv=0.0):
        self.metric = metric
        self.tv = tv
        self.threshold = threshold
        self.detected = detected
        self.winner = winner
        self.freq = freq
        self.chirp = chirp
        self.local = local
        self.dcost = dcost
        self.if_curve = if_curve

    def __repr__(self):
        return (f"Result(metric={self.metric:.6g}, detected={self.detected}, "
                f"winner={self.winner.tolist()})")


class Detector:
    """crpfb_detector with its own workspace (aligned numpy buffer)."""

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
        align = 64
        self._ws_raw = np.zeros(nbytes + align, dtype=np.uint8)
        off = (-self._ws_raw.ctypes.data) % align
        self._ws = self._ws_raw[off:off + nbytes]
        self._det = lib.DetectorStruct()
        lib.check(lib.dll.crpfb_init(byref(self._det), byref(cfg_s), self._ws.ctypes.data,
                                     nbytes, None), "crpfb_init")
        self.window_length = int(lib.dll.crpfb_window_length(byref(cfg_s)))
        self.P = cfg_s.blocks
        self.K = cfg_s.subs_per_block
        self.M = 1 if cfg_s.algorithm == ALGO_CHIRPLET_CHAIN else cfg_s.filters
        self.N = cfg_s.particles
        self.workspace_bytes = nbytes
        if threshold is not None:
            self.set_threshold(threshold)
        if threads is not None:
            self.set_threads(threads)
        # kernel=None: $CRPFB_KERNEL when set (the test suite runs once per
        # kernel that way), else crpfb_init's choice
        kernel = kernel if kernel is not None else os.environ.get("CRPFB_KERNEL")
        if kernel:
            self.set_kernel(kernel)

    def set_threshold(self, v):
        self.lib.check(self.lib.dll.crpfb_set_threshold(byref(self._det), float(v)),
                       "crpfb_set_threshold")

    def set_threads(self, n):
        self.lib.check(self.lib.dll.crpfb_set_threads(byref(self._det), int(n)),
                       "crpfb_set_threads")

    def set_kernel(self, name):
        """Force the compiled kernel ("scalar", "sse2", "avx2", "avx512",
        "neon", or "auto"); CrpfbError CRPFB_E_KERNEL when it is absent."""
        if name not in KERNELS:
            raise ValueError(f"unknown kernel {name!r}; one of {sorted(KERNELS)}")
        self.lib.check(self.lib.dll.crpfb_set_kernel(byref(self._det), KERNELS[name]),
                       "crpfb_set_kernel")

    @property
    def kernel(self):
        """Name of the kernel this detector runs."""
        return self.lib.dll.crpfb_kernel_name(self.lib.dll.crpfb_get_kernel(byref(self._det))).decode()

    def _window(self, z):
        z = np.asarray(z)
        if np.iscomplexobj(z):
            buf = np.ascontiguousarray(z, dtype=self.lib.cdtype).view(self.lib.dtype)
            n = z.size
        else:
            # interleaved reals
            buf = np.ascontiguousarray(z, dtype=self.lib.dtype)
            n = buf.size // 2
        return buf, n

    def process_raw(self, z):
        """Run crpfb_process; return the C result struct (no copies)."""
        buf, n = self._window(z)
        res = self.lib.ResultStruct()
        self.lib.check(self.lib.dll.crpfb_process(byref(self._det), buf.ctypes.data, n,
                                                  byref(res)), "crpfb_process")
        self._last = res
        return res

    def process(self, z, if_curve=True):
        res = self.process_raw(z)
        P, K = res.blocks, res.subs_per_block
        PK = P * K

        def arr(ptr, n):
            return np.ctypeslib.as_array(ptr, shape=(n,)).copy()

        out = Result(
            metric=float(res.metric), threshold=float(res.threshold),
            detected=bool(res.detected), winner=arr(res.winner, P).astype(np.int64),
            freq=arr(res.freq, PK), chirp=arr(res.chirp, PK), local=arr(res.local, PK),
            dcost=arr(res.dcost, PK), if_curve=None, tv=float(res.tv))
        if if_curve:
            curve = np.empty(self.window_length, dtype=self.lib.dtype)
            self.lib.check(self.lib.dll.crpfb_track_ifreq(
                byref(self._det), byref(res), curve.ctypes.data_as(POINTER(self.lib.real)),
                curve.size), "crpfb_track_ifreq")
            out.if_curve = curve
        return out

    def stream(self, chunks, **kw):
        """Windows over an iterable of chunks (crpfb.stream.stream)."""
        from .stream import stream
        return stream(self, chunks, **kw)

    def metric(self, z):
        """Psi only (fast path for Monte Carlo)."""
        return float(self.process_raw(z).metric)

    def features(self, z):
        """(Psi, TV) of one window (fast path for the FB-CRPF's hull)."""
        res = self.process_raw(z)
        return float(res.metric), float(res.tv)

    def filter_costs(self, block=0):
        ptr = POINTER(self.lib.real)()
        self.lib.check(self.lib.dll.crpfb_filter_costs(byref(self._det), int(block), byref(ptr)),
                       "crpfb_filter_costs")
        return np.ctypeslib.as_array(ptr, shape=(self.M,)).copy()

    def filter_trajectory(self, block, filt):
        f = np.empty(self.K, dtype=self.lib.dtype)
        c = np.empty(self.K, dtype=self.lib.dtype)
        self.lib.check(self.lib.dll.crpfb_filter_trajectory(
            byref(self._det), int(block), int(filt),
            f.ctypes.data_as(POINTER(self.lib.real)), c.ctypes.data_as(POINTER(self.lib.real))),
            "crpfb_filter_trajectory")
        return f, c

    def if_curve_raw(self, n_out):
        """crpfb_track_ifreq with a caller-chosen length (to test its checks)."""
        curve = np.empty(max(int(n_out), 1), dtype=self.lib.dtype)
        self.lib.check(self.lib.dll.crpfb_track_ifreq(
            byref(self._det), byref(self._last), curve.ctypes.data_as(POINTER(self.lib.real)),
            int(n_out)), "crpfb_track_ifreq")
        return curve[:n_out]
