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
  states plus an ISO 2631-1 Wk filter on the saddle acceleration, with
  weights on weighted comfort, suspension travel, dynamic tire load and
  actuator force.
* :func:`hinf_design`: output-feedback H-infinity (:func:`control.hinfsyn`,
  slycot) from suspension deflections and sprung-mass accelerations at the
  suspensions, with a Wk-weighted comfort objective.

Designs that do not stabilize the loop raise :class:`ControlDesignError`.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import control
import numpy as np

from . import comfort
from .model import MotorcycleModel, check_model as _check_model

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
        the plant's exogenous inputs (``zg_r, zg_f, e_r, e_f, F_tr, F_tf``);
        outputs: the plant outputs and ``u_r, u_f``.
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
        asymptotically stable.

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
            if isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v):
                raise ValueError(f"{n} [N s/m] must be a finite number, got {v!r}")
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
    law = SemiActiveDamper(float(c_sky), float(c_min), float(c_max))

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
    from .excitation import input_signals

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
def _ride_realization(model: MotorcycleModel, outputs: Sequence[str]):
    """Rows of the realization on the ride states, the road columns and the actuator columns."""
    from .model import COORDINATES, INPUTS

    n = len(COORDINATES)
    block = next(b for b in model.modal_blocks if COORDINATES.index("z") in b[0])[0]
    keep = np.concatenate([block, block + n])
    _, A, B, C, D, _ = model.realization(outputs)
    ucol = [INPUTS.index("u_r"), INPUTS.index("u_f")]
    gcol = [INPUTS.index("zg_r"), INPUTS.index("zg_f")]
    states = [model.state_names[i] for i in keep]
    return (A[np.ix_(keep, keep)], B[np.ix_(keep, ucol)], B[np.ix_(keep, gcol)], C[:, keep],
            D[:, ucol], D[:, gcol], states)


@dataclass(frozen=True)
class LQRDesign:
    """An LQR suspension design.

    Attributes
    ----------
    controller : control.StateSpace
        Inputs: the 12 ride state signals (coordinates and rates, read from
        the plant outputs of the same names) and the tire forces
        ``F_tire_r``, ``F_tire_f`` (which give the tire deflections); states:
        the comfort filter's, driven by the model's saddle acceleration;
        outputs ``u_r, u_f``.
    K : numpy.ndarray
        Gain on [ride states; road heights zg_r, zg_f; filter states].
    weights : dict
        The weights used (dimensionless multipliers of the normalized terms).
    scales : dict
        Normalizations: travel [m], tire load [N], force [N].
    closed_loop_poles : numpy.ndarray
        Poles of the design model in closed loop [1/s] (the road states'
        ``-2 pi road_corner_hz`` included).
    """

    controller: control.StateSpace
    K: np.ndarray
    weights: Mapping
    scales: Mapping
    closed_loop_poles: np.ndarray


def lqr_design(model: MotorcycleModel, *, comfort_weight: float = 1.0,
               travel_weight: float = 1.0, tire_weight: float = 1.0,
               force_weight: float = 1.0, weighting: str = "Wk",
               travel_scale: float = 0.02, force_scale: float = 1000.0,
               road_corner_hz: float = 0.05, name: str = "lqr") -> LQRDesign:
    """Full-state LQR with a frequency-weighted comfort objective.

    Minimizes the expected value of
    ``q_a a_w^2 + q_d (defl_r^2 + defl_f^2)/d0^2 + q_t (F_tire_r^2/N_r^2 +
    F_tire_f^2/N_f^2) + r (u_r^2 + u_f^2)/u0^2`` with ``a_w`` the saddle
    acceleration through the ISO 2631-1 weighting [m/s^2], ``N_i`` the static
    tire loads, ``d0 = travel_scale``, ``u0 = force_scale``, for a road whose
    height under each tire is white-noise velocity integrated (the ISO 8608
    ``n^-2`` law), with the integrator's pole moved to ``-2 pi
    road_corner_hz`` so that the design model is stabilizable. The state is
    the 12 ride states, the two road heights and the weighting filter's; the
    road heights are known to the controller through the tire deflections,
    ``zg + e = F_tire/k_tv + Z_T``.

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
    road_corner_hz : float
        Corner of the road model [Hz], positive.
    name : str

    Returns
    -------
    LQRDesign

    Raises
    ------
    ControlDesignError
        If the Riccati equation has no stabilizing solution or the tread
        damping is nonzero.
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
    eps = 2 * np.pi * _gain("road_corner_hz", "Hz", road_corner_hz)
    if d0 == 0 or u0 == 0 or eps == 0:
        raise ValueError("travel_scale [m], force_scale [N] and road_corner_hz [Hz] must be "
                         "positive")
    if weighting not in comfort.WEIGHTING_NAMES:
        raise ValueError(f"weighting must be one of {comfort.WEIGHTING_NAMES}, got {weighting!r}")
    if "F_tire_r" in model.improper_outputs:
        raise ControlDesignError("lqr_design reads the tire forces, which need zero tread "
                                 "damping c_tvr = c_tvf = 0 [N s/m]")
    P = model.params
    outs = ["z_saddle_ddot", "defl_r", "defl_f", "F_tire_r", "F_tire_f"]
    A, Bu, Bg, C, Du, Dg, states = _ride_realization(model, outs)
    Wf = control.ss(comfort.weighting_filter(weighting))
    nf, n = Wf.nstates, A.shape[0]
    # augmented state x = [x_p; zg; x_f]: zg' = -eps zg + w, x_f' = Af x_f + Bf a_s
    Aa = np.block([[A, Bg, np.zeros((n, nf))],
                   [np.zeros((2, n)), -eps * np.eye(2), np.zeros((2, nf))],
                   [Wf.B @ C[:1], Wf.B @ Dg[:1], Wf.A]])
    Ba = np.vstack([Bu, np.zeros((2, 2)), Wf.B @ Du[:1]])
    Cx = np.hstack([C, Dg, np.zeros((len(outs), nf))])  # outputs on the augmented state
    loads = np.array([P.static_load_r, P.static_load_f])
    Cz = np.vstack([math.sqrt(qa) * np.hstack([np.zeros((1, n + 2)), Wf.C]),
                    math.sqrt(qd) / d0 * Cx[1:3],
                    math.sqrt(qt) * Cx[3:5] / loads[:, None]])
    Dz = np.vstack([np.zeros((1, 2)), math.sqrt(qd) / d0 * Du[1:3],
                    math.sqrt(qt) * Du[3:5] / loads[:, None]])
    Q = Cz.T @ Cz
    N = Cz.T @ Dz
    R = Dz.T @ Dz + (r / u0**2) * np.eye(2)
    try:
        K, _, E = control.lqr(Aa, Ba, Q, R, N)
    except Exception as exc:  # slycot/scipy raise several types
        raise ControlDesignError(f"LQR design failed: {exc}") from None
    E = np.asarray(E)
    _check_stable(name, E)
    Kp, Kg, Kf = K[:, :n], K[:, n:n + 2], K[:, n + 2:]
    # Controller inputs x_in = [x_p; F_tire_r; F_tire_f]; road heights from the
    # tire deflections: zg = G x_in with zg_i = F_tire_i/k_tv_i + Z_Ti.
    G = np.zeros((2, n + 2))
    for k, s in enumerate(_WHEELS):
        G[k, states.index(f"z_t{s}")] = 1.0
        G[k, n + k] = 1.0 / getattr(P, f"k_tv{s}")
    Kin = np.hstack([Kp, np.zeros((2, 2))]) + Kg @ G  # u = -Kin x_in - Kf x_f
    # Filter driven by a_s = Ca x_p + Dg_a zg + Da u, with u substituted:
    Ca = np.hstack([C[:1], np.zeros((1, 2))]) + Dg[:1] @ G
    Da = Du[:1]
    ctrl = control.ss(Wf.A - Wf.B @ Da @ Kf, Wf.B @ (Ca - Da @ Kin), -Kf, -Kin,
                      inputs=states + ["F_tire_r", "F_tire_f"], outputs=["u_r", "u_f"],
                      states=[f"{weighting}_{i}" for i in range(nf)], name=name)
    return LQRDesign(ctrl, K, {"comfort": qa, "travel": qd, "tire": qt, "force": r},
                     {"travel": d0, "tire": tuple(loads), "force": u0,
                      "road_corner_hz": road_corner_hz}, E)


# --------------------------------------------------------------- H-infinity
@dataclass(frozen=True)
class HinfDesign:
    """An output-feedback H-infinity suspension design.

    Attributes
    ----------
    controller : control.StateSpace
        Inputs ``defl_r, defl_f, z_susp_r_ddot, z_susp_f_ddot``; outputs
        ``u_r, u_f``.
    gamma : float
        Closed-loop H-infinity norm reported by :func:`control.hinfsyn`.
    generalized_plant : control.StateSpace
        The weighted plant P (inputs: road and noise disturbances, then
        ``u_r, u_f``; outputs: weighted performance, then measurements).
    weighted_closed_loop : control.StateSpace
        The lower LFT of P and the controller (hinfsyn's CL).
    weights : dict
    """

    controller: control.StateSpace
    gamma: float
    generalized_plant: control.StateSpace
    weighted_closed_loop: control.StateSpace
    weights: Mapping


HINF_MEASUREMENTS = ("defl_r", "defl_f", "z_susp_r_ddot", "z_susp_f_ddot")


def hinf_design(model: MotorcycleModel, *, comfort_weight: float = 10.0,
                travel_weight: float = 0.5, tire_weight: float = 0.5,
                force_weight: float = 1.0, road_scale: float = 0.01,
                road_corner_hz: float = 0.1, travel_scale: float = 0.02,
                force_scale: float = 1000.0, noise_deflection: float = 1e-4,
                noise_acceleration: float = 1e-2, name: str = "hinf") -> HinfDesign:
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
    name : str

    Returns
    -------
    HinfDesign

    Raises
    ------
    ControlDesignError
        If hinfsyn fails or the loop with the full model is not stable.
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
    Wk = control.ss(comfort.weighting_filter("Wk"))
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
        K, CL, gam, _ = control.hinfsyn(Pg, len(meas), 2)
    except Exception as exc:
        raise ControlDesignError(f"H-infinity synthesis failed: {exc}") from None
    ctrl = control.ss(K.A, K.B, K.C, K.D, inputs=list(HINF_MEASUREMENTS),
                      outputs=["u_r", "u_f"], name=name)
    return HinfDesign(ctrl, float(gam), Pg, CL,
                      {"comfort": qa, "travel": qd, "tire": qt, "force": qu,
                       "road_scale": road_scale, "road_corner_hz": road_corner_hz})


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
    from .excitation import collect_harmonics
    from .model import INPUTS
    from .ride import _lti_frf

    if not loop.linear:
        raise ValueError(f"closed loop {loop.name!r} is nonlinear: no exact steady state")
    sys = loop.system
    missing = [o for o in outputs if o not in sys.output_labels]
    if missing:
        raise ValueError(f"unknown output name(s) {missing}; the loop has {sys.output_labels}")
    omega, amp = collect_harmonics(excitations, loop.model.params, speed)
    cols = [INPUTS.index(u) for u in sys.input_labels]
    rows = [sys.output_labels.index(o) for o in outputs]
    H = _lti_frf(sys.A, sys.B, sys.C[rows], sys.D[rows], omega)  # (out, in, lines)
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
    """

    controller: str
    condition: str
    speed_kmh: float
    a_w: float
    travel_rms: tuple
    tire_load_rms: tuple
    force_rms: tuple
    method: str


@dataclass(frozen=True)
class Comparison:
    """Passive vs controllers: rows per condition, closed-loop poles per loop."""

    rows: tuple[ComparisonRow, ...]
    poles: Mapping[str, np.ndarray]

    def table(self) -> str:
        """Text table."""
        head = ("controller", "condition", "U [km/h]", "a_w [m/s^2]", "travel r/f [mm]",
                "tire load r/f [-]", "force r/f [N]", "method")
        rows = [head]
        for r in self.rows:
            rows.append((r.controller, r.condition, f"{r.speed_kmh:.0f}", f"{r.a_w:.3f}",
                         "/".join(f"{1e3 * v:.1f}" for v in r.travel_rms),
                         "/".join(f"{v:.3f}" for v in r.tire_load_rms),
                         "/".join(f"{v:.0f}" for v in r.force_rms), r.method))
        w = [max(len(x[i]) for x in rows) for i in range(len(head))]
        lines = ["  ".join(c.ljust(wi) for c, wi in zip(x, w)).rstrip() for x in rows]
        lines.insert(1, "  ".join("-" * wi for wi in w))
        return "\n".join(lines)

    def select(self, controller: str | None = None, condition: str | None = None,
               speed_kmh: float | None = None) -> list[ComparisonRow]:
        """Rows matching the given fields."""
        return [r for r in self.rows if (controller is None or r.controller == controller)
                and (condition is None or r.condition == condition)
                and (speed_kmh is None or r.speed_kmh == speed_kmh)]


_WARM_UP_S = 1.0  # start-up transient discarded from simulated loops [s]


def _rms_lines(omega, Y):
    return np.sqrt(np.sum(np.where(omega > 0, 0.5, 1.0) * np.abs(Y) ** 2, axis=-1))


def compare_controllers(model: MotorcycleModel, loops: Sequence[ClosedLoop], *,
                        road_classes: Sequence[str] = ("B", "C"),
                        speeds_kmh: Sequence[float] = (50.0, 80.0, 120.0),
                        nonuniformities: Mapping[str, object] | None = None,
                        road_length_m: float = 400.0, seed: int = 1) -> Comparison:
    """Compare the passive suspension with closed loops on comfort, travel and road holding.

    Linear loops are evaluated in closed form (random road: exact-delay
    frequency-domain integral over the ISO 8608 band; nonuniformities:
    exact steady state). Nonlinear loops (semi-active) are simulated on a
    seeded synthetic road of ``road_length_m`` (the first second discarded)
    and on the nonuniformities for 3 s (last 1.5 s evaluated), reported with
    ``method="simulation"``: sampling estimates, not expectations.

    Parameters
    ----------
    model : MotorcycleModel
    loops : sequence of ClosedLoop
        The passive loop is added first automatically.
    road_classes : sequence of str
        ISO 8608 classes.
    speeds_kmh : sequence of float
        Speeds [km/h].
    nonuniformities : mapping of str to excitation(s), optional
        Default: the paper's six front cases.
    road_length_m : float
        Synthetic road length for nonlinear loops [m].
    seed : int
        Seed of that road.

    Returns
    -------
    Comparison
    """
    from . import comfort as cf
    from .excitation import RoadProfile
    from .paper import nonuniformity_cases
    from .ride import road_response
    from .units import kmh

    model = _check_model(model)
    if nonuniformities is None:
        nonuniformities = {c.label: c.excitations for c in nonuniformity_cases(model.params)}
    all_loops = [passive_loop(model)] + [lp for lp in loops if lp.name != "passive"]
    P = model.params
    loads = np.array([P.static_load_r, P.static_load_f])
    outs = ["defl_r", "defl_f", "F_tire_r", "F_tire_f", "u_r", "u_f"]
    rows: list[ComparisonRow] = []
    for loop in all_loops:
        for v in speeds_kmh:
            U = kmh(v)
            for rc in road_classes:
                cond = f"ISO 8608 class {rc}"
                if loop.linear:
                    a_w = road_response(loop, rc, U, ["z_saddle_ddot"], weighting="Wk").rms[0]
                    r = road_response(loop, rc, U, outs).rms
                    method = "closed form"
                else:
                    road = RoadProfile.iso8608(rc, road_length_m, 0.05, seed)
                    dt = 1e-3
                    t = np.arange(0.0, road_length_m / U, dt)
                    res = simulate_closed_loop(loop, road, U, t, outputs=["z_saddle_ddot"] + outs)
                    y = res.outputs[:, t >= _WARM_UP_S]
                    a_w = cf.weighted_rms(y[0], 1 / dt, "Wk", periodic=False)
                    r = np.sqrt(np.mean((y[1:] - y[1:].mean(axis=1, keepdims=True)) ** 2, axis=1))
                    method = "simulation"
                rows.append(ComparisonRow(loop.name, cond, float(v), float(a_w), tuple(r[:2]),
                                          tuple(r[2:4] / loads), tuple(r[4:6]), method))
            for label, ex in nonuniformities.items():
                if loop.linear:
                    om, Y = loop_steady_state(loop, ex, U, ["z_saddle_ddot"] + outs)
                    wr = np.abs(cf.weighting_response("Wk", np.where(om > 0, om, 1.0)))
                    wr = np.where(om > 0, wr, 0.0)
                    a_w = float(np.sqrt(np.sum(0.5 * (wr * np.abs(Y[0])) ** 2)))
                    ac = np.where(om > 0, 1.0, 0.0)
                    r = _rms_lines(om, Y[1:] * ac)
                    method = "closed form"
                else:
                    dt = 2e-4
                    t = np.arange(0.0, 3.0, dt)
                    res = simulate_closed_loop(loop, ex, U, t, outputs=["z_saddle_ddot"] + outs)
                    late = t >= 1.5
                    y = res.outputs[:, late]
                    a_w = cf.weighted_rms(y[0], 1 / dt, "Wk", periodic=False)
                    r = np.sqrt(np.mean((y[1:] - y[1:].mean(axis=1, keepdims=True)) ** 2, axis=1))
                    method = "simulation"
                rows.append(ComparisonRow(loop.name, label, float(v), float(a_w), tuple(r[:2]),
                                          tuple(r[2:4] / loads), tuple(r[4:6]), method))
    poles = {lp.name: lp.poles() for lp in all_loops if lp.linear}
    return Comparison(tuple(rows), poles)
