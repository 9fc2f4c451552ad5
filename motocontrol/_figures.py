"""Figure helpers shared by every layer that draws: figures, units, argument checks, the result.

The plotting modules, the ride results' ``.plot()``, the paper's figures
and the command line draw with these. The names are public to the
library's own modules but are not part of the user API: the module name
starts with an underscore.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import control
import matplotlib.pyplot as plt
import numpy as np

from .signals import signal_unit

__all__ = ["MAX_CHANNELS", "MARKERS", "unit_of", "ratio_unit", "freeze_layout",
           "new_figure", "bare_figure", "signal_names", "frdata", "check_magnitude",
           "label_index", "as_list", "curve_labels", "control_plot"]

#: Most channels (outputs x inputs) one FRF figure holds.
MAX_CHANNELS = 16
#: Marker shapes, in the order curves of one figure take them.
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")


def unit_of(name: str, units: Mapping[str, str] | None = None) -> str:
    """The unit of a signal, as written in brackets in axis labels.

    Parameters
    ----------
    name : str
        Signal name.
    units : dict of str to str, optional
        Units of signals the model does not know; an entry here wins.

    Returns
    -------
    str
        ``units[name]`` if given, else the unit of :data:`motocontrol.signals.SIGNALS`,
        else ``"?"``.
    """
    if units and name in units:
        return str(units[name])
    try:
        return signal_unit(name)
    except ValueError:
        return "?"


def freeze_layout(fig):
    """Lay a figure out once with its layout engine, then remove the engine.

    ``savefig`` of a figure with any layout engine (even the placeholder
    that ``tight_layout`` leaves) makes a layout draw of its own before
    drawing the file; without one it draws once. matplotlib has no switch
    for this, hence the helper.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.

    Returns
    -------
    matplotlib.figure.Figure
        ``fig``, laid out, with no layout engine.
    """
    engine = fig.get_layout_engine()
    if engine is not None:
        engine.execute(fig)
        fig.set_layout_engine(None)
    return fig


def ratio_unit(out_unit: str, in_unit: str) -> str:
    """The unit of a transfer function, ``out/in``, compound units in parentheses.

    Parameters
    ----------
    out_unit, in_unit : str
        Units of the output and the input.

    Returns
    -------
    str
        E.g. ``"(m/s^2)/m"`` or ``"N/m"``.
    """
    def wrap(u: str) -> str:
        return f"({u})" if ("/" in u or " " in u) else u

    return f"{wrap(out_unit)}/{wrap(in_unit)}"


def new_figure(fig, figsize):
    """A new constrained-layout figure, or the given one if it is an empty Figure.

    Parameters
    ----------
    fig : matplotlib.figure.Figure or None
        Figure to draw into (must have no axes yet); ``None`` makes one with
        :func:`matplotlib.pyplot.figure`.
    figsize : (float, float)
        Size [in] of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    TypeError
        If ``fig`` is not a Figure.
    ValueError
        If ``fig`` already has axes.
    """
    if fig is None:
        return plt.figure(figsize=figsize, layout="constrained")
    if not hasattr(fig, "subplots") or not hasattr(fig, "axes"):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    if fig.axes:
        raise ValueError("fig must be an empty Figure (it already has axes)")
    return fig



def bare_figure(figsize):
    """A bare matplotlib Figure (no pyplot): no GUI backend, no global figure registry.

    For files written by the library (the report, the command line): the
    figure is independent of the user's backend and is never shown.

    Parameters
    ----------
    figsize : (float, float)
        Size [in].

    Returns
    -------
    matplotlib.figure.Figure
        An empty figure with the constrained layout.
    """
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def signal_names(value, what: str) -> tuple[str, ...] | None:
    """One signal name or a sequence of them, as a tuple (``None`` stays ``None``).

    Parameters
    ----------
    value : str, sequence of str or None
        The names.
    what : str
        Argument name for the error message.

    Returns
    -------
    tuple of str or None

    Raises
    ------
    TypeError
        If ``value`` is empty or holds something other than strings.
    """
    if value is None:
        return None
    if isinstance(value, str):
        return (value,)
    value = tuple(value)
    if not value or not all(isinstance(v, str) for v in value):
        raise TypeError(f"{what} must be a signal name or a non-empty sequence of names, "
                        f"got {value!r}")
    return value


def frdata(frd: control.FrequencyResponseData) -> np.ndarray:
    """The complex response array of a FrequencyResponseData, shape (outputs, inputs, omega).

    Parameters
    ----------
    frd : control.FrequencyResponseData
        The frequency response.

    Returns
    -------
    numpy.ndarray
    """
    data = getattr(frd, "frdata", None)  # python-control >= 0.10.2
    if data is None:  # pragma: no cover - older python-control
        data = frd.fresp
    return np.asarray(data)


def check_magnitude(magnitude: str) -> str:
    """Check a magnitude scale choice.

    Parameters
    ----------
    magnitude : {"log", "dB"}
        The magnitude scale asked for.

    Returns
    -------
    str
        ``magnitude``.

    Raises
    ------
    ValueError
        For any other value.
    """
    if magnitude not in ("log", "dB"):
        raise ValueError(f"magnitude must be 'log' or 'dB', got {magnitude!r}")
    return magnitude


def label_index(labels: Sequence[str], name: str, kind: str, where: str) -> int:
    """Position of a signal name in a system's labels.

    Parameters
    ----------
    labels : sequence of str
        The system's input or output labels.
    name : str
        The name looked for.
    kind : str
        ``"input"`` or ``"output"``, for the error message.
    where : str
        What holds the labels, for the error message.

    Returns
    -------
    int

    Raises
    ------
    ValueError
        ``"unknown <kind> name ..."`` if ``name`` is not in ``labels``.
    """
    labels = list(labels)
    if name not in labels:
        raise ValueError(f"unknown {kind} name {name!r} in {where}; it has: {', '.join(labels)}")
    return labels.index(name)


def as_list(value) -> list:
    """A list or tuple as a list; anything else as a one-element list.

    Parameters
    ----------
    value : object
        A single item or a sequence of them.

    Returns
    -------
    list
    """
    if isinstance(value, (list, tuple)):
        return list(value)
    return [value]


def curve_labels(labels, n: int, default) -> list[str]:
    """Legend entries: the given ones (one per curve), or ``default(i)`` for each curve.

    Parameters
    ----------
    labels : str, sequence of str or None
        Given entries.
    n : int
        Number of curves.
    default : callable
        ``default(i)`` is the entry of curve ``i`` when ``labels`` is None.

    Returns
    -------
    list of str

    Raises
    ------
    ValueError
        If ``labels`` does not have ``n`` entries.
    """
    if labels is None:
        return [default(i) for i in range(n)]
    labels = [labels] if isinstance(labels, str) else list(labels)
    if len(labels) != n:
        raise ValueError(f"labels must have one entry per curve ({n}), got {len(labels)}")
    return [str(x) for x in labels]


def control_plot(fig, axes, lines) -> control.ControlPlot:
    """The :class:`control.ControlPlot` of a figure drawn on a grid of axes.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    axes : array_like of matplotlib.axes.Axes
        The axes grid (rows, columns); a 1-D array is one column.
    lines : dict
        ``{(row, column): [Line2D, ...]}``, the data lines of each axes
        (axes not in the dict get an empty list).

    Returns
    -------
    control.ControlPlot
        ``lines`` an object array of lists of Line2D and ``axes`` a 2-D
        object array, both of the grid's shape; ``legend`` an object array
        of that shape holding each axes' legend or None.
    """
    axes = np.asarray(axes, dtype=object)
    if axes.ndim == 1:
        axes = axes[:, None]
    grid = np.empty(axes.shape, dtype=object)
    legends = np.empty(axes.shape, dtype=object)
    for idx in np.ndindex(axes.shape):
        grid[idx] = list(lines.get(idx, []))
        legends[idx] = axes[idx].get_legend()
    return control.ControlPlot(grid, axes, fig, legends)
