"""The library's deterministic CGG noise against the numpy model of its documented mapping,
and against the distribution's stated moments."""

import numpy as np
import pytest

import crpfb
from crpfb import noise, signals


@pytest.mark.parametrize("shape", [0.5, 1.0, 1.0 / 3.0, 0.3, 0.7, 2.0, 5.0])
@pytest.mark.parametrize("seed,window", [(0, 0), (12345678901234, 2 ** 33 + 5)])
def test_c_noise_matches_model(any_lib, shape, seed, window):
    if not noise.noise_available(any_lib):
        pytest.fail("library has no crpfb_noise_cgg", pytrace=False)
    n = 4000
    c = noise.cgg(seed, window, shape, n, lib=any_lib).astype(np.complex128)
    m = noise.model(seed, window, shape, n)
    tol = 2e-7 if not any_lib.is_double else 1e-12
    err = np.abs(c - m) / np.maximum(np.abs(m), 1e-30)
    assert np.max(err) < tol, f"sample {int(np.argmax(err))}: {c[np.argmax(err)]} vs {m[np.argmax(err)]}"


@pytest.mark.parametrize("shape", [0.5, 1.0])
def test_model_moments(shape):
    n = 400_000
    w = noise.model(7, 1, shape, n)
    p = np.abs(w) ** 2
    m2, m4 = signals.cgg_moment(shape, 2), signals.cgg_moment(shape, 4)
    assert abs(p.mean() - 1) < 6 * np.sqrt((m2 - 1) / n)
    assert abs((p ** 2).mean() - m2) < 6 * np.sqrt((m4 - m2 ** 2) / n)


def test_noise_errors(lib):
    with pytest.raises(crpfb.CrpfbError) as e:
        noise.cgg(0, 0, 0.01, 10, lib=lib)
    assert e.value.name == "CRPFB_E_ARGUMENT"
    with pytest.raises(crpfb.CrpfbError) as e:
        noise.cgg(0, 0, float("nan"), 10, lib=lib)
    assert e.value.name == "CRPFB_E_ARGUMENT"


def test_windows_independent_and_reproducible(lib):
    a = noise.cgg(5, 0, 0.5, 100, lib=lib)
    b = noise.cgg(5, 1, 0.5, 100, lib=lib)
    assert np.array_equal(a, noise.cgg(5, 0, 0.5, 100, lib=lib))
    assert not np.array_equal(a, b)
    # a prefix is the same samples (pure function of the sample index)
    assert np.array_equal(noise.cgg(5, 0, 0.5, 10, lib=lib), a[:10])


@pytest.mark.parametrize("window", [0, 1, 2, 3, 4, 5, 9, 2 ** 33 + 3])
def test_shape_family_matches_model(any_lib, window):
    """crpfb_noise_cgg_mix (the noise of the adaptive front end's table entries):
    window w is the documented mapping of shape 1, 0.85, 0.6, 0.45, 0.35 for
    w % 5 = 0 .. 4 (shapes written out here, as crpfb_noise.h gives them)."""
    shape = (1.0, 0.85, 0.6, 0.45, 0.35)[window % 5]
    assert noise.MIX_SHAPES[window % 5] == shape
    c = noise.cgg_mix(99, window, 1000, lib=any_lib).astype(np.complex128)
    m = noise.model(99, window, shape, 1000)
    tol = 2e-7 if not any_lib.is_double else 1e-12
    assert np.max(np.abs(c - m) / np.maximum(np.abs(m), 1e-30)) < tol
