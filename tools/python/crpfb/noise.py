"""The library's deterministic CGG noise (include/crpfb/crpfb_noise.h).

``model(seed, window, shape, n)`` is a numpy implementation of the exact
mapping documented in the header (counter-based, so any sample is a pure
function of (seed, window, n)); ``cgg(seed, window, shape, n)`` calls the C
function through the binding.
"""

import math
from typing import Optional

import numpy as np

from . import philox
from ._checks import SIZE, U64, as_int, as_real
from ._lib import NOISE, Library, lib_or_default

NOISE_STREAM = 3
SHAPE_MIN = 0.1
SHAPE_MAX = 10.0
# crpfb_noise_cgg_mix: window w takes MIX_SHAPES[w % 5] (the shape family the
# adaptive front end's table entries are made on)
MIX_SHAPES = (1.0, 0.85, 0.6, 0.45, 0.35)


def _u32(w):
    """(w + 0.5) * 2^-32, in (0, 1), double."""
    return (np.asarray(w, dtype=np.uint32).astype(np.float64) + 0.5) * 2.0 ** -32


def _words(seed, window, j, n_idx):
    window = int(window) & 0xFFFFFFFFFFFFFFFF
    return philox.draw(seed, n_idx, window & 0xFFFFFFFF, window >> 32, j, NOISE_STREAM)


def model(seed: int, window: int, shape: float, n: int) -> np.ndarray:
    """Complex128 array of n samples of the library's CGG noise of this shape."""
    seed, window, n = _ints(seed, window, n)
    shape = as_real(shape, "shape")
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


def _ints(seed, window, n):
    return (as_int(seed, "seed", *U64), as_int(window, "window", *U64), as_int(n, "n", *SIZE))


def _noise_lib(lib):
    lib = lib_or_default(lib)
    if not lib.has(NOISE):
        raise AttributeError(f"crpfb: {lib.path} has no crpfb_noise_cgg")
    return lib


def noise_available(lib: Optional[Library] = None) -> bool:
    """True when the library has the noise generators (crpfb_noise.h)."""
    return lib_or_default(lib).has(NOISE)


def _generate(lib, name, n, *args):
    """n complex samples from the C generator `name` called with args, then
    the buffer and n (complex64 for the float build)."""
    lib = _noise_lib(lib)
    buf = np.empty(2 * n, dtype=lib.dtype)
    lib.check(getattr(lib.dll, name)(*args, buf.ctypes.data if n else None, n), name)
    return buf.view(lib.cdtype)


def cgg(seed: int, window: int, shape: float, n: int, lib: Optional[Library] = None) -> np.ndarray:
    """crpfb_noise_cgg: n samples of window `window` of CGG noise of this shape
    (complex64 for the float build)."""
    seed, window, n = _ints(seed, window, n)
    return _generate(lib, "crpfb_noise_cgg", n, seed, window, as_real(shape, "shape"))


def cgg_mix(seed: int, window: int, n: int, lib: Optional[Library] = None) -> np.ndarray:
    """crpfb_noise_cgg_mix: window `window` of the shape family, CGG noise of
    shape MIX_SHAPES[window % 5]."""
    seed, window, n = _ints(seed, window, n)
    return _generate(lib, "crpfb_noise_cgg_mix", n, seed, window)


def gaussian(seed: int, window: int, n: int, lib: Optional[Library] = None) -> np.ndarray:
    """crpfb_noise_gaussian: n samples of window `window` of unit-power complex
    Gaussian noise."""
    seed, window, n = _ints(seed, window, n)
    return _generate(lib, "crpfb_noise_gaussian", n, seed, window)
