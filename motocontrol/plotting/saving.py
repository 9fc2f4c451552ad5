"""Saving a figure with one layout pass: :func:`save_figure`."""

from __future__ import annotations

import math
from os import PathLike

from matplotlib.figure import Figure

from .._figures import freeze_layout

__all__ = ["save_figure"]


def save_figure(fig, path: str | PathLike, *, dpi: float = 100, **savefig_kwargs) -> None:
    """Write a figure to a file, laid out once.

    matplotlib's :meth:`~matplotlib.figure.Figure.savefig` of a figure with a
    layout engine (constrained layout, or the placeholder ``tight_layout``
    leaves) first makes a draw of its own to lay the figure out, then draws
    it again into the file: about twice the time. Here the engine lays the
    figure out once and is then removed, so the file is drawn once; the
    picture is the same. The figure's layout stays frozen afterwards (later
    changes to it are not laid out again).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure, e.g. ``cplt.figure`` of a :class:`control.ControlPlot`.
    path : str or path-like
        The file; its suffix gives the format, as for ``savefig``.
    dpi : float, default 100
        Resolution [dots per inch].
    **savefig_kwargs
        Passed to :meth:`~matplotlib.figure.Figure.savefig`.

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib Figure.
    ValueError
        If ``dpi`` is not a positive finite number; nothing is written.

    See Also
    --------
    matplotlib.figure.Figure.savefig

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> import motocontrol as mc
    >>> cplt = mc.plotting.frf_plot(mc.build_model(), ["z_saddle_ddot"], ["zg_f"],
    ...                             omega=2 * np.pi * np.geomspace(0.5, 50, 50))
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     mc.plotting.save_figure(cplt.figure, pathlib.Path(folder) / "bode.png")
    >>> plt.close(cplt.figure)
    """
    if not isinstance(fig, Figure):
        raise TypeError(f"fig must be a matplotlib Figure (e.g. cplt.figure), got "
                        f"{type(fig).__name__}")
    if isinstance(dpi, bool) or not isinstance(dpi, (int, float)) or not (
            math.isfinite(dpi) and dpi > 0):
        raise ValueError(f"dpi [dots per inch] must be a positive finite number, got {dpi!r}")
    # laid out at the file's resolution, as savefig itself would (text extents in pixels)
    screen = fig.dpi
    fig.dpi = dpi
    try:
        freeze_layout(fig)
    finally:
        fig.dpi = screen
    fig.savefig(path, dpi=dpi, **savefig_kwargs)
