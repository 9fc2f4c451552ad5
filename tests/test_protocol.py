"""One system protocol: every analysis on a closed loop, a user's interconnect, a sampled-data loop.

References: python-control's own frequency and time responses of the same
systems (``sys(s)``, ``frequency_response``, ``forced_response``), the open
model's own (modal) paths for a loop whose controller is zero, an exact
hybrid time stepping of a continuous plant under a discrete controller, and
the H2 (Lyapunov) route against the frequency integral.
"""

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol.excitation import collect_harmonics, input_signals
from motocontrol.signals import INPUTS
from motocontrol.simulation import line_spectrum_rms

U = 22.2
ROAD = ["zg_r", "zg_f", "e_r", "e_f", "F_tr", "F_tf"]
OUTS = ["z_saddle_ddot", "z_ddot", "mu_ddot", "defl_f"]


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def sky():
    return cd.skyhook(2000.0)


@pytest.fixture(scope="module")
def loop(model, sky):
    return cd.close_loop(model, sky)


@pytest.fixture(scope="module")
def zero_loop(model):
    return cd.passive_loop(model)


@pytest.fixture(scope="module")
def raw_zero(model):
    """A user's interconnect result: the ride plant and a zero gain on two velocities."""
    plant = model.ride_state_space(OUTS + ["z_susp_r_dot", "z_susp_f_dot"])
    K = control.ss([], [], [], np.zeros((2, 2)), inputs=["z_susp_r_dot", "z_susp_f_dot"],
                   outputs=["u_r", "u_f"], name="zero_gain")
    return control.interconnect([plant, K], inputs=ROAD, outputs=OUTS, name="user_loop")


@pytest.fixture(scope="module")
def nonuniform():
    return [mc.Eccentricity(0.002, "front"), mc.MassImbalance(0.1, "rear")]


def _rel(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


# --------------------------------------------------- the measured failures
def test_analyses_take_a_closed_loop(model, loop, nonuniform):
    # On the base commit steady_state, nonuniformity_comfort, wheelbase_system and
    # random_road_comfort raised TypeError for a ClosedLoop.
    ss = mc.steady_state(loop, nonuniform, U, ["z_saddle_ddot", "defl_f"])
    # Reference: python-control's own frequency response of the loop at the lines.
    omega, amp = collect_harmonics(nonuniform, model.params, U)
    sub = loop.system[["z_saddle_ddot", "defl_f"], ROAD]
    H = sub.frequency_response(omega).complex  # (out, in, lines)
    ref = np.einsum("oik,ik->ok", H, amp[[INPUTS.index(u) for u in ROAD]])
    assert _rel(ss.amplitudes, ref) < 1e-10
    nc = mc.nonuniformity_comfort(loop, nonuniform, U, point="z_saddle_ddot")
    f = omega / (2 * np.pi)
    keep = f > 0
    aw = line_spectrum_rms(omega[keep], mc.standards.weighting_response("Wk", omega[keep])
                           * ref[0, keep])
    assert abs(nc.a_w - float(aw)) <= 1e-10 * float(aw)
    # The H2 route (Lyapunov on the Pade wheelbase system of the loop) against the
    # exact frequency integral: Pade and quadrature error, measured 2e-7.
    rc = mc.random_road_comfort(loop, "C", U)
    assert abs(rc.h2_difference) < 1e-4
    # wheelbase_system of the loop within its reported error of Eq 19 built from
    # python-control's responses of the loop itself.
    ws = mc.wheelbase_system(loop, U, outputs=["z_saddle_ddot"])
    w = 2 * np.pi * np.array([1.0, 4.0, 12.0])
    got = ws[["z_saddle_ddot"], ["zg"]].frequency_response(w, squeeze=False).complex[0, 0]
    Hr = loop.system[["z_saddle_ddot"], ["zg_r"]].frequency_response(w, squeeze=False).complex[0, 0]
    Hf = loop.system[["z_saddle_ddot"], ["zg_f"]].frequency_response(w, squeeze=False).complex[0, 0]
    exact = Hf + Hr * np.exp(-1j * w * model.params.p / U)
    err = ws.pade_error
    assert np.max(np.abs(got - exact)) <= 1.01 * err.delay.max_error * err.rear_peak[0]


# ---------------------------------------- zero controller = the open model
def test_zero_controller_equals_open_model(model, zero_loop, raw_zero, nonuniform):
    # Reference: the open model's own modal paths; the loop and the user's
    # interconnect go the generic route (their realization, lti_frf / FOH
    # stepping): equal to round-off.
    w = 2 * np.pi * np.array([0.7, 3.0, 11.0, 40.0])
    dz = cd.passive_loop(model)
    dzero = cd.close_loop(model, control.ss([], [], [], np.zeros((2, 1)), 1e-3,
                                            inputs=["z_ddot"], outputs=["u_r", "u_f"]))
    f = np.logspace(-0.5, 1.8, 300)  # one grid for both: only the response differs
    t = np.arange(0.0, 0.25, 2e-3)
    # the open model's values, once for the three systems compared with them
    ref_frf = mc.frf(model, w, OUTS, ["zg_r", "zg_f", "e_f"]).frdata
    ref_wheelbase = mc.wheelbase_frf(model, U, w, OUTS).frdata
    ref_steady = mc.steady_state(model, nonuniform, U, OUTS).amplitudes
    ref_sweep = mc.steady_state_sweep(model, nonuniform, [15.0, 30.0], OUTS).responses
    ref_comfort = {point: mc.nonuniformity_comfort(model, nonuniform, U, point=point).a_w
                   for point in ("z_saddle_ddot", 0.3)}
    ref_map = mc.comfort_map(model, {"c": nonuniform}, [15.0, 30.0]).a_w
    ref_road = mc.road_response(model, "C", U, ["z_saddle_ddot", "defl_f"], frequencies_hz=f)
    for sys, kw in ((zero_loop, {}), (raw_zero, {"params": model.params}), (dzero, {})):
        assert _rel(mc.frf(sys, w, OUTS, ["zg_r", "zg_f", "e_f"], **kw).frdata, ref_frf) < 1e-10
        assert _rel(mc.wheelbase_frf(sys, U, w, OUTS, **kw).frdata, ref_wheelbase) < 1e-10
        assert _rel(mc.steady_state(sys, nonuniform, U, OUTS, **kw).amplitudes,
                    ref_steady) < 1e-10
        a = mc.steady_state_sweep(sys, nonuniform, [15.0, 30.0], OUTS, **kw).responses
        assert all(_rel(x.amplitudes, y.amplitudes) < 1e-10 for x, y in zip(a, ref_sweep))
        for point, b in ref_comfort.items():
            a = mc.nonuniformity_comfort(sys, nonuniform, U, point=point, **kw).a_w
            assert abs(a - b) <= 1e-10 * b
        a = mc.comfort_map(sys, {"c": nonuniform}, [15.0, 30.0], **kw).a_w
        assert _rel(a, ref_map) < 1e-10
        a = mc.road_response(sys, "C", U, ["z_saddle_ddot", "defl_f"], frequencies_hz=f, **kw)
        assert _rel(a.rms, ref_road.rms) < 1e-10
    ref_random = mc.random_road_comfort(model, "C", U)
    ref_system = mc.wheelbase_system(model, U, outputs=["z_ddot"], minimal=True)
    ref_sim = mc.simulate(model, nonuniform, U, t, OUTS).outputs
    for sys, kw in ((zero_loop, {}), (raw_zero, {"params": model.params})):
        # default grids are refined around each system's own modes (the model's
        # undamped torsional modes are not in a loop): quadrature differences of
        # about 1e-8; the H2 route has no grid.
        a = mc.random_road_comfort(sys, "C", U, **kw)
        b = ref_random
        assert abs(a.a_w - b.a_w) <= 1e-7 * b.a_w
        assert abs(a.a_w_h2 - b.a_w_h2) <= 1e-10 * b.a_w_h2
        a = mc.wheelbase_system(sys, U, outputs=["z_ddot"], minimal=True, **kw)
        assert _rel(a.frequency_response(w).complex,
                    ref_system.frequency_response(w).complex) < 1e-9
        a = mc.simulate(sys, nonuniform, U, t, OUTS, **kw).outputs
        assert all(_rel(a[i], ref_sim[i]) < 1e-10 for i in range(len(OUTS)))
    assert dz.linear


# ------------------------------------------------- protocol errors, inputs
def test_raw_system_params_rules(model, loop, raw_zero):
    w = np.array([10.0])
    with pytest.raises(TypeError, match="params"):
        mc.frf(raw_zero, w)
    with pytest.raises(TypeError, match="params must not be given"):
        mc.steady_state(loop, mc.MassImbalance(0.1, "rear"), U, params=model.params)
    with pytest.raises(TypeError, match="params must not be given"):
        mc.frf(model, w, params=model.params)
    odd = control.ss([], [], [], [[1.0]], inputs=["noise"], outputs=["z_ddot"])
    with pytest.raises(ValueError, match="'noise'"):
        mc.frf(odd, w, params=model.params)
    road_only = raw_zero[:, ["zg_r", "zg_f"]]
    with pytest.raises(ValueError, match="no input 'e_f'"):
        mc.steady_state(road_only, mc.Eccentricity(0.002, "front"), U, params=model.params)
    with pytest.raises(ValueError, match="drive the input 'e_f'"):
        mc.simulate(road_only, mc.Eccentricity(0.002, "front"), U, np.arange(0, 0.01, 1e-3),
                    params=model.params)
    with pytest.raises(ValueError, match="dt = True"):
        mc.frf(control.ss([], [], [], [[1.0]], dt=True, inputs=["zg_f"], outputs=["z_ddot"]),
               w, params=model.params)


def test_rate_inputs_are_driven_by_the_excitation_rates(model, nonuniform):
    # A realization driven by the ground and run-out rates: integrators in front of
    # the ride plant. Reference: the open model's response to the displacements.
    plant = model.ride_state_space(OUTS)
    names = ["zg_r", "zg_f", "e_r", "e_f"]
    integ = control.ss(np.zeros((4, 4)), np.eye(4), np.eye(4), np.zeros((4, 4)),
                       inputs=[f"{n}_dot" for n in names], outputs=names, name="integrators")
    vel = control.interconnect([integ, plant], inputs=[f"{n}_dot" for n in names]
                               + ["F_tr", "F_tf"], outputs=OUTS, name="velocity_input",
                               check_unused=False)
    a = mc.steady_state(vel, nonuniform, U, OUTS, params=model.params).amplitudes
    b = mc.steady_state(model, nonuniform, U, OUTS).amplitudes
    assert _rel(a, b) < 1e-9
    w = 2 * np.pi * np.array([1.0, 8.0])
    a = mc.wheelbase_frf(vel, U, w, OUTS, params=model.params).frdata
    assert _rel(a, mc.wheelbase_frf(model, U, w, OUTS).frdata) < 1e-9


# ------------------------------------------------------- sampled-data loops
def test_discrete_controller_accepted(model, sky):
    # On the base commit: "incompatible timebases" (then: refused as discrete).
    K = control.c2d(sky, 1e-3)
    dl = cd.close_loop(model, K)
    assert dl.system.dt == 1e-3 and dl.linear
    assert dl.system.input_labels == ROAD
    assert np.all(np.abs(dl.poles()) < 1)  # z-plane
    dd = cd.close_loop(model, K, computation_delay=True)
    assert dd.system.nstates == dl.system.nstates + 2  # one z^-1 per actuator
    tfK = control.tf(control.c2d(sky, 1e-3))  # a discrete transfer function, names kept
    assert cd.close_loop(model, tfK).system.dt == 1e-3
    with pytest.raises(ValueError, match="computation_delay"):
        cd.close_loop(model, sky, computation_delay=True)


def test_sampled_skyhook_comfort(model, sky, loop):
    # Reference: the continuous loop's exact a_w on the same grid.
    f = np.logspace(np.log10(0.011 * U), np.log10(2.83 * U), 1500)
    ref = mc.road_response(loop, "C", U, ["z_saddle_ddot"], weighting="Wk",
                           frequencies_hz=f).rms[0]
    rel = {}
    for T in (1e-3, 1e-2):
        for delay in (False, True):
            dl = cd.close_loop(model, control.c2d(sky, T), computation_delay=delay)
            aw = mc.road_response(dl, "C", U, ["z_saddle_ddot"], weighting="Wk",
                                  frequencies_hz=f).rms[0]
            rel[T, delay] = aw / ref - 1
    print({k: f"{v:+.4f}" for k, v in rel.items()})
    # measured: 1 kHz -0.28 % (+0.84 % with a computation delay); 100 Hz -5.6 % (+6.2 %)
    assert abs(rel[1e-3, False]) < 0.01 and abs(rel[1e-3, True]) < 0.01
    assert abs(rel[1e-2, False]) > 0.03 and rel[1e-2, True] > 0.03
    dl = cd.close_loop(model, control.c2d(sky, 1e-3))
    r = mc.random_road_comfort(dl, "C", U)
    assert r.a_w_h2 is None and abs(r.a_w / mc.random_road_comfort(loop, "C", U).a_w - 1) < 0.01
    with pytest.raises(ValueError, match="h2=True"):
        mc.random_road_comfort(dl, "C", U, h2=True)


def test_sampled_loop_response_is_exact_at_the_sample_instants(model, sky):
    # Reference: an independent exact hybrid stepping of the continuous plant under
    # the discrete controller, the road sinusoid generated by an oscillator
    # appended to the plant (one matrix exponential per sample: exact), the actuator
    # force held over each sample; the sample-instant phasor fitted on the last
    # periods, after the transient has decayed (|z| <= 0.93 per sample).
    T, f0 = 1e-2, 8.0
    w0 = 2 * np.pi * f0
    K = control.c2d(sky, T)
    dl = cd.close_loop(model, K)
    H = dl.ride_response(np.array([w0]), ["z_saddle_ddot"], ["zg_f"])[0, 0, 0]
    plant = model.ride_state_space(["z_saddle_ddot"] + list(K.input_labels))
    ins = list(plant.input_labels)
    n = plant.nstates
    A = np.zeros((n + 2, n + 2))
    A[:n, :n] = plant.A
    A[:n, n] = plant.B[:, ins.index("zg_f")]  # road = oscillator state 0 = cos(w0 t)
    A[n:, n:] = [[0.0, -w0], [w0, 0.0]]
    Bu = np.zeros((n + 2, 2))
    Bu[:n] = plant.B[:, [ins.index("u_r"), ins.index("u_f")]]
    M = np.zeros((n + 4, n + 4))
    M[:n + 2, :n + 2], M[:n + 2, n + 2:] = A * T, Bu * T
    E = __import__("scipy.linalg").linalg.expm(M)
    Phi, Gam = E[:n + 2, :n + 2], E[:n + 2, n + 2:]
    C, Dw = plant.C, plant.D[:, ins.index("zg_f")]
    Du = plant.D[:, [ins.index("u_r"), ins.index("u_f")]]
    x = np.zeros(n + 2)
    x[n] = 1.0
    xc = np.zeros(K.nstates)
    N = 700
    y = np.empty(N)
    for k in range(N):
        m = C[1:] @ x[:n] + Dw[1:] * x[n]  # the measurements (static controller: Du u enters)
        # u = Kc xc + Dk (m + Du u) solved for u
        u = np.linalg.solve(np.eye(2) - K.D @ Du[1:], K.C @ xc + K.D @ m)
        y[k] = C[0] @ x[:n] + Dw[0] * x[n] + Du[0] @ u
        xc = K.A @ xc + K.B @ (m + Du[1:] @ u)
        x = Phi @ x + Gam @ u
    kk = np.arange(N - 200, N)
    fit = np.linalg.lstsq(np.column_stack([np.cos(w0 * kk * T), -np.sin(w0 * kk * T)]),
                          y[kk], rcond=None)[0]
    ref = fit[0] + 1j * fit[1]
    assert abs(H - ref) <= 1e-6 * abs(ref)
    # The loop's own discrete system (road linear between samples) at 1 kHz differs
    # by about (w T)^2/12 relative (the docstring's figure, 2.1e-4 at 8 Hz); at
    # 100 Hz far more (31 %: the images at 100 -+ 8 Hz meet the tire-ring modes).
    T1 = 1e-3
    d1 = cd.close_loop(model, control.c2d(sky, T1))
    H1 = d1.ride_response(np.array([w0]), ["z_saddle_ddot"], ["zg_f"])[0, 0, 0]
    Hd = d1.system[["z_saddle_ddot"], ["zg_f"]](np.exp(1j * w0 * T1))
    est = (w0 * T1) ** 2 / 12
    assert 0.8 * est < abs(Hd / H1 - 1) < 1.2 * est
    Hd = dl.system[["z_saddle_ddot"], ["zg_f"]](np.exp(1j * w0 * T))
    assert abs(Hd / H - 1) > 0.1


def test_discrete_evaluation_and_simulation_match_python_control(model, sky, nonuniform):
    # Reference: python-control's own evaluation sys(z) and forced_response of the
    # same discrete system.
    T = 1e-3
    dl = cd.close_loop(model, control.c2d(sky, T))
    raw = dl.system  # as a user's discrete system, with params
    w = 2 * np.pi * np.array([0.5, 5.0, 60.0])
    H = mc.frf(raw, w, ["z_saddle_ddot"], ["zg_f"], params=model.params).frdata[0, 0]
    ref = np.array([raw[["z_saddle_ddot"], ["zg_f"]](np.exp(1j * wk * T)) for wk in w])
    assert _rel(H, ref) < 1e-10
    t = np.arange(0.0, 0.3, 2 * T)  # every second sample kept
    res = mc.simulate(dl, nonuniform, U, t, ["z_saddle_ddot", "defl_f"])
    tf = np.arange(0, 300) * T
    sig = input_signals(nonuniform, model.params, U, tf)
    u = sig.matrix(raw.input_labels)
    fr = control.forced_response(raw, tf, u, X0=dl.rest_state(u[:, 0]))
    rows = [raw.output_labels.index(o) for o in ("z_saddle_ddot", "defl_f")]
    yref = fr.outputs[rows][:, ::2]
    assert res.output_labels == ["z_saddle_ddot", "defl_f"]
    assert all(_rel(res.outputs[i], yref[i]) < 1e-9 for i in range(2))
    # from rest: the continuous loop's exact FOH response, within the sampled-data
    # effect (the force held over 1 ms), measured 0.8 % of the peak
    cont = mc.simulate(cd.close_loop(model, sky), nonuniform, U, t, ["z_saddle_ddot"]).outputs
    assert _rel(res.outputs[0], cont[0]) < 0.03
    # with the computation delay (repeated zero poles: the Schur route)
    dd = cd.close_loop(model, control.c2d(sky, T), computation_delay=True)
    res = mc.simulate(dd, nonuniform, U, tf, ["z_saddle_ddot"])
    u = sig.matrix(dd.system.input_labels)
    fr = control.forced_response(dd.system, tf, u, X0=dd.rest_state(u[:, 0]))
    yref = fr.outputs[dd.system.output_labels.index("z_saddle_ddot")]
    assert _rel(res.outputs[0], yref) < 1e-9
    with pytest.raises(ValueError, match="whole multiple"):
        mc.simulate(dl, nonuniform, U, np.arange(0.0, 0.01, 1.5e-3))
