"""The stated limits hold everywhere, with one message: speeds, exposures, angles, sizes.

No physics is computed here; the references are the limits as
:mod:`motocontrol.limits` and ISO 2631:1978 state them (boundaries from 1 min
to 24 h).
"""

import math
import time
import warnings

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import motocontrol as mc
from motocontrol import limits, standards, study
from motocontrol.cli import main

P = mc.MotorcycleParameters.paper()
IMB = mc.MassImbalance(0.02, "front")
NU = [study.Nonuniformity("imbalance", "front", study.Uniform(0.0, 0.02))]


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


# ------------------------------------------------------------------ speeds
def _speed_users(model):
    return {
        "random_road_comfort": lambda u: mc.random_road_comfort(model, "C", u),
        "road_response": lambda u: mc.road_response(model, "C", u),
        "steady_state": lambda u: mc.steady_state(model, IMB, u),
        "nonuniformity_comfort": lambda u: mc.nonuniformity_comfort(model, IMB, u),
        "wheelbase_frf": lambda u: mc.wheelbase_frf(model, u, [1.0]),
        "monte_carlo": lambda u: study.monte_carlo(4, speeds=[u], nonuniformities=NU),
    }


@settings(max_examples=25, deadline=None)
@given(speed=st.one_of(st.floats(min_value=5e-324, max_value=limits.MIN_SPEED * 0.999),
                       st.floats(min_value=limits.MAX_SPEED * 1.001, max_value=1e308),
                       st.sampled_from([0.0, -1.0, math.nan, math.inf])))
def test_a_speed_outside_the_stated_range_is_refused_by_every_analysis(model, speed):
    # the regression: 5e-324 m/s raised ZeroDivisionError inside random_road_comfort
    for name, f in _speed_users(model).items():
        with pytest.raises(ValueError, match=r"speed U \[m/s\]"):
            f(speed)


def test_the_smallest_speed_is_accepted(model):
    assert np.isfinite(mc.random_road_comfort(model, "C", limits.MIN_SPEED, h2=False).a_w)


# ------------------------------------------------------------------ exposure times
def _exposure_users(model):
    batch = mc.ModelBatch([P])
    bc = mc.batch_comfort(batch, IMB, [mc.kmh(80)])
    nc = mc.nonuniformity_comfort(model, IMB, mc.kmh(80))
    return {
        "iso2631_1978_boundary": lambda t: standards.iso2631_1978_boundary(6.3, t,
                                                                          "reduced_comfort"),
        "tolerance_spec": lambda t: study.tolerance_spec(model, speeds=[mc.kmh(80)],
                                                         exposure_h=t),
        "monte_carlo": lambda t: study.monte_carlo(4, speeds=[mc.kmh(80)], nonuniformities=NU,
                                                   boundaries_h=(8.0, t)),
        "BatchComfort.below": lambda t: bc.below(t),
        "NonuniformityComfort.plot": lambda t: nc.plot(exposures_h=[t]),
    }


@pytest.fixture(scope="module")
def exposure_users(model):
    return _exposure_users(model)


@settings(max_examples=20, deadline=None)
@given(t=st.one_of(st.floats(min_value=24.0 * (1 + 1e-9), max_value=1e300),
                   st.floats(min_value=-1e300, max_value=(1 / 60) * (1 - 1e-9)),
                   st.sampled_from([math.nan, math.inf])))
def test_an_exposure_time_outside_the_standard_is_refused_everywhere(exposure_users, t):
    # the regression: boundaries_h = [1e9] reported P = 0 at every speed (each
    # exposure is clipped at 24 h) while exposure_h = 25 was refused
    import matplotlib.pyplot as plt

    for name, f in exposure_users.items():
        with pytest.raises(ValueError, match=r"outside the ISO 2631:1978 boundaries, 1 min"):
            f(t)
    plt.close("all")


@pytest.mark.parametrize("section, key, value", [
    ("[monte_carlo]\nsamples = 4\n[[monte_carlo.nonuniformity]]\nkind = \"imbalance\"\n"
     "wheel = \"front\"\namplitude = 0.01\n", "boundaries_h", "[1e9]"),
    ("[tolerance]\n", "exposure_h", "25"),
])
def test_a_study_file_takes_the_same_rule(tmp_path, capsys, section, key, value):
    text = "[speeds]\nkmh = [80.0]\n" + section.replace(
        "[monte_carlo]\n", f"[monte_carlo]\n{key} = {value}\n").replace(
        "[tolerance]\n", f"[tolerance]\n{key} = {value}\n")
    path = tmp_path / "s.toml"
    path.write_text(text, encoding="utf-8")
    assert main(["study", str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "outside the ISO 2631:1978 boundaries, 1 min" in err and key in err
    assert not (tmp_path / "o").exists()


# ------------------------------------------------------------------ sizes
def test_a_mounting_scan_has_the_study_files_bound(model, tmp_path, capsys):
    # the regression: n_angles = 10**9 still ran at 120 s
    t0 = time.monotonic()
    with pytest.raises(ValueError, match=r"n_angles must be at most 100000") as lib:
        study.match_mounting(model, imbalance_kg=0.05, runout_m=0.0005, wheel="front",
                             speeds=[mc.kmh(80)], n_angles=10 ** 9)
    assert time.monotonic() - t0 < 1.0
    path = tmp_path / "s.toml"
    path.write_text("[speeds]\nkmh = [80.0]\n[mounting]\nwheel = \"front\"\nimbalance_kg = "
                    "0.05\nrunout_m = 0.0005\nn_angles = 1000000000\n", encoding="utf-8")
    assert main(["study", str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert str(lib.value) in capsys.readouterr().err  # the same message


def test_a_monte_carlo_has_the_study_files_bound(tmp_path, capsys):
    # the regression: numpy's MemoryError "Unable to allocate 14.6 TiB"
    t0 = time.monotonic()
    with pytest.raises(ValueError, match=r"samples x speeds = 1000000000000 x 1 is more "
                                         r"results than a Monte Carlo holds") as lib:
        study.monte_carlo(10 ** 12, speeds=[mc.kmh(80)], nonuniformities=NU)
    assert time.monotonic() - t0 < 1.0
    path = tmp_path / "s.toml"
    path.write_text("[speeds]\nkmh = [80.0]\n[monte_carlo]\nsamples = 1000000000000\n"
                    "[[monte_carlo.nonuniformity]]\nkind = \"imbalance\"\nwheel = \"front\"\n"
                    "amplitude = 0.01\n", encoding="utf-8")
    assert main(["study", str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    assert str(lib.value) in capsys.readouterr().err


# ------------------------------------------------------------------ values
@pytest.mark.parametrize("kw, words", [
    (dict(amplitude=math.nan), "imbalance amplitude [kg] must be finite"),
    (dict(amplitude=math.inf), "imbalance amplitude [kg] must be finite"),
    (dict(amplitude=0.02, angle=math.inf), "imbalance angle [rad] must be finite"),
    (dict(amplitude=0.02, angle=1e300), "within +-1e+06 rad"),
    (dict(amplitude=0.02, angle=study.Uniform(0.0, 1e300)), "within +-1e+06 rad"),
    (dict(amplitude=study.Uniform(-0.1, 0.1, relative=True), nominal=-0.02),
     "nominal [kg] (the amplitude a relative distribution refers to) must be positive"),
    (dict(amplitude=0.02, nominal=0.02), "nominal would be ignored"),
])
def test_a_nonuniformity_refuses_values_that_mean_nothing(kw, words):
    # the regressions: NaN and inf were accepted and failed later as "weights must be
    # 64 finite numbers"; nominal = -0.02 was accepted and recorded
    with pytest.raises(ValueError) as err:
        study.Nonuniformity("imbalance", "front", **kw)
    assert words in str(err.value)


@pytest.mark.parametrize("make", [
    lambda a: mc.MassImbalance(0.02, "front", angle=a),
    lambda a: mc.Eccentricity(0.001, "front", angle=a),
    lambda a: mc.same_position_angles(a),
])
@pytest.mark.parametrize("angle", [math.nan, math.inf, 1e300, -2e6])
def test_an_excitation_angle_is_finite_and_bounded(make, angle):
    with pytest.raises(ValueError, match=r"\[rad\] must be finite and within \+-1e\+06 rad"):
        make(angle)


def test_a_steady_state_waveform_needs_finite_times(model):
    ss = mc.steady_state(model, IMB, mc.kmh(80), outputs=["z_ddot"])
    with pytest.raises(ValueError, match=r"timepts \[s\] must be finite"):
        ss.signal([0.0, float("nan")])


def test_nothing_to_excite_is_refused(model):
    with pytest.raises(ValueError, match="excitations is empty"):
        mc.steady_state(model, [], mc.kmh(80))
    with pytest.raises(ValueError, match="excitations is empty"):
        mc.batch_comfort(mc.ModelBatch([P]), [], [mc.kmh(80)])
    with pytest.raises(ValueError, match="excitations is empty"):
        mc.nonuniformity_comfort(model, [], mc.kmh(80))
    with pytest.raises(ValueError, match="the batch is empty"):
        mc.ModelBatch({}, base=P)  # as its docstring promises


def test_a_byte_order_mark_is_not_content(tmp_path):
    path = tmp_path / "s.toml"
    path.write_bytes(b"\xef\xbb\xbf" + b"seed = 4\n[speeds]\nkmh = [80.0]\n[tolerance]\n")
    from motocontrol.study.plan import read_plan

    assert read_plan(path).seed == 4  # the regression: "invalid TOML" at the mark


def test_a_tolerance_at_walking_pace_writes_no_warning(tmp_path):
    # the regression: matplotlib's "identical low and high xlims" warning on stderr
    path = tmp_path / "s.toml"
    path.write_text("[speeds]\nkmh = [0.5]\n[tolerance]\n", encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert main(["study", str(path), "--out", str(tmp_path / "o"), "--quiet"]) == 0
