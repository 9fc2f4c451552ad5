"""Design studies: sensitivities, Monte Carlo, match mounting, tolerance specs.

References: Euler's theorem on homogeneous functions (closed form), and
central finite differences of the single-model path (modal_table,
nonuniformity_comfort on models built at p (1 +- h)), an independent
evaluation of the same derivatives; the single-model path per sample
(Monte Carlo), a brute-force angle scan (mounting, worst mounting), and the
closed form of a line linear in its amplitude against the ISO 2631:1978
boundary table (tolerances).
"""

import matplotlib
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import study

matplotlib.use("Agg")
P = mc.MotorcycleParameters.paper()
EX = [mc.MassImbalance(0.1, "front"), mc.Eccentricity(0.001, "rear")]
SPEEDS = mc.kmh(np.array([50.0, 80.0, 120.0]))


@pytest.fixture(scope="module")
def sens():
    return study.sensitivity(mc.build_model(), excitations=EX, speeds=SPEEDS,
                             point="z_saddle_ddot")


def test_modal_elasticities_obey_euler_homogeneity(sens):
    # M is linear in the masses and inertias, K in the stiffnesses, so
    # w^2(lambda K, M) = lambda w^2 and w^2(K, lambda M) = w^2 / lambda:
    # the elasticities of every frequency sum to +1/2 over the stiffnesses
    # and to -1/2 over the masses and inertias (Euler), and the dampings do
    # not enter the undamped frequencies at all.
    names = sens.parameters
    stiff = [k for k, p in enumerate(names) if p.startswith("k_")]
    inert = [k for k, p in enumerate(names) if p[0] in "mI"]
    damp = [k for k, p in enumerate(names) if p.startswith("c_")]
    assert sens.modal[:, stiff].sum(axis=1) == pytest.approx(np.full(10, 0.5), abs=1e-9)
    assert sens.modal[:, inert].sum(axis=1) == pytest.approx(np.full(10, -0.5), abs=1e-9)
    assert np.abs(sens.modal[:, damp]).max() < 1e-12


def test_modal_elasticities_equal_finite_differences_of_the_modal_table(sens):
    # central differences of the single model's frequencies with h = 1e-4:
    # truncation ~ h^2 (about 1e-8 here), round-off ~ the slow modes' own
    # relative accuracy (eps times the spread of w^2, about 1e-12) over h
    h = 1e-4
    for name in ("k_tvf", "R_r", "b", "p", "m_tr", "k_r", "I"):
        k = sens.parameters.index(name)
        v = getattr(P, name)
        up = mc.modal_table(mc.build_model(P.replace(**{name: v * (1 + h)}))).frequencies_hz
        dn = mc.modal_table(mc.build_model(P.replace(**{name: v * (1 - h)}))).frequencies_hz
        f0 = mc.modal_table(mc.build_model(P)).frequencies_hz
        fd = (up - dn) / (2 * h * f0)
        assert sens.modal[:, k] == pytest.approx(fd, abs=1e-6), name
    # and the result's own check: exact against its central differences (h = 1e-4)
    assert np.abs(sens.modal - sens.fd_modal).max() < 1e-6


def test_comfort_elasticities_equal_single_model_differences(sens):
    h = 1e-5
    for name in ("m", "c_r", "R_r", "k_tvr"):
        k = sens.parameters.index(name)
        v = getattr(P, name)
        aw = [np.array([mc.nonuniformity_comfort(mc.build_model(P.replace(**{name: v * s})),
                                                 EX, u, point="z_saddle_ddot").a_w
                        for u in SPEEDS]) for s in (1 + h, 1 - h, 1.0)]
        fd = (aw[0] - aw[1]) / (2 * h * aw[2])
        # two central differences (h = 1e-4 and 1e-5): truncation ~ h^2 * y'''/y
        assert sens.a_w_elasticity[:, k] == pytest.approx(fd, rel=1e-5, abs=1e-7), name
    assert sens.a_w == pytest.approx(
        [mc.nonuniformity_comfort(mc.build_model(), EX, u, point="z_saddle_ddot").a_w
         for u in SPEEDS], rel=1e-12)


def test_exposure_elasticity_where_defined_and_the_table(sens):
    # where the exposure is interpolated the elasticity is the central
    # difference; the sprung mass lowers the bounce/pitch response, so more
    # mass allows a longer exposure at 80 km/h
    k = sens.parameters.index("m")
    assert sens.exposure_defined[1, k] and sens.exposure_elasticity[1, k] > 0
    frame = sens.to_pandas()
    assert set(frame.columns) == {"measure", "parameter", "value", "elasticity"}
    assert str(frame["elasticity"].dtype) == "Float64"
    n_missing = int((~sens.exposure_defined).sum())
    assert int(frame["elasticity"].isna().sum()) == n_missing
    top = sens.ranking("a_w@80")
    assert top[0][0] == "m" and abs(top[0][1]) >= abs(top[1][1])
    cp = sens.tornado("f1", top=5)
    assert len(cp.axes[0, 0].patches) == 5 and cp.figure is not None


def test_bad_requests_are_refused():
    model = mc.build_model()
    with pytest.raises(ValueError, match=r"\['c_vr'\] are zero"):
        study.sensitivity(model, ["k_r", "c_vr"])
    with pytest.raises(ValueError, match="step"):
        study.sensitivity(model, step=0.5)
    with pytest.raises(ValueError, match="speeds"):
        study.sensitivity(model, excitations=EX)
    with pytest.raises(ValueError, match="k_rr"):
        study.sensitivity(model, ["k_rr"])
    with pytest.raises(ValueError, match="measure"):
        study.sensitivity(model, ["k_r"]).ranking("f11")


# ---------------------------------------------------------------- Monte Carlo
SPEC = dict(
    parameters={"k_tvf": study.Normal(0.0, 0.05, relative=True),
                "m": study.Uniform(-0.1, 0.1, relative=True)},
    nonuniformities=[study.Nonuniformity("imbalance", "front", study.Uniform(0.0, 0.05)),
                     study.Nonuniformity("runout", "front",
                                         study.Normal(0.0005, 0.0003, low=0.0, high=0.002))],
    point="z_saddle_ddot", seed=3)


def test_monte_carlo_samples_equal_the_single_model_path():
    # brute force: each sample's own model and excitations through comfort_map
    speeds = mc.kmh(np.array([40.0, 80.0, 140.0]))
    res = study.monte_carlo(10, speeds=speeds, **SPEC)
    for i in range(10):
        row = res.samples.iloc[i]
        p = P.replace(k_tvf=float(row["k_tvf"]), m=float(row["m"]))
        ex = [mc.MassImbalance(float(row["amplitude_0"]), "front", angle=float(row["angle_0"])),
              mc.Eccentricity(float(row["amplitude_1"]), "front", angle=float(row["angle_1"]))]
        ref = mc.comfort_map(mc.build_model(p), {"x": ex}, speeds, point="z_saddle_ddot")
        assert res.a_w[i] == pytest.approx(ref.a_w[0], rel=1e-9)
        assert res.exposure_h[i] == pytest.approx(ref.exposure_h[0], rel=1e-9)
        assert list(res.relation[i]) == list(ref.relation[0])


def test_monte_carlo_probabilities_intervals_and_determinism():
    speeds = mc.kmh(np.array([60.0, 100.0]))
    a = study.monte_carlo(300, speeds=speeds, chunk_size=64, **SPEC)
    b = study.monte_carlo(300, speeds=speeds, chunk_size=300, **SPEC)
    # the draws come first from one seed: the chunking changes nothing
    assert np.array_equal(a.a_w, b.a_w) and np.array_equal(a.exposure_h, b.exposure_h)
    k = a.boundaries_h.index(2.5)
    hits = ((a.exposure_h < 2.5) & (a.relation != ">=")) | (a.relation == "<")
    assert np.array_equal(a.probability_below[k], hits.mean(axis=0))
    # Clopper-Pearson (scipy's exact binomial interval) brackets the estimate
    assert np.all(a.ci_low <= a.probability_below) and np.all(a.probability_below <= a.ci_high)
    ref = __import__("scipy").stats.binomtest(int(hits[:, 0].sum()), 300).proportion_ci(0.95)
    assert (a.ci_low[k, 0], a.ci_high[k, 0]) == pytest.approx((ref.low, ref.high), rel=1e-12)
    summary = a.summary()
    assert list(summary["speed_kmh"]) == pytest.approx([60.0, 100.0])
    assert "p_below_8h" in summary.columns and len(a.to_pandas()) == 600
    assert study.monte_carlo(300, speeds=speeds, **{**SPEC, "seed": 4}).a_w[0, 0] != a.a_w[0, 0]
    cp = a.plot()
    assert cp.axes.shape == (2, 1)


def test_sobol_and_distribution_checks():
    u = study.uniform_draws(256, 3, seed=1, method="sobol")
    # a scrambled Sobol sample of 2^8 points: every one of the 256 equal
    # strata of each coordinate holds exactly one point
    assert all(np.array_equal(np.sort(np.floor(u[:, d] * 256)), np.arange(256)) for d in range(3))
    with pytest.raises(ValueError, match="power of two"):
        study.uniform_draws(300, 2, seed=1, method="sobol")
    d = study.Normal(1.0, 0.5, low=0.0, high=2.0)
    x = d.ppf(np.linspace(0.001, 0.999, 999))
    assert x.min() >= 0.0 and x.max() <= 2.0
    # the truncated normal's median is its mean for symmetric bounds
    assert float(d.ppf(0.5)) == pytest.approx(1.0, abs=1e-12)
    with pytest.raises(ValueError, match="low <= high"):
        study.Uniform(1.0, 0.0)
    with pytest.raises(ValueError, match="sd > 0"):
        study.Normal(0.0, 0.0)
    with pytest.raises(ValueError, match="nominal="):
        study.Nonuniformity("runout", "rear", study.Uniform(-0.1, 0.1, relative=True))
    with pytest.raises(ValueError, match=r"imbalance amplitude \[kg\] must be finite and >= 0"):
        study.Nonuniformity("imbalance", "rear", -0.02)


def test_monte_carlo_refuses_amplitudes_beyond_a_samples_bound():
    big = [study.Nonuniformity("runout", "rear", study.Uniform(0.0, 0.05))]  # R_r = 0.325 m
    with pytest.raises(ValueError, match=r"sample \d+: run-out \[m\] above RUNOUT_FRACTION"):
        study.monte_carlo(50, speeds=[20.0], nonuniformities=big, seed=1)
    with pytest.raises(ValueError, match="at least one Nonuniformity"):
        study.monte_carlo(5, speeds=[20.0])
    with pytest.raises(ValueError, match="negative"):
        study.monte_carlo(50, speeds=[20.0], nonuniformities=[
            study.Nonuniformity("imbalance", "rear", study.Normal(0.0, 0.01))], seed=1)


def test_monte_carlo_out_of_roundness_equals_the_single_model_path():
    # reference: nonuniformity_comfort of each sample's own model with
    # OutOfRoundness(R + d, R) (the paper's Fig 8 form) and its imbalance;
    # the major axis's position only matters for lines at one frequency
    speeds = mc.kmh(np.array([50.0, 110.0, 170.0]))
    res = study.monte_carlo(8, speeds=speeds, parameters={"k_tvf": study.Normal(0, 0.05,
                                                                                relative=True)},
                            nonuniformities=[
                                study.Nonuniformity("out_of_roundness", "front",
                                                    study.Uniform(0.0, 0.004)),
                                study.Nonuniformity("imbalance", "rear", study.Uniform(0.0, 0.05))],
                            seed=5)
    for i in range(8):
        row = res.samples.iloc[i]
        p = P.replace(k_tvf=float(row["k_tvf"]))
        ex = [mc.OutOfRoundness(p.R_f + float(row["amplitude_0"]), p.R_f, "front"),
              mc.MassImbalance(float(row["amplitude_1"]), "rear", angle=float(row["angle_1"]))]
        for j, u in enumerate(speeds):
            ref = mc.nonuniformity_comfort(mc.build_model(p), ex, float(u))
            assert res.a_w[i, j] == pytest.approx(ref.a_w, rel=1e-9)
            assert res.exposure_h[i, j] == pytest.approx(ref.exposure.exposure_h, rel=1e-9)


def test_out_of_roundness_orientation_rotates_its_lines():
    # two equal ellipses on one wheel, major axes 90 degrees apart: Delta R(t)
    # + Delta R(t - pi/(2 Omega)) keeps the 4, 8, ... Omega lines doubled and
    # cancels the 2, 6, ... Omega ones; reference: the batch steady state of
    # one OutOfRoundness with its lines edited so, judged by steady_comfort
    speeds = mc.kmh(np.array([60.0, 140.0]))
    d = 0.003
    quarter = [study.Nonuniformity("out_of_roundness", "front", d, angle=phi)
               for phi in (0.3, 0.3 + np.pi / 2)]
    res = study.monte_carlo(1, speeds=speeds, nonuniformities=quarter)
    one = mc.ModelBatch([P]).steady_state(mc.OutOfRoundness(P.R_f + d, P.R_f, "front"), speeds,
                                          ["z_ddot"])
    keep = np.array([0.0 if k % 4 == 2 else 2.0 for _, k in one.groups])
    edited = type(one)(one.speeds, one.outputs, np.array(one.omega),
                       one.amplitudes * keep, one.groups)
    ref = mc.steady_comfort(edited, point="z_ddot")
    assert res.a_w[0] == pytest.approx(ref.a_w[0], rel=1e-9)
    with pytest.raises(ValueError, match=r"sample 0: out-of-roundness a - b \[m\] above"):
        study.monte_carlo(1, speeds=speeds, nonuniformities=[
            study.Nonuniformity("out_of_roundness", "front", 0.2 * P.R_f)])


# ------------------------------------------------------------- match mounting
def test_match_mounting_equals_a_brute_force_angle_scan():
    # reference: comfort_map of the model with the imbalance and the run-out at
    # 24 angles (same_position_angles: heavy spot at psi, high spot at 0)
    model = mc.build_model()
    speeds = mc.kmh(np.linspace(60.0, 160.0, 6))
    res = study.match_mounting(model, imbalance_kg=0.1, runout_m=0.001, wheel="front",
                               speeds=speeds, n_angles=240)
    brute = []
    for k in range(0, 240, 10):
        theta, _ = mc.same_position_angles(res.angles_rad[k])
        _, alpha = mc.same_position_angles(0.0)
        ex = [mc.MassImbalance(0.1, "front", angle=theta),
              mc.Eccentricity(0.001, "front", angle=alpha)]
        brute.append(mc.comfort_map(model, {"x": ex}, speeds).a_w[0].max())
        assert res.worst[k] == pytest.approx(brute[-1], rel=1e-9)
    # the optimum is at least as good as the best scanned angle, and the random
    # mounting's mean lies between the best and the worst
    assert res.best <= min(brute) * (1 + 1e-12)
    assert res.best < res.random_mean < res.worst_value
    assert 0.0 < res.gain_over_random < 1.0 and "best" in res.summary()
    assert res.plot().axes.shape == (1, 1)
    exposure = study.match_mounting(model, imbalance_kg=0.1, runout_m=0.001, wheel="front",
                                    speeds=speeds, objective="exposure", n_angles=64)
    assert exposure.best >= exposure.worst.max() * (1 - 1e-12)
    with pytest.raises(ValueError, match="objective"):
        study.match_mounting(model, imbalance_kg=0.1, runout_m=0.001, wheel="front",
                             speeds=speeds, objective="comfort")
    with pytest.raises(ValueError, match="eccentricity amplitude"):
        study.match_mounting(model, imbalance_kg=0.1, runout_m=0.2, wheel="front",
                             speeds=speeds)


# ----------------------------------------------------------- tolerance spec
TOL_SPEEDS = mc.kmh(np.linspace(40.0, 180.0, 8))


@pytest.fixture(scope="module")
def tol():
    return study.tolerance_spec(mc.build_model(), speeds=TOL_SPEEDS, exposure_h=8.0)


def test_linear_tolerances_equal_the_closed_form(tol):
    # reference: the steady-state line is linear in a run-out or an imbalance,
    # so the largest amplitude is A min over speeds and bands of
    # boundary(f_nominal, 8 h) / band_rms(A) (ISO 2631:1978: every band at or
    # under the boundary), with the band spectra of nonuniformity_comfort
    model = mc.build_model()
    for (wheel, kind), alone in zip(tol.items, tol.alone):
        if kind == "out_of_roundness":
            continue
        ref_amp = 1e-3 if kind == "imbalance" else 1e-5
        ex = (mc.MassImbalance if kind == "imbalance" else mc.Eccentricity)(ref_amp, wheel)
        ratio = np.inf
        for u in TOL_SPEEDS:
            spec = mc.nonuniformity_comfort(model, ex, float(u)).spectrum
            bound = mc.standards.iso2631_1978_boundary(spec.bands.nominal, 8.0, "reduced_comfort")
            with np.errstate(divide="ignore"):
                ratio = min(ratio, float(np.min(bound / spec.rms)))
        assert alone == pytest.approx(ref_amp * ratio, rel=1e-8)  # the bisection's 1e-9


def test_out_of_roundness_tolerance_brackets_the_boundary(tol):
    # reference: nonuniformity_comfort of OutOfRoundness(R + d, R) just under
    # and just over the limit d (not linear in d: no closed form)
    model = mc.build_model()
    for (wheel, kind), d in zip(tol.items, tol.alone):
        if kind != "out_of_roundness":
            continue
        R = getattr(P, "R_" + wheel[0])

        def shortest(x):
            return min(mc.nonuniformity_comfort(model, mc.OutOfRoundness(R + x, R, wheel),
                                                float(u)).exposure.exposure_h for u in TOL_SPEEDS)
        assert shortest(d * (1 - 1e-6)) >= 8.0 > shortest(d * (1 + 1e-6))


def test_together_is_the_worst_mounting_of_a_brute_force_angle_scan():
    # reference: comfort_map over a grid of mounting angles of a front run-out
    # and imbalance at the together limits: never below 8 h, and at the worst
    # angle on the boundary (to the grid's resolution)
    model = mc.build_model()
    speeds = TOL_SPEEDS[::2]
    spec = study.tolerance_spec(model, speeds=speeds, nonuniformities=["runout", "imbalance"],
                                wheels=["front"])
    z, m = spec.together
    assert spec.fraction < 1.0 and np.allclose(spec.together, spec.fraction * spec.alone)

    def shortest(angles):
        cases = {k: [mc.Eccentricity(z, "front"), mc.MassImbalance(m, "front", angle=psi)]
                 for k, psi in enumerate(angles)}
        return mc.comfort_map(model, cases, speeds).exposure_h.min(axis=1)

    # every 10 degrees, then every 0.5 degree within 10 degrees of each local minimum
    # of that scan (the worst mounting lies in one of their basins; flat stretches,
    # where the exposure is at the table's longest, are none)
    coarse = np.radians(np.arange(0.0, 360.0, 10.0))
    short = shortest(coarse)
    near = [(short[k - 1], short[(k + 1) % coarse.size]) for k in range(coarse.size)]
    low = [k for k, nb in enumerate(near) if min(nb) >= short[k] < max(nb)]
    fine = np.concatenate([coarse[k] + np.radians(np.arange(-10.0, 10.25, 0.5)) for k in low])
    short = np.concatenate([short, shortest(fine)])
    assert short.min() >= 8.0 * (1 - 1e-9)
    # a 0.5 degree grid misses the aligned phase by at most 0.25 degree: the line
    # is at most 1 - cos(0.25 deg)/2 ~ 5e-6 short of its worst, the exposure
    # a few times that long
    assert short.min() == pytest.approx(8.0, rel=1e-4)


def test_together_on_both_wheels_holds_for_random_mountings(tol):
    # reference: comfort_map of run-outs and imbalances on both wheels at the
    # together limits (of a spec without out-of-roundness), at random angles
    # of each: no mounting falls below 8 h
    model = mc.build_model()
    spec = study.tolerance_spec(model, speeds=TOL_SPEEDS, nonuniformities=["runout", "imbalance"])
    (zr, mr, zf, mf) = spec.together
    rng = np.random.default_rng(4)
    cases = {}
    for k in range(120):
        a = rng.uniform(0.0, 2 * np.pi, 4)
        cases[k] = [mc.Eccentricity(zr, "rear", angle=a[0]), mc.MassImbalance(mr, "rear", a[1]),
                    mc.Eccentricity(zf, "front", angle=a[2]), mc.MassImbalance(mf, "front", a[3])]
    shortest = mc.comfort_map(model, cases, TOL_SPEEDS).exposure_h.min(axis=1)
    assert shortest.min() >= 8.0 * (1 - 1e-9)
    assert spec.fraction < 1.0


def test_tolerance_table_chart_and_errors(tol):
    table = tol.to_pandas()
    assert list(table["wheel"]) == ["rear"] * 3 + ["front"] * 3
    assert list(table["limited_by"]) == ["comfort"] * 6  # well inside the bounds (the chart)
    assert table["alone"].to_numpy() == pytest.approx(tol.alone, rel=0)
    text = tol.signable()
    assert "at least 8 h" in text and text.count("| rear |") == 3 and " mm " in text
    assert tol.plot().axes.shape == (1, 1)
    model = mc.build_model()
    with pytest.raises(ValueError, match=r"exposure_h \[h\].*outside"):
        study.tolerance_spec(model, speeds=TOL_SPEEDS, exposure_h=30.0)
    with pytest.raises(ValueError, match=r"nonuniformities: unknown .*\['wobble'\]"):
        study.tolerance_spec(model, speeds=TOL_SPEEDS, nonuniformities=["wobble"])
    with pytest.raises(ValueError, match=r"wheels: unknown wheel name\(s\) \['middle'\]"):
        study.tolerance_spec(model, speeds=TOL_SPEEDS, wheels=["middle"])
    with pytest.raises(ValueError, match="more than once"):  # as the sensitivity refuses them
        study.tolerance_spec(model, speeds=TOL_SPEEDS, nonuniformities=["runout", "runout"])
    with pytest.raises(TypeError, match="nonuniformities must be a sequence"):
        study.tolerance_spec(model, speeds=TOL_SPEEDS, nonuniformities="runout")
    with pytest.raises(ValueError, match="wheelbase"):
        study.tolerance_spec(model, speeds=TOL_SPEEDS, point=5.0)
    # at 20 km/h even the physical bound (10 % of R_r) keeps 1 min under the
    # exposure limit (checked on the single model): the bound is the limit
    lax = study.tolerance_spec(model, speeds=[mc.kmh(20.0)], exposure_h=1 / 60,
                               kind="exposure_limit", nonuniformities=["out_of_roundness"],
                               wheels=["rear"])
    ref = mc.nonuniformity_comfort(model, mc.OutOfRoundness(1.1 * P.R_r, P.R_r, "rear"),
                                   mc.kmh(20.0), kind="exposure_limit").exposure
    assert ref.relation != "<" and ref.exposure_h >= 1 / 60
    assert lax.alone[0] == pytest.approx(0.1 * P.R_r, rel=1e-15)
    assert list(lax.to_pandas()["limited_by"]) == ["physical bound"]
