"""Pole-zero chart: the s-plane and a natural-frequency/damping panel."""

from __future__ import annotations

import control
import numpy as np

from .._figures import control_plot, new_figure

__all__ = ["pole_zero_chart"]

_FIELDS = ("poles", "zeros", "cancelled", "output", "input", "nstates", "name")


def pole_zero_chart(data, *, damping_panel: bool = True, title: str | None = None,
                    fig=None) -> control.ControlPlot:
    """Draw the poles of a system and the zeros of one channel, and their frequency and damping.

    The analysis (which zeros cancel a pole, which lie at the origin) is
    :func:`motocontrol.polezero.channel_pole_zero`; this draws its result,
    as its ``.plot()`` does.

    Parameters
    ----------
    data : ChannelPoleZero
        From :func:`motocontrol.polezero.channel_pole_zero`.
    damping_panel : bool
        Add a second panel: natural frequency ``|s|/(2 pi)`` [Hz] against
        damping ratio ``-Re(s)/|s|`` [-] of each pole and zero in the upper
        half plane (the zeros at the origin, where the ratio is undefined,
        are left out of it).
    title : str, optional
        Figure title (default names the system's states and the channel).
    fig : matplotlib.figure.Figure, optional
        Empty figure to draw into (default a new one).

    Returns
    -------
    control.ControlPlot
        ``cplt.axes`` has shape (1, 2), or (1, 1) without the damping panel.
        ``cplt.axes[0, 0]``: Re s [1/s] against Im s [rad/s], poles ``x``,
        zeros ``o``, the legend saying how many zeros lie at the origin and
        how many were cancelled; ``cplt.lines[0, 0]`` is ``[poles, zeros]``
        (``[poles]`` without a channel). ``cplt.axes[0, 1]``: the damping
        panel, ``cplt.lines[0, 1]`` its lines (poles, then zeros if any).
        ``cplt.legend`` holds each axes' legend (or None).

    Raises
    ------
    TypeError
        If ``data`` is not a pole-zero result.

    See Also
    --------
    motocontrol.polezero.channel_pole_zero : The poles and zeros drawn here.
    control.pole_zero_plot : python-control's pole-zero map of LTI systems.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import motocontrol as mc
    >>> from motocontrol.polezero import channel_pole_zero
    >>> cplt = mc.plotting.pole_zero_chart(channel_pole_zero(mc.build_model(), "z_ddot", "zg_f"))
    >>> cplt.axes.shape, [len(ln.get_xdata()) for ln in cplt.lines[0, 0]]
    ((1, 2), [20, 11])
    >>> plt.close(cplt.figure)
    """
    if not all(hasattr(data, a) for a in _FIELDS):
        raise TypeError(f"data must be a ChannelPoleZero (from "
                        f"motocontrol.polezero.channel_pole_zero), got {type(data).__name__}")
    poles = np.asarray(data.poles, dtype=complex)
    zeros = np.asarray(data.zeros, dtype=complex)
    channel = data.output is not None
    fig = new_figure(fig, (11.0 if damping_panel else 6.0, 5.5))
    axes = fig.subplots(1, 2 if damping_panel else 1, squeeze=False)
    ax = axes[0, 0]
    ax.axhline(0, color="0.6", lw=0.8)
    ax.axvline(0, color="0.6", lw=0.8)
    pole_line, = ax.plot(poles.real, poles.imag, "x", ms=9, mew=2, color="C3",
                         label=f"poles ({poles.size})", linestyle="none")
    lines = {(0, 0): [pole_line]}
    if channel:
        n0 = int(np.count_nonzero(zeros == 0))
        dropped = int(np.size(data.cancelled))
        zlabel = f"zeros of {data.output}/{data.input} ({zeros.size}"
        zlabel += f", {n0} at the origin" if n0 else ""
        zlabel += f"; {dropped} pole-cancelling omitted)" if dropped else ")"
        zero_line, = ax.plot(zeros.real, zeros.imag, "o", ms=8, mfc="none", mew=1.5,
                             color="C0", label=zlabel, linestyle="none")
        lines[(0, 0)].append(zero_line)
    ax.set_xlabel("Re s [1/s]")
    ax.set_ylabel("Im s [rad/s]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", loc="best")
    ax.set_title("s-plane", fontsize="medium")
    if damping_panel:
        ax2 = axes[0, 1]
        lines[(0, 1)] = []
        for vals, mk, col, lab in ((poles, "x", "C3", "poles"), (zeros, "o", "C0", "zeros")):
            v = vals[(vals.imag >= 0) & (np.abs(vals) > 0)]
            if v.size == 0:
                continue
            line, = ax2.plot(np.abs(v) / (2 * np.pi), -v.real / np.abs(v), mk, color=col,
                             mfc="none" if mk == "o" else col, ms=8, label=lab,
                             linestyle="none")
            lines[(0, 1)].append(line)
        ax2.set_xscale("log")
        ax2.set_xlabel("natural frequency |s|/(2 pi) [Hz]")
        ax2.set_ylabel("damping ratio -Re(s)/|s| [-]")
        ax2.grid(True, which="both", alpha=0.3)
        ax2.set_title("frequency and damping (upper half plane)", fontsize="medium")
        if len(ax2.lines) > 1:
            ax2.legend(fontsize="small")
    what = f"and zeros of {data.output}/{data.input}" if channel else ""
    fig.suptitle(title or f"Poles of the {data.nstates}-state system {what}".strip())
    return control_plot(fig, axes, lines)
