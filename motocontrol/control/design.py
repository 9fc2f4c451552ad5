"""Suspension control: skyhook, groundhook, hybrid, semi-active, LQR and H-infinity.

Every controller is a python-control system whose inputs and outputs are
*signal names of the plant* (``z_susp_r_dot``, ``defl_f``, ``u_r`` ...), so
:func:`close_loop` joins it to the model with :func:`control.interconnect`;
the closed loop keeps the plant's input and output names and exposes the
actuator forces ``u_r``, ``u_f`` as outputs. The plant is the model's exact
ride subsystem (:meth:`~motocontrol.MotorcycleModel.ride_state_space`: the
torsional blocks, which no actuator or road reaches, are left out; with the
paper's zero tire damping they are undamped and would make every closed
loop only marginally stable).

Sign conventions: the actuator force ``u`` acts between the sprung mass and
the wheel, positive pushing them apart, along the suspension deflection
``defl`` (positive in extension). The unsprung (wheel-side) velocity at a
suspension is ``z_susp_dot - defl_dot``.

* :func:`hybrid_hook` (:func:`skyhook`, :func:`groundhook`): ideal linear
  dampers to the sky / to the ground, ``u = -c [alpha z_s' - (1 - alpha) z_u']``.
* :func:`semi_active_skyhook`: clipped skyhook on a controllable damper, a
  :func:`control.nlsys` that can only dissipate (``u defl' <= 0``), simulated
  with :func:`control.input_output_response` (:func:`simulate_closed_loop`).
* :func:`lqr_design`: full-state LQR (:func:`control.lqr`) on the ride
  states, taken relative to the road, plus an ISO 2631-1 Wk filter on the
  saddle acceleration, with weights on weighted comfort, suspension travel,
  dynamic tire load and actuator force.
* :func:`hinf_design`: output-feedback H-infinity (:func:`control.hinfsyn`,
  slycot) from suspension deflections and sprung-mass accelerations at the
  suspensions, with a Wk-weighted comfort objective; the delivered
  controller is the sub-optimal central one (the optimal one is
  near-singular).
* :func:`compare_controllers`: passive vs closed loops on comfort, travel,
  road holding (with the share of time a tire would lift off) and force.

Designs that do not stabilize the loop raise :class:`ControlDesignError`;
linear controllers in any LTI form are checked.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import control
import numpy as np

from .. import standards
from ..model import MotorcycleModel, check_model as _check_model

__all__ = [
    "ControlDesignError",
    "ClosedLoop",
    "PERFORMANCE_OUTPUTS",
    "hybrid_hook",
    "skyhook",
    "groundhook",
    "close_loop",
    "passive_loop",
    "SemiActiveDamper",
    "semi_active_skyhook",
    "simulate_closed_loop",
    "LQRDesign",
    "lqr_design",
    "HinfDesign",
    "hinf_design",
    "HINF_MEASUREMENTS",
    "loop_steady_state",
    "ComparisonRow",
    "Comparison",
    "compare_controllers",
]

#: Outputs every closed loop exposes for the comparison studies.
PERFORMANCE_OUTPUTS = ("z_saddle_ddot", "z_ddot", "mu_ddot", "z_susp_r_ddot", "z_susp_f_ddot",
                       "defl_r", "defl_f", "defl_r_dot", "defl_f_dot", "z_wr_ddot", "z_wf_ddot")

_WHEELS = ("r", "f")


class ControlDesignError(ValueError):
    """A controller that does not stabilize the loop, or an impossible request."""


def _gain(name: str, unit: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} [{unit}] must be a real number, got {type(value).__name__}")
    value = float(value)
    if not math.isfinite(value) or value < 0:
        raise ValueError(f"{name} [{unit}] must be non-negative and finite, got {value!r}")
    return value


def _pair(name: str, unit: str, value) -> tuple[float, float]:
    """A value per wheel: a scalar for both, or (rear, front)."""
    if isinstance(value, (tuple, list, np.ndarray)):
        if len(value) != 2:
            raise ValueError(f"{name} [{unit}] must be a number or a (rear, front) pair")
        return _gain(f"{name} (rear)", unit, value[0]), _gain(f"{name} (front)", unit, value[1])
    v = _gain(name, unit, value)
    return v, v


# ----------------------------------------------------------------- sky/ground
def hybrid_hook(c, alpha: float, *, name: str = "hybrid") -> control.StateSpace:
    """Ideal hybrid sky/groundhook: ``u = -c [alpha z_s' - (1 - alpha) z_u']`` per wheel.

    ``z_s'`` is the sprung-mass absolute vertical velocity at the suspension
    (``z_susp_r_dot``), ``z_u' = z_s' - defl'`` the wheel side's. ``alpha = 1``
    is the skyhook (a damper from the sprung mass to an inertial "sky"),
    ``alpha = 0`` the groundhook (from the wheel to the ground).

    Parameters
    ----------
    c : float or (float, float)
        Damping coefficient [N s/m], >= 0, one for both wheels or (rear, front).
    alpha : float
        Blend in [0, 1].
    name : str
        System name.

    Returns
    -------
    control.StateSpace
        Static gain with inputs ``z_susp_r_dot, defl_r_dot, z_susp_f_dot,
        defl_f_dot`` [m/s] and outputs ``u_r, u_f`` [N].
    """
    cr, cf = _pair("c", "N s/m", c)
    if isinstance(alpha, bool) or not isinstance(alpha, numbers.Real) or not 0 <= alpha <= 1:
        raise ValueError(f"alpha [-] must be a number in [0, 1], got {alpha!r}")
    D = np.zeros((2, 4))
    for k, cc in enumerate((cr, cf)):
        # u = -c alpha zs' + c (1 - alpha)(zs' - defl')
        D[k, 2 * k] = -cc * alpha + cc * (1 - alpha)
        D[k, 2 * k + 1] = -cc * (1 - alpha)
    return control.ss([], [], [], D, inputs=["z_susp_r_dot", "defl_r_dot", "z_susp_f_dot",
                                            "defl_f_dot"], outputs=["u_r", "u_f"], name=name)


def skyhook(c_sky, *, name: str = "skyhook") -> control.StateSpace:
    """Ideal skyhook ``u = -c_sky z_s'`` per wheel (:func:`hybrid_hook` with alpha = 1).

    Parameters
    ----------
    c_sky : float or (float, float)
        Sky damping [N s/m], >= 0.
    """
    return hybrid_hook(c_sky, 1.0, name=name)


def groundhook(c_ground, *, name: str = "groundhook") -> control.StateSpace:
    """Ideal groundhook ``u = c_ground z_u'`` per wheel (:func:`hybrid_hook` with alpha = 0).

    Parameters
    ----------
    c_ground : float or (float, float)
        Ground damping [N s/m], >= 0.
    """
    return hybrid_hook(c_ground, 0.0, name=name)


# ------------------------------------------------------------- closed loops
@dataclass(frozen=True)
class ClosedLoop:
    """A closed loop of the model with a controller.

    Attributes
    ----------
    name : str
    system : control.InputOutputSystem
        The closed loop (a :class:`control.StateSpace` when linear). Inputs:
        the plant's inputs the controller does not drive (``zg_r, zg_f, e_r,
        e_f, F_tr, F_tf``, and an actuator input the controller leaves free);
        outputs: the plant outputs and the controller's ``u_r``/``u_f``.
    model : MotorcycleModel
        The model the plant comes from (gives the wheelbase).
    controller : control.InputOutputSystem or None
    linear : bool
    info : dict
        Design data (gains, gamma, weights).
    """

    name: str
    system: object
    model: MotorcycleModel
    controller: object
    linear: bool
    info: Mapping = field(default_factory=dict)

    def poles(self) -> np.ndarray:
        """Closed-loop poles [1/s] (linear loops)."""
        if not self.linear:
            raise ControlDesignError(f"{self.name} is nonlinear: it has no poles")
        return np.linalg.eigvals(self.system.A)

    def ride_system(self):
        """``(system, params)``: the linear loop and the plant's parameters.

        The protocol of :func:`motocontrol.frequency.ride_system`, through
        which the ride analyses take a closed loop.

        Raises
        ------
        ValueError
            If the loop is nonlinear: it has no closed-form response.
        """
        if not self.linear:
            raise ValueError(f"closed loop {self.name!r} is nonlinear: its response has no "
                             f"closed form; simulate it instead")
        return self.system, self.model.params


def _plant(model: MotorcycleModel, outputs=(), reads=()) -> control.StateSpace:
    """Ride subsystem with the performance outputs, extra outputs and the controller's reads."""
    outs = list(PERFORMANCE_OUTPUTS)
    if "F_tire_r" not in model.improper_outputs:
        outs += ["F_tire_r", "F_tire_f"]
    for o in list(outputs or ()) + [r for r in reads if r in model.outputs.names]:
        if o not in outs:
            outs.append(o)
    return model.ride_state_space(outs)


def _check_stable(name: str, poles: np.ndarray) -> None:
    bad = poles[poles.real >= -1e-9 * np.maximum(1.0, np.abs(poles))]
    if bad.size:
        raise ControlDesignError(
            f"the {name} design does not stabilize the loop: closed-loop pole(s) "
            f"{', '.join(f'{p:.4g}' for p in bad[:6])} [1/s] have non-negative real part")


def close_loop(model: MotorcycleModel, controller, *, name: str | None = None,
               outputs: Sequence[str] | None = None, check: bool = True) -> ClosedLoop:
    """Join a controller to the model's ride subsystem by signal names.

    Parameters
    ----------
    model : MotorcycleModel
    controller : control.InputOutputSystem
        Inputs: plant output names; outputs: ``u_r`` and/or ``u_f``.
    name : str, optional
        Closed-loop name (default the controller's).
    outputs : sequence of str, optional
        Extra plant outputs to expose (ride outputs only).
    check : bool
        Raise :class:`ControlDesignError` if a linear loop is not
        asymptotically stable, or a nonlinear one is not at rest (its
        linearization about zero state and input).

    Returns
    -------
    ClosedLoop

    Raises
    ------
    ValueError
        If the controller names a signal the plant does not have, or drives
        an input other than ``u_r``, ``u_f``.
    """
    model = _check_model(model)
    if not isinstance(controller, control.InputOutputSystem):
        raise TypeError(f"controller must be a python-control system, got "
                        f"{type(controller).__name__}")
    if isinstance(controller, control.LTI) and not isinstance(controller, control.StateSpace):
        # e.g. a TransferFunction: realize it (names kept) so it is checked as linear
        controller = control.ss(controller, name=controller.name)
    plant = _plant(model, outputs, controller.input_labels)
    name = name or controller.name
    unknown = [s for s in controller.input_labels if s not in plant.output_labels]
    if unknown:
        raise ValueError(
            f"controller {controller.name!r} reads signal(s) {unknown} that the plant does not "
            f"have; plant outputs are: {', '.join(plant.output_labels)}")
    drives = [s for s in controller.output_labels if s not in ("u_r", "u_f")]
    if drives:
        raise ValueError(f"controller {controller.name!r} outputs {drives}; a suspension "
                         f"controller may only drive the actuator inputs u_r, u_f")
    exo = [u for u in plant.input_labels if u not in controller.output_labels]
    outs = plant.output_labels + list(controller.output_labels)
    linear = isinstance(controller, control.StateSpace)
    sys = control.interconnect([plant, controller], inputs=exo, outputs=outs,
                               name=name, check_unused=False)
    if linear:
        sys = control.ss(sys)  # a plain StateSpace keeps the signal names
        if check:
            _check_stable(name, np.linalg.eigvals(sys.A))
    elif check:
        # A nonlinear controller: its loop must at least be stable at rest
        # (the linearization about zero state and input).
        lin = control.linearize(sys, np.zeros(sys.nstates), np.zeros(sys.ninputs))
        _check_stable(f"{name} (linearized at rest)", np.linalg.eigvals(lin.A))
    return ClosedLoop(name, sys, model, controller, linear)


def passive_loop(model: MotorcycleModel) -> ClosedLoop:
    """The passive suspension as a :class:`ClosedLoop` (actuators held at zero)."""
    zero = control.ss([], [], [], np.zeros((2, 1)), inputs=["z_ddot"], outputs=["u_r", "u_f"],
                      name="passive")
    return close_loop(model, zero, name="passive")


# -------------------------------------------------------------- semi-active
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
        """Damping coefficient c [N s/m] for sprung velocity and deflection rate [m/s]."""
        zs_dot = np.asarray(zs_dot, dtype=float)
        defl_dot = np.asarray(defl_dot, dtype=float)
        want = zs_dot * defl_dot > 0
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(want, self.c_sky * zs_dot / np.where(defl_dot == 0, 1.0, defl_dot),
                             self.c_min)
        return np.clip(ratio, self.c_min, self.c_max)

    def force(self, zs_dot, defl_dot):
        """Actuator force u = -c defl' [N]."""
        return -self.coefficient(zs_dot, defl_dot) * np.asarray(defl_dot, dtype=float)

    def scalar_force(self, zs_dot: float, defl_dot: float) -> float:
        """:meth:`force` for two floats (the fast path used inside the simulation)."""
        if zs_dot * defl_dot > 0.0:
            c = min(max(self.c_sky * zs_dot / defl_dot, self.c_min), self.c_max)
        else:
            c = self.c_min
        return -c * defl_dot


def semi_active_skyhook(model: MotorcycleModel, c_sky: float = 2500.0, c_min: float = 100.0,
                        c_max: float = 3000.0, *, outputs: Sequence[str] | None = None,
                        name: str = "semi_active") -> ClosedLoop:
    """Clipped skyhook on a controllable damper at each wheel, as a control.nlsys loop.

    Parameters
    ----------
    model : MotorcycleModel
    c_sky : float
        Sky damping of the ideal law [N s/m].
    c_min, c_max : float
        Range of the controllable damper [N s/m], non-negative.
    outputs : sequence of str, optional
        Extra ride outputs to expose (see :func:`close_loop`).
    name : str

    Returns
    -------
    ClosedLoop
        Nonlinear (``linear=False``); simulate with :func:`simulate_closed_loop`.
    """
    law = SemiActiveDamper(c_sky, c_min, c_max)

    def out(t, x, u, params):
        return np.array([law.scalar_force(u[0], u[1]), law.scalar_force(u[2], u[3])])

    ctrl = control.nlsys(None, out, inputs=["z_susp_r_dot", "defl_r_dot", "z_susp_f_dot",
                                            "defl_f_dot"], outputs=["u_r", "u_f"],
                         name=name)
    loop = close_loop(model, ctrl, name=name, outputs=outputs)
    return ClosedLoop(loop.name, loop.system, model, ctrl, False, {"law": law})


def simulate_closed_loop(loop: ClosedLoop, excitations, speed: float, timepts, *,
                         outputs: Sequence[str] | None = None) -> control.TimeResponseData:
    """Time response of a closed loop (linear or not) to excitations.

    Linear loops use :func:`control.forced_response`; nonlinear ones
    :func:`control.input_output_response` (solve_ivp, output at ``timepts``).

    Parameters
    ----------
    loop : ClosedLoop
    excitations : Excitation or list
    speed : float
        [m/s].
    timepts : array_like
        Evenly spaced time points [s].
    outputs : sequence of str, optional
        Output names to keep (default all).

    Returns
    -------
    control.TimeResponseData
    """
    from ..excitation import input_signals

    sys = loop.system
    sig = input_signals(excitations, loop.model.params, speed, timepts)
    u = sig.matrix(sys.input_labels)
    if loop.linear:
        res = control.forced_response(sys, sig.time, u)
    else:
        # explicit RK45; the step is bounded by the sample spacing so that no
        # input sample is skipped (the ring modes near 100 Hz set the stiffness)
        step = float(sig.time[1] - sig.time[0])
        res = control.input_output_response(
            sys, sig.time, u, solve_ivp_kwargs={"method": "RK45", "max_step": step,
                                                "rtol": 1e-4, "atol": 1e-7})
    y = np.atleast_2d(res.outputs)
    names = list(sys.output_labels)
    if outputs is not None:
        missing = [o for o in outputs if o not in names]
        if missing:
            raise ValueError(f"unknown output name(s) {missing}; the loop has {names}")
        idx = [names.index(o) for o in outputs]
        y, names = y[idx], list(outputs)
    return control.TimeResponseData(sig.time, y, None, u, output_labels=names,
                                    input_labels=list(sys.input_labels), issiso=False,
                                    squeeze=False, sysname=loop.name)


# --------------------------------------------------------------------- LQR
def _ride_coordinates(model: MotorcycleModel) -> list[str]:
    """The ride subsystem's coordinates (its position states), in state order."""
    plant = model.ride_state_space([])
    return [s for s in plant.state_labels if not s.endswith("_dot")]


@dataclass(frozen=True)
class LQRDesign:
    """An LQR suspension design.

    Attributes
    ----------
    controller : control.StateSpace
        Inputs: the 12 ride state signals (coordinates and rates, read from
        the plant outputs of the same names) and the tire forces
        ``F_tire_r``, ``F_tire_f``; states: the comfort filter's, driven by
        the saddle acceleration of the model's output equation; outputs
        ``u_r, u_f``.
    K : numpy.ndarray
        State-feedback gain on [ride states relative to the road; filter
        states] (2 x (12 + filter order)).
    design_model : control.StateSpace
        The model the gain is designed on: the ride subsystem in series
        with the comfort filter (:func:`control.interconnect`), inputs
        ``u_r, u_f``, outputs the weighted saddle acceleration, the
        deflections and the tire forces.
    weights : dict
        The weights used (dimensionless multipliers of the normalized terms).
    scales : dict
        Normalizations: travel [m], tire load [N], force [N].
    closed_loop_poles : numpy.ndarray
        Eigenvalues of the design model under ``u = -K x`` [1/s]; the
        implemented loop has exactly these poles.
    """

    controller: control.StateSpace
    K: np.ndarray
    design_model: control.StateSpace
    weights: Mapping
    scales: Mapping
    closed_loop_poles: np.ndarray


def lqr_design(model: MotorcycleModel, *, comfort_weight: float = 1.0,
               travel_weight: float = 1.0, tire_weight: float = 1.0,
               force_weight: float = 1.0, weighting: str = "Wk",
               travel_scale: float = 0.02, force_scale: float = 1000.0,
               name: str = "lqr") -> LQRDesign:
    """Full-state LQR with a frequency-weighted comfort objective.

    Minimizes the expected value of
    ``q_a a_w^2 + q_d (defl_r^2 + defl_f^2)/d0^2 + q_t (F_tire_r^2/N_r^2 +
    F_tire_f^2/N_f^2) + r (u_r^2 + u_f^2)/u0^2`` with ``a_w`` the saddle
    acceleration through the ISO 2631-1 weighting [m/s^2], ``N_i`` the static
    tire loads, ``d0 = travel_scale``, ``u0 = force_scale``.

    The design model is the model's ride subsystem in series with the
    weighting filter (:func:`control.interconnect`); :func:`control.lqr`
    gives ``u = -K x``. The state is taken *relative to the road*: the
    positions minus their static response to the road heights under the
    tires, ``q - T (zg + e)`` with ``T`` the ride subsystem's DC gain. Every
    penalized output is translation-invariant, so the cost is exactly that
    of the relative state, whose disturbance is the road *velocity* (white
    noise for the ISO 8608 ``n^-2`` road): no road model and no shaping
    states are needed, and a constant road height leaves the suspension at
    its static position with zero actuator force, as the passive suspension
    does. The rates stay absolute (that is what the optimum for a white
    road velocity feeds back): like an ideal skyhook, the loop holds a
    steady force on a steady climb (constant vertical speed), and like any
    state regulator it holds a steady force against a static load on the
    wheels (e.g. the mean ring force of an out-of-round tire); on a vehicle
    the absolute velocities would come from high-pass filtered
    accelerometers, which removes the climb force. The controller reads
    the ride coordinates and rates and the tire forces (the road height under
    each tire follows from the model's own tire-force output equation) and
    runs its copy of the weighting filter on the saddle acceleration of the
    model's output equation.
    Full-state feedback: on a vehicle the coordinates would come from an
    estimator; :func:`hinf_design` uses measurable signals only.

    Parameters
    ----------
    model : MotorcycleModel
        Needs zero tread damping (the tire forces must be proper outputs).
    comfort_weight, travel_weight, tire_weight, force_weight : float
        Non-negative multipliers; ``force_weight`` must be positive.
    weighting : {"Wk", "Wd"}
    travel_scale : float
        Suspension travel normalization [m].
    force_scale : float
        Actuator force normalization [N].
    name : str

    Returns
    -------
    LQRDesign

    Raises
    ------
    ControlDesignError
        If the Riccati equation has no stabilizing solution or the tread
        damping is nonzero.

    Notes
    -----
    With the default weights on an ISO 8608 class C road at 80 km/h the
    design lowers the Wk-weighted saddle ``a_w`` to less than 0.7 times the
    passive value while keeping the RMS suspension travel at each wheel
    within 1.10 times the passive one (the bound the tests check).
    """
    model = _check_model(model)
    qa = _gain("comfort_weight", "-", comfort_weight)
    qd = _gain("travel_weight", "-", travel_weight)
    qt = _gain("tire_weight", "-", tire_weight)
    r = _gain("force_weight", "-", force_weight)
    if r == 0:
        raise ValueError("force_weight [-] must be positive (the LQR needs R > 0)")
    d0 = _gain("travel_scale", "m", travel_scale)
    u0 = _gain("force_scale", "N", force_scale)
    if d0 == 0 or u0 == 0:
        raise ValueError("travel_scale [m] and force_scale [N] must be positive")
    if weighting not in standards.WEIGHTING_NAMES:
        raise ValueError(f"weighting must be one of {standards.WEIGHTING_NAMES}, got {weighting!r}")
    if "F_tire_r" in model.improper_outputs:
        raise ControlDesignError("lqr_design reads the tire forces, which need zero tread "
                                 "damping c_tvr = c_tvf = 0 [N s/m]")
    P = model.params
    coords = _ride_coordinates(model)
    rates = [f"{c}_dot" for c in coords]
    tire = ["F_tire_r", "F_tire_f"]
    plant = model.ride_state_space(["z_saddle_ddot", "defl_r", "defl_f"] + tire + coords + rates)
    states = list(plant.state_labels)
    if states != coords + rates:  # the controller reads the state through these outputs
        raise ControlDesignError(f"unexpected ride state order {states}")
    Wf = control.ss(standards.weighting_filter(weighting), inputs=["z_saddle_ddot"],
                    outputs=["a_w"], name=weighting)
    perf = ["a_w", "defl_r", "defl_f"] + tire
    G = control.interconnect([plant, Wf], inputs=["u_r", "u_f"], outputs=perf,
                             name=f"{name}_design", check_unused=False)
    G = control.ss(G)
    loads = np.array([P.static_load_r, P.static_load_f])
    scale = np.diag(np.concatenate(([math.sqrt(qa)], [math.sqrt(qd) / d0] * 2,
                                    math.sqrt(qt) / loads)))
    Cz, Dz = scale @ G.C, scale @ G.D
    Q, N = Cz.T @ Cz, Cz.T @ Dz
    R = Dz.T @ Dz + (r / u0**2) * np.eye(2)
    try:
        K, _, E = control.lqr(G.A, G.B, Q, R, N)
    except Exception as exc:  # slycot/scipy raise several types
        raise ControlDesignError(f"LQR design failed: {exc}") from None
    E = np.asarray(E)
    _check_stable(name, E)
    n = len(states)
    ix = [G.state_labels.index(f"{plant.name}_{s}") for s in states]  # interconnect's names
    fx = [i for i in range(G.nstates) if i not in ix]
    Kx, Kf = K[:, ix], K[:, fx]
    # Road height under each tire from the model's tire-force output equation
    # F = C_F x + D_F w (w = zg + e): w = D_F^-1 (F - C_F x); static response
    # of the positions to it: T = DC gain of the coordinates w.r.t. zg.
    road = ["zg_r", "zg_f"]
    iF = [plant.output_labels.index(o) for o in tire]
    ir = [plant.input_labels.index(u) for u in road]
    DF_inv = np.linalg.inv(plant.D[np.ix_(iF, ir)])
    T = np.asarray(plant[coords, road].dcgain()).reshape(len(coords), 2)
    X_road = np.vstack([T, np.zeros((len(rates), 2))]) @ DF_inv   # x_road = X_road (F - C_F x)
    # u = -Kx (x - x_road) - Kf x_f on inputs x_in = [x; F_tire]
    Kin = np.hstack([Kx + Kx @ X_road @ plant.C[iF], -Kx @ X_road])
    # The controller's copy of the filter is driven by the saddle
    # acceleration of the model's output equation a = C_a x + D_aw w + D_au u,
    # with w from the tire forces and u the controller's own output (reading
    # z_saddle_ddot itself would close an algebraic loop through D_au).
    ia = plant.output_labels.index("z_saddle_ddot")
    iu = [plant.input_labels.index(u) for u in ("u_r", "u_f")]
    Daw, Dau = plant.D[ia, ir], plant.D[[ia]][:, iu]
    Ca_in = np.concatenate([plant.C[ia] - Daw @ DF_inv @ plant.C[iF], Daw @ DF_inv])[None, :]
    ctrl = control.ss(Wf.A - Wf.B @ Dau @ Kf, Wf.B @ (Ca_in - Dau @ Kin), -Kf, -Kin,
                      inputs=states + tire, outputs=["u_r", "u_f"],
                      states=[f"{weighting}_{i}" for i in range(Wf.nstates)], name=name)
    return LQRDesign(ctrl, np.hstack([Kx, Kf]), G,
                     {"comfort": qa, "travel": qd, "tire": qt, "force": r},
                     {"travel": d0, "tire": tuple(loads), "force": u0}, E)


# --------------------------------------------------------------- H-infinity
@dataclass(frozen=True)
class HinfDesign:
    """An output-feedback H-infinity suspension design.

    Attributes
    ----------
    controller : control.StateSpace
        Inputs ``defl_r, defl_f, z_susp_r_ddot, z_susp_f_ddot``; outputs
        ``u_r, u_f``. The sub-optimal central controller for ``gamma``.
    gamma : float
        The H-infinity bound the controller meets: ``suboptimality *
        gamma_optimal``.
    gamma_optimal : float
        The optimal closed-loop norm reported by :func:`control.hinfsyn`.
    optimal_controller : control.StateSpace
        hinfsyn's controller for ``gamma_optimal`` (near-singular: poles
        far out and huge gains; kept for reference).
    generalized_plant : control.StateSpace
        The weighted plant P (inputs: road and noise disturbances, then
        ``u_r, u_f``; outputs: weighted performance, then measurements).
    weighted_closed_loop : control.StateSpace
        P closed with ``controller`` by :func:`control.interconnect`
        (named disturbance inputs and performance outputs).
    weights : dict
    """

    controller: control.StateSpace
    gamma: float
    gamma_optimal: float
    optimal_controller: control.StateSpace
    generalized_plant: control.StateSpace
    weighted_closed_loop: control.StateSpace
    weights: Mapping

    @property
    def controller_stable(self) -> bool:
        """Whether the controller itself is asymptotically stable."""
        return bool(np.all(np.linalg.eigvals(self.controller.A).real < 0))


HINF_MEASUREMENTS = ("defl_r", "defl_f", "z_susp_r_ddot", "z_susp_f_ddot")


def hinf_design(model: MotorcycleModel, *, comfort_weight: float = 3.0,
                travel_weight: float = 0.5, tire_weight: float = 0.5,
                force_weight: float = 1.0, road_scale: float = 0.01,
                road_corner_hz: float = 0.1, travel_scale: float = 0.02,
                force_scale: float = 1000.0, noise_deflection: float = 1e-3,
                noise_acceleration: float = 0.1, suboptimality: float = 1.05,
                name: str = "hinf") -> HinfDesign:
    """Output-feedback H-infinity design with an ISO 2631-1 Wk comfort objective.

    Generalized plant (all built by :func:`control.interconnect` on named
    signals):

    * disturbances: road velocity-like inputs ``w_r, w_f`` shaped by
      ``road_scale/(s + 2 pi road_corner_hz)`` into ``zg_r``, ``zg_f`` (the
      ISO 8608 ``n^-2`` road, with its integrator moved off the origin; the
      two tires are treated as independent, a conservative bound on the
      wheelbase-correlated road), and sensor noise on the four measurements;
    * performance: ``comfort_weight * Wk(s) z_saddle_ddot`` [m/s^2],
      ``travel_weight * defl / travel_scale``,
      ``tire_weight * F_tire / N_static``, ``force_weight * u / force_scale``;
    * measurements: :data:`HINF_MEASUREMENTS` plus noise.

    :func:`control.hinfsyn` gives the optimal norm ``gamma_optimal``. The
    optimal controller is near-singular (the Glover-Doyle formulas
    degenerate as gamma approaches the optimum: with these weights poles
    many decades beyond the plant's and gains of order 1e11 or more, which
    vary from run to run), so the delivered controller is
    the central sub-optimal one for ``gamma = suboptimality *
    gamma_optimal``, from the same SLICOT routine (``slycot.sb10ad``, the
    one hinfsyn calls, in its sub-optimal mode). With the default weights it
    is itself stable; :attr:`HinfDesign.controller_stable` says whether it is.

    Parameters
    ----------
    model : MotorcycleModel
    comfort_weight, travel_weight, tire_weight, force_weight : float
        Non-negative; ``force_weight`` positive.
    road_scale : float
        Road shaping gain [m].
    road_corner_hz : float
        Corner of the road shaping [Hz].
    travel_scale : float
        [m].
    force_scale : float
        [N].
    noise_deflection : float
        Deflection sensor noise scale [m].
    noise_acceleration : float
        Accelerometer noise scale [m/s^2].
    suboptimality : float
        ``gamma / gamma_optimal`` [-], at least 1 (1 returns hinfsyn's
        optimal controller).
    name : str

    Returns
    -------
    HinfDesign

    Raises
    ------
    ControlDesignError
        If the synthesis fails or the weighted closed loop (plant, weights
        and controller) is not asymptotically stable.
    """
    model = _check_model(model)
    qa = _gain("comfort_weight", "-", comfort_weight)
    qd = _gain("travel_weight", "-", travel_weight)
    qt = _gain("tire_weight", "-", tire_weight)
    qu = _gain("force_weight", "-", force_weight)
    if qu == 0:
        raise ValueError("force_weight [-] must be positive (D12 must have full column rank)")
    for nm, unit, v in (("road_scale", "m", road_scale), ("road_corner_hz", "Hz", road_corner_hz),
                        ("travel_scale", "m", travel_scale), ("force_scale", "N", force_scale),
                        ("noise_deflection", "m", noise_deflection),
                        ("noise_acceleration", "m/s^2", noise_acceleration)):
        if _gain(nm, unit, v) == 0:
            raise ValueError(f"{nm} [{unit}] must be positive")
    if _gain("suboptimality", "-", suboptimality) < 1:
        raise ValueError(f"suboptimality [-] must be at least 1 (gamma below the optimum has "
                         f"no controller), got {suboptimality!r}")
    if "F_tire_r" in model.improper_outputs:
        raise ControlDesignError("hinf_design needs proper tire-force outputs: set the tread "
                                 "damping c_tvr = c_tvf = 0 [N s/m] in the design model")
    P = model.params
    plant = model.ride_state_space(["z_saddle_ddot", "defl_r", "defl_f", "F_tire_r", "F_tire_f",
                                    "z_susp_r_ddot", "z_susp_f_ddot"])
    eps = 2 * np.pi * road_corner_hz
    blocks = [plant]
    for s in _WHEELS:
        blocks.append(control.ss([[-eps]], [[1.0]], [[road_scale]], [[0.0]], inputs=[f"w_{s}"],
                                 outputs=[f"zg_{s}"], name=f"road_{s}"))
    Wk = control.ss(standards.weighting_filter("Wk"))
    blocks.append(control.ss(Wk.A, Wk.B, qa * Wk.C, qa * Wk.D, inputs=["z_saddle_ddot"],
                             outputs=["p_comfort"], name="Wk"))
    blocks.append(control.ss([], [], [], np.diag([qd / travel_scale, qd / travel_scale,
                                                  qt / P.static_load_r, qt / P.static_load_f]),
                             inputs=["defl_r", "defl_f", "F_tire_r", "F_tire_f"],
                             outputs=["p_travel_r", "p_travel_f", "p_tire_r", "p_tire_f"],
                             name="performance"))
    blocks.append(control.ss([], [], [], np.eye(2) * qu / force_scale, inputs=["u_r", "u_f"],
                             outputs=["p_force_r", "p_force_f"], name="effort"))
    noise = [noise_deflection, noise_deflection, noise_acceleration, noise_acceleration]
    for k, (m_name, sc) in enumerate(zip(HINF_MEASUREMENTS, noise)):
        blocks.append(control.ss([], [], [], [[1.0, sc]], inputs=[m_name, f"n_{k}"],
                                 outputs=[f"y_{m_name}"], name=f"sensor_{k}"))
    w_in = ["w_r", "w_f"] + [f"n_{k}" for k in range(4)]
    perf = ["p_comfort", "p_travel_r", "p_travel_f", "p_tire_r", "p_tire_f", "p_force_r",
            "p_force_f"]
    meas = [f"y_{m}" for m in HINF_MEASUREMENTS]
    Pg = control.ss(control.interconnect(blocks, inputs=w_in + ["u_r", "u_f"],
                                         outputs=perf + meas, check_unused=False))
    try:
        K0, _, gam0, _ = control.hinfsyn(Pg, len(meas), 2)
        gam = float(gam0) * float(suboptimality)
        if suboptimality == 1:
            Ak, Bk, Ck, Dk = K0.A, K0.B, K0.C, K0.D
        else:
            from slycot import sb10ad
            Ak, Bk, Ck, Dk = sb10ad(Pg.nstates, Pg.ninputs, Pg.noutputs, 2, len(meas), gam,
                                    Pg.A, Pg.B, Pg.C, Pg.D, job=4)[1:5]
    except Exception as exc:  # slycot raises several types
        raise ControlDesignError(f"H-infinity synthesis failed: {exc}") from None
    ctrl = control.ss(Ak, Bk, Ck, Dk, inputs=list(HINF_MEASUREMENTS), outputs=["u_r", "u_f"],
                      name=name)
    opt = control.ss(K0.A, K0.B, K0.C, K0.D, inputs=list(HINF_MEASUREMENTS),
                     outputs=["u_r", "u_f"], name=f"{name}_optimal")
    k_y = control.ss(Ak, Bk, Ck, Dk, inputs=meas, outputs=["u_r", "u_f"], name=name)
    CL = control.ss(control.interconnect([Pg, k_y], inputs=w_in, outputs=perf,
                                         name=f"{name}_weighted", check_unused=False))
    _check_stable(name, np.linalg.eigvals(CL.A))
    return HinfDesign(ctrl, gam, float(gam0), opt, Pg, CL,
                      {"comfort": qa, "travel": qd, "tire": qt, "force": qu,
                       "road_scale": road_scale, "road_corner_hz": road_corner_hz,
                       "noise_deflection": noise_deflection,
                       "noise_acceleration": noise_acceleration,
                       "suboptimality": float(suboptimality)})


# --------------------------------------------------------------- comparison
def loop_steady_state(loop: ClosedLoop, excitations, speed: float,
                      outputs: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
    """Exact steady state of a linear closed loop under periodic excitations.

    Returns
    -------
    omega : numpy.ndarray
        Line frequencies [rad/s].
    amplitudes : numpy.ndarray
        Complex amplitudes, shape (len(outputs), len(omega)).

    Notes
    -----
    The ring torques T_tr, T_tf drive only the torsional blocks, which are
    not part of the ride loop; they do not change any ride output.
    """
    from ..excitation import collect_harmonics
    from ..signals import INPUTS
    from ..frequency import lti_frf

    if not loop.linear:
        raise ValueError(f"closed loop {loop.name!r} is nonlinear: no exact steady state")
    sys = loop.system
    missing = [o for o in outputs if o not in sys.output_labels]
    if missing:
        raise ValueError(f"unknown output name(s) {missing}; the loop has {sys.output_labels}")
    omega, amp = collect_harmonics(excitations, loop.model.params, speed)
    cols = [INPUTS.index(u) for u in sys.input_labels]
    rows = [sys.output_labels.index(o) for o in outputs]
    H = lti_frf(sys.A, sys.B, sys.C[rows], sys.D[rows], omega)  # (out, in, lines)
    Y = np.einsum("oik,ik->ok", H, amp[cols])
    return omega, Y


@dataclass(frozen=True)
class ComparisonRow:
    """One controller under one condition.

    Attributes
    ----------
    controller : str
    condition : str
        ``"ISO 8608 class C"`` or a nonuniformity label.
    speed_kmh : float
    a_w : float
        Wk-weighted RMS saddle acceleration [m/s^2].
    travel_rms : tuple of float
        RMS suspension deflection (rear, front) [m].
    tire_load_rms : tuple of float
        RMS dynamic tire load relative to the static load (rear, front) [-].
    force_rms : tuple of float
        RMS actuator force (rear, front) [N].
    method : str
        ``"closed form"`` or ``"simulation"``.
    contact_loss : tuple of float
        Fraction of the time the dynamic tire load is below minus the static
        load (rear, front) [-]: the tire would leave the road, where the
        linear tire (which can pull) and so every figure of the row stop
        being physical. Random road in closed form: the Gaussian tail
        ``P(F < -N) = erfc(N/(sqrt(2) sigma))/2``; nonuniformities: the
        periodic steady-state waveform; simulations: the samples.
    """

    controller: str
    condition: str
    speed_kmh: float
    a_w: float
    travel_rms: tuple
    tire_load_rms: tuple
    force_rms: tuple
    method: str
    contact_loss: tuple = (0.0, 0.0)


@dataclass(frozen=True)
class Comparison:
    """Passive vs controllers: rows per condition, closed-loop poles per loop."""

    rows: tuple[ComparisonRow, ...]
    poles: Mapping[str, np.ndarray]

    def table(self) -> str:
        """Text table of the rows."""
        head = ("controller", "condition", "U [km/h]", "a_w [m/s^2]", "travel r/f [mm]",
                "tire load r/f [-]", "lift-off r/f [%]", "force r/f [N]", "method")
        rows = [head]
        for r in self.rows:
            rows.append((r.controller, r.condition, f"{r.speed_kmh:.0f}", f"{r.a_w:.3f}",
                         "/".join(f"{1e3 * v:.1f}" for v in r.travel_rms),
                         "/".join(f"{v:.3f}" for v in r.tire_load_rms),
                         "/".join(f"{100 * v:.1f}" for v in r.contact_loss),
                         "/".join(f"{v:.0f}" for v in r.force_rms), r.method))
        return _text_table(rows)

    def poles_table(self) -> str:
        """Text table of the closed-loop poles of each linear loop."""
        rows = [("controller", "poles", "slowest Re [1/s]", "least damping [-]",
                 "at [Hz]", "fastest |s| [1/s]")]
        for name, p in self.poles.items():
            p = np.asarray(p, complex)
            mag = np.abs(p)
            zeta = np.where(mag > 0, -p.real / np.where(mag > 0, mag, 1.0), 1.0)
            k = int(np.argmin(zeta))
            rows.append((name, str(p.size), f"{p.real.max():.3f}", f"{zeta[k]:.3f}",
                         f"{mag[k] / (2 * np.pi):.2f}", f"{mag.max():.4g}"))
        return _text_table(rows)

    def select(self, controller: str | None = None, condition: str | None = None,
               speed_kmh: float | None = None, method: str | None = None) -> list[ComparisonRow]:
        """Rows matching the given fields."""
        return [r for r in self.rows if (controller is None or r.controller == controller)
                and (condition is None or r.condition == condition)
                and (speed_kmh is None or r.speed_kmh == speed_kmh)
                and (method is None or r.method == method)]


def _text_table(rows) -> str:
    w = [max(len(x[i]) for x in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(c.ljust(wi) for c, wi in zip(x, w)).rstrip() for x in rows]
    lines.insert(1, "  ".join("-" * wi for wi in w))
    return "\n".join(lines)


_SIM_DT = 1e-3          # sample spacing of simulated comparisons [s]
_WARM_UP_S = 1.0        # start-up transient discarded from simulated records [s]
_PERIODIC_SIM_S = 2.0   # length of a simulated nonuniformity record [s]


def _rms_lines(omega, Y):
    return np.sqrt(np.sum(np.where(omega > 0, 0.5, 1.0) * np.abs(Y) ** 2, axis=-1))


def _lines_waveform(omega, Y) -> np.ndarray:
    """Samples of line spectra (rows of Y, their mean included) for time fractions.

    One period of the lowest line when every line is a multiple of it (the
    fraction of time is then exact up to the sampling), else 50 of them.
    """
    keep = omega > 0
    w = omega[keep]
    mean = np.real(Y[:, ~keep].sum(axis=1))[:, None]
    if w.size == 0:
        return mean
    ratio = w / np.min(w)
    periods = 1 if np.allclose(ratio, np.round(ratio), rtol=0, atol=1e-9) else 50
    n = periods * max(256, 16 * int(np.ceil(ratio.max())))
    t = np.arange(n) * (2 * np.pi / np.min(w) * periods / n)
    return mean + np.real(Y[:, keep] @ np.exp(1j * np.outer(w, t)))


def compare_controllers(model: MotorcycleModel, loops: Sequence[ClosedLoop], *,
                        road_classes: Sequence[str] = ("B", "C"),
                        speeds_kmh: Sequence[float] = (50.0, 80.0, 120.0),
                        nonuniformities: Mapping[str, object] | None = None,
                        road_length_m: float = 400.0, seed: int = 1) -> Comparison:
    """Compare the passive suspension with closed loops on comfort, travel and road holding.

    Linear loops are evaluated in closed form (random road: exact-delay
    frequency-domain integral over the ISO 8608 band; nonuniformities:
    exact steady state). Nonlinear loops (semi-active) are simulated, on a
    seeded synthetic road of ``road_length_m`` and on each nonuniformity for
    2 s, the first second discarded, sampled at 1 kHz (``method =
    "simulation"``: sampling estimates, not expectations, and with the
    nonuniformities not fully settled). When there is a nonlinear loop the
    passive suspension is simulated too, on the same road, records and
    estimator, so that the two are compared like for like; the passive
    closed-form rows stay as the reference.

    Travel and tire load are dynamic (about their mean); the actuator force
    RMS includes any standing force (a controller holding a static load,
    e.g. the mean ring force of an out-of-round tire, pays for it).

    Parameters
    ----------
    model : MotorcycleModel
        Needs zero tread damping (the dynamic tire loads must be proper
        outputs).
    loops : sequence of ClosedLoop
        Built on ``model``, with distinct names; the passive loop is added
        first automatically (the name "passive" is reserved for it).
    road_classes : sequence of str
        ISO 8608 classes.
    speeds_kmh : sequence of float
        Speeds [km/h].
    nonuniformities : mapping of str to excitation(s), optional
        Default: the paper's six front cases.
    road_length_m : float
        Synthetic road length for simulated loops [m].
    seed : int
        Seed of that road.

    Returns
    -------
    Comparison
    """
    from math import erfc, sqrt

    from ..excitation import RoadProfile
    from ..paper import nonuniformity_cases
    from ..ride import road_response
    from ..units import kmh

    model = _check_model(model)
    if "F_tire_r" in model.improper_outputs:
        raise ControlDesignError("compare_controllers reports dynamic tire loads, which need "
                                 "zero tread damping c_tvr = c_tvf = 0 [N s/m]")
    names = []
    for lp in loops:
        if not isinstance(lp, ClosedLoop):
            raise TypeError(f"loops must hold ClosedLoop objects (close_loop, "
                            f"semi_active_skyhook), got {type(lp).__name__}")
        if lp.name == "passive" or lp.name in names:
            why = "reserved for the passive loop" if lp.name == "passive" else "used twice"
            raise ValueError(f"loop name {lp.name!r} is {why}; give each loop its own name "
                             f"(close_loop(..., name=...))")
        if lp.model is not model and (lp.model.params != model.params
                                      or lp.model.coupling != model.coupling):
            raise ValueError(f"loop {lp.name!r} was built on a different model than the one "
                             f"compared (other parameters or coupling)")
        names.append(lp.name)
    if nonuniformities is None:
        nonuniformities = {c.label: c.excitations for c in nonuniformity_cases(model.params)}
    passive = passive_loop(model)
    all_loops = [passive] + list(loops)
    simulated = [lp for lp in all_loops if not lp.linear]
    if simulated:
        simulated = [passive] + simulated
    road_len = _gain("road_length_m", "m", road_length_m)
    P = model.params
    loads = np.array([P.static_load_r, P.static_load_f])
    outs = ["defl_r", "defl_f", "F_tire_r", "F_tire_f", "u_r", "u_f"]
    rows: list[ComparisonRow] = []

    def add(loop, cond, v, a_w, travel, tire, force, method, lift):
        rows.append(ComparisonRow(loop.name, cond, float(v), float(a_w), tuple(travel),
                                  tuple(tire / loads), tuple(force), method, tuple(lift)))

    def simulate_row(loop, cond, v, excitation, t_end):
        U = kmh(v)
        t = np.arange(0.0, t_end, _SIM_DT)
        if t[-1] <= _WARM_UP_S + 0.5:
            raise ValueError(f"road_length_m [m] = {road_len:g} is too short at "
                             f"{v:g} km/h: the simulated record must outlast the "
                             f"{_WARM_UP_S:g} s warm-up by 0.5 s at least")
        res = simulate_closed_loop(loop, excitation, U, t, outputs=["z_saddle_ddot"] + outs)
        y = res.outputs[:, t >= _WARM_UP_S]
        a_w = standards.weighted_rms(y[0], 1 / _SIM_DT, "Wk", periodic=False)
        dyn = np.sqrt(np.mean((y[1:5] - y[1:5].mean(axis=1, keepdims=True)) ** 2, axis=1))
        force = np.sqrt(np.mean(y[5:7] ** 2, axis=1))
        lift = np.mean(y[3:5] < -loads[:, None], axis=1)
        add(loop, cond, v, a_w, dyn[:2], dyn[2:4], force, "simulation", lift)

    for loop in all_loops:
        for v in speeds_kmh:
            U = kmh(v)
            for rc in road_classes:
                cond = f"ISO 8608 class {rc}"
                if loop.linear:
                    a_w = road_response(loop, rc, U, ["z_saddle_ddot"], weighting="Wk").rms[0]
                    r = road_response(loop, rc, U, outs).rms
                    lift = [0.5 * erfc(n / (sqrt(2) * sd)) if sd > 0 else 0.0
                            for n, sd in zip(loads, r[2:4])]
                    add(loop, cond, v, a_w, r[:2], r[2:4], r[4:6], "closed form", lift)
                if loop in simulated:
                    simulate_row(loop, cond, v, RoadProfile.iso8608(rc, road_len, 0.05, seed),
                                 road_len / U)
            for label, ex in nonuniformities.items():
                if loop.linear:
                    om, Y = loop_steady_state(loop, ex, U, ["z_saddle_ddot"] + outs)
                    wr = np.abs(standards.weighting_response("Wk", np.where(om > 0, om, 1.0)))
                    a_w = np.sqrt(np.sum(0.5 * (np.where(om > 0, wr, 0.0) * np.abs(Y[0])) ** 2))
                    dyn = _rms_lines(om, Y[1:5] * np.where(om > 0, 1.0, 0.0))
                    lift = np.mean(_lines_waveform(om, Y[3:5]) < -loads[:, None], axis=1)
                    add(loop, label, v, a_w, dyn[:2], dyn[2:4], _rms_lines(om, Y[5:7]),
                        "closed form", lift)
                if loop in simulated:
                    simulate_row(loop, label, v, ex, _PERIODIC_SIM_S)
    poles = {lp.name: lp.poles() for lp in all_loops if lp.linear}
    return Comparison(tuple(rows), poles)
