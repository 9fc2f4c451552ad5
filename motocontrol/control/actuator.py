"""Actuator realism: force and stroke limits, a first-order bandwidth, power and energy.

An :class:`Actuator` describes the device behind each actuator force of an
active loop (:func:`~motocontrol.control.close_loop` ``(..., actuator=...)``):

* ``bandwidth_hz``: a first-order lag ``u' = 2 pi f_c (u_cmd - u)`` between
  the controller's command and the force; the loop stays a linear
  :class:`control.StateSpace` (one state per actuator);
* ``force_limit``: the command is clipped to ``[-F, F]`` before the lag (so
  the force never exceeds ``F``, a first-order lag of a bounded command
  staying within its bound); the loop is then nonlinear (piecewise linear),
  simulated, not analysed in closed form;
* ``stroke_limit``: the suspension travel the device allows [m]; it is
  *reported* (the share of time and the peak beyond it, by
  :func:`actuator_power` and in the comparison), not enforced: a bump stop
  would be a stiff nonlinear spring whose parameters the model does not
  have.

:func:`actuator_power` reports the instantaneous power ``P = u defl'``, with
the package's sign convention (``u`` positive pushing sprung mass and wheel
apart, ``defl`` positive in extension): ``P > 0`` is power the actuator
delivers to the suspension, ``P < 0`` power it absorbs. A semi-active damper
has ``P <= 0`` at every instant.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from ._checks import WHEELS, ControlDesignError, pair

__all__ = ["Actuator", "ActuatorPower", "actuator_power"]


@dataclass(frozen=True)
class Actuator:
    """Force limit, stroke limit and bandwidth of the actuators of an active loop.

    Each value is one number for both wheels or a (rear, front) pair; None
    leaves that aspect ideal.

    Parameters
    ----------
    force_limit : float or (float, float), optional
        Largest force magnitude [N], positive.
    stroke_limit : float or (float, float), optional
        Largest suspension deflection magnitude ``|defl|`` [m] the device
        allows, positive (reported, not enforced).
    bandwidth_hz : float or (float, float), optional
        Corner frequency of the first-order lag [Hz], positive.

    Raises
    ------
    TypeError
        For a value that is not a real number.
    ValueError
        For a value that is not positive and finite.
    """

    force_limit: object = None
    stroke_limit: object = None
    bandwidth_hz: object = None

    def __post_init__(self):
        for name, unit in (("force_limit", "N"), ("stroke_limit", "m"), ("bandwidth_hz", "Hz")):
            v = getattr(self, name)
            if v is None:
                continue
            if isinstance(v, np.ndarray) and v.ndim == 0:
                v = v.item()  # a 0-d array is one value for both wheels
            v = pair(name, unit, v)
            if min(v) <= 0:
                raise ValueError(f"{name} [{unit}] must be positive, got {v!r}; leave it None "
                                 f"for an ideal actuator")
            object.__setattr__(self, name, v)

    @property
    def linear(self) -> bool:
        """Whether the actuator keeps a loop linear (no force limit)."""
        return self.force_limit is None

    def lag(self, command: str, force: str) -> control.StateSpace:
        """The first-order lag of one wheel's actuator, ``u' = 2 pi f_c (u_cmd - u)``.

        Parameters
        ----------
        command : str
            Input name (the command, [N]).
        force : str
            Output name (the force, [N]), ``u_r`` or ``u_f``.

        Returns
        -------
        control.StateSpace
            One state named ``<force>_actuator`` [N], unit DC gain.

        Raises
        ------
        ControlDesignError
            If the actuator has no bandwidth.
        """
        if self.bandwidth_hz is None:
            raise ControlDesignError("this actuator has no bandwidth_hz: it has no lag")
        wc = 2 * np.pi * self.bandwidth_hz[WHEELS.index(force[-1])]
        return control.ss([[-wc]], [[wc]], [[1.0]], [[0.0]], inputs=[command], outputs=[force],
                          states=[f"{force}_actuator"], name=f"actuator_{force[-1]}")


@dataclass(frozen=True)
class ActuatorPower:
    """Power, energy and stroke of the two actuators over a simulated record.

    Attributes
    ----------
    duration : float
        Record length [s].
    mean_power : tuple of float
        ``energy / duration`` (rear, front) [W]; negative: absorbed.
    peak_power : tuple of float
        Largest ``|P|`` (rear, front) [W].
    energy : tuple of float
        Net work ``integral of P dt`` (trapezoid) (rear, front) [J].
    injected_energy : tuple of float
        ``integral of max(P, 0) dt`` (rear, front) [J]: what the device
        delivers (0 for a semi-active damper).
    travel_peak : tuple of float or None
        Largest ``|defl|`` (rear, front) [m], when the response has the
        deflections.
    stroke_exceedance : tuple of float or None
        Share of the samples with ``|defl|`` beyond the stroke limit (rear,
        front) [-], when a stroke limit is given.
    """

    duration: float
    mean_power: tuple
    peak_power: tuple
    energy: tuple
    injected_energy: tuple
    travel_peak: tuple | None = None
    stroke_exceedance: tuple | None = None


def actuator_power(response, actuator: Actuator | None = None) -> ActuatorPower:
    """Actuator power ``P = u defl'``, its mean, peak and energy, over a time response.

    Parameters
    ----------
    response : control.TimeResponseData
        A closed-loop simulation
        (:func:`~motocontrol.control.simulate_closed_loop`) with the outputs
        ``u_r, u_f`` [N] and ``defl_r_dot, defl_f_dot`` [m/s] (and ``defl_r,
        defl_f`` [m] for the stroke), on an evenly spaced time grid.
    actuator : Actuator, optional
        Its ``stroke_limit`` gives :attr:`ActuatorPower.stroke_exceedance`.

    Returns
    -------
    ActuatorPower
        Per wheel (rear, front). ``P > 0``: the actuator delivers power.

    Raises
    ------
    TypeError
        If ``response`` is not a :class:`control.TimeResponseData` or
        ``actuator`` not an :class:`Actuator`.
    ValueError
        If a needed output is missing, the record has fewer than 2 samples,
        or a value is not finite.

    See Also
    --------
    motocontrol.control.simulate_closed_loop : the simulation to evaluate.
    motocontrol.control.compare_controllers : reports the mean power per row.

    Examples
    --------
    >>> import control
    >>> import numpy as np
    >>> t = np.linspace(0.0, 1.0, 1001)
    >>> y = np.vstack([100 * np.sin(2 * np.pi * t)] * 2 + [-0.1 * np.sin(2 * np.pi * t)] * 2)
    >>> res = control.TimeResponseData(t, y, None, None, output_labels=["u_r", "u_f",
    ...                                "defl_r_dot", "defl_f_dot"], issiso=False)
    >>> print(f"{actuator_power(res).mean_power[0]:.3f} W")   # -U V / 2
    -5.000 W
    """
    if not isinstance(response, control.TimeResponseData):
        raise TypeError(f"response must be a control.TimeResponseData, got "
                        f"{type(response).__name__}")
    if actuator is not None and not isinstance(actuator, Actuator):
        raise TypeError(f"actuator must be an Actuator or None, got {type(actuator).__name__}")
    names = list(response.output_labels)
    need = ["u_r", "u_f", "defl_r_dot", "defl_f_dot"]
    stroke = actuator is not None and actuator.stroke_limit is not None
    if stroke:
        need += ["defl_r", "defl_f"]
    missing = [n for n in need if n not in names]
    if missing:
        raise ValueError(f"the response lacks the output(s) {missing} needed for the actuator "
                         f"power; it has {names}")
    t = np.asarray(response.time, dtype=float)
    y = np.atleast_2d(response.outputs)

    def sig(n):
        return y[names.index(n)]

    if t.size < 2:
        raise ValueError("the response needs at least 2 time samples")
    P = np.vstack([sig("u_r") * sig("defl_r_dot"), sig("u_f") * sig("defl_f_dot")])
    if not np.all(np.isfinite(P)):
        raise ValueError("the response's actuator forces or deflection rates are not finite")
    dt = np.diff(t)
    energy = 0.5 * ((P[:, 1:] + P[:, :-1]) * dt).sum(axis=1)
    Pp = np.maximum(P, 0.0)
    injected = 0.5 * ((Pp[:, 1:] + Pp[:, :-1]) * dt).sum(axis=1)
    duration = float(t[-1] - t[0])
    travel = None
    exceed = None
    if "defl_r" in names and "defl_f" in names:
        d = np.abs(np.vstack([sig("defl_r"), sig("defl_f")]))
        travel = tuple(float(v) for v in d.max(axis=1))
        if stroke:
            lim = np.asarray(actuator.stroke_limit)[:, None]
            exceed = tuple(float(v) for v in np.mean(d > lim, axis=1))
    return ActuatorPower(duration, tuple(float(v) for v in energy / duration),
                         tuple(float(v) for v in np.abs(P).max(axis=1)),
                         tuple(float(v) for v in energy), tuple(float(v) for v in injected),
                         travel, exceed)
