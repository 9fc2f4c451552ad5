"""Forced time responses and exact steady-state harmonic responses.

* :func:`simulate` runs :func:`control.forced_response` on the model's
  :class:`control.StateSpace` for the summed input signals of a list of
  excitations and returns a :class:`control.TimeResponseData` with named
  signals. Outputs that respond to the input rate (nonzero tread damping)
  get that term added exactly from the excitations' analytic rates.
* :func:`steady_state` gives, without time stepping, each output's complex
  amplitude at every excitation frequency and its RMS, by evaluating the
  exact frequency response at the harmonics (:func:`~motocontrol.frequency.frf_array`).
  :func:`steady_state_sweep` does it for many speeds in one evaluation.

With the paper's zero tire damping the torsional and ring modes hardly decay,
so a forced response started from rest keeps ringing at those frequencies
on top of the steady state; the steady state needs no damping.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import control
import numpy as np

from ._validate import check_finite_result, check_speed, real_array
from .units import to_kmh
from .excitation import check_time_grid, collect_harmonics, input_signals
from .frequency import frf_array
from .model import MotorcycleModel
from .signals import GROUND_INPUTS, INPUTS, SIGNALS
from .model import check_model as _check_model

__all__ = ["simulate", "steady_state", "steady_state_sweep", "SteadyStateResponse",
           "line_spectrum_rms"]


def _default_outputs(model: MotorcycleModel, outputs):
    if outputs is None:
        return model.outputs.names
    return model.check_outputs(outputs)


def simulate(model: MotorcycleModel, excitations, speed: float, timepts,
             outputs: Sequence[str] | None = None, x0=None) -> control.TimeResponseData:
    """Forced time response to excitations at a forward speed.

    Parameters
    ----------
    model : MotorcycleModel
        The model (see :func:`~motocontrol.model.build_model`).
    excitations : Excitation or list of Excitation
        Nonuniformities and/or a road profile; their signals add.
    speed : float
        Forward speed U [m/s], positive.
    timepts : array_like
        Evenly spaced, increasing time points [s].
    outputs : sequence of str, optional
        Output names (default: every output of the model).
    x0 : array_like, optional
        Initial state (20 values, the state vector of
        :meth:`~motocontrol.MotorcycleModel.state_space`); default rest.

    Returns
    -------
    control.TimeResponseData
        Named outputs, states and inputs, signals in rows and time in
        columns (never squeezed: ``outputs`` is (n_outputs, n_time)).

    Notes
    -----
    :func:`control.forced_response` holds the inputs linear between samples;
    choose a step well below the period of the fastest excitation (for
    the out-of-roundness, 2 U/R).

    See Also
    --------
    motocontrol.simulation.steady_state : Exact periodic steady state, without time stepping.
    motocontrol.simulation.steady_state_sweep : Steady states over many speeds.
    motocontrol.excitation.input_signals : The summed input signals that drive the model.
    motocontrol.ride.road_response : Time response and ride comfort on a road profile.

    Examples
    --------
    >>> import numpy as np
    >>> import motocontrol as mc
    >>> res = mc.simulate(mc.build_model(), mc.MassImbalance(0.1, "front"), mc.kmh(80),
    ...                   np.arange(0, 1, 1e-3), outputs=["z_ddot"])
    >>> res.output_labels, res.outputs.shape
    (['z_ddot'], (1, 1000))
    """
    model = _check_model(model)
    U = check_speed(speed)
    t = check_time_grid(timepts)
    outputs = _default_outputs(model, outputs)
    sig = input_signals(excitations, model.params, U, t)
    names, A, B, C, D, E = model.realization(outputs)
    sys = control.ss(A, B, C, D, inputs=list(INPUTS), outputs=list(names),
                     states=list(model.state_names), name="motorcycle")
    u = sig.matrix(INPUTS)
    if x0 is None:
        x0 = np.zeros(sys.nstates)
    else:
        x0 = real_array(x0, "x0 (initial state)").astype(float)
        if x0.shape != (sys.nstates,) or not np.all(np.isfinite(x0)):
            raise ValueError(f"x0 must be {sys.nstates} finite state values "
                             f"({', '.join(model.state_names)}), got shape {x0.shape}")
    res = control.forced_response(sys, t, u, initial_state=x0, return_states=True)
    y = np.atleast_2d(res.outputs).copy()
    if np.any(E):
        gcols = [INPUTS.index(n) for n in GROUND_INPUTS]
        y += E[:, gcols] @ sig.rate_matrix(GROUND_INPUTS)
    check_finite_result(y, "simulated outputs", _inputs_text(model, excitations, U))
    return control.TimeResponseData(
        t, y, res.states, u, output_labels=list(names),
        state_labels=list(model.state_names), input_labels=list(INPUTS),
        sysname=f"motorcycle at {to_kmh(U):.4g} km/h",
        title=f"Forced response at U = {to_kmh(U):.4g} km/h ({U:.4g} m/s)",
        issiso=False, squeeze=False, return_x=True)


@dataclass(frozen=True)
class SteadyStateResponse:
    """Exact periodic steady state of the model under periodic excitations.

    Every output is ``y(t) = Re(sum_k Y_k exp(j omega_k t))``.

    Attributes
    ----------
    speed : float
        Forward speed U [m/s].
    outputs : tuple of str
        Output names (rows).
    omega : numpy.ndarray
        Line frequencies [rad/s], ascending; 0 for a constant part.
    amplitudes : numpy.ndarray
        Complex amplitudes Y_k, shape (len(outputs), len(omega)).
    """

    speed: float
    outputs: tuple[str, ...]
    omega: np.ndarray
    amplitudes: np.ndarray

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Line frequencies [Hz]."""
        return self.omega / (2 * np.pi)

    @property
    def rms(self) -> np.ndarray:
        """RMS of each output over a period, constant part included."""
        return line_spectrum_rms(self.omega, self.amplitudes)

    @property
    def rms_ac(self) -> np.ndarray:
        """RMS of each output without its constant part."""
        ac = self.omega > 0
        return line_spectrum_rms(self.omega[ac], self.amplitudes[:, ac])

    def __getitem__(self, output: str) -> np.ndarray:
        """Complex amplitudes of one output.

        Parameters
        ----------
        output : str
            An output name in :attr:`outputs`.

        Returns
        -------
        numpy.ndarray
            Y_k per line of :attr:`omega`, in the output's unit.
        """
        return self.amplitudes[self._row(output)]

    def _row(self, output: str) -> int:
        if output not in self.outputs:
            raise ValueError(f"unknown output {output!r}; this response has: "
                             f"{', '.join(self.outputs)}")
        return self.outputs.index(output)

    def rms_of(self, output: str) -> float:
        """RMS of one output (constant part included).

        Parameters
        ----------
        output : str
            An output name in :attr:`outputs`.

        Returns
        -------
        float
            RMS over a period, in the output's unit (e.g. [m/s^2]).

        Raises
        ------
        ValueError
            For an output this response does not hold.
        """
        return float(self.rms[self._row(output)])

    def signal(self, timepts, outputs: Sequence[str] | None = None) -> np.ndarray:
        """The steady-state waveform on a time grid [s]: shape (outputs, time).

        Parameters
        ----------
        timepts : array_like
            Time points [s] (any grid; t = 0 is the phase reference of
            :attr:`amplitudes`).
        outputs : sequence of str, optional
            Outputs to evaluate, in this order (default all, in
            :attr:`outputs` order).

        Returns
        -------
        numpy.ndarray
            ``y(t) = Re(sum_k Y_k exp(j omega_k t))``, shape
            (len(outputs), len(timepts)), each row in its output's unit.
        """
        t = real_array(timepts, "timepts [s]").astype(float)
        rows = range(len(self.outputs)) if outputs is None else [self._row(o) for o in outputs]
        ph = np.exp(1j * self.omega[:, None] * t[None, :])
        return np.real(self.amplitudes[list(rows)] @ ph)

    def to_pandas(self):
        """The line spectrum as a table, one row per output and line.

        Returns
        -------
        pandas.DataFrame
            Columns ``output``, ``unit``, ``frequency_hz``, ``amplitude``
            (``|Y_k|`` in the output's unit), ``phase_rad`` (of ``Y_k``, the
            phase of ``Y_k exp(j omega_k t)`` at t = 0) and ``rms`` (the
            output's RMS over a period, constant part included, repeated on
            its rows).

        Examples
        --------
        >>> import motocontrol as mc
        >>> ss = mc.steady_state(mc.build_model(), mc.Eccentricity(0.002, "front"),
        ...                      mc.kmh(80), outputs=["z_ddot"])
        >>> ss.to_pandas().columns.tolist()
        ['output', 'unit', 'frequency_hz', 'amplitude', 'phase_rad', 'rms']
        """
        import pandas as pd

        rows = []
        for i, o in enumerate(self.outputs):
            unit = SIGNALS[o].unit if o in SIGNALS else ""
            for f, a in zip(self.frequencies_hz, self.amplitudes[i]):
                rows.append((o, unit, float(f), float(abs(a)), float(np.angle(a)),
                             float(self.rms[i])))
        return pd.DataFrame(rows, columns=["output", "unit", "frequency_hz", "amplitude",
                                           "phase_rad", "rms"])

    def plot(self, outputs: Sequence[str] | None = None, **kwargs):
        """Stem plot of the line spectrum, one panel per output.

        Parameters
        ----------
        outputs : sequence of str, optional
            Outputs to draw (default all of this response's).
        **kwargs
            Passed to :func:`motocontrol.plotting.line_spectrum_plot`.

        Returns
        -------
        control.ControlPlot
            One axes per output.
        """
        from .plotting import line_spectrum_plot

        return line_spectrum_plot([self], list(self.outputs if outputs is None else outputs),
                                  **kwargs)

    def table(self) -> str:
        """Text table: output, RMS and the amplitude of each line.

        Returns
        -------
        str
            A header, then one row per output: its name, RMS and ``|Y_k|``
            at each line frequency [Hz], in the output's unit.
        """
        from ._text import text_table

        head = ["output", "RMS"] + [f"|Y| @ {f:.2f} Hz" for f in self.frequencies_hz]
        rows = [[o, f"{r:.4g}"] + [f"{abs(a):.4g}" for a in amp]
                for o, r, amp in zip(self.outputs, self.rms, self.amplitudes)]
        return text_table(head, rows, right=range(1, len(head)))


def line_spectrum_rms(omega, amplitudes) -> np.ndarray:
    """RMS of a sum of sinusoids at distinct frequencies (a line spectrum).

    ``y(t) = sum_k Re(Y_k exp(j omega_k t))`` has the mean square
    ``sum_k |Y_k|^2 / 2`` over its period, a line at ``omega_k = 0`` (a
    constant) counting ``|Y_k|^2``: the lines are orthogonal over the
    common period.

    Parameters
    ----------
    omega : array_like
        Line frequencies [rad/s], distinct and >= 0, shape (lines,).
    amplitudes : array_like
        Complex (or real) amplitudes, shape (..., lines), in the signal's unit.

    Returns
    -------
    numpy.ndarray
        The RMS, shape (...), in the signal's unit.

    Examples
    --------
    >>> float(line_spectrum_rms([10.0], [2.0]))  # 2 sin: 2 / sqrt(2)
    1.4142135623730951
    """
    omega = np.asarray(omega, dtype=float)
    power = np.where(omega > 0, 0.5, 1.0) * np.abs(np.asarray(amplitudes)) ** 2
    return np.sqrt(power.sum(axis=-1))


def steady_state(model: MotorcycleModel, excitations, speed: float,
                 outputs: Sequence[str] | None = None) -> SteadyStateResponse:
    """Exact steady-state response to periodic excitations, without time stepping.

    Parameters
    ----------
    model : MotorcycleModel
        The model (see :func:`~motocontrol.model.build_model`).
    excitations : Excitation or list of Excitation
        Periodic ones (MassImbalance, Eccentricity, OutOfRoundness).
    speed : float
        Forward speed U [m/s], positive.
    outputs : sequence of str, optional
        Default: every output (the improper ones included, exactly).

    Returns
    -------
    SteadyStateResponse
        Line frequencies [rad/s] and each output's complex amplitudes (in
        its unit) at them, with the RMS.

    See Also
    --------
    motocontrol.simulation.simulate : Forced time response, transients included.
    motocontrol.simulation.steady_state_sweep : The steady state over many speeds at once.
    motocontrol.frequency.frf_array : The frequency responses evaluated at the lines.
    motocontrol.ride.nonuniformity_comfort : Ride comfort of the steady state (ISO 2631).

    Examples
    --------
    >>> import motocontrol as mc
    >>> ss = mc.steady_state(mc.build_model(), mc.OutOfRoundness(1.01 * 0.3513, 0.3513, "front"),
    ...                      mc.kmh(80), outputs=["z_ddot"])
    >>> round(float(ss.frequencies_hz[1]), 2)   # twice the wheel spin
    20.14
    """
    model = _check_model(model)
    U = check_speed(speed)
    outputs = _default_outputs(model, outputs)
    omega, amp_in = collect_harmonics(excitations, model.params, U)
    Y = _line_response(model, omega, amp_in, outputs)
    check_finite_result(Y, "steady-state amplitudes", _inputs_text(model, excitations, U))
    return SteadyStateResponse(U, tuple(outputs), omega, Y)


def _line_response(model, omega, amp_in, outputs) -> np.ndarray:
    """Output amplitudes (out, line) of input lines (INPUTS, line); exactly 0 for zero lines."""
    used = np.flatnonzero(np.any(amp_in != 0, axis=1))
    if omega.size == 0 or used.size == 0:  # no lines, or zero-amplitude excitations only
        return np.zeros((len(outputs), omega.size), complex)
    H, _, _ = frf_array(model, omega, outputs, [INPUTS[i] for i in used])  # (out, in, line)
    return np.einsum("oik,ik->ok", H, amp_in[used])


def _inputs_text(model, excitations, speed) -> str:
    """The inputs of a result, for the error of the final finiteness check."""
    return f"the excitations {excitations!r} at U = {speed:g} m/s on the model {model!r}"


def steady_state_sweep(model: MotorcycleModel, excitations, speeds,
                       outputs: Sequence[str] | None = None) -> tuple[np.ndarray, list]:
    """Steady states over many speeds, all lines in one frequency-response evaluation.

    Parameters
    ----------
    model : MotorcycleModel
        The model (see :func:`~motocontrol.model.build_model`).
    excitations : Excitation or list of Excitation
        Periodic ones.
    speeds : array_like
        Forward speeds U [m/s], positive.
    outputs : sequence of str, optional
        Default: every output (the improper ones included, exactly).

    Returns
    -------
    rms : numpy.ndarray
        RMS per speed and output, shape (len(speeds), len(outputs)).
    responses : list of SteadyStateResponse
        One per speed.

    See Also
    --------
    motocontrol.simulation.steady_state : The steady state at one speed.
    motocontrol.ride.comfort_map : Ride comfort of nonuniformities over speed.
    """
    model = _check_model(model)
    U = np.atleast_1d(real_array(speeds, "speeds [m/s]").astype(float))
    if U.ndim != 1 or U.size == 0:
        raise ValueError("speeds [m/s] must be a non-empty 1-D array")
    outputs = _default_outputs(model, outputs)
    per = [collect_harmonics(excitations, model.params, check_speed(float(u))) for u in U]
    counts = [p[0].size for p in per]
    if sum(counts) == 0:
        empty = np.zeros((len(outputs), 0), complex)
        return np.zeros((U.size, len(outputs))), [
            SteadyStateResponse(float(u), tuple(outputs), np.zeros(0), empty) for u in U]
    omega = np.concatenate([p[0] for p in per])
    amp_in = np.concatenate([p[1] for p in per], axis=1)
    Y = _line_response(model, omega, amp_in, outputs)
    check_finite_result(Y, "steady-state amplitudes",
                        f"the excitations {excitations!r} at the speeds {U.tolist()!r} m/s "
                        f"on the model {model!r}")
    out, start = [], 0
    for u, c in zip(U, counts):
        out.append(SteadyStateResponse(float(u), tuple(outputs), omega[start:start + c],
                                       Y[:, start:start + c]))
        start += c
    rms = np.array([r.rms for r in out])
    return rms, out
