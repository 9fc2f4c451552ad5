"""Figures: Bode/FRF, the paper's Fig 2, pole-zero maps, time responses, line spectra.

Every function draws data it is given (or computes it with a thin call to the
library and then draws) and returns the :class:`matplotlib.figure.Figure`;
the axes are ``fig.axes`` in the order each docstring states. Nothing here
calls ``plt.show()`` or chooses a backend: call ``fig.savefig(...)`` or
``plt.show()`` yourself. New figures are made with :func:`matplotlib.pyplot.figure`
(so ``plt.show()`` and notebooks display them; close them with
``plt.close(fig)``); pass ``fig=`` to draw into a figure of your own instead.

Conventions
-----------
* Frequency axes are in Hz (the library's ``omega`` arguments stay in rad/s,
  as in python-control).
* Magnitudes are plotted on a logarithmic axis in the channel's own unit
  (output unit over input unit, e.g. ``(m/s^2)/m``) by default;
  ``magnitude="dB"`` plots ``20 log10 |H|`` in dB re 1 of that unit.
* Phases are in degrees, wrapped to (-180, 180] unless ``unwrap_phase=True``
  (the exact wheelbase delay turns an unwrapped phase into thousands of degrees).
* Units are written in brackets, ASCII style: ``[Hz]``, ``[m/s^2]``, ``[deg]``.
* A signal's unit comes from the model's output table
  (:attr:`motocontrol.MotorcycleModel.outputs`) and the input table below; a
  signal of your own (e.g. from :func:`control.interconnect`) can be given a
  unit with ``units={"name": "unit"}``, and is labelled ``[?]`` otherwise.
"""

from __future__ import annotations

import functools
import math
import numbers
from typing import Mapping, Sequence

import control
import matplotlib.pyplot as plt
import numpy as np

from ..frequency import check_omega, frf, wheelbase_frf, wheelbase_system
from ..signals import ROAD_INPUT
from ..model import MotorcycleModel
from ..signals import INPUTS
from ..signals import INPUT_UNITS
from ..simulation import SteadyStateResponse

__all__ = [
    "bode_plot",
    "fig2_plot",
    "pole_zero_plot",
    "time_response_plot",
    "line_spectrum_plot",
    "fig11b_plot",
    "fig9_plot",
    "comfort_map_plot",
    "INPUT_UNITS",
]

#: Unit of each model input (and of the single road input of the wheelbase functions).

#: Default frequency band of the FRF plots [Hz] (the paper's Fig 2 range).
DEFAULT_FREQ_RANGE_HZ = (0.5, 100.0)

_MAX_CHANNELS = 16
_MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")


# --------------------------------------------------------------------- helpers
@functools.lru_cache(maxsize=None)
def _default_output_units() -> dict:
    # Output names and units do not depend on the parameter values.
    from ..model import build_model

    out = build_model().outputs
    return dict(zip(out.names, out.units))


def _unit(name: str, units: Mapping[str, str] | None = None) -> str:
    if units and name in units:
        return units[name]
    if name in INPUT_UNITS:
        return INPUT_UNITS[name]
    return _default_output_units().get(name, "?")


def _ratio_unit(out_unit: str, in_unit: str) -> str:
    def wrap(u: str) -> str:
        return f"({u})" if ("/" in u or " " in u) else u

    return f"{wrap(out_unit)}/{wrap(in_unit)}"


def _new_figure(fig, figsize):
    if fig is None:
        return plt.figure(figsize=figsize, layout="constrained")
    if not hasattr(fig, "subplots") or not hasattr(fig, "axes"):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    if fig.axes:
        raise ValueError("fig must be an empty Figure (it already has axes)")
    return fig


def _names(value, what: str) -> tuple[str, ...] | None:
    if value is None:
        return None
    if isinstance(value, str):
        return (value,)
    value = tuple(value)
    if not value or not all(isinstance(v, str) for v in value):
        raise TypeError(f"{what} must be a signal name or a non-empty sequence of names, "
                        f"got {value!r}")
    return value


def _frdata(frd: control.FrequencyResponseData) -> np.ndarray:
    data = getattr(frd, "frdata", None)  # python-control >= 0.10.2
    if data is None:  # pragma: no cover - older python-control
        data = frd.fresp
    return np.asarray(data)


def _omega_grid(omega, freq_range_hz, n_points) -> np.ndarray:
    if omega is not None:
        if freq_range_hz is not None:
            raise TypeError("give either omega [rad/s] or freq_range_hz [Hz], not both")
        return check_omega(omega)
    lo, hi = DEFAULT_FREQ_RANGE_HZ if freq_range_hz is None else freq_range_hz
    if not (isinstance(lo, numbers.Real) and isinstance(hi, numbers.Real)
            and math.isfinite(lo) and math.isfinite(hi) and 0 < lo < hi):
        raise ValueError(f"freq_range_hz [Hz] must be (low, high) with 0 < low < high, "
                         f"got {freq_range_hz!r}")
    if isinstance(n_points, bool) or not isinstance(n_points, numbers.Integral) or n_points < 2:
        raise ValueError(f"n_points must be an integer >= 2, got {n_points!r}")
    return 2 * np.pi * np.logspace(np.log10(lo), np.log10(hi), int(n_points))


def _check_magnitude(magnitude: str) -> str:
    if magnitude not in ("log", "dB"):
        raise ValueError(f"magnitude must be 'log' or 'dB', got {magnitude!r}")
    return magnitude


def _index(labels: Sequence[str], name: str, kind: str, where: str) -> int:
    labels = list(labels)
    if name not in labels:
        raise ValueError(f"unknown {kind} name {name!r} in {where}; it has: {', '.join(labels)}")
    return labels.index(name)


def _channels(system, outputs, inputs, omega) -> tuple[np.ndarray, dict, tuple, tuple]:
    """Frequencies [rad/s] and {(output, input): complex response} of one system."""
    if isinstance(system, control.FrequencyResponseData):
        if omega is not None:
            raise ValueError("a FrequencyResponseData carries its own frequencies: give "
                             "omega/freq_range_hz only for models and LTI systems")
        w = np.asarray(system.omega, dtype=float)
        data = _frdata(system)
        outs = outputs or tuple(system.output_labels)
        ins = inputs or tuple(system.input_labels)
        res = {}
        for o in outs:
            i_o = _index(system.output_labels, o, "output", "the frequency response")
            for i in ins:
                i_i = _index(system.input_labels, i, "input", "the frequency response")
                res[(o, i)] = data[i_o, i_i]
        return w, res, outs, ins
    if isinstance(system, MotorcycleModel):
        if outputs is None or inputs is None:
            raise ValueError("choose outputs and inputs to plot for a MotorcycleModel "
                             f"(e.g. outputs=['z_saddle_ddot'], inputs=['zg_r', 'zg_f'])")
        # frf raises ValueError for an unknown output or input name.
        return _channels(frf(system, omega, outputs, inputs), outputs, inputs, None)
    if isinstance(system, control.LTI):
        outs = outputs or tuple(system.output_labels)
        ins = inputs or tuple(system.input_labels)
        oi = [_index(system.output_labels, o, "output", f"system {system.name!r}") for o in outs]
        ii = [_index(system.input_labels, i, "input", f"system {system.name!r}") for i in ins]
        if isinstance(system, control.StateSpace):
            sub = control.ss(system.A, system.B[:, ii], system.C[oi], system.D[np.ix_(oi, ii)],
                             inputs=list(ins), outputs=list(outs))
        else:
            sub = system
        resp = control.frequency_response(sub, omega, squeeze=False)
        return _channels(resp, outs, ins, None)
    raise TypeError("system must be a MotorcycleModel, a control.FrequencyResponseData or a "
                    f"control LTI system, got {type(system).__name__}")


def _as_list(value) -> list:
    if isinstance(value, (list, tuple)):
        return list(value)
    return [value]


def _labels(labels, n: int, default) -> list[str]:
    if labels is None:
        return [default(i) for i in range(n)]
    labels = [labels] if isinstance(labels, str) else list(labels)
    if len(labels) != n:
        raise ValueError(f"labels must have one entry per curve ({n}), got {len(labels)}")
    return [str(x) for x in labels]


# ------------------------------------------------------------------ Bode plot
def bode_plot(systems, outputs: Sequence[str] | str | None = None,
              inputs: Sequence[str] | str | None = None, omega=None, *,
              freq_range_hz: tuple[float, float] | None = None, n_points: int = 1000,
              labels: Sequence[str] | None = None, magnitude: str = "log",
              phase: bool = True, unwrap_phase: bool = False,
              units: Mapping[str, str] | None = None, title: str | None = None, fig=None):
    """Bode plot of chosen channels: magnitude and phase [deg] against frequency [Hz].

    Parameters
    ----------
    systems : MotorcycleModel, control.FrequencyResponseData, control LTI, or a list of them
        What to plot. A model is evaluated exactly with :func:`~motocontrol.frf`;
        a FrequencyResponseData (e.g. from :func:`~motocontrol.frf` or the
        exact-delay :func:`~motocontrol.wheelbase_frf`) is drawn at its own
        frequencies; an LTI system (e.g. the Pade :func:`~motocontrol.wheelbase_system`
        or a closed loop) with :func:`control.frequency_response`. Several
        systems are overlaid, one line each per axes; they must all have the
        chosen channels.
    outputs, inputs : str or sequence of str, optional
        Channels to plot: one magnitude (and phase) row per output, one
        column per input. Default: every channel of the first system
        (required for a model). At most 16 channels.
    omega : array_like, optional
        Angular frequencies [rad/s], positive, for models and LTI systems.
    freq_range_hz : (float, float), optional
        Instead of ``omega``: band [Hz], sampled log-evenly with ``n_points``
        points (default 0.5-100 Hz, the paper's Fig 2 range).
    n_points : int
        Points of the ``freq_range_hz`` grid.
    labels : sequence of str, optional
        Legend entry per system (a legend is drawn for more than one).
    magnitude : {"log", "dB"}
        ``"log"``: ``|H|`` on a log axis in the channel's unit; ``"dB"``:
        ``20 log10 |H|`` [dB re 1 channel unit].
    phase : bool
        Draw the phase rows.
    unwrap_phase : bool
        Unwrap the phase along frequency instead of wrapping to (-180, 180].
    units : dict of str to str, optional
        Units of signals the library does not know.
    title : str, optional
        Figure title (default names the channels).
    fig : matplotlib.figure.Figure, optional
        Empty figure to draw into.

    Returns
    -------
    matplotlib.figure.Figure
        Axes in ``fig.axes`` row by row: for each output a magnitude row and
        (with ``phase``) a phase row, one column per input. Zero response
        (a channel the input cannot reach) is left blank on the log axis.
        The rows share the frequency axis, labelled on the bottom row.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import motocontrol as mc
    >>> fig = mc.plotting.bode_plot(mc.build_model(), ["z_ddot"], ["zg_r", "zg_f"])
    >>> len(fig.axes)        # magnitude and phase for each of the two channels
    4
    >>> plt.close(fig)
    """
    magnitude = _check_magnitude(magnitude)
    outputs, inputs = _names(outputs, "outputs"), _names(inputs, "inputs")
    systems = _as_list(systems)
    if not systems:
        raise ValueError("systems must not be empty")
    needs_grid = any(not isinstance(s, control.FrequencyResponseData) for s in systems)
    w_grid = _omega_grid(omega, freq_range_hz, n_points) if needs_grid else None
    if not needs_grid and (omega is not None or freq_range_hz is not None):
        raise ValueError("a FrequencyResponseData carries its own frequencies: give "
                         "omega/freq_range_hz only for models and LTI systems")
    data = []
    for k, s in enumerate(systems):
        is_frd = isinstance(s, control.FrequencyResponseData)
        w, ch, outs, ins = _channels(s, outputs, inputs, None if is_frd else w_grid)
        if k == 0:
            outputs, inputs = outs, ins
        data.append((w, ch))
    if len(outputs) * len(inputs) > _MAX_CHANNELS:
        raise ValueError(f"{len(outputs)} outputs x {len(inputs)} inputs is too many channels "
                         f"for one figure (at most {_MAX_CHANNELS}); choose outputs and inputs")
    labels = _labels(labels, len(systems), lambda i: getattr(systems[i], "name", None)
                     or f"system {i}")
    rows_per = 2 if phase else 1
    nrows, ncols = rows_per * len(outputs), len(inputs)
    fig = _new_figure(fig, (max(8.0, 4.6 * ncols + 1.0), 2.6 * nrows + 1.0))
    axes = np.atleast_2d(fig.subplots(nrows, ncols, sharex=True, squeeze=False))
    for r, o in enumerate(outputs):
        for c, i in enumerate(inputs):
            ax_m = axes[rows_per * r, c]
            ax_p = axes[rows_per * r + 1, c] if phase else None
            unit = _ratio_unit(_unit(o, units), _unit(i, units))
            for (w, ch), lab in zip(data, labels):
                f = w / (2 * np.pi)
                H = ch[(o, i)]
                mag = np.abs(H).astype(float)
                mag[mag == 0] = np.nan
                if magnitude == "dB":
                    ax_m.semilogx(f, 20 * np.log10(mag), label=lab)
                else:
                    ax_m.loglog(f, mag, label=lab)
                if phase:
                    ph = np.angle(H)
                    if unwrap_phase:
                        ph = np.unwrap(ph)
                    ph = np.degrees(ph)
                    ph[np.abs(H) == 0] = np.nan
                    ax_p.semilogx(f, ph, label=lab)
            ylab = f"|{o}/{i}| [dB re 1 {unit}]" if magnitude == "dB" else f"|{o}/{i}| [{unit}]"
            ax_m.set_ylabel(ylab)
            ax_m.set_title(f"{o} / {i}", fontsize="medium")
            below = [ax_m]
            if phase:
                ax_p.set_ylabel(f"phase {o}/{i} [deg]")
                if not unwrap_phase:
                    ax_p.set_ylim(-185, 185)
                    ax_p.set_yticks([-180, -90, 0, 90, 180])
                below.append(ax_p)
            for ax in below:
                ax.grid(True, which="both", alpha=0.3)
                if len(systems) > 1:
                    ax.legend(fontsize="small")
    for ax in axes[-1]:  # the panels share the frequency axis: one label, at the bottom
        ax.set_xlabel("frequency [Hz]")
    fig.suptitle(title or f"Bode plot of {', '.join(outputs)} from {', '.join(inputs)}")
    return fig


# -------------------------------------------------------------------- Fig 2
def fig2_plot(model: MotorcycleModel, speed: float, omega=None, *,
              freq_range_hz: tuple[float, float] | None = None, n_points: int = 1000,
              output: str = "z_saddle_ddot", without: str = "both",
              pade_order: int | None = None, pade_sections: int = 1,
              phase: bool = False, magnitude: str = "log", title: str | None = None, fig=None):
    """The paper's Fig 2: saddle vertical acceleration FRF with and without wheelbase filtering.

    One road profile drives both tires, the rear p/U after the front (Eq 19):
    ``H = H_f + H_r exp(-j omega p/U)``, exact, from
    :func:`~motocontrol.wheelbase_frf`. "Without wheelbase filtering" is drawn
    as ``without`` says:

    * ``"front"``: front input only, ``H_f`` (the rear tire on a smooth road);
    * ``"no delay"``: ``H_f + H_r``, both tires excited in phase (zero wheelbase delay);
    * ``"both"``: both of these curves.

    Parameters
    ----------
    model : MotorcycleModel
    speed : float
        Forward speed U [m/s], positive (sets the delay p/U).
    omega : array_like, optional
        Angular frequencies [rad/s], positive.
    freq_range_hz : (float, float), optional
        Instead of ``omega``: band [Hz] (default 0.5-100 Hz), ``n_points``
        log-spaced points.
    n_points : int
    output : str
        The acceleration output (default ``"z_saddle_ddot"``, Eq 19 at the saddle).
    without : {"both", "front", "no delay", "none"}
        Which "without wheelbase filtering" curves to draw (``"none"``: only
        the filtered one).
    pade_order : int, optional
        Also draw the LTI version of :func:`~motocontrol.wheelbase_system`
        with this Pade order (dashed).
    pade_sections : int
        Pade sections of that version.
    phase : bool
        Add a phase panel.
    magnitude : {"log", "dB"}
        See :func:`bode_plot`.
    title : str, optional
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        ``fig.axes[0]`` the magnitude ``|output/zg|`` [(m/s^2)/m] against
        frequency [Hz] (log-log), ``fig.axes[1]`` the phase [deg] if asked.
        Lines in this order: with wheelbase filtering (exact), front only,
        no delay, Pade.
    """
    if without not in ("both", "front", "no delay", "none"):
        raise ValueError(f"without must be 'both', 'front', 'no delay' or 'none', got {without!r}")
    if not isinstance(output, str):
        raise TypeError(f"output must be one output name, got {output!r}")
    w = _omega_grid(omega, freq_range_hz, n_points)
    exact = wheelbase_frf(model, w, speed, outputs=[output])
    curves = [exact]
    labels = [f"with wheelbase filtering (Eq 19, exact delay p/U = {model.params.p / speed:.4f} s)"]
    if without != "none":
        parts, _, _ = _split_frf(model, w, output)
        H_r, H_f = parts
        if without in ("both", "front"):
            curves.append(_siso_frd(H_f, w, output, "front_only"))
            labels.append("without: front input only (H_f)")
        if without in ("both", "no delay"):
            curves.append(_siso_frd(H_f + H_r, w, output, "no_delay"))
            labels.append("without: no delay (H_f + H_r)")
    if pade_order is not None:
        pade = wheelbase_system(model, speed, pade_order, outputs=[output],
                                sections=pade_sections)
        curves.append(pade)
        labels.append(f"Pade LTI, order {pade_order} x {pade_sections} section(s)")
    kmh = speed * 3.6
    fig = bode_plot(curves, [output], [ROAD_INPUT], w if pade_order is not None else None,
                    labels=labels, phase=phase, magnitude=magnitude,
                    title=title or f"{_point_text(model, output).capitalize()}: vertical "
                                   f"acceleration per road height |{output}/zg|, with and "
                                   f"without wheelbase filtering\n(one road profile, "
                                   f"U = {kmh:.0f} km/h)",
                    fig=fig)
    for ax in fig.axes:  # one channel: the figure title names it
        ax.set_title("")
    if pade_order is not None:
        for ax in fig.axes:
            ax.lines[-1].set_linestyle("--")
            ax.legend(fontsize="small")
    return fig


def _point_text(model: MotorcycleModel, output: str) -> str:
    """Where an output is measured, in words (the saddle's position from the parameters)."""
    if output.startswith("z_saddle"):
        x = model.params.x_saddle
        where = ("x_saddle = 0 m, i.e. at the centre of gravity" if x == 0 else
                 f"x_saddle = {x:g} m, {abs(x):g} m {'forward of' if x > 0 else 'behind'} the "
                 f"centre of gravity")
        return f"saddle ({where})"
    return output


def _split_frf(model, w, output):
    F = frf(model, w, [output], ["zg_r", "zg_f"])
    d = _frdata(F)
    return (d[0, 0], d[0, 1]), F.output_labels, F.input_labels


def _siso_frd(H, w, output, name):
    return control.FrequencyResponseData(np.asarray(H)[None, None, :], w, inputs=[ROAD_INPUT],
                                         outputs=[output], name=name)


# ------------------------------------------------------------ pole-zero map
def _cancel(zeros: np.ndarray, poles: np.ndarray, rtol: float) -> tuple[np.ndarray, int]:
    """Drop zeros that coincide with a pole (decoupling zeros); return kept, count dropped."""
    free = list(poles)
    kept, dropped = [], 0
    for z in zeros:
        if free:
            d = np.abs(np.asarray(free) - z)
            k = int(np.argmin(d))
            if d[k] <= rtol * max(abs(free[k]), 1.0):
                free.pop(k)
                dropped += 1
                continue
        kept.append(z)
    return np.asarray(kept, dtype=complex), dropped


def pole_zero_plot(system, output: str | None = None, input: str | None = None, *,
                   cancel_rtol: float | None = 1e-6, damping_panel: bool = True,
                   title: str | None = None, fig=None):
    """Poles of the system and the transmission zeros of one SISO channel.

    Parameters
    ----------
    system : MotorcycleModel or control.StateSpace
        A model gives its 20-state :meth:`~motocontrol.MotorcycleModel.state_space`.
    output, input : str, optional
        The channel whose zeros are drawn (both or neither; neither draws
        the poles only).
    cancel_rtol : float or None
        Zeros within ``cancel_rtol * max(|p|, 1)`` of a pole are decoupling
        zeros: modes the channel cannot excite or see (e.g. the torsional
        modes from a ground input), which cancel in the transfer function.
        They are left out (the legend says how many). ``None`` keeps every
        invariant zero of :func:`control.zeros`.
    damping_panel : bool
        Add a second panel: natural frequency ``|s|/(2 pi)`` [Hz] against
        damping ratio ``-Re(s)/|s|`` [-] of each pole (and zero) in the
        upper half plane.
    title : str, optional
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        ``fig.axes[0]``: Re [1/s] against Im [rad/s], poles ``x``, zeros
        ``o``; ``fig.axes[1]``: the damping panel.
    """
    if (output is None) != (input is None):
        raise ValueError("give both output and input for the zeros of a channel, or neither")
    if isinstance(system, MotorcycleModel):
        full = system.state_space()
        siso = None
        if output is not None:
            sys_o = system.state_space([output])
            siso = sys_o[:, _index(INPUTS, input, "input", "the model")]
    elif isinstance(system, control.StateSpace):
        full = system
        siso = None
        if output is not None:
            oi = _index(system.output_labels, output, "output", f"system {system.name!r}")
            ii = _index(system.input_labels, input, "input", f"system {system.name!r}")
            siso = system[oi, ii]
    else:
        raise TypeError(f"system must be a MotorcycleModel or a control.StateSpace, got "
                        f"{type(system).__name__}")
    if cancel_rtol is not None and not (isinstance(cancel_rtol, numbers.Real)
                                        and cancel_rtol >= 0):
        raise ValueError(f"cancel_rtol must be a non-negative number or None, got {cancel_rtol!r}")
    poles = np.asarray(control.poles(full), dtype=complex)
    zeros, dropped = np.zeros(0, complex), 0
    if siso is not None:
        zeros = np.asarray(control.zeros(siso), dtype=complex)
        if cancel_rtol is not None:
            zeros, dropped = _cancel(zeros, np.asarray(control.poles(siso)), cancel_rtol)
        # Zeros at the origin (an acceleration per displacement has s^2) come
        # out of the eigen-solver as tiny values of either sign: put them at 0
        # (the damping panel, where a ratio is undefined there, leaves them out).
        at_origin = np.abs(zeros) < 1e-7 * max(1.0, float(np.max(np.abs(poles), initial=0.0)))
        zeros = np.where(at_origin, 0.0, zeros)
    fig = _new_figure(fig, (11.0 if damping_panel else 6.0, 5.5))
    axes = fig.subplots(1, 2 if damping_panel else 1, squeeze=False)[0]
    ax = axes[0]
    ax.axhline(0, color="0.6", lw=0.8)
    ax.axvline(0, color="0.6", lw=0.8)
    ax.plot(poles.real, poles.imag, "x", ms=9, mew=2, color="C3",
            label=f"poles ({poles.size})", linestyle="none")
    zlabel = None
    if siso is not None:
        zlabel = f"zeros of {output}/{input} ({zeros.size}"
        n0 = int(np.count_nonzero(zeros == 0))
        zlabel += f", {n0} at the origin" if n0 else ""
        zlabel += f"; {dropped} pole-cancelling omitted)" if dropped else ")"
        ax.plot(zeros.real, zeros.imag, "o", ms=8, mfc="none", mew=1.5, color="C0",
                label=zlabel, linestyle="none")
    ax.set_xlabel("Re s [1/s]")
    ax.set_ylabel("Im s [rad/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", loc="best")
    ax.set_title("s-plane", fontsize="medium")
    if damping_panel:
        ax2 = axes[1]
        for vals, mk, col, lab in ((poles, "x", "C3", "poles"), (zeros, "o", "C0", "zeros")):
            v = vals[(vals.imag >= 0) & (np.abs(vals) > 1e-9)]
            if v.size == 0:
                continue
            ax2.plot(np.abs(v) / (2 * np.pi), -v.real / np.abs(v), mk, color=col,
                     mfc="none" if mk == "o" else col, ms=8, label=lab, linestyle="none")
        ax2.set_xscale("log")
        ax2.set_xlabel("natural frequency |s|/(2 pi) [Hz]")
        ax2.set_ylabel("damping ratio -Re(s)/|s| [-]")
        ax2.grid(True, which="both", alpha=0.3)
        ax2.set_title("frequency and damping (upper half plane)", fontsize="medium")
        if len(ax2.lines) > 1:
            ax2.legend(fontsize="small")
    what = f"and zeros of {output}/{input}" if siso is not None else ""
    fig.suptitle(title or f"Poles of the {full.nstates}-state system {what}".strip())
    return fig


# ----------------------------------------------------------- time responses
def _time_signal(res, output: str) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(res, control.TimeResponseData):
        raise TypeError(f"responses must be control.TimeResponseData (from mc.simulate), got "
                        f"{type(res).__name__}")
    y = np.asarray(res.y)
    if y.ndim == 3:
        raise ValueError("multi-trace TimeResponseData is not supported; pass one response "
                         "per trace")
    y = np.atleast_2d(y)
    labels = res.output_labels
    row = _index(labels, output, "output", f"the time response {res.title!r}")
    return np.asarray(res.time, dtype=float), y[row]


def time_response_plot(responses, output: str = "z_ddot", *,
                       labels: Sequence[str] | None = None,
                       panels: Sequence[str] | None = None,
                       time_range: tuple[float, float] | None = None,
                       units: Mapping[str, str] | None = None,
                       title: str | None = None, fig=None):
    """Time history of one output (Figs 6-8: sprung-mass acceleration) for one or more responses.

    Parameters
    ----------
    responses : control.TimeResponseData or sequence of them
        From :func:`~motocontrol.simulate` (or :func:`control.forced_response`
        with named outputs).
    output : str
        Output to draw (default ``"z_ddot"``, the sprung-mass acceleration [m/s^2]).
    labels : sequence of str, optional
        Legend entry per response (default the response's title).
    panels : sequence of str, optional
        Panel per response: responses with the same entry share a panel,
        titled with it (e.g. ``"U = 80 km/h"``), panels stacked in order of
        first appearance. Default: all in one panel.
    time_range : (float, float), optional
        Window [s] to draw (e.g. the last half second, after transients);
        only samples with ``t0 <= t <= t1`` are drawn.
    units : dict of str to str, optional
        Unit of an output the library does not know.
    title : str, optional
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        One axes per panel, ``output [unit]`` against time [s]; the panels
        share the time axis, labelled on the bottom one.
    """
    responses = _as_list(responses)
    if not responses:
        raise ValueError("responses must not be empty")
    if not isinstance(output, str):
        raise TypeError(f"output must be one output name, got {output!r}")
    labels = _labels(labels, len(responses),
                     lambda i: getattr(responses[i], "title", None) or f"response {i}")
    if panels is None:
        keys = [None] * len(responses)
    else:
        keys = [panels] if isinstance(panels, str) else list(panels)
        if len(keys) != len(responses):
            raise ValueError(f"panels must have one entry per response ({len(responses)}), "
                             f"got {len(keys)}")
    if time_range is not None:
        t0, t1 = time_range
        if not (math.isfinite(t0) and math.isfinite(t1) and t0 < t1):
            raise ValueError(f"time_range [s] must be (t0, t1) with t0 < t1, got {time_range!r}")
    order = list(dict.fromkeys(keys))
    fig = _new_figure(fig, (9.0, 2.6 * len(order) + 0.8))
    axes = fig.subplots(len(order), 1, sharex=True, squeeze=False)[:, 0]
    unit = _unit(output, units)
    for res, lab, key in zip(responses, labels, keys):
        t, y = _time_signal(res, output)
        if time_range is not None:
            sel = (t >= time_range[0]) & (t <= time_range[1])
            if not np.any(sel):
                raise ValueError(f"time_range {time_range!r} [s] holds no sample of "
                                 f"{res.title!r} ({t[0]:g} to {t[-1]:g} s)")
            t, y = t[sel], y[sel]
        axes[order.index(key)].plot(t, y, label=lab, lw=1.0)
    axes[-1].set_xlabel("time [s]")  # shared time axis: labelled once, at the bottom
    for key, ax in zip(order, axes):
        ax.set_ylabel(f"{output} [{unit}]")
        ax.grid(True, alpha=0.3)
        if key is not None:
            ax.set_title(str(key), fontsize="medium")
        if len(ax.lines) > 1:
            ax.legend(fontsize="small", loc="upper right")
    fig.suptitle(title or f"Time response of {output}")
    return fig


# ------------------------------------------------------------ line spectra
def line_spectrum_plot(responses, outputs: Sequence[str] | str, *,
                       labels: Sequence[str] | None = None,
                       freq_max_hz: float | None = None,
                       units: Mapping[str, str] | None = None,
                       ylabels: Sequence[str] | None = None,
                       side_by_side: bool = True,
                       title: str | None = None, fig=None):
    """Amplitude line spectra of exact steady states, as stems (one panel per output).

    Each line is the peak amplitude ``|Y_k|`` of ``y(t) = Re(sum_k Y_k exp(j omega_k t))``
    (:class:`~motocontrol.SteadyStateResponse`), drawn at ``omega_k/(2 pi)``
    [Hz]; the constant part, if any, at 0 Hz.

    Parameters
    ----------
    responses : SteadyStateResponse, sequence of them, or dict of label to them
        A dict's keys are the legend labels.
    outputs : str or sequence of str
        Output names, one panel each.
    labels : sequence of str, optional
        Legend entry per response (not with a dict).
    freq_max_hz : float, optional
        Upper end of the frequency axis [Hz] (default a little above the
        highest line).
    units : dict of str to str, optional
    ylabels : sequence of str, optional
        Y-axis label per output, in words, without the unit (the unit is
        appended in brackets); default ``|output|``.
    side_by_side : bool
        When lines of different responses share a frequency, draw the
        stems side by side around it (like grouped bars: 1.2 % of the axis
        width apart, centred on the true frequency; the x label says so),
        so they do not hide each other. ``False`` draws each at its exact
        frequency.
    title : str, optional
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        One axes per output, ``|Y_k| [unit]`` against frequency [Hz] (the
        panels share the frequency axis, labelled on the bottom one); each
        response is a stem container (``ax.containers``), its marker line
        holding the amplitudes (and, with ``side_by_side``, the shifted
        frequencies ``f + offset``; ``cont.offset_hz`` is that offset).
    """
    if isinstance(responses, Mapping):
        if labels is not None:
            raise TypeError("labels come from the dict keys; do not give both")
        labels = [str(k) for k in responses]
        responses = list(responses.values())
    responses = _as_list(responses)
    if not responses:
        raise ValueError("responses must not be empty")
    for r in responses:
        if not isinstance(r, SteadyStateResponse):
            raise TypeError(f"responses must be SteadyStateResponse (from mc.steady_state), "
                            f"got {type(r).__name__}")
    outputs = _names(outputs, "outputs")
    if ylabels is not None:
        ylabels = [ylabels] if isinstance(ylabels, str) else [str(y) for y in ylabels]
        if len(ylabels) != len(outputs):
            raise ValueError(f"ylabels must have one entry per output ({len(outputs)}), got "
                             f"{len(ylabels)}")
    labels = _labels(labels, len(responses), lambda i: f"U = {responses[i].speed:g} m/s")
    fmax = max((float(r.frequencies_hz.max()) for r in responses if r.omega.size), default=1.0)
    if freq_max_hz is None:
        freq_max_hz = 1.1 * fmax if fmax > 0 else 1.0
    elif not (isinstance(freq_max_hz, numbers.Real) and freq_max_hz > 0):
        raise ValueError(f"freq_max_hz [Hz] must be positive, got {freq_max_hz!r}")
    from matplotlib.lines import Line2D

    n = len(responses)
    # Side by side only where lines of different responses coincide.
    freqs = [np.round(r.frequencies_hz, 9) for r in responses]
    shared = any(np.intersect1d(freqs[i], freqs[j]).size
                 for i in range(n) for j in range(i + 1, n))
    step = 0.012 * freq_max_hz if (side_by_side and shared) else 0.0
    fig = _new_figure(fig, (8.0, 2.8 * len(outputs) + 0.8))
    axes = fig.subplots(len(outputs), 1, sharex=True, squeeze=False)[:, 0]
    for row, (ax, o) in enumerate(zip(axes, outputs)):
        handles = []
        for k, (r, lab) in enumerate(zip(responses, labels)):
            amp = np.abs(r[o])  # raises ValueError for an unknown output
            f = r.frequencies_hz
            if f.size == 0:
                continue  # no periodic excitation: nothing to draw
            offset = (k - (n - 1) / 2) * step
            marker = _MARKERS[k % len(_MARKERS)]
            cont = ax.stem(f + offset, amp, linefmt=f"C{k}-", markerfmt=f"C{k}{marker}",
                           basefmt=" ", label=lab)
            cont.stemlines.set_linewidth(2.0)
            cont.markerline.set_markersize(7)
            cont.offset_hz = offset
            # A plain key (marker on a short line): the default stem key draws oddly.
            handles.append(Line2D([], [], color=f"C{k}", marker=marker, lw=2.0, ms=7,
                                  label=lab))
        ax.set_xlim(0, freq_max_hz)
        ax.set_ylim(bottom=0)
        what = f"|{o}|" if ylabels is None else ylabels[row]
        ax.set_ylabel(f"{what} [{_unit(o, units)}]")
        ax.set_title(f"{o} (peak amplitude per line)", fontsize="medium")
        ax.grid(True, alpha=0.3)
        if len(handles) > 1:
            ax.legend(handles=handles, fontsize="small")
    axes[-1].set_xlabel("frequency [Hz]" + (
        f"  (stems at one frequency drawn side by side, {step:.2g} Hz apart, centred on it)"
        if step else ""))
    fig.suptitle(title or f"Steady-state line spectra of {', '.join(outputs)}")
    return fig


def fig11b_plot(responses, *, outputs: Sequence[str] = ("z_susp_f_ddot", "z_wf_ddot"),
                freq_max_hz: float | None = None, title: str | None = None, fig=None):
    """The paper's Fig 11b: front-suspension and front-wheel acceleration spectra.

    Parameters
    ----------
    responses : dict of str to SteadyStateResponse
        Case label to exact steady state, e.g. for the cases of
        :func:`motocontrol.paper.fig11_cases` at 80 km/h, with the outputs
        ``z_susp_f_ddot`` (Eq 33, linearized) and ``z_wf_ddot``.
    outputs : sequence of str
        Default the two of Fig 11b.
    freq_max_hz : float or None
        Upper end of the frequency axis [Hz] (default twice the highest
        line, so the lines sit mid-axis).
    title : str, optional
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        As :func:`line_spectrum_plot`: one panel per output, amplitudes [m/s^2]
        against frequency [Hz], y labels in words; cases sharing a line are
        drawn side by side.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import motocontrol as mc
    >>> from motocontrol.paper import fig11_cases
    >>> model = mc.build_model()
    >>> ss = {k: mc.steady_state(model, ex, mc.kmh(80), outputs=["z_susp_f_ddot", "z_wf_ddot"])
    ...       for k, ex in fig11_cases().items()}
    >>> fig = mc.plotting.fig11b_plot(ss)
    >>> [ax.get_ylabel().replace("\\n", " ") for ax in fig.axes]
    ['front suspension acceleration [m/s^2]', 'front wheel acceleration [m/s^2]']
    >>> plt.close(fig)
    """
    if isinstance(responses, Mapping):
        values = list(responses.values())
    else:
        values = _as_list(responses)
    steady = [r for r in values if isinstance(r, SteadyStateResponse)]
    speeds = {round(r.speed, 9) for r in steady}
    at = f" at U = {3.6 * speeds.pop():.0f} km/h" if len(speeds) == 1 else ""
    if freq_max_hz is None:
        top = max((float(r.frequencies_hz.max()) for r in steady if r.omega.size), default=0.0)
        freq_max_hz = 2.0 * top if top > 0 else None
    return line_spectrum_plot(
        responses, list(outputs), freq_max_hz=freq_max_hz, fig=fig,
        ylabels=[_SPECTRUM_WORDS.get(o, f"|{o}|") for o in outputs],
        title=title or f"Fig 11b: front suspension and front wheel acceleration spectra{at}\n"
                       f"(exact steady state, one stem per harmonic)")


#: Y labels of the Fig 11b panels, in words.
_SPECTRUM_WORDS = {
    "z_susp_f_ddot": "front suspension\nacceleration",
    "z_susp_r_ddot": "rear suspension\nacceleration",
    "z_wf_ddot": "front wheel\nacceleration",
    "z_wr_ddot": "rear wheel\nacceleration",
    "z_ddot": "sprung-mass\nacceleration",
    "z_saddle_ddot": "saddle\nacceleration",
}


# ------------------------------------------- Fig 9 and comfort maps (ISO 2631)
def _speed_markers(speeds_kmh):
    return {v: _MARKERS[k % len(_MARKERS)] for k, v in enumerate(speeds_kmh)}


def _text_decades(ax, fontsize_pt: float = 7.0) -> float:
    """Height of one line of text, in decades of a log y axis (from its current size)."""
    lo, hi = ax.get_ylim()
    height_px = max(ax.get_position().height * ax.figure.get_figheight() * ax.figure.dpi, 1.0)
    return 1.3 * fontsize_pt / 72.0 * ax.figure.dpi / height_px * math.log10(hi / lo)


def _label_boundaries(ax, exposures) -> None:
    """Label each boundary curve with its exposure time, on the curve itself.

    A label sits centred on its own curve on the 1-4 Hz slope, on a white
    box that interrupts the curve, so it cannot be read as belonging to a
    neighbour. The curves are parallel on the log-log axes; where the next
    curve below is closer than a line of text (16 and 25 min), the label
    moves along its curve (further right) so the two labels do not touch.
    """
    from ..standards import iso2631_1978_boundary

    need = _text_decades(ax)
    xs = _BOUNDARY_LABEL_HZ
    level = {T: math.log10(iso2631_1978_boundary(1.0, T, "reduced_comfort")) for T in exposures}
    order = sorted(exposures, key=lambda T: level[T])  # bottom curve first
    slot = {}
    for k, T in enumerate(order):
        below = level[T] - level[order[k - 1]] if k else math.inf
        slot[T] = 0 if below >= need or slot[order[k - 1]] else 1
        x = xs[slot[T]]
        lab = f"{T * 60:.0f} min" if T < 1 else f"{T:g} h"
        ax.text(x, iso2631_1978_boundary(x, T, "reduced_comfort"), lab, fontsize="x-small",
                color="0.3", va="center", ha="center", zorder=3,
                bbox=dict(boxstyle="square,pad=0.15", fc="white", ec="none"))


#: Frequencies [Hz] at which the boundary labels sit on their curves: the first,
#: and the second for a curve too close to the one below it.
_BOUNDARY_LABEL_HZ = (1.2, 1.75)


def fig9_plot(study, *, exposures_h: Sequence[float] | None = None,
              transient: bool = False, title: str | None = None, fig=None):
    """The paper's Fig 9: band RMS of each case and speed over the ISO 2631:1978 boundaries.

    Each point is the RMS acceleration of the evaluation point (the paper's
    sprung-mass ``z_ddot``) in the one-third-octave band that holds the
    case's excitation frequency, drawn at that band's nominal centre (the
    standard compares each band with its boundary at the nominal centre, so
    a point above a curve is above that boundary). Colour tells the case,
    marker shape the speed. The grey curves are the ISO 2631:1978 vertical
    *reduced comfort* boundaries (fatigue-decreased proficiency / 3.15) for
    the standard's exposure times 1 min ... 24 h across 1-80 Hz, each
    labelled on the curve itself.

    Parameters
    ----------
    study : motocontrol.paper.Fig9Study
        From :func:`motocontrol.paper.fig9_study`.
    exposures_h : sequence of float, optional
        Exposure times [h] of the boundary curves (default all of
        :data:`motocontrol.standards.ISO2631_1978_EXPOSURES_H`).
    transient : bool
        Also draw the band RMS of the forced response from rest
        (``band_rms_transient``, small ``x`` markers), if the study has it.
    title : str, optional
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        One log-log axes: band RMS [m/s^2] against frequency [Hz]; the
        boundary curves are ``ax.lines[:n_exposures]``, then one line
        (a single marker) per row of the study with a band, in row order
        (a row whose excitation lies outside the standard's 1-80 Hz has no
        band: it is not drawn, and the legend lists it). Each boundary is
        labelled with its exposure time on the curve itself.
    """
    from ..standards import ISO2631_1978_EXPOSURES_H, iso2631_1978_boundary
    from ..paper import Fig9Study

    if not isinstance(study, Fig9Study):
        raise TypeError(f"study must be a Fig9Study (from motocontrol.paper.fig9_study), got "
                        f"{type(study).__name__}")
    exposures = tuple(ISO2631_1978_EXPOSURES_H if exposures_h is None else exposures_h)
    if not exposures:
        raise ValueError("exposures_h must not be empty")
    fig = _new_figure(fig, (10.5, 6.2))
    ax = fig.subplots()
    f = np.logspace(0.0, math.log10(80.0), 300)
    for T in exposures:
        ax.loglog(f, iso2631_1978_boundary(f, T, "reduced_comfort"), color="0.55", lw=1.0,
                  zorder=1)
    labels = list(dict.fromkeys(r.label for r in study.rows))
    kinds = {r.label: r.kind for r in study.rows}
    speeds = list(dict.fromkeys(r.speed_kmh for r in study.rows))
    colours = {lab: f"C{k % 10}" for k, lab in enumerate(labels)}
    markers = _speed_markers(speeds)
    values = []
    shown = [r for r in study.rows if r.in_iso_range]
    hidden = [r for r in study.rows if not r.in_iso_range]
    for r in shown:
        ax.plot([r.band_hz], [r.band_rms], linestyle="none", marker=markers[r.speed_kmh],
                color=colours[r.label], ms=8, mec="k", mew=0.6, zorder=4, clip_on=False,
                label=f"{r.label}, {r.speed_kmh:g} km/h")
        values.append(r.band_rms)
        if transient and r.band_rms_transient is not None:
            ax.plot([r.band_hz], [r.band_rms_transient], linestyle="none", marker="x",
                    color=colours[r.label], ms=6, zorder=5)
            values.append(r.band_rms_transient)
    ax.set_xlim(1.0, 80.0)
    ticks = [1, 2, 4, 8, 16, 31.5, 63, 80]
    ax.set_xticks(ticks)
    ax.set_xticklabels([f"{x:g}" for x in ticks])
    ax.minorticks_off()
    pos = [v for v in values if v > 0]
    lo = min(pos + [iso2631_1978_boundary(4.0, max(exposures), "reduced_comfort")])
    hi = max(pos + [iso2631_1978_boundary(80.0, min(exposures), "reduced_comfort")])
    ax.set_ylim(lo / 2.0, hi * 1.5)
    _label_boundaries(ax, exposures)
    ax.set_xlabel("frequency: nominal centre of the one-third-octave band [Hz]")
    point = study.point if isinstance(study.point, str) else f"z'' + {study.point:g} m mu''"
    ax.set_ylabel(f"band RMS acceleration of {point} [m/s^2]")
    ax.grid(True, which="both", alpha=0.25)
    from matplotlib.lines import Line2D

    case_handles = [Line2D([], [], linestyle="none", marker="o", color=colours[lab], mec="k",
                           mew=0.6, ms=8, label=f"{kinds[lab]}: {lab}") for lab in labels]
    speed_handles = [Line2D([], [], linestyle="none", marker=markers[v], color="0.8", mec="k",
                            ms=8, label=f"{v:g} km/h") for v in speeds]
    extra = [Line2D([], [], color="0.55", lw=1.0,
                    label="ISO 2631:1978 reduced comfort\nboundary (exposure time)")]
    if transient and any(r.band_rms_transient is not None for r in study.rows):
        rec = f"{study.record_s:g} s " if study.record_s else ""
        extra.append(Line2D([], [], linestyle="none", marker="x", color="k",
                            label=f"{rec}record from rest"))
    if hidden:
        from ..paper import OUTSIDE_ISO_RANGE

        extra.append(Line2D([], [], linestyle="none", label="not shown, " + OUTSIDE_ISO_RANGE
                            + ":\n" + "\n".join(f"{r.label} at {r.speed_kmh:g} km/h "
                                                 f"({r.frequency_hz:.0f} Hz)" for r in hidden)))
    first = ax.legend(handles=case_handles, title="case (front tire)", fontsize="small",
                      title_fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.add_artist(first)
    ax.legend(handles=speed_handles + extra, title="speed", fontsize="small",
              title_fontsize="small", loc="lower left", bbox_to_anchor=(1.01, 0.0))
    fig.suptitle(title or "Fig 9: sprung-mass acceleration RMS in the band of each front-tire "
                          "nonuniformity\nover the ISO 2631:1978 reduced comfort boundaries "
                          "(exact steady state)")
    return fig


def _notches(v, curves) -> list[tuple[int, int]]:
    """Deep minima of the curves as (curve, index): at least 5x below both sides (8 points)."""
    found = []
    for k, c in enumerate(curves):
        c = np.asarray(c, dtype=float)
        for j in range(1, c.size - 1):
            if not (np.isfinite(c[j]) and c[j] < c[j - 1] and c[j] <= c[j + 1]):
                continue
            left, right = c[max(0, j - 8):j], c[j + 1:j + 9]
            if np.nanmax(left) > 5 * c[j] and np.nanmax(right) > 5 * c[j]:
                found.append((k, j))
    return found


def comfort_map_plot(cmap, *, extra_a_w: Mapping[str, Sequence[float]] | None = None,
                     names: Mapping[str, str] | None = None, title: str | None = None,
                     fig=None):
    """Allowed exposure time and weighted RMS a_w against speed, one line per case.

    Parameters
    ----------
    cmap : motocontrol.ComfortMap
        From :func:`motocontrol.comfort_map`.
    extra_a_w : dict of str to array_like, optional
        Further a_w curves [m/s^2] at ``cmap.speeds`` for the a_w panel only
        (e.g. a random road from :func:`~motocontrol.random_road_comfort`),
        label to values, drawn dashed and keyed in the legend.
    names : dict of str to str, optional
        Legend name of a case, by its label in ``cmap.labels`` (e.g.
        ``{"z_e 2 mm": "eccentricity: z_e 2 mm"}``); default the label.
    title : str, optional
    fig : matplotlib.figure.Figure, optional

    Returns
    -------
    matplotlib.figure.Figure
        ``fig.axes[0]``: longest exposure [h] under the ISO 2631:1978
        boundary ``cmap.kind`` (log axis, ticks at the standard's times;
        values beyond 1 min ... 24 h are clipped there, shaded bands mark
        the clipped zones, and the cases at the 24 h line at every speed are
        named in the upper band) against speed [km/h]; ``fig.axes[1]``: ISO
        2631-1 weighted RMS a_w [m/s^2] (log axis, the comfort-reaction
        thresholds of Annex C dotted where they fall in range and named on a
        right-hand axis) against speed [km/h], with deep
        notches (an excitation line crossing an antiresonance of the
        response) annotated with their speed and frequency. One line per
        case in each, in ``cmap.labels`` order, one legend (on the first
        axes) for both; the panels share the speed axis, labelled on the
        bottom one.
    """
    from ..standards import ISO2631_1978_EXPOSURES_H
    from ..ride import ComfortMap

    if not isinstance(cmap, ComfortMap):
        raise TypeError(f"cmap must be a ComfortMap (from motocontrol.comfort_map), got "
                        f"{type(cmap).__name__}")
    names = dict(names or {})
    unknown = [k for k in names if k not in cmap.labels]
    if unknown:
        raise ValueError(f"names: {unknown} are not case labels of the comfort map; its labels "
                         f"are {list(cmap.labels)}")
    shown = [str(names.get(lab, lab)) for lab in cmap.labels]
    fig = _new_figure(fig, (10.0, 7.5))
    ax_t, ax_a = fig.subplots(2, 1, sharex=True)
    v = np.asarray(cmap.speeds, dtype=float) * 3.6
    t_lo, t_hi = ISO2631_1978_EXPOSURES_H[0], ISO2631_1978_EXPOSURES_H[-1]
    aws = []
    for k, lab in enumerate(shown):
        ax_t.plot(v, cmap.exposure_h[k], color=f"C{k % 10}", label=lab)
        aw = np.asarray(cmap.a_w[k], dtype=float).copy()
        aw[aw <= 0] = np.nan
        ax_a.plot(v, aw, color=f"C{k % 10}", label=lab)
        aws.append(aw)
    extra_lines = []
    for k, (lab, vals) in enumerate((extra_a_w or {}).items()):
        vals = np.asarray(vals, dtype=float)
        if vals.shape != v.shape:
            raise ValueError(f"extra_a_w[{lab!r}] must have one a_w [m/s^2] per speed "
                             f"({v.size}), got shape {vals.shape}")
        line, = ax_a.plot(v, vals, color="k" if k == 0 else f"C{(len(aws) + k) % 10}",
                          ls="--", label=f"{lab} (a_w panel)")
        extra_lines.append(line)
        aws.append(vals)
    kind = cmap.kind.replace("_", " ")
    pad = 2.2  # height of the shaded bands (factor on the log axis)
    ax_t.set_yscale("log")
    ax_t.set_ylim(t_lo / pad, t_hi * pad)
    ax_t.axhspan(t_hi, t_hi * pad, color="0.9", zorder=0)
    ax_t.axhspan(t_lo / pad, t_lo, color="0.9", zorder=0)
    ax_t.set_yticks(list(ISO2631_1978_EXPOSURES_H))
    ax_t.set_yticklabels([f"{T * 60:.0f} min" if T < 1 else f"{T:g} h"
                          for T in ISO2631_1978_EXPOSURES_H])
    ax_t.minorticks_off()
    ax_t.set_ylabel(f"allowed exposure ({kind}) [h]")
    ax_t.set_title(f"Longest allowed exposure, ISO 2631:1978 {kind} boundary "
                   f"(shaded: clipped to 24 h or 1 min)", fontsize="medium")
    at_top = [lab for k, lab in enumerate(shown)
              if np.all(np.asarray(cmap.relation[k]) == ">=")]
    if at_top:
        # Named in the shaded band just above the line they are drawn on.
        first = at_top[0].split(" ", 1)[0]  # a shared kind ("out-of-roundness") said once
        if (len(at_top) > 1 and first.rstrip(":") in ("imbalance", "eccentricity",
                                                       "out-of-roundness")
                and all(lab.startswith(first + " ") for lab in at_top)):
            names = first + " " + ", ".join(lab[len(first) + 1:] for lab in at_top)
        else:
            names = ", ".join(at_top)
        ax_t.text(0.01, math.sqrt(t_hi * t_hi * pad),
                  f"on the {t_hi:g} h line at every speed (lines overlap): {names}",
                  transform=ax_t.get_yaxis_transform(), fontsize="x-small", color="0.2",
                  va="center", ha="left")
    ax_a.set_yscale("log")
    lo, hi = ax_a.get_ylim()
    ax_a.set_ylim(lo, hi)
    # Lower end of each reaction of the (overlapping) ISO 2631-1 Annex C scale:
    # dotted lines, named on a right-hand axis (no curve can run through them).
    reactions = [(thr, txt) for thr, txt in (
        (0.315, "a little uncomfortable"), (0.5, "fairly uncomfortable"),
        (0.8, "uncomfortable"), (1.25, "very uncomfortable"),
        (2.0, "extremely uncomfortable")) if lo <= thr <= hi]
    for thr, _ in reactions:
        ax_a.axhline(thr, color="0.6", lw=0.8, ls=":")
    if reactions:
        sec = ax_a.secondary_yaxis("right")
        sec.set_yscale("log")
        sec.set_yticks([thr for thr, _ in reactions],
                       [f"{thr:g}: {txt}" for thr, txt in reactions])
        sec.minorticks_off()
        sec.tick_params(labelsize="x-small", colors="0.3")
    # Deep notches: an excitation line at an antiresonance (zero) of the response.
    marked = []
    for k, j in sorted(_notches(v, aws[:len(cmap.labels)]), key=lambda kj: aws[kj[0]][kj[1]]):
        if any(abs(j - m) <= 3 for m in marked):
            continue
        marked.append(j)
        res = cmap.results[k][j]
        lines = np.asarray(res.frequencies_hz, dtype=float)
        lines = lines[lines > 0]
        f0 = f" the {lines.min():.1f} Hz excitation line meets" if lines.size else ""
        right = v[j] > v[0] + 0.5 * (v[-1] - v[0])  # keep the text inside the axes
        ax_a.annotate(f"notch at {v[j]:.0f} km/h:{f0} an antiresonance\n(a zero of the "
                      f"response; the sprung mass hardly moves there)", (v[j], aws[k][j]),
                      xytext=(-12 if right else 12, 4), textcoords="offset points",
                      fontsize="x-small", color="0.2", va="bottom",
                      ha="right" if right else "left",
                      bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.8),
                      arrowprops=dict(arrowstyle="->", color="0.4", lw=0.8))
    point = cmap.point if isinstance(cmap.point, str) else f"z'' + {cmap.point:g} m mu''"
    ax_a.set_ylabel(f"a_w of {point}, {cmap.weighting} [m/s^2]")
    ax_a.set_title(f"ISO 2631-1:1997 {cmap.weighting}-weighted RMS a_w (colours as above; "
                   f"dotted: Annex C comfort reactions)", fontsize="medium")
    ax_a.set_xlabel("forward speed U [km/h]")
    for ax in (ax_t, ax_a):
        ax.grid(True, which="both", alpha=0.25)
    # One legend for both panels (same colours); the lower right holds the reactions.
    handles = ax_t.get_lines()[:len(cmap.labels)] + extra_lines
    ax_t.legend(handles=handles, fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.suptitle(title or f"Comfort map over speed (exact steady state at {point})")
    return fig
