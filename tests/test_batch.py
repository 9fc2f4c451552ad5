"""ModelBatch: every row equals the single-model result; every bad row named.

Reference throughout: the single-model functions (build_model, modal_table,
frf_array, steady_state_sweep), themselves checked against an independent
Lagrange derivation and the paper's Table 1 (test_lagrange, test_modal).
Tolerance 1e-9 relative: both sides are exact evaluations in double
precision (modal sums checked for cancellation, or direct solves), so they
differ by round-off only (about 1e-13 measured).
"""

import numpy as np
import pandas as pd
import pytest

import motocontrol as mc
from motocontrol import paper

P = mc.MotorcycleParameters.paper()
RTOL = 1e-9
SPEEDS = np.array([mc.kmh(v) for v in (30.0, 80.0, 160.0)])


def _varied(n, seed, fields=("k_tvr", "k_tvf", "k_vr", "k_vf", "m_wr", "m_tf", "m", "I",
                             "c_r", "c_f", "b", "x_saddle")):
    rng = np.random.default_rng(seed)
    cols = {f: getattr(P, f) * (1 + 0.15 * rng.uniform(-1, 1, n)) for f in fields}
    return cols


@pytest.fixture(scope="module")
def damped():
    # tread and tire dampings nonzero: the input-rate terms and damped ring modes
    cols = _varied(6, 3)
    cols.update(c_tvr=np.linspace(0.0, 400.0, 6), c_tvf=np.linspace(300.0, 0.0, 6),
                c_vr=50.0, c_theta_f=2.0, c_lr=10.0)
    return mc.ModelBatch(cols, base=P)


def test_modal_frequencies_and_damping_equal_the_modal_table(damped):
    f, z = damped.modal_frequencies(), damped.damping_ratios()
    assert f.shape == z.shape == (6, 10) and np.all(np.diff(f, axis=1) >= 0)
    for i in range(len(damped)):
        table = mc.modal_table(damped.model(i))
        assert f[i] == pytest.approx(table.frequencies_hz, rel=RTOL)
        assert z[i] == pytest.approx([m.damping_ratio for m in table], rel=RTOL, abs=1e-12)


def test_paper_row_gives_table_1():
    # the paper's Table 1 (coupling as printed), through a batch of one
    batch = mc.ModelBatch([P])
    assert batch.modal_frequencies()[0] == pytest.approx(
        [1.87, 2.67, 15.80, 17.40, 22.85, 23.28, 41.56, 41.72, 83.27, 98.81], abs=0.006)


def test_matrices_equal_build_model(damped):
    for i in range(len(damped)):
        m = damped.model(i)
        for name in ("M", "C", "K", "K_w", "C_w", "B_f"):
            assert np.allclose(getattr(damped, name)[i], getattr(m, name), rtol=1e-14, atol=0)


@pytest.mark.parametrize("coupling", ["paper", "absolute"])
def test_frequency_response_equals_frf_array(coupling):
    cols = _varied(4, 5)
    cols.update(c_tvr=200.0, c_tvf=150.0)
    batch = mc.ModelBatch(cols, base=P, coupling=coupling)
    outputs = ["z_saddle_ddot", "F_tire_f", "defl_r", "z_tr_ddot", "phi_tf"]
    inputs = ["zg_f", "e_r", "F_tr", "T_tf", "u_f"]
    w = 2 * np.pi * np.concatenate([[0.0], np.logspace(-1, 4, 120)])
    H = batch.frf(w, outputs, inputs)
    assert H.shape == (4, 5, 5, w.size)
    for i in range(len(batch)):
        ref, _, _ = mc.frf_array(batch.model(i), w, outputs, inputs)
        scale = np.abs(ref).max(axis=-1, keepdims=True)
        assert np.all(np.abs(H[i] - ref) <= RTOL * scale)


def test_steady_state_equals_steady_state_sweep(damped):
    # an imbalance and a run-out on the same wheel (one line), an out-of-round
    # tire on the other (the constant part and its harmonics)
    ex = [mc.MassImbalance(0.1, "front", angle=0.4), mc.Eccentricity(0.001, "front", angle=1.0),
          mc.OutOfRoundness(1.01 * P.R_r, P.R_r, "rear")]
    outs = ["z_saddle_ddot", "F_tire_r", "defl_f", "z"]
    res = damped.steady_state(ex, SPEEDS, outs)
    assert res.rms.shape == (6, 3, 4)
    for i in range(len(damped)):
        sweep = mc.steady_state_sweep(damped.model(i), ex, SPEEDS, outputs=outs)
        ref, per = sweep.rms, sweep.responses
        assert res.rms[i] == pytest.approx(ref, rel=RTOL)
        for j, r in enumerate(per):  # the lines themselves, by frequency, relative to
            # each output's largest line (a static deflection that is exactly zero
            # comes out as round-off on both sides)
            got = {round(float(w), 6): res.amplitudes[i, j, :, g]
                   for g, w in enumerate(res.omega[i, j])}
            scale = np.abs(r.amplitudes).max(axis=1)
            for k, w in enumerate(r.omega):
                assert np.all(np.abs(got[round(float(w), 6)] - r.amplitudes[:, k])
                              <= RTOL * scale)


def test_paper_cases_rms_equal_the_loop():
    cols = _varied(3, 11)
    batch = mc.ModelBatch(cols, base=P)
    for case in paper.nonuniformity_cases(P):
        got = batch.steady_state_rms(case.excitations, SPEEDS, "z_ddot")
        for i in range(3):
            ref = mc.steady_state_sweep(batch.model(i), case.excitations, SPEEDS,
                                        outputs=["z_ddot"]).rms[:, 0]
            assert got[i] == pytest.approx(ref, rel=RTOL)


def test_rear_and_front_lines_at_one_frequency_are_one_line():
    # equal radii in row 1: a rear imbalance and a front run-out share their
    # frequency there and must be added before squaring (the single model
    # merges them); in row 0 they are distinct lines
    batch = mc.ModelBatch({"R_f": np.array([P.R_f, P.R_r])}, base=P)
    ex = [mc.MassImbalance(0.2, "rear"), mc.Eccentricity(0.002, "front", angle=2.0)]
    got = batch.steady_state_rms(ex, SPEEDS, "z_saddle_ddot")
    for i in range(2):
        ref = mc.steady_state_sweep(batch.model(i), ex, SPEEDS, outputs=["z_saddle_ddot"]).rms
        assert got[i] == pytest.approx(ref[:, 0], rel=RTOL)
    lines = batch.steady_state(ex, SPEEDS, ["z_saddle_ddot"])
    independent = np.sqrt((np.abs(lines.amplitudes[1, :, 0]) ** 2 / 2).sum(axis=-1))
    assert not np.allclose(got[1], independent, rtol=1e-3)  # the merge matters here


def test_zero_excitation_is_zero():
    batch = mc.ModelBatch(_varied(2, 1), base=P)
    assert np.all(batch.steady_state_rms(mc.Eccentricity(0.0, "rear"), SPEEDS, "z_ddot") == 0)


def test_inputs_in_every_form_give_the_same_batch():
    cols = _varied(3, 2)
    sets = [P.replace(**{f: float(v[i]) for f, v in cols.items()}) for i in range(3)]
    frame = pd.DataFrame({f: [getattr(p, f) for p in sets] for f in P.as_dict()},
                         index=["a", "b", "c"])
    batches = [mc.ModelBatch(cols, base=P), mc.ModelBatch(sets), mc.ModelBatch(frame)]
    for b in batches[1:]:
        assert np.array_equal(b.K, batches[0].K) and np.array_equal(b.M, batches[0].M)
    assert batches[2].to_pandas().index.tolist() == ["a", "b", "c"]
    assert batches[1].params(2) == sets[2]
    assert list(batches[0].column("m")) == [p.m for p in sets]


@pytest.mark.parametrize("change, kind, match", [
    ({"m": [P.m, -1.0, P.m]}, ValueError, r"parameter set 1: parameter 'm' .*positive"),
    ({"b": [P.b, P.b, 2.0]}, ValueError, r"parameter set 2: parameter 'b' .*wheelbase"),
    ({"k_r": [P.k_r, np.nan, P.k_r]}, ValueError, r"parameter set 1: parameter 'k_r' .*finite"),
    ({"c_f": [0.0, 0.0, -5.0]}, ValueError, r"parameter set 2: parameter 'c_f' .*negative"),
    ({"I": [P.I, 1e31, P.I]}, ValueError, r"parameter set 1: parameter 'I' .*outside"),
    ({"m": [P.m, 10**400, P.m]}, ValueError, r"parameter set 1: parameter 'm' .*finite"),
    ({"m": [P.m, True, P.m]}, TypeError, r"parameter set 1: parameter 'm' .*real number"),
    ({"m": [P.m, "heavy", P.m]}, TypeError, r"parameter set 1: parameter 'm' .*real number"),
    ({"m": [P.m, 1e-25, P.m]}, ValueError, r"parameter set 1: the parameter set gives a "
                                           r"numerically degenerate model"),
    ({"mass": [1.0, 2.0, 3.0]}, TypeError, r"unknown parameter\(s\) \['mass'\]"),
    ({"m": [1.0, 2.0], "I": [1.0, 2.0, 3.0]}, ValueError, r"differ in length"),
])
def test_bad_rows_are_named(change, kind, match):
    with pytest.raises(kind, match=match):
        mc.ModelBatch(change, base=P)


def test_bad_row_of_a_frame_names_its_index_and_missing_fields_are_named():
    frame = pd.DataFrame({f: [v, v] for f, v in P.as_dict().items()}, index=["ok", "bad"])
    frame.loc["bad", "R_f"] = 0.0
    with pytest.raises(ValueError, match=r"parameter set 1 \(index 'bad'\): parameter 'R_f'"):
        mc.ModelBatch(frame)
    with pytest.raises(TypeError, match=r"lacks the parameter\(s\) \['m_wr'"):
        mc.ModelBatch({"m": [1.0]})
    with pytest.raises(ValueError, match="empty"):
        mc.ModelBatch([])
    # a column twice would keep one of the two silently: refused, named
    twice = pd.DataFrame([[2e4, 5e4], [3e4, 6e4]], columns=["k_tvr", "k_tvr"])
    with pytest.raises(ValueError, match=r"params: .*'k_tvr' more than once"):
        mc.ModelBatch(twice, base=P)


def test_excitation_beyond_a_rows_bound_names_the_row():
    # 2 cm of run-out is within 10 % of the paper's 0.325 m tire, not of 0.15 m
    batch = mc.ModelBatch({"R_r": np.array([P.R_r, 0.15])}, base=P)
    with pytest.raises(ValueError, match=r"parameter set 1: eccentricity amplitude .*R_r = 0.15"):
        batch.steady_state_rms(mc.Eccentricity(0.02, "rear"), SPEEDS, "z_ddot")
    with pytest.raises(ValueError, match=r"speed"):
        batch.steady_state_rms(mc.Eccentricity(0.001, "rear"), [-1.0], "z_ddot")
    with pytest.raises(ValueError, match="not periodic"):
        batch.steady_state_rms(mc.standards.road_profile("C", 100.0, 0.05, seed=1), SPEEDS,
                               "z_ddot")
    with pytest.raises(ValueError, match="z_dd"):
        batch.steady_state_rms(mc.Eccentricity(0.001, "rear"), SPEEDS, "z_dd")


# ------------------------------------------------------------ comfort (ride layer)
@pytest.mark.parametrize("point", ["z_ddot", "z_saddle_ddot", 0.3])
def test_batch_comfort_equals_comfort_map(point):
    # reference: comfort_map of each row's own model (ISO 2631:1978 bands and
    # exposure, ISO 2631-1 Wk a_w on the exact steady state)
    cols = _varied(5, 8)
    batch = mc.ModelBatch(cols, base=P)
    speeds = mc.kmh(np.linspace(20.0, 200.0, 10))
    ex = [mc.MassImbalance(0.1, "front"), mc.Eccentricity(0.001, "rear"),
          mc.OutOfRoundness(1.01 * P.R_f, P.R_f, "front")]
    got = mc.batch_comfort(batch, ex, speeds, point=point)
    for i in range(len(batch)):
        ref = mc.comfort_map(batch.model(i), {"ex": ex}, speeds, point=point)
        assert got.exposure_h[i] == pytest.approx(ref.exposure_h[0], rel=RTOL)
        assert got.a_w[i] == pytest.approx(ref.a_w[0], rel=RTOL)
        assert list(got.relation[i]) == list(ref.relation[0])
        assert np.array_equal(got.limiting_band_hz[i], ref.limiting_band_hz[0], equal_nan=True)
        for j, r in enumerate(ref.results[0]):
            assert got.band_rms[i, j] == pytest.approx(r.spectrum.rms, rel=RTOL, abs=1e-15)


def test_batch_comfort_adds_coincident_lines_and_reports_below():
    # equal radii in row 1: the rear imbalance and the front run-out share a line
    batch = mc.ModelBatch({"R_f": np.array([P.R_f, P.R_r])}, base=P)
    ex = [mc.MassImbalance(0.2, "rear"), mc.Eccentricity(0.002, "front", angle=2.0)]
    speeds = mc.kmh(np.array([40.0, 90.0, 150.0]))
    got = mc.batch_comfort(batch, ex, speeds, point="z_saddle_ddot", weighting="Wd",
                           kind="fatigue_decreased_proficiency")
    for i in range(2):
        ref = mc.comfort_map(batch.model(i), {"ex": ex}, speeds, point="z_saddle_ddot",
                             weighting="Wd", kind="fatigue_decreased_proficiency")
        assert got.a_w[i] == pytest.approx(ref.a_w[0], rel=RTOL)
        assert got.exposure_h[i] == pytest.approx(ref.exposure_h[0], rel=RTOL)
    below = got.below(8.0)
    assert np.array_equal(below, (got.exposure_h < 8.0) | (got.relation == "<"))
    frame = got.to_pandas()
    assert len(frame) == 6 and list(frame.columns) == [
        "set", "speed_kmh", "exposure_h", "relation", "limiting_band_hz", "a_w"]


def test_batch_comfort_refuses_a_point_outside_a_rows_wheelbase():
    batch = mc.ModelBatch({"b": np.array([P.b, 0.2])}, base=P)
    with pytest.raises(ValueError, match=r"parameter set 1: point -0.5 \[m\] lies outside"):
        mc.batch_comfort(batch, mc.MassImbalance(0.1, "front"), [20.0], point=-0.5)
    with pytest.raises(ValueError, match="kind"):
        mc.batch_comfort(batch, mc.MassImbalance(0.1, "front"), [20.0], kind="comfy")
    with pytest.raises(TypeError, match="ModelBatch"):
        mc.batch_comfort(mc.build_model(), mc.MassImbalance(0.1, "front"), [20.0])
