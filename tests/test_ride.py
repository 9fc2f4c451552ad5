"""Ride comfort of the model: random-road a_w in closed form, nonuniformity verdicts, Fig 9."""

import math

import numpy as np
import pytest

import motocontrol as mc
from motocontrol import comfort
from motocontrol.paper import FIG9_CLAIMS, PAPER_SPEEDS_KMH, fig9_study, nonuniformity_cases


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


def test_closed_form_aw_equals_long_time_simulation(model):
    # Reference: issue 4 - the closed-form a_w equals a long time simulation's
    # a_w within 5 %. A seeded class C synthetic road (ISO 8608 band), run
    # twice over so the second period is steady; Wk applied to the steady
    # period as one period of a periodic signal (exact).
    U = mc.kmh(80)
    L, dx = 800.0, 0.05
    road = mc.RoadProfile.iso8608("C", L, dx, seed=7, periods=2)
    dt = 1.0 / 1000.0
    T = L / U
    t = np.arange(0.0, 2 * T, dt)
    res = mc.simulate(model, road, U, t, outputs=["z_saddle_ddot"])
    steady = t >= t[-1] - T + dt
    n = int(round(T / dt))
    y = res.outputs[0][-n:]
    a_time = comfort.weighted_rms(y, 1.0 / dt, "Wk", periodic=True)
    closed = mc.random_road_comfort(model, "C", U, "z_saddle_ddot", h2=False).a_w
    assert a_time == pytest.approx(closed, rel=0.05)
    assert steady.sum() >= n - 1


def test_frequency_integral_and_h2_routes_agree(model):
    # Two independent routes to the same number (exact delay on a refined
    # grid vs Lyapunov with a Pade delay): their difference is the Pade and
    # quadrature error, stated to be below 1e-4 relative.
    for v in (50.0, 120.0):
        r = mc.random_road_comfort(model, "B", mc.kmh(v))
        assert abs(r.h2_difference) < 1e-4, r
        assert r.a_w < r.a_w_unlimited  # the ISO band leaves some power out


def test_road_response_scales_with_class(model):
    # Closed form: Gd(n0) quadruples from one ISO 8608 class to the next, so
    # every RMS doubles (linear model).
    b = mc.road_response(model, "B", 20.0, ["z_saddle_ddot", "defl_f", "F_tire_r"])
    c = mc.road_response(model, "C", 20.0, ["z_saddle_ddot", "defl_f", "F_tire_r"])
    np.testing.assert_allclose(c.rms, 2 * b.rms, rtol=1e-12)


def test_road_response_low_frequency_limit():
    # Closed form: far below every mode the tire ring follows the road
    # (|H_z_tf/zg_f| -> 1, the rear input does not reach it), so its RMS over
    # that band is the road height RMS, integral of Gd over the band
    # (road.road_height_rms); 2 % covers |H| - 1 at 0.4 Hz.
    model = mc.build_model()
    U = 20.0
    band = (0.011, 0.02)  # 0.22-0.4 Hz, far below the 1.9 Hz bounce
    r = mc.road_response(model, "D", U, ["z_tf"], n_range=band)
    ref = mc.road.road_height_rms("D", *band)
    assert r["z_tf"] == pytest.approx(ref, rel=0.02)


def test_fig9_study_structure_and_closed_form(model):
    study = fig9_study(model, record_s=None)
    assert len(study.rows) == 6 * 3
    # Reference: closed form of one row - a 2 mm front eccentricity at 50 km/h
    # excites f = U/(2 pi R_f) = 6.29 Hz (6.3 Hz band), band RMS = |H(jW)| Z_e/sqrt(2).
    row = study.row("z_e 2 mm", 50.0)
    U = mc.kmh(50)
    W = U / model.params.R_f
    assert row.frequency_hz == pytest.approx(W / (2 * np.pi), rel=1e-12)
    assert row.band_hz == 6.3
    H = mc.frf(model, [W], outputs=["z_ddot"], inputs=["e_f"]).frdata[0, 0, 0]
    assert row.band_rms == pytest.approx(abs(H) * 0.002 / math.sqrt(2), rel=1e-12)
    # the verdict against the reduced comfort boundary at the band's nominal frequency
    rc = [mc.iso2631_1978_boundary(6.3, h, "reduced_comfort") for h in (1.0, 2.5)]
    assert rc[1] < row.band_rms < rc[0]
    assert row.exposure.verdict == "between the 1 h and 2.5 h reduced comfort boundaries"
    # out-of-roundness: twice the wheel frequency
    assert study.row("a_f 1.01 R_f", 80.0).frequency_hz == pytest.approx(20.14, abs=0.005)
    text = study.table()
    assert "reduced comfort" in text and "z_e 2 mm" in text
    assert len(study.comparisons) == len(FIG9_CLAIMS)
    for c in study.comparisons:
        assert c.explanation  # every claim gets an agreement or an explanation


def test_fig9_transient_record(model):
    # A forced response from rest (zero tire damping, 4 s) gives nearly the
    # steady-state band RMS: the transients are not what separates us from the paper.
    study = fig9_study(model, record_s=4.0)
    row = study.row("z_e 2 mm", 80.0)
    assert row.band_rms_transient == pytest.approx(row.band_rms, rel=0.05)


def test_evaluation_point_selectable(model):
    # z'' + x mu'' at x = x_saddle equals the model's z_saddle_ddot output.
    par = model.params.replace(x_saddle=-0.3)
    m2 = mc.build_model(par)
    ex = mc.Eccentricity(0.001, "front")
    a = mc.nonuniformity_comfort(m2, ex, mc.kmh(80), point=-0.3)
    b = mc.nonuniformity_comfort(m2, ex, mc.kmh(80), point="z_saddle_ddot")
    np.testing.assert_allclose(a.amplitudes, b.amplitudes, rtol=1e-12)
    c = mc.nonuniformity_comfort(m2, ex, mc.kmh(80), point="z_ddot")
    assert not np.allclose(a.amplitudes, c.amplitudes)


def test_comfort_map(model):
    speeds = mc.kmh(np.linspace(30, 150, 25))
    cases = {"1 mm": mc.Eccentricity(0.001, "front"), "2 mm": mc.Eccentricity(0.002, "front")}
    cmap = mc.comfort_map(model, cases, speeds)
    assert cmap.exposure_h.shape == (2, 25) and cmap.a_w.shape == (2, 25)
    # Linear model: doubling the run-out doubles a_w everywhere ...
    np.testing.assert_allclose(cmap.a_w[1], 2 * cmap.a_w[0], rtol=1e-12)
    # ... and never lengthens the allowed exposure.
    assert np.all(cmap.exposure_h[1] <= cmap.exposure_h[0])
    one = mc.nonuniformity_comfort(model, cases["2 mm"], speeds[7])
    assert cmap.a_w[1, 7] == pytest.approx(one.a_w, rel=1e-12)
    assert cmap.exposure_h[1, 7] == pytest.approx(one.exposure.exposure_h, rel=1e-12)
    # a_w of a line spectrum: closed form |W(f)| A/sqrt(2) for one line
    W = abs(mc.weighting_response("Wk", [2 * np.pi * one.frequencies_hz[0]])[0])
    assert one.a_w == pytest.approx(W * abs(one.amplitudes[0]) / math.sqrt(2), rel=1e-12)


def test_paper_cases_at_paper_speeds(model):
    for case in nonuniformity_cases():
        for v in PAPER_SPEEDS_KMH:
            r = mc.nonuniformity_comfort(model, case.excitations, mc.kmh(v))
            assert r.exposure.relation in ("=", "<", ">=")


def test_bad_comfort_input(model):
    with pytest.raises(ValueError, match="road_class must be one of"):
        mc.road_response(model, "Z", 20.0)
    with pytest.raises(ValueError, match="weighting must be one of"):
        mc.road_response(model, "C", 20.0, weighting="Wz")
    with pytest.raises(ValueError, match=r"speed U \[m/s\]"):
        mc.random_road_comfort(model, "C", -3.0)
    with pytest.raises(ValueError, match=r"n_range \[cycles/m\]"):
        mc.road_response(model, "C", 20.0, n_range=(0.5, 0.1))
    with pytest.raises(ValueError, match="unknown output"):
        mc.road_response(model, "C", 20.0, ["nope"])
    with pytest.raises(ValueError, match="kind must be one of"):
        mc.comfort_map(model, {"a": mc.Eccentricity(0.001, "front")}, [20.0], kind="comfy")
    with pytest.raises(ValueError, match="point must be an output name or a position"):
        mc.nonuniformity_comfort(model, mc.Eccentricity(0.001, "front"), 20.0, point=math.nan)


def test_fig9_bad_record_length(model):
    with pytest.raises(ValueError, match=r"record_s \[s\] = 1.0 is too short for the 6.3 Hz band"):
        fig9_study(model, record_s=1.0)
    with pytest.raises(ValueError, match=r"record_s \[s\] must be a positive number"):
        fig9_study(model, record_s=-2.0)
