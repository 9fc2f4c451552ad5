"""The paper's excitation cases: the six front-tire nonuniformities (Figs 6-9) and Fig 11b.

Reference: "Motorcycle Analytical Modeling Including Tire-Wheel
Nonuniformities for Ride Comfort Analysis", sections on the sprung-mass
responses (Figs 6-8), the comfort limits (Fig 9) and the experimental tests
(Fig 11).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["NonuniformityCase", "CASE_LABELS", "nonuniformity_cases", "Fig11Case", "fig11_cases", "SAME_POSITION",
           "FORCES_IN_PHASE",
           "fig11_words"]

#: Labels of the six cases of :func:`nonuniformity_cases`, in order (the data
#: files name the cases by them; the library refers to a case by its index).
CASE_LABELS = ("m_imb 100 g", "m_imb 200 g", "z_e 1 mm", "z_e 2 mm", "a_f 1.005 R_f",
               "a_f 1.01 R_f")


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
    :data:`~motocontrol.paper.PAPER_SPEEDS_KMH`.

    Parameters
    ----------
    params : MotorcycleParameters, optional
        Gives R_f (default: the paper's set).

    Returns
    -------
    tuple of NonuniformityCase
        In the order of :data:`CASE_LABELS`; the paper's claims refer to a
        case by its index here.
    """
    from ..excitation import Eccentricity, MassImbalance, OutOfRoundness
    from ..parameters import MotorcycleParameters

    params = MotorcycleParameters.paper() if params is None else params
    R = params.R_f
    lab = CASE_LABELS
    return (
        NonuniformityCase("Fig 6", "imbalance", lab[0], (MassImbalance(0.100, "front"),)),
        NonuniformityCase("Fig 6", "imbalance", lab[1], (MassImbalance(0.200, "front"),)),
        NonuniformityCase("Fig 7", "eccentricity", lab[2], (Eccentricity(0.001, "front"),)),
        NonuniformityCase("Fig 7", "eccentricity", lab[3], (Eccentricity(0.002, "front"),)),
        NonuniformityCase("Fig 8", "out-of-roundness", lab[4],
                          (OutOfRoundness(1.005 * R, R, "front"),)),
        NonuniformityCase("Fig 8", "out-of-roundness", lab[5],
                          (OutOfRoundness(1.01 * R, R, "front"),)),
    )


#: The two readings of the paper's "in phase" in the Fig 11b study.
SAME_POSITION = "same position"
FORCES_IN_PHASE = "forces in phase"


@dataclass(frozen=True)
class Fig11Case:
    """One case of the Fig 11b study.

    Attributes
    ----------
    label : str
        Short name, e.g. ``"2 mm + 180 g, same position"``.
    excitations : tuple of Excitation
        The front-tire nonuniformities.
    reading : str or None
        Which reading of the paper's "in phase" this case is (``"same
        position"``, ``"forces in phase"``); None for the eccentricity alone.
    how : str
        What the reading does to the first-harmonic ring forces, in words
        ("" for the eccentricity alone).
    """

    label: str
    excitations: tuple
    reading: str | None
    how: str


def fig11_cases(params=None) -> tuple[Fig11Case, ...]:
    """The Fig 11b cases: front 2 mm eccentricity, alone and with 180 g imbalance.

    "In phase" is ambiguous in the paper. Two readings are given:

    * ``"2 mm + 180 g, same position"``: heavy spot and high spot at the same
      place on the tire (theta = -alpha, :func:`~motocontrol.same_position_angles`);
      their first-harmonic ring forces then oppose;
    * ``"2 mm + 180 g, forces in phase"``: the imbalance force in phase with
      the eccentricity's tread force (theta = pi with alpha = 0), so they add.

    Parameters
    ----------
    params : MotorcycleParameters, optional
        Unused (the cases do not depend on the parameters); accepted for
        symmetry with :func:`nonuniformity_cases`.

    Returns
    -------
    tuple of Fig11Case
        The eccentricity alone (``reading`` None), then the two readings.
    """
    from ..excitation import Eccentricity, MassImbalance, same_position_angles

    theta, alpha = same_position_angles(0.0)
    return (
        Fig11Case("2 mm", (Eccentricity(0.002, "front", alpha),), None, ""),
        Fig11Case("2 mm + 180 g, same position",
                  (Eccentricity(0.002, "front", alpha), MassImbalance(0.180, "front", theta)),
                  SAME_POSITION,
                  "heavy spot at the high spot (theta = -alpha): the first-harmonic ring "
                  "forces partly cancel"),
        Fig11Case("2 mm + 180 g, forces in phase",
                  (Eccentricity(0.002, "front", 0.0), MassImbalance(0.180, "front", math.pi)),
                  FORCES_IN_PHASE,
                  "imbalance force in phase with the run-out force (theta = pi, alpha = 0): "
                  "they add"),
    )


def fig11_words(cases) -> str:
    """The Fig 11b cases in words, from their excitations.

    Parameters
    ----------
    cases : sequence of Fig11Case
        As :func:`fig11_cases` returns them (an eccentricity, alone and with
        an imbalance).

    Returns
    -------
    str
        E.g. ``"front tire 2 mm eccentricity, alone and with a 180 g imbalance"``.
    """
    from ..excitation import Eccentricity, MassImbalance

    ecc = next(e for c in cases for e in c.excitations if isinstance(e, Eccentricity))
    imb = next(e for c in cases for e in c.excitations if isinstance(e, MassImbalance))
    return (f"{ecc.wheel} tire {1e3 * ecc.amplitude:g} mm eccentricity, alone and with a "
            f"{1e3 * imb.mass:g} g imbalance")
