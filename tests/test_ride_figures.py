"""The comfort map figure (ComfortMap.plot): structure, not pixels.

Reference values are the library's own results (comfort_map,
iso2631_1978_boundary): a plot must draw exactly the numbers it was given.
"""

import re

import numpy as np
import pytest

import motocontrol as mc
from motocontrol.paper import nonuniformity_cases

UNIT = re.compile(r"\[[^\]]+\]")


pytestmark = pytest.mark.usefixtures("no_show_and_close")  # tests/conftest.py


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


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


def test_comfort_map_plot(model):
    cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)}
    speeds = mc.kmh(np.linspace(30.0, 150.0, 25))
    cmap = mc.comfort_map(model, cases, speeds)
    fig = cmap.plot().figure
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


def test_comfort_map_extra_curve_is_drawn_keyed_and_checked(model):
    cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)[:2]}
    speeds = mc.kmh(np.array([40.0, 80.0, 120.0]))
    cmap = mc.comfort_map(model, cases, speeds)
    road = [mc.random_road_comfort(model, "C", U, "z_ddot", h2=False).a_w for U in speeds]
    fig = cmap.plot(extra_a_w={"class C road": road}).figure
    ax_t, ax_a = fig.axes
    line = next(ln for ln in ax_a.lines if ln.get_label().startswith("class C road"))
    np.testing.assert_allclose(line.get_ydata(), road)
    assert line.get_linestyle() == "--"
    assert any(t.get_text().startswith("class C road") for t in ax_t.get_legend().get_texts())
    # thresholds up to the road level are drawn (the road is included in the a_w range)
    (sec,) = ax_a.child_axes
    assert any("very uncomfortable" in t.get_text() for t in sec.get_yticklabels())
    with pytest.raises(ValueError, match="one a_w"):
        cmap.plot(extra_a_w={"bad": [1.0]})


def test_comfort_map_plot_names(model):
    cases = {c.label: c.excitations for c in nonuniformity_cases(model.params)[:2]}
    cmap = mc.comfort_map(model, cases, mc.kmh(np.array([40.0, 80.0])))
    names = {"m_imb 100 g": "imbalance: m_imb 100 g"}
    fig = cmap.plot(names=names).figure
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert legend == ["imbalance: m_imb 100 g", "m_imb 200 g"]
    with pytest.raises(ValueError, match="not case labels"):
        cmap.plot(names={"z_e 9 mm": "x"})
