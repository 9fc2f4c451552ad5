"""The one system protocol every analysis takes: the model, a closed loop, a user's system.

:func:`ride_system` / :func:`as_ride_system` give any linear system of the
model as a named :class:`control.StateSpace` with the plant's parameters: a
:class:`~motocontrol.MotorcycleModel`, an object with ``ride_system()`` (a
closed loop of :mod:`motocontrol.control`, optionally with
``ride_response()`` and ``ride_parts()``), or a python-control LTI system
with the model's signal names and ``params``. :func:`system_frf` evaluates
one per unit of the model's inputs (a rate input times ``j omega``, a
discrete system at ``z = exp(j omega dt)``), :func:`lti_frf` any
realization exactly (modal, with direct solves where the sum cancels, as
:mod:`motocontrol.frequency`), and :func:`require_steady_state` is the check
every RMS, comfort and norm result runs first (:mod:`motocontrol.stability`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import control
import numpy as np

from ._validate import check_continuous
from .limits import MODAL_CANCELLATION_LIMIT, MODAL_COND_LIMIT
from .model import MotorcycleModel
from .parameters import MotorcycleParameters
from .signals import GROUND_INPUTS, GROUND_RATE_INPUTS, INPUTS, RATE_OF
from .stability import STABILITY_RTOL, check_steady_state, road_integrators

__all__ = ["ride_system", "as_ride_system", "as_generic_system", "RideSystem", "require_steady_state", "sample_time",
           "system_frf", "static_response", "lti_frf", "ModalForm", "SYSTEM_INPUTS", "TORSIONAL_INPUTS"]


#: Inputs that an excitation may drive but a ride system may lack: the ring
#: torques reach only the torsional blocks (the rotational coordinates of the
#: rims and rings), which the ride subsystem and every closed loop leave out
#: (:meth:`~motocontrol.MotorcycleModel.ride_state_space`); a system without
#: them is taken to be such a system, so they change none of its outputs.
TORSIONAL_INPUTS = ("T_tr", "T_tf")

#: The input names a linear system of the model may have: the model's inputs
#: and the ground and run-out rate inputs (:data:`~motocontrol.signals.RATE_OF`).
SYSTEM_INPUTS = tuple(INPUTS) + tuple(GROUND_RATE_INPUTS)


def ride_system(system, params: MotorcycleParameters | None = None, *,
                allow_discrete: bool = True) -> tuple[control.StateSpace, MotorcycleParameters]:
    """The named linear system and the plant's parameters of any linear system of the model.

    The protocol through which every analysis (:func:`frf`,
    :func:`wheelbase_frf`, :func:`wheelbase_system`,
    :func:`~motocontrol.simulation.steady_state`,
    :func:`~motocontrol.simulation.simulate`, :mod:`motocontrol.ride` ...)
    takes a system other than the open model. Accepted:

    * a :class:`~motocontrol.MotorcycleModel`: ``(model.state_space(),
      model.params)`` (the analyses themselves keep their fast modal paths
      for a model and do not call this);
    * any object with a method ``ride_system()`` returning ``(sys, params)``,
      a ``control.StateSpace`` with the model's signal names and the
      :class:`~motocontrol.parameters.MotorcycleParameters` of its plant (a
      closed loop of :mod:`motocontrol.control` is one);
    * a python-control LTI system (a ``StateSpace``; a ``TransferFunction``
      is realized, names kept), e.g. a user's :func:`control.interconnect`
      result, whose input and output labels are model signal names. It
      carries no plant parameters: ``params`` is then required (the
      wheelbase for the Eq 19 delay, the wheel radii and spin of the
      nonuniformities).

    Every input label must be a model input (:data:`~motocontrol.INPUTS`) or
    a ground/run-out rate input (``zg_r_dot, zg_f_dot, e_r_dot, e_f_dot``,
    :data:`~motocontrol.signals.GROUND_RATE_INPUTS`); a rate input is driven
    by the excitation's rate (``j omega`` times the line amplitude; the
    signal's time derivative in a simulation). Inputs the system lacks are
    not driven: asking for one is an error, except the ring torques
    :data:`TORSIONAL_INPUTS`, which reach only the torsional blocks that a
    ride system leaves out.

    Discrete-time systems (``dt`` > 0, e.g. a sampled-data closed loop or a
    :func:`control.c2d` result) are accepted: their responses are
    evaluated at ``z = exp(j omega dt)`` (a sampled-data closed loop through
    its own ``ride_response()``, exact at the sample instants;
    :func:`as_ride_system`) and they are simulated on their sample grid. A discrete system with an unspecified sample time
    (``dt=True``) is refused: its frequency responses and time grid are
    undefined.

    Parameters
    ----------
    system : MotorcycleModel, object with ``ride_system()``, or control.LTI
        The system.
    params : MotorcycleParameters, optional
        The plant's parameters, required for a raw LTI system and refused
        otherwise (a model or a loop carries its own).
    allow_discrete : bool
        Accept discrete-time systems (default); False refuses them (an
        analysis that has no discrete form).

    Returns
    -------
    sys : control.StateSpace
        The named linear system (continuous, or discrete with ``dt`` > 0).
    params : MotorcycleParameters
        The plant's parameters.

    Raises
    ------
    TypeError
        If ``system`` is none of these, ``params`` is missing for a raw
        LTI system or given with a model or a loop, or is not a
        :class:`~motocontrol.parameters.MotorcycleParameters`.
    ValueError
        If the system has no linear form (``ride_system()`` says why), has
        an input label that is not a model input (named in the message), or
        is discrete with ``dt=True`` (or at all, with ``allow_discrete=False``).
    """
    if isinstance(system, MotorcycleModel) or callable(getattr(system, "ride_system", None)):
        if params is not None:
            raise TypeError(f"params must not be given with a {type(system).__name__}: its "
                            f"parameters come from its plant (params is for a raw "
                            f"python-control system)")
        if isinstance(system, MotorcycleModel):
            # the position form's outputs, named (with tread damping the outputs
            # driven by the input rate have no position-input form)
            return system.state_space(system.proper_outputs), system.params
        sys, params = system.ride_system()
        what = f"{type(system).__name__}.ride_system() system {sys.name!r}"
        if not isinstance(sys, control.StateSpace) or not isinstance(params,
                                                                     MotorcycleParameters):
            raise TypeError(f"{type(system).__name__}.ride_system() must return "
                            f"(control.StateSpace, MotorcycleParameters), got "
                            f"({type(sys).__name__}, {type(params).__name__})")
    elif isinstance(system, control.LTI):
        what = f"system {system.name!r}"
        if params is None:
            raise TypeError(f"params (the plant's MotorcycleParameters) is required for a raw "
                            f"python-control system ({what}): it gives the wheelbase and the "
                            f"wheel geometry; pass params=model.params")
        if not isinstance(params, MotorcycleParameters):
            raise TypeError(f"params must be a MotorcycleParameters, got "
                            f"{type(params).__name__}")
        if isinstance(system, control.StateSpace):
            sys = system
        elif isinstance(system, control.TransferFunction):
            sys = control.ss(system, name=system.name)  # realized, names kept
        else:
            raise TypeError(f"system must be a StateSpace or TransferFunction, got "
                            f"{type(system).__name__} (a frequency response has no "
                            f"realization)")
    else:
        raise TypeError(f"system must be a MotorcycleModel, a linear system of the model "
                        f"(an object with a ride_system() method, such as a closed loop), or "
                        f"a python-control LTI system with the model's signal names, got "
                        f"{type(system).__name__}")
    dt = sys.dt
    if dt is True:
        raise ValueError(f"{what} is discrete-time with an unspecified sample time (dt = "
                         f"True); give it a sample time dt [s] > 0")
    if not allow_discrete:
        check_continuous(sys, what)
    unknown = [u for u in sys.input_labels if u not in SYSTEM_INPUTS]
    if unknown:
        raise ValueError(f"{what} has input(s) {unknown} that are not model inputs; its inputs "
                         f"must be among {', '.join(SYSTEM_INPUTS)}")
    return sys, params


@dataclass(frozen=True)
class RideSystem:
    """A linear system of the model as the analyses use it (:func:`as_ride_system`).

    Attributes
    ----------
    system : control.StateSpace
        The named system (continuous, or discrete with ``dt`` > 0).
    params : MotorcycleParameters
        The plant's parameters.
    response : callable or None
        The object's own frequency response, ``response(omega, outputs,
        inputs)`` (its ``ride_response`` method: a sampled-data closed loop
        answers exactly at the sample instants), or None: the realization
        is evaluated (:func:`lti_frf`).
    parts : tuple of (str, numpy.ndarray)
        The object's parts and their poles (its ``ride_parts`` method, e.g.
        a closed loop's plant and controller), to say where an unstable pole
        comes from; empty for a raw system.
    label : str
        How errors name the system (e.g. ``"ClosedLoop 'skyhook'"``); empty:
        by its system's name.
    """

    system: control.StateSpace
    params: MotorcycleParameters
    response: object = None
    parts: tuple = ()
    label: str = ""

    def check_band(self, omega_max: float) -> None:
        """Refuse frequencies at or above the Nyquist frequency of a bare discrete system.

        A discrete system's response at ``z = exp(j omega dt)`` repeats above
        ``pi/dt``: the analysis would fold the road's or a line's content
        back. A sampled-data closed loop answers for the continuous
        excitation itself (its ``ride_response``) and is not refused.

        Parameters
        ----------
        omega_max : float
            The highest frequency the analysis needs [rad/s].

        Raises
        ------
        ValueError
            Naming the sample time, the Nyquist frequency and the frequency
            needed.
        """
        dt = sample_time(self.system)
        if dt and self.response is None and omega_max >= np.pi / dt:
            raise ValueError(
                f"{self.label or f'system {self.system.name!r}'} is discrete (dt = {dt:g} s): "
                f"its response is defined below the Nyquist frequency {0.5 / dt:g} Hz, and "
                f"the analysis needs {omega_max / (2 * np.pi):.4g} Hz (it would fold the "
                f"content above back); sample faster, or close a sampled-data loop "
                f"(close_loop with a discrete controller), which answers at any frequency")

    def require_steady_state(self, inputs: Sequence[str], outputs: Sequence[str], *,
                             spectrum: str = "continuous", omega=None) -> None:
        """Raise unless the response of ``outputs`` to ``inputs`` settles (:mod:`~motocontrol.stability`).

        Parameters
        ----------
        inputs : sequence of str
            Model input names the analysis drives (a ground input also
            through its rate input, if the system has that instead).
        outputs : sequence of str
            Output labels the analysis reads.
        spectrum : {"continuous", "lines"}
            A random road or a norm, or a line spectrum at ``omega``.
        omega : array_like, optional
            The lines [rad/s].

        Raises
        ------
        UnstableSystemError
            If the system is unstable, or a marginal mode it has is met
            (:func:`~motocontrol.stability.check_steady_state`).
        """
        labels_in, labels_out = list(self.system.input_labels), list(self.system.output_labels)
        cols = sorted({labels_in.index(u) for n in inputs for u in (n, f"{n}_dot")
                       if u in labels_in})
        rows = [labels_out.index(o) for o in outputs if o in labels_out]
        check_steady_state(self.system, cols, rows, what=self.label or f"system {self.system.name!r}",
                           spectrum=spectrum, omega=omega, parts=self.parts)

    def frf(self, omega, outputs: Sequence[str], inputs: Sequence[str], *,
            torsional_zero: bool = False) -> np.ndarray:
        """Response per unit of the model's inputs (:func:`system_frf`).

        Parameters
        ----------
        omega : numpy.ndarray
            Angular frequencies [rad/s], >= 0.
        outputs : sequence of str
            Output labels of the system.
        inputs : sequence of str
            Model input names or the system's own input labels.
        torsional_zero : bool
            As in :func:`system_frf`.

        Returns
        -------
        numpy.ndarray
            Complex response, shape (len(outputs), len(inputs), len(omega)).
        """
        return system_frf(self.system, omega, outputs, inputs, torsional_zero=torsional_zero,
                          response=self.response)


def as_ride_system(system, params: MotorcycleParameters | None = None) -> RideSystem:
    """:func:`ride_system` as a :class:`RideSystem`, with the object's own response if any.

    An object of the protocol may define, besides ``ride_system()``, a
    method ``ride_response(omega, outputs, inputs)`` returning its complex
    response (outputs, inputs, omega) to its own input labels; the analyses
    then use it instead of evaluating the realization (a sampled-data
    closed loop gives its exact sample-instant response that way).

    Parameters
    ----------
    system : MotorcycleModel, object with ``ride_system()``, or control.LTI
        The system.
    params : MotorcycleParameters, optional
        As in :func:`ride_system`.

    Returns
    -------
    RideSystem
        The named system, the plant's parameters and the response method.
    """
    sys, prm = ride_system(system, params)
    response = getattr(system, "ride_response", None)
    parts = getattr(system, "ride_parts", None)
    name = getattr(system, "name", None)
    label = (f"{type(system).__name__} {name!r}" if isinstance(name, str)
             and not isinstance(system, control.LTI) else "")
    return RideSystem(sys, prm, response if callable(response) else None,
                      tuple(parts()) if callable(parts) else (), label)


def require_steady_state(system, inputs: Sequence[str], outputs: Sequence[str], *,
                         spectrum: str = "continuous", omega=None) -> None:
    """Raise unless an analysis' system settles, for a model or a :class:`RideSystem`.

    The check every RMS, comfort, steady-state and norm result runs first
    (:func:`~motocontrol.stability.check_steady_state`). A model is passive
    (never unstable); with zero damping somewhere it has undamped modes,
    which are refused only where the analysis meets them.

    Parameters
    ----------
    system : MotorcycleModel or RideSystem
        The analysis' system.
    inputs : sequence of str
        Model input names driven.
    outputs : sequence of str
        Output names read.
    spectrum : {"continuous", "lines"}
        A random road or a norm, or a line spectrum at ``omega``.
    omega : array_like, optional
        The lines [rad/s].

    Raises
    ------
    UnstableSystemError
        As :func:`~motocontrol.stability.check_steady_state`.
    """
    if isinstance(system, RideSystem):
        system.require_steady_state(inputs, outputs, spectrum=spectrum, omega=omega)
        return
    lam = np.concatenate([b[1] for b in system.modal_blocks])
    if np.all(lam.real < -STABILITY_RTOL * np.maximum(1.0, np.abs(lam))):
        return  # every mode clearly damped: nothing to meet
    names, A, B, C, _, _ = system.realization(list(outputs))
    model_inputs = list(system.inputs)
    sys = control.ss(A, B, C, np.zeros((C.shape[0], B.shape[1])), inputs=model_inputs,
                     outputs=list(names), states=list(system.state_names), name="motorcycle")
    check_steady_state(sys, [model_inputs.index(u) for u in inputs if u in model_inputs],
                       list(range(len(names))), what=f"the model (coupling {system.coupling!r})",
                       spectrum=spectrum,
                       omega=omega)


def as_generic_system(system, params: MotorcycleParameters | None = None) -> RideSystem | None:
    """None for a model without ``params`` (its own fast paths), else :func:`as_ride_system`.

    Parameters
    ----------
    system : MotorcycleModel, object with ``ride_system()``, or control.LTI
        The system.
    params : MotorcycleParameters, optional
        As in :func:`ride_system`.

    Returns
    -------
    RideSystem or None
    """
    if isinstance(system, MotorcycleModel) and params is None:
        return None
    return as_ride_system(system, params)


def sample_time(sys) -> float:
    """Sample time of a python-control system: 0 for continuous time.

    Parameters
    ----------
    sys : control.InputOutputSystem
        The system.

    Returns
    -------
    float
        ``dt`` [s]: 0 for a continuous (or timebase-free, ``dt`` None)
        system, else the sample time.
    """
    dt = sys.dt
    if dt is True:
        raise ValueError(f"system {sys.name!r} has an unspecified sample time (dt = True)")
    return 0.0 if dt is None else float(dt)


def system_frf(sys: control.StateSpace, omega, outputs: Sequence[str],
               inputs: Sequence[str], *, torsional_zero: bool = False,
               response=None) -> np.ndarray:
    """Response of a named linear system per unit of the model's inputs.

    Column ``n`` (a model input name) is the system's response to its input
    ``n`` plus ``j omega`` times its response to the rate input ``n_dot``
    (the rate of a ground or run-out input, :data:`~motocontrol.signals.RATE_OF`),
    whichever it has: per metre of that ground input, whatever realization
    the system uses. Continuous systems are evaluated by :func:`lti_frf`,
    discrete ones at ``z = exp(j omega dt)``.

    Parameters
    ----------
    sys : control.StateSpace
        A system of :func:`ride_system` (named inputs and outputs).
    omega : numpy.ndarray
        Angular frequencies [rad/s], >= 0 (checked by the caller).
    outputs : sequence of str
        Output labels of ``sys``.
    inputs : sequence of str
        Model input names (:data:`~motocontrol.INPUTS`) or the system's own
        input labels.
    torsional_zero : bool
        Give a zero column for a ring torque (:data:`TORSIONAL_INPUTS`) the
        system lacks (an excitation drives it; it reaches only the
        torsional blocks, which a ride system leaves out) instead of raising.
    response : callable, optional
        ``response(omega, outputs, inputs)`` giving the response of
        ``sys``'s outputs to its own input labels, shape (outputs, inputs,
        omega), used instead of evaluating the realization (the
        ``ride_response`` method of an object of the protocol,
        :class:`RideSystem`).

    Returns
    -------
    numpy.ndarray
        Complex response, shape (len(outputs), len(inputs), len(omega)), in
        output unit per input unit.

    Raises
    ------
    ValueError
        For an output the system lacks, or an input it has neither directly
        nor as a rate (named in the message).
    """
    labels_in, labels_out = list(sys.input_labels), list(sys.output_labels)
    missing = [o for o in outputs if o not in labels_out]
    if missing:
        raise ValueError(f"unknown output name(s) {missing}; system {sys.name!r} has "
                         f"{', '.join(labels_out)}")
    # (column, input label index, multiply by j omega)
    parts = []
    for c, n in enumerate(inputs):
        found = False
        if n in labels_in:
            parts.append((c, labels_in.index(n), False))
            found = True
        rate = f"{n}_dot"
        if n in GROUND_INPUTS and rate in labels_in:
            parts.append((c, labels_in.index(rate), True))
            found = True
        if not found and not (torsional_zero and n in TORSIONAL_INPUTS):
            raise ValueError(f"system {sys.name!r} has no input {n!r} (nor its rate); its "
                             f"inputs are {', '.join(labels_in)}")
    w = np.asarray(omega, dtype=float)
    H = np.zeros((len(outputs), len(inputs), w.size), complex)
    if not parts:
        return H
    used = sorted({k for _, k, _ in parts})
    rows = [labels_out.index(o) for o in outputs]
    dt = sample_time(sys)
    ints = road_integrators(sys, dt)
    # a constant line of a system that integrates its road rates: the realization is
    # singular at 0 (the integrators' poles), the response the static one
    dc = (w == 0) if ints.size else np.zeros(w.size, bool)
    live = ~dc
    if live.any():
        wl = w[live]
        if response is not None:
            G = np.asarray(response(wl, [labels_out[r] for r in rows],
                                    [labels_in[k] for k in used]))
        else:
            G = lti_frf(sys.A, sys.B[:, used], sys.C[rows], sys.D[np.ix_(rows, used)], wl,
                        dt=dt)
        for c, k, rate in parts:
            g = G[:, used.index(k)]
            H[:, c, live] += g * (1j * wl)[None, :] if rate else g
    if dc.any():
        S = static_response(sys, rows, ints)  # (rows, inputs), a rate column per m of height
        for c, k, _ in parts:
            H[:, c, dc] += S[:, k][:, None]
    return H


def static_response(sys, rows, integrators) -> np.ndarray:
    """The static response of a system that integrates road rates, per unit input (height).

    At rest the road-height integrators (:func:`~motocontrol.stability.road_integrators`)
    hold the heights ``w`` (their rates are zero) and the other states
    ``x_r`` settle at ``A_rr x_r + A_ri w + B_r f = 0`` (sampled: ``x[k+1] =
    x[k]``, ``(A_rr - I) x_r + ...``); a rate input's column is per metre of its
    height. The realization itself is singular there, its frequency
    response undefined at 0.

    Parameters
    ----------
    sys : control.StateSpace
        The system.
    rows : sequence of int
        Its output rows.
    integrators : numpy.ndarray
        The integrator states (:func:`~motocontrol.stability.road_integrators`).

    Returns
    -------
    numpy.ndarray
        Real, shape (len(rows), sys.ninputs), output unit per input unit (a
        rate input: per metre of its height).
    """
    rest = np.setdiff1d(np.arange(sys.nstates), integrators)
    A, B = np.asarray(sys.A), np.asarray(sys.B)
    C, D = np.asarray(sys.C)[list(rows)], np.asarray(sys.D)[list(rows)]
    dt = sample_time(sys)
    M = A[np.ix_(rest, rest)] - (np.eye(rest.size) if dt else 0.0)
    H = np.zeros((len(rows), sys.ninputs))
    for j, u in enumerate(sys.input_labels):
        held = [k for k in integrators if B[k, j] != 0]
        if u in RATE_OF and held:  # the height's integrator holds the height: w = 1
            # (continuous: the state is the integral of the rate input, B its scale)
            unit = 1.0 if dt else B[held[0], j]
            drive, direct = A[rest][:, held[0]] / unit, C[:, held[0]] / unit
        elif u in RATE_OF:  # no static path from this height
            continue
        else:
            drive, direct = B[rest, j], D[:, j]
        H[:, j] = direct - C[:, rest] @ np.linalg.solve(M, drive)
    return H


def lti_frf(A, B, C, D, w: np.ndarray, dt: float = 0.0) -> np.ndarray:
    """Frequency response C (j w I - A)^-1 B + D of any realization (or at z = exp(j w dt)).

    Modal superposition when the eigenvector matrix is well conditioned
    (condition number under the same limit as :func:`frf_array` uses),
    with batched linear solves at the frequencies where the modal sum
    cancels (the same check as :func:`frf_array`, module notes); batched
    solves everywhere otherwise. Exact to round-off at every frequency up
    to :data:`MAX_OMEGA`. A discrete-time realization (``dt`` > 0) is
    evaluated the same way with ``j w`` replaced by ``z = exp(j w dt)``,
    ``C (z I - A)^-1 B + D``: its response to the sampled sinusoid
    ``exp(j w k dt)`` (what :meth:`control.StateSpace.frequency_response`
    gives).

    Parameters
    ----------
    A, B, C, D : numpy.ndarray
        State-space matrices (n x n, n x m, p x n, p x m).
    w : numpy.ndarray
        Angular frequencies [rad/s] (checked by the callers, see
        :func:`check_omega`).
    dt : float
        Sample time [s] of a discrete-time realization; 0 (default) for
        continuous time.

    Returns
    -------
    numpy.ndarray
        Complex response, shape (p, m, len(w)).
    """
    return ModalForm(A, dt).frf(B, C, D, w)


class ModalForm:
    """A state matrix's eigen-decomposition, kept for many frequency responses.

    :func:`lti_frf` of one realization is ``ModalForm(A, dt).frf(B, C, D,
    w)``; a study that evaluates the same loop on several grids and
    channels (the road, the disk margin) decomposes ``A`` once.

    Parameters
    ----------
    A : array_like
        State matrix (n x n).
    dt : float
        Sample time [s] of a discrete-time realization; 0 for continuous time.

    Attributes
    ----------
    poles : numpy.ndarray
        The eigenvalues of ``A`` (complex).
    modal : bool
        Whether the eigenvectors are well conditioned (condition number
        under :data:`~motocontrol.limits.MODAL_COND_LIMIT`): the modal sum is
        then used, else solves at every frequency.
    """

    def __init__(self, A, dt: float = 0.0):
        self.A = np.asarray(A, dtype=float)
        self.dt = float(dt)
        n = self.A.shape[0]
        if n == 0:
            self.poles, self._V, self.modal = np.zeros(0, complex), None, True
            return
        self.poles, self._V = np.linalg.eig(self.A)
        self.modal = bool(np.linalg.cond(self._V) < MODAL_COND_LIMIT)
        # V^-1, once: each response's W B = V^-1 B is then one small product. Not LU
        # factors and a back substitution per response: with a threaded OpenBLAS
        # (the default) that small triangular solve after the large products below
        # waits about 1 ms for the BLAS threads, which made a population study
        # three times slower than with one BLAS thread.
        self._Vinv = np.linalg.inv(self._V) if self.modal else None

    def frf(self, B, C, D, w) -> np.ndarray:
        """``C (s I - A)^-1 B + D`` at ``s = j w`` (``z = exp(j w dt)``), shape (p, m, len(w)).

        Parameters
        ----------
        B, C, D : array_like
            Input, output and feed-through matrices (n x m, p x n, p x m).
        w : numpy.ndarray
            Angular frequencies [rad/s] (checked by the callers).

        Returns
        -------
        numpy.ndarray
            The complex response.
        """
        A = self.A
        B, C, D = (np.asarray(X, dtype=float) for X in (B, C, D))
        w = np.asarray(w, dtype=float)
        s = np.exp(1j * w * self.dt) if self.dt else 1j * w
        p, m, n = C.shape[0], B.shape[1], A.shape[0]
        if n == 0:
            return np.broadcast_to(D[..., None], (p, m, len(w))).astype(complex)
        lam, V = self.poles, self._V
        if self.modal:
            CV = C @ V
            WB = self._Vinv @ B
            with np.errstate(divide="ignore", invalid="ignore"):
                G = 1.0 / (s[None, :] - lam[:, None])  # (modes, w)
            R = np.einsum("om,mi->oim", CV, WB).reshape(-1, n)  # residues
            hit = ~np.isfinite(G)  # a frequency exactly on an (undamped) pole
            if hit.any():
                # a mode the inputs do not reach or the outputs do not see (its residues
                # vanish to rounding) adds nothing there; a reached one stays infinite
                r_mode = np.abs(R).max(axis=0)
                silent = r_mode <= 1e-12 * max(float(r_mode.max()), np.finfo(float).tiny)
                G[hit & silent[:, None]] = 0.0
            H = (R @ G).reshape(p, m, len(w)) + D[..., None]
            bound = (np.abs(R) @ np.abs(G)).reshape(p, m, len(w))
            peak = np.abs(H).max(axis=2, keepdims=True)
            bad = np.flatnonzero(np.any(bound > MODAL_CANCELLATION_LIMIT * peak, axis=(0, 1)))
        else:
            H = np.empty((p, m, len(w)), complex)
            bad = np.arange(len(w))
        if bad.size:
            X = np.linalg.solve(s[bad, None, None] * np.eye(n) - A,
                                np.broadcast_to(B, (bad.size,) + B.shape))
            H[:, :, bad] = np.moveaxis(C @ X + D, 0, -1)
        return H

