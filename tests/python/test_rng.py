"""The numpy Philox4x32-10 against known answers and against the library."""

import numpy as np
import pytest

from crpfb import philox

# Known-answer vectors of Random123 (kat_vectors): ctr[4], key[2] -> out[4]
KAT = [
    ((0, 0, 0, 0), (0, 0), (0x6627E8D5, 0xE169C58D, 0xBC57AC4C, 0x9B00DBD8)),
    ((0xFFFFFFFF,) * 4, (0xFFFFFFFF,) * 2, (0x408F276D, 0x41C83B0E, 0xA20BC7C6, 0x6D5451FD)),
    ((0x243F6A88, 0x85A308D3, 0x13198A2E, 0x03707344), (0xA4093822, 0x299F31D0),
     (0xD16CFE09, 0x94FDCCEB, 0x5001E420, 0x24126EA1)),
]


@pytest.mark.parametrize("ctr,key,out", KAT)
def test_philox_known_answers_numpy(ctr, key, out):
    got = tuple(int(w) for w in philox.philox4x32_10(key, *ctr))
    assert got == out


@pytest.mark.parametrize("ctr,key,out", KAT)
def test_philox_known_answers_c(lib, ctr, key, out):
    assert lib.philox(key, ctr) == out


def test_philox_vectorised_matches_scalar():
    rng = np.random.default_rng(0)
    c = rng.integers(0, 2 ** 32, size=(4, 50), dtype=np.uint64)
    vec = philox.philox4x32_10((123, 456), *c)
    for j in range(50):
        one = philox.philox4x32_10((123, 456), *(int(x) for x in c[:, j]))
        assert tuple(int(w[j]) for w in vec) == tuple(int(w) for w in one)


def test_uniform_mapping_exact():
    w = np.array([0, 1, 511, 512, 0xFFFFFFFF, 0x80000000], dtype=np.uint32)
    u = philox.uniform(w)
    assert u[0] == 0.5 * 2.0 ** -23 and u[1] == u[0] and u[2] == u[0]
    assert u[3] == 1.5 * 2.0 ** -23
    assert u[4] == 1.0 - 0.5 * 2.0 ** -23
    assert u[5] == 0.5 + 0.5 * 2.0 ** -23
    assert np.all((u > 0) & (u < 1))
    # exact in float32
    assert np.all(u.astype(np.float32).astype(np.float64) == u)


def test_c_philox_random_counters(lib):
    rng = np.random.default_rng(1)
    for _ in range(200):
        key = tuple(int(x) for x in rng.integers(0, 2 ** 32, 2))
        ctr = tuple(int(x) for x in rng.integers(0, 2 ** 32, 4))
        ref = tuple(int(w) for w in philox.philox4x32_10(key, *ctr))
        assert lib.philox(key, ctr) == ref, (key, ctr)


def test_c_draw_counter_layout(lib):
    """crpfb_rng_draw: key = seed halves, ctr = (i, m, k, (p << 2) | stream)."""
    rng = np.random.default_rng(2)
    for _ in range(200):
        seed = int(rng.integers(0, 2 ** 63)) * 2 + int(rng.integers(0, 2))
        i, m, k = (int(x) for x in rng.integers(0, 2 ** 32, 3))
        p = int(rng.integers(0, 2 ** 30))
        stream = int(rng.integers(0, 3))
        ref = tuple(int(w) for w in philox.draw(seed, i, m, k, p, stream))
        assert lib.rng_draw(seed, i, m, k, p, stream) == ref


def test_c_uniform_and_normal(lib):
    rng = np.random.default_rng(3)
    w = rng.integers(0, 2 ** 32, 5000, dtype=np.uint64).astype(np.uint32)
    w2 = rng.integers(0, 2 ** 32, 5000, dtype=np.uint64).astype(np.uint32)
    u_ref = philox.uniform(w)
    u_c = np.array([lib.uniform(int(x)) for x in w])
    assert np.array_equal(u_c, u_ref)  # exact in both real types
    n_ref = philox.normal(w, w2)
    n_c = np.array([lib.normal(int(a), int(b)) for a, b in zip(w, w2)])
    # docs/algorithm.md: the library's ln/cos agree with double to ~1e-7 relative
    tol = 1e-6 if not lib.is_double else 1e-6
    assert np.max(np.abs(n_c - n_ref) / np.maximum(np.abs(n_ref), 1e-3)) < tol
    # extremes of the word range
    for a, b in [(0, 0), (0xFFFFFFFF, 0), (0, 0xFFFFFFFF), (0xFFFFFFFF, 0xFFFFFFFF),
                 (0x80000000, 0x40000000)]:
        r = float(philox.normal(np.uint32(a), np.uint32(b)))
        assert lib.normal(a, b) == pytest.approx(r, rel=1e-6, abs=1e-6)


def test_c_normal_double_build(lib_double):
    """The double build's ln/cos; precision reported (1e-9 would be double-accurate)."""
    rng = np.random.default_rng(4)
    w = rng.integers(0, 2 ** 32, (2, 3000), dtype=np.uint64).astype(np.uint32)
    n_ref = philox.normal(w[0], w[1])
    n_c = np.array([lib_double.normal(int(a), int(b)) for a, b in zip(w[0], w[1])])
    err = np.max(np.abs(n_c - n_ref) / np.maximum(np.abs(n_ref), 1e-3))
    assert err < 1e-12, f"double build normal() relative error {err:.3g}"
