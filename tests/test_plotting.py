"""Generic plots and the pole-zero data: structure, labels with units and plotted data, not pixels.

A plot must draw exactly the numbers it was given or computed: its reference
values are the library's own results (mc.frf, mc.wheelbase_frf, mc.simulate,
mc.steady_state). The pole-zero data are checked against routes that do not
go through channel_pole_zero: closed forms of a hand-built system, the
eigenvalues of the model's uncoupled blocks, and the s^2 relation between an
acceleration channel and the displacement channel of the same point.
"""

import re

import control
import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pytest

import motocontrol as mc
from motocontrol._figures import ratio_unit
from motocontrol import plotting as mp
from motocontrol.polezero import ChannelPoleZero, channel_pole_zero

UNIT = re.compile(r"\[[^\]]+\]")  # "[Hz]", "[m/s^2]", "[(m/s^2)/m]", "[deg]", "[-]"
W = 2 * np.pi * np.logspace(np.log10(0.5), 2, 200)  # rad/s
SPEEDS_KMH = (50.0, 80.0, 120.0)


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


def assert_control_plot(cplt):
    """A ControlPlot as python-control returns it: 2-D axes, lines and legends of one shape,
    every data line drawn on its own axes."""
    assert isinstance(cplt, control.ControlPlot)
    assert isinstance(cplt.figure, matplotlib.figure.Figure)
    assert cplt.axes.ndim == 2 and cplt.lines.shape == cplt.axes.shape
    assert np.shape(cplt.legend) == cplt.axes.shape
    assert list(cplt.axes.flat) == cplt.figure.axes  # row by row
    for idx in np.ndindex(cplt.axes.shape):
        ax = cplt.axes[idx]
        assert all(line.axes is ax for line in cplt.lines[idx])
        assert cplt.legend[idx] is ax.get_legend()


def assert_labelled(cplt):
    """Every axes has a y label with a unit in brackets; the x axis is labelled with its unit
    on the bottom panel of each column, and only there when the panels share x; the figure
    has a title; more than one labelled curve gets a legend."""
    assert_control_plot(cplt)
    fig = cplt.figure
    assert fig.get_suptitle().strip()
    for ax in fig.axes:
        bottom = _bottom_of_column(ax)
        assert UNIT.search(bottom.get_xlabel()), bottom.get_xlabel()
        if bottom is not ax:
            assert ax.get_xlabel() == "", ax.get_xlabel()
        assert UNIT.search(ax.get_ylabel()), ax.get_ylabel()
        handles, _ = ax.get_legend_handles_labels()
        if len(handles) > 1:
            assert ax.get_legend() is not None


def legend_texts(ax):
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_no_python_control_name_is_shadowed():
    for name in mp.__all__:
        assert not hasattr(control, name), name
    for name in ("channel_pole_zero", "ChannelPoleZero"):
        assert not hasattr(control, name), name


# ------------------------------------------------------------------ FRF
def test_frf_plot_model_channels_and_data(model):
    cplt = mp.frf_plot(model, ["z_ddot"], ["zg_r", "zg_f"], W)
    assert cplt.axes.shape == (2, 2)  # (magnitude, phase) rows x two inputs
    (mag_r, mag_f), (ph_r, ph_f) = cplt.axes
    H, _, _ = mc.frf_array(model, W, ["z_ddot"], ["zg_r", "zg_f"])
    for ax, k in ((mag_r, 0), (mag_f, 1)):
        (line,) = cplt.lines[0, k]
        assert list(ax.lines) == [line]
        np.testing.assert_allclose(line.get_xdata(), W / (2 * np.pi), rtol=1e-12)
        np.testing.assert_allclose(line.get_ydata(), np.abs(H[0, k]), rtol=1e-12)
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
        assert ax.get_ylabel() == f"|z_ddot/{('zg_r', 'zg_f')[k]}| [(m/s^2)/m]"
    for ax, k in ((ph_r, 0), (ph_f, 1)):
        np.testing.assert_allclose(cplt.lines[1, k][0].get_ydata(),
                                   np.degrees(np.angle(H[0, k])), atol=1e-9)
        assert "[deg]" in ax.get_ylabel()
    assert_labelled(cplt)
    assert "z_ddot" in cplt.figure.get_suptitle()


def test_frf_plot_units_come_from_the_signal_table(model):
    cplt = mp.frf_plot(model, ["mu_ddot", "F_tire_f"], ["u_f", "T_tf"], W, phase=False)
    ylabels = [ax.get_ylabel() for ax in cplt.axes.flat]
    for (o, i), lab in zip([(o, i) for o in ("mu_ddot", "F_tire_f") for i in ("u_f", "T_tf")],
                           ylabels):
        assert lab == f"|{o}/{i}| [{ratio_unit(mc.SIGNALS[o].unit, mc.SIGNALS[i].unit)}]"
    assert ylabels[0] == "|mu_ddot/u_f| [(rad/s^2)/N]"
    assert ylabels[3] == "|F_tire_f/T_tf| [N/(N m)]"


def test_frf_plot_exact_delay_frd_and_db(model):
    frd = mc.wheelbase_frf(model, mc.kmh(80), W, outputs=["z_saddle_ddot", "F_tire_f"])
    cplt = mp.frf_plot(frd, magnitude="dB", unwrap_phase=True)
    assert cplt.axes.shape == (4, 1)  # two outputs x (magnitude, phase), one input "zg"
    H = frd.frdata[:, 0]
    np.testing.assert_allclose(cplt.lines[0, 0][0].get_ydata(), 20 * np.log10(np.abs(H[0])),
                               rtol=1e-12)
    np.testing.assert_allclose(cplt.lines[1, 0][0].get_ydata(),
                               np.degrees(np.unwrap(np.angle(H[0]))), rtol=1e-12)
    assert "[dB re 1 (m/s^2)/m]" in cplt.axes[0, 0].get_ylabel()
    assert "[dB re 1 N/m]" in cplt.axes[2, 0].get_ylabel()  # tire force over road height
    assert_labelled(cplt)


def test_frf_plot_overlay_exact_and_pade_has_legend(model):
    U = mc.kmh(80)
    exact = mc.wheelbase_frf(model, U, W, outputs=["z_ddot"])
    pade = mc.wheelbase_system(model, U, 6, outputs=["z_ddot"])
    cplt = mp.frf_plot([exact, pade], "z_ddot", "zg", W, labels=["exact", "Pade 6"],
                       phase=False)
    assert cplt.axes.shape == (1, 1)
    ax = cplt.axes[0, 0]
    assert len(cplt.lines[0, 0]) == 2 and legend_texts(ax) == ["exact", "Pade 6"]
    ref = np.abs(control.frequency_response(pade, W).frdata[0, 0])
    np.testing.assert_allclose(cplt.lines[0, 0][1].get_ydata(), ref, rtol=1e-9)
    assert cplt.legend[0, 0] is ax.get_legend()
    assert_labelled(cplt)


def test_frf_plot_of_own_signal_takes_the_given_unit(model):
    sys = control.ss(model.state_space(["z_ddot"])[:, 1], outputs=["acc"], inputs=["road"])
    cplt = mp.frf_plot(sys, omega=W, phase=False)
    assert cplt.axes[0, 0].get_ylabel() == "|acc/road| [?/?]"
    cplt = mp.frf_plot(sys, omega=W, phase=False, units={"acc": "m/s^2", "road": "m"})
    assert cplt.axes[0, 0].get_ylabel() == "|acc/road| [(m/s^2)/m]"


def test_frf_plot_bad_input(model):
    with pytest.raises(ValueError, match="unknown output"):
        mp.frf_plot(model, ["nope"], ["zg_f"], W)
    with pytest.raises(ValueError, match="unknown input"):
        mp.frf_plot(model, ["z_ddot"], ["zg"], W)
    with pytest.raises(ValueError, match="choose outputs and inputs"):
        mp.frf_plot(model)
    frd = mc.frf(model, W, ["z_ddot"], ["zg_f"])
    with pytest.raises(ValueError, match="unknown output"):
        mp.frf_plot(frd, "z_wf_ddot")
    with pytest.raises(ValueError, match="own frequencies"):
        mp.frf_plot(frd, omega=W)
    with pytest.raises(ValueError, match="magnitude"):
        mp.frf_plot(frd, magnitude="linear")
    with pytest.raises(ValueError, match="too many channels"):
        mp.frf_plot(model, list(model.output_names[:9]), ["zg_r", "zg_f"], W)
    with pytest.raises(TypeError, match="either omega"):
        mp.frf_plot(model, "z_ddot", "zg_f", W, freq_range_hz=(1, 10))
    with pytest.raises(ValueError, match="freq_range_hz"):
        mp.frf_plot(model, "z_ddot", "zg_f", freq_range_hz=(10, 1))
    with pytest.raises(TypeError, match="MotorcycleModel"):
        mp.frf_plot(np.ones(3))


def test_frf_plot_default_band(model):
    cplt = mp.frf_plot(model, "z_ddot", "zg_f", n_points=50)
    f = cplt.lines[0, 0][0].get_xdata()
    assert f.size == 50
    assert f[0] == pytest.approx(mp.DEFAULT_FREQ_RANGE_HZ[0], rel=1e-12)
    assert f[-1] == pytest.approx(mp.DEFAULT_FREQ_RANGE_HZ[1], rel=1e-12)


def test_draws_into_given_figure_only_when_empty(model):
    fig = plt.figure()
    out = mp.frf_plot(model, "z_ddot", "zg_f", W, fig=fig)
    assert out.figure is fig and len(fig.axes) == 2
    with pytest.raises(ValueError, match="empty"):
        mp.frf_plot(model, "z_ddot", "zg_f", W, fig=fig)
    with pytest.raises(TypeError, match="Figure"):
        mp.frf_plot(model, "z_ddot", "zg_f", W, fig="figure")


# ------------------------------------------------------------ time responses
@pytest.fixture(scope="module")
def imbalance_responses(model):
    """Front mass imbalance 100 and 200 g at three speeds (as the paper's Fig 6)."""
    t = np.arange(0.0, 0.3, 1e-3)
    res, labels, panels = [], [], []
    for v in SPEEDS_KMH:
        for grams in (100, 200):
            res.append(mc.simulate(model, [mc.MassImbalance(grams / 1000, "front")], mc.kmh(v),
                                   t, outputs=["z_ddot", "z_wf_ddot"]))
            labels.append(f"m_imb {grams} g")
            panels.append(f"U = {v:g} km/h")
    return res, labels, panels


def test_time_overlay_panels_per_speed(imbalance_responses):
    res, labels, panels = imbalance_responses
    cplt = mp.time_overlay_plot(res, labels=labels, panels=panels, title="imbalance")
    assert cplt.axes.shape == (3, 1)
    assert [ax.get_title() for ax in cplt.axes[:, 0]] == ["U = 50 km/h", "U = 80 km/h",
                                                          "U = 120 km/h"]
    for k, ax in enumerate(cplt.axes[:, 0]):
        assert len(cplt.lines[k, 0]) == 2 and list(ax.lines) == cplt.lines[k, 0]
        assert legend_texts(ax) == ["m_imb 100 g", "m_imb 200 g"]
        for j, line in enumerate(cplt.lines[k, 0]):
            r = res[2 * k + j]
            np.testing.assert_array_equal(line.get_xdata(), r.time)
            np.testing.assert_array_equal(line.get_ydata(), r.outputs[0])
        assert ax.get_ylabel() == "z_ddot [m/s^2]"
    # One shared time axis: labelled under the bottom panel only.
    assert [ax.get_xlabel() for ax in cplt.axes[:, 0]] == ["", "", "time [s]"]
    assert cplt.figure.get_suptitle() == "imbalance"
    assert_labelled(cplt)


def test_time_overlay_window_and_errors(imbalance_responses):
    res, labels, _ = imbalance_responses
    cplt = mp.time_overlay_plot(res[:2], "z_wf_ddot", labels=labels[:2], time_range=(0.1, 0.2))
    assert cplt.axes.shape == (1, 1)
    t = res[0].time
    sel = (t >= 0.1) & (t <= 0.2)
    np.testing.assert_array_equal(cplt.lines[0, 0][1].get_ydata(), res[1].outputs[1][sel])
    assert "z_wf_ddot" in cplt.figure.get_suptitle()
    single = mp.time_overlay_plot(res[0])
    assert len(single.lines[0, 0]) == 1 and single.legend[0, 0] is None
    with pytest.raises(ValueError, match="unknown output"):
        mp.time_overlay_plot(res[0], "mu_ddot")
    with pytest.raises(ValueError, match="labels"):
        mp.time_overlay_plot(res[:2], labels=["one"])
    with pytest.raises(ValueError, match="panels"):
        mp.time_overlay_plot(res[:2], panels=["a"])
    with pytest.raises(ValueError, match="no sample"):
        mp.time_overlay_plot(res[0], time_range=(5.0, 6.0))
    with pytest.raises(TypeError, match="TimeResponseData"):
        mp.time_overlay_plot([np.zeros(3)])


# ------------------------------------------------------------ line spectra
@pytest.fixture(scope="module")
def front_cases(model):
    """A 2 mm front eccentricity with and without a 180 g imbalance, and the imbalance alone,
    at 80 km/h: all three once per wheel revolution, so their lines coincide."""
    ecc, imb = mc.Eccentricity(0.002, "front"), mc.MassImbalance(0.18, "front")
    cases = {"2 mm": [ecc], "2 mm + 180 g": [ecc, imb], "180 g": [imb]}
    outs = ["z_susp_f_ddot", "z_wf_ddot"]
    return {k: mc.steady_state(model, ex, mc.kmh(80), outputs=outs) for k, ex in cases.items()}


def test_line_spectrum_stems_side_by_side_equal_steady_state(model, front_cases):
    ss = front_cases
    outs = ["z_susp_f_ddot", "z_wf_ddot"]
    f1 = mc.kmh(80) / (2 * np.pi * model.params.R_f)  # the wheel spin [Hz]
    cplt = mp.line_spectrum_plot(ss, outs, freq_max_hz=2 * f1,
                                 ylabels=["front suspension acceleration",
                                          "front wheel acceleration"])
    assert cplt.axes.shape == (2, 1)
    words = {"z_susp_f_ddot": "front suspension acceleration [m/s^2]",
             "z_wf_ddot": "front wheel acceleration [m/s^2]"}
    for k, (ax, o) in enumerate(zip(cplt.axes[:, 0], outs)):
        assert len(ax.containers) == len(ss)
        assert cplt.lines[k, 0] == [c.markerline for c in ax.containers]
        offsets = []
        for cont, r in zip(ax.containers, ss.values()):
            offsets.append(cont.offset_hz)
            np.testing.assert_allclose(cont.markerline.get_xdata() - cont.offset_hz,
                                       r.frequencies_hz, rtol=1e-12)
            np.testing.assert_allclose(cont.markerline.get_ydata(), np.abs(r[o]), rtol=1e-12)
        np.testing.assert_allclose(ss["2 mm"].frequencies_hz, [f1], rtol=1e-12)
        # the three cases share the line: drawn apart, centred on it
        assert len(set(offsets)) == len(ss) and sum(offsets) == pytest.approx(0.0, abs=1e-12)
        assert min(np.diff(sorted(offsets))) > 0.005 * ax.get_xlim()[1]
        assert legend_texts(ax) == list(ss)
        assert ax.get_ylabel() == words[o]
        assert ax.get_xlim() == pytest.approx((0.0, 2 * f1))
    assert "side by side" in cplt.axes[1, 0].get_xlabel()
    assert cplt.axes[0, 0].get_xlabel() == ""
    assert_labelled(cplt)
    single = mp.line_spectrum_plot({"2 mm": ss["2 mm"]}, outs)  # nothing coincides: exact
    np.testing.assert_allclose(single.lines[0, 0][0].get_xdata(), [f1], rtol=1e-12)
    assert single.axes[0, 0].get_xlim()[1] == pytest.approx(1.1 * f1)


def test_line_spectrum_plot_lists_and_errors(model):
    R = model.params.R_f
    oor = mc.OutOfRoundness(1.01 * R, R, "front")  # lines at 0 and 2, 4, ... x spin
    r = mc.steady_state(model, oor, mc.kmh(80), outputs=["z_ddot", "defl_f"])
    cplt = mp.line_spectrum_plot([r], ["z_ddot", "defl_f"], labels=["a_f 1.01 R_f"])
    assert [ax.get_ylabel() for ax in cplt.axes[:, 0]] == ["|z_ddot| [m/s^2]", "|defl_f| [m]"]
    np.testing.assert_allclose(cplt.lines[1, 0][0].get_ydata(), np.abs(r["defl_f"]),
                               rtol=1e-12)
    assert cplt.axes[0, 0].get_xlim()[1] == pytest.approx(1.1 * r.frequencies_hz.max())
    assert_labelled(cplt)
    with pytest.raises(ValueError, match="ylabels"):
        mp.line_spectrum_plot(r, ["z_ddot"], ylabels=["a", "b"])
    with pytest.raises(ValueError, match="unknown output"):
        mp.line_spectrum_plot(r, "z_wf_ddot")
    with pytest.raises(ValueError, match="freq_max_hz"):
        mp.line_spectrum_plot(r, "z_ddot", freq_max_hz=0.0)
    with pytest.raises(TypeError, match="SteadyStateResponse"):
        mp.line_spectrum_plot([1.0], "z_ddot")
    with pytest.raises(TypeError, match="dict keys"):
        mp.line_spectrum_plot({"a": r}, "z_ddot", labels=["b"])


# ------------------------------------------------------- pole-zero data (core)
def _mass_spring(m=2.0, c=6.0, k=800.0, T=0.05, a=3.0):
    """A mass on a spring and damper, force input F [N], and a decoupled first-order state
    x3' = -a x3 that F cannot reach but every output sees.

    Outputs: y = x + T v (H = (1 + T s)/(m s^2 + c s + k): one zero at -1/T) and the
    acceleration a = (F - k x - c v)/m (H = s^2/(m s^2 + c s + k): two zeros at 0).
    The decoupled state adds the pole -a and, in every channel, the decoupling zero -a."""
    A = np.array([[0.0, 1.0, 0.0], [-k / m, -c / m, 0.0], [0.0, 0.0, -a]])
    B = np.array([[0.0], [1.0 / m], [0.0]])
    C = np.array([[1.0, T, 1.0], [-k / m, -c / m, 1.0]])
    D = np.array([[0.0], [1.0 / m]])
    poles = np.roots([m, c, k])
    return control.ss(A, B, C, D, inputs=["F"], outputs=["y", "acc"], name="msd"), poles


def test_channel_pole_zero_closed_form_of_a_mass_spring():
    sys, poles = _mass_spring()
    pz = channel_pole_zero(sys, "y", "F")
    assert isinstance(pz, ChannelPoleZero) and pz.channel == "y/F" and pz.nstates == 3
    # poles: the roots of m s^2 + c s + k and -a (eigenvalues: round-off of the 2 x 2 block)
    np.testing.assert_allclose(np.sort_complex(pz.poles),
                               np.sort_complex(np.append(poles, -3.0)), rtol=1e-12)
    # the zero of 1 + T s at -1/T = -20 1/s; the decoupling zero -a cancelled
    np.testing.assert_allclose(pz.zeros, [-20.0], rtol=1e-9)
    np.testing.assert_allclose(pz.cancelled, [-3.0], rtol=1e-9)
    assert pz.n_cancelled == 1 and pz.n_origin == 0
    acc = channel_pole_zero(sys, "acc", "F")
    assert acc.n_origin == 2 and np.all(acc.zeros == 0)  # s^2: both exactly at the origin
    np.testing.assert_allclose(acc.cancelled, [-3.0], rtol=1e-9)
    kept_all = channel_pole_zero(sys, "y", "F", rtol=None)  # every invariant zero
    np.testing.assert_allclose(np.sort_complex(kept_all.zeros), [-20.0, -3.0], rtol=1e-9)
    assert kept_all.n_cancelled == 0 and kept_all.rtol is None


def test_channel_pole_zero_of_the_model_cancels_the_torsional_modes(model):
    pz = channel_pole_zero(model, "z_saddle_ddot", "zg_f")
    # Poles: the eigenvalues of the model's uncoupled blocks, computed block by block.
    blocks = np.concatenate([b[1] for b in model.modal_blocks])
    assert pz.poles.size == 20 == blocks.size
    for lam in blocks:
        assert np.min(np.abs(pz.poles - lam)) <= 1e-9 * abs(lam)
    # The ground input cannot reach the two torsional blocks: their 8 modes (eigenvalues
    # of those blocks alone) are the cancelled zeros, within the cancellation tolerance.
    torsional = np.concatenate([b[1] for b in model.modal_blocks if len(b[0]) == 2])
    assert torsional.size == 8 and pz.n_cancelled == 8
    for lam in torsional:
        assert np.min(np.abs(pz.cancelled - lam)) <= pz.rtol * abs(lam)
        assert np.min(np.abs(pz.zeros - lam)) > 1e-3 * abs(lam)
    # Kept and cancelled together are every invariant zero of the channel, built here
    # with control.ss from the model's matrices.
    full = model.state_space(["z_saddle_ddot"])
    j = mc.INPUTS.index("zg_f")
    siso = control.ss(full.A, full.B[:, [j]], full.C, full.D[:, [j]])
    ref = np.asarray(control.zeros(siso))
    got = np.concatenate([pz.zeros, pz.cancelled])
    assert got.size == ref.size == 19
    origin = 1e-7 * np.max(np.abs(pz.poles))  # the origin's reach (origin_rtol default)
    for z in ref:  # a zero at 0 within that reach, the others within round-off of the solver
        assert np.min(np.abs(got - z)) <= (origin if abs(z) < origin else 1e-9 * abs(z))
    assert pz.n_origin == np.count_nonzero(np.abs(ref) < origin) == 2


@pytest.mark.parametrize("point", ["z", "z_wf"])
def test_acceleration_zeros_are_the_displacement_zeros_and_two_at_the_origin(model, point):
    # Closed form: the acceleration of a point per road displacement is s^2 times its
    # displacement response, so it has the displacement channel's zeros and s = 0 twice.
    acc = channel_pole_zero(model, f"{point}_ddot", "zg_f")
    disp = channel_pole_zero(model, point, "zg_f")
    assert acc.n_origin == 2 and disp.n_origin == 0
    rest = acc.zeros[acc.zeros != 0]
    assert rest.size == disp.zeros.size
    for z in disp.zeros:  # eigen-solver round-off, relative to the zero
        assert np.min(np.abs(rest - z)) <= 1e-8 * abs(z)


def test_channel_pole_zero_to_pandas(model):
    pz = channel_pole_zero(model, "z_ddot", "zg_f")
    df = pz.to_pandas()
    assert list(df.columns) == ["kind", "real_1_s", "imag_rad_s", "frequency_hz",
                                "damping_ratio"]
    assert df["kind"].value_counts().to_dict() == {"pole": 20, "zero": 11, "cancelled zero": 8}
    poles = df[df["kind"] == "pole"]
    np.testing.assert_allclose(poles["frequency_hz"], np.abs(pz.poles) / (2 * np.pi),
                               rtol=1e-12)
    np.testing.assert_allclose(poles["damping_ratio"], -pz.poles.real / np.abs(pz.poles),
                               rtol=1e-12, atol=1e-15)
    origin = df[(df["kind"] == "zero") & (df["frequency_hz"] == 0)]
    assert len(origin) == 2 and origin["damping_ratio"].isna().all()


def test_channel_pole_zero_poles_only_and_errors(model):
    sys = model.state_space(["z_ddot", "z_wf_ddot"])
    only = channel_pole_zero(sys)
    assert only.channel is None and only.zeros.size == 0 and only.poles.size == 20
    with pytest.raises(ValueError, match="read-only"):
        only.poles[0] = 0
    with pytest.raises(ValueError, match="both output and input"):
        channel_pole_zero(sys, "z_ddot")
    with pytest.raises(ValueError, match="unknown output"):
        channel_pole_zero(model, "nope", "zg_f")
    with pytest.raises(ValueError, match="unknown input"):
        channel_pole_zero(model, "z_ddot", "zg")
    with pytest.raises(ValueError, match="unknown input"):
        channel_pole_zero(sys, "z_ddot", "zg")
    with pytest.raises(ValueError, match="rtol"):
        channel_pole_zero(sys, "z_ddot", "zg_f", rtol=-1.0)
    with pytest.raises(TypeError, match="StateSpace"):
        channel_pole_zero(mc.frf(model, W, ["z_ddot"], ["zg_f"]))


# ------------------------------------------------------------ pole-zero chart
def test_pole_zero_chart_draws_the_data(model):
    pz = channel_pole_zero(model, "z_ddot", "zg_f")
    cplt = pz.plot()
    assert cplt.axes.shape == (1, 2)
    s_plane, damping = cplt.axes[0]
    pole_line, zero_line = cplt.lines[0, 0]
    np.testing.assert_array_equal(pole_line.get_xdata() + 1j * pole_line.get_ydata(), pz.poles)
    np.testing.assert_array_equal(zero_line.get_xdata() + 1j * zero_line.get_ydata(), pz.zeros)
    assert pole_line.get_marker() == "x" and zero_line.get_marker() == "o"
    assert legend_texts(s_plane) == ["poles (20)", "zeros of z_ddot/zg_f (11, 2 at the "
                                                   "origin; 8 pole-cancelling omitted)"]
    # the damping panel: upper half plane, the zeros at the origin left out
    d_poles, d_zeros = cplt.lines[0, 1]
    up = pz.zeros[(pz.zeros.imag >= 0) & (pz.zeros != 0)]
    np.testing.assert_allclose(d_zeros.get_xdata(), np.abs(up) / (2 * np.pi), rtol=1e-12)
    np.testing.assert_allclose(d_zeros.get_ydata(), -up.real / np.abs(up), rtol=1e-12)
    assert np.all(d_zeros.get_xdata() > 0)
    assert d_poles.get_xdata().size == np.count_nonzero(pz.poles.imag >= 0)
    assert "[1/s]" in s_plane.get_xlabel() and "[rad/s]" in s_plane.get_ylabel()
    assert "[Hz]" in damping.get_xlabel() and "[-]" in damping.get_ylabel()
    assert "z_ddot/zg_f" in cplt.figure.get_suptitle()
    assert_labelled(cplt)


def test_pole_zero_chart_options_and_errors(model):
    sys = model.state_space(["z_ddot", "z_wf_ddot"])
    cplt = mp.pole_zero_chart(channel_pole_zero(sys), damping_panel=False, title="poles")
    assert cplt.axes.shape == (1, 1) and len(cplt.lines[0, 0]) == 1
    assert cplt.figure.get_suptitle() == "poles"
    assert_labelled(cplt)
    with pytest.raises(TypeError, match="ChannelPoleZero"):
        mp.pole_zero_chart(sys)


def test_save_figure_draws_the_same_file_once_and_refuses_bad_input(tmp_path, no_show_and_close):
    # the reference: savefig of the same figure with its layout engine in place (the PNG of
    # an identical second figure), drawn by matplotlib itself
    def figure():
        return mp.frf_plot(mc.build_model(), ["z_saddle_ddot"], ["zg_f"],
                           omega=2 * np.pi * np.geomspace(0.5, 50, 40)).figure

    plain = figure()
    plain.savefig(tmp_path / "plain.png", dpi=60)
    fig = figure()
    draws = []
    fig.canvas.mpl_connect("draw_event", lambda event: draws.append(event))
    mp.save_figure(fig, tmp_path / "once.png", dpi=60)
    assert len(draws) == 1 and fig.get_layout_engine() is None
    assert (tmp_path / "once.png").read_bytes() == (tmp_path / "plain.png").read_bytes()
    for bad in (0, -100, float("nan"), float("inf"), "100", True):
        with pytest.raises(ValueError, match=r"dpi \[dots per inch\]"):
            mp.save_figure(fig, tmp_path / "bad.png", dpi=bad)
    with pytest.raises(TypeError, match="fig must be a matplotlib Figure"):
        mp.save_figure(control.ss(-1, 1, 1, 0), tmp_path / "bad.png")
    assert not (tmp_path / "bad.png").exists()
