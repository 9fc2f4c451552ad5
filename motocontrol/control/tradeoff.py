"""The LQR's comfort against travel and road holding, over its comfort weight."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import control
import numpy as np

from ..model import MotorcycleModel, check_model
from ..ride import road_response
from ..units import kmh
from ._checks import ControlDesignError, gain
from .loop import ClosedLoop, close_loop, passive_loop
from .optimal import lqr_design

__all__ = ["LQRTradeoff", "lqr_tradeoff"]

_COLUMNS = ("a_w_m_s2", "travel_rms_r_m", "travel_rms_f_m", "tire_load_rms_r_pct",
            "tire_load_rms_f_pct", "force_rms_r_n", "force_rms_f_n")


def _figures(loop: ClosedLoop, road_class: str, speed: float, loads) -> dict:
    """a_w, travel, tire load [% static] and force RMS of a loop on a random road."""
    a_w = road_response(loop, road_class, speed, ["z_saddle_ddot"], weighting="Wk").rms[0]
    r = road_response(loop, road_class, speed,
                      ["defl_r", "defl_f", "F_tire_r", "F_tire_f", "u_r", "u_f"]).rms
    vals = [a_w, r[0], r[1], 100 * r[2] / loads[0], 100 * r[3] / loads[1], r[4], r[5]]
    return {k: float(v) for k, v in zip(_COLUMNS, vals)}


@dataclass(frozen=True)
class LQRTradeoff:
    """LQR designs over a comfort weight on one random road, and the passive bike.

    Attributes
    ----------
    frame : pandas.DataFrame
        One row per comfort weight, in the order given: ``comfort_weight``
        [-], ``a_w_m_s2`` (Wk-weighted saddle RMS), ``travel_rms_r_m``,
        ``travel_rms_f_m``, ``tire_load_rms_r_pct``, ``tire_load_rms_f_pct``
        (dynamic tire load RMS, percent of the static load),
        ``force_rms_r_n``, ``force_rms_f_n``.
    passive : dict
        The same figures for the passive suspension.
    road_class : str
        ISO 8608 class.
    speed : float
        Forward speed [m/s].
    """

    frame: object
    passive: dict
    road_class: str
    speed: float

    def to_pandas(self):
        """The designs' figures.

        Returns
        -------
        pandas.DataFrame
            A copy of :attr:`frame`.
        """
        return self.frame.copy()

    def plot(self, figsize: tuple[float, float] = (10.0, 4.0)) -> control.ControlPlot:
        """Comfort against travel and against tire load, one point per weight.

        Parameters
        ----------
        figsize : (float, float)
            Figure size [in].

        Returns
        -------
        control.ControlPlot
            ``axes`` of shape (1, 2): a_w against the larger RMS travel of
            r/f [mm], and against the larger RMS tire load of r/f [% of
            static]; ``lines`` of the same shape, each the list [designs'
            line, passive marker]; the weights annotated.
        """
        import matplotlib.pyplot as plt

        from .._figures import freeze_layout

        df = self.frame
        fig, axs = plt.subplots(1, 2, figsize=figsize, sharey=True, squeeze=False)
        lines = np.empty(axs.shape, dtype=object)
        travel = 1e3 * np.maximum(df.travel_rms_r_m, df.travel_rms_f_m)
        tire = np.maximum(df.tire_load_rms_r_pct, df.tire_load_rms_f_pct)
        p = self.passive
        px = (1e3 * max(p["travel_rms_r_m"], p["travel_rms_f_m"]),
              max(p["tire_load_rms_r_pct"], p["tire_load_rms_f_pct"]))
        for j, (x, label) in enumerate(((travel, "RMS suspension travel, larger of r/f [mm]"),
                                        (tire, "RMS dynamic tire load, larger of r/f [% static]"))):
            ax = axs[0, j]
            ln = ax.plot(x, df.a_w_m_s2, "o-", label="LQR")[0]
            pm = ax.plot([px[j]], [p["a_w_m_s2"]], "ks", label="passive")[0]
            for xi, yi, w in zip(x, df.a_w_m_s2, df.comfort_weight):
                ax.annotate(f"{w:g}", (xi, yi), xytext=(4, 4), textcoords="offset points",
                            fontsize=8)
            lines[0, j] = [ln, pm]
            ax.set_xlabel(label)
            ax.grid(True, alpha=0.3)
        axs[0, 0].set_ylabel("Wk-weighted saddle a_w [m/s^2]")
        legend = axs[0, 0].legend(fontsize="small")
        fig.suptitle(f"LQR comfort weight trade-off: ISO 8608 class {self.road_class}, "
                     f"{self.speed * 3.6:.0f} km/h")
        fig.tight_layout()
        freeze_layout(fig)  # no placeholder engine left: savefig then draws once
        return control.ControlPlot(lines, axs, fig, legend=legend)


def lqr_tradeoff(model: MotorcycleModel, comfort_weights: Sequence[float] = (0.1, 0.3, 1, 3, 10),
                 *, road_class: str = "C", speed: float = kmh(80.0), **lqr_options
                 ) -> LQRTradeoff:
    """LQR designs over the comfort weight, each evaluated on one ISO 8608 road.

    For each weight :func:`lqr_design` (the other weights from
    ``lqr_options``) is joined to the model and its random-road response
    computed in closed form (:func:`motocontrol.road_response`, the exact
    wheelbase delay): Wk-weighted saddle ``a_w``, RMS travel, dynamic tire
    load and actuator force. More comfort weight buys a lower ``a_w`` with
    more travel, tire load or force.

    Parameters
    ----------
    model : MotorcycleModel
        Zero tread damping.
    comfort_weights : sequence of float
        Comfort weights [-], non-negative, at least one.
    road_class : str
        ISO 8608 class.
    speed : float
        Forward speed [m/s], positive.
    **lqr_options
        Other arguments of :func:`lqr_design` (``travel_weight``,
        ``force_weight`` ...; not ``comfort_weight``).

    Returns
    -------
    LQRTradeoff
        The figures per weight and the passive ones; ``plot()`` draws them.

    Raises
    ------
    ValueError
        For no weight, a bad weight, speed or option.
    ControlDesignError
        If a design fails.

    See Also
    --------
    lqr_design : each design.
    motocontrol.control.compare_controllers : several loops on several conditions.
    """
    model = check_model(model)
    ws = [gain("comfort_weights", "-", w) for w in np.atleast_1d(comfort_weights).tolist()]
    if not ws:
        raise ValueError("comfort_weights [-] must hold at least one weight")
    if "comfort_weight" in lqr_options:
        raise ValueError("pass the comfort weights as comfort_weights, not comfort_weight")
    U = gain("speed", "m/s", speed)
    if U == 0:
        raise ValueError("speed [m/s] must be positive")
    import pandas as pd

    P = model.params
    loads = (P.static_load_r, P.static_load_f)
    rows = []
    for w in ws:
        try:
            design = lqr_design(model, comfort_weight=w, **lqr_options)
        except TypeError as exc:
            raise ValueError(f"unknown lqr_design option: {exc}") from None
        loop = close_loop(model, design.controller, name="lqr_tradeoff")
        rows.append({"comfort_weight": w, **_figures(loop, road_class, U, loads)})
    frame = pd.DataFrame(rows, columns=["comfort_weight", *_COLUMNS])
    if not np.all(np.isfinite(frame[list(_COLUMNS)].to_numpy())):
        raise ControlDesignError("a trade-off design gave a non-finite figure")
    return LQRTradeoff(frame, _figures(passive_loop(model), road_class, U, loads),
                       road_class, U)
