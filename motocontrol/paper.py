"""The paper's reported results, as data, and its studies as functions.

Reference: "Motorcycle Analytical Modeling Including Tire-Wheel
Nonuniformities for Ride Comfort Analysis" (the paper the model comes from).
The values below are transcribed from the paper's text and tables; they are
reference data for comparisons, never inputs of the model.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["PaperMode", "TABLE_1", "TABLE_1_NOTE"]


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
