"""Suspension control: closed loops by name, skyhook, LQR, H-infinity, semi-active."""

import math

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol.control.compare import _lines_waveform
from motocontrol.control.loop import loop_plant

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


def test_every_closed_loop_is_stable_and_keeps_names(model, loops):
    plant = loop_plant(loops["passive"].model)
    for name, loop in loops.items():
        assert np.all(loop.poles().real < 0), name
        sys = loop.system
        assert isinstance(sys, control.StateSpace)
        assert sys.input_labels == ["zg_r", "zg_f", "e_r", "e_f", "F_tr", "F_tf"], name
        for o in plant.output_labels + ["u_r", "u_f"]:
            assert o in sys.output_labels, (name, o)
    semi = cd.semi_active_skyhook(model)
    assert semi.system.input_labels == ["zg_r", "zg_f", "e_r", "e_f", "F_tr", "F_tf"]
    for o in plant.output_labels + ["u_r", "u_f"]:
        assert o in semi.system.output_labels, ("semi_active", o)


def _peak(loop, f_lo, f_hi):
    w = 2 * np.pi * np.linspace(f_lo, f_hi, 400)
    sys = loop.system
    H = control.frequency_response(sys["z_saddle_ddot", "zg_f"], w).magnitude
    return np.max(H)


def test_skyhook_lowers_bounce_peak(loops):
    # The bounce resonance (1.87 Hz, Table 1; the window 1.3-2.4 Hz stops
    # short of the 2.67 Hz pitch mode) of the saddle acceleration per unit
    # front road displacement. The 2 x 2000 N s/m of sky damping more than
    # quadruples the damping acting on the bounce (750 + 500 N s/m of
    # suspension damping), and a resonance peak scales as 1/zeta: it must at
    # least halve.
    passive = _peak(loops["passive"], 1.3, 2.4)
    sky = _peak(loops["skyhook"], 1.3, 2.4)
    assert sky < 0.5 * passive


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


def test_lqr_loop_has_the_design_poles(model, lqr, loops):
    # LQR theory: the loop's poles are the eigenvalues of A - B K of the
    # design model (control.lqr's E). The implemented controller adds only a
    # feedforward of the road height, which moves no pole.
    design = np.linalg.eigvals(lqr.design_model.A - lqr.design_model.B @ lqr.K)
    implemented = loops["lqr"].poles()
    assert len(implemented) == len(design) == len(lqr.closed_loop_poles)
    key = lambda p: (round(p.real, 3), round(p.imag, 3))  # noqa: E731
    for a, b, c in zip(sorted(implemented, key=key), sorted(design, key=key),
                       sorted(lqr.closed_loop_poles, key=key)):
        assert abs(a - b) <= 1e-6 * max(1.0, abs(b))
        assert abs(b - c) <= 1e-6 * max(1.0, abs(b))


@pytest.mark.parametrize("loop_name", ["passive", "lqr", "hinf", "skyhook"])
def test_a_constant_road_height_needs_no_force(loops, loop_name):
    # Closed form: a rigid lift and tilt of the whole vehicle (constant road
    # heights under the tires, or a constant run-out) stretches no spring, so
    # in steady state the deflections, the dynamic tire loads and the
    # actuator forces are zero. Compared with the 1 Hz gain of the same
    # channel (the tolerance is numerical round-off of the DC solve).
    sys = control.ss(loops[loop_name].system)
    outs = ["defl_r", "defl_f", "F_tire_r", "F_tire_f", "u_r", "u_f"]
    ins = ["zg_r", "zg_f", "e_f"]
    dc = np.abs(np.asarray(sys[outs, ins].dcgain()))
    one_hz = np.abs(sys[outs, ins](2j * np.pi))
    assert np.all(dc <= 1e-6 * one_hz.max(axis=1, keepdims=True) + 1e-12), (loop_name, dc)


def test_hinf_norm_matches_frequency_grid(hinf):
    # Reference: the H-infinity norm evaluated independently, as the peak
    # over a dense frequency grid (DC included) of the largest singular value
    # of the lower LFT of the generalized plant and the controller
    # (StateSpace.lft, not hinfsyn's own closed loop). hinfsyn's optimal
    # controller attains its reported gamma within 2 %; the delivered
    # sub-optimal one stays under its bound and above the optimum.
    w = np.concatenate(([0.0], np.logspace(-4, 4, 4000)))
    P = hinf.generalized_plant

    def grid_norm(K):
        CL = P.lft(control.ss(K.A, K.B, K.C, K.D))
        fr = control.frequency_response(CL, w).complex  # (out, in, w)
        return np.linalg.svd(np.moveaxis(fr, -1, 0), compute_uv=False)[:, 0].max()

    assert grid_norm(hinf.optimal_controller) == pytest.approx(hinf.gamma_optimal, rel=0.02)
    achieved = grid_norm(hinf.controller)
    assert hinf.gamma_optimal * 0.98 <= achieved <= hinf.gamma * (1 + 1e-6)
    assert hinf.gamma == pytest.approx(1.05 * hinf.gamma_optimal, rel=1e-12)
    assert hinf.controller.input_labels == list(cd.HINF_MEASUREMENTS)


def test_hinf_optimum_is_hinfsyn_s(hinf):
    # Reference: control.hinfsyn itself (SLICOT sb10ad's full gamma
    # iteration from 1e100) on the same generalized plant. The design asks
    # sb10ad about far fewer gammas; it must end on hinfsyn's gamma and
    # controller, to rounding.
    P = hinf.generalized_plant
    K, _, gamma, _ = control.hinfsyn(P, len(cd.HINF_MEASUREMENTS), 2)
    assert hinf.gamma_optimal == pytest.approx(float(gamma), rel=1e-12)
    Ko = hinf.optimal_controller
    w = np.logspace(-1, 3, 40)
    ref = control.frequency_response(K, w).complex
    got = control.frequency_response(control.ss(Ko.A, Ko.B, Ko.C, Ko.D), w).complex
    assert np.allclose(got, ref, rtol=1e-6, atol=1e-9 * np.abs(ref).max())


def test_hinf_controller_is_stable_and_well_conditioned(hinf):
    # The delivered controller is itself stable (with the default weights)
    # and has no near-singular pole (hinfsyn's optimal one has poles many
    # decades out); 1e4 rad/s is 16 times the fastest plant pole (612 1/s).
    assert hinf.controller_stable
    assert np.abs(hinf.controller.poles()).max() < 1e4
    CL = hinf.weighted_closed_loop
    assert CL.input_labels == ["w_r", "w_f", "n_0", "n_1", "n_2", "n_3"]
    assert CL.output_labels[0] == "p_comfort"


def test_lqr_gain_solves_the_documented_riccati_equation(model):
    # Reference: scipy's CARE solver (independent of control.lqr/slycot) on
    # the cost written out from the docstring, with non-default weights so
    # that a weight applied as q instead of sqrt(q), or a wrong scale, shows:
    # J = q_a a_w^2 + q_d sum(defl^2)/d0^2 + q_t sum(F^2/N^2) + r sum(u^2)/u0^2.
    import scipy.linalg

    qa, qd, qt, r, d0, u0 = 2.0, 0.5, 3.0, 0.7, 0.03, 800.0
    d = cd.lqr_design(model, comfort_weight=qa, travel_weight=qd, tire_weight=qt,
                      force_weight=r, travel_scale=d0, force_scale=u0)
    G = d.design_model
    P = model.params
    row = {o: G.output_labels.index(o) for o in G.output_labels}
    scale = {"a_w": math.sqrt(qa), "defl_r": math.sqrt(qd) / d0, "defl_f": math.sqrt(qd) / d0,
             "F_tire_r": math.sqrt(qt) / P.static_load_r,
             "F_tire_f": math.sqrt(qt) / P.static_load_f}
    Cz = np.vstack([k * G.C[row[o]] for o, k in scale.items()])
    Dz = np.vstack([k * G.D[row[o]] for o, k in scale.items()])
    R = Dz.T @ Dz + r / u0**2 * np.eye(2)
    X = scipy.linalg.solve_continuous_are(G.A, G.B, Cz.T @ Cz, R, s=Cz.T @ Dz)
    K = np.linalg.solve(R, G.B.T @ X + Dz.T @ Cz)
    np.testing.assert_allclose(d.K, K, rtol=1e-6, atol=1e-9 * np.abs(K).max())


def test_lqr_weights_trade_comfort_against_travel(model, lqr):
    # Monotonicity of the optimum: a heavier comfort weight lowers a_w, a
    # heavier travel weight lowers the travel (class C, 80 km/h).
    base = cd.close_loop(model, lqr.controller)
    comfy = cd.close_loop(model, cd.lqr_design(model, comfort_weight=4.0).controller)
    firm = cd.close_loop(model, cd.lqr_design(model, travel_weight=4.0).controller)
    aw = {n: mc.road_response(lp, "C", U80, ["z_saddle_ddot"], weighting="Wk").rms[0]
          for n, lp in (("base", base), ("comfy", comfy))}
    tr = {n: mc.road_response(lp, "C", U80, ["defl_r", "defl_f"]).rms
          for n, lp in (("base", base), ("firm", firm))}
    assert aw["comfy"] < aw["base"]
    assert np.all(tr["firm"] < tr["base"])


def test_lqr_holds_a_standing_force_against_a_static_wheel_load(model, loops):
    # A state regulator fights a static load: a constant ring force F_tf
    # gives a steady actuator force (the passive and skyhook loops give
    # none). The comparison's force RMS includes it: for the out-of-round
    # tire, force_rms^2 = (mean force)^2 + (RMS of the lines)^2, the mean
    # force being the loop's DC gain times the ring force's mean (Eq 28).
    lqr_dc = control.ss(loops["lqr"].system)[["u_r", "u_f"], ["F_tf"]].dcgain()
    sky_dc = control.ss(loops["skyhook"].system)[["u_r", "u_f"], ["F_tf"]].dcgain()
    assert np.abs(lqr_dc).max() > 1e-3 and np.abs(sky_dc).max() < 1e-9
    R = model.params.R_f
    oor = mc.OutOfRoundness(1.01 * R, R, "front")
    comp = cd.compare_controllers(model, [loops["lqr"]], road_classes=(), speeds_kmh=(80.0,),
                                  nonuniformities={"oor": oor})
    row = comp.select("lqr", "oor")[0]
    om, Y = cd.loop_steady_state(loops["lqr"], oor, U80, ["u_r", "u_f"])
    mean = np.real(Y[:, om == 0].sum(axis=1))
    ac = np.sqrt(np.sum(0.5 * np.abs(Y[:, om > 0]) ** 2, axis=1))
    np.testing.assert_allclose(row.force_rms, np.hypot(mean, ac), rtol=1e-12)
    assert np.all(np.abs(mean) > 1.0)  # newtons: it is really there


def test_hinf_comfort_channel_is_the_weighted_saddle_acceleration(model):
    # Reference: the model's own FRF of z_saddle_ddot per u_f (mc.frf) times
    # comfort_weight times the ISO 2631-1 Wk weighting (comfort module,
    # checked against the standard's table) must be the generalized plant's
    # u_f -> p_comfort channel; with a non-default comfort weight.
    d = cd.hinf_design(model, comfort_weight=5.0)
    w = 2 * np.pi * np.array([0.5, 2.0, 6.3, 20.0])
    Pg = d.generalized_plant
    got = Pg["p_comfort", "u_f"](1j * w)
    ref = 5.0 * mc.standards.weighting_response("Wk", w) * mc.frf(model, w, ["z_saddle_ddot"],
                                                        ["u_f"]).frdata[0, 0]
    np.testing.assert_allclose(got, ref, rtol=1e-8)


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
    road = mc.standards.road_profile("C", 100.0, 0.05, seed=3)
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
    road = mc.standards.road_profile("C", 100.0, 0.05, seed=4)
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
    np.testing.assert_allclose(Y, ss.amplitudes, rtol=1e-7)  # two routes: round-off


def test_comparison_table(model, loops):
    comp = cd.compare_controllers(model, [loops["skyhook"], loops["lqr"]], road_classes=("C",),
                                  speeds_kmh=(80.0,),
                                  nonuniformities={"z_e 2 mm": mc.Eccentricity(0.002, "front")})
    assert {r.controller for r in comp.rows} == {"passive", "skyhook", "lqr"}
    p = comp.select("passive", "ISO 8608 class C", 80.0)[0]
    # Reference: the model's own road response (not the closed-loop route).
    direct = mc.road_response(model, "C", U80, ["z_saddle_ddot"], weighting="Wk").rms[0]
    tire = mc.road_response(model, "C", U80, ["F_tire_r", "F_tire_f"]).rms
    assert p.a_w == pytest.approx(direct, rel=1e-7)  # two routes: round-off
    loads = (model.params.static_load_r, model.params.static_load_f)
    np.testing.assert_allclose(np.array(p.tire_load_rms) * loads, tire, rtol=1e-7)
    # Gaussian tail of the dynamic tire load below minus the static load
    # (closed form, math.erfc): the fraction of time a tire would lift off.
    lift = [0.5 * math.erfc(n / (math.sqrt(2) * s)) for n, s in zip(loads, tire)]
    # (1e-7 on the RMS grows by (N/sigma)^2 ~ 2-5 in the tail probability)
    np.testing.assert_allclose(p.contact_loss, lift, rtol=1e-6)
    assert p.force_rms == (0.0, 0.0)
    assert "closed form" in comp.table()
    assert set(comp.poles) == {"passive", "skyhook", "lqr"}
    assert "skyhook" in comp.poles_table()


def test_comparison_default_grid(model, loops):
    # The default grid: classes B and C at 50, 80 and 120 km/h, with the
    # paper's six front nonuniformities passed in as case objects.
    from motocontrol.paper import nonuniformity_cases

    cases = nonuniformity_cases(model.params)
    comp = cd.compare_controllers(model, [loops["groundhook"], loops["hinf"]],
                                  nonuniformities=cases)
    labels = [c.label for c in cases]
    for name in ("passive", "groundhook", "hinf"):
        for v in (50.0, 80.0, 120.0):
            conds = [r.condition for r in comp.select(name, speed_kmh=v)]
            assert conds == ["ISO 8608 class B", "ISO 8608 class C"] + labels
    # a class C road has 4 times the PSD of class B: RMS values double (linear)
    for name in ("passive", "hinf"):
        b = comp.select(name, "ISO 8608 class B", 80.0)[0]
        c = comp.select(name, "ISO 8608 class C", 80.0)[0]
        assert c.a_w == pytest.approx(2 * b.a_w, rel=1e-9)
        np.testing.assert_allclose(c.travel_rms, 2 * np.array(b.travel_rms), rtol=1e-9)


def test_comparison_to_pandas_and_cases(model, loops):
    # The same figures as the rows, in unit-suffixed columns; the cases may
    # be a mapping or case objects with .label and .excitations.
    from motocontrol.paper import nonuniformity_cases

    cases = nonuniformity_cases(model.params)[2:4]
    steps = []
    comp = cd.compare_controllers(model, [loops["skyhook"]], road_classes=("C",),
                                  speeds_kmh=(80.0,), nonuniformities=cases,
                                  progress=lambda i, n, msg: steps.append((i, n, msg)))
    same = cd.compare_controllers(model, [loops["skyhook"]], road_classes=("C",),
                                  speeds_kmh=(80.0,),
                                  nonuniformities={c.label: c.excitations for c in cases})
    assert comp.rows == same.rows
    assert [i for i, _, _ in steps] == list(range(len(comp.rows)))
    assert {n for _, n, _ in steps} == {len(comp.rows)} == {6}
    assert steps[0][2] == "passive: ISO 8608 class C at 80 km/h (closed form)"
    df = comp.to_pandas()
    assert list(df.columns) == ["controller", "condition", "speed_kmh", "method", "a_w_m_s2",
                                "travel_rms_r_m", "travel_rms_f_m", "tire_load_rms_r",
                                "tire_load_rms_f", "contact_loss_r", "contact_loss_f",
                                "force_rms_r_n", "force_rms_f_n", "power_mean_r_w",
                                "power_mean_f_w", "stroke_exceedance_r", "stroke_exceedance_f"]
    assert len(df) == len(comp.rows)
    for r, (_, d) in zip(comp.rows, df.iterrows()):
        assert (d.controller, d.condition, d.speed_kmh, d.method) == (
            r.controller, r.condition, r.speed_kmh, r.method)
        assert d.a_w_m_s2 == r.a_w
        assert (d.travel_rms_r_m, d.travel_rms_f_m) == r.travel_rms
        assert (d.force_rms_r_n, d.force_rms_f_n) == r.force_rms
    with pytest.raises(TypeError, match="nonuniformity_cases"):
        cd.compare_controllers(model, [], road_classes=(), nonuniformities=None)
    with pytest.raises(TypeError, match=r"\.label and \.excitations"):
        cd.compare_controllers(model, [], road_classes=(), nonuniformities=[1.0])


@pytest.mark.usefixtures("no_show_and_close")
def test_comparison_plot_is_a_control_plot(model, loops):
    # Grouped bars: one panel per quantity (rows) and speed (columns), one
    # bar series per controller, each bar the row's value (travel in mm).
    comp = cd.compare_controllers(model, [loops["skyhook"], loops["lqr"]],
                                  road_classes=("B", "C"), speeds_kmh=(50.0, 80.0))
    cp = comp.plot(["a_w", "travel"], title="test")
    assert isinstance(cp, control.ControlPlot)
    assert cp.axes.shape == cp.lines.shape == (2, 2)
    bars = cp.lines[0, 1]
    assert [b.get_label() for b in bars] == ["passive", "skyhook", "lqr"]
    heights = [p.get_height() for p in bars[2].patches]
    assert heights == [comp.select("lqr", f"ISO 8608 class {c}", 80.0)[0].a_w for c in "BC"]
    travel = [p.get_height() for p in cp.lines[1, 0][0].patches]
    assert travel == [1e3 * max(comp.select("passive", f"ISO 8608 class {c}", 50.0)[0]
                                .travel_rms) for c in "BC"]
    assert [t.get_text() for t in cp.legend.get_texts()] == ["passive", "skyhook", "lqr"]
    # laid out by tight_layout, no engine left: savefig draws the figure once
    assert cp.figure.get_layout_engine() is None
    with pytest.raises(ValueError, match="unknown quantity"):
        comp.plot("comfort")
    with pytest.raises(ValueError, match="nothing to draw"):
        comp.plot(controllers=["nobody"])


def test_design_summaries_to_pandas(lqr, hinf):
    a = lqr.to_pandas()
    assert len(a) == 1 and a.controller[0] == "lqr"
    assert a.slowest_pole_re_1_s[0] == lqr.closed_loop_poles.real.max() < 0
    assert a.force_scale_n[0] == 1000.0
    b = hinf.to_pandas()
    assert (b.gamma[0], b.gamma_optimal[0]) == (hinf.gamma, hinf.gamma_optimal)
    assert b.controller_order[0] == hinf.controller.nstates
    assert bool(b.controller_stable[0]) is hinf.controller_stable


def test_control_design_error_is_shown_at_the_package():
    assert cd.ControlDesignError.__module__ == "motocontrol.control"
    assert cd.loop.ControlDesignError is cd.ControlDesignError


def test_periodic_lift_off_fraction():
    # Closed form: F = A cos(w t) is below -N for the fraction arccos(N/A)/pi
    # of the time.
    A, N = 3.0, 1.5
    wave = _lines_waveform(np.array([0.0, 7.0]), np.array([[0.0, A]]))
    frac = np.mean(wave < -N)
    assert frac == pytest.approx(math.acos(N / A) / math.pi, abs=2.0 / wave.size)


def test_semi_active_comparison_has_a_simulated_passive_baseline(model):
    comp = cd.compare_controllers(model, [cd.semi_active_skyhook(model)], road_classes=(),
                                  speeds_kmh=(80.0,),
                                  nonuniformities={"z_e 2 mm": mc.Eccentricity(0.002, "front")})
    sim = comp.select(method="simulation")
    assert [r.controller for r in sim] == ["passive", "semi_active"]
    exact = comp.select("passive", method="closed form")[0]
    # Reference: the passive loop's exact steady state. The simulated record
    # (1 s after a start from rest) is within 3 % of it: the transient left.
    assert sim[0].a_w == pytest.approx(exact.a_w, rel=0.03)
    assert sim[1].force_rms[1] > 1.0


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
    lambda: cd.hinf_design(mc.build_model(), suboptimality=0.9),
    lambda: cd.compare_controllers(mc.build_model(), [], road_length_m=-5.0),
])
def test_negative_gains_and_weights(make):
    with pytest.raises(ValueError, match=r"must be (non-negative|positive|a number in|at least 1)"):
        make()


def test_groundhook_damps_wheel_hop_with_absolute_coupling():
    # Karnopp's groundhook is a damper from the wheel to the ground: it damps
    # the wheel-hop resonance of the dynamic tire load. With the absolute
    # coupling (suspension on the wheel disc) the peak of |F_tire_f/zg_f|
    # near the wheel-hop mode (22.5 Hz there) drops. With Eq 10 as printed
    # the "wheel side" of the suspension is Z_W + Z_T and it does not (see
    # docs/control.rst).
    m = mc.build_model(coupling="absolute")
    w = 2 * np.pi * np.linspace(10.0, 35.0, 500)
    peak = {}
    for name, loop in (("passive", cd.passive_loop(m)),
                       ("groundhook", cd.close_loop(m, cd.groundhook(500.0)))):
        peak[name] = control.frequency_response(loop.system["F_tire_f", "zg_f"], w).magnitude.max()
    assert peak["groundhook"] < 0.7 * peak["passive"]


def test_non_stabilising_design_is_reported(model):
    # Negative sky damping (positive feedback of the sprung velocity) pumps
    # the bounce mode: the loop must be refused, not returned.
    pump = control.ss([], [], [], [[8000.0, 0.0], [0.0, 8000.0]],
                      inputs=["z_susp_r_dot", "z_susp_f_dot"], outputs=["u_r", "u_f"],
                      name="pump")
    with pytest.raises(cd.ControlDesignError, match="does not stabilize"):
        cd.close_loop(model, pump)
    # the same as a transfer function (or any other LTI form) is checked too
    tf = control.tf([8000.0], [1.0], inputs=["z_susp_f_dot"], outputs=["u_f"], name="pump_tf")
    with pytest.raises(cd.ControlDesignError, match="does not stabilize"):
        cd.close_loop(model, tf)
    with pytest.raises(TypeError, match="controller must be a python-control system"):
        cd.close_loop(model, np.eye(2))
    # a nonlinear controller whose loop is unstable at rest
    nl = control.nlsys(None, lambda t, x, u, p: np.array([8000.0 * u[0]]),
                       inputs=["z_susp_f_dot"], outputs=["u_f"], name="pump_nl")
    with pytest.raises(cd.ControlDesignError, match="linearized at rest"):
        cd.close_loop(model, nl)


def test_comparison_refuses_ambiguous_loops(model, loops):
    with pytest.raises(ValueError, match="used twice"):
        cd.compare_controllers(model, [loops["skyhook"], loops["skyhook"]], road_classes=())
    with pytest.raises(ValueError, match="reserved for the passive loop"):
        cd.compare_controllers(model, [loops["passive"]], road_classes=())
    other = mc.build_model(coupling="absolute")
    with pytest.raises(ValueError, match="different model"):
        cd.compare_controllers(other, [loops["skyhook"]], road_classes=())


def test_semi_active_asked_to_add_energy(model):
    with pytest.raises(cd.ControlDesignError, match="cannot add energy"):
        cd.semi_active_skyhook(model, c_min=-50.0)
    with pytest.raises(ValueError, match="must not exceed c_max"):
        cd.SemiActiveDamper(c_sky=100.0, c_min=500.0, c_max=100.0)
    with pytest.raises(TypeError, match=r"c_sky \[N s/m\] must be a real number"):
        cd.semi_active_skyhook(model, c_sky="2500")


def test_nonlinear_loop_has_no_closed_form(model):
    loop = cd.semi_active_skyhook(model)
    with pytest.raises(ValueError, match="nonlinear"):
        mc.road_response(loop, "C", U80, ["z_saddle_ddot"])
    with pytest.raises(cd.ControlDesignError, match="nonlinear"):
        loop.poles()


def test_package_designs_disk_margins_at_the_plant_input(loops):
    # The disk margins measured by hand at the plant input (L = -K P built with
    # python-control glue): LQR 0.76, H-infinity 0.35; both controllers stable.
    for name, expected in (("lqr", 0.76), ("hinf", 0.35)):
        d = cd.loop_diagnostics(loops[name])
        assert d.disk_margin == pytest.approx(expected, abs=0.01), name
        assert d.controller_stable, name
