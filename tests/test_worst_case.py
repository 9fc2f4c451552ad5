"""Worst case over an uncertainty box, and multi-model tuning, against independent searches."""

import control
import matplotlib.pyplot as plt
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol import study

P = mc.MotorcycleParameters.paper()
U = mc.kmh(80)
SKY = cd.skyhook(2000.0)
UNC = study.Uncertainty({"c_r": (-0.4, 0.4), "m": (-0.2, 0.2), "k_tvf": (-0.15, 0.15)})


def _single_aw(params, K):
    loop = cd.close_loop(mc.build_model(params), K)
    return mc.random_road_comfort(loop, "C", U, h2=False).a_w


@pytest.fixture(scope="module")
def wc_aw():
    return study.worst_case(P, SKY, UNC, samples=32, seed=3)


def test_worst_a_w_matches_or_beats_an_exhaustive_search(wc_aw):
    # the reference: every corner and 128 random bikes (another generator than the search's
    # Sobol sequence), each through the single-bike route close_loop + random_road_comfort
    rng = np.random.default_rng(11)
    deltas = np.vstack([np.array(np.meshgrid(*[[-1, 1]] * 3)).reshape(3, -1).T,
                        rng.uniform(-1, 1, (128, 3))])
    table = UNC.from_delta(deltas, P)
    exhaustive = study.population_figures(table, SKY).worst_a_w.max()
    for i in range(8):  # the corners by the single-bike route too
        assert exhaustive >= _single_aw(UNC.from_delta(deltas[i], P), SKY) * (1 - 1e-9)
    assert not wc_aw.unstable and not wc_aw.guaranteed
    assert wc_aw.value >= exhaustive * (1 - 1e-9)
    assert wc_aw.value >= wc_aw.nominal
    # the witness is a real bike that re-evaluates to the value through the single route
    assert _single_aw(wc_aw.witness, SKY) == pytest.approx(wc_aw.value, rel=1e-9)
    assert "sampled" in str(wc_aw) and "sampled" in wc_aw.method


def test_worst_disk_margin_witness_re_evaluates():
    wc = study.worst_case(P, SKY, UNC, metric="disk_margin", samples=16, starts=1)
    loop = cd.close_loop(mc.build_model(wc.witness), SKY)
    assert cd.disk_margin(cd.loop_transfer(loop))[0] == pytest.approx(wc.value, rel=1e-9)
    assert wc.value <= wc.nominal


@pytest.mark.parametrize("metric, output, field", [("rms_defl_r", "defl_r", "rms_band"),
                                                    ("hinf_a_w", "a_w", "hinf_band")])
def test_worst_road_norm_matches_or_beats_a_search_and_re_evaluates(metric, output, field):
    # the references: cd.road_norms of close_loop per bike (the single-bike route) on every
    # corner and 8 random bikes (another generator than the search's Sobol points); both
    # norms are worst on a corner of this box (measured: the search's witness is one, and
    # 32 random bikes stay below it as these 8 do), the random bikes check the interior
    U = mc.kmh(80.0)
    wc = study.worst_case(P, SKY, UNC, metric=metric, speeds=[U], samples=8, starts=1)

    def single(bike):
        loop = cd.close_loop(mc.build_model(bike), SKY)
        return float(getattr(cd.road_norms(loop, U, "C", outputs=[output]), field)[0])

    rng = np.random.default_rng(5)
    deltas = np.vstack([np.array(np.meshgrid(*[[-1, 1]] * 3)).reshape(3, -1).T,
                        rng.uniform(-1, 1, (8, 3))])
    table = UNC.from_delta(deltas, P)
    search = max(single(mc.MotorcycleParameters(**row)) for row in
                 table.to_dict(orient="records"))
    assert wc.value >= search * (1 - 1e-9) and wc.value >= wc.nominal
    assert single(wc.witness) == pytest.approx(wc.value, rel=1e-9)
    assert wc.metric == metric and "sampled" in str(wc) and not wc.guaranteed


def test_worst_nonuniformity_a_w_re_evaluates_and_beats_the_corners():
    # the references: nonuniformity_comfort of close_loop per bike (the single-bike route)
    # on every corner; the witness through the same route
    ex = [mc.MassImbalance(0.02, "front"), mc.Eccentricity(0.001, "front")]
    speeds = [mc.kmh(80.0), mc.kmh(120.0)]
    wc = study.worst_case(P, SKY, UNC, metric="nonuniformity_a_w", nonuniformities=ex,
                          speeds=speeds, samples=4, starts=1)

    def single(bike):
        loop = cd.close_loop(mc.build_model(bike), SKY)
        return max(mc.nonuniformity_comfort(loop, ex, u).a_w for u in speeds)

    corners = np.array(np.meshgrid(*[[-1, 1]] * 3)).reshape(3, -1).T
    best = max(single(UNC.from_delta(d[None, :], P).iloc[0].pipe(
        lambda r: mc.MotorcycleParameters(**r.to_dict()))) for d in corners)
    assert wc.value >= best * (1 - 1e-9) and single(wc.witness) == pytest.approx(wc.value,
                                                                                rel=1e-9)
    with pytest.raises(ValueError, match="nonuniformities go with"):
        study.worst_case(P, SKY, UNC, metric="nonuniformity_a_w", samples=2)


def test_a_discrete_controller_is_searched_bike_by_bike_through_its_sampled_data_loops():
    # the reference: the single-bike route on each bike (close_loop of the discrete
    # controller: the sampled-data loop; disk_margin of its loop transfer; random_road_comfort)
    Kd = control.c2d(SKY, 2e-3)
    U = mc.kmh(80.0)
    table = UNC.sample(2, P, seed=3)
    figs = study.population_figures(table, Kd, study.RoadSpec("C", (U,)))
    for i, row in enumerate(table.to_dict(orient="records")):
        loop = cd.close_loop(mc.build_model(mc.MotorcycleParameters(**row)), Kd)
        assert figs.stable[i]
        assert figs.disk_margin[i] == pytest.approx(cd.disk_margin(cd.loop_transfer(loop))[0],
                                                    rel=1e-12)
        assert figs.a_w[i, 0] == pytest.approx(
            mc.random_road_comfort(loop, "C", U, h2=False).a_w, rel=1e-12)
    # the search over one uncertain parameter: the nominal, two corners and two Sobol
    # bikes, each a sampled-data loop
    wc = study.worst_case(P, Kd, study.Uncertainty({"c_r": (-0.4, 0.4)}), metric="a_w",
                          speeds=[U], samples=2, refine=False)
    assert wc.evaluations == 5
    loop = cd.close_loop(mc.build_model(wc.witness), Kd)
    assert mc.random_road_comfort(loop, "C", U, h2=False).a_w == pytest.approx(wc.value,
                                                                             rel=1e-12)
    with pytest.raises(ValueError, match="takes a population of loops: a continuous-time"):
        study.worst_case(P, Kd, UNC, metric="rms_defl_r", samples=2)


def test_bikes_with_tread_damping_go_bike_by_bike_through_the_velocity_form():
    # the reference: close_loop on each bike (the velocity-input form the tread damping
    # needs), its disk margin and random_road_comfort
    damped = P.replace(c_tvr=100.0, c_tvf=100.0)
    U = mc.kmh(80.0)
    table = UNC.sample(2, damped, seed=4)
    assert study.population.bike_by_bike(mc.ModelBatch(table), SKY)
    assert not study.population.bike_by_bike(mc.ModelBatch(UNC.sample(2, P, seed=4)), SKY)
    figs = study.population_figures(table, SKY, study.RoadSpec("C", (U,)))
    for i, row in enumerate(table.to_dict(orient="records")):
        loop = cd.close_loop(mc.build_model(mc.MotorcycleParameters(**row)), SKY)
        assert figs.disk_margin[i] == pytest.approx(cd.disk_margin(cd.loop_transfer(loop))[0],
                                                    rel=1e-12)
        assert figs.a_w[i, 0] == pytest.approx(
            mc.random_road_comfort(loop, "C", U, h2=False).a_w, rel=1e-12)
        assert figs.spectral_abscissa[i] == pytest.approx(loop.poles().real.max(), rel=1e-12)


def test_an_unstable_bike_in_the_box_is_reported_not_given_a_value():
    # u_r = +0.7 c_r defl_r_dot: below 0.7 of the nominal rear damping the loop is unstable,
    # inside the box c_r -50 %
    K = control.ss([], [], [], [[0.7 * P.c_r]], inputs=["defl_r_dot"], outputs=["u_r"])
    wc = study.worst_case(P, K, study.Uncertainty({"c_r": (-0.5, 0.5)}), samples=8)
    assert wc.unstable and wc.value is None
    assert cd.close_loop(mc.build_model(wc.witness), K, check=False).poles().real.max() > 0
    assert "UNSTABLE" in str(wc)


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="metric must be one of"):
        study.worst_case(P, SKY, UNC, metric="comfort")
    with pytest.raises(TypeError, match="Uncertainty"):
        study.worst_case(P, SKY, {"c_r": (-0.1, 0.1)})
    with pytest.raises(ValueError, match="objective"):
        study.tune_controller("skyhook", [(100.0, 5000.0)], P, UNC, objective=1.5)
    with pytest.raises(ValueError, match="family must be one of"):
        study.tune_controller("sky", [(100.0, 5000.0)], P, UNC)
    with pytest.raises(ValueError, match="bounds"):
        study.tune_controller("skyhook", [(5000.0, 100.0)], P, UNC)


def test_tuned_skyhook_beats_the_default_on_a_validation_population():
    # the default skyhook (2000 N s/m) against a skyhook tuned on 16 training bikes under a
    # disk-margin floor, both judged on 64 fresh bikes
    tuned = study.tune_controller("skyhook", [(200.0, 12000.0)], P, UNC, training=16,
                                  validation=64, baseline=SKY, min_disk_margin=1.0, grid=5,
                                  maxiter=15)
    assert tuned.training.stable.all() and tuned.validation.stable.all()
    assert tuned.training.disk_margin.min() >= 1.0
    assert tuned.validation_value < tuned.baseline_value
    # the reported objective is the validation bikes' worst, recomputed independently
    rows = tuned.validation.params
    worst = max(_single_aw(mc.MotorcycleParameters(**rows.iloc[i].to_dict()), tuned.controller)
                for i in np.argsort(-tuned.validation.worst_a_w.filled(0))[:2])
    assert tuned.validation_value == pytest.approx(worst, rel=1e-9)
    assert "validation" in tuned.table() and "N s/m" in tuned.table()
    # the baseline's own figures, on the same validation bikes, drawn beside the tuned ones
    assert tuned.baseline.params.equals(tuned.validation.params)
    assert tuned.baseline_value == tuned.baseline.worst_a_w.max()
    cp = tuned.plot()
    shown = [line.get_xdata() for line in cp.lines[0, 0][::2]]  # the two step curves
    assert np.array_equal(shown[1], np.sort(tuned.baseline.worst_a_w.compressed()))
    plt.close(cp.figure)
