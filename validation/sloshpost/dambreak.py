# SPDX-License-Identifier: GPL-3.0-or-later
"""Dam-break measures: the surge front from a row of floor gauges.

Both solvers write ``tankWaveGauges`` elevations; with ``stillLevel 0`` a
gauge reads the water height above the floor at its x. The surge front at a
time is the position where that height first falls below a threshold, going
downstream from the column, interpolated linearly between the last wet and
the first dry gauge. The comparison uses the usual dimensionless variables
of Martin & Moyce and Koshizuka & Oka: T = t sqrt(2 g / L), Z = x_front / L.
"""

from __future__ import annotations

import math

import numpy as np

from .sensors import Series

__all__ = ["surge_front", "dimensionless_front"]


def _gauge_x(series: Series) -> np.ndarray:
    x = np.asarray(series.locations)[:, 0]
    if np.any(np.isnan(x)):
        raise ValueError(f"{series.source}: gauges without locations")
    return x


def surge_front(series: Series, threshold: float, x0: float) -> np.ndarray:
    """Front position (m) at each time of ``series``.

    ``x0`` is the column's downstream face at t = 0; gauges upstream of it
    are ignored. Where every gauge is wet the front is the last gauge.
    """
    x = _gauge_x(series)
    order = np.argsort(x)
    x = x[order]
    h = np.asarray(series.values)[:, order]
    keep = x >= x0 - 1e-12
    x, h = x[keep], h[:, keep]

    front = np.empty(len(series.times))
    for i, row in enumerate(h):
        dry = np.nonzero(row < threshold)[0]
        if len(dry) == 0:
            front[i] = x[-1]
        elif dry[0] == 0:
            front[i] = x0
        else:
            j = dry[0]
            # linear between the last wet gauge (j-1) and the first dry (j)
            h0, h1 = row[j - 1], row[j]
            s = (h0 - threshold) / (h0 - h1) if h0 != h1 else 0.0
            front[i] = x[j - 1] + s * (x[j] - x[j - 1])
    return front


def dimensionless_front(times, front, column: float, g: float = 9.81):
    """(T, Z) = (t sqrt(2 g / L), x_front / L)."""
    return np.asarray(times) * math.sqrt(2 * g / column), np.asarray(front) / column
