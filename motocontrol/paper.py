"""The paper's reported results, as data, and its studies as functions.

Reference: "Motorcycle Analytical Modeling Including Tire-Wheel
Nonuniformities for Ride Comfort Analysis" (the paper the model comes from).
The values below are transcribed from the paper's text and tables; they are
reference data for comparisons, never inputs of the model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["PaperMode", "TABLE_1", "TABLE_1_NOTE", "PAPER_SPEEDS_KMH", "NonuniformityCase",
           "nonuniformity_cases", "FIG11_SPEED_KMH", "fig11_cases", "Fig9Claim", "FIG9_CLAIMS",
           "Fig9Row", "Fig9Comparison", "Fig9Study", "fig9_study"]


@dataclass(frozen=True)
class PaperMode:
    """One row of the paper's Table 1.

    Attributes
    ----------
    index : int
        Mode number.
    frequency_hz : float
        Natural frequency as printed [Hz].
    printed : str
        Description as printed.
    description : str
        Description with the paper's misprint corrected (see
        :data:`TABLE_1_NOTE`); equal to ``printed`` elsewhere.
    """

    index: int
    frequency_hz: float
    printed: str
    description: str


#: Why one description of Table 1 is corrected.
TABLE_1_NOTE = (
    "Table 1 prints the 7th and 8th modes both as 'Torsional rear tire and wheel (in opposite "
    "phase)'. The torsional subsystems of the two wheels are uncoupled from everything else, "
    "so their frequencies follow in closed form from each wheel's data: the front pair is at "
    "41.56 Hz and the rear pair at 41.72 Hz with the paper's parameters. In ascending order "
    "the 7th mode (printed 41.64 Hz) is therefore the front pair and the 8th (41.70 Hz) the "
    "rear pair."
)

_ROWS = [
    (1, 1.87, "Motorcycle bounce", None),
    (2, 2.67, "Motorcycle pitch", None),
    (3, 15.80, "Torsional rear tire and wheel (in phase)", None),
    (4, 17.40, "Torsional front tire and wheel (in phase)", None),
    (5, 22.85, "Vertical displacement of rear wheel", None),
    (6, 23.28, "Vertical displacement of front wheel", None),
    (7, 41.64, "Torsional rear tire and wheel (in opposite phase)",
     "Torsional front tire and wheel (in opposite phase)"),
    (8, 41.70, "Torsional rear tire and wheel (in opposite phase)", None),
    (9, 83.27, "Vertical displacement of rear tire", None),
    (10, 98.81, "Vertical displacement of front tire", None),
]

#: The paper's Table 1 (natural frequencies and mode shapes).
TABLE_1 = tuple(PaperMode(i, f, printed, corrected or printed)
                for i, f, printed, corrected in _ROWS)


# --------------------------------------------------------------------------
# The paper's excitation studies (Figs 6-8, 9 and 11b)

#: Forward speeds of the nonuniformity studies [km/h] (Figs 6-9).
PAPER_SPEEDS_KMH = (50.0, 80.0, 120.0)


@dataclass(frozen=True)
class NonuniformityCase:
    """One front-tire nonuniformity case of Figs 6-9.

    Attributes
    ----------
    figure : str
        The paper's figure (``"Fig 6"``, ``"Fig 7"``, ``"Fig 8"``).
    kind : str
        ``"imbalance"``, ``"eccentricity"`` or ``"out-of-roundness"``.
    label : str
        Short label as the paper states it (e.g. ``"m_imb 200 g"``).
    excitations : tuple
        The excitation objects.
    """

    figure: str
    kind: str
    label: str
    excitations: tuple


def nonuniformity_cases(params=None) -> tuple[NonuniformityCase, ...]:
    """The six front-tire cases of Figs 6-8 (and Fig 9).

    Mass imbalance 100 and 200 g (Fig 6), eccentricity 1 and 2 mm (Fig 7),
    out-of-roundness a = 1.005 R_f and 1.01 R_f with b = R_f (Fig 8; the paper
    prints a_f = 353.06 and 354.81 mm, b_f = 351.3 mm). Each is run at
    :data:`PAPER_SPEEDS_KMH`.

    Parameters
    ----------
    params : MotorcycleParameters, optional
        Gives R_f (default: the paper's set).
    """
    from .excitation import Eccentricity, MassImbalance, OutOfRoundness
    from .parameters import MotorcycleParameters

    params = MotorcycleParameters.paper() if params is None else params
    R = params.R_f
    return (
        NonuniformityCase("Fig 6", "imbalance", "m_imb 100 g", (MassImbalance(0.100, "front"),)),
        NonuniformityCase("Fig 6", "imbalance", "m_imb 200 g", (MassImbalance(0.200, "front"),)),
        NonuniformityCase("Fig 7", "eccentricity", "z_e 1 mm", (Eccentricity(0.001, "front"),)),
        NonuniformityCase("Fig 7", "eccentricity", "z_e 2 mm", (Eccentricity(0.002, "front"),)),
        NonuniformityCase("Fig 8", "out-of-roundness", "a_f 1.005 R_f",
                          (OutOfRoundness(1.005 * R, R, "front"),)),
        NonuniformityCase("Fig 8", "out-of-roundness", "a_f 1.01 R_f",
                          (OutOfRoundness(1.01 * R, R, "front"),)),
    )


#: Speed of the Fig 11 study [km/h].
FIG11_SPEED_KMH = 80.0


def fig11_cases(params=None) -> dict[str, tuple]:
    """The Fig 11b cases: front 2 mm eccentricity, alone and with 180 g imbalance.

    "In phase" is ambiguous in the paper. Two readings are given:

    * ``"2 mm + 180 g, same position"``: heavy spot and high spot at the same
      place on the tire (theta = -alpha, :func:`~motocontrol.same_position_angles`);
      their first-harmonic ring forces then oppose;
    * ``"2 mm + 180 g, forces in phase"``: the imbalance force in phase with
      the eccentricity's tread force (theta = pi with alpha = 0), so they add.

    Returns
    -------
    dict of str to tuple of Excitation
    """
    from .excitation import Eccentricity, MassImbalance, same_position_angles

    theta, alpha = same_position_angles(0.0)
    return {
        "2 mm": (Eccentricity(0.002, "front", alpha),),
        "2 mm + 180 g, same position": (Eccentricity(0.002, "front", alpha),
                                        MassImbalance(0.180, "front", theta)),
        "2 mm + 180 g, forces in phase": (Eccentricity(0.002, "front", 0.0),
                                          MassImbalance(0.180, "front", math.pi)),
    }


# --------------------------------------------------------------------------
# Fig 9: RMS of the sprung-mass acceleration over the ISO 2631 reduced
# comfort boundaries, and the paper's claims about it


@dataclass(frozen=True)
class Fig9Claim:
    """A statement of the paper about Fig 9, as a range of allowed exposure.

    Attributes
    ----------
    label : str
        Case label (see :func:`nonuniformity_cases`).
    speed_kmh : float
    text : str
        The paper's words.
    exposure_range_h : tuple of float
        Allowed exposure under the reduced comfort boundary [h] that the
        statement implies (lower, upper).
    """

    label: str
    speed_kmh: float
    text: str
    exposure_range_h: tuple[float, float]


#: The paper's text claims about Fig 9 ("Comfort Limits Analysis").
FIG9_CLAIMS = (
    Fig9Claim("z_e 2 mm", 50.0, "For 50 km/h, the front tire with an eccentricity of 2 mm is "
              "between the 2.5 and 4 hour boundary comfort limit", (2.5, 4.0)),
    Fig9Claim("z_e 2 mm", 80.0, "For 80 km/h, the 2 mm eccentricity and the tire out-of-roundness "
              "... a_f of 354.8 mm have the highest levels of discomfort (between 2.5 and 4 hours "
              "of exposure time)", (2.5, 4.0)),
    Fig9Claim("a_f 1.01 R_f", 80.0, "For 80 km/h, the 2 mm eccentricity and the tire "
              "out-of-roundness ... a_f of 354.8 mm have the highest levels of discomfort "
              "(between 2.5 and 4 hours of exposure time)", (2.5, 4.0)),
    Fig9Claim("m_imb 200 g", 120.0, "For 120 km/h, 200 g of mass imbalance has a significant "
              "level of vibration, which becomes uncomfortable for a ride of 1 hour", (0.0, 1.0)),
)


@dataclass(frozen=True)
class Fig9Row:
    """One case at one speed of the Fig 9 study.

    Attributes
    ----------
    label, kind : str
        Case label and kind.
    speed_kmh : float
    frequency_hz : float
        Fundamental excitation frequency [Hz] (twice the wheel's for the
        out-of-roundness).
    band_hz : float
        Nominal one-third-octave band of that frequency [Hz].
    band_rms : float
        RMS acceleration in that band [m/s^2], exact steady state (the
        paper's method: one band per nonuniformity).
    exposure : ExposureVerdict
        Under the ISO 2631:1978 reduced comfort boundary, that band only.
    a_w : float
        ISO 2631-1 Wk weighted RMS of the whole line spectrum [m/s^2].
    band_rms_transient : float or None
        The same band RMS from a forced response started from rest over
        the first ``record_s`` seconds (transients included), if computed.
    exposure_transient : ExposureVerdict or None
    """

    label: str
    kind: str
    speed_kmh: float
    frequency_hz: float
    band_hz: float
    band_rms: float
    exposure: object
    a_w: float
    band_rms_transient: float | None
    exposure_transient: object


@dataclass(frozen=True)
class Fig9Comparison:
    """One paper claim next to our result."""

    claim: Fig9Claim
    exposure_h: float
    verdict: str
    agrees: bool
    exposure_transient_h: float | None
    agrees_transient: bool | None
    explanation: str


@dataclass(frozen=True)
class Fig9Study:
    """The Fig 9 study: rows per case and speed, and the claims compared."""

    point: object
    record_s: float | None
    rows: tuple[Fig9Row, ...]
    comparisons: tuple[Fig9Comparison, ...]

    def row(self, label: str, speed_kmh: float) -> Fig9Row:
        """The row of one case at one speed."""
        for r in self.rows:
            if r.label == label and r.speed_kmh == speed_kmh:
                return r
        raise ValueError(f"no Fig 9 row for {label!r} at {speed_kmh} km/h")

    def table(self) -> str:
        """Text table of verdicts."""
        head = ("case", "U [km/h]", "f [Hz]", "band [Hz]", "band RMS [m/s^2]",
                "a_w [m/s^2]", "exposure (RC)", "verdict")
        rows = [head]
        for r in self.rows:
            rows.append((r.label, f"{r.speed_kmh:.0f}", f"{r.frequency_hz:.2f}", f"{r.band_hz:g}",
                         f"{r.band_rms:.4f}", f"{r.a_w:.4f}", r.exposure.exposure_text,
                         r.exposure.verdict))
        w = [max(len(x[i]) for x in rows) for i in range(len(head))]
        lines = ["  ".join(c.ljust(wi) for c, wi in zip(x, w)).rstrip() for x in rows]
        lines.insert(1, "  ".join("-" * wi for wi in w))
        return "\n".join(lines)


def _in_range(h: float, rng: tuple[float, float]) -> bool:
    return rng[0] <= h <= rng[1]


def fig9_study(model=None, *, point="z_ddot", record_s: float | None = 4.0,
               dt: float = 2.0e-4) -> Fig9Study:
    """Reproduce Fig 9 and compare with the paper's text claims.

    Parameters
    ----------
    model : MotorcycleModel, optional
        Default :func:`~motocontrol.build_model` on the paper's set.
    point : str or float
        Evaluation point on the sprung mass (see
        :func:`~motocontrol.nonuniformity_comfort`); the paper uses the
        sprung-mass acceleration z'' (``"z_ddot"``).
    record_s : float or None
        Length [s] of a forced response from rest used for a second,
        transient-including band RMS (what a time-domain evaluation of a
        short record gives); None skips it.
    dt : float
        Time step [s] of that forced response.

    Returns
    -------
    Fig9Study
    """
    import numpy as np

    from . import comfort
    from .model import build_model
    from .ride import _point_outputs, nonuniformity_comfort
    from .simulation import simulate
    from .units import kmh

    model = build_model() if model is None else model
    if record_s is not None and (isinstance(record_s, bool) or not isinstance(
            record_s, (int, float)) or not record_s > 0):
        raise ValueError(f"record_s [s] must be a positive number or None, got {record_s!r}")
    rows = []
    names, combo = _point_outputs(point)
    for case in nonuniformity_cases(model.params):
        for v in PAPER_SPEEDS_KMH:
            U = kmh(v)
            res = nonuniformity_comfort(model, case.excitations, U, point=point)
            f0 = float(res.frequencies_hz[np.argmax(np.abs(res.amplitudes))])
            bands = comfort.third_octave_bands(1.0, 80.0)
            k = int(bands.find(f0))
            one = comfort.third_octave_bands(bands.nominal[k], bands.nominal[k])
            spec = comfort.line_spectrum_band_rms(res.frequencies_hz, res.amplitudes, one)
            exposure = comfort.iso2631_1978_exposure(spec, "reduced_comfort")
            band_tr = exp_tr = None
            if record_s is not None:
                need = 4.0 / float(one.upper[0] - one.lower[0])  # comfort.band_rms's rule
                if record_s < need:
                    raise ValueError(
                        f"record_s [s] = {record_s!r} is too short for the {one.nominal[0]:g} Hz "
                        f"band of {case.label} at {v:g} km/h: at least {need:.3g} s (four "
                        f"frequency bins in the band), or None to skip the records")
                t = np.arange(0.0, record_s, dt)
                sim = simulate(model, case.excitations, U, t, outputs=names)
                y = sim.outputs[0] if combo is None else combo @ sim.outputs
                spec_t = comfort.band_rms(y, 1.0 / dt, one, window="boxcar")
                band_tr = float(spec_t.rms[0])
                exp_tr = comfort.iso2631_1978_exposure(spec_t, "reduced_comfort")
            rows.append(Fig9Row(case.label, case.kind, v, f0, float(bands.nominal[k]),
                                float(spec.rms[0]), exposure, res.a_w, band_tr, exp_tr))
    study_rows = tuple(rows)
    cases = {c.label: c for c in nonuniformity_cases(model.params)}
    bands = comfort.third_octave_bands(1.0, 80.0)
    comparisons = []
    for claim in FIG9_CLAIMS:
        r = next(x for x in study_rows if x.label == claim.label and x.speed_kmh == claim.speed_kmh)
        ok = _in_range(r.exposure.exposure_h, claim.exposure_range_h)
        ok_t = None if r.exposure_transient is None else _in_range(
            r.exposure_transient.exposure_h, claim.exposure_range_h)
        one = comfort.third_octave_bands(r.band_hz, r.band_hz)
        U = kmh(claim.speed_kmh)
        if r.kind == "eccentricity":
            other = "absolute" if model.coupling == "paper" else "paper"
            alt_res = nonuniformity_comfort(build_model(model.params, coupling=other),
                                            cases[claim.label].excitations, U, point=point)
            spec = comfort.line_spectrum_band_rms(alt_res.frequencies_hz, alt_res.amplitudes, one)
            alt = (float(spec.rms[0]), comfort.iso2631_1978_exposure(spec, "reduced_comfort"),
                   f'coupling="{other}"')
        else:
            alt = _force_on_wheel_band_rms(model, cases[claim.label].excitations, U, point,
                                           one) + ("applied to the wheel disc Z_W instead,",)
        comparisons.append(Fig9Comparison(
            claim, r.exposure.exposure_h, r.exposure.verdict, ok,
            None if r.exposure_transient is None else r.exposure_transient.exposure_h, ok_t,
            _explain(claim, r, ok, alt)))
    return Fig9Study(point, record_s, study_rows, tuple(comparisons))


def _force_on_wheel_band_rms(model, excitations, speed, point, bands_one):
    """Band RMS if the ring forces (F_t) of the excitations acted on the wheel disc instead.

    A diagnostic for the comparison with the paper (direct solve of Eq 14
    with the generalized force moved from Z_T to Z_W); not a model option.
    """
    import numpy as np

    from . import comfort
    from .excitation import collect_harmonics
    from .model import COORDINATES, INPUTS
    from .ride import _point_outputs

    omega, amp = collect_harmonics(excitations, model.params, speed)
    idx = {c: i for i, c in enumerate(COORDINATES)}
    names, combo = _point_outputs(point)
    if combo is None:  # a named sprung output: z'' + x mu''
        x = {"z_ddot": 0.0, "z_saddle_ddot": model.params.x_saddle,
             "z_susp_r_ddot": -model.params.b, "z_susp_f_ddot": model.params.p - model.params.b}
        combo = np.array([1.0, x[point]])
    f_out, a_out = [], []
    for w, col in zip(omega, amp.T):
        if w == 0:
            continue
        q = np.zeros(len(COORDINATES), complex)
        for s in ("r", "f"):
            q[idx[f"z_w{s}"]] += col[INPUTS.index(f"F_t{s}")]
            q[idx[f"phi_t{s}"]] += col[INPUTS.index(f"T_t{s}")]
        X = np.linalg.solve(-w**2 * model.M + 1j * w * model.C + model.K, q)
        a_out.append(-w**2 * (combo[0] * X[idx["z"]] + combo[1] * X[idx["mu"]]))
        f_out.append(w / (2 * np.pi))
    spec = comfort.line_spectrum_band_rms(np.array(f_out), np.array(a_out), bands_one)
    return float(spec.rms[0]), comfort.iso2631_1978_exposure(spec, "reduced_comfort")


def _explain(claim: Fig9Claim, row: Fig9Row, ok: bool, alt) -> str:
    lo, hi = claim.exposure_range_h
    if ok:
        return "agrees"
    ours = row.exposure.exposure_h
    direction = "more" if ours < lo else "less"
    text = (f"Ours is {direction} severe ({row.exposure.exposure_text} vs the paper's "
            f"{lo:g}-{hi:g} h). ")
    alt_rms, alt_exp, alt_what = alt
    if _in_range(alt_exp.exposure_h, claim.exposure_range_h):
        where = "inside the paper's range"
    elif abs(math.log(alt_exp.exposure_h / (lo + hi) * 2)) < abs(math.log(ours / (lo + hi) * 2)):
        where = "closer to the paper's range than ours"
    else:
        where = "not closer to the paper's range"
    if row.kind in ("out-of-roundness", "imbalance"):
        text += ("The force acts on the tire ring (Eqs 20 and 27), which the stiff tread spring "
                 f"holds, so little reaches the sprung mass; {alt_what} it would give "
                 f"{alt_rms:.3g} m/s^2 in the band ({alt_exp.exposure_text}), {where}. ")
    else:
        text += (f"The level is sensitive to the Eq 10 coupling: {alt_what} gives "
                 f"{alt_rms:.3g} m/s^2 in the band ({alt_exp.exposure_text}), {where}. ")
    if row.band_rms_transient is not None:
        text += (f"Transients do not explain it: a record from rest gives "
                 f"{row.band_rms_transient:.3g} m/s^2 in the band (steady state "
                 f"{row.band_rms:.3g}).")
    return text.strip()
