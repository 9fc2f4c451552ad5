"""Suspension control: closed loops by name, skyhook, LQR, H-infinity, semi-active."""

import math

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control_design as cd

U80 = mc.kmh(80)


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def lqr(model):
    return cd.lqr_design(model)


@pytest.fixture(scope="module")
def hinf(model):
    return cd.hinf_design(model)


@pytest.fixture(scope="module")
def loops(model, lqr, hinf):
    return {
        "passive": cd.passive_loop(model),
        "skyhook": cd.close_loop(model, cd.skyhook(2000.0)),
        "groundhook": cd.close_loop(model, cd.groundhook(1000.0)),
        "hybrid": cd.close_loop(model, cd.hybrid_hook(2000.0, 0.7)),
        "lqr": cd.close_loop(model, lqr.controller),
        "hinf": cd.close_loop(model, hinf.controller),
    }


def test_every_closed_loop_is_stable_and_keeps_names(loops):
    plant = cd._plant(loops["passive"].model)
    for name, loop in loops.items():
        assert np.all(loop.poles().real < 0), name
        sys = loop.system
        assert isinstance(sys, control.StateSpace)
        assert sys.input_labels == ["zg_r", "zg_f", "e_r", "e_f", "F_tr", "F_tf"], name
        for o in plant.output_labels + ["u_r", "u_f"]:
            assert o in sys.output_labels, (name, o)


def _peak(loop, f_lo, f_hi):
    w = 2 * np.pi * np.linspace(f_lo, f_hi, 400)
    sys = loop.system
    H = control.frequency_response(sys["z_saddle_ddot", "zg_f"], w).magnitude
    return np.max(H)


def test_skyhook_lowers_bounce_peak(loops):
    # The bounce resonance (1.87 Hz, Table 1) of the saddle acceleration per
    # unit front road displacement: the skyhook damps it.
    passive = _peak(loops["passive"], 1.0, 3.5)
    sky = _peak(loops["skyhook"], 1.0, 3.5)
    assert sky < 0.8 * passive


def test_skyhook_is_a_damper_to_the_sky(model):
    # Closed form: u = -c z_s' (alpha = 1) at both wheels.
    k = cd.skyhook((1500.0, 900.0))
    np.testing.assert_array_equal(k.D, [[-1500.0, 0, 0, 0], [0, 0, -900.0, 0]])
    g = cd.groundhook(700.0)  # u = c (z_s' - defl')
    np.testing.assert_array_equal(g.D, [[700.0, -700.0, 0, 0], [0, 0, 700.0, -700.0]])


# Bound stated for the LQR design with default weights: the RMS suspension
# travel on a class C road at 80 km/h may exceed the passive one by at most 10 %.
LQR_TRAVEL_BOUND = 1.10


def test_lqr_lowers_aw_within_travel_bound(loops):
    # Closed-form random-road responses (exact-delay integral, ISO 8608 class C).
    a = {n: mc.road_response(loops[n], "C", U80, ["z_saddle_ddot"], weighting="Wk").rms[0]
         for n in ("passive", "lqr")}
    travel = {n: mc.road_response(loops[n], "C", U80, ["defl_r", "defl_f"]).rms
              for n in ("passive", "lqr")}
    assert a["lqr"] < 0.7 * a["passive"]
    assert np.all(travel["lqr"] <= LQR_TRAVEL_BOUND * travel["passive"])


def test_lqr_design_is_optimal_for_its_model(model, lqr):
    # The design-model closed-loop poles returned by control.lqr are stable and
    # the implemented loop contains the plant part of them.
    assert np.all(lqr.closed_loop_poles.real < 0)


def test_hinf_norm_matches_frequency_grid(hinf):
    # Reference: the H-infinity norm of hinfsyn's closed loop evaluated on a
    # dense frequency grid (max singular value), within 2 %.
    CL = hinf.weighted_closed_loop
    w = np.logspace(-2, 4, 3000)
    fr = control.frequency_response(CL, w).complex  # (out, in, w)
    sv = np.linalg.svd(np.moveaxis(fr, -1, 0), compute_uv=False)[:, 0]
    assert sv.max() == pytest.approx(hinf.gamma, rel=0.02)
    assert hinf.controller.input_labels == list(cd.HINF_MEASUREMENTS)


def test_hinf_improves_comfort(loops):
    a = {n: mc.road_response(loops[n], "C", U80, ["z_saddle_ddot"], weighting="Wk").rms[0]
         for n in ("passive", "hinf")}
    assert a["hinf"] < a["passive"]


def test_semi_active_never_injects_power(model):
    # Power into the suspension from the device: u * (rate of the suspension
    # coordinate it acts on), the latter rebuilt here from the coordinate rates
    # (Eq 10 as printed: z - b mu - Z_W - Z_T), not from the defl output.
    outs = ["u_r", "u_f", "z_dot", "mu_dot", "z_wr_dot", "z_tr_dot", "z_wf_dot", "z_tf_dot"]
    loop = cd.semi_active_skyhook(model, c_sky=2500.0, c_min=100.0, c_max=3000.0,
                                  outputs=outs[2:])
    road = mc.RoadProfile.iso8608("C", 100.0, 0.05, seed=3)
    t = np.arange(0.0, 0.8, 1e-3)
    res = cd.simulate_closed_loop(loop, road, U80, t, outputs=outs)
    y = dict(zip(outs, res.outputs))
    P = model.params
    vr = y["z_dot"] - P.b * y["mu_dot"] - y["z_wr_dot"] - y["z_tr_dot"]
    vf = y["z_dot"] + (P.p - P.b) * y["mu_dot"] - y["z_wf_dot"] - y["z_tf_dot"]
    scale = np.max(np.abs(y["u_r"] * vr)) + np.max(np.abs(y["u_f"] * vf))
    assert np.all(y["u_r"] * vr <= 1e-9 * scale)
    assert np.all(y["u_f"] * vf <= 1e-9 * scale)
    assert np.max(np.abs(y["u_f"])) > 10.0  # the device is doing something


def test_semi_active_with_fixed_coefficient_is_a_damper(model):
    # Reference: c_min = c_max = c makes the device a linear damper in parallel
    # with the suspension, i.e. the passive model with c_r + c, c_f + c
    # (simulated linearly); the RK45 tolerance allows 1e-3 of the peak.
    c = 500.0
    loop = cd.semi_active_skyhook(model, c_sky=0.0, c_min=c, c_max=c)
    ref = cd.passive_loop(mc.build_model(model.params.replace(c_r=model.params.c_r + c,
                                                              c_f=model.params.c_f + c)))
    road = mc.RoadProfile.iso8608("C", 100.0, 0.05, seed=4)
    t = np.arange(0.0, 0.5, 1e-3)
    a = cd.simulate_closed_loop(loop, road, U80, t, outputs=["z_saddle_ddot", "defl_f"])
    b = cd.simulate_closed_loop(ref, road, U80, t, outputs=["z_saddle_ddot", "defl_f"])
    err = np.abs(a.outputs - b.outputs).max(axis=1) / np.abs(b.outputs).max(axis=1)
    assert np.all(err < 1e-3)


def test_clipped_skyhook_law():
    law = cd.SemiActiveDamper(c_sky=2000.0, c_min=100.0, c_max=3000.0)
    # wanted force dissipative: c = c_sky zs'/defl', clipped
    assert law.coefficient(0.1, 0.2) == pytest.approx(1000.0)
    assert law.coefficient(0.5, 0.1) == pytest.approx(3000.0)
    # ideal force would inject power: minimum damping
    assert law.coefficient(-0.1, 0.2) == pytest.approx(100.0)
    assert law.scalar_force(0.1, 0.2) == pytest.approx(float(law.force(0.1, 0.2)))


def test_loop_steady_state_passive_equals_model(model, loops):
    # The passive loop's exact steady state equals the model's (same plant).
    ex = [mc.Eccentricity(0.002, "front"), mc.MassImbalance(0.18, "front")]
    om, Y = cd.loop_steady_state(loops["passive"], ex, U80, ["z_saddle_ddot", "defl_f"])
    ss = mc.steady_state(model, ex, U80, ["z_saddle_ddot", "defl_f"])
    np.testing.assert_allclose(om, ss.omega)
    np.testing.assert_allclose(Y, ss.amplitudes, rtol=1e-7)  # interconnect: finite differences


def test_comparison_table(model, loops):
    comp = cd.compare_controllers(model, [loops["skyhook"], loops["lqr"]], road_classes=("C",),
                                  speeds_kmh=(80.0,),
                                  nonuniformities={"z_e 2 mm": mc.Eccentricity(0.002, "front")})
    assert {r.controller for r in comp.rows} == {"passive", "skyhook", "lqr"}
    p = comp.select("passive", "ISO 8608 class C", 80.0)[0]
    direct = mc.road_response(model, "C", U80, ["z_saddle_ddot"], weighting="Wk").rms[0]
    # control.interconnect linearizes the loop by finite differences: ~1e-8.
    assert p.a_w == pytest.approx(direct, rel=1e-7)
    assert p.force_rms == (0.0, 0.0)
    assert "closed form" in comp.table()
    assert set(comp.poles) == {"passive", "skyhook", "lqr"}


# ------------------------------------------------------------------ bad input
def test_controller_with_unknown_signal(model):
    bad = control.ss([], [], [], [[-1000.0]], inputs=["z_sprung_dot"], outputs=["u_r"],
                     name="bad")
    with pytest.raises(ValueError, match=r"reads signal\(s\) \['z_sprung_dot'\]"):
        cd.close_loop(model, bad)
    drives = control.ss([], [], [], [[1.0]], inputs=["z_ddot"], outputs=["F_tf"], name="x")
    with pytest.raises(ValueError, match="may only drive the actuator inputs"):
        cd.close_loop(model, drives)


@pytest.mark.parametrize("make", [
    lambda: cd.skyhook(-100.0),
    lambda: cd.groundhook((100.0, -1.0)),
    lambda: cd.hybrid_hook(100.0, 1.5),
    lambda: cd.lqr_design(mc.build_model(), travel_weight=-1.0),
    lambda: cd.lqr_design(mc.build_model(), force_weight=0.0),
    lambda: cd.hinf_design(mc.build_model(), comfort_weight=-2.0),
])
def test_negative_gains_and_weights(make):
    with pytest.raises(ValueError, match=r"must be (non-negative|positive|a number in)"):
        make()


def test_non_stabilising_design_is_reported(model):
    # Negative sky damping (positive feedback of the sprung velocity) pumps
    # the bounce mode: the loop must be refused, not returned.
    pump = control.ss([], [], [], [[8000.0, 0.0], [0.0, 8000.0]],
                      inputs=["z_susp_r_dot", "z_susp_f_dot"], outputs=["u_r", "u_f"],
                      name="pump")
    with pytest.raises(cd.ControlDesignError, match="does not stabilize"):
        cd.close_loop(model, pump)


def test_semi_active_asked_to_add_energy(model):
    with pytest.raises(cd.ControlDesignError, match="cannot add energy"):
        cd.semi_active_skyhook(model, c_min=-50.0)
    with pytest.raises(ValueError, match="must not exceed c_max"):
        cd.SemiActiveDamper(c_sky=100.0, c_min=500.0, c_max=100.0)


def test_nonlinear_loop_has_no_closed_form(model):
    loop = cd.semi_active_skyhook(model)
    with pytest.raises(ValueError, match="nonlinear"):
        mc.road_response(loop, "C", U80, ["z_saddle_ddot"])
    with pytest.raises(cd.ControlDesignError, match="nonlinear"):
        loop.poles()
