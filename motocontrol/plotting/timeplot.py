"""Time histories of one output for several time responses, overlaid in panels."""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import control
import numpy as np

from .._figures import as_list, control_plot, curve_labels, label_index, new_figure, unit_of

__all__ = ["time_overlay_plot"]


def _time_signal(res, output: str) -> tuple[np.ndarray, np.ndarray]:
    if not isinstance(res, control.TimeResponseData):
        raise TypeError(f"responses must be control.TimeResponseData (from mc.simulate), got "
                        f"{type(res).__name__}")
    y = np.asarray(res.y)
    if y.ndim == 3:
        raise ValueError("multi-trace TimeResponseData is not supported; pass one response "
                         "per trace")
    y = np.atleast_2d(y)
    row = label_index(res.output_labels, output, "output", f"the time response {res.title!r}")
    return np.asarray(res.time, dtype=float), y[row]


def time_overlay_plot(responses, output: str = "z_ddot", *,
                      labels: Sequence[str] | None = None,
                      panels: Sequence[str] | None = None,
                      time_range: tuple[float, float] | None = None,
                      units: Mapping[str, str] | None = None,
                      title: str | None = None, fig=None) -> control.ControlPlot:
    """Time history of one output for several responses, overlaid, in panels of your choice.

    Where :meth:`control.TimeResponseData.plot` draws every signal of one
    response, this draws one signal of many responses: e.g. the sprung-mass
    acceleration of two nonuniformity cases at three speeds, one panel per
    speed.

    Parameters
    ----------
    responses : control.TimeResponseData or sequence of them
        From :func:`motocontrol.simulate` (or :func:`control.forced_response`
        with named outputs), one trace each.
    output : str
        Output to draw (default ``"z_ddot"``, the sprung-mass acceleration [m/s^2]).
    labels : sequence of str, optional
        Legend entry per response (default the response's title); a legend
        is drawn in each panel holding more than one response.
    panels : sequence of str, optional
        Panel per response: responses with the same entry share a panel,
        titled with it (e.g. ``"U = 80 km/h"``), panels stacked in order of
        first appearance. Default: all in one panel.
    time_range : (float, float), optional
        Window [s] to draw (e.g. the last half second, after transients);
        only samples with ``t0 <= t <= t1`` are drawn.
    units : dict of str to str, optional
        Unit of an output the model does not know (default from
        :data:`motocontrol.signals.SIGNALS`, else ``[?]``).
    title : str, optional
        Figure title (default names the output).
    fig : matplotlib.figure.Figure, optional
        Empty figure to draw into (default a new one).

    Returns
    -------
    control.ControlPlot
        ``cplt.axes`` has shape (panels, 1), ``output [unit]`` against time
        [s]; ``cplt.lines[k, 0]`` lists the Line2D of the responses in panel
        ``k``, in the order given; ``cplt.legend`` each panel's legend (or
        None). The panels share the time axis, labelled on the bottom one.

    Raises
    ------
    ValueError
        For an unknown output, ``labels`` or ``panels`` of the wrong length,
        a bad or empty ``time_range``, or a multi-trace response.
    TypeError
        For a response that is not a :class:`control.TimeResponseData`.

    See Also
    --------
    motocontrol.simulate : Forced response of the model to excitations.
    control.TimeResponseData.plot : Every signal of one response.
    line_spectrum_plot : The exact steady state as amplitude lines.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> import motocontrol as mc
    >>> model, t = mc.build_model(), np.arange(0.0, 0.2, 1e-3)
    >>> res = [mc.simulate(model, [mc.MassImbalance(m, wheel="front")], mc.kmh(80), t,
    ...                    outputs=["z_ddot"]) for m in (0.1, 0.2)]
    >>> cplt = mc.plotting.time_overlay_plot(res, labels=["100 g", "200 g"])
    >>> cplt.axes.shape, len(cplt.lines[0, 0]), cplt.axes[0, 0].get_ylabel()
    ((1, 1), 2, 'z_ddot [m/s^2]')
    >>> plt.close(cplt.figure)
    """
    responses = as_list(responses)
    if not responses:
        raise ValueError("responses must not be empty")
    if not isinstance(output, str):
        raise TypeError(f"output must be one output name, got {output!r}")
    labels = curve_labels(labels, len(responses),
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
    fig = new_figure(fig, (9.0, 2.6 * len(order) + 0.8))
    axes = fig.subplots(len(order), 1, sharex=True, squeeze=False)
    unit = unit_of(output, units)
    lines = {(k, 0): [] for k in range(len(order))}
    for res, lab, key in zip(responses, labels, keys):
        t, y = _time_signal(res, output)
        if time_range is not None:
            sel = (t >= time_range[0]) & (t <= time_range[1])
            if not np.any(sel):
                raise ValueError(f"time_range {time_range!r} [s] holds no sample of "
                                 f"{res.title!r} ({t[0]:g} to {t[-1]:g} s)")
            t, y = t[sel], y[sel]
        k = order.index(key)
        line, = axes[k, 0].plot(t, y, label=lab, lw=1.0)
        lines[(k, 0)].append(line)
    axes[-1, 0].set_xlabel("time [s]")  # shared time axis: labelled once, at the bottom
    for key, ax in zip(order, axes[:, 0]):
        ax.set_ylabel(f"{output} [{unit}]")
        ax.grid(True, alpha=0.3)
        if key is not None:
            ax.set_title(str(key), fontsize="medium")
        if len(ax.lines) > 1:
            ax.legend(fontsize="small", loc="upper right")
    fig.suptitle(title or f"Time response of {output}")
    return control_plot(fig, axes, lines)
