"""The FB-CRPF's H0 region: convex hull of noise-only (Psi, TV) points at a
false-alarm rate, learned by the library (crpfb_hull.h).

    h0 = crpfb.hull_learn(glr_h0, tv_h0, pfa=1e-3)
    h0.detect(glr, tv)     # True strictly outside the hull (scalars or arrays)
"""

import ctypes
from ctypes import POINTER, c_double, c_int, c_size_t, c_void_p

import numpy as np

from .binding import _lib


def _declare(lib):
    d = lib.dll
    if getattr(lib, "_hull_declared", False):
        return d
    dp = POINTER(c_double)
    for name, res, args in (
            ("crpfb_hull_work_bytes", c_size_t, [c_size_t]),
            ("crpfb_hull_peel_count", c_size_t, [c_size_t, c_double]),
            ("crpfb_hull_learn", c_int, [dp, dp, c_size_t, c_size_t, c_void_p, c_size_t, dp, dp,
                                         c_size_t, POINTER(c_size_t)]),
            ("crpfb_hull_outside", c_int, [dp, dp, c_size_t, c_double, c_double]),
            ("crpfb_hull_area", c_double, [dp, dp, c_size_t])):
        fn = getattr(d, name)
        fn.restype = res
        fn.argtypes = args
    lib._hull_declared = True
    return d


def _ptr(a):
    return a.ctypes.data_as(POINTER(c_double))


class Hull:
    """A counter-clockwise convex polygon (the H0 region)."""

    def __init__(self, x, y, peeled, lib=None):
        self.x = np.ascontiguousarray(x, dtype=np.float64)
        self.y = np.ascontiguousarray(y, dtype=np.float64)
        self.peeled = int(peeled)
        self._lib = _lib(lib)

    @property
    def vertices(self):
        return np.column_stack([self.x, self.y])

    @property
    def area(self):
        d = _declare(self._lib)
        return float(d.crpfb_hull_area(_ptr(self.x), _ptr(self.y), self.x.size))

    def detect(self, glr, tv):
        """True where (glr, tv) lies strictly outside the hull."""
        d = _declare(self._lib)
        g, t = np.broadcast_arrays(np.asarray(glr, dtype=np.float64),
                                   np.asarray(tv, dtype=np.float64))
        out = np.fromiter((d.crpfb_hull_outside(_ptr(self.x), _ptr(self.y), self.x.size,
                                                float(a), float(b))
                           for a, b in zip(g.ravel(), t.ravel())), dtype=bool, count=g.size)
        out = out.reshape(g.shape)
        return bool(out) if out.ndim == 0 else out

    def __repr__(self):
        return f"Hull({self.x.size} vertices, {self.peeled} points peeled)"


def hull_peel_count(n, pfa, lib=None):
    return int(_declare(_lib(lib)).crpfb_hull_peel_count(int(n), float(pfa)))


def hull_learn(glr, tv, pfa=None, peel=None, lib=None):
    """Hull of the H0 points (glr[i], tv[i]) after greedy area peeling of
    floor(pfa n) of them (or `peel` points)."""
    lib = _lib(lib)
    d = _declare(lib)
    x = np.ascontiguousarray(np.ravel(glr), dtype=np.float64)
    y = np.ascontiguousarray(np.ravel(tv), dtype=np.float64)
    if x.size != y.size:
        raise ValueError("hull_learn: glr and tv differ in length")
    if (pfa is None) == (peel is None):
        raise ValueError("hull_learn: give exactly one of pfa, peel")
    if peel is None:
        if not 0.0 <= float(pfa) < 1.0:
            raise ValueError(f"hull_learn: pfa {pfa} outside [0, 1)")
        peel = hull_peel_count(x.size, pfa, lib)
    n = x.size
    work = np.zeros(max(int(d.crpfb_hull_work_bytes(n)), 1), dtype=np.uint8)
    vx = np.empty(max(n, 1))
    vy = np.empty(max(n, 1))
    count = c_size_t()
    lib.check(d.crpfb_hull_learn(_ptr(x), _ptr(y), n, int(peel), work.ctypes.data, work.size,
                                 _ptr(vx), _ptr(vy), vx.size, ctypes.byref(count)),
              "crpfb_hull_learn")
    h = count.value
    return Hull(vx[:h].copy(), vy[:h].copy(), peel, lib)
