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
           "nonuniformity_cases", "FIG11_SPEED_KMH", "fig11_cases"]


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
