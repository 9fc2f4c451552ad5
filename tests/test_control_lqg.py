"""Output feedback (LQG), wheelbase preview, pickling, the compact comparison, the LQR trade-off."""

import math

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol import standards

U80 = mc.kmh(80)


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def lqg(model):
    return cd.lqg_design(model)


def _aw(loop, speed=U80):
    return mc.road_response(loop, "C", speed, ["z_saddle_ddot"], weighting="Wk").rms[0]


def _match(a, b, rtol):
    """Each of ``a`` paired with a distinct nearest of ``b``; the largest relative gap."""
    a, b = list(np.asarray(a, complex)), list(np.asarray(b, complex))
    assert len(a) == len(b)
    worst = 0.0
    for p in sorted(a, key=abs):
        k = int(np.argmin([abs(p - q) for q in b]))
        worst = max(worst, abs(p - b[k]) / max(1.0, abs(p)))
        b.pop(k)
    return worst


# --- preview ------------------------------------------------------------------


def test_a_controller_may_read_a_plant_input(model):
    # Measured: this raised ValueError. Closed form: u_r = 100 zg_f is a
    # static map, so the loop's zg_f column is the plant's zg_f column plus
    # 100 times its u_r column (B and D), and the u_r output reads 100.
    k = control.ss([], [], [], [[100.]], inputs=["zg_f"], outputs=["u_r"])
    loop = cd.close_loop(model, k)
    plant = cd.passive_loop(model).system
    ru, rz = loop.system.input_labels.index("zg_f"), plant.input_labels.index("zg_f")
    raw = model.ride_state_space(["defl_r"])
    Bz, Bu = raw.B[:, raw.input_labels.index("zg_f")], raw.B[:, raw.input_labels.index("u_r")]
    np.testing.assert_allclose(loop.system.B[:, ru], Bz + 100 * Bu, rtol=1e-12, atol=1e-9)
    assert loop.system.D[loop.system.output_labels.index("u_r"), ru] == 100.0
    assert np.array_equal(plant.B[:, rz], Bz)


def test_wheelbase_preview_is_the_delayed_road_force(model):
    # Closed form of the law: -(k_r + c_r jw) / (1 + jw/wc) exp(-jw p/U); the
    # Pade fit meets tol = 1e-2 on the delay over 0.5-30 Hz, so the
    # controller is within 1e-2 of the shape's magnitude there.
    P = model.params
    k = cd.wheelbase_preview(model, U80)
    w = 2 * np.pi * np.linspace(0.5, 30.0, 50)
    H = control.frequency_response(k, w).complex.ravel()
    exact = -(P.k_r + P.c_r * 1j * w) / (1 + 1j * w / (2 * np.pi * 30.0)) * np.exp(
        -1j * w * P.p / U80)
    shape = np.abs((P.k_r + P.c_r * 1j * w) / (1 + 1j * w / (2 * np.pi * 30.0)))
    assert np.max(np.abs(H - exact) / shape) <= 1e-2


def test_wheelbase_preview_helps_on_a_road(model):
    # A direct comparison of two loops on the class C road (road_response's
    # exact wheelbase delay drives both the plant's zg_r and, through zg_f,
    # the preview): preview on top of a skyhook lowers a_w by more than 10 %
    # and the rear dynamic tire load too (the rear wheel follows the road).
    sky = cd.skyhook(2000.0)
    base = cd.close_loop(model, sky)
    pv = cd.close_loop(model, cd.wheelbase_preview(model, U80, feedback=sky), name="pv")
    assert _aw(pv) < 0.9 * _aw(base)
    tire = [mc.road_response(lp, "C", U80, ["F_tire_r"]).rms[0] for lp in (base, pv)]
    assert tire[1] < tire[0]
    alone = cd.close_loop(model, cd.wheelbase_preview(model, U80))
    assert _aw(alone) < 0.9 * _aw(cd.passive_loop(model))


def test_wheelbase_preview_bad_input(model):
    with pytest.raises(ValueError, match="speed"):
        cd.wheelbase_preview(model, 0.0)
    with pytest.raises(ValueError, match="cutoff_hz"):
        cd.wheelbase_preview(model, U80, cutoff_hz=0.1)


# --- LQG -----------------------------------------------------------------------


def test_lqg_poles_obey_the_separation_principle(model, lqg):
    # Independent paths: the LQR poles from lqr_design (control.lqr on the
    # design model), the estimator poles from control.lqe on the estimator
    # model with the documented noise (ISO 8608 class C Gd(n0) = 256e-6 m^3,
    # n0 = 0.1 /m, intensity 2 pi^2 Gd n0^2 U; sensors 1e-3 m and 0.4
    # m/s^2 per sqrt(Hz), two-sided half the square; load 1e6 N^2/s). The
    # loop's poles with the comfort filter's (an estimator state only) are
    # the union of the two sets and the two accelerometer high-pass poles.
    lqr = cd.lqr_design(model)
    W = 2 * math.pi**2 * 256e-6 * 0.1**2 * U80
    em = lqg.estimator_model
    Gn = em.B[:, 2:]
    Qn = Gn @ np.diag([W, W, 1e6, 1e6]) @ Gn.T
    V = np.diag([1e-3**2 / 2] * 2 + [0.4**2 / 2] * 2)
    L, _, E = control.lqe(em.A, np.eye(em.nstates), em.C, (Qn + Qn.T) / 2, V)
    np.testing.assert_allclose(lqg.L, L, rtol=1e-6, atol=1e-9 * np.abs(L).max())
    wk = np.linalg.eigvals(control.ss(standards.weighting_filter("Wk")).A)
    hp = [-2 * np.pi * 0.5] * 2
    expected = np.concatenate([lqr.closed_loop_poles, hp, E])
    got = np.concatenate([lqg.loop.poles(), wk])
    assert _match(got, expected, 1e-5) < 1e-5
    assert np.all(lqg.estimator_poles.real < 0)


def test_lqg_defaults_are_robust_and_help(model, lqg):
    # The thresholds of the design (disk margin 0.3, no softer than the
    # passive bike), a stable controller, and comfort: a_w below 0.75 times
    # the passive value on class C at 80 km/h (measured 0.65; the full-state
    # LQR, which needs every state, reaches 0.44).
    assert lqg.disk_margin >= 0.3
    assert max(lqg.static_compliance) <= 1.0
    assert lqg.controller_stable
    assert _aw(lqg.loop) < 0.75 * _aw(cd.passive_loop(model))
    assert list(lqg.controller.input_labels) == list(cd.LQG_MEASUREMENTS)
    row = lqg.to_pandas()
    assert row.loc[0, "disk_margin"] == lqg.disk_margin and len(row) == 1


def test_input_disk_margin_of_the_lqr(model):
    # Reference: the disk margin of the package LQR measured by hand with
    # control.disk_margins on the loop broken at u (0.76).
    assert cd.input_disk_margin(model, cd.lqr_design(model).controller) == pytest.approx(
        0.76, abs=0.01)


def test_static_compliance_of_a_spring(model):
    # Closed form: an extra spring u = -k defl at both wheels makes the
    # static sag under a load along the suspension k_s / (k_s + k) times the
    # passive one when the load does not reach the tire (a force between
    # sprung mass and wheel), i.e. exactly 1/2 for k = k_s.
    P = model.params
    k = control.ss([], [], [], np.diag([-P.k_r, -P.k_f]), inputs=["defl_r", "defl_f"],
                   outputs=["u_r", "u_f"])
    r, f = cd.static_compliance_ratio(model, k)
    assert r == pytest.approx(0.5, rel=1e-9) and f == pytest.approx(0.5, rel=1e-9)


FRAGILE = {"defl_r": 1e-5, "defl_f": 1e-5, "z_susp_r_ddot": 0.05, "z_susp_f_ddot": 0.05}


def test_fragile_lqg_is_refused(model):
    # Measured: an LQG from deflection and acceleration measurements had a
    # disk margin of 0.002 and 573 times the passive static sag. Precise
    # deflection sensors without the load model reproduce it (0.004, 670 x)
    # and the margin check refuses it, naming the figure; the softening
    # check (max_static_softening = 3) would refuse it too.
    with pytest.raises(cd.ControlDesignError, match="disk margin of 0.00"):
        cd.lqg_design(model, sensor_noise=FRAGILE, load_noise=0)
    d = cd.lqg_design(model, sensor_noise=FRAGILE, load_noise=0, min_disk_margin=0,
                      max_static_softening=np.inf)
    assert d.disk_margin < 0.01 and min(d.static_compliance) > 100


def test_lqg_bad_input(model):
    with pytest.raises(ValueError, match="absolute road height"):
        cd.lqg_design(model, measurements=["defl_r", "z"])
    with pytest.raises(ValueError, match="sensor_noise"):
        cd.lqg_design(model, sensor_noise={"z_ddot": 1.0})
    with pytest.raises(ValueError, match="accel_highpass_hz"):
        cd.lqg_design(model, accel_highpass_hz=0.0)
    with pytest.raises(ValueError, match="unknown measurement"):
        cd.lqg_design(model, measurements=["nope"])
