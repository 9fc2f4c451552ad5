"""The paper's Fig 9 study: rows, claims compared, diagnostics, ranking, records from rest.

References: the allowed exposures are recomputed here from the ISO 2631:1978
boundary law of ISO 2631:1978 (FDP plateau 4-8 Hz against exposure
time, f^-1/2 below 4 Hz, f above 8 Hz, reduced comfort = FDP/3.15, log-log
between the tabulated times) and from band RMS values obtained by an
independent route (the FRF at the excitation lines, mc.frf); the paper's
ranges are those of FIG9_CLAIMS (transcribed from the paper's text).
"""

import math
from dataclasses import replace

import numpy as np
import pytest

import motocontrol as mc
from motocontrol.paper import fig9 as paper
from motocontrol import standards as comfort
from motocontrol.excitation import collect_harmonics
from motocontrol.signals import INPUTS
from motocontrol.paper import (FIG9_CLAIMS, FIG9_RANKING_CLAIM, Fig9Diagnostic, fig9_study,
                               nonuniformity_cases, record_band_rms, whole_period_timepts)

# ISO 2631:1978, vertical fatigue-decreased proficiency plateau [m/s^2] per exposure [h]
FDP_T = np.array([1 / 60, 16 / 60, 25 / 60, 1.0, 2.5, 4.0, 8.0, 16.0, 24.0])
FDP_P = np.array([2.8, 2.12, 1.8, 1.18, 0.71, 0.53, 0.315, 0.212, 0.14])
RC_FACTOR = 1 / 3.15  # reduced comfort = FDP - 10 dB


def shape_1978(f):
    """ISO 2631:1978 frequency law relative to the 4-8 Hz plateau."""
    return math.sqrt(4 / f) if f < 4 else (1.0 if f <= 8 else f / 8)


def rc_exposure_h(rms, nominal_hz):
    """Allowed exposure [h] under the reduced comfort boundary, clipped to 1 min ... 24 h."""
    plateau_equivalent = rms / (RC_FACTOR * shape_1978(nominal_hz))
    # log-log interpolation between the tabulated times; np.interp clips at the ends
    return float(np.exp(np.interp(math.log(plateau_equivalent), np.log(FDP_P[::-1]),
                                  np.log(FDP_T[::-1]))))


def lines_band_rms(model, excitations, U, point, band_hz):
    """Band RMS [m/s^2] at a point from the FRF at each excitation line (mc.frf)."""
    omega, amp = collect_harmonics(excitations, model.params, U)
    one = comfort.third_octave_bands(band_hz, band_hz)
    f = omega / (2 * np.pi)
    keep = (f >= one.lower[0]) & (f < one.upper[0])
    used = [i for i in range(len(INPUTS)) if np.any(amp[i] != 0)]
    outputs, weights = ([point], [1.0]) if isinstance(point, str) else (
        ["z_ddot", "mu_ddot"], [1.0, point])
    H = mc.frf(model, omega[keep], outputs=outputs, inputs=[INPUTS[i] for i in used]).frdata
    Y = sum(w * H[o, j] * amp[used[j], keep] for o, w in enumerate(weights)
            for j in range(len(used)))
    return float(np.sqrt(np.sum(np.abs(Y) ** 2) / 2))


def in_range(h, rng):
    return rng[0] <= h <= rng[1]


@pytest.fixture(scope="module")
def model():
    return mc.build_model()


@pytest.fixture(scope="module")
def cases(model):
    return {c.label: c for c in nonuniformity_cases(model.params)}


@pytest.fixture(scope="module")
def study(model):
    return fig9_study(model, record_s=4.0)


@pytest.fixture(scope="module")
def closed_study(model):
    """The study without records from rest (steady states only)."""
    return fig9_study(model, record_s=None)


def wheel_hz(model, speed_kmh):
    return mc.kmh(speed_kmh) / (2 * math.pi * model.params.R_f)


# ---------------------------------------------------------------------------
# rows

def test_fig9_study_structure_and_closed_form(model, study):
    assert len(study.rows) == 6 * 3
    # Reference: closed form of one row - a 2 mm front eccentricity at 50 km/h
    # excites f = U/(2 pi R_f) = 6.29 Hz (6.3 Hz band), band RMS = |H(jW)| Z_e/sqrt(2).
    row = study.row("z_e 2 mm", 50.0)
    U = mc.kmh(50)
    W = U / model.params.R_f
    assert row.frequency_hz == pytest.approx(W / (2 * np.pi), rel=1e-12)
    assert row.band_hz == 6.3
    H = mc.frf(model, [W], outputs=["z_ddot"], inputs=["e_f"]).frdata[0, 0, 0]
    assert row.band_rms == pytest.approx(abs(H) * 0.002 / math.sqrt(2), rel=1e-12)
    # the verdict against the reduced comfort boundary at the band's nominal frequency
    rc = [mc.standards.iso2631_1978_boundary(6.3, h, "reduced_comfort") for h in (1.0, 2.5)]
    assert rc[1] < row.band_rms < rc[0]
    assert row.exposure.verdict == "between the 1 h and 2.5 h reduced comfort boundaries"
    # out-of-roundness: twice the wheel frequency
    assert study.row("a_f 1.01 R_f", 80.0).frequency_hz == pytest.approx(20.14, abs=0.005)
    text = study.table()
    assert "reduced comfort" in text and "z_e 2 mm" in text
    assert len(study.comparisons) == len(FIG9_CLAIMS)


def test_every_row_band_rms_by_the_frf_route(model, cases, study):
    # independent route: mc.frf at the excitation lines in the row's band
    for r in study.rows:
        ref = lines_band_rms(model, cases[r.label].excitations, mc.kmh(r.speed_kmh), "z_ddot",
                             r.band_hz)
        assert r.band_rms == pytest.approx(ref, rel=1e-9), (r.label, r.speed_kmh)
        assert r.exposure.exposure_h == pytest.approx(rc_exposure_h(ref, r.band_hz), rel=1e-9)


# ---------------------------------------------------------------------------
# the claims' agreement flags

def test_agrees_flags_against_the_papers_ranges(model, cases, study):
    # Reference: the paper's ranges (FIG9_CLAIMS) against our exposure,
    # recomputed from the FRF band RMS and the ISO 2631:1978 boundary law.
    for c in study.comparisons:
        ex = cases[c.claim.label].excitations
        row = study.row(c.claim.label, c.claim.speed_kmh)
        h = rc_exposure_h(lines_band_rms(model, ex, mc.kmh(c.claim.speed_kmh), "z_ddot",
                                         row.band_hz), row.band_hz)
        assert c.exposure_h == pytest.approx(h, rel=1e-9)
        assert c.agrees is in_range(h, c.claim.exposure_range_h)
        h_t = rc_exposure_h(row.band_rms_transient, row.band_hz)
        assert c.exposure_transient_h == pytest.approx(h_t, rel=1e-9)
        assert c.agrees_transient is in_range(h_t, c.claim.exposure_range_h)
    # with the paper's model at the centre of gravity none of the four holds:
    # the eccentricity is more severe (about 1.3-1.6 h against 2.5-4 h), the
    # out-of-roundness and the imbalance far less (>= 24 h, 16.8 h)
    assert [c.agrees for c in study.comparisons] == [False] * 4
    e50, e80, oor, imb = study.comparisons
    assert e50.exposure_h < 2.5 and e80.exposure_h < 2.5
    assert oor.exposure_h == 24.0 and imb.exposure_h > 1.0


def test_agrees_true_at_a_point_where_the_eccentricity_fits(model, cases):
    # x = -0.1 m (behind the CG): the eccentricity's band RMS falls into the
    # paper's 2.5-4 h at both speeds (checked on the FRF route)
    st = fig9_study(model, point=-0.1, record_s=None)
    for c in st.comparisons[:2]:
        row = st.row(c.claim.label, c.claim.speed_kmh)
        h = rc_exposure_h(lines_band_rms(model, cases[c.claim.label].excitations,
                                         mc.kmh(c.claim.speed_kmh), -0.1, row.band_hz),
                          row.band_hz)
        assert 2.5 <= h <= 4.0
        assert c.agrees is True and c.agrees_transient is None
        assert c.explanation.startswith(f"Inside the paper's 2.5-4 h: {row.exposure.exposure_text} "
                                        "at x = -0.1 m.")
    assert st.comparisons[2].agrees is False and st.comparisons[3].agrees is False


# ---------------------------------------------------------------------------
# diagnostics

def test_diagnostics_cover_point_method_transients_and_the_model(study):
    points = {"evaluation point z_saddle_ddot", "evaluation point z_susp_r_ddot",
              "evaluation point z_susp_f_ddot"}  # the others than z_ddot
    for c in study.comparisons:
        whats = {d.topic: [] for d in c.diagnostics}
        for d in c.diagnostics:
            whats[d.topic].append(d.what)
        assert set(whats["evaluation point"]) == points
        assert len(whats["RMS method"]) == 2
        assert whats["transients"] == ["3.97 s record from rest"]
        assert whats["coupling"] == ['coupling="absolute"']
        ring_force = c.claim.label.startswith(("m_imb", "a_f"))
        assert ("force on wheel" in whats) is ring_force
        for d in c.diagnostics:  # every flag against the recomputed exposure
            row = study.row(c.claim.label, c.claim.speed_kmh)
            h = rc_exposure_h(d.band_rms, row.band_hz)
            assert d.exposure_h == pytest.approx(h, rel=1e-9)
            assert d.inside_range is in_range(h, c.claim.exposure_range_h)


def test_diagnostic_values_by_independent_routes(model, cases, study):
    c = next(c for c in study.comparisons if c.claim.label == "m_imb 200 g")
    row = study.row("m_imb 200 g", 120.0)
    ex, U = cases["m_imb 200 g"].excitations, mc.kmh(120.0)
    d = {x.what: x for x in c.diagnostics}
    # the front suspension point (FRF route): about 2.06 h, still over the paper's 1 h
    front = d["evaluation point z_susp_f_ddot"]
    assert front.band_rms == pytest.approx(lines_band_rms(model, ex, U, "z_susp_f_ddot", 16.0),
                                           rel=1e-9)
    assert front.exposure_h == pytest.approx(2.06, abs=0.005) and not front.inside_range
    # peak amplitude of one line read as RMS: sqrt(2) x its RMS (closed form)
    peak = d["peak amplitude read as RMS (sqrt(2) x band RMS)"]
    assert peak.band_rms == pytest.approx(math.sqrt(2) * row.band_rms, rel=1e-15)
    # one line only: the overall RMS is the band RMS
    assert d["overall RMS of all lines (unweighted)"].band_rms == pytest.approx(row.band_rms,
                                                                                rel=1e-12)
    # the other Eq 10 coupling (FRF route on that model)
    absolute = mc.build_model(coupling="absolute")
    assert d['coupling="absolute"'].band_rms == pytest.approx(
        lines_band_rms(absolute, ex, U, "z_ddot", 16.0), rel=1e-9)
    # the ring forces moved to the wheel disc bring it under 1 h
    assert d["ring forces applied to the wheel disc Z_W"].inside_range
    # out-of-roundness: several lines (2, 4, 6 x the wheel), the overall RMS is larger
    oor = next(c for c in study.comparisons if c.claim.label == "a_f 1.01 R_f")
    overall = next(x for x in oor.diagnostics if x.what.startswith("overall"))
    assert overall.band_rms > study.row("a_f 1.01 R_f", 80.0).band_rms


def test_explanations_follow_the_numbers(study):
    for c in study.comparisons:
        row = study.row(c.claim.label, c.claim.speed_kmh)
        assert row.exposure.exposure_text in c.explanation and "z_ddot" in c.explanation
        inside = [d for d in c.diagnostics if d.inside_range and d.topic != "transients"
                  and not d.same_as_ours]
        if inside:
            assert all(d.what in c.explanation for d in inside)
            assert c.into_range == tuple(d.what for d in inside)
        else:
            assert "none of the alternatives" in c.explanation and c.into_range == ()
        # transients: the from-rest value stays outside the range and within 1 %
        # of the steady state, so they do not explain the difference
        tr = next(d for d in c.diagnostics if d.topic == "transients")
        change = 100 * (tr.band_rms / row.band_rms - 1)
        assert not tr.inside_range and abs(change) < 1
        assert "Transients do not explain it" in c.explanation
        assert f"({change:+.2f} %)" in c.explanation
    e80 = study.comparisons[1]
    assert 'into the paper\'s range with coupling="absolute"' in e80.explanation


def test_explanation_depends_on_the_point(model, closed_study):
    a = closed_study
    b = fig9_study(model, point="z_susp_f_ddot", record_s=None)
    for ca, cb in zip(a.comparisons, b.comparisons):
        assert ca.explanation != cb.explanation
        assert "z_susp_f_ddot is" in cb.explanation
        assert "transients" not in {d.topic for d in cb.diagnostics}  # no record asked
        assert {d.what for d in cb.diagnostics if d.topic == "evaluation point"} == {
            "evaluation point z_ddot", "evaluation point z_saddle_ddot",
            "evaluation point z_susp_r_ddot"}


def test_transient_sentence_says_could_only_when_the_numbers_do(study):
    # _explain with a fabricated from-rest value: inside the paper's range ->
    # "could explain"; far from it -> "do not explain".
    c = study.comparisons[0]
    row = study.row(c.claim.label, c.claim.speed_kmh)
    steady = [d for d in c.diagnostics if d.topic != "transients"]
    for rms, word in ((0.20, "could explain"), (0.40, "do not explain")):
        h = rc_exposure_h(rms, row.band_hz)
        tr = Fig9Diagnostic("transients", "4 s record from rest", rms, h, f"{h:.3g} h",
                            in_range(h, c.claim.exposure_range_h))
        text = paper._explain(c.claim, replace(row, band_rms_transient=rms), c.direction,
                              c.band_rms_range, tuple(steady) + (tr,), "z_ddot")
        assert f"Transients {word} it" in text
        assert f"({100 * (rms / row.band_rms - 1):+.2f} %)" in text


# ---------------------------------------------------------------------------
# ranking

def test_ranking_at_80_kmh_by_severity(study):
    r = study.ranking
    assert r.claim is FIG9_RANKING_CLAIM and r.claim.speed_kmh == 80.0
    rows = [x for x in study.rows if x.speed_kmh == 80.0]
    # severity: band RMS over the band's 24 h reduced comfort boundary (ISO 2631:1978 law)
    sev = {x.label: x.band_rms / (RC_FACTOR * 0.14 * shape_1978(x.band_hz)) for x in rows}
    order = sorted(sev, key=lambda k: -sev[k])
    assert list(r.order) == order
    np.testing.assert_allclose(r.severity, [sev[k] for k in order], rtol=1e-12)
    # the same order as the allowed exposure wherever it is not clipped at 24 h
    h = [study.row(k, 80.0).exposure.exposure_h for k in order]
    unclipped = [x for x in h if x < 24.0]
    assert unclipped == sorted(unclipped) and h[len(unclipped):] == [24.0] * (6 - len(unclipped))
    # the paper names z_e 2 mm and a_f 1.01 R_f; ours are both eccentricities
    assert r.top == ("z_e 2 mm", "z_e 1 mm")
    assert r.hits == 1 and r.agrees is False
    rank = order.index("a_f 1.01 R_f") + 1
    assert f"the paper's a_f 1.01 R_f ranks {rank} of 6" in r.explanation


# ---------------------------------------------------------------------------
# records from rest: whole wheel periods, exact boxcar estimator, convergence

def test_whole_period_timepts():
    f, record, dt = 6.2923009414197795, 4.0, 2e-4
    t = whole_period_timepts(f, record, dt)
    step = t[1] - t[0]
    per_period = round(1 / (f * step))
    assert step <= dt and per_period == math.ceil(1 / (f * dt))
    periods = t.size / per_period
    assert periods == math.floor(record * f) == 25
    assert t.size * step == pytest.approx(periods / f, rel=1e-12)  # whole periods
    np.testing.assert_allclose(np.diff(t), step, rtol=1e-9)
    with pytest.raises(ValueError, match=r"record_s \[s\] = 0.1 is shorter than one period"):
        whole_period_timepts(f, 0.1, dt)
    with pytest.raises(ValueError, match=r"dt \[s\] must be positive"):
        whole_period_timepts(f, record, 0.0)
    with pytest.raises(TypeError, match=r"frequency_hz \[Hz\] must be a real number"):
        whole_period_timepts("6 Hz", record, dt)


def test_trimmed_estimator_is_exact_for_a_steady_sine(model):
    # Closed form: a steady sine of amplitude A has RMS A/sqrt(2). 6.29 Hz
    # (2 mm eccentricity at 50 km/h) is not on a bin of a 4 s record; trimmed
    # to whole wheel periods it is, and so is its out-of-roundness-like
    # second harmonic (12.58 Hz, 12.5 Hz band).
    f = wheel_hz(model, 50.0)
    t = whole_period_timepts(f, 4.0, 2e-4)
    A, A2 = 0.4, 0.25
    y = A * np.cos(2 * np.pi * f * t + 0.7) + A2 * np.cos(4 * np.pi * f * t - 1.1)
    bands = comfort.third_octave_bands(6.3, 12.5)
    spec = comfort.band_rms(y, 1 / (t[1] - t[0]), bands, window="boxcar")
    assert spec.rms[0] == pytest.approx(A / math.sqrt(2), rel=1e-6)
    assert spec.rms[-1] == pytest.approx(A2 / math.sqrt(2), rel=1e-6)
    # the untrimmed 4 s record (what the transient column measured before) leaks ~1 %
    t4 = np.arange(0.0, 4.0, 2e-4)
    leaky = comfort.band_rms(A * np.cos(2 * np.pi * f * t4 + 0.7), 1 / 2e-4, bands,
                             window="boxcar").rms[0]
    assert abs(leaky / (A / math.sqrt(2)) - 1) > 5e-3


def test_record_from_rest_converges_with_small_tire_damping():
    # With tire damping the free transients decay: their energy is finite, so
    # their share of the band power of a whole-period record falls as 1/T
    # (cross term with the steady line). The record from rest then tends to
    # the exact steady state (closed form through the FRF, steady_state route).
    par = mc.MotorcycleParameters.paper().replace(
        c_tvr=300.0, c_tvf=300.0, c_vr=100.0, c_vf=100.0, c_lr=100.0, c_lf=100.0,
        c_theta_r=3.0, c_theta_f=3.0)
    damped = mc.build_model(par)
    ex, U = mc.Eccentricity(0.002, "front"), mc.kmh(50.0)
    one = comfort.third_octave_bands(6.3, 6.3)
    steady = lines_band_rms(damped, ex, U, "z_ddot", 6.3)
    f = U / (2 * math.pi * par.R_f)
    err = []
    for T in (4.0, 16.0):
        spec = record_band_rms(damped, ex, U, whole_period_timepts(f, T, 2e-4), one)
        err.append(abs(spec.rms[0] / steady - 1))
    assert err[1] < 0.35 * err[0]  # 1/T: a quarter for four times the length
    assert err[1] < 2e-3


def test_study_records_span_whole_wheel_periods(model, study, closed_study):
    for r in study.rows:
        assert r.record_used_s <= 4.0
        periods = r.record_used_s * wheel_hz(model, r.speed_kmh)
        assert periods == pytest.approx(round(periods), abs=1e-6)
        assert r.exposure_transient.exposure_h == pytest.approx(
            rc_exposure_h(r.band_rms_transient, r.band_hz), rel=1e-9)
    assert study.record_s == 4.0
    closed = closed_study
    assert all(r.band_rms_transient is None and r.record_used_s is None for r in closed.rows)


# ---------------------------------------------------------------------------
# bad input

@pytest.mark.parametrize("kwargs, exc, match", [
    (dict(point="z_wf_ddot", record_s=None), ValueError,
     r"point 'z_wf_ddot' is the acceleration of z_wf \[m/s\^2\], not a sprung-mass"),
    (dict(point="z", record_s=None), ValueError, r"point 'z' is the coordinate z \[m\]"),
    (dict(point=5.0, record_s=None), ValueError, r"point 5.0 \[m\] lies outside the wheelbase"),
    (dict(dt=0), ValueError, r"dt \[s\] must be positive and finite, got 0.0"),
    (dict(dt=-1), ValueError, r"dt \[s\] must be positive and finite, got -1.0"),
    (dict(dt=0.05), ValueError, r"dt \[s\] = 0.05 is too coarse for the 31.5 Hz band .* "
                                r"20 steps per period .* dt <= 0.00141 s"),
    (dict(dt="1 ms"), TypeError, r"dt \[s\] must be a real number"),
    (dict(record_s=1.0), ValueError, r"record_s \[s\] = 1.0 is too short for the 6.3 Hz band .*"
                                     r"record_s >= 2.86 s"),
    (dict(record_s=-2.0), ValueError, r"record_s \[s\] must be a positive finite number or "
                                      r"None, got -2.0"),
    (dict(record_s=math.inf), ValueError, r"record_s \[s\] must be a positive finite number"),
    # wrong types are TypeErrors, as for dt
    (dict(record_s="4"), TypeError, r"record_s \[s\] must be a real number or None, got str"),
    (dict(record_s=True), TypeError, r"record_s \[s\] must be a real number or None, got bool"),
    (dict(dt=True), TypeError, r"dt \[s\] must be a real number"),
])
def test_fig9_bad_input(model, kwargs, exc, match):
    with pytest.raises(exc, match=match):
        fig9_study(model, **kwargs)


def test_fig9_bad_model():
    with pytest.raises(TypeError, match="model must be a MotorcycleModel, got str"):
        fig9_study("model")


# ---------------------------------------------------------------------------
# one source of truth: the range and the relative difference live in the comparison

def rc_boundary(nominal_hz, exposure_h):
    """Reduced comfort boundary [m/s^2] at one of the tabulated times (ISO 2631:1978 law)."""
    k = int(np.flatnonzero(np.isclose(FDP_T, exposure_h, rtol=1e-12))[0])
    return RC_FACTOR * FDP_P[k] * shape_1978(nominal_hz)


def test_comparison_holds_the_band_rms_range_and_the_relative_difference(study):
    for c in study.comparisons:
        row = study.row(c.claim.label, c.claim.speed_kmh)
        lo, hi = c.claim.exposure_range_h
        # Reference: the ISO 2631:1978 boundary at the range's ends (an open range below
        # the standard's shortest time, "under 1 h", has no upper RMS end)
        low = rc_boundary(row.band_hz, hi)
        high = math.inf if lo < FDP_T[0] else rc_boundary(row.band_hz, lo)
        assert c.band_rms_range[0] == pytest.approx(low, rel=1e-12)
        assert c.band_rms_range[1] == pytest.approx(high, rel=1e-12) if math.isfinite(high) \
            else math.isinf(c.band_rms_range[1])
        nearest = low if row.band_rms < low else (high if row.band_rms > high else None)
        ref = 0.0 if nearest is None else row.band_rms / nearest - 1
        assert c.relative_difference == pytest.approx(ref, rel=1e-12, abs=1e-15)
        assert c.direction == ("inside" if nearest is None else
                               "more severe" if ref > 0 else "less severe")
        assert c.band_hz == row.band_hz and c.band_rms == row.band_rms
        assert len(c.summary) <= 120 and row.exposure_text in c.summary
    # the 2 mm eccentricity at 50 km/h: 30 % above the 2.5 h boundary of the 6.3 Hz band
    e50 = study.comparisons[0]
    assert e50.relative_difference == pytest.approx(
        study.row("z_e 2 mm", 50.0).band_rms / rc_boundary(6.3, 2.5) - 1, rel=1e-12)


def test_alternatives_identical_by_construction_are_marked_and_not_counted(model, study):
    # Reference: the shipped parameter file puts the saddle at the centre of gravity
    # (x_saddle = 0), so z_saddle_ddot = z_ddot; a single line in the band makes
    # the overall RMS the band RMS; the out-of-roundness has lines in other bands.
    assert model.params.x_saddle == 0.0
    for c in study.comparisons:
        d = {x.what: x for x in c.diagnostics}
        saddle = d["evaluation point z_saddle_ddot"]
        assert saddle.same_as_ours == "x_saddle = 0 m"
        assert saddle.band_rms == pytest.approx(study.row(c.claim.label,
                                                          c.claim.speed_kmh).band_rms, rel=1e-12)
        overall = d["overall RMS of all lines (unweighted)"]
        single = not c.claim.label.startswith("a_f")
        assert (overall.same_as_ours == "every line lies in the band") is single
        for x in c.diagnostics:
            if x.same_as_ours:
                assert f"{x.what} ({x.same_as_ours})" in c.explanation
                assert x.what not in c.into_range
    # a saddle off the centre of gravity is a genuine alternative
    off = mc.build_model(mc.MotorcycleParameters.paper().replace(x_saddle=0.2))
    st = fig9_study(off, record_s=None)
    d = {x.what: x for x in st.comparisons[0].diagnostics}
    assert d["evaluation point z_saddle_ddot"].same_as_ours == ""


def test_rows_outside_the_standards_bands_have_no_verdict(model):
    # Reference: with R_f = 0.08 m the out-of-roundness line at 120 km/h is twice the
    # wheel spin, 2 U/(2 pi R_f) = 132.6 Hz, above the upper edge of the 80 Hz band
    # (IEC 61260-1: 1000 G^((x + 1/2)/3) with x = -11, G = 10^0.3, i.e. 89.1 Hz).
    par = mc.MotorcycleParameters.paper().replace(R_f=0.08)
    st = fig9_study(mc.build_model(par), record_s=None)
    top_edge = 1000 * 10 ** (0.3 * (-11 + 0.5) / 3)
    for r in st.rows:
        f = (2 if r.kind == "out-of-roundness" else 1) * mc.kmh(r.speed_kmh) / (2 * math.pi * 0.08)
        assert r.frequency_hz == pytest.approx(f, rel=1e-12)
        assert r.in_iso_range is (f < top_edge)
        if not r.in_iso_range:
            assert r.band_hz is None and r.band_rms is None and r.exposure is None
            assert r.verdict is None and r.exposure_text == paper.OUTSIDE_ISO_RANGE
            assert r.band_rms_transient is None
    assert paper.OUTSIDE_ISO_RANGE == "outside the 1-80 Hz range of ISO 2631:1978"
    assert {(r.label, r.speed_kmh) for r in st.rows if not r.in_iso_range} == {
        ("a_f 1.005 R_f", 120.0), ("a_f 1.01 R_f", 120.0)}
    assert "outside the 1-80 Hz range" in st.table()


def test_a_claim_outside_the_bands_is_compared_without_dividing_by_zero():
    # R_f = 0.06 m puts the out-of-roundness at 80 km/h (a claim's case) at
    # 2 U/(2 pi R_f) = 117.9 Hz: no band, so no exposure and no diagnostics; the
    # ranking leaves it out and says why. Records from rest skip it too.
    par = mc.MotorcycleParameters.paper().replace(R_f=0.06)
    st = fig9_study(mc.build_model(par), record_s=4.0, dt=5e-4)
    c = next(c for c in st.comparisons if c.claim.label == "a_f 1.01 R_f")
    assert c.exposure_h is None and c.agrees is False and c.diagnostics == ()
    assert c.band_rms_range is None and c.relative_difference is None
    assert c.direction == "no band" and c.verdict == paper.OUTSIDE_ISO_RANGE
    assert "117.89 Hz" in c.explanation and paper.OUTSIDE_ISO_RANGE in c.explanation
    assert len(c.summary) <= 120
    rk = st.ranking
    assert "a_f 1.01 R_f" in rk.outside and "a_f 1.01 R_f" not in rk.order
    assert f"the paper's a_f 1.01 R_f lies {paper.OUTSIDE_ISO_RANGE}" in rk.explanation
    assert all("a_f 1.01 R_f" not in a.order for a in st.ranking_alternatives)
    for r in st.rows:
        assert (r.band_rms_transient is None) is (not r.in_iso_range)


# ---------------------------------------------------------------------------
# the ranking under the alternatives

def wheel_disc_band_rms(model, excitations, U, band_hz):
    """Band RMS of z_ddot with the ring forces on the wheel disc (Eq 14 solved directly).

    Reference: the generalized force of Eq 20 / 27 moved from Z_T, phi_T to Z_W,
    phi_W, and M q'' + C q' + K q = Q solved at each line; cases without a ring
    force (the eccentricity) keep their own band RMS.
    """
    omega, amp = collect_harmonics(excitations, model.params, U)
    coords = list(mc.COORDINATES)
    one = comfort.third_octave_bands(band_hz, band_hz)
    power = 0.0
    for w, col in zip(omega, amp.T):
        f = w / (2 * np.pi)
        if w == 0 or not one.lower[0] <= f < one.upper[0]:
            continue
        q = np.zeros(10, complex)
        q[coords.index("z_wf")] = col[INPUTS.index("F_tf")]
        q[coords.index("phi_wf")] = col[INPUTS.index("T_tf")]
        X = np.linalg.solve(-w**2 * model.M + 1j * w * model.C + model.K, q)
        power += abs(w**2 * X[coords.index("z")]) ** 2 / 2
    return math.sqrt(power)


def test_ranking_under_the_alternatives(model, cases, study):
    v = FIG9_RANKING_CLAIM.speed_kmh
    rows = [r for r in study.rows if r.speed_kmh == v]
    alts = {a.what: a for a in study.ranking_alternatives}
    # the saddle is the centre of gravity here: no alternative of its own
    assert set(alts) == {"evaluation point z_susp_r_ddot", "evaluation point z_susp_f_ddot",
                         'coupling="absolute"', "ring forces applied to the wheel disc Z_W"}
    absolute = mc.build_model(coupling="absolute")
    refs = {
        "evaluation point z_susp_f_ddot": {r.label: lines_band_rms(
            model, cases[r.label].excitations, mc.kmh(v), "z_susp_f_ddot", r.band_hz)
            for r in rows},
        'coupling="absolute"': {r.label: lines_band_rms(
            absolute, cases[r.label].excitations, mc.kmh(v), "z_ddot", r.band_hz)
            for r in rows},
        "ring forces applied to the wheel disc Z_W": {r.label: (
            wheel_disc_band_rms(model, cases[r.label].excitations, mc.kmh(v), r.band_hz)
            if r.kind != "eccentricity" else r.band_rms) for r in rows},
    }
    for what, ref in refs.items():
        sev = {k: x / (RC_FACTOR * 0.14 * shape_1978(study.row(k, v).band_hz))
               for k, x in ref.items()}
        order = sorted(sev, key=lambda k: -sev[k])
        a = alts[what]
        assert list(a.order) == order, what
        np.testing.assert_allclose(a.severity, [sev[k] for k in order], rtol=1e-9)
        assert a.agrees is (set(order[:2]) == set(FIG9_RANKING_CLAIM.top)), what
    # Only the ring forces on the wheel disc give the paper's two: z_e 2 mm, a_f 1.01 R_f
    wheel = alts["ring forces applied to the wheel disc Z_W"]
    assert wheel.top == ("z_e 2 mm", "a_f 1.01 R_f")
    assert study.ranking_reproduced_by == ("ring forces applied to the wheel disc Z_W",)
    # the finding says so, with the numbers, and what that alternative does to the claims
    text = study.ranking_finding
    assert "reproduced only with ring forces applied to the wheel disc Z_W" in text
    for lab, ex in zip(wheel.top, wheel.exposure_text):
        assert f"{lab} {ex}" in text
    imb = next(c for c in study.comparisons if c.claim.label == "m_imb 200 g")
    d = next(x for x in imb.diagnostics if x.what == wheel.what)
    assert d.inside_range and f"m_imb 200 g at 120 km/h is {d.exposure_text} (inside" in text
    h = rc_exposure_h(wheel_disc_band_rms(model, cases["m_imb 200 g"].excitations,
                                          mc.kmh(120.0), 16.0), 16.0)
    assert d.exposure_h == pytest.approx(h, rel=1e-9) and h < 1.0


def test_table_uses_the_shared_text_table(study):
    from motocontrol._text import text_table

    lines = study.table().splitlines()
    assert set(lines[1]) <= {"-", " "} and len(lines) == 2 + len(study.rows)
    assert lines[0].split()[:3] == ["case", "U", "[km/h]"]
    assert study.table() == text_table(
        ("case", "U [km/h]", "f [Hz]", "band [Hz]", "band RMS [m/s^2]", "a_w [m/s^2]",
         "exposure (RC)", "verdict"),
        [(r.label, f"{r.speed_kmh:.0f}", f"{r.frequency_hz:.2f}", f"{r.band_hz:g}",
          f"{r.band_rms:.4f}", f"{r.a_w:.4f}", r.exposure_text, r.verdict) for r in study.rows],
        right=(1, 2, 3, 4, 5))


# ---------------------------------------------------------------------------
# combinations of the model alternatives, and the results as a table

def test_every_combination_of_the_model_alternatives_is_scored(model, cases, study):
    """Claims in range under each combination of coupling and ring-force location.

    Reference: band RMS by the independent routes above (lines_band_rms: the FRF at
    the excitation lines of the model with that coupling; wheel_disc_band_rms: Eq 14
    solved with the ring forces on the wheel disc), the exposure from the ISO
    2631:1978 law (rc_exposure_h), against each claim's range. A case without a ring
    force (the eccentricity) keeps the value of its coupling under the disc move.
    """
    absolute = mc.build_model(coupling="absolute")

    def value(m, disc, label, v, band_hz):
        ex, U = cases[label].excitations, mc.kmh(v)
        ring = any(type(e).__name__ != "Eccentricity" for e in ex)
        if disc and ring:
            return wheel_disc_band_rms(m, ex, U, band_hz)
        return lines_band_rms(m, ex, U, "z_ddot", band_hz)

    combos = {('coupling="absolute"',): (absolute, False),
              ("ring forces applied to the wheel disc Z_W",): (model, True),
              ('coupling="absolute"', "ring forces applied to the wheel disc Z_W"):
                  (absolute, True)}
    assert [h.changes for h in study.hypotheses] == list(combos)
    for h in study.hypotheses:
        m, disc = combos[h.changes]
        want = []
        for c in FIG9_CLAIMS:
            band = study.row(c.case, c.speed_kmh).band_hz
            h_exp = rc_exposure_h(value(m, disc, c.label, c.speed_kmh, band), band)
            want.append(in_range(h_exp, c.exposure_range_h))
        assert list(h.in_range) == want, h.what
        assert h.claims_in_range == sum(want) and h.claims == len(FIG9_CLAIMS)
        assert h.score == f"{sum(want)} of {len(FIG9_CLAIMS)}"
    score = {h.changes: h.claims_in_range for h in study.hypotheses}
    # with the paper's data: each alternative alone puts 1 of the 4 in range, both 2
    assert list(score.values()) == [1, 1, 2]
    disc = study.hypotheses[1]
    assert disc.ranking.agrees and not study.hypotheses[2].ranking.agrees
    # the finding words the disc move as a hypothesis, with its score and the combinations
    f = study.ranking_finding
    assert "after-the-fact hypothesis" in f and "behaves as if" not in f
    assert "it reproduces the ranking and puts 1 of the 4 exposure claims in range" in f
    assert ('coupling="absolute" and ring forces applied to the wheel disc Z_W: 2 of the 4 '
            'exposure claims in range') in f


def test_to_pandas_one_row_per_case_and_speed(study):
    df = study.to_pandas()
    assert len(df) == len(study.rows) == 18
    assert list(df.columns) == ["case", "case_index", "kind", "speed_kmh", "frequency_hz",
                                "band_hz", "band_rms_m_s2", "exposure_h", "verdict",
                                "band_rms_record_m_s2", "exposure_record_h", "record_used_s",
                                "a_w_m_s2"]
    for (_, x), r in zip(df.iterrows(), study.rows):
        assert (x["case"], x["case_index"], x["speed_kmh"]) == (r.label, r.case, r.speed_kmh)
        assert x["band_rms_m_s2"] == r.band_rms and x["a_w_m_s2"] == r.a_w
        assert x["exposure_h"] == r.exposure.exposure_h
        assert x["band_rms_record_m_s2"] == r.band_rms_transient
    assert [c.label for c in nonuniformity_cases()] == list(dict.fromkeys(df["case"]))


def test_claims_refer_to_cases_by_index(study):
    cases = nonuniformity_cases()
    for c in FIG9_CLAIMS:
        assert cases[c.case].label == c.label
        assert study.row(c.case, c.speed_kmh) is study.row(c.label, c.speed_kmh)
    assert FIG9_RANKING_CLAIM.top == tuple(cases[k].label for k in FIG9_RANKING_CLAIM.cases)
    assert [cases[k].label for k in study.ranking.cases] == list(study.ranking.order)
