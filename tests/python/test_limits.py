"""The clairvoyant limits of tools/research/bench.py (true phase known): known
answers on noiseless signals, the exact H0 quantiles and H1 law in Gaussian
noise (scipy.stats), the vectorised front end against the reference model,
and the bench's windows unchanged by asking for phases."""

import math
import sys

import numpy as np
import pytest
from scipy import stats

from conftest import REPO

_path = list(sys.path)
sys.path.insert(0, str(REPO / "tools" / "research"))
import bench  # noqa: E402  (it puts tools/python first on sys.path: undone below)
import limits  # noqa: E402
sys.path[:] = _path

from crpfb import reference, signals  # noqa: E402

N, L = bench.N, 32


def _coherent(shape=1.0):
    det = bench.Clairvoyant("coherent")
    det.set_noise(shape)
    return det


def _subinterval(shape=1.0):
    det = bench.Clairvoyant("subinterval")
    det.set_noise(shape)
    return det


@pytest.mark.parametrize("amp", [1.0, 0.1, 3.7])
def test_noiseless_chirp_known_answer(amp):
    rng = np.random.default_rng(1)
    phi = np.stack([np.angle(signals.s1(rng, 1.0, 0.0, b=0.0)[0]) for _ in range(3)])
    z = amp * np.exp(1j * (phi + rng.uniform(0, 2 * np.pi, (3, 1))))  # any constant phase
    np.testing.assert_allclose(_coherent()(z, phi), N * N * amp * amp, rtol=1e-12)
    np.testing.assert_allclose(_subinterval()(z, phi), N * amp * amp, rtol=1e-12)
    # the phase front end makes any constant-modulus chirp unit: N^2, whatever amp
    np.testing.assert_allclose(_coherent(0.5)(z, phi), N * N, rtol=1e-12)
    # a wrong phase loses: the IF off by 3 Hz spreads the sum
    off = phi + 2 * np.pi * 3.0 * np.arange(N) / bench.FS
    assert np.all(_coherent()(z, off) < 0.05 * N * N * amp * amp)


def test_h0_quantiles_are_exact_in_gaussian_noise():
    """|sum|^2 of N unit CN(0, 1) samples is N Exp(1); the subinterval sum is
    Gamma(K, 1): the empirical quantiles over 10,000 windows (with the phase of
    a random s1 signal each, as the bench does) within 4 standard errors."""
    n = 10000
    z, phi = zip(*bench.windows([7, 1], n, 1.0, phases=True, batch=2500))
    z, phi = np.concatenate(z), np.concatenate(phi)
    for det, law in ((_coherent(), stats.expon(scale=N)), (_subinterval(), stats.gamma(N // L))):
        v = det(z, phi)
        for p in (1e-2, 1e-3):
            q = law.isf(p)
            se = math.sqrt(p * (1 - p) / n) / law.pdf(q)
            assert abs(np.quantile(v, 1 - p) - q) < 4 * se, (det.mode, p)
    assert limits.exact_threshold("coherent") == pytest.approx(N * math.log(1e3), rel=1e-12)


def test_h1_pd_matches_the_exact_law():
    """s1 (b = 0.6) at -15 dB in Gaussian noise at the exact thresholds: the
    simulated Pd of both statistics against the Rician / noncentral chi-square
    law (limits.exact_gauss), within 4 standard errors of 2,000 signals."""
    n, snr = 2000, -15
    z, phi = zip(*bench.windows([7, 2], n, 1.0, "s1", snr, phases=True, batch=1000))
    z, phi = np.concatenate(z), np.concatenate(phi)
    for det in (_coherent(), _subinterval()):
        pd = np.mean(det(z, phi) > limits.exact_threshold(det.mode))
        want = limits.exact_gauss(det.mode, snr, 0.6)
        assert abs(pd - want) < 4 * math.sqrt(want * (1 - want) / n) + 1e-3, (det.mode, pd, want)


@pytest.mark.parametrize("shape", [0.5, 0.7])
def test_front_end_batch_is_the_reference(shape):
    rng = np.random.default_rng(3)
    z = signals.cgg_noise(rng, 4 * N, 0.5).reshape(4, N)
    z[0, :5] = 0
    want = np.stack([reference.front_end(w, shape) for w in z])
    np.testing.assert_allclose(bench.front_end_batch(z, shape), want, rtol=1e-13, atol=1e-15)
    assert bench.front_end_batch(z, 1.0) is not None
    np.testing.assert_array_equal(bench.front_end_batch(z, 1.0), z)


def test_phases_leave_the_windows_unchanged():
    for fam in (None, "s1-fading"):
        a = [z for z, _ in bench.windows([5], 100, 0.5, fam, -12, batch=64)]
        b = [(z, p) for z, p in bench.windows([5], 100, 0.5, fam, -12, batch=64, phases=True)]
        for x, (y, p) in zip(a, b):
            np.testing.assert_array_equal(x, y)
            assert p.shape == y.shape
