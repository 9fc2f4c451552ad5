"""Closed loops of the model with a suspension controller, joined by signal name.

The plant is the model's exact ride subsystem
(:meth:`~motocontrol.MotorcycleModel.ride_state_space`: the torsional blocks,
which no actuator or road reaches, are left out; with the paper's zero tire
damping they are undamped and would make every closed loop only marginally
stable). :func:`close_loop` joins a controller to it with
:func:`control.interconnect`; the closed loop keeps the plant's input and
output names and exposes the actuator forces ``u_r``, ``u_f`` as outputs.

Sign conventions: the actuator force ``u`` acts between the sprung mass and
the wheel, positive pushing them apart, along the suspension deflection
``defl`` (positive in extension).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import control
import numpy as np

from ..excitation import collect_harmonics, input_signals
from ..frequency import lti_frf
from .._validate import check_continuous
from ..model import MotorcycleModel, check_model
from ..signals import INPUTS
from ._checks import ControlDesignError, check_stable
from ._piecewise import PiecewiseLinearLoop, SwitchedChannel
from .actuator import Actuator

__all__ = [
    "ControlDesignError",
    "ClosedLoop",
    "PERFORMANCE_OUTPUTS",
    "close_loop",
    "passive_loop",
    "simulate_closed_loop",
    "loop_steady_state",
]

#: Outputs every closed loop exposes for the comparison studies.
PERFORMANCE_OUTPUTS = ("z_saddle_ddot", "z_ddot", "mu_ddot", "z_susp_r_ddot", "z_susp_f_ddot",
                       "defl_r", "defl_f", "defl_r_dot", "defl_f_dot", "z_wr_ddot", "z_wf_ddot")


@dataclass(frozen=True)
class ClosedLoop:
    """A closed loop of the model with a controller.

    Attributes
    ----------
    name : str
        Loop name (the comparison's controller column).
    system : control.InputOutputSystem
        The closed loop (a :class:`control.StateSpace` when linear). Inputs:
        the plant's inputs the controller does not drive (``zg_r, zg_f, e_r,
        e_f, F_tr, F_tf``, and an actuator input the controller leaves free);
        outputs: the plant outputs and the controller's ``u_r``/``u_f``.
    model : MotorcycleModel
        The model the plant comes from (gives the wheelbase).
    controller : control.InputOutputSystem or None
        The controller as joined.
    linear : bool
        Whether ``system`` is a :class:`control.StateSpace`.
    info : dict
        Design data (gains, gamma, weights, the semi-active law).
    """

    name: str
    system: object
    model: MotorcycleModel
    controller: object
    linear: bool
    info: Mapping = field(default_factory=dict)

    def __post_init__(self):
        # Discrete-time systems are not supported yet: every analysis of a
        # loop (poles, road_response, steady state, simulation) assumes dt = 0.
        check_continuous(self.system, f"closed loop {self.name!r}")
        check_continuous(self.controller, f"the controller of closed loop {self.name!r}")

    def poles(self) -> np.ndarray:
        """Closed-loop poles of a linear loop.

        Returns
        -------
        numpy.ndarray
            Eigenvalues of the loop's A matrix [1/s].

        Raises
        ------
        ControlDesignError
            If the loop is nonlinear.
        """
        if not self.linear:
            raise ControlDesignError(f"{self.name} is nonlinear: it has no poles")
        return np.linalg.eigvals(self.system.A)

    def ride_system(self):
        """The linear loop and the plant's parameters.

        The protocol of :func:`motocontrol.frequency.ride_system`, through
        which the ride analyses (:func:`motocontrol.road_response` ...) take
        a closed loop.

        Returns
        -------
        system : control.StateSpace
            The closed loop.
        params : MotorcycleParameters
            The plant's parameters (wheelbase, tire radii).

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


def close_loop(model: MotorcycleModel, controller, *, name: str | None = None,
               outputs: Sequence[str] | None = None, check: bool = True,
               actuator: Actuator | None = None) -> ClosedLoop:
    """Join a controller to the model's ride subsystem by signal names.

    Parameters
    ----------
    model : MotorcycleModel
        The plant's model.
    controller : control.InputOutputSystem
        Inputs: plant output names; outputs: ``u_r`` and/or ``u_f``. Any LTI
        form (a transfer function is realized, names kept) or a
        :func:`control.nlsys`.
    name : str, optional
        Closed-loop name (default the controller's).
    outputs : sequence of str, optional
        Extra plant outputs to expose (ride outputs only).
    check : bool
        Raise :class:`ControlDesignError` if a linear loop is not
        asymptotically stable, or a nonlinear one is not at rest (its
        linearization about zero state and input).
    actuator : Actuator, optional
        The device behind the controller's forces (a linear controller):
        its ``bandwidth_hz`` puts a first-order lag after each command (the
        loop stays a :class:`control.StateSpace`), its ``force_limit`` clips
        each command to ``[-F, F]`` before the lag (the loop becomes
        nonlinear, piecewise linear: simulated exactly by
        :func:`simulate_closed_loop`); its ``stroke_limit`` is reported
        (:func:`~motocontrol.control.actuator_power`, the comparison).
        Kept in ``info["actuator"]``.

    Returns
    -------
    ClosedLoop
        Inputs: the plant inputs the controller does not drive; outputs:
        :data:`PERFORMANCE_OUTPUTS`, the tire loads, the extra outputs and
        the controller's reads, then the actuator forces (with an actuator,
        the forces the device applies).

    Raises
    ------
    TypeError
        If ``controller`` is not a python-control system.
    ValueError
        If the controller names a signal the plant does not have, drives
        an input other than ``u_r``, ``u_f``, or is discrete-time (``dt`` > 0,
        e.g. from :func:`control.c2d`: not supported yet, the message names
        ``dt``).
    ControlDesignError
        If ``check`` and the loop is not stable; if an actuator with a lag
        or a force limit is given with a nonlinear controller; if a force
        limit without a bandwidth meets a controller reading a signal the
        force drives directly (an acceleration: an algebraic loop through
        the saturation).

    See Also
    --------
    passive_loop : the loop with the actuators held at zero.
    motocontrol.control.Actuator : force and stroke limits, bandwidth.
    motocontrol.control.skyhook : an ideal damper law to join.
    motocontrol.control.lqr_design : a full-state optimal controller to join.
    motocontrol.control.hinf_design : an output-feedback controller to join.
    simulate_closed_loop : time response of a loop, linear or not.
    motocontrol.road_response : closed-form random-road response of a linear loop.

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd
    >>> loop = cd.close_loop(mc.build_model(), cd.skyhook(2000.0))
    >>> loop.linear, loop.system.input_labels
    (True, ['zg_r', 'zg_f', 'e_r', 'e_f', 'F_tr', 'F_tf'])
    """
    model = check_model(model)
    if not isinstance(controller, control.InputOutputSystem):
        raise TypeError(f"controller must be a python-control system, got "
                        f"{type(controller).__name__}")
    check_continuous(controller, f"controller {controller.name!r}")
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
    if actuator is not None:
        if not isinstance(actuator, Actuator):
            raise TypeError(f"actuator must be an Actuator or None, got "
                            f"{type(actuator).__name__}")
        if actuator.bandwidth_hz is not None or actuator.force_limit is not None:
            if not linear:
                raise ControlDesignError(
                    f"controller {controller.name!r} is nonlinear: an actuator lag or force "
                    f"limit applies to linear controllers (a semi-active damper takes only a "
                    f"stroke limit)")
            return _actuated_loop(model, plant, controller, exo, outs, name, actuator, check)
    sys = control.interconnect([plant, controller], inputs=exo, outputs=outs,
                               name=name, check_unused=False)
    if linear:
        sys = control.ss(sys)  # a plain StateSpace keeps the signal names
        if check:
            check_stable(name, np.linalg.eigvals(sys.A))
    elif check:
        # A nonlinear controller: its loop must at least be stable at rest
        # (the linearization about zero state and input).
        lin = control.linearize(sys, np.zeros(sys.nstates), np.zeros(sys.ninputs))
        check_stable(f"{name} (linearized at rest)", np.linalg.eigvals(lin.A))
    return ClosedLoop(name, sys, model, controller, linear,
                      {} if actuator is None else {"actuator": actuator})


def _actuated_loop(model, plant, controller, exo, outs, name, actuator, check) -> ClosedLoop:
    """The loop with the actuator's lag and force limit between controller and plant."""
    drive = list(controller.output_labels)
    cmd = [f"{u}_cmd" for u in drive]
    ctrl = control.ss(controller.A, controller.B, controller.C, controller.D,
                      inputs=list(controller.input_labels), outputs=cmd,
                      states=list(controller.state_labels), name=controller.name)
    lagged = actuator.bandwidth_hz is not None
    # the (clipped) command into the lag, or into the plant without a lag
    into = [f"{u}_sat" if lagged else u for u in drive] if not actuator.linear else cmd
    blocks = [plant, ctrl] + ([actuator.lag(i, u) for i, u in zip(into, drive)] if lagged
                              else [])
    info = {"actuator": actuator}
    if actuator.linear:  # a lag only: linear
        if not lagged:
            blocks.append(control.ss([], [], [], np.eye(len(drive)), inputs=cmd, outputs=drive))
        sys = control.ss(control.interconnect(blocks, inputs=exo, outputs=outs, name=name,
                                              check_unused=False))
        if check:
            check_stable(name, np.linalg.eigvals(sys.A))
        return ClosedLoop(name, sys, model, controller, True, info)
    limit = [actuator.force_limit[0 if u == "u_r" else 1] for u in drive]
    lo, hi = -np.asarray(limit), np.asarray(limit)
    sat = control.nlsys(None, lambda t, x, u, p: np.clip(u, lo, hi), inputs=cmd, outputs=into,
                        name="force_limit")
    sys = control.interconnect(blocks + [sat], inputs=exo, outputs=outs, name=name,
                               check_unused=False)
    # the same loop cut at the clipped commands, for the exact piecewise-linear route
    cut_outs = [o for o in outs if o not in into] + cmd
    cut = control.ss(control.interconnect(blocks, inputs=exo + into, outputs=cut_outs,
                                          check_unused=False))
    channels = tuple(SwitchedChannel("saturation", (c,), i, (F,))
                     for c, i, F in zip(cmd, into, limit))
    try:
        info["piecewise"] = PiecewiseLinearLoop(cut, tuple(exo), channels, tuple(outs))
    except ValueError as err:
        raise ControlDesignError(
            f"a force limit without bandwidth_hz on controller {controller.name!r}, which reads "
            f"a signal the actuator force drives directly, makes an algebraic loop through the "
            f"saturation; give the Actuator a bandwidth_hz") from err
    if check:  # unsaturated, the loop is the linear one
        A = info["piecewise"].mode_matrix(tuple(0 for _ in drive))
        check_stable(f"{name} (unsaturated)", np.linalg.eigvals(A))
    return ClosedLoop(name, sys, model, controller, False, info)


def passive_loop(model: MotorcycleModel) -> ClosedLoop:
    """The passive suspension as a :class:`ClosedLoop` (actuators held at zero).

    Parameters
    ----------
    model : MotorcycleModel
        The plant's model.

    Returns
    -------
    ClosedLoop
        Named ``"passive"``, linear, with the outputs of every closed loop.
    """
    zero = control.ss([], [], [], np.zeros((2, 1)), inputs=["z_ddot"], outputs=["u_r", "u_f"],
                      name="passive")
    return close_loop(model, zero, name="passive")


#: The ``method`` values of :func:`simulate_closed_loop`.
SIMULATION_METHODS = ("auto", "nlsys")


def simulate_closed_loop(loop: ClosedLoop, excitations, speed: float, timepts, *,
                         outputs: Sequence[str] | None = None, method: str = "auto",
                         solve_ivp_kwargs: Mapping | None = None) -> control.TimeResponseData:
    """Time response of a closed loop (linear or not) to excitations.

    The inputs are linear between the samples (first-order hold) on every
    route. ``method="auto"``: a linear loop by :func:`control.forced_response`
    (exact); a piecewise-linear loop (the semi-active skyhook,
    :func:`~motocontrol.control.semi_active_skyhook`, or a force-limited
    actuator, :class:`~motocontrol.control.Actuator`) exactly between
    switching instants, each instant the root of the exactly propagated
    switching function (Notes); any other nonlinear loop by
    :func:`control.input_output_response`. ``method="nlsys"`` forces
    :func:`control.input_output_response` on the loop's ``system`` (explicit
    RK45, the step bounded by the sample spacing, rtol 1e-4, atol 1e-7
    unless ``solve_ivp_kwargs`` says otherwise): the cross-check.

    Parameters
    ----------
    loop : ClosedLoop
        The loop, e.g. from :func:`close_loop` or
        :func:`~motocontrol.control.semi_active_skyhook`.
    excitations : Excitation or list of Excitation
        Road profiles and nonuniformities.
    speed : float
        Forward speed [m/s].
    timepts : array_like
        Evenly spaced time points [s].
    outputs : sequence of str, optional
        Output names to keep (default all).
    method : {"auto", "nlsys"}
        The route (above).
    solve_ivp_kwargs : mapping, optional
        With ``method="nlsys"`` (or a nonlinear loop without an exact
        route): options of :func:`scipy.integrate.solve_ivp` replacing the
        defaults ``{"method": "RK45", "max_step": dt, "rtol": 1e-4,
        "atol": 1e-7}``. To agree with the exact route within 1e-6 of each
        output's peak, pass ``{"rtol": 1e-10, "atol": 1e-14}`` (measured
        1e-7 of the peak from a DOP853 and an LSODA solve, several seconds
        per simulated 0.1 s).

    Returns
    -------
    control.TimeResponseData
        Outputs named as the loop's, inputs the loop's exogenous inputs.

    Raises
    ------
    ValueError
        For an unknown ``method`` or output name, or ``solve_ivp_kwargs``
        with a route that integrates nothing.

    Notes
    -----
    The piecewise-linear route: between switching instants the loop is an
    LTI system; each combination of damper (or saturation) regions gets its
    exact first-order-hold discretization (:func:`scipy.linalg.expm`) when
    first entered, and a sample step that ends with a switching function of
    another sign is redone in modal form, where the state at any instant is
    closed form; the instant is found by safeguarded Newton to 1e-12 of the
    step and the step continues in the new mode. It agrees with the
    ``"nlsys"`` route at rtol 1e-10 within 1e-7 of each output's peak on a
    nonuniformity case, and is 100-300 times faster (benchmarks/README.md).

    See Also
    --------
    close_loop : the loops.
    motocontrol.control.semi_active_skyhook : a piecewise-linear loop.
    motocontrol.control.actuator_power : power and energy of a simulated actuator.
    """
    if not isinstance(method, str) or method not in SIMULATION_METHODS:
        raise ValueError(f"method must be one of {SIMULATION_METHODS}, got {method!r}")
    sys = loop.system
    sig = input_signals(excitations, loop.model.params, speed, timepts)
    u = sig.matrix(sys.input_labels)
    step = float(sig.time[1] - sig.time[0])
    fast = loop.info.get("piecewise") if method == "auto" else None
    ode = method == "nlsys" or not (loop.linear or fast is not None)
    if solve_ivp_kwargs is not None and not ode:
        raise ValueError("solve_ivp_kwargs applies to method='nlsys' (or a nonlinear loop "
                         "without an exact route); this route integrates nothing")
    y = None
    if fast is not None:
        try:
            y = fast.simulate(u, step)[0]
        except np.linalg.LinAlgError:
            # a region whose dynamics have no modal form (a controller with an
            # integrator held at a saturated force): integrate instead
            ode = True
    if y is not None:
        pass
    elif not ode:
        y = np.atleast_2d(control.forced_response(sys, sig.time, u).outputs)
    else:
        # explicit RK45 by default; the step is bounded by the sample spacing
        # so that no input sample is skipped (the ring modes near 100 Hz set
        # the stiffness)
        opts = {"method": "RK45", "max_step": step, "rtol": 1e-4, "atol": 1e-7}
        opts.update(solve_ivp_kwargs or {})
        res = control.input_output_response(sys, sig.time, u, solve_ivp_kwargs=opts)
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


def loop_steady_state(loop: ClosedLoop, excitations, speed: float,
                      outputs: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
    """Exact steady state of a linear closed loop under periodic excitations.

    Parameters
    ----------
    loop : ClosedLoop
        A linear loop.
    excitations : Excitation or list of Excitation
        Periodic excitations (nonuniformities).
    speed : float
        Forward speed [m/s].
    outputs : sequence of str
        Loop output names.

    Returns
    -------
    omega : numpy.ndarray
        Line frequencies [rad/s].
    amplitudes : numpy.ndarray
        Complex amplitudes, shape (len(outputs), len(omega)), in each
        output's unit.

    Raises
    ------
    ValueError
        If the loop is nonlinear or an output name is unknown.

    Notes
    -----
    The ring torques T_tr, T_tf drive only the torsional blocks, which are
    not part of the ride loop; they do not change any ride output.
    """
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
