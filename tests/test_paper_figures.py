"""The paper's figures (motocontrol.paper.figures): Fig 9 over the ISO 2631:1978 boundaries.

Structure, not pixels. Reference values are the library's own results
(fig9_study, iso2631_1978_boundary): a plot must draw exactly the numbers it
was given, and Fig9Study.plot() is fig9_plot of the study.
"""

import re

import control
import matplotlib.legend
import numpy as np
import pytest

import motocontrol as mc
from motocontrol.paper import fig9_plot, fig9_study, figures
from motocontrol.standards import ISO2631_1978_EXPOSURES_H, iso2631_1978_boundary

UNIT = re.compile(r"\[[^\]]+\]")

pytestmark = pytest.mark.usefixtures("no_show_and_close")  # tests/conftest.py


def assert_labelled(fig):
    """A title; y labels with units on every axes; the x axis labelled with its unit."""
    assert fig.get_suptitle().strip()
    for ax in fig.axes:
        assert UNIT.search(ax.get_ylabel()), ax.get_ylabel()
    assert UNIT.search(fig.axes[-1].get_xlabel()), fig.axes[-1].get_xlabel()
    assert fig.axes[0].get_legend() is not None


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def study(model):
    return fig9_study(model, record_s=None)  # closed form only: fast

def test_fig9_plot_draws_the_boundaries_and_every_point(study):
    fig = fig9_plot(study).figure
    assert_labelled(fig)
    (ax,) = fig.axes
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert ax.get_xlim() == pytest.approx((1.0, 80.0))
    n = len(ISO2631_1978_EXPOSURES_H)
    curves, points = ax.lines[:n], ax.lines[n:]
    for line, T in zip(curves, ISO2631_1978_EXPOSURES_H):
        f, y = line.get_data()
        assert f[0] == pytest.approx(1.0) and f[-1] == pytest.approx(80.0)
        np.testing.assert_allclose(y, iso2631_1978_boundary(f, T, "reduced_comfort"),
                                   rtol=1e-12)
    # Every curve is labelled with its exposure time on the curve itself (centred on it,
    # on a white box that interrupts it), so a label cannot be read as its neighbour's;
    # labels of curves closer than a line of text sit at different frequencies and so
    # do not touch, and no other curve runs through a label (the neighbours are at
    # least half a line away at the label's frequency).
    texts = {t.get_text(): t for t in ax.texts}
    labels = [f"{T * 60:.0f} min" if T < 1 else f"{T:g} h" for T in ISO2631_1978_EXPOSURES_H]
    assert set(labels) <= set(texts)
    need = figures._text_decades(ax)  # the spacing the labels were placed with
    levels = sorted(ISO2631_1978_EXPOSURES_H,
                    key=lambda T: iso2631_1978_boundary(1.0, T, "reduced_comfort"))
    for k, T in enumerate(levels):
        t = texts[f"{T * 60:.0f} min" if T < 1 else f"{T:g} h"]
        x, y = t.get_position()
        assert t.get_va() == "center" and t.get_bbox_patch().get_facecolor()[:3] == (1, 1, 1)
        assert y == pytest.approx(iso2631_1978_boundary(x, T, "reduced_comfort"), rel=1e-12)
        for j in (k - 1, k + 1):
            if 0 <= j < len(levels):
                other = iso2631_1978_boundary(x, levels[j], "reduced_comfort")
                assert abs(np.log10(other / y)) >= need / 2, (T, levels[j])
        if k:
            below = texts[f"{levels[k - 1] * 60:.0f} min" if levels[k - 1] < 1
                          else f"{levels[k - 1]:g} h"]
            gap = np.log10(y / below.get_position()[1])
            assert gap >= need or below.get_position()[0] != x, (T, levels[k - 1])
    # 16 and 25 min are closer than a line: their labels sit at different frequencies
    assert texts["16 min"].get_position()[0] != texts["25 min"].get_position()[0]
    assert len(points) == len(study.rows) == 18
    for line, row in zip(points, study.rows):
        f, y = line.get_data()
        assert f[0] == row.band_hz and y[0] == row.band_rms
        assert not line.get_clip_on()  # a point in the 1 or 80 Hz band is drawn whole
    # Two legends: cases (colour) and speeds (marker) with the boundary key.
    legends = [a for a in ax.artists if isinstance(a, matplotlib.legend.Legend)]
    legends.append(ax.get_legend())
    labels = [t.get_text() for leg in legends for t in leg.get_texts()]
    assert any("eccentricity" in s and "z_e 2 mm" in s for s in labels)
    assert {"50 km/h", "80 km/h", "120 km/h"} <= set(labels)
    assert "Fig 9" in fig.get_suptitle() and "reduced comfort" in fig.get_suptitle()


def test_fig9_plot_transient_markers_and_bad_input(model):
    st = fig9_study(model, record_s=3.0, dt=1e-3)
    fig = fig9_plot(st, transient=True, exposures_h=[1.0, 4.0]).figure
    ax = fig.axes[0]
    assert len(ax.lines) == 2 + 2 * len(st.rows)
    with pytest.raises(TypeError, match="Fig9Study"):
        fig9_plot(st.rows)
    with pytest.raises(ValueError, match="exposures_h"):
        fig9_plot(st, exposures_h=[])


def test_fig9_plot_leaves_out_rows_without_a_band():
    # R_f = 0.06 m: four out-of-roundness rows lie above 89.1 Hz (the top edge of the
    # 80 Hz band) and have no band; they must not be drawn (e.g. at 80 Hz), and the
    # legend says which they are.
    from motocontrol.paper import OUTSIDE_ISO_RANGE

    st = fig9_study(mc.build_model(mc.MotorcycleParameters.paper().replace(R_f=0.06)),
                    record_s=None)
    hidden = [r for r in st.rows if not r.in_iso_range]
    assert len(hidden) == 4
    fig = fig9_plot(st).figure
    (ax,) = fig.axes
    points = ax.lines[len(ISO2631_1978_EXPOSURES_H):]
    assert len(points) == len(st.rows) - len(hidden)
    assert [line.get_xdata()[0] for line in points] == [r.band_hz for r in st.rows
                                                        if r.in_iso_range]
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    note = next(t for t in texts if t.startswith("not shown"))
    assert OUTSIDE_ISO_RANGE in note
    for r in hidden:
        assert f"{r.label} at {r.speed_kmh:g} km/h ({r.frequency_hz:.0f} Hz)" in note



def test_fig9_plot_returns_a_control_plot(study):
    cp = study.plot()
    assert isinstance(cp, control.ControlPlot)
    assert cp.axes.shape == (1, 1) and cp.lines.shape == (1, 1)
    ax = cp.axes[0, 0]
    assert cp.figure is ax.figure
    assert cp.lines[0, 0] == list(ax.get_lines())
    # the same figure as fig9_plot: boundaries, then one marker per row with a band
    points = ax.lines[len(ISO2631_1978_EXPOSURES_H):]
    assert [(p.get_xdata()[0], p.get_ydata()[0]) for p in points] == [
        (r.band_hz, r.band_rms) for r in study.rows if r.in_iso_range]
    assert len(cp.legend[0, 0]) == 2  # cases, speeds
