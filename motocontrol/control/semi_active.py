"""Semi-active suspension: a clipped skyhook on a controllable damper.

A controllable damper can only dissipate: its force is ``u = -c(t) defl'``
with ``c(t)`` in ``[c_min, c_max]``, so ``u defl' <= 0`` at every instant.
The loop is nonlinear. It is a :func:`control.nlsys` (for composition, and
simulated with :func:`control.input_output_response` by
``simulate_closed_loop(..., method="nlsys")``), and it is piecewise linear:
in each region of ``(z_s', defl')`` the force is ``-c_min defl'``,
``-c_sky z_s'`` or ``-c_max defl'``, the regions bounded by the lines
``defl' = 0``, ``c_sky z_s' = c_min defl'`` and ``c_sky z_s' = c_max defl'``.
:func:`~motocontrol.control.simulate_closed_loop` (``method="auto"``) steps
it exactly between switching instants and locates each instant as the root
of the exactly propagated switching function.
"""

from __future__ import annotations

from functools import partial

import math
import numbers
from dataclasses import dataclass
from typing import Sequence

import control
import numpy as np

from ..model import MotorcycleModel
from ._checks import ControlDesignError
from ._piecewise import PiecewiseLinearLoop, SwitchedChannel
from ._checks import WHEELS
from .hooks import HOOK_INPUTS
from .actuator import Actuator
from .loop import ClosedLoop, close_loop

__all__ = ["SemiActiveDamper", "semi_active_skyhook"]


@dataclass(frozen=True)
class SemiActiveDamper:
    """Clipped-skyhook law of a controllable damper (one per wheel).

    The device is a damper with coefficient ``c(t)`` in ``[c_min, c_max]``
    acting in parallel with the model's suspension: ``u = -c(t) defl'``, so
    ``u defl' = -c defl'^2 <= 0``: it can only dissipate. ``c(t)`` follows
    the clipped skyhook rule: ``c = clip(c_sky z_s'/defl', c_min, c_max)``
    when ``z_s' defl' > 0`` (the ideal skyhook force is dissipative), else
    ``c_min``.

    Parameters
    ----------
    c_sky : float
        Sky damping of the ideal law [N s/m].
    c_min, c_max : float
        Damper range [N s/m], ``0 <= c_min <= c_max``; a negative value would
        add energy and is refused.
    """

    c_sky: float
    c_min: float
    c_max: float

    def __post_init__(self):
        for n in ("c_sky", "c_min", "c_max"):
            v = getattr(self, n)
            if isinstance(v, bool) or not isinstance(v, numbers.Real):
                raise TypeError(f"{n} [N s/m] must be a real number, got {type(v).__name__}")
            if not math.isfinite(v):
                raise ValueError(f"{n} [N s/m] must be finite, got {v!r}")
            object.__setattr__(self, n, float(v))
        if self.c_min < 0 or self.c_max < 0:
            raise ControlDesignError(
                f"a semi-active damper cannot add energy: c_min = {self.c_min!r} and c_max = "
                f"{self.c_max!r} [N s/m] must be non-negative")
        if self.c_sky < 0:
            raise ValueError(f"c_sky [N s/m] must be non-negative, got {self.c_sky!r}")
        if self.c_min > self.c_max:
            raise ValueError(f"c_min = {self.c_min!r} must not exceed c_max = {self.c_max!r} "
                             f"[N s/m]")

    def coefficient(self, zs_dot, defl_dot):
        """Damping coefficient of the clipped law.

        Parameters
        ----------
        zs_dot : float or array_like
            Sprung-mass absolute velocity at the suspension [m/s].
        defl_dot : float or array_like
            Suspension deflection rate [m/s].

        Returns
        -------
        numpy.ndarray
            ``c`` [N s/m], in ``[c_min, c_max]``.
        """
        zs_dot = np.asarray(zs_dot, dtype=float)
        defl_dot = np.asarray(defl_dot, dtype=float)
        want = zs_dot * defl_dot > 0
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(want, self.c_sky * zs_dot / np.where(defl_dot == 0, 1.0, defl_dot),
                             self.c_min)
        return np.clip(ratio, self.c_min, self.c_max)

    def force(self, zs_dot, defl_dot):
        """Actuator force ``u = -c defl'``.

        Parameters
        ----------
        zs_dot : float or array_like
            Sprung-mass absolute velocity at the suspension [m/s].
        defl_dot : float or array_like
            Suspension deflection rate [m/s].

        Returns
        -------
        numpy.ndarray
            Force [N].
        """
        return -self.coefficient(zs_dot, defl_dot) * np.asarray(defl_dot, dtype=float)

    def scalar_force(self, zs_dot: float, defl_dot: float) -> float:
        """:meth:`force` for two floats (the fast path used inside the simulation).

        Parameters
        ----------
        zs_dot : float
            Sprung-mass absolute velocity at the suspension [m/s].
        defl_dot : float
            Suspension deflection rate [m/s].

        Returns
        -------
        float
            Force [N].
        """
        if zs_dot * defl_dot > 0.0:
            c = min(max(self.c_sky * zs_dot / defl_dot, self.c_min), self.c_max)
        else:
            c = self.c_min
        return -c * defl_dot


def semi_active_skyhook(model: MotorcycleModel, c_sky: float = 2500.0, c_min: float = 100.0,
                        c_max: float = 3000.0, *, outputs: Sequence[str] | None = None,
                        name: str = "semi_active",
                        actuator: Actuator | None = None) -> ClosedLoop:
    """Clipped skyhook on a controllable damper at each wheel, as a control.nlsys loop.

    Parameters
    ----------
    model : MotorcycleModel
        The plant's model.
    c_sky : float
        Sky damping of the ideal law [N s/m].
    c_min, c_max : float
        Range of the controllable damper [N s/m], non-negative.
    outputs : sequence of str, optional
        Extra ride outputs to expose (see
        :func:`~motocontrol.control.close_loop`).
    name : str
        Loop and controller name.
    actuator : Actuator, optional
        Only its ``stroke_limit`` (reported). A lag on the damper force is
        refused: a lagged force ``u`` no longer follows ``-c defl'`` and
        would inject power (``u defl' > 0``) whenever ``defl'`` changes sign
        within the lag; a force limit is the damper's ``c_max`` already.

    Returns
    -------
    ClosedLoop
        Nonlinear (``linear=False``); ``system`` is the
        :func:`control.interconnect` of the plant and the law (a
        :func:`control.nlsys`, for composition). Simulate with
        :func:`~motocontrol.control.simulate_closed_loop`: by default its
        exact piecewise-linear route (``info["piecewise"]``), or with
        ``method="nlsys"`` by :func:`control.input_output_response`.
        ``info["law"]`` is the :class:`SemiActiveDamper`.

    Raises
    ------
    ControlDesignError
        If ``c_min`` or ``c_max`` is negative (the device would add energy),
        or the actuator has a bandwidth or a force limit.

    See Also
    --------
    motocontrol.control.skyhook : the ideal (active) law.
    motocontrol.control.compare_controllers : simulated against a simulated passive baseline.
    """
    law = SemiActiveDamper(c_sky, c_min, c_max)
    if actuator is not None:
        if not isinstance(actuator, Actuator):
            raise TypeError(f"actuator must be an Actuator or None, got "
                            f"{type(actuator).__name__}")
        if actuator.bandwidth_hz is not None or actuator.force_limit is not None:
            raise ControlDesignError(
                "a semi-active damper takes only an Actuator stroke_limit: a lag on its force "
                "would inject power (u defl' > 0) when defl' changes sign within the lag, and "
                "its force limit is c_max defl'")

    def out(t, x, u, params):
        return np.array([law.scalar_force(u[0], u[1]), law.scalar_force(u[2], u[3])])

    ctrl = control.nlsys(None, out, inputs=list(HOOK_INPUTS), outputs=["u_r", "u_f"],
                         name=name)
    loop = close_loop(model, ctrl, name=name, outputs=outputs)
    sys = loop.system
    # The same loop cut at the damper forces: the plant, whose outputs the
    # law reads (no direct feedthrough from the forces to the rates).
    plant = model.ride_state_space([o for o in sys.output_labels if o not in ("u_r", "u_f")])
    channels = tuple(SwitchedChannel("clipped_skyhook", (f"z_susp_{w}_dot", f"defl_{w}_dot"),
                                     f"u_{w}", (law.c_sky, law.c_min, law.c_max))
                     for w in WHEELS)
    fast = PiecewiseLinearLoop(plant, tuple(sys.input_labels), channels,
                               tuple(sys.output_labels))
    rebuild = partial(semi_active_skyhook, model, c_sky, c_min, c_max, outputs=outputs, name=name,
                      actuator=actuator)
    info = {"law": law, "piecewise": fast, "rebuild": rebuild}
    if actuator is not None:
        info["actuator"] = actuator
    return ClosedLoop(loop.name, sys, model, ctrl, False, info)
