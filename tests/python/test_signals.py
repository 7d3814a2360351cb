"""Stated properties of the test signals and noise (docs/spec.md §7)."""

import math

import numpy as np
import pytest

from crpfb import signals

FS = 512.0


def _if_from_phase(s, fs=FS):
    """Instantaneous frequency from the unwrapped phase (central difference)."""
    ph = np.unwrap(np.angle(s))
    return (ph[2:] - ph[:-2]) * fs / (4 * np.pi)


@pytest.mark.parametrize("T", [0.5, 1.0])
@pytest.mark.parametrize("b", [0.0, 0.3, 0.6, 1.0])
@pytest.mark.parametrize("snr_db", [-16.0, -11.0, -7.0, 3.0])
def test_s1_snr_definition(T, b, snr_db):
    rng = np.random.default_rng(1)
    s, f = signals.s1(rng, T, snr_db, b=b)
    assert s.shape == f.shape == (int(T * FS),)
    # mean power over whole periods of the 6 Hz envelope is a^2 (1 + b^2/2)
    p = np.mean(np.abs(s) ** 2)
    assert 10 * math.log10(p) == pytest.approx(snr_db, abs=1e-9)


def test_s1_if_and_ranges():
    rng = np.random.default_rng(2)
    for _ in range(20):
        s, f, (a1, a2, a3, a4) = signals.s1(rng, 1.0, -5.0, return_coeffs=True)
        assert all(-20 <= a <= 20 for a in (a1, a2, a3, a4))
        t = np.arange(f.size) / FS
        assert np.allclose(f, a1 + a2 * t + a3 * t ** 2 + a4 * t ** 3)
        # IF of the phase matches the stated IF (to the central-difference error)
        assert np.max(np.abs(_if_from_phase(s) - f[1:-1])) < 0.05
        # within the paper's prior: |f| <= 80 Hz, |f'| <= 120 Hz/s on [0, 1]
        assert np.max(np.abs(f)) <= 80.0
        assert np.max(np.abs(a2 + 2 * a3 * t + 3 * a4 * t ** 2)) <= 120.0
        # the envelope is a (1 + b cos 12 pi t)
        env = np.abs(s)
        a = env[0] / 1.6
        assert np.allclose(env, a * (1 + 0.6 * np.cos(12 * np.pi * t)))


def test_s1_rejects_bad_b():
    with pytest.raises(ValueError):
        signals.s1(np.random.default_rng(0), 1.0, -10, b=1.5)


@pytest.mark.parametrize("snr_db", [-16.0, -11.0, 0.0])
def test_s2_snr_and_if(snr_db):
    rng = np.random.default_rng(3)
    for _ in range(10):
        s, f = signals.s2(rng, 1.0, snr_db)
        assert 20 * math.log10(np.abs(s[0])) == pytest.approx(snr_db, abs=1e-12)
        assert np.allclose(np.abs(s), 10 ** (snr_db / 20))  # constant modulus
        t = np.arange(f.size) / FS
        b = f[128] / np.sin(2 * np.pi * t[128])
        assert -40 <= b <= 40
        assert np.allclose(f, b * np.sin(2 * np.pi * t))
        assert np.max(np.abs(_if_from_phase(s) - f[1:-1])) < 0.05


@pytest.mark.parametrize("shape", [0.5, 1.0, 2.0])
def test_cgg_unit_variance_and_fourth_moment(shape):
    rng = np.random.default_rng(4)
    n = 1_000_000
    w = signals.cgg_noise(rng, n, shape=shape)
    p = np.abs(w) ** 2
    m2 = signals.cgg_moment(shape, 2)
    m4 = signals.cgg_moment(shape, 4)
    # standard errors of the sample moments, from the distribution's own moments
    se1 = math.sqrt((m2 - 1.0) / n)
    se2 = math.sqrt((m4 - m2 ** 2) / n)
    assert abs(np.mean(p) - 1.0) < 6 * se1
    assert abs(np.mean(p ** 2) - m2) < 6 * se2
    # circular: E[w^2] = 0, E[w] = 0, phase uniform
    assert abs(np.mean(w ** 2)) < 6 * math.sqrt(m2 / n)
    assert abs(np.mean(w)) < 6 * math.sqrt(1.0 / n)
    hist, _ = np.histogram(np.angle(w), bins=16, range=(-np.pi, np.pi))
    assert np.all(np.abs(hist / (n / 16) - 1) < 0.02)


def test_cgg_known_moments():
    # complex Gaussian: E|w|^4 = 2; shape 0.5: Gamma(6) Gamma(2) / Gamma(4)^2 = 10/3
    assert signals.cgg_moment(1.0, 2) == pytest.approx(2.0)
    assert signals.cgg_moment(0.5, 2) == pytest.approx(10.0 / 3.0)
    assert signals.cgg_moment(0.5, 1) == pytest.approx(1.0)


def test_cgg_shape1_is_complex_gaussian():
    # real and imaginary parts N(0, 1/2): compare the CDF of Re w with the normal CDF
    from scipy import stats
    rng = np.random.default_rng(5)
    w = signals.cgg_noise(rng, 200_000, shape=1.0)
    ks = stats.kstest(w.real, stats.norm(scale=math.sqrt(0.5)).cdf)
    assert ks.pvalue > 1e-3


def test_cgg_heavier_tail_for_small_shape():
    rng = np.random.default_rng(6)
    q = [np.quantile(np.abs(signals.cgg_noise(rng, 200_000, s)) ** 2, 0.9999)
         for s in (2.0, 1.0, 0.5)]
    assert q[0] < q[1] < q[2]
