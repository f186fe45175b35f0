# SPDX-License-Identifier: GPL-3.0-or-later
"""The linear modal solution of sway sloshing (sloshpost.linearsloshing)."""

import math

import numpy as np
import pytest

from sloshpost import linearsloshing as ls

L, H, RHO, G = 0.8, 0.35, 998.2, 9.81   # the rectangular tank of the tutorials


def test_first_natural_frequency_of_the_tutorial_tank():
    # the paper gives 5.8125 rad/s for this tank; linear theory 5.822
    w1 = ls.natural_frequency(1, L, H, G)
    assert w1 == pytest.approx(math.sqrt(G * math.pi / L * math.tanh(math.pi * H / L)), rel=1e-15)
    assert w1 == pytest.approx(5.8125, rel=2e-3)


@pytest.mark.parametrize("z", [0.0, -0.1, -0.25, -H])
def test_slow_sway_gives_the_quasi_static_tilt(z):
    # w << w1: the surface tilts by the acceleration over g, so the wall
    # reads rho A w^2 L/2 at every depth (error O((w/w1)^2))
    A, w = 0.0016, 1e-2 * ls.natural_frequency(1, L, H, G)
    p = ls.forced_pressure_amplitude(-L / 2, z, length=L, depth=H, amplitude=A, omega=w, rho=RHO, g=G)
    assert p / (RHO * A * w ** 2 * (-L / 2)) == pytest.approx(1, abs=2e-4)


@pytest.mark.parametrize("x", [-L / 2, -0.3, -0.1, 0.05, 0.37])
@pytest.mark.parametrize("ratio", [0.6, 1.3, 2.5])
def test_surface_pressure_is_rho_g_eta(x, ratio):
    # the dynamic free-surface condition, from two series that share only
    # the modal amplitudes: p_d(x, 0) = rho g eta(x); it holds only if the
    # expansion coefficients c_n of x are right
    A, w = 0.0016, ratio * ls.natural_frequency(1, L, H, G)
    kw = dict(length=L, depth=H, amplitude=A, omega=w, g=G)
    p = ls.forced_pressure_amplitude(x, 0.0, rho=RHO, modes=20000, **kw)
    eta = ls.surface_elevation_amplitude(x, modes=20000, **kw)
    assert p == pytest.approx(RHO * G * eta, rel=1e-4, abs=1e-9)


def test_response_grows_without_bound_at_resonance_and_changes_sign_past_it():
    A = 0.0016
    w1 = ls.natural_frequency(1, L, H, G)
    kw = dict(length=L, depth=H, amplitude=A, rho=RHO, g=G)
    static = RHO * A * w1 ** 2 * L / 2
    below = ls.forced_pressure_amplitude(-L / 2, -0.1, omega=0.999 * w1, **kw)
    above = ls.forced_pressure_amplitude(-L / 2, -0.1, omega=1.001 * w1, **kw)
    assert abs(below) > 100 * static and abs(above) > 100 * static
    assert np.sign(below) != np.sign(above)
    with pytest.raises(ValueError, match="natural frequency"):
        ls.forced_pressure_amplitude(-L / 2, -0.1, omega=w1, **kw)


def test_points_outside_the_water_are_refused():
    kw = dict(length=L, depth=H, amplitude=0.001, omega=3.0)
    with pytest.raises(ValueError, match="outside the tank"):
        ls.forced_pressure_amplitude(-0.5, -0.1, **kw)
    with pytest.raises(ValueError, match="not in the water"):
        ls.forced_pressure_amplitude(0.0, 0.05, **kw)


def test_harmonic_amplitude_separates_the_forced_and_free_components():
    t = np.linspace(4.0, 16.0, 24001)
    w, w1 = 3.49, 5.82
    p = 3000 + 7.3 * np.sin(w * t + 0.4) + 2.1 * np.cos(w1 * t - 1.0) + 0.01 * t
    amp = ls.harmonic_amplitude(t, p - 0.01 * t, w, extra=(w1,))
    assert amp == pytest.approx(7.3, rel=1e-10)
    # without the free component in the fit the estimate is off
    assert abs(ls.harmonic_amplitude(t, p - 0.01 * t, w) - 7.3) > 1e-3


def test_harmonic_amplitude_with_a_trend_is_free_of_a_drifting_level():
    # a level creeping by 13.5 Pa/s and 0.4 Pa/s^2, as the particle
    # solver's does, over 10.4 s of a 7.3 Pa forced component
    t = np.linspace(5.6, 16.0, 5201)
    w, w1 = 3.49, 5.82
    p = 2500 + 13.5 * (t - 5.6) + 0.4 * (t - 5.6) ** 2 \
        + 7.3 * np.sin(w * t + 0.4) + 2.1 * np.cos(w1 * t - 1.0)
    assert ls.harmonic_amplitude(t, p, w, extra=(w1,), trend=2) == pytest.approx(7.3, rel=1e-9)
    # the constant alone leaves the drift in the fit: off by more than 10 %
    assert abs(ls.harmonic_amplitude(t, p, w, extra=(w1,)) / 7.3 - 1) > 0.1


def test_step_noise_of_white_noise_on_a_smooth_signal_is_its_deviation():
    rng = np.random.default_rng(7)
    t = np.linspace(0, 10, 200001)
    p = 10 * np.sin(3 * t) + rng.normal(0, 0.5, t.size)
    assert ls.step_noise(p) == pytest.approx(0.5, rel=0.01)
    assert ls.step_noise(10 * np.sin(3 * t)) < 1e-6
