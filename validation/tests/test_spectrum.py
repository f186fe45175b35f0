# SPDX-License-Identifier: GPL-3.0-or-later
"""Amplitude spectra of known sinusoid sums."""

import numpy as np
import pytest

from sloshpost.spectrum import (amplitude_spectrum, dominant_frequency,
                                is_uniform, resample_uniform)


def signal(t):
    return (300.0 + 2.0 * np.sin(2 * np.pi * 0.85 * t + 0.3)
            + 0.7 * np.sin(2 * np.pi * 3.1 * t) + 0.2 * np.cos(2 * np.pi * 7 * t))


@pytest.mark.parametrize("window", [None, "hann"])
def test_dominant_frequency_of_a_sinusoid_sum(window):
    t = np.arange(0, 40.0, 0.01)
    spec = amplitude_spectrum(t, signal(t), window=window)
    assert not spec.resampled and spec.n == t.size
    assert spec.dt == pytest.approx(0.01)
    assert spec.resolution == pytest.approx(1 / 40.0)
    assert abs(dominant_frequency(spec) - 0.85) <= spec.resolution
    # the second component, alone in its band
    f2 = dominant_frequency(spec, fmin=2.0, fmax=5.0)
    assert abs(f2 - 3.1) <= spec.resolution
    assert spec.frequencies[-1] == pytest.approx(50.0)


def test_amplitudes_of_bin_centred_sinusoids():
    """0.85 Hz over 40 s is bin 34: the amplitudes come out exactly (no
    window) and with the coherent gain divided out (Hann)."""
    t = np.arange(0, 40.0, 0.01)
    for window, rel in ((None, 1e-9), ("hann", 1e-3)):
        spec = amplitude_spectrum(t, signal(t), window=window)
        amp = dict(zip(np.round(spec.frequencies, 6), spec.amplitudes))
        assert amp[0.85] == pytest.approx(2.0, rel=rel)
        assert amp[7.0] == pytest.approx(0.2, rel=rel)
        assert amp[0.0] < 1e-6                            # mean removed


def test_non_uniform_samples_are_resampled():
    rng = np.random.default_rng(5)
    dt = 0.01 * (1 + 0.4 * rng.uniform(-1, 1, 4000))
    t = np.cumsum(dt)
    assert not is_uniform(t)
    spec = amplitude_spectrum(t, signal(t), window="hann")
    assert spec.resampled
    assert spec.dt == pytest.approx(np.median(np.diff(t)), rel=1e-12)
    assert abs(dominant_frequency(spec) - 0.85) <= spec.resolution
    tu, vu = resample_uniform([0, 1, 3], [0, 10, 30], dt=0.5)
    np.testing.assert_allclose(tu, [0, 0.5, 1, 1.5, 2, 2.5, 3])
    np.testing.assert_allclose(vu, 10 * tu)


def test_zero_frequency_is_excluded():
    t = np.arange(0, 10.0, 0.01)
    spec = amplitude_spectrum(t, 1000.0 + np.sin(2 * np.pi * 1.5 * t),
                              detrend=False)
    assert spec.amplitudes[0] == pytest.approx(1000.0)
    assert dominant_frequency(spec) == pytest.approx(1.5)
    with pytest.raises(ValueError, match="band"):
        dominant_frequency(spec, fmin=100.0)
    with pytest.raises(ValueError, match="window"):
        amplitude_spectrum(t, t, window="kaiser")
