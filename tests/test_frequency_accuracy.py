"""Accuracy of the frequency domain: exact up to the accepted limit against a
high-precision reference, frequencies above it refused, and the Pade
default's stated tolerance. Discrete-time systems are in
tests/test_discrete_time.py.

References: ``C (j w I - A)^-1 B + D + j w E`` of the model's own realization
(:meth:`MotorcycleModel.realization`, the float64 matrices taken as exact),
solved with mpmath at 50 significant digits; the exact Eq 19 response
(:func:`motocontrol.wheelbase_frf`, itself checked against that reference).
"""

import math

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol.systems import lti_frf
from motocontrol.wheelbase import pade_sections
from motocontrol.limits import MAX_FREQUENCY_HZ, MAX_OMEGA, PADE_BAND_HZ, PADE_TOL

mpmath = pytest.importorskip("mpmath")

from _mp_linear import mp_response  # noqa: E402 - tests/_mp_linear.py

OUTPUTS = ["z_ddot", "mu_ddot", "z_saddle_ddot", "z_wr_ddot", "z", "mu", "z_tf", "F_tire_f",
           "F_tire_r", "defl_r", "defl_f_dot"]
INPUTS = ["zg_f", "zg_r", "e_r", "F_tf", "u_r"]
# 0.1 Hz to the accepted limit, about two points per decade.
FREQ_HZ = np.logspace(-1, math.log10(MAX_FREQUENCY_HZ), 19)
TOL = 1e-9  # the issue's requirement, relative to each channel's peak over the grid


def _mp_response(A, B, C, D, E, omega, dps=50):
    """C (j w I - A)^-1 B + D + j w E with mpmath at ``dps`` digits, shape (p, m, nf)."""
    return mp_response(A, B, C, D, E, omega, dps)  # tests/_mp_linear.py


def _model_reference(model, omega, outputs, inputs):
    _, A, B, C, D, E = model.realization(outputs)
    cols = [mc.INPUTS.index(u) for u in inputs]
    return _mp_response(A, B[:, cols], C, D[:, cols], E[:, cols], omega)


def _channel_error(H, ref):
    """Largest error of each channel divided by its peak magnitude over the grid."""
    peak = np.abs(ref).max(axis=-1)
    err = np.abs(H - ref).max(axis=-1)
    return np.where(peak > 0, err / np.where(peak > 0, peak, 1.0), err)


_TREAD = dict(c_tvf=200.0, c_tvr=200.0)


@pytest.fixture(scope="module", params=[("absolute", False), ("absolute", True),
                                        ("paper", False), ("paper", True)],
                ids=["absolute", "absolute-tread", "paper", "paper-tread"])
def case(request):
    coupling, tread = request.param
    par = mc.MotorcycleParameters.paper()
    if tread:
        par = par.replace(**_TREAD)
    model = mc.build_model(par, coupling=coupling)
    omega = 2 * np.pi * FREQ_HZ
    return model, omega, _model_reference(model, omega, OUTPUTS, INPUTS)


@pytest.mark.parametrize("method", ["auto", "modal", "solve"])
def test_frf_exact_up_to_the_limit(case, method):
    # Fails on the base commit: the modal sum cancels at high frequency
    # (z_ddot/zg_f 1.6e-2 wrong at 100 kHz, 200x at 1 MHz).
    model, omega, ref = case
    H, _, _ = mc.frf_array(model, omega, OUTPUTS, INPUTS, method=method)
    assert np.all(np.isfinite(H))
    assert _channel_error(H, ref).max() <= TOL
    # Each decade requested alone (the channel peak over that decade only).
    for lo in range(1, 8):
        k = (FREQ_HZ >= 10.0**lo) & (FREQ_HZ <= 10.0 ** (lo + 1) * 1.0001)
        Hk, _, _ = mc.frf_array(model, omega[k], OUTPUTS, INPUTS, method=method)
        assert _channel_error(Hk, ref[..., k]).max() <= TOL, (lo, method)


def test_issue_case_z_ddot_at_1_mhz():
    # The issue's CLI case: frf --coupling absolute --output z_ddot --fmin 1e5 --fmax 1e6
    # --points 2 printed 1.26e-8 at 1 MHz, exact 6.19e-11 (mpmath).
    model = mc.build_model(coupling="absolute")
    omega = 2 * np.pi * np.array([1e5, 1e6])
    ref = _model_reference(model, omega, ["z_ddot"], ["zg_f"])
    H = mc.frf(model, omega, ["z_ddot"], ["zg_f"]).complex.reshape(1, 1, -1)
    assert abs(abs(ref[0, 0, 1]) - 6.19e-11) < 0.01e-11
    np.testing.assert_allclose(H, ref, rtol=1e-12, atol=0)


def test_wheelbase_frf_exact_at_high_frequency():
    # Eq 19 from the mpmath responses to zg_r and zg_f.
    model = mc.build_model(coupling="absolute")
    U = mc.kmh(80)
    omega = 2 * np.pi * np.array([1e3, 1e4, 1e5, 1e6, 1e7])
    ref = _model_reference(model, omega, ["z_saddle_ddot", "defl_f"], ["zg_r", "zg_f"])
    exact = ref[:, 1] + ref[:, 0] * np.exp(-1j * omega * model.params.p / U)
    H = mc.wheelbase_frf(model, U, omega, ["z_saddle_ddot", "defl_f"]).complex[:, 0]
    assert _channel_error(H, exact).max() <= TOL


def test_lti_frf_of_closed_loop_exact_up_to_the_limit():
    # lti_frf (closed loops, road_response) against mpmath of the loop's own matrices.
    model = mc.build_model()
    loop = cd.close_loop(model, cd.skyhook(2000.0))
    sys = loop.system
    rows = [sys.output_labels.index(o) for o in ("z_saddle_ddot", "defl_r", "z_wr_ddot", "u_r")]
    cols = [sys.input_labels.index(u) for u in ("zg_r", "zg_f", "F_tf")]
    A, B, C, D = sys.A, sys.B[:, cols], sys.C[rows], sys.D[np.ix_(rows, cols)]
    omega = 2 * np.pi * FREQ_HZ
    ref = _mp_response(A, B, C, D, np.zeros_like(D), omega)
    H = lti_frf(A, B, C, D, omega)
    assert _channel_error(H, ref).max() <= TOL
    for lo in range(1, 8):
        k = (FREQ_HZ >= 10.0**lo) & (FREQ_HZ <= 10.0 ** (lo + 1) * 1.0001)
        Hk = lti_frf(A, B, C, D, omega[k])
        assert _channel_error(Hk, ref[..., k]).max() <= TOL, lo


def test_frequencies_above_the_limit_are_refused():
    model = mc.build_model()
    for fn in (lambda w: mc.frf(model, w, ["z_ddot"], ["zg_f"]),
               lambda w: mc.frf_array(model, w, ["z_ddot"], ["zg_f"]),
               lambda w: mc.wheelbase_frf(model, 20.0, w, ["z_ddot"]),
               lambda w: mc.pade_error(0.07, w, order=6)):
        fn(np.array([1.0, MAX_OMEGA]))  # the limit itself is accepted
        with pytest.raises(ValueError, match=r"omega \[rad/s\] must be at most 6\.28319e\+08 "
                                             r"rad/s \(1e\+08 Hz.*omega\[1\] = 1e\+09"):
            fn(np.array([1.0, 1e9]))


def test_pade_order_and_sections_bounded():
    # The base commit raised ZeroDivisionError (order 1000) or ran out of memory (sections).
    model = mc.build_model()
    with pytest.raises(ValueError, match="Pade order must be at most 20"):
        mc.pade_error(0.07, [1.0], order=1000)
    with pytest.raises(ValueError, match="Pade sections must be at most 64"):
        mc.wheelbase_system(model, 20.0, 6, sections=1000)
    with pytest.raises(ValueError, match="Pade order must be at most 20"):
        mc.wheelbase_system(model, 20.0, 21)


# ------------------------------------------------------------- Pade default
def test_wheelbase_system_default_at_low_speed_meets_the_delay_tolerance():
    # At 20 km/h the default needs 32 sections (212 states); the output check below
    # is too slow there for the suite (dense solves of a 212-state cascade), so this
    # checks the rule itself: the delay error within PADE_TOL over the band, with
    # the fewest sections (Reference: pade_error, the closed form of the delay error).
    model = mc.build_model()
    U = mc.kmh(20.0)
    sys = mc.wheelbase_system(model, U, outputs=["z_saddle_ddot"])
    rep = sys.pade_error
    w = 2 * np.pi * np.logspace(np.log10(PADE_BAND_HZ[0]), np.log10(PADE_BAND_HZ[1]), 400)
    tau = model.params.p / U
    assert mc.pade_error(tau, w, order=6, sections=rep.delay.sections).max_error <= PADE_TOL
    assert mc.pade_error(tau, w, order=6, sections=rep.delay.sections - 1).max_error > PADE_TOL
    assert sys.nstates == 20 + 6 * rep.delay.sections


@pytest.mark.parametrize("kmh", [50.0, 80.0, 140.0, 200.0])
def test_wheelbase_system_default_meets_its_tolerance(kmh):
    # Fails on the base commit: order 6, one section, 12 % of the peak at 80 km/h.
    # Reference: the exact Eq 19 response (wheelbase_frf) over the stated band.
    model = mc.build_model()
    U = mc.kmh(kmh)
    outs = ["z_saddle_ddot", "z_ddot", "mu_ddot", "defl_f", "z_wf_ddot"]
    sys = mc.wheelbase_system(model, U, outputs=outs)
    f = np.logspace(np.log10(PADE_BAND_HZ[0]), np.log10(PADE_BAND_HZ[1]), 300)
    w = 2 * np.pi * f
    exact = mc.wheelbase_frf(model, U, w, outs).complex[:, 0]
    k = sys.input_labels.index("zg")
    approx = lti_frf(sys.A, sys.B[:, [k]], sys.C, sys.D[:, [k]], w)[:, 0]
    H, _, _ = mc.frf_array(model, w, outs, ["zg_r"])
    rear_peak = np.abs(H[:, 0]).max(axis=1)
    err = np.abs(approx - exact).max(axis=1)
    # The stated tolerance: within PADE_TOL of the rear-input peak (delay error <= PADE_TOL) ...
    assert np.all(err <= PADE_TOL * rear_peak * (1 + 1e-6))
    # ... which here is also within PADE_TOL of each channel's peak.
    assert np.all(err <= PADE_TOL * np.abs(exact).max(axis=1))
    rep = sys.pade_error
    assert rep.outputs == tuple(outs) and rep.band_hz == PADE_BAND_HZ and rep.tol == PADE_TOL
    assert rep.delay.order == 6 and rep.delay.max_error <= PADE_TOL
    assert sys.nstates == 20 + 6 * rep.delay.sections
    # The reported output error is the measured one (its grid is 400 points, this one 300).
    np.testing.assert_allclose(rep.output_error, err / np.abs(exact).max(axis=1), rtol=0.05)
    # Fewest sections: one fewer misses the tolerance.
    if rep.delay.sections > 1:
        fewer = mc.pade_error(model.params.p / U, 2 * np.pi * np.logspace(
            np.log10(PADE_BAND_HZ[0]), np.log10(PADE_BAND_HZ[1]), 400),
            order=6, sections=rep.delay.sections - 1)
        assert fewer.max_error > PADE_TOL


def test_wheelbase_system_80_kmh_issue_case():
    model = mc.build_model()
    sys = mc.wheelbase_system(model, mc.kmh(80), outputs=["z_saddle_ddot"])
    assert sys.pade_error.output_error[0] < PADE_TOL
    # the one-section system of the base commit's default is reported, not hidden
    old = mc.wheelbase_system(model, mc.kmh(80), 6, ["z_saddle_ddot"], sections=1,
                              band_hz=(1.0, 30.0))
    assert old.pade_error.output_error[0] > 0.1


def test_pade_sections_rule_and_errors():
    w = 2 * np.pi * np.linspace(1, 30, 100)
    res = pade_sections(0.068, w)
    assert res.max_error <= PADE_TOL
    assert mc.pade_error(0.068, w, order=6, sections=res.sections - 1).max_error > PADE_TOL
    with pytest.raises(ValueError, match="no number of Pade sections up to 2"):
        pade_sections(0.5, w, 1e-6, max_sections=2)
    with pytest.raises(ValueError, match=r"tol .* must lie in \(0, 2\)"):
        pade_sections(0.068, w, 0.0)
    with pytest.raises(ValueError, match=r"band_hz \[Hz\] must be"):
        mc.wheelbase_system(mc.build_model(), 20.0, band_hz=(30.0, 1.0))


def test_pade_error_of_a_very_long_delay_is_finite_and_bounded():
    # the Pade coefficients of a 1e300 s delay overflow; the error is then evaluated in
    # the scaled variable s tau: |P| = 1 (diagonal Pade, all-pass) and |exp(-j w tau)| = 1,
    # so 0 <= error <= 2 (closed form); where both evaluations work they agree
    w = np.array([1.0, 10.0, 1e3])
    e = mc.wheelbase.pade_error(1e300, w, order=8)
    assert np.all(np.isfinite(e.error)) and np.all(e.error <= 2.0 + 1e-12)
    s = 1j * 2 * np.pi * np.linspace(1.0, 80.0, 30)
    num, den = control.pade(0.07, 8)
    np.testing.assert_allclose(mc.wheelbase._unit_pade(8, s * 0.07),
                               np.polyval(num, s) / np.polyval(den, s), rtol=1e-12, atol=1e-13)
