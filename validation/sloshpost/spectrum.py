# SPDX-License-Identifier: GPL-3.0-or-later
"""One-sided amplitude spectra of sensor and wave-gauge signals.

Solvers with an adaptive time step write non-uniformly spaced samples; such a
signal is first resampled to a uniform grid by linear interpolation (spacing:
the median sample spacing, or ``dt`` when given). The mean is removed, an
optional Hann window applied, and the FFT scaled so that a sinusoid
``a sin(2 pi f t)`` whose frequency falls on a bin shows amplitude ``a`` at
that bin (the window's coherent gain is divided out).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

__all__ = ["Spectrum", "amplitude_spectrum", "dominant_frequency",
           "is_uniform", "resample_uniform"]


@dataclass
class Spectrum:
    """A one-sided amplitude spectrum.

    frequencies : (M,) Hz, from 0 to the Nyquist frequency in steps of
        ``resolution`` = 1 / (n dt).
    amplitudes : (M,) amplitude in the signal's unit (e.g. Pa, m).
    dt : the (uniform) sample spacing used, s.
    n : number of samples transformed.
    resampled : whether the input had to be resampled to a uniform grid.
    window : "hann" or "none".
    """

    frequencies: np.ndarray
    amplitudes: np.ndarray
    dt: float
    n: int
    resampled: bool
    window: str

    @property
    def resolution(self) -> float:
        return 1.0 / (self.n * self.dt)


def is_uniform(times: Sequence[float], rtol: float = 1e-6) -> bool:
    """True when every sample spacing equals the median within ``rtol``."""
    d = np.diff(np.asarray(times, dtype=float))
    if d.size == 0:
        return True
    med = float(np.median(d))
    if med <= 0:
        return False
    return bool(np.all(np.abs(d - med) <= rtol * med))


def resample_uniform(times: Sequence[float], values: Sequence[float],
                     dt: Optional[float] = None):
    """Linear interpolation of the samples to ``t0, t0 + dt, ...`` within
    the sampled interval; ``dt`` defaults to the median spacing.
    Returns ``(times, values)``."""
    t = np.asarray(times, dtype=float)
    v = np.asarray(values, dtype=float)
    if dt is None:
        d = np.diff(t)
        d = d[d > 0]
        if d.size == 0:
            raise ValueError("cannot resample: all times are equal")
        dt = float(np.median(d))
    if dt <= 0:
        raise ValueError(f"the sample spacing must be positive, got {dt}")
    n = int(np.floor((t[-1] - t[0]) / dt * (1 + 1e-12))) + 1
    tu = t[0] + dt * np.arange(n)
    return tu, np.interp(tu, t, v)


def amplitude_spectrum(times: Sequence[float], values: Sequence[float],
                       window: Optional[str] = None,
                       dt: Optional[float] = None,
                       detrend: bool = True) -> Spectrum:
    """One-sided amplitude spectrum of a (possibly non-uniform) signal.

    Parameters
    ----------
    times, values : the samples, times increasing.
    window : None / "none" or "hann".
    dt : resample to this spacing (s); by default the signal is used as it is
        when uniform, else resampled at its median spacing.
    detrend : remove the mean first (default).
    """
    t = np.asarray(times, dtype=float).ravel()
    v = np.asarray(values, dtype=float).ravel()
    if t.shape != v.shape:
        raise ValueError(f"times ({t.size}) and values ({v.size}) differ in "
                         "length")
    if t.size < 4:
        raise ValueError("a spectrum needs at least 4 samples")
    if np.any(np.diff(t) <= 0):
        order = np.argsort(t, kind="stable")
        t, v = t[order], v[order]
        keep = np.concatenate([[True], np.diff(t) > 0])
        t, v = t[keep], v[keep]
    resampled = dt is not None or not is_uniform(t)
    if resampled:
        t, v = resample_uniform(t, v, dt)
        step = float(t[1] - t[0])
    else:
        step = float(np.mean(np.diff(t)))
    if detrend:
        v = v - np.mean(v)
    n = v.size
    name = (window or "none").lower()
    if name == "hann":
        w = np.hanning(n) if n > 1 else np.ones(1)
    elif name == "none":
        w = np.ones(n)
    else:
        raise ValueError(f"unknown window '{window}' (hann or none)")
    gain = float(np.mean(w))
    coef = np.fft.rfft(v * w)
    amp = np.abs(coef) / (n * gain)
    # one-sided: double everything but the mean and the Nyquist bin
    if n % 2 == 0:
        amp[1:-1] *= 2.0
    else:
        amp[1:] *= 2.0
    freqs = np.fft.rfftfreq(n, d=step)
    return Spectrum(freqs, amp, step, n, resampled, name)


def dominant_frequency(spectrum: Spectrum, fmin: Optional[float] = None,
                       fmax: Optional[float] = None) -> float:
    """Frequency (Hz) of the largest amplitude, excluding 0 Hz and outside
    the optional band ``fmin <= f <= fmax``."""
    f = spectrum.frequencies
    a = spectrum.amplitudes
    sel = f > 0
    if fmin is not None:
        sel &= f >= fmin
    if fmax is not None:
        sel &= f <= fmax
    if not np.any(sel):
        raise ValueError("no frequency bin in the requested band")
    idx = np.flatnonzero(sel)
    return float(f[idx[np.argmax(a[idx])]])
