"""Test signals and noise of the paper (docs/spec.md §7).

All functions take a numpy Generator ``rng`` (np.random.default_rng(seed)).

    s, f_true = s1(rng, T=1.0, snr_db=-11)       # clean signal, true IF per sample
    s, f_true = s2(rng, T=1.0, snr_db=-11)
    w = cgg_noise(rng, n, shape=0.5)             # unit-variance circular CGG noise
"""

import math

import numpy as np

SAMPLE_RATE = 512.0


def _time(T, fs):
    n = int(round(T * fs))
    return np.arange(n) / fs


def s1(rng, T, snr_db, b=0.6, fs=SAMPLE_RATE, coeffs=None, return_coeffs=False):
    """s1(t) = a (1 + b cos 12 pi t) exp(j 2 pi (a1 t + a2 t^2/2 + a3 t^3/3 + a4 t^4/4)).

    a1..a4 ~ U[-20, 20] (or ``coeffs``); a from SNR = 10 log10(a^2 (1 + b^2 / 2)).
    Returns (signal, IF) with IF f1(t) = a1 + a2 t + a3 t^2 + a4 t^3, t = n / fs.
    """
    if not 0.0 <= b <= 1.0:
        raise ValueError(f"b = {b!r} is outside [0, 1]")
    t = _time(T, fs)
    a1, a2, a3, a4 = rng.uniform(-20.0, 20.0, 4) if coeffs is None else coeffs
    a = math.sqrt(10.0 ** (snr_db / 10.0) / (1.0 + b * b / 2.0))
    phase = a1 * t + a2 * t ** 2 / 2 + a3 * t ** 3 / 3 + a4 * t ** 4 / 4
    s = a * (1.0 + b * np.cos(12 * np.pi * t)) * np.exp(2j * np.pi * phase)
    f = a1 + a2 * t + a3 * t ** 2 + a4 * t ** 3
    if return_coeffs:
        return s, f, (a1, a2, a3, a4)
    return s, f


def s2(rng, T, snr_db, fs=SAMPLE_RATE, b=None):
    """s2(t) = a exp(-j b cos 2 pi t), b ~ U[-40, 40], SNR = 20 log10(a).

    Returns (signal, IF) with IF f2(t) = b sin(2 pi t).
    """
    t = _time(T, fs)
    if b is None:
        b = rng.uniform(-40.0, 40.0)
    a = 10.0 ** (snr_db / 20.0)
    s = a * np.exp(-1j * b * np.cos(2 * np.pi * t))
    f = b * np.sin(2 * np.pi * t)
    return s, f


def cgg_alpha(shape):
    return math.gamma(2.0 / shape) / math.gamma(1.0 / shape)


def cgg_noise(rng, n, shape=0.5):
    """Circular complex generalized Gaussian noise, E|w|^2 = 1.

    |w|^2 = g^(1/s) / alpha, g ~ Gamma(1/s, 1), alpha = Gamma(2/s) / Gamma(1/s),
    phase uniform on [0, 2 pi). shape 1 is the complex Gaussian; 0.5 heavy tailed.
    """
    if shape <= 0:
        raise ValueError(f"shape = {shape!r} is not positive")
    g = rng.gamma(1.0 / shape, 1.0, n)
    r = np.sqrt(g ** (1.0 / shape) / cgg_alpha(shape))
    return r * np.exp(2j * np.pi * rng.random(n))


def cgg_moment(shape, order):
    """E|w|^(2 order) of cgg_noise: Gamma((order+1)/s) Gamma(1/s)^(order-1) / Gamma(2/s)^order."""
    s = shape
    return (math.gamma((order + 1) / s) * math.gamma(1 / s) ** (order - 1)
            / math.gamma(2 / s) ** order)
