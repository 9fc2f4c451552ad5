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
    assert _match(lqg.lqr_poles, np.concatenate([lqr.closed_loop_poles, hp]), 1e-5) < 1e-6
    assert np.all(lqg.estimator_poles.real < 0)


def test_lqg_defaults_are_robust_and_help(model, lqg):
    # The thresholds of the design (disk margin 0.3, no softer than the
    # passive bike), a stable controller, and comfort: a_w below 0.75 times
    # the passive value on class C at 80 km/h (measured 0.65; the full-state
    # LQR, which needs every state, reaches 0.44).
    assert lqg.disk_margin >= 0.3
    assert lqg.static_compliance <= 1.0
    assert lqg.controller_stable
    assert _aw(lqg.loop) < 0.75 * _aw(cd.passive_loop(model))
    assert list(lqg.controller.input_labels) == list(cd.LQG_MEASUREMENTS)
    row = lqg.to_pandas()
    assert row.loc[0, "disk_margin"] == lqg.disk_margin and len(row) == 1


def test_static_compliance_of_a_spring_and_of_a_damper(model):
    # Closed forms: a pure damper (the skyhook) holds no static force, so its
    # static sag is the passive one; an extra spring u = -k defl at both
    # suspensions makes the bike stiffer (a ratio below 1).
    P = model.params
    passive = cd.static_compliance(model)
    assert cd.static_compliance(model, cd.skyhook(2000.0)) == pytest.approx(passive, rel=1e-9)
    k = control.ss([], [], [], np.diag([-P.k_r, -P.k_f]), inputs=["defl_r", "defl_f"],
                   outputs=["u_r", "u_f"])
    assert cd.static_compliance(model, k) < 0.9 * passive


FRAGILE = {"defl_r": 1e-5, "defl_f": 1e-5, "z_susp_r_ddot": 0.05, "z_susp_f_ddot": 0.05}


def test_fragile_lqg_is_refused(model):
    # Measured: an LQG from deflection and acceleration measurements had a
    # disk margin of 0.002 and 573 times the passive static sag. Precise
    # deflection sensors without the load model reproduce it (0.004, 810 x)
    # and the margin check refuses it, naming the figure; the softening
    # check (max_static_softening = 3) would refuse it too.
    with pytest.raises(cd.ControlDesignError, match="disk margin of 0.00"):
        cd.lqg_design(model, sensor_noise=FRAGILE, load_noise=0)
    d = cd.lqg_design(model, sensor_noise=FRAGILE, load_noise=0, min_disk_margin=0,
                      max_static_softening=np.inf)
    assert d.disk_margin < 0.01 and d.static_compliance > 100


def test_lqg_bad_input(model):
    with pytest.raises(ValueError, match="absolute road height"):
        cd.lqg_design(model, measurements=["defl_r", "z"])
    with pytest.raises(ValueError, match="sensor_noise"):
        cd.lqg_design(model, sensor_noise={"z_ddot": 1.0})
    with pytest.raises(ValueError, match="accel_highpass_hz"):
        cd.lqg_design(model, accel_highpass_hz=0.0)
    with pytest.raises(ValueError, match="unknown measurement"):
        cd.lqg_design(model, measurements=["nope"])


# --- pickling ------------------------------------------------------------------


def _same(a, b, path="obj"):
    """Equality as pickling promises it, field by field (raises AssertionError).

    Python-control systems: the same class, matrices bit for bit, dt, name and
    signal names (a nonlinear system: the same names and the same
    linearization at rest); arrays and data frames: bit for bit; dataclasses,
    mappings, sequences, other objects' attributes: element by element; a
    model: equal parameters and coupling and the same state-space matrices;
    anything else: ``==``.
    """
    import dataclasses
    import functools

    assert type(a) is type(b), (path, type(a), type(b))
    if isinstance(a, control.StateSpace):
        for x in "ABCD":
            assert np.array_equal(getattr(a, x), getattr(b, x)), (path, x)
        assert a.dt == b.dt and a.name == b.name, path
        assert (a.input_labels, a.output_labels, a.state_labels) == (
            b.input_labels, b.output_labels, b.state_labels), path
    elif isinstance(a, control.InputOutputSystem) and not isinstance(a, control.LTI):
        assert (a.name, a.input_labels, a.output_labels, a.nstates) == (
            b.name, b.input_labels, b.output_labels, b.nstates), path
        la, lb = (control.linearize(s, np.zeros(s.nstates), np.zeros(s.ninputs)) for s in (a, b))
        for x in "ABCD":
            assert np.array_equal(getattr(la, x), getattr(lb, x)), (path, "linearized", x)
    elif isinstance(a, control.TimeResponseData):
        for f in ("time", "outputs", "inputs"):
            _same(getattr(a, f), getattr(b, f), f"{path}.{f}")
        assert a.output_labels == b.output_labels and a.input_labels == b.input_labels, path
    elif isinstance(a, mc.MotorcycleModel):
        assert a.params == b.params and a.coupling == b.coupling, path
        _same(a.ride_state_space(), b.ride_state_space(), path + ".ride_state_space()")
    elif hasattr(a, "equals") and hasattr(a, "columns"):   # a pandas DataFrame
        assert a.equals(b) and list(a.columns) == list(b.columns), path
    elif isinstance(a, np.ndarray):
        assert a.shape == b.shape and np.array_equal(a, b, equal_nan=a.dtype.kind in "fc"), path
    elif dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            _same(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")
    elif isinstance(a, functools.partial):
        assert a.func is b.func, path
        _same(a.args, b.args, path + ".args")
        _same(a.keywords, b.keywords, path + ".keywords")
    elif isinstance(a, dict):
        assert list(a) == list(b), path
        for k in a:
            _same(a[k], b[k], f"{path}[{k!r}]")
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and math.isnan(a):
        assert math.isnan(b), path
    elif hasattr(a, "__dict__") and not callable(a):   # a plain class: its attributes
        _same(vars(a), vars(b), path)
    else:
        assert a == b, path


@pytest.fixture(scope="module")
def pickled_objects(model, lqg):
    sky = cd.close_loop(model, cd.skyhook(2000.0))
    ecc = mc.Eccentricity(0.002, "front")
    t = np.arange(0.0, 0.05, 1e-3)
    return {
        "model": model,
        "loop": sky,
        "sampled_data_loop": cd.close_loop(model, control.c2d(cd.skyhook(2000.0), 1e-3)),
        "semi_active": cd.semi_active_skyhook(model),
        "lqr": cd.lqr_design(model),
        # hinf_design takes seconds: a HinfDesign of small systems pickles the same way
        "hinf": cd.HinfDesign(sky.controller, 1.1, 1.0, sky.controller, sky.system,
                              sky.system, {"comfort": 3.0}),
        "tradeoff": cd.lqr_tradeoff(model, (1.0,)),
        "lqg": lqg,
        "comparison": cd.compare_controllers(model, [sky], road_classes=("C",),
                                             speeds_kmh=(80.0,), progress=False),
        "road_response": mc.road_response(sky, "C", U80, ["z_saddle_ddot"]),
        "random_road_comfort": mc.random_road_comfort(model, "C", U80),
        "nonuniformity_comfort": mc.nonuniformity_comfort(model, ecc, U80),
        "steady_state": mc.steady_state(model, ecc, U80),
        "simulation": mc.simulate(model, ecc, U80, t),
        "closed_loop_simulation": cd.simulate_closed_loop(sky, ecc, U80, t),
        "modal_table": mc.modal_table(model),
    }


def test_models_loops_and_results_pickle_to_equal_objects(pickled_objects):
    # Measured: a loop did not pickle (a python-control StateSpace holds a
    # lambda). Reference: the original object, compared field by field.
    import pickle

    for name, obj in pickled_objects.items():
        back = pickle.loads(pickle.dumps(obj))
        _same(obj, back, name)


def test_a_nonlinear_loop_without_a_rebuild_does_not_pickle(model):
    import pickle

    semi = cd.semi_active_skyhook(model)
    bare = cd.ClosedLoop(semi.name, semi.system, model, semi.controller, False, {})
    with pytest.raises(TypeError, match="cannot be pickled"):
        pickle.dumps(bare)


def test_a_loop_is_evaluated_in_a_process_pool(model, pickled_objects):
    # Reference: the same evaluation in this process (same code, same
    # arithmetic: equal to round-off).
    from concurrent.futures import ProcessPoolExecutor

    loop = pickled_objects["loop"]
    with ProcessPoolExecutor(2) as pool:
        there = pool.submit(mc.road_response, loop, "C", U80, ["z_saddle_ddot"]).result()
    here = mc.road_response(loop, "C", U80, ["z_saddle_ddot"])
    np.testing.assert_allclose(there.rms, here.rms, rtol=1e-12)


# --- the comparison: progress and a compact table --------------------------------


def test_comparison_shows_progress_and_a_compact_table(model, capsys):
    # Measured: compare_controllers printed nothing while it ran, and its
    # table had 96 rows. Now: one progress line per row on stderr when asked
    # (the default on a terminal), and one table line per loop and speed,
    # within 100 columns; every row stays in to_pandas().
    from motocontrol.paper import nonuniformity_cases

    loops = [cd.close_loop(model, cd.skyhook(2000.0)), cd.close_loop(model, cd.groundhook(500.0)),
             cd.close_loop(model, cd.hybrid_hook(2000.0, 0.7))]
    comp = cd.compare_controllers(model, loops, nonuniformities=nonuniformity_cases(model.params),
                                  progress=True)
    err = capsys.readouterr().err.splitlines()
    assert len(err) == len(comp.rows) == 4 * 3 * 8   # loops x speeds x (2 roads + 6 cases)
    assert err[0].startswith("[1/96] passive: ISO 8608 class B at 50 km/h")
    lines = comp.table().splitlines()
    assert max(map(len, lines)) <= 100 and len(lines) <= 30
    assert len(comp.table(full=True).splitlines()) == 96 + 2     # header and rule
    assert len(comp.to_pandas()) == 96
    # the compact line's a_w per class and worst travel are the rows' figures
    sky80 = [ln for ln in lines if ln.startswith("skyhook ") and " 80 " in ln][0].split()
    rows = comp.select("skyhook", speed_kmh=80.0)
    b, c = (comp.select("skyhook", f"ISO 8608 class {k}", 80.0)[0].a_w for k in "BC")
    assert sky80[2] == f"{b:.3f}/{c:.3f}"
    assert sky80[4] == f"{1e3 * max(max(r.travel_rms) for r in rows):.1f}"
    cd.compare_controllers(model, loops[:1], road_classes=("C",), speeds_kmh=(80.0,),
                           progress=False)
    assert capsys.readouterr().err == ""
    with pytest.raises(TypeError, match="progress"):
        cd.compare_controllers(model, loops[:1], progress="yes")


# --- the LQR trade-off -----------------------------------------------------------


def test_lqr_tradeoff_buys_comfort_with_the_comfort_weight(model):
    # More comfort weight, lower a_w (the optimum of a cost weighting a_w more
    # cannot have more a_w); the passive figures are the open model's own
    # road response (an independent route, round-off agreement).
    import matplotlib

    matplotlib.use("Agg")
    tr = cd.lqr_tradeoff(model, (0.1, 1.0, 10.0))
    df = tr.to_pandas()
    assert list(df.comfort_weight) == [0.1, 1.0, 10.0]
    assert np.all(np.diff(df.a_w_m_s2) < 0)
    direct = mc.road_response(model, "C", U80, ["z_saddle_ddot"], weighting="Wk").rms[0]
    assert tr.passive["a_w_m_s2"] == pytest.approx(direct, rel=1e-7)
    assert np.all(df.a_w_m_s2 < tr.passive["a_w_m_s2"])
    cp = tr.plot()
    assert isinstance(cp, control.ControlPlot) and cp.axes.shape == (1, 2)
    np.testing.assert_allclose(cp.lines[0, 0][0].get_ydata(), df.a_w_m_s2)
    assert cp.figure.get_layout_engine() is None  # laid out once: savefig draws once
    import matplotlib.pyplot as plt

    plt.close(cp.figure)
    with pytest.raises(ValueError, match="comfort_weights"):
        cd.lqr_tradeoff(model, [])
