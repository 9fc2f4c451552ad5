"""Excitations: the paper's force laws (Eqs 20-28) and road profiles."""

import math

import numpy as np
import pytest

import motocontrol as mc
from motocontrol.standards import road_profile
from motocontrol import Eccentricity, MassImbalance, OutOfRoundness, RoadProfile
from motocontrol.excitation import check_time_grid, collect_harmonics, input_signals


@pytest.fixture(scope="module")
def par():
    return mc.MotorcycleParameters.paper().replace(c_tvf=250.0, c_tvr=150.0)


T = np.linspace(0.0, 0.37, 371)


def _from_harmonics(h, name, t):
    return sum(np.real(x.amplitudes.get(name, 0) * np.exp(1j * x.omega * t)) for x in h)


@pytest.mark.parametrize("wheel,s", [("front", "f"), ("rear", "r")])
def test_mass_imbalance_eqs_21_22(par, wheel, s):
    # Reference: Eqs 21-22 written out here, Omega = U/R_i.
    m, theta, U = 0.2, 0.7, 25.0
    R = getattr(par, f"R_{s}")
    W = U / R
    sig = MassImbalance(m, wheel, theta).signals(par, U, T)
    np.testing.assert_allclose(sig.values[f"T_t{s}"], m * R**2 * W**2 * np.sin(W * T + theta),
                               rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(sig.values[f"F_t{s}"], -m * R * W**2 * np.cos(W * T + theta),
                               rtol=1e-12, atol=1e-12)
    h = MassImbalance(m, wheel, theta).harmonics(par, U)
    assert len(h) == 1 and h[0].omega == pytest.approx(W, rel=1e-15)
    for name in (f"T_t{s}", f"F_t{s}"):
        np.testing.assert_allclose(_from_harmonics(h, name, T), sig.values[name], atol=1e-9)


def test_eccentricity_eq_25_force(par):
    # Reference: Eq 23 (z_e = Z_e cos(Omega t - alpha)) and Eq 25 (F = k_tv z_e +
    # c_tv z_e'), both written out here; the model's generalized force on Z_Tf from
    # the run-out input e_f is K_w e + C_w e'.
    Ze, alpha, U = 0.002, 0.4, 30.0
    W = U / par.R_f
    ecc = Eccentricity(Ze, "front", alpha)
    sig = ecc.signals(par, U, T)
    z_e = Ze * np.cos(W * T - alpha)
    np.testing.assert_allclose(sig.values["e_f"], z_e, rtol=1e-12, atol=1e-15)
    model = mc.build_model(par)
    i, j = mc.COORDINATES.index("z_tf"), mc.GROUND_INPUTS.index("e_f")
    force = model.K_w[i, j] * sig.values["e_f"] + model.C_w[i, j] * sig.rates["e_f"]
    z_e_dot = -Ze * W * np.sin(W * T - alpha)
    np.testing.assert_allclose(force, par.k_tvf * z_e + par.c_tvf * z_e_dot, rtol=1e-12,
                               atol=1e-9)
    np.testing.assert_allclose(_from_harmonics(ecc.harmonics(par, U), "e_f", T), z_e, atol=1e-15)


def test_out_of_roundness_eqs_26_28(par):
    # Reference: Eq 26 and Eq 28 written out here.
    R = par.R_f
    a, b, U = 1.01 * R, R, 22.0
    W = U / R
    oor = OutOfRoundness(a, b, "front")
    dR = np.sqrt(a**2 * b**2 / (b**2 * np.cos(W * T) ** 2 + a**2 * np.sin(W * T) ** 2)) - b
    sig = oor.signals(par, U, T)
    np.testing.assert_allclose(sig.values["F_tf"], par.k_vf * dR + par.m_tf * dR * W**2,
                               rtol=1e-12, atol=1e-9)
    # The harmonic series rebuilds the exact waveform (smooth periodic: spectral
    # convergence; the 8 kept harmonics leave < 1e-12 of the peak).
    h = oor.harmonics(par, U)
    F = _from_harmonics(h, "F_tf", T)
    assert np.max(np.abs(F - sig.values["F_tf"])) < 1e-12 * np.max(np.abs(sig.values["F_tf"]))
    # Twice per revolution (Eq 26: an ellipse passes its major axis twice a turn):
    # lines at 0, 2W, 4W, ...
    np.testing.assert_allclose([x.omega for x in h], 2 * W * np.arange(len(h)), rtol=1e-14)
    # Mean (a - b)/2 to first order in (a - b)/b (Eq 26 expanded): the second-order
    # remainder is below (a - b)^2/b.
    mean = oor.delta_r_harmonics()[0].real
    assert abs(mean - (a - b) / 2) < (a - b) ** 2 / b


def test_out_of_roundness_frequency_at_80_kmh():
    # Reference: the paper, Fig 8 discussion: 20.14 Hz at 80 km/h on the front tire.
    par = mc.MotorcycleParameters.paper()
    h = OutOfRoundness(1.005 * par.R_f, par.R_f, "front").harmonics(par, mc.kmh(80))
    assert h[1].frequency_hz == pytest.approx(20.14, abs=0.005)


def test_round_tire_gives_nothing(par):
    oor = OutOfRoundness(par.R_f, par.R_f, "front")
    assert np.all(oor.signals(par, 20.0, T).values["F_tf"] == 0)


def test_road_profile_step_reaches_rear_p_over_U_later():
    # Reference: Eq 19 / wheelbase filtering: the rear tire sees the front's road
    # p/U later. A step at x = 1 m reaches the front at 1/U and the rear at (1 + p)/U.
    par = mc.MotorcycleParameters.paper()
    U = 10.0
    x = np.array([-5.0, 1.0, 1.0 + 1e-9, 50.0])
    road = RoadProfile(x, np.array([0.0, 0.0, 0.01, 0.01]))
    t = np.linspace(0, 1.0, 100001)
    sig = road.signals(par, U, t)
    t_front = t[np.argmax(sig.values["zg_f"] > 0.005)]
    t_rear = t[np.argmax(sig.values["zg_r"] > 0.005)]
    assert t_front == pytest.approx(1.0 / U, abs=2e-5)
    assert t_rear - t_front == pytest.approx(par.p / U, abs=2e-5)


def test_road_profile_extend_and_rates():
    par = mc.MotorcycleParameters.paper()
    road = RoadProfile([0.0, 10.0], [0.0, 0.1])  # 1 % slope
    sig = road.signals(par, 5.0, np.linspace(0, 1, 11))
    np.testing.assert_allclose(sig.rates["zg_f"], 0.01 * 5.0)
    assert np.all(sig.values["zg_r"][:3] == 0.0)  # rear before x = 0: held level
    with pytest.raises(ValueError, match="outside the road profile"):
        RoadProfile([0.0, 10.0], [0.0, 0.1], extend="error").signals(par, 5.0, [0.0, 1.0])
    with pytest.raises(ValueError, match="not periodic"):
        road.harmonics(par, 5.0)


def test_composition_adds(par):
    ex = [MassImbalance(0.1, "front"), Eccentricity(0.001, "front"), MassImbalance(0.05, "rear")]
    sig = input_signals(ex, par, 20.0, T)
    one = MassImbalance(0.1, "front").signals(par, 20.0, T).values["F_tf"]
    np.testing.assert_allclose(sig.values["F_tf"], one)
    omega, amps = collect_harmonics(ex, par, 20.0)
    # front lines (imbalance + eccentricity, same Omega) merge; the rear is separate
    np.testing.assert_allclose(omega, sorted([20.0 / par.R_f, 20.0 / par.R_r]))


def test_kmh():
    # Definition of the unit: 1 km/h = 1000 m / 3600 s, exact in floating point
    # for these values (36/3.6 = 10 is exact; arrays give the same per element).
    assert mc.kmh(36.0) == 10.0
    assert isinstance(mc.kmh(36), float) and mc.kmh(36) == 10.0
    assert mc.kmh(np.float32(72.0)) == 20.0
    assert mc.kmh(0.0) == 0.0  # a conversion: zero is allowed; spin/delay reject it later
    np.testing.assert_array_equal(mc.kmh([36.0, 72.0]), [10.0, 20.0])
    np.testing.assert_array_equal(mc.kmh(np.array([[36.0], [72.0]])), [[10.0], [20.0]])
    assert mc.kmh([]).shape == (0,)


@pytest.mark.parametrize("value", [None, "80", True, 1 + 2j, [80.0, None], ["80"],
                                   np.array([True]), object()])
def test_kmh_wrong_type(value):
    with pytest.raises(TypeError, match=r"speed v \[km/h\] must be a real number"):
        mc.kmh(value)


@pytest.mark.parametrize("value,match", [
    (-80.0, r"must be non-negative, got -80$"),
    (math.nan, "must be finite, got nan"),
    (math.inf, "must be finite, got inf"),
    ([50.0, -1.0], r"must be non-negative, got -1 \(element 1\)"),
    (np.array([50.0, np.nan]), r"must be finite, got nan \(element 1\)"),
])
def test_kmh_bad_value(value, match):
    with pytest.raises(ValueError, match=r"speed v \[km/h\] " + match):
        mc.kmh(value)
    assert "np." not in _message(ValueError, mc.kmh, value)


def _message(exc, fn, *args, **kwargs):
    with pytest.raises(exc) as err:
        fn(*args, **kwargs)
    return str(err.value)


# ------------------------------------------------------------------ bad input
def test_bad_excitations(par):
    with pytest.raises(ValueError, match=r"imbalance mass \[kg\]"):
        MassImbalance(-0.1, "front")
    with pytest.raises(ValueError, match=r"eccentricity amplitude \[m\]"):
        Eccentricity(-1e-3, "rear")
    with pytest.raises(ValueError, match=r"semimajor axis a \[m\]"):
        OutOfRoundness(-0.3, 0.3, "front")
    with pytest.raises(ValueError, match=r"semiminor axis b \[m\]"):
        OutOfRoundness(0.3, 0.0, "front")
    with pytest.raises(ValueError, match="must not be smaller than the semiminor"):
        OutOfRoundness(0.30, 0.31, "front")
    with pytest.raises(ValueError, match="wheel must be 'rear' or 'front'"):
        MassImbalance(0.1, "middle")
    with pytest.raises(ValueError, match=r"angle alpha \[rad\] must be finite"):
        Eccentricity(1e-3, "front", math.nan)
    with pytest.raises(TypeError, match=r"imbalance mass \[kg\] must be a real number"):
        MassImbalance("heavy", "front")
    with pytest.raises(TypeError, match="wheel must be the string 'rear' or 'front'"):
        MassImbalance(0.1, 1)


@pytest.mark.parametrize("n", [2.0, np.float64(3.0), "8", None, True])
def test_out_of_roundness_n_harmonics_wrong_type(n):
    msg = _message(TypeError, OutOfRoundness, 0.31, 0.30, "front", n_harmonics=n)
    assert msg.startswith("n_harmonics must be an integer") and "np." not in msg


@pytest.mark.parametrize("n", [0, -2, np.int64(0)])
def test_out_of_roundness_n_harmonics_bad_value(n):
    with pytest.raises(ValueError, match=r"n_harmonics must be an integer >= 1, got -?\d+$"):
        OutOfRoundness(0.31, 0.30, "front", n_harmonics=n)
    assert OutOfRoundness(0.31, 0.30, "front", n_harmonics=np.int64(3)).n_harmonics == 3


def test_road_profile_wrong_type():
    with pytest.raises(TypeError, match=r"road profile x \[m\] must be a real number"):
        RoadProfile(["a", "b"], [0.0, 0.0])
    with pytest.raises(TypeError, match=r"road profile height \[m\] must be a real number"):
        RoadProfile([0.0, 1.0], [0.0, None])
    with pytest.raises(TypeError, match="periods must be an integer"):
        road_profile("C", 100.0, 0.1, 1, periods=2.0)
    with pytest.raises(ValueError, match="periods must be an integer >= 1"):
        road_profile("C", 100.0, 0.1, 1, periods=0)


@pytest.mark.parametrize("speed", [0.0, -5.0, math.nan, math.inf])
def test_bad_speed(par, speed):
    with pytest.raises(ValueError, match=r"speed U \[m/s\]"):
        MassImbalance(0.1, "front").signals(par, speed, T)
    with pytest.raises(ValueError, match=r"speed U \[m/s\]"):
        Eccentricity(0.1, "front").harmonics(par, speed)


@pytest.mark.parametrize("t,match", [
    ([0.0, 0.1, 0.1, 0.3], "strictly increasing"),
    ([0.0, 0.2, 0.1], "strictly increasing"),
    ([0.0, 0.1, 0.25, 0.3], "evenly spaced"),
    ([0.0], "at least 2 points"),
    ([0.0, math.nan], "finite"),
])
def test_bad_time_grid(par, t, match):
    with pytest.raises(ValueError, match=rf"timepts \[s\].*{match}|{match}"):
        MassImbalance(0.1, "front").signals(par, 10.0, t)


def test_time_grid_messages_print_plain_numbers(par):
    # Values print as plain numbers, not numpy reprs such as np.float64(0.1).
    msg = _message(ValueError, check_time_grid, np.array([0.0, 0.1, 0.1, 0.3]))
    assert msg.endswith("t[2] = 0.1 <= t[1] = 0.1") and "np." not in msg
    msg = _message(ValueError, check_time_grid, np.array([0.0, 0.1, 0.25, 0.3]))
    assert "np." not in msg and "t[2] - t[1] = 0.15 s" in msg


@pytest.mark.parametrize("t", [["a", "b"], [0.0, None], [0.0, 1j], [False, True], "0 1",
                               np.array(["0.0", "0.1"])])
def test_time_grid_wrong_type(par, t):
    with pytest.raises(TypeError, match=r"timepts \[s\] must be a real number or an array"):
        check_time_grid(t)
    with pytest.raises(TypeError, match=r"timepts \[s\]"):
        MassImbalance(0.1, "front").signals(par, 10.0, t)


def test_float32_time_grid_accepted():
    # A float32 grid is evenly spaced only to its own resolution: at t = 10 s a
    # float32 ulp is 9.5e-7 s, about 1 % of the 1e-4 s step. It is accepted and
    # returned as the float64 grid it rounds, which differs from it by at most
    # half a float32 ulp (reference: the float32 rounding of the exact grid).
    t32 = np.linspace(0, 10, 100001).astype(np.float32)
    t = check_time_grid(t32)
    assert t.dtype == np.float64
    exact = np.linspace(0, 10, 100001)
    np.testing.assert_allclose(t, exact, rtol=0, atol=1e-13)
    half_ulp = 0.5 * np.spacing(np.float32(10.0))
    assert np.max(np.abs(t - t32.astype(float))) <= half_ulp
    # still strict where the float32 grid really is uneven: one step 10 % long
    bad = exact.copy()
    bad[50000:] += 1e-5
    with pytest.raises(ValueError, match="evenly spaced.*float32 grid"):
        check_time_grid(bad.astype(np.float32))
    # a float64 grid keeps its values exactly
    assert check_time_grid(exact) is not exact
    np.testing.assert_array_equal(check_time_grid(exact), exact)


def test_road_profile_copies_and_freezes_its_arrays():
    # The profile holds private read-only copies: changing the caller's arrays
    # later cannot bypass the validation (it used to alias them: r.x is x).
    par = mc.MotorcycleParameters.paper()
    x = np.array([0.0, 1.0, 2.0])
    h = np.array([0.0, 0.01, 0.0])
    road = RoadProfile(x, h)
    assert road.x is not x and road.height is not h
    x[1] = 5.0  # now non-increasing in the caller's array
    h[1] = np.nan
    np.testing.assert_array_equal(road.x, [0.0, 1.0, 2.0])
    np.testing.assert_array_equal(road.height, [0.0, 0.01, 0.0])
    with pytest.raises(ValueError, match="read-only"):
        road.x[1] = 5.0
    with pytest.raises(ValueError, match="read-only"):
        road.height[0] = 1.0
    # Reference: linear interpolation between the samples, by hand.
    sig = road.signals(par, 1.0, [0.5, 1.5])
    np.testing.assert_allclose(sig.values["zg_f"], [0.005, 0.005], rtol=1e-15)


def test_bad_road_profile():
    with pytest.raises(ValueError, match="strictly increasing"):
        RoadProfile([0.0, 0.0, 1.0], [0.0, 0.1, 0.2])
    with pytest.raises(ValueError, match="equal length"):
        RoadProfile([0.0, 1.0], [0.0])
    with pytest.raises(ValueError, match="extend must be"):
        RoadProfile([0.0, 1.0], [0.0, 0.0], extend="wrap")
