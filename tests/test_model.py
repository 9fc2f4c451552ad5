"""The model's matrices, inputs, outputs and state-space realization."""

import control
import numpy as np
import pytest

from motocontrol import (COORDINATES, FORCE_INPUTS, INPUTS, MotorcycleParameters,
                         build_model)

IDX = {c: i for i, c in enumerate(COORDINATES)}


@pytest.fixture(scope="module")
def paper():
    return MotorcycleParameters.paper()


@pytest.fixture(scope="module")
def damped(paper):
    # Nonzero tire damping everywhere, so every input-rate path is exercised.
    return paper.replace(c_tvr=900.0, c_tvf=700.0, c_vr=80.0, c_vf=60.0, c_lr=40.0,
                         c_lf=30.0, c_theta_r=2.0, c_theta_f=1.5)


def _eq16(model, omega):
    """Eq 16 built directly: H = (-w^2 M + j w C + K)^-1 (j w C' + K'), K', C' of Eqs 17-18.

    Returns displacement FRFs (omega, 10, 2) of every coordinate to zg_r, zg_f.
    """
    P = model.params
    Kp = np.zeros((10, 2))
    Cp = np.zeros((10, 2))
    Kp[IDX["z_tr"], 0], Kp[IDX["z_tf"], 1] = P.k_tvr, P.k_tvf  # Eq 18
    Cp[IDX["z_tr"], 0], Cp[IDX["z_tf"], 1] = P.c_tvr, P.c_tvf  # Eq 17
    out = np.empty((len(omega), 10, 2), complex)
    for i, w in enumerate(omega):
        Z = -w**2 * model.M + 1j * w * model.C + model.K
        out[i] = np.linalg.solve(Z, 1j * w * Cp + Kp)
    return out


def _close(a, b, rtol=1e-9):
    """Equal to rtol of the largest magnitude (entries near zero are round-off)."""
    a, b = np.asarray(a), np.asarray(b)
    np.testing.assert_allclose(a, b, rtol=rtol, atol=rtol * np.abs(b).max())


def _same_spectrum(a, b, rtol=1e-9):
    """Every eigenvalue of a has a partner in b (a one-to-one match by distance)."""
    from scipy.optimize import linear_sum_assignment

    d = np.abs(np.asarray(a)[:, None] - np.asarray(b)[None, :])
    r, c = linear_sum_assignment(d)
    assert np.all(d[r, c] <= rtol * np.abs(b[c]))


def _ss_frf(sys, outputs, inputs, omega):
    resp = control.frequency_response(sys[[sys.output_labels.index(o) for o in outputs],
                                          [sys.input_labels.index(i) for i in inputs]], omega)
    return np.moveaxis(np.atleast_3d(resp.complex), -1, 0)  # (omega, out, in)


def test_names_fixed_by_design():
    sys = build_model().state_space()
    assert sys.input_labels == list(INPUTS)
    assert sys.input_labels == ["zg_r", "zg_f", "e_r", "e_f", "F_tr", "T_tr", "F_tf", "T_tf",
                                "u_r", "u_f"]
    assert sys.state_labels[:10] == list(COORDINATES)
    assert sys.state_labels[10:] == [c + "_dot" for c in COORDINATES]
    for c in COORDINATES:
        for suffix in ("", "_dot", "_ddot"):
            assert c + suffix in sys.output_labels
    for name in ("z_saddle_ddot", "z_susp_r_ddot", "z_susp_f_ddot", "defl_r", "defl_f",
                 "F_tire_r", "F_tire_f"):
        assert name in sys.output_labels
    assert not any("." in n for n in sys.output_labels + sys.input_labels + sys.state_labels)


@pytest.mark.parametrize("coupling", ["paper", "absolute"])
def test_matrix_properties(paper, damped, coupling):
    for par in (paper, damped):
        m = build_model(par, coupling=coupling)
        assert np.allclose(m.M, m.M.T) and np.all(np.linalg.eigvalsh(m.M) > 0)
        assert np.array_equal(m.K, m.K.T) and np.array_equal(m.C, m.C.T)


@pytest.mark.parametrize("coupling", ["paper", "absolute"])
def test_tread_rate_term_against_eq16(damped, coupling):
    # Reference: a direct frequency-domain solve of Eq 14 with the Eq 17-18
    # inputs, -w^2 (-w^2 M + jwC + K)^-1 (jwC' + K') for accelerations (Eq 16).
    # The state shift must realize the c_tv zdot term exactly: agreement to
    # round-off (1e-9 relative of the largest entry per frequency).
    model = build_model(damped, coupling=coupling)
    sys = model.state_space(model.proper_outputs)
    omega = 2 * np.pi * np.logspace(-0.5, 2.5, 60)
    ref = _eq16(model, omega)
    coords = [c for c in COORDINATES]
    disp = _ss_frf(sys, coords, ["zg_r", "zg_f"], omega)
    acc_names = [c + "_ddot" for c in COORDINATES if c not in ("z_tr", "z_tf")]
    acc = _ss_frf(sys, acc_names, ["zg_r", "zg_f"], omega)
    acc_ref = (-omega**2)[:, None, None] * ref[:, [IDX[n[:-5]] for n in acc_names]]
    for got, want in ((disp, ref), (acc, acc_ref)):
        scale = np.abs(want).max(axis=(1, 2), keepdims=True)
        assert np.abs(got - want).max() / scale.min() < 1e-9 or np.all(
            np.abs(got - want) <= 1e-9 * scale)
    # The test can fail: dropping jwC' changes the response by far more.
    no_rate = np.stack([np.linalg.solve(-w**2 * model.M + 1j * w * model.C + model.K,
                                        model.K_w[:, :2]) for w in omega])
    assert np.abs(no_rate - ref).max() > 1e-3 * np.abs(ref).max()


def test_run_out_enters_like_ground(damped):
    # Eq 25: run-out acts through k_tv and c_tv exactly as ground displacement.
    model = build_model(damped)
    sys = model.state_space(model.proper_outputs)
    omega = 2 * np.pi * np.array([1.0, 10.0, 50.0])
    outs = ["z_ddot", "mu_ddot", "defl_f", "z_wf_dot"]
    g = _ss_frf(sys, outs, ["zg_r", "zg_f"], omega)
    e = _ss_frf(sys, outs, ["e_r", "e_f"], omega)
    np.testing.assert_allclose(e, g, rtol=1e-12, atol=0)


def test_derived_outputs(damped):
    # Closed forms: sprung-mass points z + x mu (Eq 33 linearized for the front),
    # suspension deflection = the Eq 10 spring argument, rates are j w times
    # displacements, the tread force k_tv (zg - Z_T) (c_tv = 0 here).
    par = damped.replace(c_tvr=0.0, c_tvf=0.0, x_saddle=0.2)
    model = build_model(par)
    sys = model.state_space()
    omega = 2 * np.pi * np.array([0.7, 3.0, 21.0, 90.0])
    names = ["z_ddot", "mu_ddot", "z_saddle_ddot", "z_susp_r_ddot", "z_susp_f_ddot", "z", "mu",
             "z_wr", "z_tr", "z_wf", "z_tf", "defl_r", "defl_f", "defl_r_dot", "F_tire_r",
             "F_tire_f"]
    H = dict(zip(names, np.moveaxis(_ss_frf(sys, names, INPUTS, omega), 1, 0)))
    jw = (1j * omega)[:, None]
    _close(H["z_saddle_ddot"], H["z_ddot"] + 0.2 * H["mu_ddot"])
    _close(H["z_susp_r_ddot"], H["z_ddot"] - par.b * H["mu_ddot"])
    _close(H["z_susp_f_ddot"], H["z_ddot"] + (par.p - par.b) * H["mu_ddot"])
    _close(H["defl_r"], H["z"] - par.b * H["mu"] - H["z_wr"] - H["z_tr"])
    _close(H["defl_r_dot"], jw * H["defl_r"])
    unit = np.zeros((len(INPUTS),))
    unit[INPUTS.index("zg_f")] = unit[INPUTS.index("e_f")] = 1.0
    _close(H["F_tire_f"], par.k_tvf * (unit - H["z_tf"]))


def test_absolute_coupling_deflection(paper):
    model = build_model(paper, coupling="absolute")
    sys = model.state_space(outputs=["defl_f", "z", "mu", "z_wf"])
    H = _ss_frf(sys, ["defl_f", "z", "mu", "z_wf"], ["zg_f"], [5.0])[0, :, 0]
    assert H[0] == pytest.approx(H[1] + (paper.p - paper.b) * H[2] - H[3], rel=1e-9)


def test_actuator_acts_along_the_suspension(paper):
    # Closed form: an actuator force u_r = -c defl_r_dot is a damper in parallel
    # with the suspension, so closing that loop must equal the model with c_r + c.
    for coupling in ("paper", "absolute"):
        c = 400.0
        sys = build_model(paper, coupling=coupling).state_space()
        damper = control.ss([], [], [], [[-c]], inputs=["defl_r_dot"], outputs=["u_r"],
                            name="damper")
        loop = control.interconnect([sys, damper],
                                    inputs=[n for n in INPUTS if n != "u_r"],
                                    outputs=sys.output_labels)
        ref = build_model(paper.replace(c_r=paper.c_r + c), coupling=coupling).state_space()
        _same_spectrum(np.linalg.eigvals(loop.A), np.linalg.eigvals(ref.A))
        om = [3.0, 60.0]
        for out in ("z_ddot", "defl_f"):
            i, j = sys.output_labels.index(out), sys.input_labels.index("zg_f")
            a = control.frequency_response(loop[out, "zg_f"], om).complex
            b = control.frequency_response(ref[i, j], om).complex
            _close(a, b, rtol=1e-8)


def test_force_inputs_map(paper):
    model = build_model(paper)
    B = model.B_f
    assert B[IDX["z_tr"], FORCE_INPUTS.index("F_tr")] == 1.0
    assert B[IDX["phi_tf"], FORCE_INPUTS.index("T_tf")] == 1.0
    # Newton's third law along the suspension: the actuator's generalized
    # forces on sprung mass and wheel are equal and opposite (z and z_wr rows).
    u = FORCE_INPUTS.index("u_r")
    assert B[IDX["z"], u] == 1.0 and B[IDX["z_wr"], u] == -1.0
    assert B[IDX["mu"], u] == -paper.b


def test_improper_outputs_with_tread_damping(damped, paper):
    assert build_model(paper).improper_outputs == ()
    model = build_model(damped)
    assert set(model.improper_outputs) == {"z_tr_ddot", "z_tf_ddot", "F_tire_r", "F_tire_f"}
    # The default output list would leave them out and shift every later
    # output: it raises, naming them and the two ways out.
    with pytest.raises(ValueError, match=r"'F_tire_r'.*road_input='velocity'.*proper_outputs"):
        model.state_space()
    with pytest.raises(ValueError, match=r"'F_tire_f'.*road_input='velocity'"):
        model.ride_state_space()
    sys = model.state_space(model.proper_outputs)
    assert "F_tire_r" not in sys.output_labels and "z_ddot" in sys.output_labels
    with pytest.raises(ValueError, match=r"F_tire_r.*tread damping c_tv \[N s/m\]"):
        model.state_space(outputs=["z_ddot", "F_tire_r"])


def test_bad_arguments(paper):
    with pytest.raises(ValueError, match="coupling must be one of"):
        build_model(paper, coupling="relative")
    with pytest.raises(TypeError, match="MotorcycleParameters"):
        build_model({"k_r": 1.0})
    with pytest.raises(ValueError, match=r"unknown output name\(s\) \['z_dddot'\]"):
        build_model(paper).state_space(outputs=["z_ddot", "z_dddot"])


def test_speed_independent():
    # Design note: the Omega_0 terms give no speed-dependent matrices; the
    # model has no speed argument at all.
    import inspect

    assert "speed" not in inspect.signature(build_model).parameters


# ------------------------------------------------- numerically degenerate sets
@pytest.mark.parametrize("change,match", [
    # A 1e-30 kg sprung mass on the suspension springs: a 1e17 rad/s mode that
    # drowns the others in round-off (the modal table used to take sqrt of a
    # negative product and warn).
    ({"m": 1e-30}, r"undamped natural frequencies.*spring k_r = 24000 N/m.*coordinate 'z' "
                   r"of inertia m = 1e-30 kg"),
    ({"I_wr": 1e-20}, r"coordinate 'phi_wr' of inertia I_wr = 1e-20 kg m\^2"),
    ({"k_r": 1e-20}, r"slowest rate.*spring k_r = 1e-20 N/m"),
    # A damper far stiffer than anything it acts on: state-matrix spread.
    ({"c_tvr": 1e20}, r"state matrix.*damper c_tvr = 1e\+20 N s/m"),
])
def test_degenerate_parameter_set_rejected(paper, change, match):
    import warnings

    par = paper.replace(**change)  # each value is valid on its own
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no RuntimeWarning on the way
        with pytest.raises(ValueError, match=r"numerically degenerate model") as err:
            build_model(par)
    assert err.match(match)


def test_degenerate_parameter_file_rejected(tmp_path, paper):
    # The reported case: a parameter file with m = 1e-30 kg loads (every value
    # is positive and finite) but gives no model, with a message naming m.
    path = tmp_path / "tiny.toml"
    paper.replace(m=1e-30).to_toml(path)
    par = MotorcycleParameters.from_toml(path)
    with pytest.raises(ValueError, match=r"degenerate.*m = 1e-30 kg"):
        build_model(par)


def test_wide_but_resolvable_parameter_set_accepted(paper):
    # m = 1e-9 kg still resolves (squared-frequency spread 1.4e11 < 4.5e11).
    # Reference: closed form of the near-massless sprung mass, which moves
    # alone on its two springs, w^2 = (k_r + k_f)/m (coupling terms are
    # relatively O(m/m_w) ~ 1e-10); the generalized eigenproblem must give it
    # to 1e-6 and the 9 other modes must stay positive.
    import warnings

    import scipy.linalg

    par = paper.replace(m=1e-9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        model = build_model(par)
    w2 = scipy.linalg.eigh(model.K, model.M, eigvals_only=True)
    assert np.all(w2 > 0)
    assert w2[-1] == pytest.approx((par.k_r + par.k_f) / par.m, rel=1e-6)
