# SPDX-License-Identifier: GPL-3.0-or-later
"""Solver logs of OpenFOAM's kind, read the way ``foamLog`` reads them.

Both ``sloshingFoam`` and ``sloshingMPS`` write logs with these lines::

    Courant Number mean: 0.012 max: 0.21
    Interface Courant Number mean: 0.001 max: 0.09
    deltaT = 0.000595
    Time = 0.0125

    DICPCG:  Solving for p_rgh, Initial residual = 0.01, Final residual = 4e-05, No Iterations 7
    ExecutionTime = 1.25 s  ClockTime = 2 s

As in ``foamLog``, a line ``Time = t`` opens a time step and every line up to
the next ``Time =`` belongs to that step. (In the interFoam family the
Courant number and ``deltaT`` are printed just *before* the ``Time =`` line
of the next step, so, as with foamLog, they are filed under the step whose
flow they describe, and ``deltaT`` is the value chosen for the *following*
step; ``LogData.step_sizes`` gives ``t_n - t_(n-1)`` from the times.) What
comes before the first ``Time =`` is kept in ``LogData.preamble``.

For each field solved in a step (``Solving for <field>``, possibly several
times per step: PIMPLE outer correctors, pressure correctors) the initial and
final residual of the first and of the last solve are kept, with the total
number of iterations and the number of solves.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Union

import numpy as np

__all__ = ["LogError", "FieldResiduals", "LogData", "read_log"]

PathLike = Union[str, Path]


class LogError(ValueError):
    """A log line that matches a pattern but holds a malformed number."""

    def __init__(self, path: PathLike, line: int, message: str):
        self.path = Path(path)
        self.line = line
        super().__init__(f"{self.path}:{line}: {message}")


@dataclass
class FieldResiduals:
    """Per-step residual history of one solved field (arrays over steps;
    NaN / 0 in steps where the field was not solved)."""

    initial_first: np.ndarray
    final_first: np.ndarray
    initial_last: np.ndarray
    final_last: np.ndarray
    iterations: np.ndarray      # total linear-solver iterations of the step
    solves: np.ndarray          # number of "Solving for" lines of the step


@dataclass
class LogData:
    """Per-step arrays of a solver log (length = number of ``Time =`` lines).

    ``delta_t``, ``courant_mean``/``courant_max``,
    ``interface_courant_mean``/``interface_courant_max`` hold the first value
    found in the step, ``execution_time``/``clock_time`` (s) the last; NaN
    when absent.
    """

    path: Path
    times: np.ndarray
    delta_t: np.ndarray
    courant_mean: np.ndarray
    courant_max: np.ndarray
    interface_courant_mean: np.ndarray
    interface_courant_max: np.ndarray
    execution_time: np.ndarray
    clock_time: np.ndarray
    residuals: Dict[str, FieldResiduals] = field(default_factory=dict)
    preamble: Dict[str, float] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.times.size)

    @property
    def fields(self) -> list:
        return list(self.residuals)

    @property
    def step_sizes(self) -> np.ndarray:
        """``t_n - t_(n-1)``; the first step's size is NaN."""
        if self.times.size == 0:
            return np.zeros(0)
        return np.concatenate([[math.nan], np.diff(self.times)])


_NUM = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?nan|[-+]?inf)"
_TIME = re.compile(r"^\s*Time\s*=\s*(\S+)")
_DELTAT = re.compile(r"^\s*deltaT\s*=\s*(\S+)")
_COURANT = re.compile(
    r"^\s*Courant Number mean:\s*(\S+)\s+max:\s*(\S+)")
_INTERFACE = re.compile(
    r"^\s*Interface Courant Number mean:\s*(\S+)\s+max:\s*(\S+)")
_EXEC = re.compile(
    r"ExecutionTime\s*=\s*(\S+)\s*s\b(?:\s*ClockTime\s*=\s*(\S+))?")
_SOLVE = re.compile(
    r"Solving for\s+([^\s,:]+)[,:]?\s*Initial residual\s*=\s*([^,\s]+),"
    r"\s*Final residual\s*=\s*([^,\s]+),\s*No Iterations\s+(\S+)")
_NUMBER = re.compile(rf"^{_NUM}$", re.IGNORECASE)


def _num(token: str, path: Path, lineno: int, what: str) -> float:
    tok = token.rstrip(",;")
    if tok.endswith("s") and _NUMBER.match(tok[:-1]):
        tok = tok[:-1]          # "Time = 0.5s"
    if not _NUMBER.match(tok):
        raise LogError(path, lineno, f"malformed {what} '{token}'")
    return float(tok)


def read_log(path: PathLike) -> LogData:
    """Parse a solver log into per-step arrays (see the module docstring).

    Raises FileNotFoundError for a missing file and LogError (naming file
    and line) for a recognised line with a malformed number.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such log file")

    steps = []          # one dict per step
    current = {}
    preamble = {}
    with open(path, "r", encoding="utf-8", errors="replace") as fh:
        for lineno, line in enumerate(fh, start=1):
            m = _TIME.match(line)
            if m:
                current = {"time": _num(m.group(1), path, lineno, "time"),
                           "solves": {}}
                steps.append(current)
                continue
            target = current if steps else preamble
            m = _INTERFACE.match(line)
            if m:
                target.setdefault("interface_courant_mean",
                                  _num(m.group(1), path, lineno, "Courant"))
                target.setdefault("interface_courant_max",
                                  _num(m.group(2), path, lineno, "Courant"))
                continue
            m = _COURANT.match(line)
            if m:
                target.setdefault("courant_mean",
                                  _num(m.group(1), path, lineno, "Courant"))
                target.setdefault("courant_max",
                                  _num(m.group(2), path, lineno, "Courant"))
                continue
            m = _DELTAT.match(line)
            if m:
                target.setdefault("delta_t",
                                  _num(m.group(1), path, lineno, "deltaT"))
                continue
            if not steps:
                continue
            m = _SOLVE.search(line)
            if m:
                name = m.group(1)
                r0 = _num(m.group(2), path, lineno, "initial residual")
                r1 = _num(m.group(3), path, lineno, "final residual")
                its = _num(m.group(4), path, lineno, "iteration count")
                rec = current["solves"].get(name)
                if rec is None:
                    current["solves"][name] = [r0, r1, r0, r1, its, 1]
                else:
                    rec[2], rec[3] = r0, r1
                    rec[4] += its
                    rec[5] += 1
                continue
            m = _EXEC.search(line)
            if m:
                current["execution_time"] = _num(m.group(1), path, lineno,
                                                 "ExecutionTime")
                if m.group(2) is not None:
                    current["clock_time"] = _num(m.group(2), path, lineno,
                                                 "ClockTime")

    n = len(steps)

    def column(key):
        return np.array([s.get(key, math.nan) for s in steps], dtype=float)

    names = []
    for s in steps:
        for name in s["solves"]:
            if name not in names:
                names.append(name)
    residuals = {}
    for name in names:
        arr = np.full((n, 6), math.nan)
        arr[:, 4:] = 0.0
        for i, s in enumerate(steps):
            rec = s["solves"].get(name)
            if rec is not None:
                arr[i] = rec
        residuals[name] = FieldResiduals(
            initial_first=arr[:, 0], final_first=arr[:, 1],
            initial_last=arr[:, 2], final_last=arr[:, 3],
            iterations=arr[:, 4].astype(np.int64),
            solves=arr[:, 5].astype(np.int64))

    return LogData(
        path=path, times=column("time"), delta_t=column("delta_t"),
        courant_mean=column("courant_mean"),
        courant_max=column("courant_max"),
        interface_courant_mean=column("interface_courant_mean"),
        interface_courant_max=column("interface_courant_max"),
        execution_time=column("execution_time"),
        clock_time=column("clock_time"), residuals=residuals,
        preamble=preamble)
