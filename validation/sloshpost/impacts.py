# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-cycle impact statistics of a wall-pressure signal.

A sloshing tank excited with period T hits a wall sensor about once per cycle.
:func:`find_impacts` cuts the signal into excitation cycles and describes the
impact of each one; :func:`summarise` reduces the list to the statistics that
are compared between methods and excitation frequencies (peak pressure vs
frequency, first and second peak, as in the membrane-tank results where each
impact has a short wall-impact peak followed by the peak of the liquid
falling back).

Definitions (A is the amplitude of the cycle, ``peak - baseline``)
-------------------------------------------------------------------
cycle n
    The interval ``[t0 + n T, t0 + (n + 1) T)``, the excitation starting at
    t = 0. Only cycles the samples cover completely are analysed (first
    sample at most 1.5 sample spacings after the start, last at most 1.5
    spacings before the end); ``skip_cycles=N`` drops cycles n < N, the
    start-up transient. ``t0="auto"`` (default) puts the cycle boundaries in
    the quietest phase of the phase-averaged signal (the middle of the
    longest phase interval whose mean lies within 10 % of the range above the
    lowest mean), so that an impact is never cut in two: t0 is the point of
    the middle half of that interval nearest to a multiple of T
    (``-T/2 <= t0 <= T/2``; 0 when the multiples of T are quiet already), so
    cycle n stays the n-th excitation cycle ``[n T, (n + 1) T)`` as far as
    possible. ``t0`` may also be given in seconds (``t0=0``: boundaries at
    the multiples of T).
baseline
    The ``baseline_quantile`` quantile (default 0.1) of the cycle's samples:
    the dry level of a sensor above the liquid, or the low end of the
    quasi-static pressure of a submerged one. A number given as ``baseline``
    is used for every cycle instead (e.g. 0 Pa).
peak, peak_time
    The largest sample of the cycle, and its time.
rise_time
    ``t90 - t10``: ``t90`` is where the signal, followed backwards from the
    peak, first drops below ``baseline + 0.9 A``; ``t10`` is where, followed
    further back from ``t90``, it first drops below ``baseline + 0.1 A``.
    Crossing times are linearly interpolated between samples. NaN when the
    rise starts before the cycle.
threshold, duration, time_above
    The threshold is ``baseline + threshold_fraction * A`` (default 0.5), or
    the absolute gauge pressure ``threshold_pa`` when given. ``duration`` is
    the length of the contiguous interval around the peak where the signal is
    at or above it (interpolated crossings); ``time_above`` is the total time
    of the cycle at or above it (both peaks of a double impact).
event_start, event_end, impulse
    The impact event is the contiguous interval around the peak where the
    signal exceeds ``baseline + event_fraction * A`` (default 0.05), with
    interpolated ends. ``impulse`` is the time integral of
    ``p - baseline`` over the event (trapezoidal rule, Pa s).
first_peak, second_peak
    Local maxima of the cycle are *candidates* when they stand at least
    ``min_height * A`` above the baseline (default 0.2) and have a
    topographic prominence of at least ``prominence * A`` (default 0.15).
    The prominence of a maximum is its height above the higher of the two
    lowest points between it and the nearest strictly higher sample on each
    side (or the cycle's end), so two candidates are always separated by a
    dip of at least that depth. The *first* peak is the earliest candidate
    (the wall impact); the *second* is the highest candidate after it (the
    fall-back peak), None when there is none. ``dip`` is the lowest sample
    between them.

When ``smooth`` (seconds) is given, every quantity is computed on the centred
moving average of that width instead of the raw samples.

Samples need not be uniformly spaced.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Optional, Sequence, Union

import numpy as np

__all__ = [
    "Impact",
    "ImpactSummary",
    "find_impacts",
    "summarise",
    "analyse_impacts",
    "quiet_phase",
    "moving_average",
]


@dataclass
class Impact:
    """The impact of one excitation cycle (see the module docstring)."""

    cycle: int
    start: float
    end: float
    baseline: float
    peak: float
    peak_time: float
    rise_time: float
    t10: float
    t90: float
    threshold: float
    duration: float
    time_above: float
    event_start: float
    event_end: float
    impulse: float
    first_peak: float
    first_time: float
    second_peak: Optional[float] = None
    second_time: Optional[float] = None
    dip: Optional[float] = None
    dip_time: Optional[float] = None

    def as_dict(self) -> dict:
        return _json_safe(asdict(self))


@dataclass
class ImpactSummary:
    """Statistics over the analysed cycles.

    Means and standard deviations are over cycles; ``*_std`` is the sample
    standard deviation (ddof = 1), 0 for a single cycle. The second-peak
    statistics are over the cycles that have a second peak (``n_second``).
    Empty inputs give NaN.
    """

    n_cycles: int
    period: float
    peak_mean: float
    peak_max: float
    peak_std: float
    first_mean: float
    first_max: float
    first_std: float
    n_second: int
    second_mean: float
    second_max: float
    second_std: float
    rise_time_mean: float
    duration_mean: float
    impulse_mean: float

    def as_dict(self) -> dict:
        return _json_safe(asdict(self))


def _json_safe(d: dict) -> dict:
    out = {}
    for key, value in d.items():
        if isinstance(value, (float, np.floating)):
            value = float(value)
            out[key] = value if math.isfinite(value) else None
        elif isinstance(value, np.integer):
            out[key] = int(value)
        else:
            out[key] = value
    return out


# --------------------------------------------------------------------------
# Helpers


def moving_average(times: np.ndarray, values: np.ndarray,
                   width: float) -> np.ndarray:
    """Centred moving average of width ``width`` seconds.

    Exact for the piecewise-linear interpolant of the samples, so it works for
    non-uniform sampling; near the ends the window is cut to the data.
    """
    t = np.asarray(times, dtype=float)
    v = np.asarray(values, dtype=float)
    if width <= 0 or t.size < 2:
        return v.copy()
    cum = np.concatenate(
        [[0.0], np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))])
    lo = np.clip(t - 0.5 * width, t[0], t[-1])
    hi = np.clip(t + 0.5 * width, t[0], t[-1])
    span = hi - lo
    out = v.copy()
    ok = span > 0
    out[ok] = (np.interp(hi[ok], t, cum) - np.interp(lo[ok], t, cum)) \
        / span[ok]
    return out


def _median_spacing(t: np.ndarray) -> float:
    d = np.diff(t)
    d = d[d > 0]
    return float(np.median(d)) if d.size else 0.0


def quiet_phase(times: np.ndarray, values: np.ndarray, period: float,
                nbins: Optional[int] = None) -> float:
    """A cycle-boundary offset t0 (s, -T/2 <= t0 < T/2) in a quiet phase.

    The signal is folded with the period and averaged in phase bins. The
    quiet interval is the longest (circular) run of bins whose mean lies
    within 10 % of the range above the lowest bin mean; t0 is the point of
    the middle half of that interval nearest to phase 0, i.e. 0 whenever the
    multiples of T already fall in the quiet part of the cycle. Used for
    ``t0="auto"``.
    """
    t = np.asarray(times, dtype=float)
    v = np.asarray(values, dtype=float)
    if t.size < 4:
        return 0.0
    dt = _median_spacing(t)
    per_cycle = period / dt if dt > 0 else 8
    if nbins is None:
        nbins = int(min(72, max(8, per_cycle // 2)))
    phase = np.mod(t, period) / period
    b = np.minimum((phase * nbins).astype(int), nbins - 1)
    counts = np.bincount(b, minlength=nbins)
    sums = np.bincount(b, weights=v, minlength=nbins)
    have = counts > 0
    if not np.any(have):
        return 0.0
    centres = (np.arange(nbins) + 0.5) / nbins
    mean = np.interp(centres, centres[have], sums[have] / counts[have],
                     period=1.0)
    lo, hi = float(mean.min()), float(mean.max())
    if hi - lo <= 0:
        return 0.0
    quiet = mean <= lo + 0.1 * (hi - lo)
    if np.all(quiet):
        return 0.0
    # longest circular run of quiet bins, scanning from a loud bin
    first_loud = int(np.argmin(quiet))
    best_len, best_start, run_len, run_start = 0, 0, 0, 0
    for pos in range(nbins):
        if quiet[(first_loud + pos) % nbins]:
            if run_len == 0:
                run_start = pos
            run_len += 1
            if run_len > best_len:
                best_len, best_start = run_len, run_start
        else:
            run_len = 0
    # the run covers phases [r0, r1] (in cycles, r0 may exceed 1)
    r0 = (first_loud + best_start) / nbins
    r1 = r0 + best_len / nbins
    m0, m1 = r0 + 0.25 * (r1 - r0), r1 - 0.25 * (r1 - r0)
    # the point of [m0, m1] nearest to an integer phase
    best = None
    for k in {math.floor(m0), math.ceil(m0), math.floor(m1), math.ceil(m1)}:
        x = min(max(float(k), m0), m1)
        if best is None or abs(x - k) < abs(best[0] - best[1]):
            best = (x, k)
    phase0 = best[0] - best[1]          # in [-1/2, 1/2]
    t0 = phase0 * period
    if t0 >= 0.5 * period:
        t0 -= period
    return float(t0)


def _crossing(t: np.ndarray, p: np.ndarray, i_in: int, i_out: int,
              level: float) -> float:
    """Time where the segment from sample i_out (below) to i_in (above)
    crosses ``level``, by linear interpolation."""
    p_in, p_out = p[i_in], p[i_out]
    if p_in == p_out:
        return float(t[i_in])
    f = (level - p_out) / (p_in - p_out)
    return float(t[i_out] + f * (t[i_in] - t[i_out]))


def _walk(p: np.ndarray, i: int, step: int, level: float,
          strict: bool) -> int:
    """First index from i in direction ``step`` whose value is below
    ``level`` (``<= level`` when ``strict``); -1 or len(p) if none."""
    if step < 0:
        seg = p[:i + 1][::-1]
    else:
        seg = p[i:]
    below = seg <= level if strict else seg < level
    hits = np.flatnonzero(below)
    if hits.size == 0:
        return -1 if step < 0 else p.size
    return i - int(hits[0]) if step < 0 else i + int(hits[0])


def _interval_around(t, p, i_pk, level, strict):
    """Contiguous interval around i_pk above ``level``: (start, end) times
    with interpolated crossings, clipped to the samples."""
    left = _walk(p, i_pk, -1, level, strict)
    right = _walk(p, i_pk, +1, level, strict)
    if left < 0:
        t_start = float(t[0])
        i_first = 0
    else:
        t_start = _crossing(t, p, left + 1, left, level)
        i_first = left + 1
    if right >= p.size:
        t_end = float(t[-1])
        i_last = p.size - 1
    else:
        t_end = _crossing(t, p, right - 1, right, level)
        i_last = right - 1
    return t_start, t_end, i_first, i_last


def _time_above(t: np.ndarray, p: np.ndarray, level: float) -> float:
    """Total time the piecewise-linear signal is at or above ``level``."""
    if t.size < 2:
        return 0.0
    d0 = p[:-1] - level
    d1 = p[1:] - level
    dt = np.diff(t)
    frac = np.where((d0 >= 0) & (d1 >= 0), 1.0, 0.0)
    mixed = (d0 >= 0) != (d1 >= 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        part = np.where(d0 >= 0, d0, d1) / (np.abs(d0) + np.abs(d1))
    frac = np.where(mixed, part, frac)
    return float(np.sum(frac * dt))


def _prominences(p: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Topographic prominence of the maxima at ``idx`` within p."""
    prom = np.empty(idx.size)
    for n, i in enumerate(idx):
        h = p[i]
        higher_left = np.flatnonzero(p[:i] > h)
        j0 = int(higher_left[-1]) + 1 if higher_left.size else 0
        higher_right = np.flatnonzero(p[i + 1:] > h)
        j1 = i + int(higher_right[0]) if higher_right.size else p.size - 1
        left_min = p[j0:i + 1].min()
        right_min = p[i:j1 + 1].min()
        prom[n] = h - max(left_min, right_min)
    return prom


def _local_maxima(p: np.ndarray) -> np.ndarray:
    """Indices of interior local maxima (first sample of a flat top)."""
    if p.size < 3:
        return np.zeros(0, dtype=int)
    d = np.diff(p)
    # rising into i and not rising out of it; plateaus: keep the first
    # sample whose plateau is followed by a fall
    idx = []
    rising = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0)) + 1
    for i in rising:
        j = i
        while j < p.size - 1 and p[j + 1] == p[i]:
            j += 1
        if j < p.size - 1 and p[j + 1] < p[i]:
            idx.append(i)
    return np.asarray(idx, dtype=int)


# --------------------------------------------------------------------------
# The analysis


def _period_of(period: Optional[float], frequency: Optional[float]) -> float:
    if (period is None) == (frequency is None):
        raise ValueError("give exactly one of period and frequency")
    T = float(period) if period is not None else 1.0 / float(frequency)
    if not (T > 0 and math.isfinite(T)):
        raise ValueError(f"the excitation period must be positive, got {T}")
    return T


def find_impacts(times: Sequence[float], pressure: Sequence[float],
                 period: Optional[float] = None,
                 frequency: Optional[float] = None, *,
                 skip_cycles: int = 0,
                 t0: Union[float, str, None] = "auto",
                 baseline: Optional[float] = None,
                 baseline_quantile: float = 0.1,
                 threshold_fraction: float = 0.5,
                 threshold_pa: Optional[float] = None,
                 event_fraction: float = 0.05,
                 prominence: float = 0.15,
                 min_height: float = 0.2,
                 smooth: Optional[float] = None) -> list:
    """The impact of every complete excitation cycle of a pressure signal.

    Parameters
    ----------
    times, pressure : the samples (s, Pa); times increasing, not necessarily
        uniform.
    period or frequency : the excitation period T (s) or frequency 1/T (Hz);
        exactly one.
    skip_cycles : drop the cycles numbered below this (start-up transient).
    t0 : ``"auto"`` (boundaries in the quietest phase) or the time (s) of a
        cycle boundary; ``None`` means 0.
    baseline, baseline_quantile : the cycle's reference level: a fixed value
        (Pa), or by default the given quantile of the cycle's samples.
    threshold_fraction, threshold_pa : the duration threshold, relative to
        the cycle's amplitude or absolute (Pa, takes precedence).
    event_fraction : the level (relative to the amplitude) that bounds the
        impact event used for the impulse.
    prominence, min_height : the candidate-peak criteria, relative to the
        amplitude, for the first and second peak.
    smooth : width (s) of a centred moving average applied first.

    Returns the list of :class:`Impact`, one per analysed cycle, in time
    order. Definitions are in the module docstring.
    """
    T = _period_of(period, frequency)
    t = np.asarray(times, dtype=float).ravel()
    p = np.asarray(pressure, dtype=float).ravel()
    if t.shape != p.shape:
        raise ValueError(f"times ({t.size}) and pressure ({p.size}) differ "
                         "in length")
    if t.size < 3:
        return []
    if np.any(np.diff(t) < 0):
        raise ValueError("times must be non-decreasing")
    finite = np.isfinite(p)
    t, p = t[finite], p[finite]
    if smooth:
        p = moving_average(t, p, float(smooth))

    if t0 == "auto":
        start = max(t[0], skip_cycles * T)
        sel = t >= start if np.count_nonzero(t >= start) > 8 else slice(None)
        origin = quiet_phase(t[sel], p[sel], T)
    elif t0 is None:
        origin = 0.0
    else:
        origin = float(t0)

    tol = 1.5 * _median_spacing(t)
    number = np.floor((t - origin) / T + 1e-9).astype(np.int64)
    impacts = []
    for n in range(int(number[0]), int(number[-1]) + 1):
        if n < skip_cycles:
            continue
        a = origin + n * T
        b = a + T
        if t[0] > a + tol or t[-1] < b - tol:
            continue
        sel = number == n
        if np.count_nonzero(sel) < 3:
            continue
        impacts.append(_analyse_cycle(
            n, a, b, t[sel], p[sel], baseline, baseline_quantile,
            threshold_fraction, threshold_pa, event_fraction, prominence,
            min_height))
    return impacts


def _analyse_cycle(n, a, b, t, p, baseline, baseline_quantile,
                   threshold_fraction, threshold_pa, event_fraction,
                   prominence, min_height) -> Impact:
    base = float(baseline) if baseline is not None else \
        float(np.quantile(p, baseline_quantile))
    i_pk = int(np.argmax(p))
    peak = float(p[i_pk])
    t_pk = float(t[i_pk])
    amp = peak - base
    level = float(threshold_pa) if threshold_pa is not None else \
        base + threshold_fraction * amp

    if amp <= 0:
        above = _time_above(t, p, level)
        return Impact(n, a, b, base, peak, t_pk, math.nan, math.nan,
                      math.nan, level, 0.0 if peak < level else above,
                      above, t_pk, t_pk, 0.0, peak, t_pk)

    # rise time: follow the rising flank backwards from the peak
    l90 = base + 0.9 * amp
    l10 = base + 0.1 * amp
    j90 = _walk(p, i_pk, -1, l90, strict=False)
    if j90 < 0:
        t90 = t10 = math.nan
    else:
        t90 = _crossing(t, p, j90 + 1, j90, l90)
        j10 = _walk(p, j90, -1, l10, strict=False)
        t10 = math.nan if j10 < 0 else _crossing(t, p, j10 + 1, j10, l10)
    rise = t90 - t10

    # duration above the threshold, contiguous around the peak
    if peak >= level:
        d0, d1, _, _ = _interval_around(t, p, i_pk, level, strict=False)
        duration = d1 - d0
    else:
        duration = 0.0
    above = _time_above(t, p, level)

    # impact event and impulse
    le = base + event_fraction * amp
    e0, e1, i0, i1 = _interval_around(t, p, i_pk, le, strict=True)
    tt = np.concatenate([[e0], t[i0:i1 + 1], [e1]])
    pp = np.concatenate([[np.interp(e0, t, p)], p[i0:i1 + 1],
                         [np.interp(e1, t, p)]]) - base
    impulse = float(np.sum(0.5 * (pp[1:] + pp[:-1]) * np.diff(tt)))

    # first and second peak
    maxima = _local_maxima(p)
    if i_pk not in set(maxima.tolist()):
        maxima = np.sort(np.append(maxima, i_pk))
    tall = maxima[p[maxima] >= base + min_height * amp]
    prom = _prominences(p, tall)
    cand = tall[prom >= prominence * amp]
    if cand.size == 0:            # cannot happen for the maximum, but be safe
        cand = np.array([i_pk])
    i1st = int(cand[0])
    later = cand[cand > i1st]
    second = second_t = dip = dip_t = None
    if later.size:
        i2nd = int(later[np.argmax(p[later])])
        second, second_t = float(p[i2nd]), float(t[i2nd])
        seg = p[i1st:i2nd + 1]
        k = i1st + int(np.argmin(seg))
        dip, dip_t = float(p[k]), float(t[k])
    return Impact(n, a, b, base, peak, t_pk, rise, t10, t90, level,
                  duration, above, e0, e1, impulse,
                  float(p[i1st]), float(t[i1st]), second, second_t, dip,
                  dip_t)


def _stats(x: Sequence[float]):
    x = np.asarray([v for v in x if v is not None and math.isfinite(v)],
                   dtype=float)
    if x.size == 0:
        return math.nan, math.nan, math.nan
    std = float(np.std(x, ddof=1)) if x.size > 1 else 0.0
    return float(np.mean(x)), float(np.max(x)), std


def _nanmean(x) -> float:
    x = np.asarray([v for v in x if v is not None and math.isfinite(v)])
    return float(np.mean(x)) if x.size else math.nan


def summarise(impacts: Sequence[Impact],
              period: float = math.nan) -> ImpactSummary:
    """Mean, max and standard deviation of the peaks over the cycles."""
    pk = _stats([i.peak for i in impacts])
    first = _stats([i.first_peak for i in impacts])
    seconds = [i.second_peak for i in impacts if i.second_peak is not None]
    second = _stats(seconds)
    return ImpactSummary(
        n_cycles=len(impacts), period=float(period),
        peak_mean=pk[0], peak_max=pk[1], peak_std=pk[2],
        first_mean=first[0], first_max=first[1], first_std=first[2],
        n_second=len(seconds),
        second_mean=second[0], second_max=second[1], second_std=second[2],
        rise_time_mean=_nanmean([i.rise_time for i in impacts]),
        duration_mean=_nanmean([i.duration for i in impacts]),
        impulse_mean=_nanmean([i.impulse for i in impacts]))


def analyse_impacts(times, pressure, period=None, frequency=None, **kw):
    """:func:`find_impacts` and :func:`summarise` in one call:
    returns ``(impacts, summary)``."""
    T = _period_of(period, frequency)
    impacts = find_impacts(times, pressure, period=T, **kw)
    return impacts, summarise(impacts, T)
