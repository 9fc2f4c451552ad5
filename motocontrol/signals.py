"""Signal names shared by the model and the analyses above it.

The sprung-mass evaluation points of the comfort analysis: the centre of
gravity (``z_ddot``, the paper's point), the saddle and the two suspension
points, or any position x [m] forward of the centre of gravity within the
wheelbase (``z'' + x mu''``, rigid-body kinematics of the sprung mass).
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .model import COORDINATES, MotorcycleModel

__all__ = ["SPRUNG_POINTS", "point_outputs", "point_position"]


#: Named evaluation points on the sprung mass (vertical accelerations [m/s^2]).
SPRUNG_POINTS = ("z_ddot", "z_saddle_ddot", "z_susp_r_ddot", "z_susp_f_ddot")


def _point_error(point, model, reason: str) -> ValueError:
    where = ("" if model is None else
             f" within the wheelbase, {-model.params.b:.4g} to "
             f"{model.params.p - model.params.b:.4g} m (rear to front axle)")
    return ValueError(
        f"point {point!r} {reason}; point must be a sprung-mass vertical acceleration "
        f"[m/s^2], one of {', '.join(SPRUNG_POINTS)}, or a position x [m] forward of the "
        f"centre of gravity{where}")


def point_outputs(point, model: MotorcycleModel | None = None
                   ) -> tuple[list[str], np.ndarray | None]:
    """Outputs needed for an evaluation point on the sprung mass and the combination weights.

    ``point`` is one of :data:`SPRUNG_POINTS` or a finite position x [m]
    forward of the centre of gravity (``z'' + x mu''``); with a model, x
    must lie within its wheelbase [-b, p - b].
    """
    if isinstance(point, str):
        if point in SPRUNG_POINTS:
            return [point], None
        if model is not None and point in model.outputs.names:
            k = model.outputs.names.index(point)
            reason = (f"is the {model.outputs.descriptions[k]} [{model.outputs.units[k]}], "
                      f"not a sprung-mass acceleration")
        else:
            reason = "is not a sprung-mass acceleration output"
        raise _point_error(point, model, reason)
    if isinstance(point, bool) or not isinstance(point, numbers.Real):
        raise TypeError(f"point must be an output name (str) or a position x [m] (a real "
                        f"number), got {type(point).__name__}")
    if not math.isfinite(point):
        raise _point_error(point, model, "is not finite")
    x = float(point)
    if model is not None and not -model.params.b <= x <= model.params.p - model.params.b:
        raise _point_error(point, model, "[m] lies outside the wheelbase")
    return ["z_ddot", "mu_ddot"], np.array([1.0, x])


def point_position(model: MotorcycleModel, point) -> float:
    """Position x [m] forward of the centre of gravity of an evaluation point."""
    names, combo = point_outputs(point, model)
    if combo is not None:
        return float(combo[1])
    row = model.outputs.Ca[model.outputs.names.index(names[0])]
    return float(row[COORDINATES.index("mu")] / row[COORDINATES.index("z")])
