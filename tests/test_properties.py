"""Property tests (hypothesis): random physical motorcycles around the paper's.

Every property is checked on random parameter sets within +-50 % of the
paper's (each field scaled independently; ``b`` a random fraction of the
wheelbase), both couplings, random tire damping and saddle position.

The runs are reproducible: ``derandomize=True`` (examples derived from the
test itself, no random seed), no example database, and a bounded number of
examples per property; the whole file runs in about 10-20 s.

References
----------
* M, K symmetric positive definite and C symmetric positive semidefinite:
  each is a sum of ``value a a^T`` terms with value > 0 (>= 0 for dampers);
  checked by Cholesky and eigenvalues, tolerance ``1e-12 * ||C||``.
* Poles in the closed left half plane: a passive system (energy only
  dissipated); ``Re(lambda) <= 1e-9 max|lambda|`` (round-off of the
  eigen-solver, about eps ||A||, on the undamped torsional modes).
* Frequency response: ``C (j w I - A)^-1 B + D + j w E`` solved independently
  in 40-digit arithmetic (mpmath, tests/_mp_linear.py), at frequencies up to 1 kHz (this file
  keeps to <= 1 kHz; the accuracy at higher frequencies is the subject of
  tests/test_frequency_accuracy.py). Tolerance ``FRF_RTOL`` = 1e-8 of the
  channel's peak over the frequencies checked (see its comment).
* Steady state: the input amplitudes written out from Eqs 21-28 (imbalance
  torque ``-j m R^2 W^2 e^{j theta}`` and force ``-m R W^2 e^{j theta}``,
  run-out ``Z e^{-j alpha}``, out-of-roundness force ``(k_v + m_T W^2) c_k``
  with ``c_k`` from a direct quadrature of Eq 26) times the frequency
  response; tolerance 1e-12 relative to the largest amplitude.
* Long simulation: with tire damping, the response from rest converges to the
  steady state; after ``T = 14 / sigma_min`` (sigma_min the slowest decay rate
  of the modes the inputs reach) the transient is below ``e^-14 = 8e-7`` of
  its start, and a 5 kHz first-order-hold grid represents the 2-60 Hz input
  to ``(w dt)^2/8 < 2e-4``; tolerance 1e-3 of the output's peak.
* TOML: ``to_toml`` writes ``repr``-exact floats, so the round trip is ``==``.
* Fuzz: every field with {negative, zero, NaN, inf, huge int, 1e300, 1e-300,
  str, bool, None, list} is either refused naming that field, or accepted
  and then the model, its modal table and one steady state are finite.
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
mpmath = pytest.importorskip("mpmath")

from hypothesis import HealthCheck, Phase, example, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import motocontrol as mc  # noqa: E402
from motocontrol import PARAMETER_INFO, MotorcycleParameters  # noqa: E402
from motocontrol.frequency import frf_array  # noqa: E402
from motocontrol.signals import INPUTS  # noqa: E402

from _mp_linear import mp_response  # noqa: E402 - tests/_mp_linear.py

settings.register_profile(
    "motocontrol", derandomize=True, database=None, deadline=None, print_blob=True,
    phases=[Phase.explicit, Phase.generate],  # no shrinking: a failure is reported as found
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.load_profile("motocontrol")

PAPER = MotorcycleParameters.paper()
_TIRE_DAMPING = ("c_theta_r", "c_vr", "c_lr", "c_tvr", "c_theta_f", "c_vf", "c_lf", "c_tvf")
# The rider and frame-point fields do not enter the rigid model's M, C, K: left at
# the shipped values, so that the draws of the other fields stay as they were.
_SCALED = [n for n in PARAMETER_INFO
           if n not in _TIRE_DAMPING + ("b", "x_saddle") + mc.parameters.RIDER_FIELDS]
# Upper ends of the random tire damping [N m s/rad or N s/m]: a few times what
# published rigid-ring tire models use (torsional tens, radial hundreds).
_DAMPING_MAX = {"c_theta_r": 50.0, "c_theta_f": 50.0, "c_vr": 1500.0, "c_vf": 1500.0,
                "c_lr": 1500.0, "c_lf": 1500.0, "c_tvr": 1500.0, "c_tvf": 1500.0}

scale = st.floats(0.5, 1.5)
fraction = st.floats(0.0, 1.0)


@st.composite
def parameter_sets(draw, min_damping: float = 0.0):
    """A physical set within +-50 % of the paper's, random tire damping and saddle."""
    values = {n: getattr(PAPER, n) * draw(scale) for n in _SCALED}
    p = values["p"]
    values["b"] = p * draw(st.floats(0.25, 0.75))  # the paper's b/p is 0.42
    for n in _TIRE_DAMPING:
        lo = min_damping * _DAMPING_MAX[n]
        values[n] = lo + (_DAMPING_MAX[n] - lo) * draw(fraction)
    values["x_saddle"] = -values["b"] + p * draw(fraction)
    values["x_saddle"] = min(max(values["x_saddle"], -values["b"]), p - values["b"])
    return MotorcycleParameters(**values)


couplings = st.sampled_from(mc.COUPLINGS)


# ---------------------------------------------------------------- matrices
@settings(max_examples=40)
@given(parameter_sets(), couplings)
def test_mass_stiffness_positive_definite_damping_semidefinite(par, coupling):
    model = mc.build_model(par, coupling=coupling)
    for name, a in (("M", model.M), ("K", model.K), ("C", model.C)):
        assert np.array_equal(a, a.T), f"{name} not symmetric"
    np.linalg.cholesky(model.M)  # raises unless positive definite
    np.linalg.cholesky(model.K)
    c = np.linalg.eigvalsh(model.C)
    assert c.min() >= -1e-12 * np.abs(c).max()


@settings(max_examples=40)
@given(parameter_sets(), couplings)
def test_poles_in_the_closed_left_half_plane(par, coupling):
    model = mc.build_model(par, coupling=coupling)
    _, A, _, _, _, _ = model.realization(["z"])
    lam = np.linalg.eigvals(A)
    assert np.all(lam.real <= 1e-9 * np.abs(lam).max())


# --------------------------------------------------- frequency response vs mpmath
_OUTPUTS = ["z_ddot", "z_saddle_ddot", "mu", "z_tf", "z_tr_ddot", "F_tire_f", "defl_r_dot",
            "phi_tf_dot"]
_FREQS_HZ = [0.3, 2.0, 17.0, 95.0, 1000.0]  # <= 1 kHz (module notes)
# Relative to the channel peak: 1e-9 over the accepted range (the whole range up
# to 100 MHz is checked against mpmath in tests/test_frequency_accuracy.py;
# here random parameter sets, up to 1 kHz).
FRF_RTOL = 1e-9


# Found by this test: with the modal sums accepted up to 1e3 times the
# channel peak, the rear ring acceleration under the front road (a channel
# through the chassis) came out 1.3e-9 of its peak off at 95 Hz.
_FOUND = dict(
    m_wr=4.990190085807691, I_wr=0.2837519922631247, m_tr=3.7229368404087286,
    I_tr=0.35579999999999995, R_r=0.47643335897372846, k_theta_r=6630.377646472429,
    k_vr=69375.0, k_lr=89439.52185507288, k_tvr=779184.92534095, k_r=29661.23502993645,
    c_r=747.147350582488, m_wf=9.484947231188483, I_wf=0.29469000000000006,
    m_tf=3.3151430260705976, I_tf=0.5575284974553322, R_f=0.2940636615723414,
    k_theta_f=13600.0, k_vf=66400.0, k_lf=79680.0, k_tvf=2250000.0, k_f=13227.738263966843,
    c_f=400.0754257311278, p=1.624134224353536, b=0.5443674480415136, m=151.40087196872824,
    I=87.42095321025644, c_theta_r=30.383292708392602, c_vr=3.33761078778267e-310,
    c_lr=301.46728528267374, c_tvr=558.9132763710164, c_theta_f=25.426549753333433,
    c_vf=259.90481274648107, c_lf=1487.0537388707698, c_tvf=0.015000000000000001,
    x_saddle=0.28136478262995923)


@settings(max_examples=6)
@given(parameter_sets(), couplings)
@example(mc.MotorcycleParameters(**_FOUND), "absolute")
def test_frequency_response_equals_a_40_digit_solve(par, coupling):
    model = mc.build_model(par, coupling=coupling)
    names, A, B, C, D, E = model.realization(_OUTPUTS)
    w = 2 * np.pi * np.array(_FREQS_HZ)
    H, _, _ = frf_array(model, w, list(names), list(INPUTS))
    ref = mp_response(A, B, C, D, E, w, dps=40)  # tests/_mp_linear.py
    peak = np.abs(ref).max(axis=-1, keepdims=True)  # per (output, input) channel
    err = np.abs(H - ref)
    bad = err > FRF_RTOL * peak + 1e-300
    assert not bad.any(), (
        f"max relative error {np.max(err / np.where(peak > 0, peak, 1)):.3g} at "
        f"{[(names[o], INPUTS[i], _FREQS_HZ[k]) for o, i, k in zip(*np.nonzero(bad))][:5]}")


# --------------------------------------------------- steady state from Eqs 21-28
def _eq26_lines(a, b, kmax):
    """c_0 ... c_kmax of Delta R = sqrt(a^2 b^2/(b^2 cos^2 + a^2 sin^2)) - b, by quadrature.

    mpmath's Gauss-Legendre quadrature (degree doubled until its error
    estimate converges; about half the nodes tanh-sinh takes for this
    analytic integrand) at 30 digits (at 20, tanh-sinh's error estimate was
    seen 1e5 too small). Delta R is evaluated without cancellation, as the
    same function written b c^2 (a - b)(a + b) / (D (a + D)) with
    D = sqrt(b^2 c^2 + a^2 s^2), c, s = cos x, sin x (a - b of two doubles
    is exact): exactly 0 for a round wheel, to the working precision for a
    nearly round one. The integrands Delta R cos(2 k x) are evaluated once
    per node for every k (the quadratures of one interval at one precision
    use the same nodes), cos(2 k x) as the Chebyshev polynomial T_k(cos 2x).
    """
    with mpmath.workdps(30):
        a, b = mpmath.mpf(a), mpmath.mpf(b)
        a2, b2, scale = a * a, b * b, b * (a - b) * (a + b)
        nodes = {}

        def integrands(x):
            v = nodes.get(x)
            if v is None:
                c, s = mpmath.cos_sin(x)
                D = mpmath.sqrt(b2 * c * c + a2 * s * s)
                dr = scale * c * c / (D * (a + D))
                c2 = c * c - s * s  # cos 2x
                T = [mpmath.mpf(1), c2]
                while len(T) <= kmax:
                    T.append(2 * c2 * T[-1] - T[-2])
                v = nodes[x] = [dr * t for t in T]
            return v
        # Delta R is even and pi-periodic: c_k = (2/pi) int_0^pi dR cos(2 k x) dx (k >= 1)
        return {k: float(mpmath.quad(lambda x: integrands(x)[k], [0, mpmath.pi / 2, mpmath.pi],
                                     method="gauss-legendre") / mpmath.pi * (1 if k == 0 else 2))
                for k in range(kmax + 1)}


@settings(max_examples=25)
@given(parameter_sets(), couplings, st.floats(2.0, 60.0), st.floats(0.0, 1.0),
       st.floats(-math.pi, math.pi), st.floats(0.0, 1.0), st.floats(-math.pi, math.pi),
       st.floats(0.0, 0.03), st.sampled_from(["rear", "front"]))
def test_steady_state_is_the_frequency_response_times_eqs_21_28(
        par, coupling, U, mfrac, theta, zfrac, alpha, ecc, wheel):
    model = mc.build_model(par, coupling=coupling)
    s = "r" if wheel == "rear" else "f"
    R, kv, mt = getattr(par, f"R_{s}"), getattr(par, f"k_v{s}"), getattr(par, f"m_t{s}")
    m_imb = 0.1 * mfrac * (getattr(par, f"m_w{s}") + mt)
    Ze = 0.1 * zfrac * R
    a, b = (1 + ecc) * R, R
    exc = [mc.MassImbalance(m_imb, wheel, theta), mc.Eccentricity(Ze, wheel, alpha),
           mc.OutOfRoundness(a, b, wheel, n_harmonics=3)]
    outs = ["z_ddot", "z_saddle_ddot", "mu_ddot", f"F_tire_{s}", f"phi_t{s}"]
    ss = mc.steady_state(model, exc, U, outs)
    W = U / R
    # The input lines written out from the paper's equations:
    lines = {0: {}, 1: {}, 2: {}, 3: {}}  # by multiple of Omega ... 0, W, 2W, 4W, 6W
    lines[1] = {f"T_t{s}": -1j * m_imb * R**2 * W**2 * np.exp(1j * theta),  # Eq 21
                f"F_t{s}": -m_imb * R * W**2 * np.exp(1j * theta),  # Eq 22
                f"e_{s}": Ze * np.exp(-1j * alpha)}  # Eq 23
    force = {k: (kv + mt * W**2) * c for k, c in _eq26_lines(a, b, 3).items()}  # Eqs 26-28
    expected_omega = np.array([0.0, W, 2 * W, 4 * W, 6 * W])
    amps = [{f"F_t{s}": force[0]}, lines[1], {f"F_t{s}": force[1]}, {f"F_t{s}": force[2]},
            {f"F_t{s}": force[3]}]
    np.testing.assert_allclose(ss.omega, expected_omega, rtol=1e-14)
    H, _, _ = frf_array(model, expected_omega, outs, list(INPUTS))
    Y = np.zeros((len(outs), len(expected_omega)), complex)
    for k, amp in enumerate(amps):
        for name, v in amp.items():
            Y[:, k] += H[:, INPUTS.index(name), k] * v
    scale_ = np.abs(Y).max(axis=1, keepdims=True) + 1e-300
    # Eq 26 lines by quadrature agree with the FFT of the exact waveform to ~1e-15 of a - b.
    assert np.all(np.abs(ss.amplitudes - Y) <= 1e-12 * scale_ + 1e-15 * np.abs(H).max()
                  * (kv + mt * W**2) * (a - b))


# ---------------------------------------------------------------- TOML round trip
finite_in_range = st.floats(1e-6, 1e8, allow_nan=False, allow_infinity=False)


@settings(max_examples=15)
@given(parameter_sets(), st.lists(st.tuples(st.sampled_from(_SCALED), finite_in_range),
                                  max_size=4), st.text(max_size=40))
def test_toml_round_trip_is_exact(par, changes, note):
    try:
        par = par.replace(**dict(changes))
    except ValueError:
        return  # e.g. p below b: not a set to round-trip
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "bike.toml"
        par.to_toml(path, note=note)
        back = MotorcycleParameters.from_toml(path)
    assert back == par
    assert all(math.copysign(1, getattr(back, n)) == math.copysign(1, getattr(par, n))
               for n in PARAMETER_INFO)  # -0.0 stays -0.0


# -------------------------------------------------- long simulation -> steady state
@settings(max_examples=4)
@given(parameter_sets(min_damping=0.2), couplings, st.floats(8.0, 40.0),
       st.sampled_from(["rear", "front"]), st.floats(-math.pi, math.pi))
def test_long_simulation_from_rest_converges_to_the_steady_state(par, coupling, U, wheel, ang):
    model = mc.build_model(par, coupling=coupling)
    s = "r" if wheel == "rear" else "f"
    R = getattr(par, f"R_{s}")
    exc = [mc.Eccentricity(0.002, wheel, ang), mc.MassImbalance(0.1, wheel, -ang),
           mc.OutOfRoundness(1.005 * R, R, wheel)]
    outs = ["z_ddot", "mu", f"z_t{s}"]
    # Slowest decay rate of the modes in the blocks the excitation reaches.
    sigma = min(float(np.min(-blk[1].real)) for blk in model.modal_blocks)
    assert sigma > 0
    T = min(14.0 / sigma, 40.0)
    dt = 2e-4
    t = np.arange(0.0, T + dt / 2, dt)
    ss = mc.steady_state(model, exc, U, outs)
    tail = t >= T - 2 * math.pi / (U / R)  # the last wheel revolution
    res = mc.simulate(model, exc, U, t, outputs=outs)
    want = ss.signal(t[tail])
    got = res.outputs[:, tail]
    peak = np.abs(want).max(axis=1, keepdims=True)
    assert np.all(np.abs(got - want) <= 1e-3 * peak), np.max(np.abs(got - want) / peak)


# ------------------------------------------------------------------ fuzz
BAD_VALUES = {
    "negative": -1.0, "zero": 0.0, "nan": math.nan, "inf": math.inf, "-inf": -math.inf,
    "huge int": 10**400, "1e300": 1e300, "1e-300": 1e-300, "str": "1.0", "bool": True,
    "None": None, "list": [1.0],
}


def _accepted_is_finite(par):
    """Build both couplings, the modal table and one steady state; all finite."""
    for coupling in mc.COUPLINGS:
        try:
            model = mc.build_model(par, coupling=coupling)
        except ValueError as exc:  # a degenerate set is refused naming its culprits
            assert "numerically degenerate" in str(exc)
            continue
        table = mc.modal_table(model)
        assert np.all(np.isfinite(table.frequencies_hz))
        ss = mc.steady_state(model, mc.MassImbalance(0.1, "front"), 22.2)
        assert np.all(np.isfinite(ss.amplitudes)) and np.all(np.isfinite(ss.rms))


def _check_field_value(base, name, value):
    try:
        par = base.replace(**{name: value})
    except (TypeError, ValueError) as exc:
        msg = str(exc)
        assert f"'{name}'" in msg, msg
        kind = TypeError if isinstance(value, (bool, str, type(None), list)) else ValueError
        assert isinstance(exc, kind), (name, value, exc)
        return
    assert not isinstance(value, (bool, str, type(None), list)), (name, value)
    _accepted_is_finite(par)


@pytest.mark.parametrize("what", list(BAD_VALUES))
def test_fuzz_every_field(what):
    """Every field with every bad value, exhaustively (37 x 12 cases)."""
    for name in PARAMETER_INFO:
        _check_field_value(PAPER, name, BAD_VALUES[what])


any_value = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**500), max_value=10**500),
    st.sampled_from(list(BAD_VALUES.values())),
    st.text(max_size=5), st.booleans(), st.none(), st.lists(st.floats(), max_size=2),
    st.floats(1e-40, 1e40).map(lambda v: v * 1.0),
)


@settings(max_examples=60)
@given(parameter_sets(), st.sampled_from(list(PARAMETER_INFO)), any_value)
def test_fuzz_random_field_and_value(par, name, value):
    _check_field_value(par, name, value)
