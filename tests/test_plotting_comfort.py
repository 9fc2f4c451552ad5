"""Comfort figures (Fig 9 over the ISO 2631:1978 boundaries, comfort map): structure, not pixels.

Reference values are the library's own results (fig9_study, comfort_map,
iso2631_1978_boundary): a plot must draw exactly the numbers it was given.
"""

import re

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import plotting as mp
from motocontrol.comfort import ISO2631_1978_EXPOSURES_H, iso2631_1978_boundary
from motocontrol.paper import fig9_study, nonuniformity_cases

UNIT = re.compile(r"\[[^\]]+\]")


@pytest.fixture(autouse=True)
def no_show_and_close(monkeypatch):
    def show(*args, **kwargs):
        raise AssertionError("library plotting code must not call plt.show()")

    monkeypatch.setattr(plt, "show", show)
    monkeypatch.setattr(matplotlib.figure.Figure, "show", show)
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def study(model):
    return fig9_study(model, record_s=None)  # closed form only: fast


def assert_labelled(fig):
    assert fig.get_suptitle().strip()
    for ax in fig.axes:
        assert UNIT.search(ax.get_xlabel()), ax.get_xlabel()
        assert UNIT.search(ax.get_ylabel()), ax.get_ylabel()
        assert ax.get_legend() is not None


def test_fig9_plot_draws_the_boundaries_and_every_point(study):
    fig = mp.fig9_plot(study)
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
    # Every curve is labelled with its exposure time on the axes.
    texts = {t.get_text() for t in ax.texts}
    assert {"1 min", "1 h", "2.5 h", "4 h", "24 h"} <= texts
    assert len(points) == len(study.rows) == 18
    for line, row in zip(points, study.rows):
        f, y = line.get_data()
        assert f[0] == row.band_hz and y[0] == row.band_rms
    # Two legends: cases (colour) and speeds (marker) with the boundary key.
    legends = [a for a in ax.artists if isinstance(a, matplotlib.legend.Legend)]
    legends.append(ax.get_legend())
    labels = [t.get_text() for leg in legends for t in leg.get_texts()]
    assert any("eccentricity" in s and "z_e 2 mm" in s for s in labels)
    assert {"50 km/h", "80 km/h", "120 km/h"} <= set(labels)
    assert "Fig 9" in fig.get_suptitle() and "reduced comfort" in fig.get_suptitle()


def test_fig9_plot_transient_markers_and_bad_input(model):
    st = fig9_study(model, record_s=3.0, dt=1e-3)
    fig = mp.fig9_plot(st, transient=True, exposures_h=[1.0, 4.0])
    ax = fig.axes[0]
    assert len(ax.lines) == 2 + 2 * len(st.rows)
    with pytest.raises(TypeError, match="Fig9Study"):
        mp.fig9_plot(st.rows)
    with pytest.raises(ValueError, match="exposures_h"):
        mp.fig9_plot(st, exposures_h=[])


def test_comfort_map_plot(model):
    cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)}
    speeds = mc.kmh(np.linspace(30.0, 150.0, 25))
    cmap = mc.comfort_map(model, cases, speeds)
    fig = mp.comfort_map_plot(cmap)
    assert_labelled(fig)
    ax_t, ax_a = fig.axes
    assert ax_t.get_yscale() == "log" and ax_a.get_yscale() == "log"
    assert "km/h" in ax_t.get_xlabel() and "[h]" in ax_t.get_ylabel()
    assert "m/s^2" in ax_a.get_ylabel()
    case_lines_t = [ln for ln in ax_t.lines if ln.get_label() in cases]
    case_lines_a = [ln for ln in ax_a.lines if ln.get_label() in cases]
    assert [ln.get_label() for ln in case_lines_t] == list(cases)
    for k, (lt, la) in enumerate(zip(case_lines_t, case_lines_a)):
        np.testing.assert_allclose(lt.get_xdata(), speeds * 3.6)
        np.testing.assert_allclose(lt.get_ydata(), cmap.exposure_h[k])
        np.testing.assert_allclose(la.get_ydata(), cmap.a_w[k])
    # The exposure axis is ticked with the standard's times.
    assert "24 h" in [t.get_text() for t in ax_t.get_yticklabels()]
    # Cases below 24 h at every speed (the out-of-roundness) are named, not hidden.
    assert any("a_f 1.01 R_f" in t.get_text() for t in ax_t.texts)
    with pytest.raises(TypeError, match="ComfortMap"):
        mp.comfort_map_plot({"a": 1})
