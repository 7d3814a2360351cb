"""The FB-CRPF's H0 region: convex hull of noise-only (Psi, TV) points at a
false-alarm rate, learned by the library (crpfb_hull.h).

    h0 = crpfb.hull_learn(glr_h0, tv_h0, pfa=1e-3)
    h0.detect(glr, tv)     # True strictly outside the hull (scalars or arrays)

R = floor(pfa n) is a nominal depth: a fresh H0 point leaves that hull more
often than pfa (the hull's vertices are themselves H0 points on its edge).
To meet the rate, give held-out H0 points from the same distribution:

    h0 = crpfb.hull_learn(glr_h0, tv_h0, pfa=1e-3, holdout=(glr_ho, tv_ho))
    h0.peeled, h0.holdout_pfa   # the depth chosen, its held-out rate
"""

import ctypes
from ctypes import POINTER, c_double, c_int, c_size_t, c_void_p

import numpy as np

from ._checks import as_int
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
            ("crpfb_hull_calibrate", c_int, [dp, dp, c_size_t, dp, dp, c_size_t, c_double,
                                             c_void_p, c_size_t, dp, dp, c_size_t,
                                             POINTER(c_size_t), POINTER(c_size_t),
                                             POINTER(c_size_t)]),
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

    def __init__(self, x, y, peeled, lib=None, holdout_pfa=None, holdout_n=None):
        self.x = np.ascontiguousarray(x, dtype=np.float64)
        self.y = np.ascontiguousarray(y, dtype=np.float64)
        self.peeled = as_int(peeled, "peeled", 0, 2**64 - 1)
        self.holdout_pfa = holdout_pfa  # the held-out rate outside (calibrated hulls)
        self.holdout_n = holdout_n
        self._lib = _lib(lib)

    @property
    def vertices(self):
        """The hull's vertices, an (n, 2) array of (glr, tv), counter-clockwise."""
        return np.column_stack([self.x, self.y])

    @property
    def area(self):
        """Area of the hull (crpfb_hull_area)."""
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
    """Points peeled for n H0 points at pfa: floor(pfa n) (crpfb_hull_peel_count)."""
    n = as_int(n, "n", 0, 2**64 - 1)
    return int(_declare(_lib(lib)).crpfb_hull_peel_count(n, float(pfa)))


def _points(glr, tv, what):
    x = np.ascontiguousarray(np.ravel(glr), dtype=np.float64)
    y = np.ascontiguousarray(np.ravel(tv), dtype=np.float64)
    if x.size != y.size:
        raise ValueError(f"hull_learn: {what} glr and tv differ in length ({x.size}, {y.size})")
    return x, y


def hull_learn(glr, tv, pfa=None, peel=None, holdout=None, lib=None):
    """Hull of the H0 points (glr[i], tv[i]) after greedy area peeling of
    floor(pfa n) of them (or `peel` points). With holdout=(glr_h, tv_h), H0
    points not used for learning, the depth is the one whose fraction of
    held-out points outside is nearest pfa (crpfb_hull_calibrate)."""
    from ._checks import as_int
    lib = _lib(lib)
    d = _declare(lib)
    x, y = _points(glr, tv, "training")
    if (pfa is None) == (peel is None):
        raise ValueError(f"hull_learn: give exactly one of pfa, peel (pfa={pfa!r}, peel={peel!r})")
    if holdout is not None and pfa is None:
        raise ValueError(f"hull_learn: holdout needs pfa (the rate to meet), not pfa=None "
                         f"with peel={peel!r}")
    if pfa is not None:
        pfa = float(pfa)
        if not 0.0 <= pfa < 1.0:
            raise ValueError(f"hull_learn: pfa {pfa} outside [0, 1)")
    n = x.size
    work = np.zeros(max(int(d.crpfb_hull_work_bytes(n)), 1), dtype=np.uint8)
    vx = np.empty(max(n, 1))
    vy = np.empty(max(n, 1))
    count = c_size_t()
    if holdout is not None:
        try:
            hg, ht = holdout
        except (TypeError, ValueError):
            raise TypeError(f"hull_learn: holdout must be a pair (glr, tv) of arrays, not "
                            f"{type(holdout).__name__} {holdout!r:.60}") from None
        hx, hy = _points(hg, ht, "holdout")
        if not 0.0 < pfa:
            raise ValueError(f"hull_learn: pfa {pfa} must be > 0 with a holdout")
        if pfa * hx.size < 1.0:
            raise ValueError(f"hull_learn: {hx.size} held-out points cannot resolve pfa {pfa} "
                             f"(need at least 1 / pfa, better 100 / pfa)")
        got, out = c_size_t(), c_size_t()
        lib.check(d.crpfb_hull_calibrate(_ptr(x), _ptr(y), n, _ptr(hx), _ptr(hy), hx.size, pfa,
                                         work.ctypes.data, work.size, _ptr(vx), _ptr(vy),
                                         vx.size, ctypes.byref(count), ctypes.byref(got),
                                         ctypes.byref(out)),
                  "crpfb_hull_calibrate")
        h = count.value
        return Hull(vx[:h].copy(), vy[:h].copy(), got.value, lib,
                    holdout_pfa=out.value / hx.size, holdout_n=hx.size)
    if peel is None:
        peel = hull_peel_count(n, pfa, lib)
    peel = as_int(peel, "peel")  # the range (n - 3) is the C status
    lib.check(d.crpfb_hull_learn(_ptr(x), _ptr(y), n, peel, work.ctypes.data, work.size,
                                 _ptr(vx), _ptr(vy), vx.size, ctypes.byref(count)),
              "crpfb_hull_learn")
    h = count.value
    return Hull(vx[:h].copy(), vy[:h].copy(), peel, lib)
