"""Figures: structure, labels with units and plotted data, not pixels.

Reference values are the library's own results (mc.frf, mc.wheelbase_frf,
control.poles/zeros, mc.simulate, mc.steady_state): a plot must draw exactly
the numbers it was given or computed.
"""

import re

import control
import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest

import motocontrol as mc
from motocontrol.plotting import figures as mp
from motocontrol.paper import PAPER_SPEEDS_KMH, fig11_cases, nonuniformity_cases

UNIT = re.compile(r"\[[^\]]+\]")  # "[Hz]", "[m/s^2]", "[(m/s^2)/m]", "[deg]", "[-]"
W = 2 * np.pi * np.logspace(np.log10(0.5), 2, 200)  # rad/s, the Fig 2 band


pytestmark = pytest.mark.usefixtures("no_show_and_close")  # tests/conftest.py


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


def _bottom_of_column(ax):
    """The lowest axes sharing ``ax``'s x axis in its grid column (itself if none)."""
    spec = ax.get_subplotspec()
    if spec is None:
        return ax
    col = spec.colspan.start
    same = [a for a in ax.figure.axes if a.get_subplotspec() is not None
            and a.get_subplotspec().get_gridspec() is spec.get_gridspec()
            and a.get_subplotspec().colspan.start == col
            and (a is ax or a.get_shared_x_axes().joined(a, ax))]
    return max(same, key=lambda a: a.get_subplotspec().rowspan.stop)


def assert_labelled(fig):
    """Every axes has a y label with a unit in brackets; the x axis is labelled with its unit
    on the bottom panel of each column, and only there when the panels share x (no repeated
    x labels under stacked panels); the figure has a title."""
    assert fig.get_suptitle().strip()
    for ax in fig.axes:
        bottom = _bottom_of_column(ax)
        assert UNIT.search(bottom.get_xlabel()), bottom.get_xlabel()
        if bottom is not ax:
            assert ax.get_xlabel() == "", ax.get_xlabel()
        assert UNIT.search(ax.get_ylabel()), ax.get_ylabel()
        handles, _ = ax.get_legend_handles_labels()
        if len(handles) > 1:  # more than one labelled curve: a legend
            assert ax.get_legend() is not None


def legend_texts(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


# ------------------------------------------------------------------ Bode
def test_bode_model_channels_and_data(model):
    fig = mp.bode_plot(model, ["z_ddot"], ["zg_r", "zg_f"], W)
    assert isinstance(fig, matplotlib.figure.Figure)
    assert len(fig.axes) == 4  # (magnitude, phase) x two inputs
    mag_r, mag_f, ph_r, ph_f = fig.axes
    H, _, _ = mc.frf_array(model, W, ["z_ddot"], ["zg_r", "zg_f"])
    for ax, k in ((mag_r, 0), (mag_f, 1)):
        (line,) = ax.lines
        np.testing.assert_allclose(line.get_xdata(), W / (2 * np.pi), rtol=1e-12)
        np.testing.assert_allclose(line.get_ydata(), np.abs(H[0, k]), rtol=1e-12)
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
        assert "[(m/s^2)/m]" in ax.get_ylabel()
    for ax, k in ((ph_r, 0), (ph_f, 1)):
        np.testing.assert_allclose(ax.lines[0].get_ydata(), np.degrees(np.angle(H[0, k])),
                                   atol=1e-9)
        assert "[deg]" in ax.get_ylabel()
    assert_labelled(fig)
    assert "z_ddot" in fig.get_suptitle()


def test_bode_exact_delay_frd_and_db(model):
    frd = mc.wheelbase_frf(model, W, mc.kmh(80), outputs=["z_saddle_ddot", "F_tire_f"])
    fig = mp.bode_plot(frd, magnitude="dB", unwrap_phase=True)
    assert len(fig.axes) == 4  # two outputs x (magnitude, phase), one input "zg"
    H = frd.frdata[:, 0]
    np.testing.assert_allclose(fig.axes[0].lines[0].get_ydata(), 20 * np.log10(np.abs(H[0])),
                               rtol=1e-12)
    np.testing.assert_allclose(fig.axes[1].lines[0].get_ydata(),
                               np.degrees(np.unwrap(np.angle(H[0]))), rtol=1e-12)
    assert "[dB re 1 (m/s^2)/m]" in fig.axes[0].get_ylabel()
    assert "[dB re 1 N/m]" in fig.axes[2].get_ylabel()  # tire force over road height
    assert_labelled(fig)


def test_bode_overlay_exact_and_pade_has_legend(model):
    U = mc.kmh(80)
    exact = mc.wheelbase_frf(model, W, U, outputs=["z_ddot"])
    pade = mc.wheelbase_system(model, U, 6, outputs=["z_ddot"])
    fig = mp.bode_plot([exact, pade], "z_ddot", "zg", W, labels=["exact", "Pade 6"],
                       phase=False)
    (ax,) = fig.axes
    assert len(ax.lines) == 2 and legend_texts(ax) == ["exact", "Pade 6"]
    ref = np.abs(control.frequency_response(pade, W).frdata[0, 0])
    np.testing.assert_allclose(ax.lines[1].get_ydata(), ref, rtol=1e-9)


def test_bode_bad_input(model):
    with pytest.raises(ValueError, match="unknown output"):
        mp.bode_plot(model, ["nope"], ["zg_f"], W)
    with pytest.raises(ValueError, match="unknown input"):
        mp.bode_plot(model, ["z_ddot"], ["zg"], W)
    with pytest.raises(ValueError, match="choose outputs and inputs"):
        mp.bode_plot(model)
    frd = mc.frf(model, W, ["z_ddot"], ["zg_f"])
    with pytest.raises(ValueError, match="unknown output"):
        mp.bode_plot(frd, "z_wf_ddot")
    with pytest.raises(ValueError, match="own frequencies"):
        mp.bode_plot(frd, omega=W)
    with pytest.raises(ValueError, match="magnitude"):
        mp.bode_plot(frd, magnitude="linear")
    with pytest.raises(ValueError, match="too many channels"):
        mp.bode_plot(model, list(model.output_names[:9]), ["zg_r", "zg_f"], W)
    with pytest.raises(TypeError, match="either omega"):
        mp.bode_plot(model, "z_ddot", "zg_f", W, freq_range_hz=(1, 10))
    with pytest.raises(ValueError, match="freq_range_hz"):
        mp.bode_plot(model, "z_ddot", "zg_f", freq_range_hz=(10, 1))
    with pytest.raises(TypeError, match="MotorcycleModel"):
        mp.bode_plot(np.ones(3))


def test_draws_into_given_figure_only_when_empty(model):
    fig = plt.figure()
    out = mp.bode_plot(model, "z_ddot", "zg_f", W, fig=fig)
    assert out is fig and len(fig.axes) == 2
    with pytest.raises(ValueError, match="empty"):
        mp.bode_plot(model, "z_ddot", "zg_f", W, fig=fig)


# ------------------------------------------------------------------ Fig 2
def test_fig2_lines_equal_exact_wheelbase_frf(model):
    U = mc.kmh(80)
    fig = mp.fig2_plot(model, U, W, pade_order=6)
    (ax,) = fig.axes
    exact, front, nodelay, pade = ax.lines
    f = W / (2 * np.pi)
    H = mc.wheelbase_frf(model, W, U, outputs=["z_saddle_ddot"]).frdata[0, 0]
    Hs, _, _ = mc.frf_array(model, W, ["z_saddle_ddot"], ["zg_r", "zg_f"])
    np.testing.assert_allclose(exact.get_xdata(), f, rtol=1e-12)
    np.testing.assert_allclose(exact.get_ydata(), np.abs(H), rtol=1e-12)
    np.testing.assert_allclose(front.get_ydata(), np.abs(Hs[0, 1]), rtol=1e-12)
    np.testing.assert_allclose(nodelay.get_ydata(), np.abs(Hs[0, 0] + Hs[0, 1]), rtol=1e-12)
    assert pade.get_linestyle() == "--"
    # Order 6 is accurate at low frequency: within 1 % of the exact delay below 5 Hz.
    low = f < 5
    np.testing.assert_allclose(pade.get_ydata()[low], np.abs(H)[low], rtol=1e-2)
    texts = legend_texts(ax)
    assert len(texts) == 4 and "exact" in texts[0] and "front" in texts[1]
    assert "H_f + H_r" in texts[2] and "Pade" in texts[3]
    assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
    assert "[(m/s^2)/m]" in ax.get_ylabel() and "[Hz]" in ax.get_xlabel()
    assert "wheelbase" in fig.get_suptitle() and "80 km/h" in fig.get_suptitle()
    # The saddle's position is stated (x_saddle = 0: the centre of gravity); no panel
    # title repeats the channel name of the figure title.
    assert "x_saddle = 0 m, i.e. at the centre of gravity" in fig.get_suptitle()
    assert ax.get_title() == ""
    assert_labelled(fig)
    moved = mc.build_model(model.params.replace(x_saddle=-0.2))
    assert "0.2 m behind the centre of gravity" in mp.fig2_plot(moved, U, W).get_suptitle()


def test_fig2_variants_and_default_band(model):
    fig = mp.fig2_plot(model, mc.kmh(50), without="front", phase=True, n_points=50)
    mag, ph = fig.axes
    assert len(mag.lines) == 2 and len(ph.lines) == 2
    f = mag.lines[0].get_xdata()
    assert f[0] == pytest.approx(0.5) and f[-1] == pytest.approx(100.0) and f.size == 50
    assert len(mp.fig2_plot(model, 20.0, W, without="none").axes[0].lines) == 1
    with pytest.raises(ValueError, match="without"):
        mp.fig2_plot(model, 20.0, W, without="rear")
    with pytest.raises(ValueError, match="speed"):
        mp.fig2_plot(model, -1.0, W)


# ------------------------------------------------------------ pole-zero map
def test_pole_zero_map(model):
    fig = mp.pole_zero_plot(model, "z_saddle_ddot", "zg_f")
    s_plane, damping = fig.axes
    pole_line = next(ln for ln in s_plane.lines if ln.get_marker() == "x")
    zero_line = next(ln for ln in s_plane.lines if ln.get_marker() == "o")
    poles = control.poles(model.state_space())
    assert len(pole_line.get_xdata()) == 20
    np.testing.assert_allclose(np.sort_complex(pole_line.get_xdata() + 1j * pole_line.get_ydata()),
                               np.sort_complex(poles), atol=1e-9)
    # The ground input cannot reach the two uncoupled torsional blocks
    # (model.modal_blocks): their 8 modes appear as decoupling zeros, which
    # the plot leaves out; the rest are the transmission zeros.
    siso = model.state_space(["z_saddle_ddot"])[:, mc.INPUTS.index("zg_f")]
    all_zeros = control.zeros(siso)
    torsional = np.concatenate([b[1] for b in model.modal_blocks if len(b[0]) == 2])
    assert torsional.size == 8
    assert len(zero_line.get_xdata()) == all_zeros.size - 8
    drawn = zero_line.get_xdata() + 1j * zero_line.get_ydata()
    for lam in torsional:
        assert np.min(np.abs(drawn - lam)) > 1e-3 * abs(lam)
    assert "8 pole-cancelling omitted" in legend_texts(s_plane)[1]
    assert "[1/s]" in s_plane.get_xlabel() and "[rad/s]" in s_plane.get_ylabel()
    assert "[Hz]" in damping.get_xlabel() and "[-]" in damping.get_ylabel()
    assert_labelled(fig)


def test_pole_zero_statespace_and_options(model):
    sys = model.state_space(["z_ddot", "z_wf_ddot"])
    fig = mp.pole_zero_plot(sys, "z_wf_ddot", "zg_f", cancel_rtol=None, damping_panel=False)
    (ax,) = fig.axes
    zero_line = next(ln for ln in ax.lines if ln.get_marker() == "o")
    assert len(zero_line.get_xdata()) == control.zeros(sys[1, 1]).size
    assert len(mp.pole_zero_plot(sys).axes[0].lines) == 3  # two reference lines, the poles
    with pytest.raises(ValueError, match="both output and input"):
        mp.pole_zero_plot(sys, "z_ddot")
    with pytest.raises(ValueError, match="unknown output"):
        mp.pole_zero_plot(model, "nope", "zg_f")
    with pytest.raises(ValueError, match="unknown input"):
        mp.pole_zero_plot(model, "z_ddot", "zg")
    with pytest.raises(TypeError):
        mp.pole_zero_plot(mc.frf(model, W, ["z_ddot"], ["zg_f"]))


# ------------------------------------------------------------ time responses
@pytest.fixture(scope="module")
def fig6_responses(model):
    t = np.arange(0.0, 0.3, 1e-3)
    res, labels, panels = [], [], []
    for v in PAPER_SPEEDS_KMH:
        for case in nonuniformity_cases()[:2]:  # Fig 6: imbalance 100 and 200 g
            res.append(mc.simulate(model, case.excitations, mc.kmh(v), t,
                                   outputs=["z_ddot", "z_wf_ddot"]))
            labels.append(case.label)
            panels.append(f"U = {v:g} km/h")
    return res, labels, panels


def test_time_response_panels_per_speed(fig6_responses):
    res, labels, panels = fig6_responses
    fig = mp.time_response_plot(res, labels=labels, panels=panels, title="Fig 6")
    assert len(fig.axes) == 3
    assert [ax.get_title() for ax in fig.axes] == ["U = 50 km/h", "U = 80 km/h", "U = 120 km/h"]
    for k, ax in enumerate(fig.axes):
        assert len(ax.lines) == 2
        assert legend_texts(ax) == ["m_imb 100 g", "m_imb 200 g"]
        for j, line in enumerate(ax.lines):
            r = res[2 * k + j]
            np.testing.assert_array_equal(line.get_xdata(), r.time)
            np.testing.assert_array_equal(line.get_ydata(), r.outputs[0])
        assert ax.get_ylabel() == "z_ddot [m/s^2]"
    # One shared time axis: labelled under the bottom panel only.
    assert [ax.get_xlabel() for ax in fig.axes] == ["", "", "time [s]"]
    assert fig.get_suptitle() == "Fig 6"
    assert_labelled(fig)


def test_time_response_overlay_window_and_errors(fig6_responses):
    res, labels, _ = fig6_responses
    fig = mp.time_response_plot(res[:2], "z_wf_ddot", labels=labels[:2], time_range=(0.1, 0.2))
    (ax,) = fig.axes
    t = res[0].time
    sel = (t >= 0.1) & (t <= 0.2)
    np.testing.assert_array_equal(ax.lines[1].get_ydata(), res[1].outputs[1][sel])
    assert "z_wf_ddot" in fig.get_suptitle()
    single = mp.time_response_plot(res[0])
    assert len(single.axes[0].lines) == 1 and single.axes[0].get_legend() is None
    with pytest.raises(ValueError, match="unknown output"):
        mp.time_response_plot(res[0], "mu_ddot")
    with pytest.raises(ValueError, match="labels"):
        mp.time_response_plot(res[:2], labels=["one"])
    with pytest.raises(ValueError, match="panels"):
        mp.time_response_plot(res[:2], panels=["a"])
    with pytest.raises(ValueError, match="no sample"):
        mp.time_response_plot(res[0], time_range=(5.0, 6.0))
    with pytest.raises(TypeError, match="TimeResponseData"):
        mp.time_response_plot([np.zeros(3)])


# ------------------------------------------------------------------ Fig 11b
def test_fig11b_stems_equal_steady_state_amplitudes(model):
    outs = ["z_susp_f_ddot", "z_wf_ddot"]
    ss = {k: mc.steady_state(model, ex, mc.kmh(80), outputs=outs)
          for k, ex in fig11_cases().items()}
    fig = mp.fig11b_plot(ss)
    assert len(fig.axes) == 2
    # Eccentricity and imbalance are once per revolution: one line at U/(2 pi R_f).
    f1 = mc.kmh(80) / (2 * np.pi * model.params.R_f)
    words = {"z_susp_f_ddot": "front suspension acceleration [m/s^2]",
             "z_wf_ddot": "front wheel acceleration [m/s^2]"}
    for ax, o in zip(fig.axes, outs):
        assert len(ax.containers) == len(ss)
        offsets = []
        for cont, r in zip(ax.containers, ss.values()):
            # the three cases share the line: drawn side by side, centred on it
            offsets.append(cont.offset_hz)
            np.testing.assert_allclose(cont.markerline.get_xdata() - cont.offset_hz,
                                       r.frequencies_hz)
            np.testing.assert_allclose(cont.markerline.get_ydata(), np.abs(r[o]))
        assert len(set(offsets)) == len(ss) and sum(offsets) == pytest.approx(0.0, abs=1e-12)
        assert min(np.diff(sorted(offsets))) > 0.005 * ax.get_xlim()[1]  # visibly apart
        assert legend_texts(ax) == list(ss)
        assert ax.get_ylabel().replace("\n", " ") == words[o]  # words with the unit
        # axis tightened around the line (twice its frequency), not 0-50 Hz
        assert ax.get_xlim() == pytest.approx((0.0, 2 * f1))
    assert "side by side" in fig.axes[1].get_xlabel() and "[Hz]" in fig.axes[1].get_xlabel()
    assert fig.axes[0].get_xlabel() == ""
    assert "Fig 11b" in fig.get_suptitle() and "80 km/h" in fig.get_suptitle()
    assert_labelled(fig)
    # one case at its exact frequency when nothing coincides
    single = mp.fig11b_plot({"2 mm": ss["2 mm"]})
    np.testing.assert_allclose(single.axes[0].containers[0].markerline.get_xdata(), [f1])


def test_line_spectrum_plot_lists_and_errors(model):
    oor = nonuniformity_cases()[5].excitations  # a = 1.01 R: lines at 0 and 2, 4, ... x spin
    r = mc.steady_state(model, oor, mc.kmh(80), outputs=["z_ddot", "defl_f"])
    fig = mp.line_spectrum_plot([r], ["z_ddot", "defl_f"], labels=["a_f 1.01 R_f"])
    assert [ax.get_ylabel() for ax in fig.axes] == ["|z_ddot| [m/s^2]", "|defl_f| [m]"]
    words = mp.line_spectrum_plot(r, ["z_ddot"], ylabels=["sprung-mass acceleration"])
    assert words.axes[0].get_ylabel() == "sprung-mass acceleration [m/s^2]"
    with pytest.raises(ValueError, match="ylabels"):
        mp.line_spectrum_plot(r, ["z_ddot"], ylabels=["a", "b"])
    np.testing.assert_allclose(fig.axes[1].containers[0].markerline.get_ydata(),
                               np.abs(r["defl_f"]))
    assert fig.axes[0].get_xlim()[1] == pytest.approx(1.1 * r.frequencies_hz.max())
    with pytest.raises(ValueError, match="unknown output"):
        mp.line_spectrum_plot(r, "z_wf_ddot")
    with pytest.raises(TypeError, match="SteadyStateResponse"):
        mp.line_spectrum_plot([1.0], "z_ddot")
    with pytest.raises(TypeError, match="dict keys"):
        mp.line_spectrum_plot({"a": r}, "z_ddot", labels=["b"])


def test_pole_zero_map_puts_the_acceleration_zeros_at_the_origin(model):
    # Closed form: an acceleration per road displacement is s^2 times a
    # displacement transfer function, so it has a double zero at s = 0; the
    # map draws both exactly there and leaves them out of the damping panel.
    fig = mc.plotting.pole_zero_plot(model, "z_ddot", "zg_f")
    ax = fig.axes[0]
    zline = next(ln for ln in ax.lines if ln.get_label().startswith("zeros"))
    assert "2 at the origin" in zline.get_label()
    z = np.asarray(zline.get_xdata()) + 1j * np.asarray(zline.get_ydata())
    assert np.count_nonzero(z == 0) == 2
    damping = next(ln for ln in fig.axes[1].lines if ln.get_label() == "zeros")
    assert np.all(np.asarray(damping.get_xdata()) > 0)
