"""Loop diagnostics at the plant input and road norms of closed loops.

References: closed forms (the disk margin of ``k/(s (s + 1))``, the static
deflection of the ride block ``K q = e_z``), python-control's own routines
on loops built here independently (:func:`control.stability_margins`,
:func:`control.disk_margins`), and the package's other random-road path
(:func:`motocontrol.road_response`).
"""

import dataclasses
import math
import re
import types

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def sky(model):
    return cd.close_loop(model, cd.skyhook(2000.0))


@pytest.fixture(scope="module")
def sky_diag(sky):
    """``cd.loop_diagnostics(sky)``, computed once for the tests that read it (frozen)."""
    return cd.loop_diagnostics(sky)


@pytest.fixture(scope="module")
def sky_L(model):
    """The skyhook's loop transfer built independently: the plant by name, the law
    u = -c z_susp_dot written here, L = K P with python-control's series."""
    reads = ["z_susp_r_dot", "z_susp_f_dot"]
    P = model.ride_state_space(reads)[reads, ["u_r", "u_f"]]
    return control.series(P, control.ss([], [], [], 2000.0 * np.eye(2)))


@pytest.fixture(scope="module")
def sky_dense_disk(sky_L):
    """control.disk_margins of ``sky_L`` on a dense grid around its minimum (14.5 Hz),
    12-17 Hz 5 mHz apart: (disk margin, disk gain margin [dB], disk phase margin [deg])."""
    return control.disk_margins(sky_L, 2 * np.pi * np.linspace(12.0, 17.0, 1001))


def _lqg(model):
    """An LQG (LQR on the ride states + Kalman filter) from deflections and accelerations.

    Built here with control.lqr / control.lqe: a tight comfort LQR (small
    control weight) and a filter trusting its sensors, the classic fragile
    combination (Doyle, "Guaranteed margins for LQG regulators", IEEE TAC
    23(4), 1978: LQG loops have no guaranteed margins).
    """
    meas = ["defl_r", "defl_f", "z_susp_r_ddot", "z_susp_f_ddot"]
    P = model.ride_state_space(meas + ["z_saddle_ddot"])
    iu = [P.input_labels.index(u) for u in ("u_r", "u_f")]
    iw = [P.input_labels.index(u) for u in ("zg_r", "zg_f")]
    A, Bu, Bw = P.A, P.B[:, iu], P.B[:, iw]
    Cy, Dy, Ca = P.C[:4], P.D[:4][:, iu], P.C[4:5]
    Kx, _, _ = control.lqr(A, Bu, Ca.T @ Ca + 1e-2 * np.eye(12), 1e-6 * np.eye(2))
    Lk, _, _ = control.lqe(A, Bw, Cy, np.eye(2), 1e-6 * np.eye(4))
    Ac = A - Bu @ Kx - Lk @ (Cy - Dy @ Kx)
    return control.ss(Ac, Lk, -Kx, np.zeros((2, 4)), inputs=meas, outputs=["u_r", "u_f"],
                      name="lqg")


def test_disk_margin_closed_form_first_order_with_integrator():
    # L = k/(s (s + 1)): |S - 1/2|^2 = ((k + w^2)^2 + w^2)/((k - w^2)^2 + w^2) peaks
    # at w^2 = k with value 1 + 4k, so alpha = 2/sqrt(1 + 4k) at w = sqrt(k)
    # (derivative of w^2/((k - w^2)^2 + w^2) vanishes at w^2 = k).
    k = 2.0
    L = control.ss(control.tf([k], [1.0, 1.0, 0.0]))
    alpha, _, _, f_at = cd.disk_margin(L)
    assert alpha == pytest.approx(2 / math.sqrt(1 + 4 * k), rel=1e-4)
    assert f_at == pytest.approx(math.sqrt(k) / (2 * math.pi), rel=2e-2)


def test_skyhook_margins_against_an_independent_loop(sky_diag, sky_L, sky_dense_disk):
    d = sky_diag
    # independent loop: plant by name, the skyhook law u = -c z_susp_dot written here,
    # L = -K P with python-control's series/feedback and its polynomial margins
    L = sky_L
    for i, a in enumerate(("u_r", "u_f")):
        other = np.diag([0.0, 1.0] if i == 0 else [1.0, 0.0])
        Li = control.feedback(L, control.ss([], [], [], other))[i, i]
        gm, pm, sm, wpc, wgc, _ = control.stability_margins(Li)
        m = d.margin(a)
        # the grid FRD interpolation against the polynomial route: 0.05 deg, 0.1 %
        assert m.phase_margin_deg == pytest.approx(pm, abs=0.05)
        assert m.gain_crossover_hz == pytest.approx(wgc / (2 * np.pi), rel=1e-3)
        assert m.stability_margin == pytest.approx(sm, rel=2e-3)
    # the figures of the independent loop above (control.stability_margins):
    # phase margins 106.5 / 99.7 deg; the disk margin 1.515 (control.disk_margins)
    assert d.margin("u_r").phase_margin_deg == pytest.approx(106.5, abs=0.05)
    assert d.margin("u_f").phase_margin_deg == pytest.approx(99.7, abs=0.05)
    # python-control's disk margin on a dense grid around its minimum (14.5 Hz)
    dense = sky_dense_disk[0]
    assert d.disk_margin == pytest.approx(dense, rel=1e-4)
    assert d.disk_margin == pytest.approx(1.515, abs=5e-4)
    # a static gain: stable by itself; reads only velocities: no static force
    assert d.controller_stable and d.controller_poles.size == 0
    assert d.compliance_ratio == pytest.approx(1.0, rel=1e-9)
    assert d.sensitivity_peak >= 1.0 and 0 < d.complementary_peak
    df = d.to_pandas()
    assert df.loc[0, "disk_margin"] == d.disk_margin and "phase_margin_deg_u_f" in df
    assert "disk margin" in d.table()


def _siso_response(sys, s):
    """A SISO state-space system at the points ``s``, by numpy's eigendecomposition of A.

    H(s) = C V diag(1/(s - lambda)) V^-1 B + D: one product for the whole grid
    (python-control evaluates point by point). Its relative round-off is about
    cond(V) times the machine epsilon, so cond(V) is bounded here; on the skyhook
    loops (cond(V) about 800) it agrees with python-control's evaluation to 1.3e-11
    of the peak and finds the same crossings.
    """
    A, B, C, D = (np.asarray(X, dtype=float) for X in (sys.A, sys.B, sys.C, sys.D))
    lam, V = np.linalg.eig(A)
    assert np.linalg.cond(V) < 1e8  # the modal sum then holds 8 digits or more
    r = (C @ V)[0] * np.linalg.solve(V, B)[:, 0]
    return r @ (1.0 / (s[None, :] - lam[:, None])) + D[0, 0]


def _assert_all_finite(d):
    """Every number a LoopDiagnostics carries is finite or None (never inf or NaN)."""
    for obj in (d, *d.margins):
        for f in dataclasses.fields(obj):
            v = getattr(obj, f.name)
            if isinstance(v, np.ndarray):
                assert np.all(np.isfinite(v)), f.name
            elif isinstance(v, float):
                assert math.isfinite(v), f.name
    for m in d.margins:
        assert m.gain_margin_db is None or math.isfinite(m.gain_margin_db)
    assert math.isfinite(d.compliance_ratio)
    df = d.to_pandas()
    num = df.select_dtypes("number").astype(float).to_numpy()
    assert not np.isinf(num).any()  # missing values are <NA>, not inf
    text = d.table()
    assert "inf" not in text and "nan" not in text


def test_passive_loop_has_unbounded_margins_and_finite_figures(model):
    # A zero controller: L = -K P = 0, so S = I at every frequency. No gain or phase
    # crossover (None); ||S - I/2|| = 1/2 gives the balanced disk margin alpha = 2
    # exactly, whose disk holds the whole positive real axis (gain margin None) and
    # meets the unit circle at +-2 atan(alpha/2) = +-90 deg (closed forms).
    zero = control.ss([], [], [], np.zeros((2, 2)), inputs=["z_susp_r_dot", "z_susp_f_dot"],
                      outputs=["u_r", "u_f"], name="zero")
    for loop in (cd.close_loop(model, zero), cd.passive_loop(model)):
        d = cd.loop_diagnostics(loop)
        for m in d.margins:
            assert m.gain_margin is None and m.gain_margin_db is None
            assert m.phase_margin_deg is None
            assert m.phase_crossover_hz is None and m.gain_crossover_hz is None
            assert m.stability_margin == pytest.approx(1.0, abs=1e-12)  # |1 + 0|
        assert d.disk_margin == pytest.approx(2.0, rel=1e-12)
        assert d.disk_gain_margin_db is None
        assert d.disk_phase_margin_deg == pytest.approx(90.0, abs=1e-9)
        assert d.sensitivity_peak == pytest.approx(1.0, abs=1e-12)
        assert d.complementary_peak == pytest.approx(0.0, abs=1e-12)
        _assert_all_finite(d)
        assert "none" in d.table()
        df = d.to_pandas()
        assert df["disk_gain_margin_db"].isna().all() and df["phase_margin_deg_u_r"].isna().all()
    alpha, gain_db, phase_deg, _ = cd.disk_margin(cd.loop_transfer(cd.close_loop(model, zero)))
    assert (alpha, gain_db) == (pytest.approx(2.0, rel=1e-12), None)
    assert phase_deg == pytest.approx(90.0, abs=1e-9)


def test_skyhook_disk_figures_against_python_control(sky_diag, sky_L, sky_dense_disk):
    d = sky_diag
    _assert_all_finite(d)
    # reference: a dense evaluation of the loop transfer built independently (as above).
    # Its Nyquist curve meets the negative real axis only at the loop's zeros on the
    # imaginary axis (undamped modes), where it passes through the origin: no finite gain
    # takes it to -1, so there is no gain margin (None)
    L = sky_L
    n = 20001
    w = 2 * np.pi * np.logspace(-3, 4, n)  # 0.08 % apart
    step = 10 ** (7 / (n - 1)) - 1
    for i, a in enumerate(("u_r", "u_f")):
        other = np.diag([0.0, 1.0] if i == 0 else [1.0, 0.0])
        Li = control.feedback(L, control.ss([], [], [], other))[i, i]
        H = _siso_response(Li, 1j * w)
        k = np.where((np.diff(np.sign(H.imag)) != 0) & (H.real[:-1] < 0))[0]
        z = Li.zeros()
        on_axis = np.abs(z[np.abs(z.real) < 1e-9 * np.abs(z)].imag)
        for wk in w[k]:  # each crossing within two grid steps of such a zero
            assert np.min(np.abs(on_axis - wk)) < 2 * step * wk
        assert d.margin(a).gain_margin is None and d.margin(a).phase_crossover_hz is None
    # measured values: phase margins 106.5 / 99.7 deg, disk margin 1.515
    assert d.margin("u_r").phase_margin_deg == pytest.approx(106.5, abs=0.05)
    assert d.margin("u_f").phase_margin_deg == pytest.approx(99.7, abs=0.05)
    # control.disk_margins on a dense grid around the minimum (14.5 Hz, 5 mHz apart):
    # alpha agrees to 1e-4 relative, so the disk gain margin to 20 log10 e * 4/(4 - alpha^2)
    # * d alpha = 3e-3 dB and the phase margin to (180/pi)/(1 + alpha^2/4) * d alpha
    # = 6e-3 deg
    dm, dgm, dpm = sky_dense_disk
    assert d.disk_margin == pytest.approx(dm, rel=1e-4)
    assert d.disk_margin == pytest.approx(1.515, abs=5e-4)
    assert d.disk_gain_margin_db == pytest.approx(dgm, abs=5e-3)
    assert d.disk_phase_margin_deg == pytest.approx(dpm, abs=1e-2)


def test_sampled_skyhook_loses_the_half_sample_of_the_hold(model, sky_diag):
    # A 1 kHz static skyhook on the zero-order-hold plant: the hold acts as a delay of
    # T/2 (Franklin, Powell and Workman, Digital Control of Dynamic Systems, the ZOH
    # e^{-sT/2} approximation), so each phase margin drops by 360 f_c T/2 degrees.
    # Duck-typed loop: what a sampled-data closed loop carries (model, controller, name).
    K = cd.skyhook(2000.0)
    T = 1e-3
    Kd = control.ss([], [], [], K.D, dt=T, inputs=K.input_labels, outputs=K.output_labels,
                    name="sky_1khz")
    d = cd.loop_diagnostics(types.SimpleNamespace(model=model, controller=Kd, name="sky_1khz"))
    c = sky_diag
    for a in ("u_r", "u_f"):
        mc_, md = c.margin(a), d.margin(a)
        assert md.phase_margin_deg == pytest.approx(
            mc_.phase_margin_deg - 360 * mc_.gain_crossover_hz * T / 2, abs=0.15)
    assert d.disk_margin < c.disk_margin and d.disk_margin == pytest.approx(c.disk_margin,
                                                                             rel=0.05)
    assert d.frequencies_hz[-1] < 0.5 / T and d.controller_dt == T
    assert d.compliance_ratio == pytest.approx(1.0, rel=1e-9)


def test_static_compliance_equals_the_static_solve(model):
    # K_ride q = e_z F: the static deflection of the ride block under a unit force on z
    ride = [mc.COORDINATES.index(c) for c in ("z_wr", "z_tr", "z_wf", "z_tf", "z", "mu")]
    Kr = np.asarray(model.K)[np.ix_(ride, ride)]
    e = np.zeros(len(ride))
    e[4] = 1.0
    ref = np.linalg.solve(Kr, e)[4]
    assert cd.static_compliance(model) == pytest.approx(ref, rel=1e-9)


def test_fragile_lqg_is_refused_by_min_disk_margin(model):
    K = _lqg(model)
    loop = cd.close_loop(model, K)  # stable, so accepted without the bound
    d = cd.loop_diagnostics(loop)
    assert d.disk_margin < 0.01
    assert not d.controller_stable
    assert d.compliance_ratio > 1.5  # softer than the passive bike under a static load
    with pytest.raises(cd.ControlDesignError, match=r"disk margin of .* below min_disk_margin"
                                                    r" = 0.3"):
        cd.close_loop(model, K, min_disk_margin=0.3)


def test_min_disk_margin_bound(model):
    K = cd.skyhook(2000.0)
    assert cd.close_loop(model, K, min_disk_margin=1.0).name == "skyhook"
    with pytest.raises(cd.ControlDesignError, match="skyhook"):
        cd.close_loop(model, K, min_disk_margin=1.6)
    for bad in (0.0, 2.5, float("nan")):
        with pytest.raises(ValueError, match="min_disk_margin"):
            cd.close_loop(model, K, min_disk_margin=bad)
    with pytest.raises(TypeError, match="min_disk_margin"):
        cd.close_loop(model, K, min_disk_margin="1")


def test_passive_band_norm_equals_road_response(model):
    loop = cd.passive_loop(model)
    U = mc.kmh(80)
    n = cd.road_norms(loop, U, "C", outputs=["a_w", "defl_r", "F_tire_f"])
    lo, hi = n.band_hz
    # the other path: ride.road_response over the same band as a road wavenumber band
    ref = mc.road_response(loop, "C", U, ["z_saddle_ddot"], weighting="Wk",
                           n_range=(lo / U, hi / U)).rms[0]
    # two trapezoidal rules on different refined grids: 1e-3
    assert n.rms("a_w") == pytest.approx(ref, rel=1e-3)
    ref_u = mc.road_response(loop, "C", U, ["z_saddle_ddot"], weighting="Wk",
                             n_range=None).rms[0]
    assert n.rms("a_w", "unlimited") == pytest.approx(ref_u, rel=1e-3)
    ref_d = mc.road_response(loop, "C", U, ["defl_r"], n_range=(lo / U, hi / U)).rms[0]
    assert n.rms("defl_r") == pytest.approx(ref_d, rel=1e-3)


def test_pade_h2_within_its_bound_and_tire_band(model, sky):
    U = mc.kmh(80)
    n = cd.road_norms(sky, U, "C")
    for i, o in enumerate(n.outputs):
        # Pade route (Lyapunov) against the exact-delay grid: within the L2 bound of the
        # delay error plus the quadrature's 1e-3
        assert abs(n.rms_pade[i] - n.rms_unlimited[i]) <= (n.rms_pade_bound[i]
                                                           + 1e-3 * n.rms_unlimited[i])
        # H-infinity: control.norm on the Pade system against the grid peak (5 %)
        assert n.hinf_pade[i] == pytest.approx(n.hinf_unlimited[i], rel=5e-2)
        assert n.hinf_band[i] <= n.hinf_unlimited[i] * (1 + 1e-12)
    # the band decides the tire load: the tire forces fall only as k_t/omega above the
    # wheel hop (the road under a stiff tire), so most of the unlimited H2 lies above 80 Hz
    band, full = n.tire_load_percent("band"), n.tire_load_percent("unlimited")
    assert all(f > 1.5 * b for b, f in zip(band, full))
    # static loads M g (p - b)/p, M g b/p from the masses (lever rule about the tires)
    P = model.params
    M = P.m + P.m_wr + P.m_tr + P.m_wf + P.m_tf
    assert n.static_loads[0] == pytest.approx(M * 9.80665 * (P.p - P.b) / P.p, rel=1e-12)
    i = n.outputs.index("F_tire_f")
    assert band[1] == pytest.approx(100 * n.rms_band[i] / (M * 9.80665 * P.b / P.p),
                                    rel=1e-12)
    # the white road velocity of ISO 8608 (w = 2): 4 pi^2 n0^2 Gd(n0) U
    assert n.road_velocity_psd == pytest.approx(4 * np.pi ** 2 * 0.01 * 256e-6 * U, rel=1e-12)
    df = n.to_pandas()
    assert list(df["output"]) == list(n.outputs)


def test_walking_pace_norms_keep_the_exact_delay_without_pade(model):
    # at 5 km/h the wheelbase delay p/U is about 1.08 s: no cascade of 64 sixth-order
    # Pade sections meets 1 % up to 100 Hz, but the grid norms use the exact delay
    U = mc.kmh(5)
    n = cd.road_norms(model, U, "C", outputs=["a_w", "defl_r"])
    assert n.rms_pade is None and n.pade_sections is None and "Pade sections" in n.pade_note
    # the exact-delay band figure against ride.road_response (the other quadrature, 1e-3)
    lo, hi = n.band_hz
    ref = mc.road_response(model, "C", U, ["z_saddle_ddot"], weighting="Wk",
                           n_range=(lo / U, hi / U)).rms[0]
    assert n.rms("a_w") == pytest.approx(ref, rel=1e-3)
    assert math.isfinite(n.rms("a_w", "unlimited"))
    with pytest.raises(ValueError, match="no Pade route at 5 km/h"):
        n.rms("a_w", "pade")
    assert "no Pade route" in n.table()
    assert n.to_pandas()["rms_pade"].isna().all()
    # the rule itself raises its own ValueError subclass
    with pytest.raises(mc.PadeRuleError, match="64 sections"):
        mc.pade_sections(model.params.p / U, 2 * np.pi * np.logspace(-1, 2, 50))


def test_model_norms_equal_the_passive_loop(model):
    # the open model's ride subsystem and the passive loop are the same plant
    U = mc.kmh(50)
    a = cd.road_norms(model, U, "B", outputs=["a_w", "F_tire_r"])
    b = cd.road_norms(cd.passive_loop(model), U, "B", outputs=["a_w", "F_tire_r"])
    np.testing.assert_allclose(a.rms_band, b.rms_band, rtol=1e-9)
    np.testing.assert_allclose(a.rms_pade, b.rms_pade, rtol=1e-6)


@pytest.mark.usefixtures("no_show_and_close")
def test_plots_are_control_plots(model, sky, sky_diag):
    d = sky_diag
    cp = d.plot()
    assert isinstance(cp, control.ControlPlot) and cp.axes.shape == (2, 1)
    # the S curve drawn is the largest singular value on the grid's positive frequencies
    # (the static point, first on the grid, has no place on the log axis)
    assert d.frequencies_hz[0] == 0 and np.all(d.frequencies_hz[1:] > 0)
    np.testing.assert_array_equal(cp.lines[0, 0][0].get_ydata(), d.sensitivity[1:])
    n = cd.road_norms(sky, mc.kmh(80), "C", outputs=["a_w", "F_tire_r", "F_tire_f"])
    cp = n.plot()
    assert cp.axes.shape == (1, 3)
    heights = [b.get_height() for b in cp.lines[0, 2][0]]
    assert heights[1] == pytest.approx(n.tire_load_percent("unlimited")[1], rel=1e-12)


def test_compare_shows_margins(model, sky, sky_diag):
    comp = cd.compare_controllers(model, [sky], road_classes=("C",), speeds_kmh=(80.0,))
    d = comp.diagnostics["skyhook"]
    assert d.disk_margin == pytest.approx(sky_diag.disk_margin, rel=1e-12)
    assert "skyhook" in comp.margins_table() and "passive" in comp.margins_table()
    # the passive loop has no crossover: its phase margins show as none, not inf
    passive_row = [r for r in comp.margins_table().splitlines() if r.startswith("passive")][0]
    assert "none/none" in passive_row and "inf" not in comp.margins_table()
    df = comp.margins_to_pandas()
    assert list(df["controller"]) == ["passive", "skyhook"]
    assert df["phase_margin_deg_u_r"].isna().tolist() == [True, False]
    assert not np.isinf(df.select_dtypes("number").astype(float).to_numpy()).any()


def test_bad_inputs(model, sky):
    with pytest.raises(TypeError, match="closed loop"):
        cd.loop_diagnostics(model)
    pushes = control.ss([], [], [], [[5e5, 0.0], [0.0, 5e5]], inputs=["defl_r", "defl_f"],
                        outputs=["u_r", "u_f"], name="pushes")
    unstable = cd.close_loop(model, pushes, check=False)
    with pytest.raises(cd.ControlDesignError, match="pushes"):
        cd.loop_diagnostics(unstable)
    with pytest.raises(ValueError, match="outputs"):
        cd.road_norms(sky, 20.0, "C", outputs=["z_ddot"])
    with pytest.raises(ValueError, match="f_max_hz"):
        cd.road_norms(sky, 20.0, "C", f_max_hz=50.0)
    with pytest.raises(ValueError, match="band_hz"):
        cd.road_norms(sky, 20.0, "C", band_hz=(80.0, 0.5))
    with pytest.raises(TypeError, match="pade_band_hz"):
        cd.road_norms(sky, 20.0, "C", pade_band_hz=3.0)
    # the Pade rule is checked on every call, also once a call with order 3 has been made
    cd.road_norms(sky, 20.0, "C", outputs=["a_w"], pade_order=3)
    for bad, words in ((dict(pade_order=3.0), "Pade order must be an integer"),
                       (dict(pade_order=np.array(3)), "Pade order must be an integer"),
                       (dict(pade_tol=np.array(0.01)), r"tol \(largest delay error \[-\]\)")):
        with pytest.raises(TypeError, match=words):
            cd.road_norms(sky, 20.0, "C", outputs=["a_w"], **bad)
    with pytest.raises(ValueError, match="nonlinear"):
        cd.loop_diagnostics(cd.semi_active_skyhook(model))
    # a force on the absolute height: a static road height (which lifts the bike) gets a
    # standing force and so a standing deflection: road velocity -> force and deflection
    # have a pole at zero frequency (the acceleration and, internal force, the tire loads not)
    height = control.ss([], [], [], [[-100.0], [-100.0]], inputs=["z"], outputs=["u_r", "u_f"],
                        name="height")
    loop = cd.close_loop(model, height)
    with pytest.raises(ValueError, match=r"\['defl_r', 'defl_f', 'u_r', 'u_f'\] respond"):
        cd.road_norms(loop, 20.0, "C")
    assert cd.road_norms(loop, 20.0, "C", outputs=["a_w", "F_tire_f"]).rms("a_w") > 0


@pytest.fixture(scope="module")
def hinf6_loop(model):
    return cd.close_loop(model, cd.hinf_design(model, order=6).controller)


def test_grid_reaches_dc_where_the_hinf_extremum_lies(model, hinf6_loop):
    d = cd.loop_diagnostics(hinf6_loop)
    _assert_all_finite(d)
    assert d.frequencies_hz[0] == 0.0  # no integrator in the loop: the static point is on it
    # reference: the loop transfer built here (-K P, python-control's series) evaluated
    # independently on a dense grid, 1e-5 Hz to 1 kHz (100 points per decade), plus w = 0
    K = hinf6_loop.controller
    reads = list(K.input_labels)
    L = -(K * model.ride_state_space(reads)[reads, ["u_r", "u_f"]])
    f = np.concatenate([[0.0], np.logspace(-5, 3, 801)])
    S = control.feedback(control.ss([], [], [], np.eye(2)), L)
    # the grid resolves every closed-loop resonance: its step, 2.3 %, is under half the
    # smallest relative half-width zeta of the oscillatory poles (0.053, at 21 Hz); the
    # disk margin's dynamic minima lie 2.7 times above its static value (1.05 at 55 Hz
    # against 0.394), so a dip below it would span grid points
    p = S.poles()
    osc = p[np.abs(p.imag) > 1e-9 * np.abs(p)]
    assert np.diff(np.log(f[1:])).max() < 0.5 * np.min(-osc.real / np.abs(osc))
    dm = control.disk_margins(L, 2 * np.pi * f, skew=0.0, returnall=True)[0]
    sv = np.linalg.svd(np.moveaxis(S(2j * np.pi * f), -1, 0), compute_uv=False)[:, 0]
    # both extrema are static; 0 Hz is on both grids, so they agree to the round-off of
    # the two evaluations (1e-9), and the dense grid finds nothing lower / higher
    assert f[np.argmin(dm)] == 0.0 and f[np.argmax(sv)] == 0.0
    assert d.disk_margin_hz == 0.0 and d.sensitivity_peak_hz == 0.0
    assert d.disk_margin == pytest.approx(dm.min(), rel=1e-9)
    assert d.sensitivity_peak == pytest.approx(sv.max(), rel=1e-9)
    # the old grid from 0.01 Hz put the minimum on its edge, 2e-4 relative too high
    # ((0.01 Hz / 0.6 Hz)^2, the controller's slowest pole -3.9 rad/s)
    old = cd.loop_diagnostics(hinf6_loop, frequencies_hz=np.logspace(-2, 3, 251))
    assert old.disk_margin_hz == pytest.approx(0.01, rel=1e-12)
    assert old.disk_margin / d.disk_margin - 1 == pytest.approx(2e-4, rel=0.1)
    # the loop at u_r (u_f closed) is real negative at DC: a gain 1/|L_r(0)| moves a real
    # closed-loop pole through the origin. Reference: the DC gain of the loop built here
    Lr = control.feedback(L, control.ss([], [], [], np.diag([0.0, 1.0])))[0, 0]
    L0 = complex(Lr(0))
    assert L0.real < 0 and abs(L0.imag) < 1e-12
    m = d.margin("u_r")
    assert m.phase_crossover_hz == 0.0
    assert m.gain_margin == pytest.approx(-1 / L0.real, rel=1e-9)
    assert m.gain_margin_db == pytest.approx(4.7, abs=0.05)
    assert m.stability_margin == pytest.approx(min(np.abs(1 + Lr(2j * np.pi * f))), rel=1e-9)


def test_low_edge_below_the_slowest_pole():
    from motocontrol._grid import LOW_FLOOR_HZ, low_edge

    # two decades below a pole at 1e-3 Hz; none at the origin, so DC is kept
    assert low_edge([-2 * np.pi * 1e-3, -2 * np.pi * 5.0], 1e-2) == (pytest.approx(1e-5), True)
    # poles above 1 Hz leave the nominal edge; an integrator drops the static point
    assert low_edge([-2 * np.pi * 3.0, 0.0], 1e-2) == (1e-2, False)
    assert low_edge([], 1e-2) == (1e-2, True)
    assert low_edge([-1e-12], 1e-2) == (1e-2, False)  # an integrator does not lower it
    # a pole slower than the floor counts as one at the origin (no DC); a faster one
    # sets the edge, not lower than the floor
    assert low_edge([-2 * np.pi * 1e-7], 1e-2) == (1e-2, False)
    assert low_edge([-2 * np.pi * 1e-5], 1e-2) == (LOW_FLOOR_HZ, True)


def test_sampled_skyhook_band_norms_near_the_continuous_ones(model, sky):
    U = mc.kmh(80)
    cont = cd.road_norms(sky, U, "C")
    T = 1e-3
    loop = cd.close_loop(model, control.c2d(cd.skyhook(2000.0), T))
    n = cd.road_norms(loop, U, "C")
    assert n.sample_time == T and n.nyquist_hz == pytest.approx(500.0, rel=1e-12)
    assert n.outputs == cont.outputs and n.band_hz == cont.band_hz
    # reference: the continuous loop's band norms. The zero-order hold delays the force by
    # about T/2, a phase error of 2 pi f T/2: 0.016 rad at the 5 Hz of the skyhook's
    # crossovers, 0.05 rad at the 15 Hz of its disk-margin minimum, where the damper
    # shapes the response and the band RMS accrues; the error is that phase times the
    # controller's share of the response, so 1 % bounds it (measured up to 0.43 % for the
    # RMS, 0.86 % for the peaks: F_tire_r's at the band's top, 80 Hz, where the phase
    # error is 0.25 rad but the damper's share small)
    np.testing.assert_allclose(n.rms_band, cont.rms_band, rtol=1e-2)
    np.testing.assert_allclose(n.hinf_band, cont.hinf_band, rtol=1e-2)
    np.testing.assert_allclose(n.h2_band, cont.h2_band, rtol=1e-2)
    # the same sample-instant response through the package's other random-road path
    # (road_response over the band as a wavenumber band): two trapezoidal rules, 1e-3
    lo, hi = n.band_hz
    ref = mc.road_response(loop, "C", U, ["z_saddle_ddot"], weighting="Wk",
                           n_range=(lo / U, hi / U)).rms[0]
    assert n.rms("a_w") == pytest.approx(ref, rel=1e-3)
    # with a one-sample computation delay (1.5 samples in all) the a_w error grows
    late = cd.road_norms(cd.close_loop(model, control.c2d(cd.skyhook(2000.0), T),
                                       computation_delay=True), U, "C")
    assert (abs(late.rms("a_w") / cont.rms("a_w") - 1)
            > abs(n.rms("a_w") / cont.rms("a_w") - 1))
    # band figures only: the others are None, refused by name, <NA> in the frame
    for v in (n.rms_unlimited, n.h2_pade, n.tail, n.hinf_unlimited, n.f_max_hz):
        assert v is None
    with pytest.raises(ValueError, match="band norms only"):
        n.rms("a_w", "unlimited")
    with pytest.raises(ValueError, match="band norms only"):
        n.tire_load_percent("pade")
    assert all(math.isfinite(v) for v in n.tire_load_percent("band"))
    df = n.to_pandas()
    assert df["rms_unlimited"].isna().all() and not df["rms_band"].isna().any()
    assert df.attrs["sample_time_s"] == T
    assert "Nyquist 500 Hz" in n.table() and not re.search(r"\b(inf|nan)\b", n.table())


def test_sampled_norms_refuse_what_needs_frequencies_above_nyquist(model):
    U = mc.kmh(80)
    slow = cd.close_loop(model, control.c2d(cd.skyhook(2000.0), 1e-2))  # Nyquist 50 Hz
    with pytest.raises(ValueError, match=r"band_hz .* above the Nyquist frequency 50 Hz"):
        cd.road_norms(slow, U, "C")  # the default band ends at 80 Hz
    n = cd.road_norms(slow, U, "C", band_hz=(0.5, 50.0))
    assert n.band_hz == (0.5, 50.0) and np.all(np.isfinite(n.rms_band))
    with pytest.raises(ValueError, match="f_max_hz"):
        cd.road_norms(slow, U, "C", band_hz=(0.5, 50.0), f_max_hz=1e3)


@pytest.mark.usefixtures("no_show_and_close")
def test_sampled_norms_plot_the_band_only(model):
    n = cd.road_norms(cd.close_loop(model, control.c2d(cd.skyhook(2000.0), 1e-3)),
                      mc.kmh(80), "C", outputs=["a_w", "F_tire_r"])
    cp = n.plot()
    bars = list(cp.lines[0, 0][0])
    assert len(bars) == 1 and bars[0].get_height() == pytest.approx(n.rms("a_w"), rel=1e-12)
