"""Comfort figures (Fig 9 over the ISO 2631:1978 boundaries, comfort map): structure, not pixels.

Reference values are the library's own results (fig9_study, comfort_map,
iso2631_1978_boundary): a plot must draw exactly the numbers it was given.
"""

import re

import matplotlib
import numpy as np
import pytest

import motocontrol as mc
from motocontrol.plotting import figures as mp
from motocontrol.standards import ISO2631_1978_EXPOSURES_H, iso2631_1978_boundary
from motocontrol.paper import fig9_study, nonuniformity_cases

UNIT = re.compile(r"\[[^\]]+\]")


pytestmark = pytest.mark.usefixtures("no_show_and_close")  # tests/conftest.py


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def study(model):
    return fig9_study(model, record_s=None)  # closed form only: fast


def assert_labelled(fig):
    """A title; y labels with units on every axes; the shared x axis labelled (with its unit)
    on the bottom axes only; a legend on the first axes (the cases' colours)."""
    assert fig.get_suptitle().strip()
    for ax in fig.axes:
        assert UNIT.search(ax.get_ylabel()), ax.get_ylabel()
    assert UNIT.search(fig.axes[-1].get_xlabel()), fig.axes[-1].get_xlabel()
    for ax in fig.axes[:-1]:
        assert ax.get_xlabel() == "" and ax.get_shared_x_axes().joined(ax, fig.axes[-1])
    assert fig.axes[0].get_legend() is not None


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
    # Every curve is labelled with its exposure time on the curve itself (centred on it,
    # on a white box that interrupts it), so a label cannot be read as its neighbour's;
    # labels of curves closer than a line of text sit at different frequencies and so
    # do not touch, and no other curve runs through a label (the neighbours are at
    # least half a line away at the label's frequency).
    texts = {t.get_text(): t for t in ax.texts}
    labels = [f"{T * 60:.0f} min" if T < 1 else f"{T:g} h" for T in ISO2631_1978_EXPOSURES_H]
    assert set(labels) <= set(texts)
    need = mp._text_decades(ax)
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
    assert "km/h" in ax_a.get_xlabel() and "[h]" in ax_t.get_ylabel()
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
    # Cases on the 24 h line at every speed (the out-of-roundness) are named in the shaded
    # band above that line, not called hidden.
    note = next(t for t in ax_t.texts if "a_f 1.01 R_f" in t.get_text())
    assert "hidden" not in note.get_text() and "24 h line at every speed" in note.get_text()
    assert note.get_position()[1] > 24.0 and note.get_position()[1] < ax_t.get_ylim()[1]
    # The comfort-reaction thresholds are named on a right-hand axis, so no curve
    # runs through their labels.
    (sec,) = ax_a.child_axes
    assert any("a little uncomfortable" in t.get_text() for t in sec.get_yticklabels())
    assert not any("uncomfortable" in t.get_text() for t in ax_a.texts)
    # The deep antiresonance notch of the out-of-roundness curves is annotated where it is.
    k = list(cases).index("a_f 1.01 R_f")
    j = int(np.argmin(cmap.a_w[k]))
    note = next(t for t in ax_a.texts if t.get_text().startswith("notch"))
    assert f"{speeds[j] * 3.6:.0f} km/h" in note.get_text() and "antiresonance" in note.get_text()
    assert note.xy[0] == pytest.approx(speeds[j] * 3.6)
    with pytest.raises(TypeError, match="ComfortMap"):
        mp.comfort_map_plot({"a": 1})


def test_comfort_map_extra_curve_is_drawn_keyed_and_checked(model):
    cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)[:2]}
    speeds = mc.kmh(np.array([40.0, 80.0, 120.0]))
    cmap = mc.comfort_map(model, cases, speeds)
    road = [mc.random_road_comfort(model, "C", U, "z_ddot", h2=False).a_w for U in speeds]
    fig = mp.comfort_map_plot(cmap, extra_a_w={"class C road": road})
    ax_t, ax_a = fig.axes
    line = next(ln for ln in ax_a.lines if ln.get_label().startswith("class C road"))
    np.testing.assert_allclose(line.get_ydata(), road)
    assert line.get_linestyle() == "--"
    assert any(t.get_text().startswith("class C road") for t in ax_t.get_legend().get_texts())
    # thresholds up to the road level are drawn (the road is included in the a_w range)
    (sec,) = ax_a.child_axes
    assert any("very uncomfortable" in t.get_text() for t in sec.get_yticklabels())
    with pytest.raises(ValueError, match="one a_w"):
        mp.comfort_map_plot(cmap, extra_a_w={"bad": [1.0]})


def test_fig9_plot_leaves_out_rows_without_a_band():
    # R_f = 0.06 m: four out-of-roundness rows lie above 89.1 Hz (the top edge of the
    # 80 Hz band) and have no band; they must not be drawn (e.g. at 80 Hz), and the
    # legend says which they are.
    from motocontrol.paper import OUTSIDE_ISO_RANGE

    st = fig9_study(mc.build_model(mc.MotorcycleParameters.paper().replace(R_f=0.06)),
                    record_s=None)
    hidden = [r for r in st.rows if not r.in_iso_range]
    assert len(hidden) == 4
    fig = mp.fig9_plot(st)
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


def test_comfort_map_plot_names(model):
    cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)[:2]}
    cmap = mc.comfort_map(model, cases, mc.kmh(np.array([40.0, 80.0])))
    names = {"m_imb 100 g": "imbalance: m_imb 100 g"}
    fig = mp.comfort_map_plot(cmap, names=names)
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert legend == ["imbalance: m_imb 100 g", "m_imb 200 g"]
    with pytest.raises(ValueError, match="not case labels"):
        mp.comfort_map_plot(cmap, names={"z_e 9 mm": "x"})
