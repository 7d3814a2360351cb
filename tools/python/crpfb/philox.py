"""Philox4x32-10 counter-based generator in numpy (Salmon et al., SC'11).

Vectorised over counters: every argument may be a numpy array (broadcast
together) of uint32 values. The word-to-number mappings are those of
include/crpfb/crpfb_rng.h, evaluated in double:

    uniform(w)     = ((w >> 9) + 0.5) * 2^-23
    normal(w0, w1) = sqrt(-2 ln uniform(w0)) * cos(2 pi uniform(w1))

The counter layout used by the bank (docs/spec.md §4, docs/algorithm.md):

    key = (seed & 0xffffffff, seed >> 32)
    ctr = (i, m, k, (p << 2) | stream)
"""

import numpy as np

PHILOX_M0 = np.uint64(0xD2511F53)
PHILOX_M1 = np.uint64(0xCD9E8D57)
PHILOX_W0 = 0x9E3779B9
PHILOX_W1 = 0xBB67AE85
_MASK32 = np.uint64(0xFFFFFFFF)
_SHIFT32 = np.uint64(32)

STREAM_INIT = 0
STREAM_PROPAGATE = 1
STREAM_RESAMPLE = 2


def philox4x32_10(key, ctr0, ctr1, ctr2, ctr3):
    """Return (w0, w1, w2, w3), uint32 arrays, of Philox4x32-10(key, ctr).

    key is a pair of 32-bit integers (k0, k1); ctr0..ctr3 broadcast together.
    """
    c0, c1, c2, c3 = np.broadcast_arrays(
        *(np.asarray(c, dtype=np.uint64) & _MASK32 for c in (ctr0, ctr1, ctr2, ctr3)))
    c0, c1, c2, c3 = (np.array(c, dtype=np.uint64) for c in (c0, c1, c2, c3))
    k0 = int(key[0]) & 0xFFFFFFFF
    k1 = int(key[1]) & 0xFFFFFFFF
    for rnd in range(10):
        if rnd:
            k0 = (k0 + PHILOX_W0) & 0xFFFFFFFF
            k1 = (k1 + PHILOX_W1) & 0xFFFFFFFF
        p0 = PHILOX_M0 * c0
        p1 = PHILOX_M1 * c2
        hi0, lo0 = p0 >> _SHIFT32, p0 & _MASK32
        hi1, lo1 = p1 >> _SHIFT32, p1 & _MASK32
        c0 = hi1 ^ c1 ^ np.uint64(k0)
        c1 = lo1
        c2 = hi0 ^ c3 ^ np.uint64(k1)
        c3 = lo0
    return tuple(c.astype(np.uint32) for c in (c0, c1, c2, c3))


def seed_key(seed):
    seed = int(seed) & 0xFFFFFFFFFFFFFFFF
    return (seed & 0xFFFFFFFF, seed >> 32)


def draw(seed, i, m, k, block, stream):
    """Words of the bank's counter (i, m, k, (block << 2) | stream) under seed."""
    word3 = (np.asarray(block, dtype=np.uint64) << np.uint64(2)) | np.uint64(stream)
    return philox4x32_10(seed_key(seed), i, m, k, word3)


def uniform(w):
    """((w >> 9) + 0.5) * 2^-23, in (0, 1), exact in float and double."""
    w = np.asarray(w, dtype=np.uint32)
    return ((w >> np.uint32(9)).astype(np.float64) + 0.5) * 2.0 ** -23


def normal(w0, w1):
    """Box-Muller from two words, in double."""
    return np.sqrt(-2.0 * np.log(uniform(w0))) * np.cos(2.0 * np.pi * uniform(w1))
