"""Amplitude line spectra of exact periodic steady states, drawn as stems."""

from __future__ import annotations

import numbers
from typing import Mapping, Sequence

import control
import numpy as np
from matplotlib.lines import Line2D

from .._figures import MARKERS, as_list, control_plot, curve_labels, new_figure, signal_names, unit_of

__all__ = ["line_spectrum_plot"]


def _is_steady_state(r) -> bool:
    # Read by attribute (a SteadyStateResponse's fields), so that the result
    # class can draw itself with this function without an import cycle.
    return all(hasattr(r, a) for a in ("speed", "outputs", "omega", "amplitudes",
                                       "frequencies_hz", "__getitem__"))


def line_spectrum_plot(responses, outputs: Sequence[str] | str, *,
                       labels: Sequence[str] | None = None,
                       freq_max_hz: float | None = None,
                       units: Mapping[str, str] | None = None,
                       ylabels: Sequence[str] | None = None,
                       side_by_side: bool = True,
                       title: str | None = None, fig=None) -> control.ControlPlot:
    """Amplitude line spectra of exact steady states, as stems (one panel per output).

    Each line is the peak amplitude ``|Y_k|`` of ``y(t) = Re(sum_k Y_k exp(j omega_k t))``
    (:class:`motocontrol.SteadyStateResponse`), drawn at ``omega_k/(2 pi)``
    [Hz]; the constant part, if any, at 0 Hz.

    Parameters
    ----------
    responses : SteadyStateResponse, sequence of them, or dict of label to them
        From :func:`motocontrol.steady_state`. A dict's keys are the legend
        labels.
    outputs : str or sequence of str
        Output names, one panel each.
    labels : sequence of str, optional
        Legend entry per response (not with a dict); default the speed.
    freq_max_hz : float, optional
        Upper end of the frequency axis [Hz] (default 1.1 times the highest
        line).
    units : dict of str to str, optional
        Unit of an output the model does not know (default from
        :data:`motocontrol.signals.SIGNALS`, else ``[?]``).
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
        Figure title (default names the outputs).
    fig : matplotlib.figure.Figure, optional
        Empty figure to draw into (default a new one).

    Returns
    -------
    control.ControlPlot
        ``cplt.axes`` has shape (outputs, 1), ``|Y_k| [unit]`` against
        frequency [Hz] (the panels share the frequency axis, labelled on the
        bottom one). ``cplt.lines[k, 0]`` lists, per response with lines,
        the stems' marker line (a Line2D holding the amplitudes and, with
        ``side_by_side``, the shifted frequencies ``f + offset``); the stem
        containers are ``ax.containers``, each with the attribute
        ``offset_hz``, that offset [Hz]. ``cplt.legend`` holds each panel's
        legend (or None).

    Raises
    ------
    ValueError
        For an unknown output, ``labels`` or ``ylabels`` of the wrong
        length, or a ``freq_max_hz`` that is not positive.
    TypeError
        For a response that is not a steady state, or both a dict and ``labels``.

    See Also
    --------
    motocontrol.steady_state : The exact steady state of periodic excitations.
    time_overlay_plot : The same excitations as time responses.
    frf_plot : The frequency response the lines are samples of.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import motocontrol as mc
    >>> ss = mc.steady_state(mc.build_model(), mc.Eccentricity(0.002, "front"), mc.kmh(80),
    ...                      outputs=["z_ddot", "z_wf_ddot"])
    >>> cplt = mc.plotting.line_spectrum_plot(ss, ["z_ddot", "z_wf_ddot"])
    >>> [ax.get_ylabel() for ax in cplt.axes[:, 0]]
    ['|z_ddot| [m/s^2]', '|z_wf_ddot| [m/s^2]']
    >>> plt.close(cplt.figure)
    """
    if isinstance(responses, Mapping):
        if labels is not None:
            raise TypeError("labels come from the dict keys; do not give both")
        labels = [str(k) for k in responses]
        responses = list(responses.values())
    responses = as_list(responses)
    if not responses:
        raise ValueError("responses must not be empty")
    for r in responses:
        if not _is_steady_state(r):
            raise TypeError(f"responses must be SteadyStateResponse (from mc.steady_state), "
                            f"got {type(r).__name__}")
    outputs = signal_names(outputs, "outputs")
    if ylabels is not None:
        ylabels = [ylabels] if isinstance(ylabels, str) else [str(y) for y in ylabels]
        if len(ylabels) != len(outputs):
            raise ValueError(f"ylabels must have one entry per output ({len(outputs)}), got "
                             f"{len(ylabels)}")
    labels = curve_labels(labels, len(responses), lambda i: f"U = {responses[i].speed:g} m/s")
    fmax = max((float(np.max(r.frequencies_hz)) for r in responses if np.size(r.omega)),
               default=1.0)
    if freq_max_hz is None:
        freq_max_hz = 1.1 * fmax if fmax > 0 else 1.0
    elif not (isinstance(freq_max_hz, numbers.Real) and freq_max_hz > 0):
        raise ValueError(f"freq_max_hz [Hz] must be positive, got {freq_max_hz!r}")
    n = len(responses)
    # Side by side only where lines of different responses coincide.
    freqs = [np.round(r.frequencies_hz, 9) for r in responses]
    shared = any(np.intersect1d(freqs[i], freqs[j]).size
                 for i in range(n) for j in range(i + 1, n))
    step = 0.012 * freq_max_hz if (side_by_side and shared) else 0.0
    fig = new_figure(fig, (8.0, 2.8 * len(outputs) + 0.8))
    axes = fig.subplots(len(outputs), 1, sharex=True, squeeze=False)
    lines = {}
    for row, o in enumerate(outputs):
        ax = axes[row, 0]
        handles, lines[(row, 0)] = [], []
        for k, (r, lab) in enumerate(zip(responses, labels)):
            amp = np.abs(r[o])  # raises ValueError for an unknown output
            f = np.asarray(r.frequencies_hz, dtype=float)
            if f.size == 0:
                continue  # no periodic excitation: nothing to draw
            offset = (k - (n - 1) / 2) * step
            marker = MARKERS[k % len(MARKERS)]
            cont = ax.stem(f + offset, amp, linefmt=f"C{k}-", markerfmt=f"C{k}{marker}",
                           basefmt=" ", label=lab)
            cont.stemlines.set_linewidth(2.0)
            cont.markerline.set_markersize(7)
            cont.offset_hz = offset
            lines[(row, 0)].append(cont.markerline)
            # A plain key (marker on a short line): the default stem key draws oddly.
            handles.append(Line2D([], [], color=f"C{k}", marker=marker, lw=2.0, ms=7,
                                  label=lab))
        ax.set_xlim(0, freq_max_hz)
        ax.set_ylim(bottom=0)
        what = f"|{o}|" if ylabels is None else ylabels[row]
        ax.set_ylabel(f"{what} [{unit_of(o, units)}]")
        ax.set_title(f"{o} (peak amplitude per line)", fontsize="medium")
        ax.grid(True, alpha=0.3)
        if len(handles) > 1:
            ax.legend(handles=handles, fontsize="small")
    axes[-1, 0].set_xlabel("frequency [Hz]" + (
        f"  (stems at one frequency drawn side by side, {step:.2g} Hz apart, centred on it)"
        if step else ""))
    fig.suptitle(title or f"Steady-state line spectra of {', '.join(outputs)}")
    return control_plot(fig, axes, lines)
