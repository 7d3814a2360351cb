"""The library's deterministic CGG noise (include/crpfb/crpfb_noise.h).

``model(seed, window, shape, n)`` is a numpy implementation of the exact
mapping documented in the header (counter-based, so any sample is a pure
function of (seed, window, n)); ``cgg(seed, window, shape, n)`` calls the C
function through the binding.
"""

import ctypes
import math
from ctypes import POINTER, c_double, c_int, c_size_t, c_uint64, c_void_p

import numpy as np

from . import philox

NOISE_STREAM = 3
SHAPE_MIN = 0.1
SHAPE_MAX = 10.0


def _u32(w):
    """(w + 0.5) * 2^-32, in (0, 1), double."""
    return (np.asarray(w, dtype=np.uint32).astype(np.float64) + 0.5) * 2.0 ** -32


def _words(seed, window, j, n_idx):
    window = int(window) & 0xFFFFFFFFFFFFFFFF
    return philox.draw(seed, n_idx, window & 0xFFFFFFFF, window >> 32, j, NOISE_STREAM)


def model(seed, window, shape, n):
    """Complex128 array of n samples of the library's CGG noise of this shape."""
    n_idx = np.arange(n, dtype=np.uint64)
    a = 1.0 / shape
    w = _words(seed, window, 0, n_idx)
    phi = 2.0 * np.pi * _u32(w[3])
    if a in (1.0, 2.0, 3.0):
        # a sum of a exponentials: g = -(ln u(w0) [+ ln u(w1) [+ ln u(w2)]]), in that order
        acc = np.log(_u32(w[0]))
        for t in range(1, int(a)):
            acc = acc + np.log(_u32(w[t]))
        g = -acc
    else:
        b = a if a >= 1.0 else a + 1.0
        d = b - 1.0 / 3.0
        c = 1.0 / math.sqrt(9.0 * d)
        g = np.full(n, d)
        todo = np.ones(n, dtype=bool)
        for j in range(1, 65):
            if not todo.any():
                break
            idx = np.nonzero(todo)[0]
            wj = _words(seed, window, j, n_idx[idx])
            x = np.sqrt(-2.0 * np.log(_u32(wj[0]))) * np.cos(2.0 * np.pi * _u32(wj[1]))
            v = (1.0 + c * x) ** 3
            with np.errstate(invalid="ignore", divide="ignore"):
                ok = (v > 0) & (np.log(_u32(wj[2])) < x * x / 2 + d - d * v + d * np.log(v))
            g[idx[ok]] = d * v[ok]
            todo[idx[ok]] = False
        if a < 1.0:
            g = g * _u32(w[0]) ** (1.0 / a)
    alpha = math.gamma(2.0 / shape) / math.gamma(1.0 / shape)
    r = np.power(g, 0.5 / shape) * math.sqrt(1.0 / alpha)
    return r * np.cos(phi) + 1j * (r * np.sin(phi))


def _declare(lib):
    d = lib.dll
    if getattr(lib, "_noise_declared", False):
        return
    if not hasattr(d, "crpfb_noise_cgg"):
        raise AttributeError(f"crpfb: {lib.path} has no crpfb_noise_cgg")
    d.crpfb_noise_cgg.argtypes = [c_uint64, c_uint64, c_double, c_void_p, c_size_t]
    d.crpfb_noise_cgg.restype = c_int
    d.crpfb_noise_gaussian.argtypes = [c_uint64, c_uint64, c_void_p, c_size_t]
    d.crpfb_noise_gaussian.restype = c_int
    d.crpfb_noise_add_signal.argtypes = [c_void_p, c_void_p, c_double, c_size_t]
    d.crpfb_noise_add_signal.restype = c_int
    lib._noise_declared = True


def noise_available(lib=None):
    from . import binding
    lib = lib or binding.library()
    return hasattr(lib.dll, "crpfb_noise_cgg")


def cgg(seed, window, shape, n, lib=None):
    """crpfb_noise_cgg: complex array (complex64 for the float build)."""
    from . import binding
    lib = lib or binding.library()
    _declare(lib)
    buf = np.empty(2 * n, dtype=lib.dtype)
    lib.check(lib.dll.crpfb_noise_cgg(int(seed), int(window), float(shape),
                                      buf.ctypes.data if n else None, int(n)), "crpfb_noise_cgg")
    return buf.view(lib.cdtype)


def gaussian(seed, window, n, lib=None):
    from . import binding
    lib = lib or binding.library()
    _declare(lib)
    buf = np.empty(2 * n, dtype=lib.dtype)
    lib.check(lib.dll.crpfb_noise_gaussian(int(seed), int(window),
                                           buf.ctypes.data if n else None, int(n)),
              "crpfb_noise_gaussian")
    return buf.view(lib.cdtype)
