"""The exact fast path of ``simulate`` (block modal first-order hold, lfilter).

References: ``control.forced_response`` on the same system, grid and sampled
inputs (the same first-order-hold discretization stepped in physical
coordinates by a Python loop), called directly here; closed-form responses
of one-degree-of-freedom oscillators for which the first-order hold is
exact (a constant or a linear input). Tolerances: 1e-9 of each output's
peak against forced_response (the issue's requirement; the two differ by
round-off only, measured 1e-11 at worst), 1e-12 of the peak against the
closed forms.
"""

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol.excitation import input_signals
from motocontrol.signals import GROUND_INPUTS, INPUTS
from motocontrol.simulation import _STEP_CHUNK, _foh_states, _modal_step

PAPER = mc.MotorcycleParameters.paper()
#: Tire damping on every tire element: the ring rates then feed the improper
#: outputs z_tr_ddot, z_tf_ddot, F_tire_r, F_tire_f (the E u' term).
DAMPED = PAPER.replace(c_tvf=200.0, c_tvr=200.0, c_vr=50.0, c_vf=50.0, c_lr=50.0, c_lf=50.0,
                       c_theta_f=5.0, c_theta_r=5.0)
SPEED = mc.kmh(80)
T = np.arange(0.0, 0.5, 5e-4)  # 1000 points at 2 kHz


def _road():
    rng = np.random.default_rng(11)
    x = np.linspace(-5.0, 20.0, 2001)
    return mc.RoadProfile(x, 0.01 * np.cumsum(rng.standard_normal(x.size)) / 30.0)


EXCITATIONS = {
    "imbalance": lambda: mc.MassImbalance(0.1, "front"),
    "eccentricity": lambda: mc.Eccentricity(0.002, "rear"),
    "out-of-roundness": lambda: mc.OutOfRoundness(1.01 * PAPER.R_f, PAPER.R_f, "front"),
    "road": _road,
    "all": lambda: [mc.MassImbalance(0.1, "rear"), mc.Eccentricity(0.001, "front"),
                    mc.OutOfRoundness(1.005 * PAPER.R_r, PAPER.R_r, "rear"), _road()],
}

MODELS = {(par, cp): mc.build_model({"paper": PAPER, "damped": DAMPED}[par], coupling=cp)
          for par in ("paper", "damped") for cp in ("paper", "absolute")}


def _reference(model, excitations, t, outputs=None, x0=None):
    """control.forced_response on the realization, plus the exact E u' rate term."""
    names, A, B, C, D, E = model.realization(outputs)
    sig = input_signals(excitations, model.params, SPEED, t)
    sys = control.ss(A, B, C, D)
    x0 = np.zeros(A.shape[0]) if x0 is None else x0
    res = control.forced_response(sys, t, sig.matrix(INPUTS), initial_state=x0,
                                  return_states=True)
    gcols = [INPUTS.index(n) for n in GROUND_INPUTS]
    y = res.outputs + E[:, gcols] @ sig.rate_matrix(GROUND_INPUTS)
    return names, y, res.states


def _assert_close_to_peak(y, ref, tol, labels):
    peak = np.abs(ref).max(axis=1)
    err = np.abs(y - ref).max(axis=1)
    bad = [(n, e, p) for n, e, p in zip(labels, err, peak) if e > tol * p]
    assert not bad, f"outputs off by more than {tol:g} of their peak: {bad[:5]}"


@pytest.mark.parametrize("kind", list(EXCITATIONS))
@pytest.mark.parametrize("par", ["paper", "damped"])
@pytest.mark.parametrize("coupling", ["paper", "absolute"])
def test_exact_path_equals_forced_response(kind, par, coupling):
    # Every output of the model (with tire damping the improper ones too).
    model = MODELS[(par, coupling)]
    ex = EXCITATIONS[kind]()
    res = mc.simulate(model, ex, SPEED, T)
    names, y_ref, x_ref = _reference(model, ex, T)
    assert tuple(res.output_labels) == names == model.output_names
    if par == "damped":
        assert set(model.improper_outputs) <= set(names) and model.improper_outputs
    _assert_close_to_peak(res.outputs, y_ref, 1e-9, names)
    _assert_close_to_peak(res.states, x_ref, 1e-9, model.state_names)
    # And the cross-check option is control.forced_response itself.
    cross = mc.simulate(model, ex, SPEED, T, method="forced_response")
    _assert_close_to_peak(cross.outputs, y_ref, 1e-12, names)


@pytest.mark.parametrize("par", ["paper", "damped"])
def test_nonzero_initial_state(par):
    # A free transient of every mode (undamped torsional ones included) plus a forcing.
    model = MODELS[(par, "absolute")]
    x0 = np.linspace(-1.0, 1.0, 20) * np.r_[np.full(10, 1e-3), np.full(10, 1e-1)]
    for ex in ([], mc.MassImbalance(0.1, "front")):
        res = mc.simulate(model, ex, SPEED, T, outputs=["z_ddot", "phi_wf", "mu_dot"], initial_state=x0)
        names, y_ref, x_ref = _reference(model, ex, T, ["z_ddot", "phi_wf", "mu_dot"], x0)
        _assert_close_to_peak(res.outputs, y_ref, 1e-9, names)
        _assert_close_to_peak(res.states, x_ref, 1e-9, model.state_names)
        np.testing.assert_array_equal(res.states[:, 0], x0)


def test_returns_named_time_response_data():
    model = MODELS[("damped", "paper")]
    res = mc.simulate(model, mc.Eccentricity(0.001, "front"), SPEED, T,
                      outputs=["z_ddot", "F_tire_f", "defl_r"])
    assert isinstance(res, control.TimeResponseData)
    assert res.output_labels == ["z_ddot", "F_tire_f", "defl_r"]
    assert res.state_labels == list(model.state_names) and res.input_labels == list(INPUTS)
    assert res.outputs.shape == (3, T.size) and res.states.shape == (20, T.size)
    assert res.inputs.shape == (10, T.size)
    np.testing.assert_array_equal(res.time, T)
    assert np.all(np.isfinite(res.outputs))
    # The signals are reachable by name, as python-control's own results are.
    np.testing.assert_array_equal(res.to_pandas()["z_ddot"].to_numpy(), res.outputs[0])


def test_unreached_blocks_are_exactly_zero():
    # A ground input cannot reach the torsional blocks: their states are exact zeros,
    # as in forced_response (not round-off).
    model = MODELS[("paper", "paper")]
    res = mc.simulate(model, mc.Eccentricity(0.002, "front"), SPEED, T)
    tors = [model.state_names.index(n) for n in
            ("phi_wr", "phi_tr", "phi_wf", "phi_tf", "phi_wr_dot", "phi_tf_dot")]
    assert not np.any(res.states[tors])


def test_schur_route_on_the_model_equals_forced_response():
    # The fallback (balanced complex Schur) forced on every block of the real model.
    model = MODELS[("damped", "absolute")]
    ex = EXCITATIONS["all"]()
    names, A, B, C, D, _ = model.realization(["z_ddot", "z_wr_ddot", "mu", "phi_tf_dot"])
    u = input_signals(ex, model.params, SPEED, T).matrix(INPUTS)
    blocks = [np.concatenate([b[0], b[0] + 10]) for b in model.modal_blocks]
    x = _foh_states(A, B, u, np.zeros(20), T[1] - T[0], blocks, modal=False)
    ref = control.forced_response(control.ss(A, B, C, D), T, u, return_states=True)
    _assert_close_to_peak(x, ref.states, 1e-9, model.state_names)
    _assert_close_to_peak(C @ x + D @ u, ref.outputs, 1e-9, names)


def test_defective_block_falls_back_to_schur_and_stays_exact():
    # Critically damped oscillator x'' + 2 w x' + w^2 x = u: a double, defective
    # eigenvalue -w (the modal route cannot diagonalize it). Closed form for a
    # unit step (constant input: the first-order hold is exact):
    # x(t) = (1 - e^(-w t) (1 + w t)) / w^2.
    w = 2 * np.pi * 15.0
    A = np.array([[0.0, 1.0], [-w * w, -2 * w]])
    B = np.array([[0.0], [1.0]])
    t = np.arange(0.0, 1.0, 1e-3)
    assert _modal_step(np.arange(2), A, B, np.zeros(2), 1e-3) is None
    x = _foh_states(A, B, np.ones((1, t.size)), np.zeros(2), 1e-3)
    exact = (1 - np.exp(-w * t) * (1 + w * t)) / w**2
    rate = t * np.exp(-w * t)
    assert np.abs(x[0] - exact).max() <= 1e-12 * exact.max()
    assert np.abs(x[1] - rate).max() <= 1e-12 * rate.max()


def test_undamped_mode_long_record_has_no_drift():
    # Free undamped oscillation x'' + w^2 x = 0 from x(0) = 1: x = cos(w t), 400 000
    # steps (200 s at 2 kHz) on the unit circle. The step factor e^(j w dt) is exact
    # to one rounding, so the phase error grows like N eps (~4e-11), not faster.
    w = 2 * np.pi * 41.7
    A = np.array([[0.0, 1.0], [-w * w, 0.0]])
    B = np.array([[0.0], [1.0]])
    dt = 5e-4
    t = dt * np.arange(400_000)
    x = _foh_states(A, B, np.zeros((1, t.size)), np.array([1.0, 0.0]), dt)
    assert np.abs(x[0] - np.cos(w * t)).max() <= 1e-9
    assert np.abs(x[1] + w * np.sin(w * t)).max() <= 1e-9 * w


def test_undamped_mode_ramp_input():
    # x'' + w^2 x = u with the ramp u = t (linear: the first-order hold is exact):
    # x(t) = (t - sin(w t)/w) / w^2, to 1e-12 of its peak over 2 s.
    w = 2 * np.pi * 41.7
    A = np.array([[0.0, 1.0], [-w * w, 0.0]])
    B = np.array([[0.0], [1.0]])
    dt = 5e-4
    t = dt * np.arange(4000)
    x = _foh_states(A, B, t[None, :], np.zeros(2), dt)
    exact = (t - np.sin(w * t) / w) / w**2
    assert np.abs(x[0] - exact).max() <= 1e-12 * np.abs(exact).max()
    rate = (1 - np.cos(w * t)) / w**2
    assert np.abs(x[1] - rate).max() <= 1e-12 * np.abs(rate).max()


def test_method_is_checked():
    model = MODELS[("paper", "paper")]
    ex = mc.MassImbalance(0.1, "front")
    with pytest.raises(ValueError, match="method"):
        mc.simulate(model, ex, SPEED, T, method="lsim")
    with pytest.raises(TypeError, match="method"):
        mc.simulate(model, ex, SPEED, T, method=1)


def test_uneven_grid_is_refused_by_both_methods():
    model = MODELS[("paper", "paper")]
    t = np.r_[0.0, np.cumsum(np.full(99, 1e-3)) * np.linspace(1, 1.2, 99)]
    for method in ("exact", "forced_response"):
        with pytest.raises(ValueError, match="evenly spaced"):
            mc.simulate(model, mc.MassImbalance(0.1, "front"), SPEED, t, method=method)


def test_grid_not_starting_at_zero_and_coarse_step():
    # t0 != 0 (the excitation phase follows t) and a coarse step (|lambda dt| up to ~3,
    # the closed forms of phi1, phi2 rather than their series).
    model = MODELS[("damped", "paper")]
    t = 3.0 + np.arange(0.0, 1.0, 5e-3)
    ex = mc.OutOfRoundness(1.01 * PAPER.R_f, PAPER.R_f, "front")
    res = mc.simulate(model, ex, SPEED, t)
    sig = input_signals(ex, model.params, SPEED, t)
    names, A, B, C, D, E = model.realization()
    ref = control.forced_response(control.ss(A, B, C, D), t, sig.matrix(INPUTS))
    gcols = [INPUTS.index(n) for n in GROUND_INPUTS]
    _assert_close_to_peak(res.outputs, ref.outputs + E[:, gcols] @ sig.rate_matrix(GROUND_INPUTS),
                          1e-9, names)


def test_record_longer_than_a_step_chunk_equals_forced_response():
    # Two whole time chunks of the exact path and part of a third (each mode's
    # recursion is carried across both boundaries); reference:
    # control.forced_response on the same grid, within 1e-9 of each output's peak.
    model = MODELS[("damped", "paper")]
    t = np.arange(2 * _STEP_CHUNK + 1001) * 5e-4
    ex = EXCITATIONS["all"]()
    names, ref, xref = _reference(model, ex, t)
    res = mc.simulate(model, ex, SPEED, t)
    _assert_close_to_peak(res.outputs, ref, 1e-9, names)
    _assert_close_to_peak(res.states, xref, 1e-9, model.state_names)


def test_simulation_is_causal_across_chunks():
    # A response up to time t cannot depend on the grid beyond t: the first
    # 10 000 samples of a 30 001-point run equal a 10 000-point run, to
    # round-off of each output's peak (closed-form property of causal stepping).
    model = MODELS[("paper", "absolute")]
    t = np.arange(30_001) * 5e-4
    ex = EXCITATIONS["all"]()
    long = mc.simulate(model, ex, SPEED, t)
    short = mc.simulate(model, ex, SPEED, t[:10_000])
    _assert_close_to_peak(long.outputs[:, :10_000], short.outputs, 1e-13,
                          long.output_labels)
