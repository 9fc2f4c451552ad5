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
    # Every curve is labelled with its exposure time on the axes, and no other curve runs
    # through a label: the label's vertical extent (one line of text) lies between its
    # curve and the neighbouring one at the label's frequency.
    texts = {t.get_text(): t for t in ax.texts}
    assert {"1 min", "16 min", "25 min", "1 h", "2.5 h", "4 h", "24 h"} <= set(texts)
    need = mp._text_decades(ax)
    levels = sorted(ISO2631_1978_EXPOSURES_H,
                    key=lambda T: iso2631_1978_boundary(1.0, T, "reduced_comfort"))
    for k, T in enumerate(levels):
        t = texts[f"{T * 60:.0f} min" if T < 1 else f"{T:g} h"]
        x, y = t.get_position()
        own = iso2631_1978_boundary(x, T, "reduced_comfort")
        if t.get_va() == "bottom":  # above its curve: the next curve up is a line away
            nxt = levels[k + 1] if k + 1 < len(levels) else None
            top = np.log10(y) + need
            assert y >= own and (nxt is None or
                                 top <= np.log10(iso2631_1978_boundary(x, nxt, "reduced_comfort")))
        else:  # below its curve: clear of the next curve down
            assert t.get_va() == "top" and y <= own
            prev = levels[k - 1]
            assert np.log10(y) - need >= np.log10(iso2631_1978_boundary(x, prev,
                                                                        "reduced_comfort"))
    assert texts["25 min"].get_va() == "top"  # 16 and 25 min are too close for both above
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
