# SPDX-License-Identifier: GPL-3.0-or-later
"""Figures: PNGs are written, are not blank, and hold the expected lines."""

import numpy as np
import pytest
from matplotlib.image import imread

from sloshpost.logs import read_log
from sloshpost.impacts import find_impacts
from sloshpost.plots import (Curve, count_lines, plot_histories, plot_impacts,
                             plot_log, plot_peaks, plot_spectra)
from sloshpost.spectrum import amplitude_spectrum
from test_logs import LOG

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def check_png(path):
    assert path.is_file() and path.stat().st_size > 1000
    assert path.read_bytes()[:8] == PNG_MAGIC
    img = imread(path)
    assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
    assert np.ptp(img[..., :3]) > 0.5            # not a blank canvas


def test_histories(tmp_path):
    t = np.linspace(0, 5, 500)
    curves = [Curve(t, np.sin(t), "VOF"), Curve(t, np.cos(t), "MPS"),
              Curve(t[::25], np.sin(t[::25]), "experiment", points=True)]
    out = tmp_path / "sub" / "history.png"
    fig = plot_histories(curves, out, title="P2")
    check_png(out)
    assert count_lines(fig) == 3
    ax = fig.axes[0]
    assert [l.get_label() for l in ax.lines] == ["VOF", "MPS", "experiment"]
    assert "[s]" in ax.get_xlabel() and "[Pa]" in ax.get_ylabel()
    assert ax.lines[2].get_linestyle() == "None"


def test_peaks_vs_frequency(tmp_path):
    rows = [
        {"frequency": f, "method": m, "peak": p, "second": s}
        for m, data in {
            "VOF": [(0.8, 3000, 1500), (0.85, 6000, 2500), (0.9, 4000, 1800)],
            "MPS": [(0.9, 3500, None), (0.8, 2800, None), (0.85, 5200, None)],
            "experiment": [(0.8, 3100, 1200), (0.85, 6500, 2000),
                           (0.9, 4200, 1500)],
        }.items()
        for f, p, s in data
    ]
    out = tmp_path / "peaks.png"
    fig = plot_peaks(rows, out)
    check_png(out)
    assert count_lines(fig) == 5        # 3 first-peak + 2 second-peak lines
    mps = [l for l in fig.axes[0].lines if l.get_label() == "MPS"][0]
    np.testing.assert_array_equal(mps.get_xdata(), [0.8, 0.85, 0.9])
    assert "[Hz]" in fig.axes[0].get_xlabel()
    fig = plot_peaks(rows, tmp_path / "p2.png", second=False,
                     frequency_scale=0.85, xlabel="f / f_n [-]")
    assert count_lines(fig) == 3


def test_spectra(tmp_path):
    t = np.arange(0, 20, 0.01)
    s1 = amplitude_spectrum(t, np.sin(2 * np.pi * 0.85 * t), window="hann")
    s2 = amplitude_spectrum(t, np.sin(2 * np.pi * 1.7 * t), window="hann")
    out = tmp_path / "spectra.png"
    fig = plot_spectra([(s1, "VOF"), (s2, "MPS")], out, fmax=5.0,
                       marks=[(0.85, "excitation")])
    check_png(out)
    assert count_lines(fig) == 3
    assert fig.axes[0].lines[0].get_xdata().max() <= 5.0


def test_log_figure(tmp_path):
    path = tmp_path / "log.sloshingFoam"
    path.write_text(LOG)
    out = tmp_path / "log.png"
    fig = plot_log(read_log(path), out)
    check_png(out)
    assert [len(ax.lines) for ax in fig.axes] == [3, 3, 2]
    assert "[s]" in fig.axes[2].get_xlabel()


@pytest.mark.parametrize("second", [True, False])
def test_impacts_figure(tmp_path, second):
    t = np.arange(0, 4001) * 1e-3
    p = np.zeros_like(t)
    for k in range(4):
        p += 1000 * np.exp(-np.abs(t - k - 0.5) / 0.01)
        if second:
            p += 400 * np.exp(-np.abs(t - k - 0.7) / 0.02)
    impacts = find_impacts(t, p, period=1.0, t0=0.0)
    out = tmp_path / "impacts.png"
    fig = plot_impacts(t, p, impacts, out, label="P2")
    check_png(out)
    assert count_lines(fig) == (3 if second else 2)
    assert len(fig.axes[0].lines[1].get_xdata()) == 4
