"""What the paper prints: Table 1, the speeds, the numbers and ranges of its claims.

Reference: "Motorcycle Analytical Modeling Including Tire-Wheel
Nonuniformities for Ride Comfort Analysis" (the paper the model comes from).
The values below are transcribed from the paper's text and tables; they are
reference data for comparisons, never inputs of the model. Cases are named by
their index in :func:`~motocontrol.paper.nonuniformity_cases` (the paper's
order: imbalance 100 g, 200 g; eccentricity 1 mm, 2 mm; out-of-roundness
1.005 R_f, 1.01 R_f), never by a label.
"""

from __future__ import annotations

from dataclasses import dataclass

from .cases import CASE_LABELS

__all__ = ["PaperMode", "TABLE_1", "TABLE_1_NOTE", "PAPER_SPEEDS_KMH", "FIG11_SPEED_KMH",
           "FIG8_SECOND_HARMONIC_HZ", "FIG8_WHEEL_HOP_HZ", "FIG11_PEAK_HZ",
           "FIG11_WHEEL_AMPLITUDE_M_S2", "Fig9Claim", "FIG9_CLAIMS", "Fig9RankingClaim",
           "FIG9_RANKING_CLAIM"]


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

#: Forward speeds of the nonuniformity studies [km/h] (Figs 6-9).
PAPER_SPEEDS_KMH = (50.0, 80.0, 120.0)

#: Speed of the Fig 11 test and study [km/h].
FIG11_SPEED_KMH = 80.0

#: Fig 8 at 80 km/h: "it creates a second harmonic excitation ... (20.14 Hz)" [Hz].
FIG8_SECOND_HARMONIC_HZ = 20.14

#: Fig 8: "the first vertical frequencies of wheels (22.85 Hz and 23.28 Hz)" [Hz]
#: (rear, front; Table 1, modes 5 and 6).
FIG8_WHEEL_HOP_HZ = (22.85, 23.28)

#: Fig 11: "a peak in 10 Hz" of the front suspension and front wheel [Hz].
FIG11_PEAK_HZ = 10.0

#: Fig 11b: with the 180 g imbalance "the amplitude of the front wheel reaches
#: almost 8 m/s^2" [m/s^2].
FIG11_WHEEL_AMPLITUDE_M_S2 = 8.0


@dataclass(frozen=True)
class Fig9Claim:
    """A statement of the paper about Fig 9, as a range of allowed exposure.

    Attributes
    ----------
    case : int
        Index of the case in :func:`~motocontrol.paper.nonuniformity_cases`.
    speed_kmh : float
    text : str
        The paper's words.
    exposure_range_h : tuple of float
        Allowed exposure under the reduced comfort boundary [h] that the
        statement implies (lower, upper).
    """

    case: int
    speed_kmh: float
    text: str
    exposure_range_h: tuple[float, float]

    @property
    def label(self) -> str:
        """The case's label (see :func:`~motocontrol.paper.nonuniformity_cases`)."""
        return CASE_LABELS[self.case]


#: The paper's text claims about Fig 9 ("Comfort Limits Analysis").
FIG9_CLAIMS = (
    Fig9Claim(3, 50.0, "For 50 km/h, the front tire with an eccentricity of 2 mm is "
              "between the 2.5 and 4 hour boundary comfort limit", (2.5, 4.0)),
    Fig9Claim(3, 80.0, "For 80 km/h, the 2 mm eccentricity and the tire out-of-roundness "
              "... a_f of 354.8 mm have the highest levels of discomfort (between 2.5 and 4 hours "
              "of exposure time)", (2.5, 4.0)),
    Fig9Claim(5, 80.0, "For 80 km/h, the 2 mm eccentricity and the tire "
              "out-of-roundness ... a_f of 354.8 mm have the highest levels of discomfort "
              "(between 2.5 and 4 hours of exposure time)", (2.5, 4.0)),
    Fig9Claim(1, 120.0, "For 120 km/h, 200 g of mass imbalance has a significant "
              "level of vibration, which becomes uncomfortable for a ride of 1 hour", (0.0, 1.0)),
)


@dataclass(frozen=True)
class Fig9RankingClaim:
    """The paper's statement about which Fig 9 cases are the most severe at one speed.

    Attributes
    ----------
    speed_kmh : float
    text : str
        The paper's words.
    cases : tuple of int
        Indices (see :func:`~motocontrol.paper.nonuniformity_cases`) of the
        cases it names as the most severe.
    """

    speed_kmh: float
    text: str
    cases: tuple[int, ...]

    @property
    def top(self) -> tuple[str, ...]:
        """The labels of the cases it names."""
        return tuple(CASE_LABELS[k] for k in self.cases)


#: The paper's ranking claim about Fig 9: at 80 km/h the 2 mm eccentricity and
#: the out-of-roundness a_f = 354.8 mm (1.01 R_f) are the worst cases.
FIG9_RANKING_CLAIM = Fig9RankingClaim(
    80.0, "For 80 km/h, the 2 mm eccentricity and the tire out-of-roundness nonuniformity with "
    "a semimajor axis a_f of 354.8 mm have the highest levels of discomfort", (3, 5))
