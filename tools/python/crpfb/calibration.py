"""Thresholds calibrated on the library's own noise (include/crpfb/crpfb_calibrate.h).

    thr = crpfb.calibrate(cfg, 2000, 1e-3)                    # Gaussian noise
    thr = crpfb.calibrate(det, 2000, 1e-3, noise_shape=0.5)   # CGG(0.5) noise
    thr, psi = crpfb.calibrate(cfg, 2000, 1e-3, return_metrics=True)

One call, crpfb_calibrate: the detector runs on windows 0 .. windows-1 of
crpfb_noise_cgg(SEED, w, noise_shape) (the built-in source
crpfb_noise_cgg_source) and the threshold is the tail threshold of their
metrics (crpfb_threshold_tail: an exponential tail over the top
CRPFB_TAIL_FRACTION, 5 %). crpfb-detect --calibrate N and crpfb.archive make
the same call with the same seed, so the three agree bit for bit.

Progress goes to stderr as a tqdm bar with the number of windows as its
total, only when stderr is a terminal and quiet is not set.

(The module is crpfb.calibration, so that crpfb.calibrate stays the function.)
"""

import contextlib
import ctypes
import math
import sys
from ctypes import byref
from typing import Optional

import numpy as np

from ._checks import as_int, as_real
from ._lib import CALIBRATE, NOISE_FN, PROGRESS_FN, CggNoiseStruct, aligned_bytes
from .binding import Config, Detector
from .noise import SHAPE_MAX, SHAPE_MIN

SEED = 0x5EEDC0DE          # crpfb-detect --calibrate's noise
MAX_WINDOWS = 2**32 - 1    # crpfb-detect's bound on --calibrate
TAIL_FRACTION = 0.05       # CRPFB_TAIL_FRACTION
TAIL_MIN = 10              # CRPFB_TAIL_MIN


@contextlib.contextmanager
def progress_bar(total, desc, quiet=False):
    """A tqdm bar on stderr with this total, or None when quiet, when stderr
    is not a terminal or when tqdm is not installed."""
    bar = None
    if not quiet and getattr(sys.stderr, "isatty", lambda: False)():
        try:
            from tqdm import tqdm
        except ImportError:  # pragma: no cover - tqdm is a dependency of the package
            tqdm = None
        if tqdm is not None:
            bar = tqdm(total=total, desc=desc, unit=desc.split()[-1], file=sys.stderr,
                       leave=False)
    try:
        yield bar
    finally:
        if bar is not None:
            bar.refresh()   # the count reached, shown once before the line is cleared
            bar.close()


def _detector(detector_or_config):
    if isinstance(detector_or_config, Detector):
        return detector_or_config
    if isinstance(detector_or_config, Config):
        return Detector(detector_or_config, threshold=math.inf)
    raise TypeError("detector_or_config must be a crpfb.Detector or a crpfb.Config, not "
                    f"{type(detector_or_config).__name__} {detector_or_config!r}")


def calibrate(detector_or_config, windows: int, pfa: float, noise_shape: float = 1.0, *,
              quiet: bool = False, return_metrics: bool = False):
    """The tail threshold of crpfb_calibrate at pfa from Psi of noise windows
    0 .. windows-1 of crpfb_noise_cgg(SEED, w, noise_shape) (1: Gaussian).

    detector_or_config: a Detector (its threshold is not used; its threads
    are) or a Config. windows: 1 .. 2**32-1; the tail needs
    floor(windows * 0.05) >= 10 metrics, so at least 200 (fewer raise
    ValueError naming windows). pfa in (0, 1); noise_shape in 0.1 .. 10.
    With return_metrics, (threshold, metrics in window order)."""
    det = _detector(detector_or_config)
    windows = as_int(windows, "windows", 1, MAX_WINDOWS)
    pfa = as_real(pfa, "pfa")
    if not 0.0 < pfa < 1.0:
        raise ValueError(f"pfa = {pfa!r} is outside (0, 1)")
    noise_shape = as_real(noise_shape, "noise_shape")
    if not SHAPE_MIN <= noise_shape <= SHAPE_MAX:
        raise ValueError(f"noise_shape = {noise_shape!r} is outside {SHAPE_MIN:g} .. {SHAPE_MAX:g}")
    k = int(windows * TAIL_FRACTION)
    if k < TAIL_MIN and pfa < TAIL_FRACTION:
        raise ValueError(f"windows = {windows} leaves {k} metrics in the tail "
                         f"(floor(windows x {TAIL_FRACTION:g})), fewer than {TAIL_MIN}: "
                         f"give at least {math.ceil(TAIL_MIN / TAIL_FRACTION)}")
    lib = det.lib
    lib.require(CALIBRATE)
    d = lib.dll

    W = det.window_length
    ctx = CggNoiseStruct(SEED, noise_shape)
    pfa_arr = (ctypes.c_double * 1)(pfa)
    tail = lib.real(math.nan)
    metrics = np.zeros(windows, dtype=lib.dtype)
    window_mem, window_addr = aligned_bytes(2 * W * np.dtype(lib.dtype).itemsize)
    work_bytes = int(d.crpfb_calibrate_work_bytes(windows))
    if work_bytes == 0:
        raise ValueError(f"windows = {windows}: the scratch size overflows")
    work_mem, work_addr = aligned_bytes(work_bytes)

    cal = lib.CalibrationStruct()
    cal.noise = NOISE_FN(ctypes.cast(d.crpfb_noise_cgg_source, ctypes.c_void_p).value)
    cal.noise_ctx = ctypes.cast(byref(ctx), ctypes.c_void_p)
    cal.first_window = 0
    cal.windows = windows
    cal.gev_windows = 0
    cal.pfa = pfa_arr
    cal.n_pfa = 1
    cal.tail_thr = ctypes.pointer(tail)
    cal.tail_fraction = 0.0  # CRPFB_TAIL_FRACTION

    with progress_bar(windows, "calibration windows", quiet) as bar:
        if bar is not None:
            def step(_ctx, done, _total):
                bar.update(done - bar.n)
                return 0
            cb = PROGRESS_FN(step)   # kept alive for the call
            cal.progress = cb
            cal.progress_every = max(1, windows // 200)
        with det._lock:
            live = det._live() if det._live is not None else None
            if live is not None:
                live._take()  # the calibration overwrites the detector's last result
            det._live = None
            st = d.crpfb_calibrate(det._det, byref(cal), window_addr, W, metrics.ctypes.data,
                                   work_addr, work_bytes, None, None, None)
            det._has_result = False
    lib.check(st, "crpfb_calibrate")
    del window_mem, work_mem
    thr = float(tail.value)
    if math.isnan(thr):   # the documented too-few case (pfa >= 0.05 and windows * pfa < 1)
        raise ValueError(f"windows = {windows} is too few for pfa = {pfa!r}: "
                         f"no metric can exceed the threshold")
    return (thr, metrics) if return_metrics else thr
