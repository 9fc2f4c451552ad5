"""Poles of a linear system and the zeros of one of its channels, decoupling zeros cancelled.

The invariant zeros of a single-input single-output channel
(:func:`control.zeros`) include its *decoupling zeros*: modes the input
cannot excite or the output cannot see. Each coincides with a pole and
cancels it in the channel's transfer function. In the model, the ground
inputs cannot reach the two torsional blocks of the wheels
(:attr:`~motocontrol.MotorcycleModel.modal_blocks`), so every channel from a
ground input has their 8 modes as decoupling zeros. :func:`channel_pole_zero`
removes them (a zero within a relative distance ``rtol`` of a pole of the
channel cancels that pole), and puts the zeros at the origin exactly there:
an acceleration per displacement input is ``s^2`` times a displacement
response, so it has a double zero at ``s = 0``, which an eigenvalue solver
returns as two tiny numbers of either sign.

>>> import motocontrol as mc
>>> from motocontrol.polezero import channel_pole_zero
>>> pz = channel_pole_zero(mc.build_model(), "z_ddot", "zg_f")
>>> pz.poles.size, pz.zeros.size, pz.n_cancelled, pz.n_origin
(20, 11, 8, 2)
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass

import control
import numpy as np

from ._validate import check_continuous, readonly
from .model import MotorcycleModel
from .signals import INPUTS

__all__ = ["ChannelPoleZero", "channel_pole_zero"]


@dataclass(frozen=True)
class ChannelPoleZero:
    """Poles of a system and the transmission zeros of one channel.

    Made by :func:`channel_pole_zero`; the arrays are read-only.

    Attributes
    ----------
    poles : numpy.ndarray
        Every pole of the system [1/s] (complex), the eigenvalues of its
        state matrix, ``nstates`` of them.
    zeros : numpy.ndarray
        Zeros [1/s] (complex) of the channel ``output/input`` after the
        cancellation, those at the origin exactly 0; empty without a channel.
    cancelled : numpy.ndarray
        The invariant zeros [1/s] left out because each coincides with a
        pole of the channel (decoupling zeros).
    output : str or None
        The channel's output (None: poles only).
    input : str or None
        The channel's input (None: poles only).
    rtol : float or None
        Relative tolerance of the cancellation (None: nothing cancelled).
    nstates : int
        States of the system.
    name : str
        The system's name.
    """

    poles: np.ndarray
    zeros: np.ndarray
    cancelled: np.ndarray
    output: str | None
    input: str | None
    rtol: float | None
    nstates: int
    name: str

    @property
    def n_cancelled(self) -> int:
        """Number of zeros left out as cancelling a pole."""
        return int(self.cancelled.size)

    @property
    def n_origin(self) -> int:
        """Number of zeros at the origin ``s = 0``."""
        return int(np.count_nonzero(self.zeros == 0))

    @property
    def channel(self) -> str | None:
        """``"output/input"``, or None for the poles only."""
        return None if self.output is None else f"{self.output}/{self.input}"

    def to_pandas(self):
        """One row per pole and zero: where it lies, its frequency and damping.

        Returns
        -------
        pandas.DataFrame
            Columns ``kind`` (``"pole"``, ``"zero"`` or ``"cancelled zero"``),
            ``real_1_s`` (Re s [1/s]), ``imag_rad_s`` (Im s [rad/s]),
            ``frequency_hz`` (natural frequency ``|s|/(2 pi)`` [Hz]) and
            ``damping_ratio`` (``-Re(s)/|s|`` [-], NaN at the origin); poles
            first, then the zeros, then the cancelled zeros.
        """
        import pandas as pd

        rows = []
        for kind, values in (("pole", self.poles), ("zero", self.zeros),
                             ("cancelled zero", self.cancelled)):
            for s in values:
                mag = abs(s)
                rows.append((kind, s.real, s.imag, mag / (2 * np.pi),
                             -s.real / mag if mag > 0 else np.nan))
        return pd.DataFrame(rows, columns=["kind", "real_1_s", "imag_rad_s", "frequency_hz",
                                           "damping_ratio"])

    def plot(self, **kwargs) -> control.ControlPlot:
        """Draw the poles and zeros with :func:`motocontrol.plotting.pole_zero_chart`.

        Parameters
        ----------
        **kwargs
            Keywords of :func:`~motocontrol.plotting.pole_zero_chart`
            (``damping_panel``, ``title``, ``fig``).

        Returns
        -------
        control.ControlPlot
            As :func:`~motocontrol.plotting.pole_zero_chart`.
        """
        from .plotting.polezero import pole_zero_chart

        return pole_zero_chart(self, **kwargs)


def _cancel(zeros: np.ndarray, poles: np.ndarray,
            rtol: float) -> tuple[np.ndarray, np.ndarray]:
    """Split zeros into those kept and those within rtol * max(|p|, 1) of a free pole."""
    free = list(poles)
    kept, dropped = [], []
    for z in zeros:
        if free:
            d = np.abs(np.asarray(free) - z)
            k = int(np.argmin(d))
            if d[k] <= rtol * max(abs(free[k]), 1.0):
                free.pop(k)
                dropped.append(z)
                continue
        kept.append(z)
    return np.asarray(kept, dtype=complex), np.asarray(dropped, dtype=complex)


def _check_rtol(value, name: str, allow_none: bool) -> float | None:
    if value is None and allow_none:
        return None
    if (isinstance(value, bool) or not isinstance(value, numbers.Real)
            or not np.isfinite(value) or value < 0):
        what = "a non-negative number or None" if allow_none else "a non-negative number"
        raise ValueError(f"{name} must be {what}, got {value!r}")
    return float(value)


def channel_pole_zero(system, output: str | None = None, input: str | None = None, *,
                      rtol: float | None = 1e-6,
                      origin_rtol: float = 1e-7) -> ChannelPoleZero:
    """Poles of a system and the zeros of one SISO channel, decoupling zeros cancelled.

    The zeros are the invariant zeros of the channel (:func:`control.zeros`
    of the one-input one-output system) without those that cancel a pole:
    a zero within ``rtol * max(|p|, 1)`` of a pole ``p`` of the channel is
    a decoupling zero (a mode the input cannot excite or the output cannot
    see) and is left out, each pole cancelling at most one zero, nearest
    first. A zero within ``origin_rtol * max(1, max |p|)`` of the origin is
    put exactly at 0.

    Parameters
    ----------
    system : MotorcycleModel or control.StateSpace
        A model gives its 20-state
        :meth:`~motocontrol.MotorcycleModel.state_space`; a state-space
        system (e.g. a closed loop) is taken as it is.
    output : str, optional
        The channel's output name (give both ``output`` and ``input``, or
        neither for the poles only).
    input : str, optional
        The channel's input name.
    rtol : float or None
        Relative distance [-] at which a zero cancels a pole (default
        1e-6). ``None`` keeps every invariant zero.
    origin_rtol : float
        Relative distance [-], against the largest pole magnitude, within
        which a zero counts as at the origin (default 1e-7).

    Returns
    -------
    ChannelPoleZero
        The poles, the zeros after the cancellation, the cancelled zeros and
        the channel; ``.plot()`` draws them, ``.to_pandas()`` tabulates them.

    Raises
    ------
    ValueError
        If only one of ``output`` and ``input`` is given, for an unknown
        name, an output without a proper realization, a bad tolerance, or a
        discrete-time system (``dt`` > 0: not supported yet).
    TypeError
        If ``system`` is neither a model nor a :class:`control.StateSpace`.

    See Also
    --------
    motocontrol.plotting.pole_zero_chart : Draws the result.
    motocontrol.modal_table : Frequencies and damping of the model's modes.
    control.zeros : Every invariant zero of a system.

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol.polezero import channel_pole_zero
    >>> pz = channel_pole_zero(mc.build_model(), "z_saddle_ddot", "zg_f")
    >>> pz.channel, pz.n_cancelled
    ('z_saddle_ddot/zg_f', 8)
    >>> pz.to_pandas().columns.tolist()
    ['kind', 'real_1_s', 'imag_rad_s', 'frequency_hz', 'damping_ratio']
    """
    if (output is None) != (input is None):
        raise ValueError("give both output and input for the zeros of a channel, or neither")
    rtol = _check_rtol(rtol, "rtol", allow_none=True)
    origin_rtol = _check_rtol(origin_rtol, "origin_rtol", allow_none=False)
    if isinstance(system, MotorcycleModel):
        full = system.state_space(system.proper_outputs)  # the poles; outputs by name
        siso = None
        if output is not None:
            if input not in INPUTS:
                raise ValueError(f"unknown input name {input!r} in the model; it has: "
                                 f"{', '.join(INPUTS)}")
            siso = system.state_space([output])[:, INPUTS.index(input)]
    elif isinstance(system, control.StateSpace):
        full = check_continuous(system, f"system {system.name!r}")
        siso = None
        if output is not None:
            for name, labels, kind in ((output, system.output_labels, "output"),
                                       (input, system.input_labels, "input")):
                if name not in labels:
                    raise ValueError(f"unknown {kind} name {name!r} in system "
                                     f"{system.name!r}; it has: {', '.join(labels)}")
            siso = system[system.output_labels.index(output), system.input_labels.index(input)]
    else:
        raise TypeError(f"system must be a MotorcycleModel or a control.StateSpace, got "
                        f"{type(system).__name__}")
    poles = np.asarray(control.poles(full), dtype=complex)
    zeros = np.zeros(0, complex)
    cancelled = np.zeros(0, complex)
    if siso is not None:
        zeros = np.asarray(control.zeros(siso), dtype=complex)
        if rtol is not None:
            zeros, cancelled = _cancel(zeros, np.asarray(control.poles(siso)), rtol)
        scale = max(1.0, float(np.max(np.abs(poles), initial=0.0)))
        zeros = np.where(np.abs(zeros) < origin_rtol * scale, 0.0, zeros)
    return ChannelPoleZero(poles=readonly(poles, complex), zeros=readonly(zeros, complex),
                           cancelled=readonly(cancelled, complex), output=output, input=input,
                           rtol=rtol, nstates=int(full.nstates), name=str(full.name))
