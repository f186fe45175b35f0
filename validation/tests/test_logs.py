# SPDX-License-Identifier: GPL-3.0-or-later
"""foamLog-style parsing of a synthetic interFoam-format log."""

import math

import numpy as np
import pytest

from sloshpost.logs import LogError, read_log

LOG = """\
/*---------------------------------------------------------------------------*\\
| =========                 |                                                 |
| \\\\      /  F ield         | OpenFOAM: The Open Source CFD Toolbox           |
\\*---------------------------------------------------------------------------*/
Build  : v1912
Exec   : sloshingFoam
Create time

Courant Number mean: 0 max: 0
Interface Courant Number mean: 0 max: 0

Starting time loop

Courant Number mean: 0 max: 0
Interface Courant Number mean: 0 max: 0
deltaT = 0.00119048
Time = 0.00119048

PIMPLE: iteration 1
smoothSolver:  Solving for alpha.water, Initial residual = 0, Final residual = 0, No Iterations 0
Phase-1 volume fraction = 0.7  Min(alpha.water) = 0  Max(alpha.water) = 1
DICPCG:  Solving for p_rgh, Initial residual = 1, Final residual = 0.00412, No Iterations 21
time step continuity errors : sum local = 1e-06, global = 1e-09, cumulative = 1e-09
DICPCG:  Solving for p_rgh, Initial residual = 0.0213, Final residual = 8.1e-08, No Iterations 35
time step continuity errors : sum local = 2e-10, global = 3e-12, cumulative = 1e-09
ExecutionTime = 0.11 s  ClockTime = 0 s

Courant Number mean: 0.0012 max: 0.0331
Interface Courant Number mean: 0.0001 max: 0.0213
deltaT = 0.00138889
Time = 0.00257937

PIMPLE: iteration 1
smoothSolver:  Solving for alpha.water, Initial residual = 2.1e-05, Final residual = 3e-10, No Iterations 2
DILUPBiCGStab:  Solving for Ux, Initial residual = 1, Final residual = 1e-07, No Iterations 3
DICPCG:  Solving for p_rgh, Initial residual = 0.5, Final residual = 0.002, No Iterations 18
DICPCG:  Solving for p_rgh, Initial residual = 0.01, Final residual = 5e-08, No Iterations 30
PIMPLE: iteration 2
smoothSolver:  Solving for alpha.water, Initial residual = 1.5e-05, Final residual = 2e-10, No Iterations 1
DILUPBiCGStab:  Solving for Ux, Initial residual = 0.2, Final residual = 3e-08, No Iterations 2
DICPCG:  Solving for p_rgh, Initial residual = 0.03, Final residual = 1e-04, No Iterations 12
DICPCG:  Solving for p_rgh, Initial residual = 0.001, Final residual = 9e-09, No Iterations 25
ExecutionTime = 0.25 s  ClockTime = 1 s

Courant Number mean: 0.0025 max: 0.0612
Interface Courant Number mean: 0.0002 max: 0.0398
deltaT = 0.00166667
Time = 0.00424603

DICPCG:  Solving for p_rgh, Initial residual = 0.4, Final residual = 0.003, No Iterations 17
ExecutionTime = 0.38 s  ClockTime = 1 s

End

"""


def test_log_arrays(tmp_path):
    path = tmp_path / "log.sloshingFoam"
    path.write_text(LOG)
    log = read_log(path)
    nan = math.nan
    assert len(log) == 3
    np.testing.assert_array_equal(log.times, [0.00119048, 0.00257937,
                                              0.00424603])
    # as foamLog: the lines after "Time = t" up to the next one belong to t
    np.testing.assert_array_equal(log.courant_mean, [0.0012, 0.0025, nan])
    np.testing.assert_array_equal(log.courant_max, [0.0331, 0.0612, nan])
    np.testing.assert_array_equal(log.interface_courant_max,
                                  [0.0213, 0.0398, nan])
    np.testing.assert_array_equal(log.delta_t, [0.00138889, 0.00166667, nan])
    np.testing.assert_array_equal(log.execution_time, [0.11, 0.25, 0.38])
    np.testing.assert_array_equal(log.clock_time, [0, 1, 1])
    assert log.preamble == {"courant_mean": 0.0, "courant_max": 0.0,
                            "interface_courant_mean": 0.0,
                            "interface_courant_max": 0.0,
                            "delta_t": 0.00119048}
    np.testing.assert_allclose(log.step_sizes[1:], np.diff(log.times))

    assert log.fields == ["alpha.water", "p_rgh", "Ux"]
    p = log.residuals["p_rgh"]
    np.testing.assert_array_equal(p.initial_first, [1, 0.5, 0.4])
    np.testing.assert_array_equal(p.final_first, [0.00412, 0.002, 0.003])
    np.testing.assert_array_equal(p.initial_last, [0.0213, 0.001, 0.4])
    np.testing.assert_array_equal(p.final_last, [8.1e-08, 9e-09, 0.003])
    np.testing.assert_array_equal(p.iterations, [56, 85, 17])
    np.testing.assert_array_equal(p.solves, [2, 4, 1])
    u = log.residuals["Ux"]
    np.testing.assert_array_equal(u.initial_first, [nan, 1, nan])
    np.testing.assert_array_equal(u.initial_last, [nan, 0.2, nan])
    np.testing.assert_array_equal(u.iterations, [0, 5, 0])
    a = log.residuals["alpha.water"]
    np.testing.assert_array_equal(a.iterations, [0, 3, 0])
    np.testing.assert_array_equal(a.final_last, [0, 2e-10, nan])


def test_malformed_number_and_missing_file(tmp_path):
    path = tmp_path / "log"
    path.write_text("Time = 0.1\nCourant Number mean: 0.1 max: zero\n")
    with pytest.raises(LogError, match=f"{path}:2:"):
        read_log(path)
    with pytest.raises(FileNotFoundError):
        read_log(tmp_path / "absent")
    empty = tmp_path / "empty"
    empty.write_text("Exec : sloshingMPS\n")
    assert len(read_log(empty)) == 0
