# SPDX-License-Identifier: GPL-3.0-or-later
"""Probes-layout reader: headers, stitching of restarts, malformed files."""

import numpy as np
import pytest

from sloshpost.sensors import (SensorFileError, read_function_object,
                               read_probes_file, start_time_folders)
from synthetic import write_sensor_file

NAMES = ["P1", "P2"]
LOCS = [(0, 0.175, 0.25), (0, 0.175, 0.35)]


def test_single_file_names_locations_values(tmp_path):
    times = np.array([0.001, 0.002, 0.003])
    values = np.array([[1.5, 0.0], [2.5, -1.0], [3.5, 1e5]])
    path = write_sensor_file(tmp_path / "p", NAMES, LOCS, times, values)
    s = read_probes_file(path)
    assert s.names == NAMES
    np.testing.assert_array_equal(s.times, times)
    np.testing.assert_array_equal(s.values, values)
    np.testing.assert_array_equal(s.locations, np.array(LOCS, dtype=float))
    np.testing.assert_array_equal(s.column("P2"), values[:, 1])
    np.testing.assert_array_equal(s.column(0), values[:, 0])
    np.testing.assert_array_equal(s.column("1"), values[:, 1])
    assert s.source == path and s.files == (path,) and s.field == "p"
    with pytest.raises(KeyError, match="P7"):
        s.column("P7")


def test_two_restart_folders_with_overlap(tmp_path):
    """The run was restarted from t = 0.6 while the first part had reached
    t = 1.0: rows 0.6 .. 1.0 of the first folder are replaced."""
    fo = tmp_path / "postProcessing" / "tankProbes"
    t_a = np.round(np.arange(1, 11) * 0.1, 10)          # 0.1 .. 1.0
    v_a = np.column_stack([10 * t_a, 100 * t_a])
    t_b = np.round(np.arange(6, 16) * 0.1, 10)          # 0.6 .. 1.5
    v_b = np.column_stack([-t_b, -2 * t_b])
    write_sensor_file(fo / "0" / "p", NAMES, LOCS, t_a, v_a)
    write_sensor_file(fo / "0.6" / "p", NAMES, LOCS, t_b, v_b)
    # another field and a non-time folder must not interfere
    write_sensor_file(fo / "0" / "U", NAMES, LOCS, t_a,
                      np.zeros((10, 2, 3)))
    (fo / "notes").mkdir()

    s = read_function_object(tmp_path, "tankProbes", "p")
    expected_t = np.concatenate([t_a[:5], t_b])
    expected_v = np.concatenate([v_a[:5], v_b])
    np.testing.assert_array_equal(s.times, expected_t)
    np.testing.assert_array_equal(s.values, expected_v)
    assert s.names == NAMES
    assert [f.parent.name for f in s.files] == ["0", "0.6"]
    assert s.source == fo


def test_numeric_order_suffix_folders_and_empty_restart(tmp_path):
    fo = tmp_path / "postProcessing" / "gauges"
    names, locs = ["G1"], [(0.1, 0.3)]
    # folder names sort as numbers (2.5 before 10), "_1" after the plain one
    write_sensor_file(fo / "0" / "elevation", names, locs, [1, 2, 3],
                      [[1], [2], [3]])
    write_sensor_file(fo / "2.5" / "elevation", names, locs, [3, 4, 5],
                      [[30], [40], [50]])
    write_sensor_file(fo / "2.5_1" / "elevation", names, locs, [4, 6],
                      [[400], [600]])
    write_sensor_file(fo / "10" / "elevation", names, locs, [10.5, 11],
                      [[1050], [1100]])
    # a restart that stopped before its first step: header only
    write_sensor_file(fo / "11" / "elevation", names, locs, [], np.zeros((0, 1)))
    assert [f.name for f in start_time_folders(fo)] == \
        ["0", "2.5", "2.5_1", "10", "11"]
    s = read_function_object(tmp_path, "gauges", "elevation")
    np.testing.assert_array_equal(s.times, [1, 2, 3, 4, 6, 10.5, 11])
    np.testing.assert_array_equal(s.values[:, 0],
                                  [1, 2, 30, 400, 600, 1050, 1100])
    assert [f.parent.name for f in s.files] == ["0", "2.5", "2.5_1", "10"]
    # a gauge gives x and y only
    assert s.locations[0, 0] == 0.1 and s.locations[0, 1] == 0.3
    assert np.isnan(s.locations[0, 2])


def test_vector_field_gives_n_k_3(tmp_path):
    times = [0.5, 1.0]
    values = np.arange(12, dtype=float).reshape(2, 2, 3)
    path = write_sensor_file(tmp_path / "U", NAMES, LOCS, times, values)
    s = read_probes_file(path)
    assert s.values.shape == (2, 2, 3)
    np.testing.assert_array_equal(s.values, values)
    np.testing.assert_array_equal(s.column("P2"), values[:, 1, :])


STOCK_V1912 = """\
# Probe 0 (0.1 0.2 0.3)
# Probe 1 (0.4 0.5 0.6)  # Not Found
# Probe 2 (0.7 0.8 0.9)
#        Probe             0             2
#         Time
          0.01          1.25          -3
          0.02          1.5       -3.5e-2
"""

STOCK_OLD = """\
# Probe 0 (0.1 0.2 0.3)
# Probe 1 (0.4 0.5 0.6)
#     Time  0  1
0.01 (1 2 3) (4 5 6)
0.02 (7 8 9) (10 11 12)
"""


def test_stock_openfoam_headers(tmp_path):
    a = tmp_path / "a"
    a.write_text(STOCK_V1912)
    s = read_probes_file(a)
    assert s.names == ["0", "2"]
    np.testing.assert_array_equal(s.times, [0.01, 0.02])
    np.testing.assert_array_equal(s.values, [[1.25, -3], [1.5, -0.035]])
    np.testing.assert_array_equal(s.locations,
                                  [[0.1, 0.2, 0.3], [0.7, 0.8, 0.9]])
    np.testing.assert_array_equal(s.column("2"), [-3, -0.035])
    with pytest.raises(KeyError):
        s.column("1")                   # probe 1 was not found: no column

    b = tmp_path / "b"
    b.write_text(STOCK_OLD)
    s = read_probes_file(b)
    assert s.names == ["0", "1"]
    assert s.values.shape == (2, 2, 3)
    np.testing.assert_array_equal(s.values[1, 1], [10, 11, 12])
    np.testing.assert_array_equal(s.locations[1], [0.4, 0.5, 0.6])


HEADER = "# Sensor 0 P1 (0 0 0.1)\n# Sensor 1 P2 (0 0 0.2)\n# Time P1 P2\n"


@pytest.mark.parametrize("text,line,what", [
    (HEADER + "0.1 1 2\n0.2 1 x3\n", 5, "non-numeric"),
    (HEADER + "0.1 1 2\n0.2 1\n", 5, "expected 3 columns"),
    (HEADER + "0.1 1 2 3\n", 4, "expected 3 columns"),
    ("# Sensor 0 P1 (0 0 0.1)\n0.1 1\n", 2, "missing column header"),
    ("0.1 1 2\n", 1, "missing column header"),
    (HEADER, 3, "no data"),
    (HEADER + "\n\n", 3, "no data"),
    (HEADER + "0.1 (1 2 3) (4 5 6)\n0.2 (1 2) (4 5 6)\n", 5, "components"),
    (HEADER + "0.1 (1 2 3) (4 5 6)\n0.2 1 2\n", 5, "scalar row"),
    (HEADER + "0.1 1 2\n# Time P1 P2\n0.2 1 2\n", 5, "comment"),
    (HEADER + "0.1 1_0 2\n", 4, "non-numeric"),
    ("# Sensor 0 P1 (0 a 0.1)\n# Time P1\n0.1 1\n", 1, "coordinate"),
])
def test_malformed_files_name_file_and_line(tmp_path, text, line, what):
    path = tmp_path / "p"
    path.write_text(text)
    with pytest.raises(SensorFileError) as err:
        read_probes_file(path)
    msg = str(err.value)
    assert f"{path}:{line}:" in msg
    assert what in msg
    assert err.value.line == line and err.value.path == path


def test_malformed_file_inside_a_case_names_that_file(tmp_path):
    fo = tmp_path / "postProcessing" / "tankProbes"
    write_sensor_file(fo / "0" / "p", NAMES, LOCS, [0.1, 0.2],
                      [[1, 2], [3, 4]])
    bad = fo / "0.2" / "p"
    bad.parent.mkdir()
    bad.write_text(HEADER + "0.2 1 2\n0.3 1 nan 7\n")
    with pytest.raises(SensorFileError, match=f"{bad}:5:"):
        read_function_object(tmp_path, "tankProbes", "p")


def test_partial_last_line_can_be_tolerated(tmp_path):
    path = tmp_path / "p"
    path.write_text(HEADER + "0.1 1 2\n0.2 3 4\n0.3 5")
    with pytest.raises(SensorFileError, match=":6:"):
        read_probes_file(path)
    s = read_probes_file(path, drop_partial_last_line=True)
    np.testing.assert_array_equal(s.times, [0.1, 0.2])


def test_sensor_sets_must_agree_across_restarts(tmp_path):
    fo = tmp_path / "postProcessing" / "tankProbes"
    write_sensor_file(fo / "0" / "p", NAMES, LOCS, [0.1], [[1, 2]])
    write_sensor_file(fo / "1" / "p", ["P1", "P3"], LOCS, [1.1], [[1, 2]])
    with pytest.raises(SensorFileError, match="differ"):
        read_function_object(tmp_path, "tankProbes", "p")


def test_missing_inputs(tmp_path):
    with pytest.raises(FileNotFoundError, match="nothere"):
        read_probes_file(tmp_path / "nothere")
    with pytest.raises(FileNotFoundError, match="tankProbes"):
        read_function_object(tmp_path, "tankProbes", "p")
    (tmp_path / "postProcessing" / "tankProbes" / "0").mkdir(parents=True)
    with pytest.raises(FileNotFoundError, match="no 'p' file"):
        read_function_object(tmp_path, "tankProbes", "p")
