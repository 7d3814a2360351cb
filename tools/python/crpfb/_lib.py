"""The bottom layer of the binding: the loaded libcrpfb, the one table of its
C signatures, and the mirrors of its public structs.

The library is found in $CRPFB_LIB, else inside the installed package, else
build/libcrpfb.so of the repository. On load:

- the ABI tag (crpfb_abi_get: version, size of crpfb_real) is checked;
- every mirrored struct (crpfb_config, crpfb_result, crpfb_stream_config,
  crpfb_window_result, crpfb_calibration, crpfb_event) is checked field by field -- offset, size and kind --
  and by its total size against the library's field table (crpfb_fields.h);
  any difference raises CrpfbAbiError naming the struct and the field;
- every function of SIGNATURES the library exports gets its argtypes and
  restype; a missing one of the core group is refused with CrpfbAbiError.

Nothing here imports another crpfb module but _checks: every other module of
the binding sits above this one.
"""

import ctypes
import os
from ctypes import (CFUNCTYPE, POINTER, Structure, byref, c_char_p, c_double, c_int, c_int32,
                    c_size_t, c_uint, c_uint32, c_uint64, c_void_p)
from pathlib import Path

import numpy as np

from ._checks import as_int

ABI_VERSION = (0 << 16) | (1 << 8) | 0   # CRPFB_VERSION 0.1.0

# CRPFB_SAMPLE_MAX of crpfb_types.h: largest accepted |re|, |im| of a sample, by real size
SAMPLE_MAX = {4: 1e14, 8: 1e148}

STATUS_NAMES = {
    0: "CRPFB_OK", -1: "CRPFB_E_NULL", -2: "CRPFB_E_ARGUMENT", -3: "CRPFB_E_NOT_INIT",
    -10: "CRPFB_E_SAMPLE_RATE", -11: "CRPFB_E_SAMPLES_PER_SUB", -12: "CRPFB_E_SUBS_PER_BLOCK",
    -13: "CRPFB_E_BLOCKS", -14: "CRPFB_E_FILTERS", -15: "CRPFB_E_PARTICLES",
    -16: "CRPFB_E_FREQ_RANGE", -17: "CRPFB_E_CHIRP_RANGE", -18: "CRPFB_E_PRIOR",
    -19: "CRPFB_E_SIGMA_V", -20: "CRPFB_E_Q", -21: "CRPFB_E_SIZE_OVERFLOW", -22: "CRPFB_E_PHASE_RANGE",
    -23: "CRPFB_E_EVALUATION", -24: "CRPFB_E_GRID_STEP", -25: "CRPFB_E_REAL_RANGE",
    -26: "CRPFB_E_FRONT_END", -28: "CRPFB_E_WHITEN",
    -29: "CRPFB_E_FOLLOWUP",
    -30: "CRPFB_E_WORKSPACE_SMALL", -31: "CRPFB_E_WORKSPACE_ALIGN", -32: "CRPFB_E_THREADS",
    -33: "CRPFB_E_KERNEL", -34: "CRPFB_E_ABI",
    -40: "CRPFB_E_WINDOW_LENGTH", -41: "CRPFB_E_NONFINITE_INPUT", -42: "CRPFB_E_NO_RESULT",
    -43: "CRPFB_E_INPUT_RANGE", -44: "CRPFB_E_WINDOW_OVERLAP",
    -50: "CRPFB_E_TOO_FEW", -51: "CRPFB_E_NONFINITE_DATA", -52: "CRPFB_E_GEV_DEGENERATE",
    -53: "CRPFB_E_GEV_PARAM", -54: "CRPFB_E_PFA", -55: "CRPFB_E_WORK_SMALL",
    -56: "CRPFB_E_GEV_NO_CONVERGENCE", -57: "CRPFB_E_GEV_SUPPORT",
    -58: "CRPFB_E_NO_TABLE_ENTRY", -59: "CRPFB_E_CALLBACK", -60: "CRPFB_E_THRESHOLD_RANGE",
    -70: "CRPFB_E_ALGORITHM", -71: "CRPFB_E_RESAMPLER", -72: "CRPFB_E_GROUPS",
    -73: "CRPFB_E_IMH_STEPS", -74: "CRPFB_E_RNA_EXCHANGE", -75: "CRPFB_E_BACKWARD",
    -76: "CRPFB_E_TV_KIND", -77: "CRPFB_E_CHAIN_GRID", -78: "CRPFB_E_NOT_BUILT",
    -80: "CRPFB_E_HULL_WORK_SMALL", -81: "CRPFB_E_HULL_PFA",
}


class CrpfbError(RuntimeError):
    """A C function returned a negative crpfb_status; .status and .name carry it."""

    def __init__(self, status: int, name: str, func: str = "") -> None:
        self.status = int(status)
        self.name = name
        self.func = func
        super().__init__(f"{func}: {name} ({status})" if func else f"{name} ({status})")


class CrpfbAbiError(ImportError):
    """The shared library does not match the structs or functions of this binding."""


# ---- field kinds (crpfb_field_kind of crpfb_fields.h) ---------------------------------
U32, I32, U64, F64, SIZE, INT, UINT, PTR = range(1, 9)
KIND_NAMES = {U32: "uint32_t", I32: "int32_t", U64: "uint64_t", F64: "double",
              SIZE: "size_t", INT: "int", UINT: "unsigned", PTR: "pointer"}
# the ctypes type of each kind (PTR fields name theirs); several kinds share
# one ctypes type (c_size_t is c_uint64 on LP64), which is why a mirror
# declares kinds, not ctypes types
_KIND_CTYPE = {U32: c_uint32, I32: c_int32, U64: c_uint64, F64: c_double, SIZE: c_size_t,
               INT: c_int, UINT: c_uint}
# the range a Python integer must fit before it is stored in a field of a kind
KIND_RANGE = {U32: (0, 2**32 - 1), I32: (-2**31, 2**31 - 1), U64: (0, 2**64 - 1),
              SIZE: (0, 2**(8 * ctypes.sizeof(c_size_t)) - 1),
              INT: (-2**(8 * ctypes.sizeof(c_int) - 1), 2**(8 * ctypes.sizeof(c_int) - 1) - 1),
              UINT: (0, 2**(8 * ctypes.sizeof(c_uint)) - 1)}

# ---- the mirrors, as (name, kind) or (name, PTR, target) or (name, nested spec) ------------
# target "real" is a pointer to crpfb_real (float or double, by the build)
_REAL = "real"

CONFIG_SPEC = (
    ("sample_rate", F64), ("samples_per_sub", U32), ("subs_per_block", U32), ("blocks", U32),
    ("filters", U32), ("particles", U32), ("f_min", F64), ("f_max", F64), ("c_min", F64),
    ("c_max", F64), ("prior", I32), ("sigma_v", F64), ("q", U32), ("seed", U64),
    ("algorithm", I32), ("evaluation", I32),
    ("front_end", (("shape", F64), ("adaptive", U32), ("real_input", U32),
                   ("known_power", U32), ("h0_mean", F64), ("h0_sd", F64))),
    ("grid", (("df", F64), ("dc", F64))),
    ("followup", (("candidates", U32), ("spans", U32), ("freq_cells", U32),
                  ("chirp_cells", U32), ("levels", U32), ("whole", U32),
                  ("bank_weight", F64), ("keep", U32))),
    ("crpf", (("resampler", I32), ("groups", U32), ("imh_steps", U32), ("rna_exchange", F64))),
    ("fb", (("backward", I32), ("tv_kind", I32))),
    ("chain", (("df", F64), ("dc", F64), ("jump_f", U32), ("jump_c", U32))),
    ("whiten", (("order", U32), ("memory", U32))),
)

RESULT_SPEC = (
    ("metric", F64), ("threshold", F64), ("detected", INT), ("blocks", U32),
    ("subs_per_block", U32), ("winner", PTR, c_uint32), ("freq", PTR, _REAL),
    ("chirp", PTR, _REAL), ("local", PTR, _REAL), ("dcost", PTR, _REAL), ("tv", F64),
    ("front_end_shape", F64), ("front_end_linear", INT),
)

STREAM_CONFIG_SPEC = (
    ("hop", SIZE), ("channels", U32), ("normalise", I32), ("threshold", F64),
    ("floor_alpha", F64), ("floor_clip", F64), ("floor_hold", U32), ("threads", UINT),
)

WINDOW_RESULT_SPEC = (
    ("start", U64), ("channel", U32), ("status", I32), ("metric", F64), ("psi", F64),
    ("noise_power", F64), ("threshold", F64), ("detected", INT),
    ("res", PTR, "crpfb_result"),
)

# crpfb_calibrate.h's callbacks; their buffers are addresses, so one type serves
# either real size
NOISE_FN = CFUNCTYPE(c_int, c_void_p, c_uint64, c_void_p, c_size_t)
PROGRESS_FN = CFUNCTYPE(c_int, c_void_p, c_size_t, c_size_t)

CALIBRATION_SPEC = (
    ("noise", PTR, NOISE_FN), ("noise_ctx", PTR, c_void_p), ("first_window", U64),
    ("windows", SIZE), ("gev_windows", SIZE), ("pfa", PTR, c_double), ("n_pfa", SIZE),
    ("progress", PTR, PROGRESS_FN), ("progress_ctx", PTR, c_void_p),
    ("progress_every", SIZE), ("tail_thr", PTR, _REAL), ("tail_fraction", F64),
)

# crpfb_events.h: one closed event (its track points into the merger's buffer)
EVENT_SPEC = (
    ("channel", U32), ("start", U64), ("end", U64), ("windows", U64), ("freq_low", F64),
    ("freq_high", F64), ("peak_metric", F64), ("peak_start", U64), ("track_len", SIZE),
    ("track", PTR, _REAL),
)

# The C name of every mirror and its spec; each is checked against the field table.
MIRRORS = {"crpfb_config": CONFIG_SPEC, "crpfb_result": RESULT_SPEC,
           "crpfb_stream_config": STREAM_CONFIG_SPEC, "crpfb_window_result": WINDOW_RESULT_SPEC,
           "crpfb_calibration": CALIBRATION_SPEC, "crpfb_event": EVENT_SPEC}


def make_struct(cname, spec, targets):
    """A ctypes Structure for spec; targets maps a PTR field's target name
    ("real", "crpfb_result") to its ctypes type. A PTR field whose target is
    a function type (CFUNCTYPE) or c_void_p is of that type itself."""
    fields = []
    for entry in spec:
        name, kind = entry[0], entry[1]
        if isinstance(kind, tuple):
            fields.append((name, make_struct(f"{cname}.{name}", kind, targets)))
        elif kind == PTR:
            target = entry[2]
            target = targets[target] if isinstance(target, str) else target
            direct = target is c_void_p or issubclass(target, ctypes._CFuncPtr)
            fields.append((name, target if direct else POINTER(target)))
        else:
            fields.append((name, _KIND_CTYPE[kind]))
    return type(cname.replace(".", "_"), (Structure,), {"_fields_": fields})


def mirror_layout(struct, spec, prefix="", base=0):
    """[(dotted name, offset, size, kind)] of every leaf field of a mirror."""
    out = []
    for entry in spec:
        name, kind = entry[0], entry[1]
        desc = getattr(struct, name)
        if isinstance(kind, tuple):
            out += mirror_layout(dict(struct._fields_)[name], kind, f"{prefix}{name}.",
                                 base + desc.offset)
        else:
            out.append((prefix + name, base + desc.offset, desc.size, kind))
    return out


def flat_names(spec, prefix=""):
    """The dotted names of the leaf fields of spec, in order."""
    out = []
    for entry in spec:
        if isinstance(entry[1], tuple):
            out += flat_names(entry[1], f"{prefix}{entry[0]}.")
        else:
            out.append(prefix + entry[0])
    return out


def check_layout(cname, mirror, mirror_size, table, table_size):
    """Compare one mirror with the library's field table.

    mirror: [(name, offset, size, kind)] of the binding; table: the library's
    rows (type, name, offset, size, kind) -- rows of other structs are
    ignored; table_size: the library's sizeof. Raises CrpfbAbiError listing
    every difference, each as struct.field."""
    lib_rows = {r[1]: r for r in table if r[0] == cname}
    bad = []
    if not lib_rows:
        bad.append(f"{cname}: not in the library's field table")
    mine = {m[0]: m for m in mirror}
    for name, off, size, kind in mirror:
        row = lib_rows.get(name)
        if row is None:
            if lib_rows:
                bad.append(f"{cname}.{name}: missing from the library")
            continue
        for what, a, b in (("offset", row[2], off), ("size", row[3], size)):
            if a != b:
                bad.append(f"{cname}.{name}: {what} {a} in the library, {b} in the binding")
        if row[4] != kind:
            bad.append(f"{cname}.{name}: kind {KIND_NAMES.get(row[4], row[4])} in the library, "
                       f"{KIND_NAMES.get(kind, kind)} in the binding")
    for name in lib_rows:
        if name not in mine:
            bad.append(f"{cname}.{name}: in the library, not in the binding")
    if table_size != mirror_size:
        bad.append(f"{cname}: size {table_size} in the library, {mirror_size} in the binding")
    if bad:
        raise CrpfbAbiError("crpfb: struct layout differs from the binding: " + "; ".join(bad))


# ---- structs that are not in the field table ----------------------------------------
class FieldStruct(Structure):
    """crpfb_field."""
    _fields_ = [("type", c_char_p), ("name", c_char_p), ("offset", c_uint32),
                ("size", c_uint32), ("kind", c_int32)]


class AbiStruct(Structure):
    """crpfb_abi (crpfb_abi_get)."""
    _fields_ = [(n, c_uint32) for n in ("version", "real_size", "config_size",
                                        "detector_size", "result_size", "max_threads")]


class CggNoiseStruct(Structure):
    """crpfb_cgg_noise: the context of crpfb_noise_cgg_source."""
    _fields_ = [("seed", c_uint64), ("shape", c_double)]


class RngStruct(Structure):
    """crpfb_rng: a caller's generator (the binding passes NULL: the built-in one)."""
    _fields_ = [("generate", c_void_p), ("ctx", c_void_p)]


def gev_struct(real):
    """crpfb_gev for a crpfb_real of ctypes type real (crpfb_gev.h)."""

    class GevStruct(Structure):
        _fields_ = [
            ("mu", real), ("sigma", real), ("xi", real),
            ("nll", c_double),
            ("se_mu", c_double), ("se_sigma", c_double), ("se_xi", c_double),
            ("cov", (c_double * 3) * 3),
            ("cov_ok", c_int32), ("converged", c_int32), ("start", c_int32),
            ("iterations", c_uint32), ("n", c_uint32),
        ]
    return GevStruct


ConfigStruct = make_struct("crpfb_config", CONFIG_SPEC, {})
StreamConfigStruct = make_struct("crpfb_stream_config", STREAM_CONFIG_SPEC, {})

BLOCK_FN = CFUNCTYPE(None, c_void_p, POINTER(c_uint32), POINTER(c_uint32), POINTER(c_uint32))


# ---- the one signature table ------------------------------------------------------
CORE, STREAM, THRESHOLD, GEV, NOISE, HULL, CALIBRATE = ("core", "stream", "threshold", "gev",
                                                        "noise", "hull", "calibrate")
EVENTS = "events"


def signatures(R, S):
    """{function: (group, restype, argtypes)} of every C function the
    package calls, for crpfb_real R and the library's structs S (a Library).
    Only the core group must be present; the modules of the other groups
    say when their part is absent (Library.require)."""
    cfgp = POINTER(ConfigStruct)
    scp = POINTER(StreamConfigStruct)
    resp = POINTER(S.ResultStruct)
    gevp = POINTER(S.GevStruct)
    dp = POINTER(c_double)
    det = c_void_p  # the opaque crpfb_detector (and crpfb_stream): an address
    return {
        "crpfb_abi_get": (CORE, None, [POINTER(AbiStruct)]),
        "crpfb_fields": (CORE, POINTER(FieldStruct), [POINTER(c_size_t)]),
        "crpfb_struct_size": (CORE, c_size_t, [c_char_p]),
        "crpfb_detector_sizeof": (CORE, c_size_t, []),
        "crpfb_status_str": (CORE, c_char_p, [c_int]),
        "crpfb_version": (CORE, c_uint32, []),
        "crpfb_config_default": (CORE, None, [cfgp]),
        "crpfb_config_sim1": (CORE, None, [cfgp]),
        "crpfb_config_sim2": (CORE, None, [cfgp]),
        "crpfb_config_sim3": (CORE, None, [cfgp]),
        "crpfb_config_beyond_paper": (CORE, None, [cfgp]),
        "crpfb_config_best_sim1": (CORE, None, [cfgp]),
        "crpfb_config_best_sim2": (CORE, None, [cfgp]),
        "crpfb_config_best_sim3": (CORE, None, [cfgp]),
        "crpfb_config_check": (CORE, c_int, [cfgp]),
        "crpfb_window_length": (CORE, c_size_t, [cfgp]),
        "crpfb_workspace_size": (CORE, c_size_t, [cfgp]),
        "crpfb_chain_grid": (CORE, c_int, [cfgp, POINTER(c_uint32), POINTER(c_uint32)]),
        "crpfb_init": (CORE, c_int, [det, cfgp, c_void_p, c_size_t, POINTER(RngStruct)]),
        "crpfb_set_threshold": (CORE, c_int, [det, c_double]),
        "crpfb_set_noise_power": (CORE, c_int, [det, c_double]),
        "crpfb_set_threads": (CORE, c_int, [det, c_uint]),
        "crpfb_set_kernel": (CORE, c_int, [det, c_int]),
        "crpfb_get_kernel": (CORE, c_int, [det]),
        "crpfb_kernel_available": (CORE, c_int, [c_int]),
        "crpfb_kernel_name": (CORE, c_char_p, [c_int]),
        "crpfb_process": (CORE, c_int, [det, c_void_p, c_size_t, resp]),
        "crpfb_background_learn": (CORE, c_int, [det, c_void_p, c_size_t]),
        "crpfb_background_reset": (CORE, c_int, [det]),
        "crpfb_background_lines": (CORE, c_int, [det, dp, c_size_t, POINTER(c_uint32)]),
        "crpfb_background_filter": (CORE, c_int, [det, dp, c_size_t, POINTER(c_uint32), dp,
                                                  POINTER(c_uint32)]),
        "crpfb_filter_costs": (CORE, c_int, [det, c_uint32, POINTER(POINTER(R))]),
        "crpfb_filter_trajectory": (CORE, c_int, [det, c_uint32, c_uint32, POINTER(R), POINTER(R)]),
        "crpfb_track_ifreq": (CORE, c_int, [det, resp, c_void_p, c_size_t]),
        "crpfb_philox4x32_10": (CORE, None, [POINTER(c_uint32), POINTER(c_uint32),
                                             POINTER(c_uint32)]),
        "crpfb_rng_uniform": (CORE, R, [c_uint32]),
        "crpfb_rng_normal": (CORE, R, [c_uint32, c_uint32]),
        "crpfb_rng_draw": (CORE, None, [POINTER(RngStruct), c_uint64, c_uint32, c_uint32,
                                        c_uint32, c_uint32, c_uint32, POINTER(c_uint32)]),
        # crpfb_stream.h
        "crpfb_stream_config_default": (STREAM, None, [scp, cfgp]),
        "crpfb_stream_config_check": (STREAM, c_int, [cfgp, scp]),
        "crpfb_stream_workspace_size": (STREAM, c_size_t, [cfgp, scp]),
        "crpfb_stream_sizeof": (STREAM, c_size_t, []),
        "crpfb_stream_init": (STREAM, c_int, [det, cfgp, scp, c_void_p, c_size_t, c_void_p,
                                              c_void_p]),
        "crpfb_stream_push": (STREAM, c_int, [det, POINTER(c_void_p), c_size_t,
                                              POINTER(c_size_t)]),
        "crpfb_stream_ready": (STREAM, c_int, [det]),
        "crpfb_stream_result": (STREAM, c_int, [det, c_uint32, POINTER(S.WindowResultStruct)]),
        "crpfb_stream_flush": (STREAM, c_int, [det]),
        # crpfb_threshold.h
        "crpfb_threshold_lookup": (THRESHOLD, c_int, [cfgp, c_double, c_double, c_int,
                                                      POINTER(R)]),
        # crpfb_gev.h
        "crpfb_gev_cdf": (GEV, c_int, [gevp, R, POINTER(R)]),
        "crpfb_gev_pdf": (GEV, c_int, [gevp, R, POINTER(R)]),
        "crpfb_gev_nll": (GEV, c_int, [gevp, c_void_p, c_size_t, POINTER(R)]),
        "crpfb_gev_threshold": (GEV, c_int, [gevp, c_double, POINTER(R)]),
        "crpfb_gev_threshold_se": (GEV, c_int, [gevp, c_double, POINTER(c_double)]),
        "crpfb_gev_fit_work_bytes": (GEV, c_size_t, [c_size_t]),
        "crpfb_gev_fit": (GEV, c_int, [c_void_p, c_size_t, c_void_p, c_size_t, gevp]),
        # crpfb_noise.h
        "crpfb_noise_cgg": (NOISE, c_int, [c_uint64, c_uint64, c_double, c_void_p, c_size_t]),
        "crpfb_noise_gaussian": (NOISE, c_int, [c_uint64, c_uint64, c_void_p, c_size_t]),
        "crpfb_noise_cgg_mix": (NOISE, c_int, [c_uint64, c_uint64, c_void_p, c_size_t]),
        "crpfb_noise_add_signal": (NOISE, c_int, [c_void_p, c_void_p, c_double, c_size_t]),
        # crpfb_calibrate.h
        "crpfb_calibrate_work_bytes": (CALIBRATE, c_size_t, [c_size_t]),
        "crpfb_calibrate": (CALIBRATE, c_int, [det, POINTER(S.CalibrationStruct), c_void_p,
                                               c_size_t, c_void_p, c_void_p, c_size_t, gevp,
                                               c_void_p, c_void_p]),
        # a noise source, passed to crpfb_calibrate by its address (a NOISE_FN)
        "crpfb_noise_cgg_source": (CALIBRATE, c_int, [c_void_p, c_uint64, c_void_p, c_size_t]),
        # crpfb_hull.h
        "crpfb_hull_work_bytes": (HULL, c_size_t, [c_size_t]),
        "crpfb_hull_peel_count": (HULL, c_size_t, [c_size_t, c_double]),
        "crpfb_hull_learn": (HULL, c_int, [dp, dp, c_size_t, c_size_t, c_void_p, c_size_t, dp, dp,
                                           c_size_t, POINTER(c_size_t)]),
        "crpfb_hull_outside": (HULL, c_int, [dp, dp, c_size_t, c_double, c_double]),
        "crpfb_hull_area": (HULL, c_double, [dp, dp, c_size_t]),
        # crpfb_events.h (the crpfb_events state: an address, crpfb_events_sizeof bytes)
        "crpfb_events_sizeof": (EVENTS, c_size_t, []),
        "crpfb_events_track_reals": (EVENTS, c_size_t, [cfgp]),
        "crpfb_events_init": (EVENTS, c_int, [c_void_p, cfgp, c_uint32, c_void_p, c_size_t]),
        "crpfb_events_push": (EVENTS, c_int, [c_void_p, POINTER(S.WindowResultStruct),
                                              POINTER(S.EventStruct), POINTER(c_int)]),
        "crpfb_events_flush": (EVENTS, c_int, [c_void_p, POINTER(S.EventStruct),
                                               POINTER(c_int)]),
    }


def _repo_root():
    return Path(__file__).resolve().parents[3]


def default_library_path() -> Path:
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
    """One loaded libcrpfb with its checked ABI (float or double build).

    .dll is the ctypes handle (every function of SIGNATURES declared), .real,
    .dtype, .cdtype its real type; ResultStruct, WindowResultStruct and
    GevStruct the mirrors for that real type."""

    def __init__(self, path=None) -> None:
        self.path = Path(path) if path is not None else default_library_path()
        if not self.path.exists():
            raise OSError(f"crpfb: shared library not found at {self.path} "
                          "(run `make`, or set CRPFB_LIB)")
        self.dll = d = ctypes.CDLL(str(self.path))
        if not hasattr(d, "crpfb_abi_get"):
            raise CrpfbAbiError(f"crpfb: {self.path} exports no crpfb_abi_get; "
                                "not a crpfb library of this version")
        d.crpfb_abi_get.argtypes = [POINTER(AbiStruct)]
        d.crpfb_abi_get.restype = None
        abi = AbiStruct()
        d.crpfb_abi_get(byref(abi))
        self.abi = {n: getattr(abi, n) for n, _ in AbiStruct._fields_}
        self._check_abi()
        self.real = ctypes.c_float if abi.real_size == 4 else ctypes.c_double
        self.dtype = np.float32 if abi.real_size == 4 else np.float64
        self.cdtype = np.complex64 if abi.real_size == 4 else np.complex128
        self.is_double = abi.real_size == 8
        self.max_threads = abi.max_threads
        self.ResultStruct = make_struct("crpfb_result", RESULT_SPEC, {_REAL: self.real})
        self.WindowResultStruct = make_struct("crpfb_window_result", WINDOW_RESULT_SPEC,
                                              {"crpfb_result": self.ResultStruct})
        self.GevStruct = gev_struct(self.real)
        self.CalibrationStruct = make_struct("crpfb_calibration", CALIBRATION_SPEC,
                                             {_REAL: self.real})
        self.EventStruct = make_struct("crpfb_event", EVENT_SPEC, {_REAL: self.real})
        self.structs = {"crpfb_config": ConfigStruct, "crpfb_result": self.ResultStruct,
                        "crpfb_stream_config": StreamConfigStruct,
                        "crpfb_window_result": self.WindowResultStruct,
                        "crpfb_calibration": self.CalibrationStruct,
                        "crpfb_event": self.EventStruct}
        self._declare()
        self._check_layouts()
        self.detector_size = int(d.crpfb_detector_sizeof())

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

    def field_table(self):
        """The library's crpfb_fields as [(type, name, offset, size, kind)]."""
        n = c_size_t()
        rows = self.dll.crpfb_fields(byref(n))
        return [(rows[i].type.decode(), rows[i].name.decode(), rows[i].offset, rows[i].size,
                 rows[i].kind) for i in range(n.value)]

    def _check_layouts(self):
        table = self.field_table()
        for cname, spec in MIRRORS.items():
            struct = self.structs[cname]
            try:
                check_layout(cname, mirror_layout(struct, spec), ctypes.sizeof(struct), table,
                             int(self.dll.crpfb_struct_size(cname.encode())))
            except CrpfbAbiError as e:
                raise CrpfbAbiError(f"{e} ({self.path}, real size {self.abi['real_size']})") \
                    from None
        # the ABI tag's sizes, which crpfb_init_abi checks on the C side too
        for key, cname in (("config_size", "crpfb_config"), ("result_size", "crpfb_result")):
            if self.abi[key] != ctypes.sizeof(self.structs[cname]):
                raise CrpfbAbiError(f"crpfb: struct layout of {self.path} differs from the "
                                    f"binding: {key} {self.abi[key]} in the library, "
                                    f"{ctypes.sizeof(self.structs[cname])} in the binding")

    def _declare(self):
        d = self.dll
        self.groups = set()
        missing = {}
        for name, (group, res, args) in signatures(self.real, self).items():
            if not hasattr(d, name):
                missing.setdefault(group, []).append(name)
                continue
            fn = getattr(d, name)
            fn.restype = res
            fn.argtypes = args
        self.missing = missing
        if CORE in missing:
            raise CrpfbAbiError(f"crpfb: {self.path} lacks " + ", ".join(missing[CORE]))

    def has(self, group: str) -> bool:
        """True when the library exports every function of a signature group."""
        return group not in self.missing

    def require(self, group: str) -> None:
        """CrpfbAbiError naming the functions of the group the library lacks."""
        if group in self.missing:
            raise CrpfbAbiError(f"crpfb: {self.path} lacks " + ", ".join(self.missing[group]))

    # -- helpers -------------------------------------------------------------
    def status_name(self, status: int) -> str:
        """The name of a crpfb_status (CRPFB_E_UNKNOWN for another number)."""
        status = as_int(status, "status", -2**31, 2**31 - 1)
        s = self.dll.crpfb_status_str(status)
        return s.decode() if s else STATUS_NAMES.get(int(status), "CRPFB_E_UNKNOWN")

    def check(self, status: int, func: str = "") -> int:
        """status, or CrpfbError when it is negative."""
        status = as_int(status, "status", -2**31, 2**31 - 1)
        if status < 0:
            raise CrpfbError(status, self.status_name(status), func)
        return status

    def version(self) -> int:
        """crpfb_version: (major << 16) | (minor << 8) | patch."""
        return self.dll.crpfb_version()

    # RNG primitives, for testing the reference generator against the C one
    def philox(self, key, ctr) -> tuple:
        """crpfb_philox4x32_10 of a key (2 words) and a counter (4 words)."""
        key, ctr = list(key), list(ctr)
        if len(key) != 2 or len(ctr) != 4:
            raise ValueError(f"philox takes a key of 2 words and a counter of 4, not "
                             f"{len(key)} and {len(ctr)}")
        k = (c_uint32 * 2)(*(as_int(x, "key word", 0, 2**32 - 1) for x in key))
        c = (c_uint32 * 4)(*(as_int(x, "counter word", 0, 2**32 - 1) for x in ctr))
        out = (c_uint32 * 4)()
        self.dll.crpfb_philox4x32_10(k, c, out)
        return tuple(out)

    def rng_draw(self, seed: int, i: int, m: int, k: int, block: int, stream: int) -> tuple:
        """crpfb_rng_draw with the built-in generator: four words."""
        seed = as_int(seed, "seed", 0, 2**64 - 1)
        w = [as_int(v, n, 0, 2**32 - 1) for v, n in ((i, "i"), (m, "m"), (k, "k"),
                                                      (block, "block"), (stream, "stream"))]
        out = (c_uint32 * 4)()
        self.dll.crpfb_rng_draw(None, seed, *w, out)
        return tuple(out)

    def uniform(self, w: int) -> float:
        """crpfb_rng_uniform of one word."""
        return self.dll.crpfb_rng_uniform(as_int(w, "w", 0, 2**32 - 1))

    def normal(self, w0: int, w1: int) -> float:
        """crpfb_rng_normal of two words."""
        return self.dll.crpfb_rng_normal(as_int(w0, "w0", 0, 2**32 - 1),
                                         as_int(w1, "w1", 0, 2**32 - 1))


_default = None


def library() -> Library:
    """The default library ($CRPFB_LIB, the package's, or build/libcrpfb.so), loaded once."""
    global _default
    if _default is None:
        _default = Library()
    return _default


def load(path) -> Library:
    """Load another build (e.g. the double build) as a separate Library."""
    return Library(path)


def lib_or_default(lib=None) -> Library:
    """lib, else the default library."""
    return lib if lib is not None else library()


def aligned_bytes(nbytes, align=64):
    """(owner, address): a zeroed numpy buffer of nbytes at an aligned address."""
    raw = np.zeros(nbytes + align, dtype=np.uint8)
    off = (-raw.ctypes.data) % align
    view = raw[off:off + nbytes]  # the view keeps raw alive
    return view, raw.ctypes.data + off
