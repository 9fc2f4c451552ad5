"""The worst disk margin over a parameter box, bounded (study.robust_disk_margin).

Each numeric test states its reference: the per-bike disk margins of the
batched closed loops (``ModelBatch(table).close_loop(K).disk_margins()``,
the closed-form two-loop mu of ``S - I/2`` on each bike's own grid), a
closed form of the loop derived here, or a D-G certificate re-checked on an
independently built ``N_alpha``.
"""

import control
import numpy as np
import pytest

import motocontrol as mc
from motocontrol import control as cd
from motocontrol import study
from motocontrol.study import _mu

PAR = mc.MotorcycleParameters.paper()
#: u = +0.5 c0 defl_dot on each wheel: cancels half of each damper. Scaling the
#: controller's output by a real f leaves the net damping c - f c0/2, zero at
#: f = 2 c/c0: the disk's gain factor (2 + a)/(2 - a) reaches it at a = 2(f-1)/(f+1).
NEG = control.ss([], [], [], [[0.5 * PAR.c_r, 0.0], [0.0, 0.5 * PAR.c_f]],
                 inputs=["defl_r_dot", "defl_f_dot"], outputs=["u_r", "u_f"], name="neg_c")
BOX = {"c_r": (0.8 * PAR.c_r, 1.2 * PAR.c_r), "c_f": (0.8 * PAR.c_f, 1.2 * PAR.c_f)}


@pytest.fixture(scope="module")
def bounded():
    return study.robust_disk_margin(PAR, NEG, BOX, samples=0)


def test_the_guaranteed_bound_is_below_every_bike_of_a_dense_sample(bounded):
    # reference: each bike's disk margin by the batched closed loops (the closed-form
    # per-bike route), on a 9 x 9 grid of the box including its corners
    assert bounded.guaranteed and "guaranteed" in bounded.lower_label
    g = np.linspace(0.0, 1.0, 9)
    bikes = [PAR.replace(c_r=BOX["c_r"][0] + a * (BOX["c_r"][1] - BOX["c_r"][0]),
                         c_f=BOX["c_f"][0] + b * (BOX["c_f"][1] - BOX["c_f"][0]))
             for a in g for b in g]
    dm = np.ma.filled(study.ModelBatch(bikes).close_loop(NEG).disk_margins(), np.nan)
    assert np.all(np.isfinite(dm))
    assert bounded.lower <= dm.min()
    # the witness is the softest corner: f = 1.6 on both loops, a = 2 (0.6)/2.6 = 6/13
    # (the closed form above), to the disk-margin grid's 1e-6
    assert bounded.upper == pytest.approx(dm.min(), rel=1e-12)
    assert bounded.upper == pytest.approx(6 / 13, rel=1e-6)
    assert (bounded.witness.c_r, bounded.witness.c_f) == pytest.approx(
        (BOX["c_r"][0], BOX["c_f"][0]), rel=1e-12)


def test_the_bounds_are_tight_on_two_dampers(bounded):
    # measured: gap 4.9e-4 = 1.06e-3 of the margin (the certificate's room of 1e-3 below
    # the grid value, which is within 6e-5 of the sampled worst)
    assert 0.0 <= bounded.gap <= 1.3e-3 * bounded.upper
    assert bounded.lower <= bounded.grid <= bounded.upper * (1 + 1e-9)


def _n_alpha(alpha):
    """N_alpha from [w; d] to [z; e], e = u + d/2, built here from the public LFT."""
    lft = study.parametric_lft(PAR, NEG, BOX, actuator_inputs=True)
    s = lft.system
    nw = lft.channels
    cols = list(range(nw)) + [s.input_labels.index(f"d_{u}") for u in ("u_r", "u_f")]
    rows = list(range(nw)) + [s.output_labels.index(u) for u in ("u_r", "u_f")]
    A, B, C, D = (np.asarray(getattr(s, m), float) for m in "ABCD")
    Dn = D[np.ix_(rows, cols)]
    Dn[nw:, nw:] += 0.5 * np.eye(2)
    scale = np.r_[np.ones(nw), alpha, alpha][:, None]
    blocks = [(r, "real") for r in lft.multiplicity] + [(1, "complex")] * 2
    grid = _mu.frequency_grid(A, 8)
    return _mu.MuChannel(A, B[:, cols], scale * C[rows], scale * Dn, blocks, grid)


def test_the_certificate_is_at_level_one_on_n_alpha(bounded):
    # reference: mu(N_alpha) < 1 on [0, inf] re-proven on N_alpha built independently from
    # parametric_lft; 1 % above the grid value the D-G bound fails at the grid's peak
    gamma, _, why = _mu.certify(_n_alpha(bounded.lower), 1.0, 100, ceiling=1.0)
    assert why is None and gamma <= 1.0
    assert _n_alpha(1.01 * bounded.grid).solve(bounded.frequency, 1.0) is None


def test_the_result_reads_as_a_disk(bounded):
    # reference: the balanced disk's real-axis and unit-circle crossings (Seiler et al. 2020)
    a = bounded.lower
    assert bounded.gain_margin_db == pytest.approx(20 * np.log10((2 + a) / (2 - a)), rel=1e-12)
    assert bounded.phase_margin_deg == pytest.approx(np.degrees(2 * np.arctan(a / 2)),
                                                     rel=1e-12)
    frame = bounded.to_pandas()
    assert list(frame["bound"]) == ["lower", "upper", "mu grid"]
    assert list(frame["proven"]) == [True, False, False]
    text = str(bounded)
    assert "guaranteed" in text and "sampled" in text and "not a proof" in text


def test_an_unstable_bike_in_the_box_has_no_disk_margin():
    # reference: c_r = 0.4 c_r0 < 0.5 c_r0: the net rear damping is negative at that corner
    r = study.robust_disk_margin(PAR, NEG, {"c_r": (0.4 * PAR.c_r, 1.2 * PAR.c_r)}, samples=0)
    assert r.unstable and r.lower is None and r.upper is None and not r.guaranteed
    assert r.witness.c_r == pytest.approx(0.4 * PAR.c_r)
    assert "UNSTABLE" in str(r) and "no disk margin" in str(r)


@pytest.mark.parametrize("kwargs, error, match", [
    ({"samples": -1}, ValueError, "samples must be an integer >= 0"),
    ({"grid_points": 1}, ValueError, "grid_points must be an integer >= 2"),
    ({"max_intervals": 0}, ValueError, "max_intervals must be an integer >= 1"),
    ({"box_or_uncertainty": {"c_x": (1.0, 2.0)}}, ValueError, "c_x"),
    ({"box_or_uncertainty": {"c_r": (800.0, 900.0)}}, ValueError, r"does not contain"),
    ({"box_or_uncertainty": {"p": (1.4, 1.6)}}, ValueError, r"'p'.*nonlinearly"),
    ({"controller": control.c2d(cd.skyhook(2000.0), 0.01)}, ValueError, "discrete-time"),
    ({"params": {"m": 230.0}}, TypeError, "params must be a MotorcycleParameters"),
])
def test_bad_inputs_are_refused_by_name(kwargs, error, match):
    args = {"params": PAR, "controller": NEG, "box_or_uncertainty": {"c_r": (600.0, 900.0)}}
    args.update(kwargs)
    with pytest.raises(error, match=match):
        study.robust_disk_margin(args.pop("params"), args.pop("controller"),
                                 args.pop("box_or_uncertainty"), **args)


def test_worst_case_with_bound_fills_the_bound_fields(bounded, monkeypatch):
    # the wiring: worst_case passes its box (the scaled Uncertainty) and options on; the
    # bound is the one robust_disk_margin gives (computed once, in the fixture)
    from motocontrol.study import worstcase

    calls = []

    def fake(params, controller, unc, **kw):
        calls.append((params, controller, unc, kw))
        return bounded

    monkeypatch.setattr(worstcase, "robust_disk_margin", fake)
    unc = study.Uncertainty({"c_r": (-0.2, 0.2), "c_f": (-0.2, 0.2)})
    wc = study.worst_case(PAR, NEG, unc, metric="disk_margin", samples=4, refine=False,
                          bound=True, scale=0.5)
    (p, k, u, kw), = calls
    assert p is PAR and k is NEG and u == unc.scaled(0.5) and kw["samples"] == 4
    assert wc.bound == bounded.lower and wc.bound_guaranteed
    assert wc.bound_label == bounded.lower_label and not wc.guaranteed
    text = str(wc)
    assert "sampled, not guaranteed" in text and "lower bound" in text
    plain = study.worst_case(PAR, NEG, unc, metric="disk_margin", samples=4, refine=False)
    assert (plain.bound, plain.bound_guaranteed, plain.bound_label) == (None, False, "")
    assert len(calls) == 1


@pytest.mark.parametrize("metric", ["nonuniformity_a_w", "spectral_abscissa"])
def test_worst_case_bound_with_another_metric_is_refused(metric):
    unc = study.Uncertainty({"c_r": (-0.2, 0.2)})
    with pytest.raises(ValueError, match=f"not metric '{metric}'"):
        study.worst_case(PAR, NEG, unc, metric=metric, bound=True)
    with pytest.raises(ValueError, match="no bound" if metric == "nonuniformity_a_w"
                       else "no mu bound"):
        study.worst_case(PAR, NEG, unc, metric=metric, bound=True)
