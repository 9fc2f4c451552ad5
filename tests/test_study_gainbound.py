"""The worst road gain over a parameter box, bounded per frequency (study.worst_gain_bound).

Each numeric test states its reference: the batched closed loops of the
bikes (``ModelBatch(bikes).close_loop(K)``: their responses ``frf``, their
``a_w`` by ``road_comfort`` and road norms by ``road_norms``, each on the
bike's own grid), built without the parametric LFT the bound rests on, or
the D-G inequality itself evaluated in numpy.
"""

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol import standards, study
from motocontrol.study import _mu, gainbound

PAR = mc.MotorcycleParameters.paper()
SKY = cd.skyhook(2000.0)
BOX = {"c_r": (0.7 * PAR.c_r, 1.3 * PAR.c_r)}
U = 80.0 / 3.6


@pytest.fixture(scope="module")
def aw():
    return study.worst_gain_bound(PAR, SKY, BOX, "a_w", "C", (U,), anchors=12, samples=8)


def _bikes(values):
    return [PAR.replace(c_r=v) for v in values]


def test_every_random_bike_is_below_the_bound_at_every_grid_frequency(aw):
    # reference: 30 random bikes of the box, each loop's response from the road by the
    # batched closed loops (not the LFT), with the wheelbase delay and the Wk weighting
    rng = np.random.default_rng(7)
    bikes = _bikes(rng.uniform(*BOX["c_r"], 30))
    f = aw.frequency_hz
    w = 2 * np.pi * f
    H = study.ModelBatch(bikes).close_loop(SKY).frf(w, ["z_saddle_ddot"], ["zg_r", "zg_f"])
    g = np.abs(standards.weighting_response("Wk", w)
               * (H[:, 0, 1] + H[:, 0, 0] * np.exp(-1j * w * PAR.p / U)))
    # the bound is a proof at each grid frequency: rounding only (1e-9 relative)
    assert np.all(g <= aw.gain * (1 + 1e-9))
    # the sampled curve is a lower bound made of real bikes; the nominal is one of them
    assert np.all(aw.sampled_gain <= aw.gain * (1 + 1e-9))
    assert np.all(aw.nominal_gain <= aw.sampled_gain)
    frame = aw.to_pandas()
    assert list(frame) == ["frequency_hz", "bound", "nominal", "sampled"]
    assert len(frame) == f.size and not aw.guaranteed


def test_the_a_w_bound_is_above_every_bike_of_a_dense_sample_and_tight(aw):
    # reference: a_w of 41 bikes spanning the box (its ends included) by road_comfort,
    # each on its own road grid
    a = study.ModelBatch(_bikes(np.linspace(*BOX["c_r"], 41))).close_loop(SKY).road_comfort(
        "C", [U])
    assert aw.value >= a.max()
    assert aw.nominal <= aw.sampled <= aw.envelope <= aw.value
    # measured: bound / dense worst = 1.0040 (the D-G bound is near exact for one real
    # parameter; the rest is the envelope over bikes and reused certificates); 1 % allowed
    assert aw.value <= 1.01 * a.max()
    assert "not a proof between grid points" in aw.label
    assert f"{aw.value:.6g}" in str(aw) and "sampled" in str(aw)


def test_worst_case_takes_the_bound_and_its_sampled_worst_is_below(aw, monkeypatch):
    # the wiring: worst_case passes its (scaled) box and road on; the bound is the fixture's
    # (computed once); reference of the sampled worst: worst_case's own search
    from motocontrol.study import worstcase

    calls = []

    def fake(params, controller, unc, metric, road_class, speeds, **kw):
        calls.append((unc, metric, road_class, speeds, kw))
        return aw

    monkeypatch.setattr(worstcase, "worst_gain_bound", fake)
    unc = study.Uncertainty({"c_r": (-0.6, 0.6)})
    wc = study.worst_case(PAR, SKY, unc, speeds=(U,), samples=8, bound=True, scale=0.5)
    (u, metric, road_class, speeds, kw), = calls
    assert u == unc.scaled(0.5) and (metric, road_class, speeds) == ("a_w", "C", (U,))
    assert wc.bound == aw.value and not wc.bound_guaranteed and wc.bound_label == aw.label
    assert wc.value <= wc.bound  # the refined sampled worst a_w of the same box
    text = str(wc)
    assert "sampled, not guaranteed" in text and "upper bound" in text
    assert "not proven on the whole axis" in text


def test_the_closed_form_level_of_the_sdp_certificate_is_the_sdp_level():
    # reference: the SDP's own optimum gamma^2 (CLARABEL) at one frequency of the LFT's
    # Mw; the Schur-complement level of its (D, G) equals it to the solver's accuracy
    # (1e-6 relative), and just below it the inequality fails (an eigenvalue >= 0)
    lft = study.parametric_lft(PAR, SKY, BOX)
    s = lft.system
    ins, outs = list(s.input_labels), list(s.output_labels)
    cols = [0, ins.index("zg_r"), ins.index("zg_f")]
    rows = [0, outs.index("z_saddle_ddot")]
    w = 2 * np.pi * 1.5
    R = control.evalfr(s, 1j * w)[np.ix_(rows, cols)]
    M = np.column_stack([R[:, 0], R[:, 1] * np.exp(-1j * w * PAR.p / U) + R[:, 2]])
    M[1, :] /= abs(M[1, 1])  # the centre bike's gain 1: the level is about 1
    b = np.sqrt(abs(M[1, 0]) / abs(M[0, 1]))  # balanced by diag(b, 1): every F_u unchanged
    M[0, 1], M[1, 0] = M[0, 1] * b, M[1, 0] / b
    D, G, t, tau = _mu.GainLMI([(1, "real")]).solve(M)
    assert tau == pytest.approx(t, rel=1e-6)
    assert float(_mu.gain_levels(M, D, G)) == tau
    P = M.conj().T @ np.diag([D[0, 0].real, 1.0]) @ M + 1j * (
        np.diag([G[0, 0].real, 0.0]) @ M - M.conj().T @ np.diag([G[0, 0].real, 0.0]))
    below = (P + P.conj().T) / 2 - np.diag([D[0, 0].real, tau * (1 - 1e-6)])
    assert np.linalg.eigvalsh(below).max() >= 0
    # and the level bounds every bike's |F_u| at that frequency (the box's ends and inside)
    x = np.linspace(-1, 1, 201)
    Fu = M[1, 1] + M[1, 0] * x * M[0, 1] / (1 - M[0, 0] * x)
    assert np.abs(Fu).max() ** 2 <= tau * (1 + 1e-9)


def test_the_hinf_bound_is_above_the_sampled_worst():
    # reference: worst_case's sampled worst H-infinity norm (road_norms on each bike's own
    # refined grid) of the same box
    b = study.worst_gain_bound(PAR, SKY, BOX, "hinf_a_w", "C", (U,), anchors=8, samples=0)
    wc = study.worst_case(PAR, SKY, study.Uncertainty({"c_r": (-0.3, 0.3)}), metric="hinf_a_w",
                          speeds=(U,), samples=8, refine=False)
    assert b.value >= wc.value
    assert b.value == pytest.approx(b.gain.max(), rel=1e-15)
    assert b.unit == "(m/s^2)/(m/s)" and b.values.shape == (1,)


def test_an_unstable_box_has_no_bound_and_says_why():
    # u = +0.7 c_r defl_r_dot cancels 70 % of the rear damper: c_r below 0.7 of the nominal
    # leaves negative damping (the exact stability interval ends at 0.7 c_r)
    K = control.ss([], [], [], [[0.7 * PAR.c_r]], inputs=["defl_r_dot"], outputs=["u_r"])
    b = study.worst_gain_bound(PAR, K, {"c_r": (0.5 * PAR.c_r, 1.5 * PAR.c_r)}, "rms_defl_r")
    assert b.value is None and b.values is None and b.frequency_hz.size == 0
    assert "proven stable" in b.method and "none:" in str(b)


def test_bad_inputs_are_refused():
    with pytest.raises(ValueError, match="tread damping"):
        study.worst_gain_bound(PAR.replace(c_tvr=50.0), SKY, BOX)
    with pytest.raises(ValueError, match="tread damping"):
        study.worst_case(PAR.replace(c_tvr=50.0), SKY, study.Uncertainty({"c_r": (-0.1, 0.1)}),
                         bound=True)
    with pytest.raises(ValueError, match="metric must be one of"):
        study.worst_gain_bound(PAR, SKY, BOX, "disk_margin")
    with pytest.raises(ValueError, match="point must be an acceleration"):
        study.worst_gain_bound(PAR, SKY, BOX, point="defl_r")
    with pytest.raises(ValueError, match="point is for metric 'a_w'"):
        study.worst_gain_bound(PAR, SKY, BOX, "rms_defl_r", point="z_saddle_ddot")
    with pytest.raises(ValueError, match="speed"):
        study.worst_gain_bound(PAR, SKY, BOX, speeds=(-1.0,))
    with pytest.raises(ValueError, match="anchors must be an integer"):
        study.worst_gain_bound(PAR, SKY, BOX, anchors=1)
    with pytest.raises(ValueError, match="not metric 'spectral_abscissa'"):
        study.worst_case(PAR, SKY, study.Uncertainty({"c_r": (-0.1, 0.1)}),
                         metric="spectral_abscissa", bound=True)
    # a discrete controller has no LFT (the sampled plant is not affine in the parameters):
    # refused before the search, for either side's bound
    Kd = control.ss([], [], [], [[-2000.0]], 0.002, inputs=["z_susp_r_dot"], outputs=["u_r"])
    for metric in ("a_w", "disk_margin"):
        with pytest.raises(ValueError, match="discrete-time"):
            study.worst_case(PAR, Kd, study.Uncertainty({"c_r": (-0.1, 0.1)}), metric=metric,
                             samples=4, bound=True)
    assert gainbound.GAIN_METRICS["a_w"] == "m/s^2"
