"""Frequency-response (FRF) plots: magnitude and phase of chosen channels against frequency [Hz]."""

from __future__ import annotations

from typing import Mapping, Sequence

import math
import numbers

import control
import numpy as np

from .._validate import check_continuous
from ..frequency import check_omega, frf
from ..model import MotorcycleModel
from .._figures import (MAX_CHANNELS, as_list, check_magnitude, control_plot, curve_labels,
                    frdata, label_index, new_figure, ratio_unit, signal_names,
                    unit_of)

__all__ = ["frf_plot", "DEFAULT_FREQ_RANGE_HZ"]

#: Default frequency band of :func:`frf_plot` [Hz].
DEFAULT_FREQ_RANGE_HZ = (0.5, 100.0)


def omega_grid(omega, freq_range_hz, n_points) -> np.ndarray:
    """Angular frequencies [rad/s]: ``omega`` checked, or a log-even grid over a band [Hz].

    Parameters
    ----------
    omega : array_like or None
        Angular frequencies [rad/s], positive.
    freq_range_hz : (float, float) or None
        Instead of ``omega``: band [Hz] (default :data:`DEFAULT_FREQ_RANGE_HZ`).
    n_points : int
        Points of the band's grid, at least 2.

    Returns
    -------
    numpy.ndarray
        1-D angular frequencies [rad/s].

    Raises
    ------
    TypeError
        If both ``omega`` and ``freq_range_hz`` are given.
    ValueError
        For a band that is not ``0 < low < high`` or a bad ``n_points``.
    """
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


def _channels(system, outputs, inputs, omega) -> tuple[np.ndarray, dict, tuple, tuple]:
    """Frequencies [rad/s] and {(output, input): complex response} of one system."""
    if isinstance(system, control.FrequencyResponseData):
        if omega is not None:
            raise ValueError("a FrequencyResponseData carries its own frequencies: give "
                             "omega/freq_range_hz only for models and LTI systems")
        w = np.asarray(system.omega, dtype=float)
        data = frdata(system)
        outs = outputs or tuple(system.output_labels)
        ins = inputs or tuple(system.input_labels)
        res = {}
        for o in outs:
            i_o = label_index(system.output_labels, o, "output", "the frequency response")
            for i in ins:
                i_i = label_index(system.input_labels, i, "input", "the frequency response")
                res[(o, i)] = data[i_o, i_i]
        return w, res, outs, ins
    if isinstance(system, MotorcycleModel):
        if outputs is None or inputs is None:
            raise ValueError("choose outputs and inputs to plot for a MotorcycleModel "
                             "(e.g. outputs=['z_saddle_ddot'], inputs=['zg_r', 'zg_f'])")
        # frf raises ValueError for an unknown output or input name.
        return _channels(frf(system, omega, outputs, inputs), outputs, inputs, None)
    if isinstance(system, control.LTI):
        check_continuous(system, f"system {system.name!r}")
        outs = outputs or tuple(system.output_labels)
        ins = inputs or tuple(system.input_labels)
        oi = [label_index(system.output_labels, o, "output", f"system {system.name!r}")
              for o in outs]
        ii = [label_index(system.input_labels, i, "input", f"system {system.name!r}")
              for i in ins]
        if isinstance(system, control.StateSpace):
            sub = control.ss(system.A, system.B[:, ii], system.C[oi], system.D[np.ix_(oi, ii)],
                             inputs=list(ins), outputs=list(outs))
        else:
            sub = system
        resp = control.frequency_response(sub, omega, squeeze=False)
        return _channels(resp, outs, ins, None)
    raise TypeError("system must be a MotorcycleModel, a control.FrequencyResponseData or a "
                    f"control LTI system, got {type(system).__name__}")


def frf_plot(systems, outputs: Sequence[str] | str | None = None,
             inputs: Sequence[str] | str | None = None, omega=None, *,
             freq_range_hz: tuple[float, float] | None = None, n_points: int = 1000,
             labels: Sequence[str] | None = None, magnitude: str = "log",
             phase: bool = True, unwrap_phase: bool = False,
             units: Mapping[str, str] | None = None, title: str | None = None,
             fig=None) -> control.ControlPlot:
    """Frequency responses of chosen channels: magnitude and phase [deg] against frequency [Hz].

    Several systems (an exact response, a Pade approximation, closed loops)
    are overlaid channel by channel. Frequency axes are in Hz (``omega``
    stays in rad/s, as in python-control); magnitudes are in the channel's
    own unit, output unit over input unit (e.g. ``(m/s^2)/m``), read from
    :data:`motocontrol.signals.SIGNALS`; phases in degrees, wrapped to
    (-180, 180] unless ``unwrap_phase`` (a wheelbase delay unwraps to
    thousands of degrees).

    Parameters
    ----------
    systems : MotorcycleModel, control.FrequencyResponseData, control LTI, or a list of them
        What to plot. A model is evaluated exactly with :func:`motocontrol.frf`;
        a FrequencyResponseData (e.g. from :func:`motocontrol.frf` or the
        exact-delay :func:`motocontrol.wheelbase_frf`) is drawn at its own
        frequencies; an LTI system (e.g. the Pade
        :func:`motocontrol.wheelbase_system` or a closed loop) with
        :func:`control.frequency_response`. Several systems are overlaid,
        one line each per axes; they must all have the chosen channels.
    outputs : str or sequence of str, optional
        Outputs to plot: one magnitude (and phase) row each. Default: every
        output of the first system (required for a model).
    inputs : str or sequence of str, optional
        Inputs to plot: one column each. Default: every input of the first
        system (required for a model). At most 16 channels (outputs x inputs).
    omega : array_like, optional
        Angular frequencies [rad/s], positive, for models and LTI systems.
    freq_range_hz : (float, float), optional
        Instead of ``omega``: band [Hz], sampled log-evenly with ``n_points``
        points (default 0.5-100 Hz).
    n_points : int
        Points of the ``freq_range_hz`` grid.
    labels : sequence of str, optional
        Legend entry per system (a legend is drawn for more than one);
        default the system's name.
    magnitude : {"log", "dB"}
        ``"log"``: ``|H|`` on a log axis in the channel's unit; ``"dB"``:
        ``20 log10 |H|`` [dB re 1 channel unit].
    phase : bool
        Draw the phase rows.
    unwrap_phase : bool
        Unwrap the phase along frequency instead of wrapping to (-180, 180].
    units : dict of str to str, optional
        Units of signals the model does not know (e.g. signals of a
        :func:`control.interconnect` system); others are labelled ``[?]``.
    title : str, optional
        Figure title (default names the channels).
    fig : matplotlib.figure.Figure, optional
        Empty figure to draw into (default a new one from
        :func:`matplotlib.pyplot.figure`).

    Returns
    -------
    control.ControlPlot
        ``cplt.axes`` has shape (rows, inputs): for each output a magnitude
        row and (with ``phase``) a phase row below it, one column per input;
        ``cplt.lines[row, column]`` lists one Line2D per system, in order;
        ``cplt.legend`` holds each axes' legend (or None). Zero response (a
        channel the input cannot reach) is left blank. The rows share the
        frequency axis, labelled on the bottom row.

    Raises
    ------
    ValueError
        For an unknown output or input name, a model without chosen
        channels, too many channels, a FrequencyResponseData with ``omega``,
        a bad band or magnitude scale, or a discrete-time LTI system
        (``dt`` > 0: not supported yet).
    TypeError
        For something that is not a system, or both ``omega`` and
        ``freq_range_hz``.

    See Also
    --------
    motocontrol.frf : The exact frequency response of the model.
    motocontrol.wheelbase_frf : One road profile under both tires (exact delay).
    line_spectrum_plot : Amplitude lines of a periodic steady state.
    control.bode_plot : python-control's Bode plot of LTI systems.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import motocontrol as mc
    >>> cplt = mc.plotting.frf_plot(mc.build_model(), ["z_ddot"], ["zg_r", "zg_f"])
    >>> cplt.axes.shape      # magnitude and phase rows, one column per input
    (2, 2)
    >>> cplt.axes[0, 0].get_ylabel()
    '|z_ddot/zg_r| [(m/s^2)/m]'
    >>> plt.close(cplt.figure)
    """
    magnitude = check_magnitude(magnitude)
    outputs, inputs = signal_names(outputs, "outputs"), signal_names(inputs, "inputs")
    systems = as_list(systems)
    if not systems:
        raise ValueError("systems must not be empty")
    needs_grid = any(not isinstance(s, control.FrequencyResponseData) for s in systems)
    w_grid = omega_grid(omega, freq_range_hz, n_points) if needs_grid else None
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
    if len(outputs) * len(inputs) > MAX_CHANNELS:
        raise ValueError(f"{len(outputs)} outputs x {len(inputs)} inputs is too many channels "
                         f"for one figure (at most {MAX_CHANNELS}); choose outputs and inputs")
    labels = curve_labels(labels, len(systems), lambda i: getattr(systems[i], "name", None)
                          or f"system {i}")
    rows_per = 2 if phase else 1
    nrows, ncols = rows_per * len(outputs), len(inputs)
    fig = new_figure(fig, (max(8.0, 4.6 * ncols + 1.0), 2.6 * nrows + 1.0))
    axes = np.atleast_2d(fig.subplots(nrows, ncols, sharex=True, squeeze=False))
    lines = {}
    for r, o in enumerate(outputs):
        for c, i in enumerate(inputs):
            rm, rp = rows_per * r, rows_per * r + 1
            ax_m = axes[rm, c]
            ax_p = axes[rp, c] if phase else None
            unit = ratio_unit(unit_of(o, units), unit_of(i, units))
            lines[(rm, c)] = []
            if phase:
                lines[(rp, c)] = []
            for (w, ch), lab in zip(data, labels):
                f = w / (2 * np.pi)
                H = ch[(o, i)]
                mag = np.abs(H).astype(float)
                mag[mag == 0] = np.nan
                if magnitude == "dB":
                    line, = ax_m.semilogx(f, 20 * np.log10(mag), label=lab)
                else:
                    line, = ax_m.loglog(f, mag, label=lab)
                lines[(rm, c)].append(line)
                if phase:
                    ph = np.angle(H)
                    if unwrap_phase:
                        ph = np.unwrap(ph)
                    ph = np.degrees(ph)
                    ph[np.abs(H) == 0] = np.nan
                    line, = ax_p.semilogx(f, ph, label=lab)
                    lines[(rp, c)].append(line)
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
    fig.suptitle(title or f"Frequency response of {', '.join(outputs)} from {', '.join(inputs)}")
    return control_plot(fig, axes, lines)
