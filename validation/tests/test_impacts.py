# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-cycle impact statistics against signals with known answers."""

import math

import numpy as np
import pytest

from sloshpost.impacts import (analyse_impacts, find_impacts,
                               moving_average, summarise)
from synthetic import cusp

F = 0.85                # Hz, membrane tank at resonance
T = 1.0 / F
DT = 1.0e-3
BASE = 250.0            # Pa, quasi-static level of the sensor


def two_peak_signal(n_cycles=10, seed=7, noise=4.0):
    """Each cycle k: a short wall-impact cusp at phase 0.40 and a broader
    fall-back cusp at phase 0.62; both peaks sit exactly on samples."""
    i = np.arange(1, int(round(n_cycles * T / DT)) + 1)
    t = i * DT
    p = np.full(t.size, BASE)
    first, second = [], []
    for k in range(n_cycles):
        i1 = int(round((k + 0.40) * T / DT))
        i2 = int(round((k + 0.62) * T / DT))
        h1 = 4000.0 + 300.0 * math.sin(1.3 * k)
        h2 = 1400.0 + 200.0 * math.cos(0.7 * k)
        p += cusp(t, i1 * DT, h1, 0.004, 0.012)
        p += cusp(t, i2 * DT, h2, 0.025, 0.035)
        first.append((i1 * DT, BASE + h1))
        second.append((i2 * DT, BASE + h2))
    rng = np.random.default_rng(seed)
    p += rng.normal(0.0, noise, t.size)
    return t, p, first, second


def test_two_peak_impacts_with_noise():
    t, p, first, second = two_peak_signal()
    impacts, summary = analyse_impacts(t, p, frequency=F, skip_cycles=2)
    cycles = [imp.cycle for imp in impacts]
    # cycles 2..9 are complete (the last one ends at the last sample)
    assert cycles == list(range(2, 10))
    for imp in impacts:
        k = imp.cycle
        t1, h1 = first[k]
        t2, h2 = second[k]
        assert imp.first_peak == pytest.approx(h1, rel=0.01)
        assert abs(imp.first_time - t1) <= DT * (1 + 1e-9)
        assert imp.second_peak is not None
        assert imp.second_peak == pytest.approx(h2, rel=0.01)
        assert abs(imp.second_time - t2) <= DT * (1 + 1e-9)
        assert imp.peak == imp.first_peak
        assert imp.baseline == pytest.approx(BASE, abs=30)
        assert t1 < imp.dip_time < t2 and imp.dip < h2
        # rise of an exponential cusp: tau ln(9) between 10 % and 90 %
        assert imp.rise_time == pytest.approx(0.004 * math.log(9), rel=0.15)
        assert imp.start <= t1 < t2 < imp.end
    h1 = np.array([first[k][1] for k in cycles])
    h2 = np.array([second[k][1] for k in cycles])
    assert summary.n_cycles == 8 and summary.n_second == 8
    assert summary.period == pytest.approx(T)
    assert summary.first_mean == pytest.approx(h1.mean(), rel=0.01)
    assert summary.first_max == pytest.approx(h1.max(), rel=0.01)
    assert summary.first_std == pytest.approx(h1.std(ddof=1), rel=0.05)
    assert summary.second_mean == pytest.approx(h2.mean(), rel=0.01)
    assert summary.second_max == pytest.approx(h2.max(), rel=0.01)
    assert summary.peak_mean == summary.first_mean


def test_single_peak_has_no_second():
    i = np.arange(1, int(round(6 * T / DT)) + 1)
    t = i * DT
    p = np.zeros(t.size)
    for k in range(6):
        p += cusp(t, round((k + 0.5) * T / DT) * DT, 2000.0, 0.005, 0.02)
    impacts, summary = analyse_impacts(t, p, period=T, skip_cycles=1)
    assert len(impacts) == 5
    assert all(imp.second_peak is None and imp.dip is None
               for imp in impacts)
    assert summary.n_second == 0 and math.isnan(summary.second_mean)
    assert summary.first_mean == pytest.approx(2000.0, rel=1e-9)
    assert summary.first_std == pytest.approx(0.0, abs=1e-9)
    d = summary.as_dict()
    assert d["second_mean"] is None and d["n_second"] == 0


def test_prominence_criterion_separates_a_shoulder_from_a_second_peak():
    """A later maximum counts as second peak only when the dip in front of
    it is at least ``prominence`` times the amplitude deep."""
    t = np.arange(0, 2001) * DT
    p = cusp(t, 0.6, 1000.0, 0.005, 0.02)
    p += 300.0 * np.exp(-0.5 * ((t - 0.75) / 0.04) ** 2)
    i2 = 650 + int(np.argmax(p[650:900]))
    dip = p[600:i2 + 1].min()
    ratio = (p[i2] - dip) / (p.max() - p.min())
    assert 0.15 < ratio < 0.3
    kw = dict(period=2.0, t0=0.0, baseline=0.0)
    (imp,) = find_impacts(t, p, prominence=0.9 * ratio, **kw)
    assert imp.second_peak == p[i2] and imp.second_time == t[i2]
    assert imp.dip == dip
    (imp,) = find_impacts(t, p, prominence=1.1 * ratio, **kw)
    assert imp.second_peak is None and imp.first_time == 0.6


def triangle(times, ta, tp, tb, height, base):
    return base + np.interp(times, [ta, tp, tb], [0.0, height, 0.0])


@pytest.mark.parametrize("uniform", [True, False])
def test_triangular_pulse_closed_forms(uniform):
    if uniform:
        t = np.arange(0, 1001) * DT                      # one cycle of 1 s
        ta, tp, tb = t[300], t[320], t[380]
    else:
        rng = np.random.default_rng(3)
        ta, tp, tb = 0.3, 0.32, 0.38
        t = np.unique(np.concatenate(
            [[0.0, ta, tp, tb, 1.0], rng.uniform(0, 1, 700)]))
    P, b = 1000.0, 200.0
    p = triangle(t, ta, tp, tb, P, b)
    kw = dict(period=1.0, t0=0.0)

    (imp,) = find_impacts(t, p, event_fraction=0.0, **kw)
    assert imp.baseline == pytest.approx(b, rel=1e-12)
    assert imp.peak == pytest.approx(b + P, rel=1e-12)
    assert imp.peak_time == tp
    assert imp.t10 == pytest.approx(ta + 0.1 * (tp - ta), abs=1e-12)
    assert imp.t90 == pytest.approx(ta + 0.9 * (tp - ta), abs=1e-12)
    assert imp.rise_time == pytest.approx(0.8 * (tp - ta), rel=1e-9)
    assert imp.threshold == pytest.approx(b + 0.5 * P)
    assert imp.duration == pytest.approx(0.5 * (tb - ta), rel=1e-9)
    assert imp.time_above == pytest.approx(imp.duration, rel=1e-9)
    assert imp.impulse == pytest.approx(0.5 * P * (tb - ta), rel=1e-9)
    assert imp.event_start == pytest.approx(ta, abs=1e-12)
    assert imp.event_end == pytest.approx(tb, abs=1e-12)
    assert imp.first_peak == imp.peak and imp.second_peak is None

    # event bounded at 5 %: the two cut-off tails hold f^2 of the area
    (imp,) = find_impacts(t, p, event_fraction=0.05, **kw)
    assert imp.impulse == pytest.approx(0.5 * P * (tb - ta) * (1 - 0.05 ** 2),
                                        rel=1e-9)
    assert imp.event_start == pytest.approx(ta + 0.05 * (tp - ta), abs=1e-12)

    # absolute threshold at b + P/4: 3/4 of the base is above it
    (imp,) = find_impacts(t, p, threshold_pa=b + 0.25 * P, **kw)
    assert imp.duration == pytest.approx(0.75 * (tb - ta), rel=1e-9)
    (imp,) = find_impacts(t, p, threshold_fraction=0.9, **kw)
    assert imp.duration == pytest.approx(0.1 * (tb - ta), rel=1e-9)


def test_auto_cycle_boundaries_keep_an_impact_whole():
    """Impacts at the multiples of T: boundaries at nT cut each impact
    (no rise time), automatic boundaries do not."""
    i = np.arange(1, int(round(8 * T / DT)) + 1)
    t = i * DT
    tp = [round(k * T / DT) * DT for k in range(1, 8)]
    p = sum(triangle(t, x - 0.03, x, x + 0.05, 1500.0, 0.0) for x in tp)
    cut = find_impacts(t, p, period=T, t0=0.0)
    assert any(math.isnan(imp.rise_time) for imp in cut)
    whole = find_impacts(t, p, period=T)
    assert len(whole) >= 6
    for imp in whole:
        k = imp.cycle
        assert abs(imp.peak_time - tp[k - 1]) < 0.5 * T
        assert imp.rise_time == pytest.approx(0.8 * 0.03, rel=1e-6)
        assert imp.impulse == pytest.approx(0.5 * 1500 * 0.08 * (1 - 0.05 ** 2),
                                            rel=1e-6)
        assert imp.start < imp.peak_time - 0.03 and \
            imp.peak_time + 0.05 < imp.end


def test_smoothing_and_arguments():
    t = np.linspace(0, 1, 1001)
    v = np.where(np.arange(t.size) % 2 == 0, 1.0, -1.0)
    sm = moving_average(t, v, 0.02)
    assert np.max(np.abs(sm[20:-20])) < 0.06
    np.testing.assert_allclose(moving_average(t, 3 * t + 1, 0.1)[100:-100],
                               (3 * t + 1)[100:-100], rtol=1e-12)
    with pytest.raises(ValueError, match="exactly one"):
        find_impacts(t, v, period=1.0, frequency=1.0)
    with pytest.raises(ValueError, match="positive"):
        find_impacts(t, v, frequency=-1.0)
    assert find_impacts(t[:2], v[:2], period=1.0) == []
    assert summarise([]).n_cycles == 0
