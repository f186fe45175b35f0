# SPDX-License-Identifier: GPL-3.0-or-later
"""PNG figures of histories, peaks, spectra, impacts and solver logs.

Figures are built as :class:`matplotlib.figure.Figure` objects with the Agg
canvas, without pyplot, so nothing depends on a display or on global figure
state. Every function returns the Figure; with ``output`` it is also written
as a PNG. :func:`count_lines` gives the number of lines drawn, which is what
the docstrings promise.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Optional, Sequence, Tuple, Union

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["Curve", "count_lines", "plot_histories", "plot_peaks",
           "plot_spectra", "plot_impacts", "plot_log"]

PathLike = Union[str, Path]


@dataclass
class Curve:
    """One curve of a history plot. ``points=True`` draws markers only (for
    digitised experiment data)."""

    times: np.ndarray
    values: np.ndarray
    label: str
    points: bool = False


def _figure(nrows: int = 1, height: float = 4.0):
    fig = Figure(figsize=(8.0, height * nrows if nrows > 1 else height),
                 layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, 1, sharex=True, squeeze=False)[:, 0]
    return fig, list(axes)


def _finish(fig: Figure, output: Optional[PathLike]) -> Figure:
    if output is not None:
        output = Path(output)
        if output.parent and not output.parent.exists():
            output.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(output, dpi=120, format="png")
    return fig


def count_lines(fig: Figure) -> int:
    """Number of Line2D objects in all axes of the figure."""
    return sum(len(ax.lines) for ax in fig.axes)


def plot_histories(curves: Sequence[Curve], output: Optional[PathLike] = None,
                   *, xlabel: str = "Time t [s]",
                   ylabel: str = "Pressure p [Pa]",
                   title: Optional[str] = None,
                   xlim: Optional[Tuple[float, float]] = None) -> Figure:
    """Time histories on one axis: one line per curve."""
    fig, (ax,) = _figure()
    for c in curves:
        if c.points:
            ax.plot(c.times, c.values, "o", ms=3.5, mfc="none",
                    label=c.label)
        else:
            ax.plot(c.times, c.values, "-", lw=1.0, label=c.label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if xlim is not None:
        ax.set_xlim(*xlim)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if curves:
        ax.legend()
    return _finish(fig, output)


def plot_peaks(rows: Iterable[dict], output: Optional[PathLike] = None, *,
               xlabel: str = "Excitation frequency f [Hz]",
               ylabel: str = "Impact pressure [Pa]",
               title: Optional[str] = None,
               second: bool = True,
               frequency_scale: float = 1.0) -> Figure:
    """Peak pressure against excitation frequency, one line per method.

    ``rows`` are dicts with ``frequency``, ``method``, ``peak`` and optional
    ``second``. Each method gets a solid line of its first peaks and, when
    ``second`` is true and the method has second peaks, a dashed line of
    those, in the same colour. Frequencies are divided by
    ``frequency_scale`` (e.g. the natural frequency, for f/fn).
    """
    by_method = {}
    for r in rows:
        by_method.setdefault(r["method"], []).append(r)
    fig, (ax,) = _figure()
    for method, items in by_method.items():
        items = sorted(items, key=lambda r: r["frequency"])
        f = np.array([r["frequency"] for r in items]) / frequency_scale
        p = np.array([r["peak"] for r in items])
        (line,) = ax.plot(f, p, "-o", label=f"{method} first peak"
                          if second and _has_second(items) else method)
        if second and _has_second(items):
            fs = [fi for fi, r in zip(f, items) if r.get("second") is not None]
            ps = [r["second"] for r in items if r.get("second") is not None]
            ax.plot(fs, ps, "--s", color=line.get_color(), mfc="none",
                    label=f"{method} second peak")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if by_method:
        ax.legend()
    return _finish(fig, output)


def _has_second(items) -> bool:
    return any(r.get("second") is not None for r in items)


def plot_spectra(spectra: Sequence[Tuple[object, str]],
                 output: Optional[PathLike] = None, *,
                 fmax: Optional[float] = None,
                 marks: Sequence[Tuple[float, str]] = (),
                 ylabel: str = "Amplitude [Pa]",
                 log: bool = False,
                 title: Optional[str] = None) -> Figure:
    """Amplitude spectra, one line per (Spectrum, label), plus one vertical
    line per ``(frequency, label)`` mark (e.g. excitation, natural
    frequency)."""
    fig, (ax,) = _figure()
    for spec, label in spectra:
        f, a = spec.frequencies, spec.amplitudes
        if fmax is not None:
            keep = f <= fmax
            f, a = f[keep], a[keep]
        ax.plot(f, a, "-", lw=1.0, label=label)
    for freq, label in marks:
        ax.axvline(freq, color="0.4", ls=":", lw=1.0, label=label)
    ax.set_xlabel("Frequency f [Hz]")
    ax.set_ylabel(ylabel)
    if log:
        ax.set_yscale("log")
    if fmax is not None:
        ax.set_xlim(0, fmax)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if spectra or marks:
        ax.legend()
    return _finish(fig, output)


def plot_impacts(times: np.ndarray, values: np.ndarray, impacts: Sequence,
                 output: Optional[PathLike] = None, *, label: str = "signal",
                 ylabel: str = "Pressure p [Pa]",
                 title: Optional[str] = None) -> Figure:
    """A pressure history with the detected peaks: one line for the signal,
    one marker line for the first peaks and, if any cycle has one, one for
    the second peaks."""
    fig, (ax,) = _figure()
    ax.plot(times, values, "-", lw=0.8, color="0.3", label=label)
    ax.plot([i.first_time for i in impacts], [i.first_peak for i in impacts],
            "v", color="tab:red", label="first peak")
    sec = [i for i in impacts if i.second_peak is not None]
    if sec:
        ax.plot([i.second_time for i in sec], [i.second_peak for i in sec],
                "^", color="tab:blue", label="second peak")
    ax.set_xlabel("Time t [s]")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return _finish(fig, output)


def plot_log(log, output: Optional[PathLike] = None, *,
             title: Optional[str] = None) -> Figure:
    """Three panels against simulated time: Courant numbers (mean and max,
    plus the interface Courant max when logged), linear-solver iterations
    per step of every solved field, and execution time (plus clock time when
    logged). One line per quantity present."""
    fig, axes = _figure(3, height=2.8)
    t = log.times
    ax = axes[0]
    for arr, name in ((log.courant_mean, "Courant mean"),
                      (log.courant_max, "Courant max"),
                      (log.interface_courant_max, "interface Courant max")):
        if np.any(np.isfinite(arr)):
            ax.plot(t, arr, "-", lw=1.0, label=name)
    ax.set_ylabel("Courant number [-]")
    ax = axes[1]
    for name, res in log.residuals.items():
        ax.plot(t, res.iterations, "-", lw=1.0, label=name)
    ax.set_ylabel("Iterations per step [-]")
    ax = axes[2]
    for arr, name in ((log.execution_time, "execution time"),
                      (log.clock_time, "clock time")):
        if np.any(np.isfinite(arr)):
            ax.plot(t, arr, "-", lw=1.0, label=name)
    ax.set_ylabel("Wall time [s]")
    ax.set_xlabel("Simulated time t [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        if ax.lines:
            ax.legend(fontsize="small")
    if title:
        axes[0].set_title(title)
    return _finish(fig, output)
