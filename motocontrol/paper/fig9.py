"""The paper's Fig 9 study: band RMS over the ISO 2631:1978 reduced comfort boundaries.

Reference: "Motorcycle Analytical Modeling Including Tire-Wheel
Nonuniformities for Ride Comfort Analysis", section "Comfort Limits Analysis"
and its Fig 9; ISO 2631:1978 for the boundaries. :func:`fig9_study` evaluates
each case of :func:`~motocontrol.paper.nonuniformity_cases` at each speed as
the paper does, compares the paper's claims (:data:`~motocontrol.paper.FIG9_CLAIMS`,
:data:`~motocontrol.paper.FIG9_RANKING_CLAIM`) with the model and evaluates the
alternatives that could explain a difference, alone and combined.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

from .._validate import positive_finite
from ..standards import ISO2631_1978_RANGE_HZ
from .cases import nonuniformity_cases
from .reference import (FIG9_CLAIMS, FIG9_RANKING_CLAIM, PAPER_SPEEDS_KMH, Fig9Claim,
                        Fig9RankingClaim)

__all__ = ["Fig9Row", "Fig9Diagnostic", "Fig9Comparison", "Fig9Ranking", "Fig9Hypothesis",
           "Fig9Study", "fig9_study", "OUTSIDE_ISO_RANGE", "WHEEL_DISC_ALTERNATIVE",
           "exposure_range_text", "whole_period_timepts", "record_band_rms"]

#: ISO 2631:1978 boundary of the paper's Fig 9.
_RC = "reduced_comfort"
#: Time steps required per period of the upper edge of a band in the records
#: from rest: control.forced_response holds the input linear between samples,
#: which attenuates a line by about (omega dt)^2/12, under 1 % at 20 steps.
_STEPS_PER_PERIOD = 20

#: What a Fig 9 row says in place of an exposure when its excitation frequency
#: lies outside the one-third-octave bands of ISO 2631:1978 (nominal 1-80 Hz):
#: the standard has no boundary there, so there is no verdict.
OUTSIDE_ISO_RANGE = "outside the {:g}-{:g} Hz range of ISO 2631:1978".format(*ISO2631_1978_RANGE_HZ)

#: The alternative evaluation that moves the ring forces to the wheel disc.
WHEEL_DISC_ALTERNATIVE = "ring forces applied to the wheel disc Z_W"
#: Topics of the alternatives under which the ranking is re-evaluated (the
#: RMS-method alternatives scale every case alike or compare an all-line RMS
#: with one band's boundary; a record from rest is the same model).
_RANKING_TOPICS = ("evaluation point", "coupling", "force on wheel")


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
    band_hz : float or None
        Nominal one-third-octave band of that frequency [Hz]; None if the
        frequency lies outside the standard's bands (nominal 1-80 Hz, see
        :data:`OUTSIDE_ISO_RANGE`).
    band_rms : float or None
        RMS acceleration in that band [m/s^2], exact steady state (the
        paper's method: one band per nonuniformity); None without a band.
    exposure : ExposureVerdict or None
        Under the ISO 2631:1978 reduced comfort boundary, that band only;
        None without a band (no verdict).
    a_w : float
        ISO 2631-1 Wk weighted RMS of the whole line spectrum [m/s^2].
    band_rms_transient : float or None
        The same band RMS from a forced response started from rest
        (transients included), if computed: the record is trimmed to a whole
        number of front-wheel periods (:func:`whole_period_timepts`), so the
        boxcar periodogram is exact for its steady-state part and any
        difference from ``band_rms`` is the transient.
    exposure_transient : ExposureVerdict or None
    record_used_s : float or None
        Length of that record [s] (at most ``record_s``).
    case : int
        Index of the case in :func:`~motocontrol.paper.nonuniformity_cases`.
    """

    label: str
    kind: str
    speed_kmh: float
    frequency_hz: float
    band_hz: float | None
    band_rms: float | None
    exposure: object
    a_w: float
    band_rms_transient: float | None
    exposure_transient: object
    record_used_s: float | None
    case: int = -1

    @property
    def in_iso_range(self) -> bool:
        """Whether the excitation frequency lies in a band of ISO 2631:1978."""
        return self.band_hz is not None

    @property
    def exposure_text(self) -> str:
        """Allowed exposure as text (``"1.55 h"``), or :data:`OUTSIDE_ISO_RANGE`."""
        return OUTSIDE_ISO_RANGE if self.exposure is None else self.exposure.exposure_text

    @property
    def verdict(self) -> str | None:
        """The exposure verdict in words, None without a band."""
        return None if self.exposure is None else self.exposure.verdict


@dataclass(frozen=True)
class Fig9Diagnostic:
    """One alternative evaluation of a claim's case, to explain a difference from the paper.

    Every value is compared with the reduced comfort boundary of the claim's
    band (the band of the excitation frequency), as the paper does.

    Attributes
    ----------
    topic : str
        ``"evaluation point"``, ``"RMS method"``, ``"transients"``,
        ``"coupling"`` or ``"force on wheel"``.
    what : str
        What is changed from our evaluation, e.g.
        ``"evaluation point z_susp_f_ddot"``.
    band_rms : float
        The value compared with the boundary [m/s^2].
    exposure_h : float
        Allowed exposure under the reduced comfort boundary of the band [h].
    exposure_text : str
        The same as text (``"2.06 h"``, ``">= 24 h"``).
    inside_range : bool
        Whether ``band_rms`` lies in the band RMS range the paper's exposure
        range implies (:attr:`Fig9Comparison.band_rms_range`).
    same_as_ours : str
        Why this alternative equals our own evaluation by construction for
        this case (``"x_saddle = 0 m"``: the saddle is the centre of gravity;
        ``"every line lies in the band"``: the overall RMS is the band RMS),
        or ``""``. Such an alternative is listed but never counted as one.
    """

    topic: str
    what: str
    band_rms: float
    exposure_h: float
    exposure_text: str
    inside_range: bool
    same_as_ours: str = ""


@dataclass(frozen=True)
class Fig9Comparison:
    """One paper claim next to our result.

    The paper states an exposure range; in the claim's band it is a range of
    band RMS (``band_rms_range``), and every comparison (ours, the record
    from rest, each diagnostic) is made on that range, so that it stays
    defined past the standard's 1 min ... 24 h.

    Attributes
    ----------
    claim : Fig9Claim
    exposure_h : float or None
        Our allowed exposure (steady state) [h]; None if the excitation lies
        outside the standard's bands.
    verdict : str
        Our verdict, e.g. ``"between the 1 h and 2.5 h reduced comfort
        boundaries"``, or :data:`OUTSIDE_ISO_RANGE`.
    agrees : bool
        Whether our band RMS lies in ``band_rms_range`` (False without a band).
    exposure_transient_h : float or None
        Allowed exposure of the record from rest [h], if computed.
    agrees_transient : bool or None
    explanation : str
        One or two sentences, written from the numbers: agreement, or which
        diagnostic (if any) brings ours into the paper's range, and whether
        transients could explain the difference.
    diagnostics : tuple of Fig9Diagnostic
        The alternatives: the other sprung-mass evaluation points, the RMS
        method (overall RMS of all lines; peak amplitude read as RMS), the
        record from rest (if computed), the other Eq 10 coupling, and for
        ring forces (imbalance, out-of-roundness) the forces applied to the
        wheel disc instead. Empty without a band.
    band_hz : float or None
        The claim's band [Hz] (None: outside the standard's bands).
    band_rms : float or None
        Our band RMS [m/s^2].
    band_rms_range : tuple of float or None
        (low, high) band RMS [m/s^2] the paper's exposure range implies in
        the band: the reduced comfort boundary at its longest and shortest
        exposure; ``high`` is ``inf`` for an open range ("under 1 h").
    relative_difference : float or None
        Our band RMS against the nearest end of ``band_rms_range``,
        ``ours / end - 1``; 0 inside the range.
    direction : str
        ``"inside"``, ``"more severe"`` (above the range), ``"less severe"``
        (below it) or ``"no band"``.
    into_range : tuple of str
        The ``what`` of every diagnostic that lies inside the range (the
        record from rest and alternatives identical to ours not counted).
    summary : str
        One line: ours against the paper's range and the first alternative
        (if any) that brings it into range.
    """

    claim: Fig9Claim
    exposure_h: float | None
    verdict: str
    agrees: bool
    exposure_transient_h: float | None
    agrees_transient: bool | None
    explanation: str
    diagnostics: tuple[Fig9Diagnostic, ...]
    band_hz: float | None
    band_rms: float | None
    band_rms_range: tuple[float, float] | None
    relative_difference: float | None
    direction: str
    into_range: tuple[str, ...]
    summary: str


@dataclass(frozen=True)
class Fig9Ranking:
    """An ordering of the cases at the speed of the paper's ranking claim.

    Severity of a case is its band RMS over the reduced comfort boundary of
    its band at 24 h, ``band_rms / RC(band, 24 h)`` [-]. All ISO 2631:1978
    boundaries share one time dependence, so this orders the cases exactly as
    their allowed exposure does (more severe, shorter exposure), and it stays
    defined past 24 h, where the exposure is clipped.

    Attributes
    ----------
    claim : Fig9RankingClaim
    order : tuple of str
        Case labels, most severe first (cases with a band only).
    severity : tuple of float
        Severity of each, same order [-] (above 1: over the 24 h boundary).
    exposure_text : tuple of str
        Allowed exposure of each, same order.
    hits : int
        How many of the paper's cases are among the ``len(claim.top)`` most
        severe.
    agrees : bool
        The most severe cases are the paper's (``hits == len(claim.top)``).
    explanation : str
        The top cases and, if they differ, where the paper's rank.
    what : str
        How the cases were evaluated: ``"our evaluation at z_ddot"`` for the
        study's own, else the ``what`` of the alternative (see
        :class:`Fig9Diagnostic`).
    outside : tuple of str
        Cases left out: their excitation lies outside the standard's bands.
    cases : tuple of int
        The indices of the cases in ``order`` (see
        :func:`~motocontrol.paper.nonuniformity_cases`).
    """

    claim: Fig9RankingClaim
    order: tuple[str, ...]
    severity: tuple[float, ...]
    exposure_text: tuple[str, ...]
    hits: int
    agrees: bool
    explanation: str
    what: str = "ours"
    outside: tuple[str, ...] = ()
    cases: tuple[int, ...] = ()

    @property
    def top(self) -> tuple[str, ...]:
        """The most severe cases, as many as the paper names."""
        return self.order[:len(self.claim.top)]


@dataclass(frozen=True)
class Fig9Hypothesis:
    """A combination of the model alternatives, scored against every Fig 9 claim.

    The single alternatives (:class:`Fig9Diagnostic`) each change one thing;
    a hypothesis changes one or more of the model alternatives at once (the
    other Eq 10 coupling, the ring forces applied to the wheel disc) and
    counts how many of the paper's exposure claims then lie in range and
    whether the ranking is the paper's. These alternatives were found after
    looking at the paper's results: a score is evidence for a reading of the
    paper, not a model option.

    Attributes
    ----------
    changes : tuple of str
        The alternatives combined (each the ``what`` of a diagnostic).
    what : str
        The same in words (joined with "and").
    in_range : tuple of bool or None
        Per claim of :data:`~motocontrol.paper.FIG9_CLAIMS`: the band RMS in
        the paper's range (None for a claim without a band).
    claims_in_range : int
        How many are in range.
    claims : int
        How many claims were scored.
    ranking : Fig9Ranking
        The ranking at the ranking claim's speed under this combination.
    """

    changes: tuple[str, ...]
    what: str
    in_range: tuple
    claims_in_range: int
    claims: int
    ranking: Fig9Ranking

    @property
    def score(self) -> str:
        """``"1 of 4"``: claims in range out of claims."""
        return f"{self.claims_in_range} of {self.claims}"


@dataclass(frozen=True)
class Fig9Study:
    """The Fig 9 study: rows per case and speed, the claims compared, the ranking.

    Attributes
    ----------
    point : str or float
        Evaluation point on the sprung mass.
    record_s : float or None
        Requested length of the records from rest [s] (None: not computed).
    rows : tuple of Fig9Row
    comparisons : tuple of Fig9Comparison
        One per entry of :data:`FIG9_CLAIMS`.
    ranking : Fig9Ranking
        Ours, against :data:`FIG9_RANKING_CLAIM`.
    ranking_alternatives : tuple of Fig9Ranking
        The same ranking under each alternative evaluation that can change
        it: the other sprung-mass points (except one identical to ours), the
        other Eq 10 coupling, the ring forces on the wheel disc (cases
        without a ring force keep their own value there).
    ranking_finding : str
        In words, from the numbers: whether our ranking is the paper's, which
        alternatives reproduce it, what those alternatives do to the paper's
        other Fig 9 claims, and the score of every combination of the model
        alternatives.
    hypotheses : tuple of Fig9Hypothesis
        Every combination of the model alternatives (the other Eq 10
        coupling, the ring forces on the wheel disc), scored.

    See Also
    --------
    fig9_study : computes it.
    motocontrol.paper.fig9_plot : draws it (also :meth:`plot`).
    """

    point: object
    record_s: float | None
    rows: tuple[Fig9Row, ...]
    comparisons: tuple[Fig9Comparison, ...]
    ranking: Fig9Ranking
    ranking_alternatives: tuple[Fig9Ranking, ...] = ()
    ranking_finding: str = ""
    hypotheses: tuple[Fig9Hypothesis, ...] = ()

    def to_pandas(self):
        """The rows as a table: one row per case and speed.

        Returns
        -------
        pandas.DataFrame
            Columns ``case``, ``case_index``, ``kind``, ``speed_kmh``,
            ``frequency_hz``, ``band_hz``, ``band_rms_m_s2``, ``exposure_h``,
            ``verdict``, ``band_rms_record_m_s2``, ``exposure_record_h``,
            ``record_used_s``, ``a_w_m_s2`` (NaN where a row has no band or
            no record).
        """
        import pandas as pd

        def num(x):
            return math.nan if x is None else float(x)

        return pd.DataFrame(
            [{"case": r.label, "case_index": r.case, "kind": r.kind, "speed_kmh": r.speed_kmh,
              "frequency_hz": r.frequency_hz, "band_hz": num(r.band_hz),
              "band_rms_m_s2": num(r.band_rms),
              "exposure_h": num(None if r.exposure is None else r.exposure.exposure_h),
              "verdict": r.verdict or r.exposure_text,
              "band_rms_record_m_s2": num(r.band_rms_transient),
              "exposure_record_h": num(None if r.exposure_transient is None
                                       else r.exposure_transient.exposure_h),
              "record_used_s": num(r.record_used_s), "a_w_m_s2": float(r.a_w)}
             for r in self.rows])

    def plot(self, **kwargs):
        """The paper's Fig 9 for this study.

        Parameters
        ----------
        **kwargs
            Passed to :func:`~motocontrol.paper.fig9_plot` (``exposures_h``,
            ``transient``, ``title``, ``fig``).

        Returns
        -------
        control.ControlPlot
            One axes (``axes[0, 0]``): band RMS [m/s^2] against frequency [Hz].
        """
        from .figures import fig9_plot

        return fig9_plot(self, **kwargs)

    @property
    def ranking_reproduced_by(self) -> tuple[str, ...]:
        """The ``what`` of every alternative whose ranking is the paper's."""
        return tuple(a.what for a in self.ranking_alternatives if a.agrees)

    def row(self, case, speed_kmh: float) -> Fig9Row:
        """The row of one case at one speed.

        Parameters
        ----------
        case : int or str
            Index of the case in :func:`~motocontrol.paper.nonuniformity_cases`,
            or its label.
        speed_kmh : float
            Forward speed [km/h].

        Returns
        -------
        Fig9Row
        """
        return _find_row(self.rows, case, speed_kmh)

    def table(self) -> str:
        """Text table of verdicts.

        Returns
        -------
        str
            One line per row: case, speed, frequency, band, band RMS, a_w,
            exposure and verdict.
        """
        from .._text import text_table

        return text_table(
            ("case", "U [km/h]", "f [Hz]", "band [Hz]", "band RMS [m/s^2]", "a_w [m/s^2]",
             "exposure (RC)", "verdict"),
            [(r.label, f"{r.speed_kmh:.0f}", f"{r.frequency_hz:.2f}",
              "-" if r.band_hz is None else f"{r.band_hz:g}",
              "-" if r.band_rms is None else f"{r.band_rms:.4f}", f"{r.a_w:.4f}",
              r.exposure_text, r.verdict or "-") for r in self.rows],
            right=(1, 2, 3, 4, 5))


def _find_row(rows, case, speed_kmh):
    key = "label" if isinstance(case, str) else "case"
    for r in rows:
        if getattr(r, key) == case and r.speed_kmh == speed_kmh:
            return r
    raise ValueError(f"no Fig 9 row for case {case!r} at {speed_kmh} km/h")


def whole_period_timepts(frequency_hz: float, record_s: float, dt: float):
    """Time points from 0 spanning a whole number of periods of a frequency.

    The step is the largest value not above ``dt`` that divides the period
    ``1/frequency_hz`` exactly, and the record holds as many whole periods as
    fit in ``record_s``: N samples with N x step = k / frequency_hz. A signal
    whose lines are all integer multiples of ``frequency_hz`` then has every
    line on a bin of the N-point DFT, so the boxcar periodogram
    (:func:`~motocontrol.band_rms` with ``window="boxcar"``) gives its band
    RMS exactly, with no leakage.

    Parameters
    ----------
    frequency_hz : float
        Fundamental frequency [Hz] (e.g. the wheel spin U/(2 pi R)).
    record_s : float
        Longest record [s]; at least one period.
    dt : float
        Largest time step [s].

    Returns
    -------
    numpy.ndarray
        The N time points [s], ``arange(N) * step`` (the end point k/f is
        not included).

    Raises
    ------
    TypeError, ValueError
        If a value is not a positive finite number (the message names it
        and its unit), or ``record_s`` is shorter than one period.

    Examples
    --------
    >>> t = whole_period_timepts(6.29, 4.0, 2e-4)    # 25 periods of 795 steps
    >>> t.size, bool(t[1] - t[0] <= 2e-4)
    (19875, True)
    >>> print(f"{t.size * (t[1] - t[0]) * 6.29:.9f} periods")
    25.000000000 periods
    """
    import numpy as np

    from .._validate import positive_finite

    f = positive_finite(frequency_hz, "frequency_hz", "Hz")
    record_s = positive_finite(record_s, "record_s", "s")
    dt = positive_finite(dt, "dt", "s")
    periods = math.floor(record_s * f * (1 + 1e-12))
    if periods < 1:
        raise ValueError(f"record_s [s] = {record_s!r} is shorter than one period "
                         f"({1 / f:.4g} s) of {f:g} Hz")
    per_period = math.ceil(1.0 / (f * dt) * (1 - 1e-12))
    return np.arange(periods * per_period) * (1.0 / (f * per_period))


def record_band_rms(model, excitations, speed: float, timepts, bands, *, point="z_ddot"):
    """Band RMS at a sprung-mass point of a forced response from rest.

    The model is simulated from rest (:func:`~motocontrol.simulate`) on
    ``timepts`` and the whole record goes through the boxcar periodogram
    (:func:`~motocontrol.band_rms`, ``window="boxcar"``). With ``timepts``
    from :func:`whole_period_timepts` of a frequency whose integer multiples
    hold every line of the excitations, the steady-state part is evaluated
    exactly, so the result differs from the steady-state band RMS by the
    transient only.

    Parameters
    ----------
    model : MotorcycleModel
        The model.
    excitations : Excitation or list of Excitation
        The periodic nonuniformities.
    speed : float
        Forward speed U [m/s].
    timepts : array_like
        Evenly spaced time points from 0 [s].
    bands : OneThirdOctaveBands
        The one-third-octave bands to evaluate.
    point : str or float
        Evaluation point on the sprung mass (see
        :func:`~motocontrol.nonuniformity_comfort`).

    Returns
    -------
    BandSpectrum
        ``method`` ``"periodogram, boxcar window"``.
    """
    import numpy as np

    from .. import standards
    from ..signals import point_outputs
    from ..simulation import simulate

    names, combo = point_outputs(point, model)
    t = np.asarray(timepts, dtype=float)
    sim = simulate(model, excitations, speed, t, outputs=names)
    y = sim.outputs[0] if combo is None else combo @ sim.outputs
    return standards.band_rms(y, 1.0 / (t[1] - t[0]), bands, window="boxcar")


def _one_band(band_hz: float):
    from ..standards import third_octave_bands

    return third_octave_bands(band_hz, band_hz)


def _line_band_rms(res, band_hz: float) -> float:
    """Band RMS [m/s^2] of a NonuniformityComfort's lines in one band."""
    from ..standards import line_spectrum_band_rms

    return float(line_spectrum_band_rms(res.frequencies_hz, res.amplitudes,
                                        _one_band(band_hz)).rms[0])


def _band_exposure(rms: float, band_hz: float):
    """Reduced comfort exposure of an RMS value [m/s^2] in one band."""
    from ..standards import iso2631_1978_exposure, line_spectrum_band_rms

    one = _one_band(band_hz)
    spec = line_spectrum_band_rms(one.centre, [math.sqrt(2.0) * rms], one)
    return iso2631_1978_exposure(spec, _RC)


def _point_text(point) -> str:
    return point if isinstance(point, str) else f"x = {point:g} m"


def fig9_study(model=None, *, point="z_ddot", record_s: float | None = 4.0,
               dt: float = 2.0e-4) -> Fig9Study:
    """Reproduce Fig 9 and compare with the paper's text claims.

    Each case at each speed is evaluated in the one-third-octave band of its
    excitation frequency (the paper's method) from the exact steady state,
    against the ISO 2631:1978 reduced comfort boundary. A case whose
    excitation lies outside the standard's bands (nominal 1-80 Hz, e.g. the
    out-of-roundness of a small wheel at speed) gets no band and no verdict
    (:data:`OUTSIDE_ISO_RANGE`), and no place in the ranking. Each of
    :data:`FIG9_CLAIMS` is compared, with diagnostics for the three topics
    that could explain a difference (evaluation point, RMS method,
    transients) and the model's own sensitivities (Eq 10 coupling, ring
    force moved to the wheel disc); see :class:`Fig9Comparison`. The ranking
    claim :data:`FIG9_RANKING_CLAIM` is checked by severity (band RMS over
    the band's 24 h reduced comfort boundary, see :class:`Fig9Ranking`), for
    our evaluation and again under each alternative that can change it.

    Parameters
    ----------
    model : MotorcycleModel, optional
        Default :func:`~motocontrol.build_model` on the paper's set.
    point : str or float
        Evaluation point on the sprung mass: ``"z_ddot"`` (the paper's,
        the centre of gravity), ``"z_saddle_ddot"``, ``"z_susp_r_ddot"``,
        ``"z_susp_f_ddot"``, or a position x [m] forward of the centre of
        gravity within the wheelbase.
    record_s : float or None
        Longest forced response from rest [s] for a second, transient-
        including band RMS; it is trimmed to a whole number of front-wheel
        periods U/(2 pi R_f) (every line of the six front cases is a
        multiple of it) so that the boxcar periodogram is exact for the
        steady-state part. None skips the records.
    dt : float
        Largest time step [s] of those records; the step used divides the
        wheel period (:func:`whole_period_timepts`). It must give at least
        20 steps per period of the upper edge of every case's band
        (control.forced_response holds the input linear between samples:
        the line's error is about (omega dt)^2/12, under 1 %).

    Returns
    -------
    Fig9Study

    See Also
    --------
    Fig9Study.to_pandas, Fig9Study.plot
    motocontrol.paper.paper_study : the whole paper, Fig 9 included.
    motocontrol.nonuniformity_comfort : the steady state behind each row.

    Raises
    ------
    TypeError
        If ``model`` is not a MotorcycleModel, ``point`` is neither a name
        nor a number, ``record_s`` [s] is neither None nor a number, or
        ``dt`` [s] is not a number.
    ValueError
        If ``point`` is not on the sprung mass (see
        :func:`~motocontrol.nonuniformity_comfort`); ``dt`` [s] is not
        positive and finite, or (with records) too coarse for a band;
        ``record_s`` [s] is not positive and finite, or, trimmed to whole
        wheel periods, shorter than a band needs (four frequency bins,
        :func:`~motocontrol.band_rms`).

    Examples
    --------
    >>> from motocontrol import build_model
    >>> study = fig9_study(build_model(), record_s=None)
    >>> row = study.row(3, 50.0)           # the 2 mm eccentricity (case 3)
    >>> row.band_hz, row.exposure_text
    (6.3, '1.55 h')
    """
    import numpy as np

    from .. import standards
    from ..model import build_model, check_model
    from ..ride import nonuniformity_comfort
    from ..signals import point_outputs
    from ..units import kmh

    model = build_model() if model is None else check_model(model)
    point_outputs(point, model)  # a sprung-mass point, with a clear error otherwise
    if record_s is not None:
        if isinstance(record_s, bool) or not isinstance(record_s, numbers.Real):
            raise TypeError(f"record_s [s] must be a real number or None, got "
                            f"{type(record_s).__name__} {record_s!r}")
        if not (record_s > 0 and math.isfinite(record_s)):
            raise ValueError(f"record_s [s] must be a positive finite number or None, got "
                             f"{record_s!r}")
        record_s = float(record_s)
    dt = positive_finite(dt, "dt", "s")
    cases = nonuniformity_cases(model.params)
    bands = standards.third_octave_bands(*ISO2631_1978_RANGE_HZ)
    rows, lines = [], {}
    for ci, case in enumerate(cases):
        for v in PAPER_SPEEDS_KMH:
            res = nonuniformity_comfort(model, case.excitations, kmh(v), point=point)
            lines[ci, v] = res
            f0 = float(res.frequencies_hz[np.argmax(np.abs(res.amplitudes))])
            k = bands.find(f0)
            if k < 0:  # no band of the standard: no boundary, no verdict
                rows.append(Fig9Row(case.label, case.kind, v, f0, None, None, None, res.a_w,
                                    None, None, None, ci))
                continue
            band_hz = float(bands.nominal[k])
            rms = _line_band_rms(res, band_hz)
            rows.append(Fig9Row(case.label, case.kind, v, f0, band_hz, rms,
                                _band_exposure(rms, band_hz), res.a_w, None, None, None, ci))
    if record_s is not None:
        rows = _with_records(model, cases, rows, point, record_s, dt)
    other = build_model(model.params,
                        coupling="absolute" if model.coupling == "paper" else "paper")
    memo = {}

    def alternatives(row):
        key = (row.case, row.speed_kmh)
        if key not in memo:
            memo[key] = _alternatives(model, other, cases[row.case], row, lines[key], point)
        return memo[key]

    comparisons = []
    for claim in FIG9_CLAIMS:
        r = _find_row(rows, claim.case, claim.speed_kmh)
        comparisons.append(_compare(claim, r, alternatives(r), point))
    ranking = _ranking(rows, FIG9_RANKING_CLAIM, point)
    others = _ranking_alternatives(rows, FIG9_RANKING_CLAIM, point, alternatives)
    hypotheses = _hypotheses(model, other, cases, rows, comparisons, FIG9_RANKING_CLAIM, point)
    return Fig9Study(point, record_s, tuple(rows), tuple(comparisons), ranking, others,
                     _ranking_finding(ranking, others, comparisons, hypotheses), hypotheses)


def _with_records(model, cases, rows, point, record_s, dt):
    """The rows with the band RMS of records from rest, trimmed to whole wheel periods.

    Rows without a band (outside the standard's bands) are left as they are.
    """
    from dataclasses import replace

    from .. import standards
    from ..units import kmh

    def wheel_hz(r):
        return kmh(r.speed_kmh) / (2 * math.pi * model.params.R_f)

    banded = [r for r in rows if r.in_iso_range]
    if not banded:
        return rows
    top = max(banded, key=lambda r: _one_band(r.band_hz).upper[0])
    upper = float(_one_band(top.band_hz).upper[0])
    if dt > 1.0 / (_STEPS_PER_PERIOD * upper):
        raise ValueError(
            f"dt [s] = {dt!r} is too coarse for the {top.band_hz:g} Hz band of {top.label} at "
            f"{top.speed_kmh:g} km/h: at least {_STEPS_PER_PERIOD} steps per period of its "
            f"upper edge {upper:.4g} Hz are needed, dt <= {1 / (_STEPS_PER_PERIOD * upper):.3g} s")
    for r in banded:
        one = _one_band(r.band_hz)
        need = standards.BINS_PER_BAND / float(one.upper[0] - one.lower[0])
        f_w = wheel_hz(r)
        have = math.floor(record_s * f_w * (1 + 1e-12)) / f_w
        if have < need:
            raise ValueError(
                f"record_s [s] = {record_s!r} is too short for the {r.band_hz:g} Hz band of "
                f"{r.label} at {r.speed_kmh:g} km/h: trimmed to whole wheel periods "
                f"({1 / f_w:.4g} s) it lasts {have:.4g} s, and the band needs at least "
                f"{need:.3g} s (four frequency bins in the band); give record_s >= "
                f"{math.ceil(need * f_w) / f_w:.3g} s, or None to skip the records")
    out = []
    for r in rows:
        if not r.in_iso_range:
            out.append(r)
            continue
        t = whole_period_timepts(wheel_hz(r), record_s, dt)
        spec = record_band_rms(model, cases[r.case].excitations, kmh(r.speed_kmh), t,
                               _one_band(r.band_hz), point=point)
        out.append(replace(r, band_rms_transient=float(spec.rms[0]),
                           exposure_transient=standards.iso2631_1978_exposure(spec, _RC),
                           record_used_s=float(t.size * (t[1] - t[0]))))
    return out


def _alternatives(model, other, case, row, res, point) -> list[tuple]:
    """Every alternative evaluation of one row: (topic, what, band RMS [m/s^2], same_as_ours).

    ``res`` is the row's NonuniformityComfort at ``point`` (from the study),
    ``other`` the model with the other Eq 10 coupling. The order is that of
    :attr:`Fig9Comparison.diagnostics`. Empty for a row without a band.
    """
    import numpy as np

    from ..ride import nonuniformity_comfort
    from ..signals import SPRUNG_POINTS, point_position
    from ..units import kmh

    if not row.in_iso_range:
        return []
    U = kmh(row.speed_kmh)

    def band_rms_at(m, p):
        return _line_band_rms(nonuniformity_comfort(m, case.excitations, U, point=p),
                              row.band_hz)

    x = point_position(model, point)
    out = []
    for p in SPRUNG_POINTS:
        if p == point:
            continue
        same = ""
        if abs(point_position(model, p) - x) <= 1e-9:  # [m]: the same point of the body
            same = (f"x_saddle = {model.params.x_saddle:g} m" if "z_saddle_ddot" in (p, point)
                    else f"x = {x:g} m")
        out.append(("evaluation point", f"evaluation point {p}", band_rms_at(model, p), same))
    one = _one_band(row.band_hz)
    f = np.asarray(res.frequencies_hz)[np.abs(res.amplitudes) > 0]
    all_in = bool(np.all((f >= one.lower[0]) & (f < one.upper[0])))
    out.append(("RMS method", "overall RMS of all lines (unweighted)", float(res.rms),
                "every line lies in the band" if all_in else ""))
    out.append(("RMS method", "peak amplitude read as RMS (sqrt(2) x band RMS)",
                math.sqrt(2.0) * row.band_rms, ""))
    if row.band_rms_transient is not None:
        out.append(("transients", f"{row.record_used_s:.3g} s record from rest",
                    row.band_rms_transient, ""))
    out.append(("coupling", f'coupling="{other.coupling}"', band_rms_at(other, point), ""))
    wheel = _force_on_wheel_band_rms(model, case.excitations, U, point, row.band_hz)
    if wheel is not None:
        out.append(("force on wheel", WHEEL_DISC_ALTERNATIVE, wheel, ""))
    return out


def _force_on_wheel_band_rms(model, excitations, speed, point, band_hz):
    """Band RMS [m/s^2] if the ring forces (F_t, T_t) acted on the wheel disc instead.

    A diagnostic for the comparison with the paper (direct solve of Eq 14
    with the generalized force moved from Z_T, phi_T to Z_W, phi_W); not a
    model option. None if the excitations have no ring force.
    """
    import numpy as np

    from ..standards import line_spectrum_band_rms
    from ..excitation import collect_harmonics
    from ..signals import COORDINATES, INPUTS
    from ..signals import point_position

    omega, amp = collect_harmonics(excitations, model.params, speed)
    force_rows = [INPUTS.index(f"{n}{s}") for n in ("F_t", "T_t") for s in ("r", "f")]
    if not np.any(amp[force_rows] != 0):
        return None
    x = point_position(model, point)
    idx = {c: i for i, c in enumerate(COORDINATES)}
    f_out, a_out = [], []
    for w, col in zip(omega, amp.T):
        if w == 0:
            continue
        q = np.zeros(len(COORDINATES), complex)
        for s in ("r", "f"):
            q[idx[f"z_w{s}"]] += col[INPUTS.index(f"F_t{s}")]
            q[idx[f"phi_w{s}"]] += col[INPUTS.index(f"T_t{s}")]
        X = np.linalg.solve(-w**2 * model.M + 1j * w * model.C + model.K, q)
        a_out.append(-w**2 * (X[idx["z"]] + x * X[idx["mu"]]))
        f_out.append(w / (2 * np.pi))
    return float(line_spectrum_band_rms(np.array(f_out), np.array(a_out),
                                        _one_band(band_hz)).rms[0])


def _open_below(rng: tuple[float, float]) -> bool:
    """A claim range with no lower end within the standard's times ("under 1 h")."""
    from ..standards import ISO2631_1978_EXPOSURES_H

    return rng[0] < ISO2631_1978_EXPOSURES_H[0]


def exposure_range_text(rng: tuple[float, float]) -> str:
    """A claim's exposure range in words: ``"2.5-4 h"``, or ``"under 1 h"`` if open below.

    Parameters
    ----------
    rng : tuple of float
        (lower, upper) allowed exposure [h], as in :attr:`Fig9Claim.exposure_range_h`.

    Returns
    -------
    str
    """
    lo, hi = rng
    return f"under {hi:g} h" if _open_below(rng) else f"{lo:g}-{hi:g} h"


def _band_rms_range(band_hz: float, rng: tuple[float, float]) -> tuple[float, float]:
    """(low, high) band RMS [m/s^2] a claim's exposure range implies in a band."""
    from ..standards import iso2631_1978_boundary

    lo, hi = rng
    low = iso2631_1978_boundary(band_hz, hi, _RC)  # longest exposure, lowest level
    high = math.inf if _open_below(rng) else iso2631_1978_boundary(band_hz, lo, _RC)
    return float(low), float(high)


def _relative_to_range(rms: float, rms_range: tuple[float, float]) -> float:
    """``rms / end - 1`` against the nearest end of the range; 0 inside."""
    low, high = rms_range
    if rms < low:
        return rms / low - 1.0
    if rms > high:
        return rms / high - 1.0
    return 0.0


def _rms_distance(rms: float, rms_range: tuple[float, float]) -> float:
    """|log| distance of a band RMS from a band RMS range (0 inside, inf for no content)."""
    if not rms > 0:
        return math.inf
    low, high = rms_range
    if rms < low:
        return math.log(low / rms)
    if rms > high:
        return math.log(rms / high)
    return 0.0


def _diagnostics(row, alternatives, rms_range) -> tuple[Fig9Diagnostic, ...]:
    """The alternatives of one claim's row, each against the claim's band RMS range."""
    out = []
    for topic, what, rms, same in alternatives:
        e = _band_exposure(rms, row.band_hz)
        out.append(Fig9Diagnostic(topic, what, float(rms), e.exposure_h, e.exposure_text,
                                  _relative_to_range(rms, rms_range) == 0.0, same))
    return tuple(out)


def _compare(claim: Fig9Claim, row: Fig9Row, alternatives, point) -> Fig9Comparison:
    """One claim against its row: the range, the relative difference, the words."""
    rng = claim.exposure_range_h
    span = exposure_range_text(rng)
    if not row.in_iso_range:
        text = (f"Our excitation at {row.frequency_hz:.2f} Hz lies {OUTSIDE_ISO_RANGE}: the "
                f"standard has no boundary there, so there is no exposure to compare with the "
                f"paper's {span}.")
        summary = f"Our line ({row.frequency_hz:.1f} Hz) lies {OUTSIDE_ISO_RANGE}: no exposure."
        return Fig9Comparison(claim, None, OUTSIDE_ISO_RANGE, False, None, None, text, (),
                              None, None, None, None, "no band", (), summary)
    rms_range = _band_rms_range(row.band_hz, rng)
    rel = _relative_to_range(row.band_rms, rms_range)
    direction = "inside" if rel == 0 else ("more severe" if rel > 0 else "less severe")
    diagnostics = _diagnostics(row, alternatives, rms_range)
    counted = [d for d in diagnostics if d.topic != "transients" and not d.same_as_ours]
    into = tuple(d.what for d in counted if d.inside_range)
    ours = row.exposure_text
    if direction == "inside":
        summary = f"Inside the paper's range: {ours} ({span})."
    elif into:
        first = next(d for d in counted if d.inside_range)
        more = f" and {len(into) - 1} more" if len(into) > 1 else ""
        summary = (f"Ours: {ours}, {direction} than {span}; in range with {first.what} "
                   f"({first.exposure_text}){more}.")
    else:
        summary = f"Ours: {ours}, {direction} than {span}; no alternative brings it into range."
    tr = row.exposure_transient
    return Fig9Comparison(
        claim, row.exposure.exposure_h, row.exposure.verdict, direction == "inside",
        None if tr is None else tr.exposure_h,
        None if tr is None else _relative_to_range(row.band_rms_transient, rms_range) == 0,
        _explain(claim, row, direction, rms_range, diagnostics, point), diagnostics,
        row.band_hz, row.band_rms, rms_range, rel, direction, into, summary)


def _explain(claim: Fig9Claim, row: Fig9Row, direction: str, rms_range, diagnostics,
             point) -> str:
    """One or two sentences from the numbers: agreement or what could explain the difference."""
    span = exposure_range_text(claim.exposure_range_h)
    where = _point_text(point)
    ours = row.exposure_text
    counted = [d for d in diagnostics if d.topic != "transients" and not d.same_as_ours]
    if direction == "inside":
        text = f"Inside the paper's {span}: {ours} at {where}."
    else:
        text = f"Ours at {where} is {direction} ({ours}; paper {span})"
        inside = [d for d in counted if d.inside_range]
        if inside:
            text += ("; into the paper's range with " + ", ".join(
                f"{d.what} ({d.exposure_text})" for d in inside) + ".")
        elif counted:
            near = min(counted, key=lambda d: _rms_distance(d.band_rms, rms_range))
            topics = ", ".join(dict.fromkeys(d.topic for d in counted))
            text += (f"; none of the alternatives ({topics}) brings it into the paper's "
                     f"range (closest: {near.what}, {near.exposure_text}).")
        else:
            text += "."
    same = [d for d in diagnostics if d.same_as_ours]
    if same:
        text += (" Identical to ours by construction here, so not counted: " + ", ".join(
            f"{d.what} ({d.same_as_ours})" for d in same) + ".")
    tr = next((d for d in diagnostics if d.topic == "transients"), None)
    if tr is not None:
        change = 100.0 * (tr.band_rms / row.band_rms - 1.0)
        numbers = (f"a {tr.what} gives {tr.band_rms:.4g} m/s^2 ({tr.exposure_text}) against "
                   f"{row.band_rms:.4g} m/s^2 in steady state ({change:+.2f} %)")
        if direction == "inside":
            text += (f" With transients, {numbers}, "
                     f"{'also inside' if tr.inside_range else 'outside'} the range.")
        else:
            d_ours = _rms_distance(row.band_rms, rms_range)
            d_tr = _rms_distance(tr.band_rms, rms_range)
            could = tr.inside_range or d_tr <= 0.5 * d_ours
            text += f" Transients {'could explain' if could else 'do not explain'} it: {numbers}."
    return text


def _ranking(rows, claim: Fig9RankingClaim, point, *, what: str | None = None,
             values: dict | None = None) -> Fig9Ranking:
    """Cases at the claim's speed by severity: ours, or ``values`` (case index -> band RMS)."""
    from ..standards import ISO2631_1978_EXPOSURES_H, iso2631_1978_boundary

    at = [r for r in rows if r.speed_kmh == claim.speed_kmh and r.in_iso_range]
    outside = tuple(r.label for r in rows if r.speed_kmh == claim.speed_kmh
                    and not r.in_iso_range)
    label = {r.case: r.label for r in rows}
    rms = {r.case: r.band_rms if values is None else values[r.case] for r in at}
    exposure = {r.case: r.exposure_text if values is None else
                _band_exposure(rms[r.case], r.band_hz).exposure_text for r in at}
    longest = ISO2631_1978_EXPOSURES_H[-1]
    severity = {r.case: rms[r.case] / iso2631_1978_boundary(r.band_hz, longest, _RC)
                for r in at}
    order = tuple(sorted(severity, key=lambda k: -severity[k]))  # stable: case order
    what = f"our evaluation at {_point_text(point)}" if what is None else what
    n = len(claim.cases)
    hits = len(set(order[:n]) & set(claim.cases))
    text = (f"Most severe {n} at {claim.speed_kmh:g} km/h, {what}: "
            + ", ".join(f"{label[k]} ({exposure[k]})" for k in order[:n]))
    missed = [k for k in claim.cases if k not in order[:n]]
    if not missed:
        text += ", the paper's."
    else:
        text += "; " + "; ".join(
            f"the paper's {label[k]} lies {OUTSIDE_ISO_RANGE}" if k not in severity else
            f"the paper's {label[k]} ranks {order.index(k) + 1} of {len(order)} "
            f"({severity[k]:.2g} x the {longest:g} h boundary)" for k in missed) + "."
    return Fig9Ranking(claim, tuple(label[k] for k in order),
                       tuple(severity[k] for k in order), tuple(exposure[k] for k in order),
                       hits, hits == n, text, what, outside, order)


def _ranking_alternatives(rows, claim, point, alternatives) -> tuple[Fig9Ranking, ...]:
    """The ranking under each alternative of :data:`_RANKING_TOPICS`.

    An alternative that does not apply to a case (the ring forces of a case
    without one) leaves that case's value as it is; one identical to ours
    by construction is left out.
    """
    at = [r for r in rows if r.speed_kmh == claim.speed_kmh and r.in_iso_range]
    per_row = {r.case: {what: (rms, same) for topic, what, rms, same in alternatives(r)
                        if topic in _RANKING_TOPICS} for r in at}
    whats = list(dict.fromkeys(w for r in at for w in per_row[r.case]))
    out = []
    for what in whats:
        if all(per_row[r.case][what][1] for r in at if what in per_row[r.case]):
            continue  # the same as ours for every case
        values = {r.case: per_row[r.case].get(what, (r.band_rms, ""))[0] for r in at}
        out.append(_ranking(rows, claim, point, what=what, values=values))
    return tuple(out)


def _hypotheses(model, other, cases, rows, comparisons, claim, point) -> tuple:
    """Every combination of the model alternatives (Eq 10 coupling, ring forces on the disc).

    For each combination other than our own evaluation: the band RMS of
    every claim's case and of every case at the ranking claim's speed,
    compared as the single alternatives are.
    """
    from ..ride import nonuniformity_comfort
    from ..units import kmh

    combos = [((), model, False), ((f'coupling="{other.coupling}"',), other, False),
              ((WHEEL_DISC_ALTERNATIVE,), model, True),
              ((f'coupling="{other.coupling}"', WHEEL_DISC_ALTERNATIVE), other, True)]
    memo = {}

    def value(m, disc, r):
        key = (m.coupling, disc, r.case, r.speed_kmh)
        if key not in memo:
            ex = cases[r.case].excitations
            v = None
            if disc:
                v = _force_on_wheel_band_rms(m, ex, kmh(r.speed_kmh), point, r.band_hz)
            if v is None:  # no ring force: the move does not apply
                v = (r.band_rms if m is model else
                     _line_band_rms(nonuniformity_comfort(m, ex, kmh(r.speed_kmh), point=point),
                                    r.band_hz))
            memo[key] = float(v)
        return memo[key]

    out = []
    for changes, m, disc in combos[1:]:
        what = " and ".join(changes)
        in_range = []
        for c in comparisons:
            if c.band_rms_range is None:
                in_range.append(None)
                continue
            r = _find_row(rows, c.claim.case, c.claim.speed_kmh)
            in_range.append(_relative_to_range(value(m, disc, r), c.band_rms_range) == 0.0)
        at = [r for r in rows if r.speed_kmh == claim.speed_kmh and r.in_iso_range]
        ranking = _ranking(rows, claim, point, what=what,
                           values={r.case: value(m, disc, r) for r in at})
        out.append(Fig9Hypothesis(changes, what, tuple(in_range),
                                  sum(bool(x) for x in in_range), len(in_range), ranking))
    return tuple(out)


def _score_text(h) -> str:
    return f"{h.claims_in_range} of the {h.claims} exposure claims in range"


def _ranking_finding(ranking: Fig9Ranking, alternatives, comparisons, hypotheses=()) -> str:
    """Our ranking against the paper's, which alternatives reproduce it, and their claims."""
    claim = ranking.claim
    v = claim.speed_kmh
    paper = " and ".join(claim.top)
    if ranking.agrees:
        text = (f"At {v:g} km/h the paper names {paper} the most severe, and so does "
                f"{ranking.what}.")
    else:
        text = (f"At {v:g} km/h the paper names {paper} the most severe; {ranking.what} has "
                + " and ".join(ranking.top) + " on top.")
    repro = [a for a in alternatives if a.agrees]
    if not alternatives:
        return text
    if not repro:
        text += (" None of the alternative evaluations (" + ", ".join(
            a.what for a in alternatives) + ") gives the paper's ranking.")
    else:
        text += (" The paper's ranking is reproduced " + ("only " if len(repro) == 1 else "")
                 + "with " + "; ".join(f"{a.what} (" + ", ".join(
                     f"{lab} {ex}" for lab, ex in zip(a.top, a.exposure_text)) + ")"
                     for a in repro) + ".")
        for a in repro:
            seen = [(c, d) for c in comparisons for d in c.diagnostics if d.what == a.what]
            if seen:
                text += (f" With {a.what}, " + "; ".join(
                    f"{c.claim.label} at {c.claim.speed_kmh:g} km/h is {d.exposure_text} "
                    f"({'inside' if d.inside_range else 'outside'} the paper's "
                    f"{exposure_range_text(c.claim.exposure_range_h)})" for c, d in seen) + ".")
    if hypotheses:
        ours = sum(c.agrees for c in comparisons)
        single = [h for h in hypotheses if len(h.changes) == 1]
        best = max(hypotheses, key=lambda h: (h.claims_in_range, -len(h.changes)))
        disc = next((h for h in single if h.changes == (WHEEL_DISC_ALTERNATIVE,)), None)
        if disc is not None and disc.ranking.agrees and not ranking.agrees:
            text += (f" One after-the-fact hypothesis, not a model option, is that the "
                     f"paper's Fig 9 was computed with its imbalance and out-of-roundness "
                     f"forces on the wheel disc instead of the tire ring where its Eqs 20 "
                     f"and 27 put them (and where this model, following the paper, applies "
                     f"them): it reproduces the ranking and puts {_score_text(disc)}, "
                     f"against {ours} of {disc.claims} for our evaluation.")
        text += (" Every combination of the model alternatives (Eq 10 coupling, ring "
                 "forces on the disc): " + "; ".join(
                     f"{h.what}: {_score_text(h)}, ranking "
                     f"{'reproduced' if h.ranking.agrees else 'not reproduced'}"
                     for h in hypotheses) + ".")
        if best.claims_in_range < best.claims:
            text += (f" The most claims in range, {best.score}, come with {best.what}; no "
                     f"combination puts all {best.claims} in range.")
    return text
