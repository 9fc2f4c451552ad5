"""Loop diagnostics at the plant input: margins, sensitivity peaks, static compliance.

The loop is broken at the plant input, the actuator forces ``u_r``,
``u_f``. The controller's output is added to the plant input directly
(``u = K y``, positive feedback in :func:`~motocontrol.control.close_loop`),
so the negative-feedback loop transfer there is ``L = -K P`` with ``P`` the
plant from the actuator forces to the signals the controller reads
(:func:`loop_transfer`). From it:

* loop-at-a-time margins at each actuator, the other loop closed: gain
  and phase margins, the crossover frequencies, the least distance to -1
  (the frequency-data algorithm of :func:`control.stability_margins` run
  on the loop's exact response, crossings found on a grid of 100 points per
  decade refined at the resonances and solved by
  :func:`scipy.optimize.brentq`: python-control's polynomial route
  overflows for high-order controllers, its spline fit fails on such
  grids);
* the MIMO disk margin (balanced, skew 0; :func:`control.disk_margins`,
  the structured-singular-value bound of slycot's AB13MD for two loops):
  the loop stays stable for simultaneous independent gain and phase
  changes at both actuators inside the disk of that size (Seiler, Packard
  and Gahinet, "An introduction to disk margins", IEEE Control Systems
  Magazine 40(5), 2020);
* the peaks of the largest singular values of ``S = (I + L)^-1`` and
  ``T = L (I + L)^-1`` and their frequencies;
* the static compliance: the sag of the sprung mass's centre of gravity
  (coordinate ``z``) per newton of a static vertical load on it, closed
  loop and passive, and their ratio (a controller that cancels the springs'
  static stiffness makes the bike sink under a passenger);
* the controller's own poles and whether it is stable by itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np
import scipy.optimize

from .._figures import new_figure
from .._text import text_table
from ..model import MotorcycleModel
from ..signals import COORDINATES
from ..stability import check_steady_state
from ._checks import ControlDesignError
from .._grid import low_edge, refined_grid

__all__ = ["ActuatorMargins", "LoopDiagnostics", "loop_transfer", "loop_diagnostics",
           "disk_margin", "margin_grid", "static_compliance", "check_disk_margin"]

#: The plant inputs a controller may drive, in order.
ACTUATORS = ("u_r", "u_f")
_F_LO, _F_HI = 1e-2, 1e3
#: |L| below this share of its peak on the grid is a zero of the loop, not a crossover.
_ZERO_LOOP_RTOL = 1e-8
#: Relative tolerance below 2 at which a balanced disk margin counts as 2 (unbounded gain).
_DISK_TWO_RTOL = 1e-9


def _parts(loop):
    """(model, controller, name) of a linear closed loop (duck-typed: no import of loop)."""
    model = getattr(loop, "model", None)
    controller = getattr(loop, "controller", None)
    if not isinstance(model, MotorcycleModel) or not isinstance(controller,
                                                                 control.InputOutputSystem):
        raise TypeError(f"loop must be a closed loop of motocontrol.control (close_loop), got "
                        f"{type(loop).__name__}")
    name = getattr(loop, "name", controller.name)
    if not isinstance(controller, control.StateSpace):
        raise ValueError(f"closed loop {name!r} has a nonlinear controller: it has no loop "
                         f"transfer, margins or static compliance (linearize it first)")
    return model, controller, name


def _dt(controller) -> float:
    dt = controller.dt
    if dt is True:
        raise ValueError(f"controller {controller.name!r} is discrete-time with an "
                         f"unspecified sample time dt = True: give dt [s]")
    return 0.0 if dt is None else float(dt)


def _plant(model: MotorcycleModel, reads, actuators, *, load: bool = False,
           extra=()) -> control.StateSpace:
    """Ride plant from the actuators (and a static load on ``z``) to the reads.

    A read that is a plant input, not an output (a preview of the road), does
    not depend on the actuators: its row is zero. ``load`` adds the input
    ``F_z`` [N], a vertical force on the sprung mass at its centre of gravity:
    its generalized force is the unit vector of coordinate ``z`` (virtual
    work), entering ``q'' = M^-1 (... + e_z F_z)`` (the model's own M) and the
    acceleration outputs through their ``Ca`` rows.
    """
    outs = list(model.outputs.names)
    rows = [r for r in list(reads) + list(extra) if r in outs]
    rows = list(dict.fromkeys(rows))
    ride = model.ride_state_space(rows)
    cols = [ride.input_labels.index(a) for a in actuators]
    A, B = ride.A, ride.B[:, cols]
    C, D = ride.C, ride.D[:, cols]
    inputs = list(actuators)
    if load:
        Minv = np.linalg.inv(model.M)
        acc = Minv[:, COORDINATES.index("z")]
        b = np.zeros((ride.nstates, 1))
        for k, s in enumerate(ride.state_labels):
            if s.endswith("_dot"):
                b[k, 0] = acc[COORDINATES.index(s[:-4])]
        Ca = model.outputs.Ca[[outs.index(r) for r in rows]]
        B = np.hstack([B, b])
        D = np.hstack([D, (Ca @ acc)[:, None]])
        inputs.append("F_z")
    names = list(dict.fromkeys(list(reads) + list(extra)))
    Cf = np.zeros((len(names), A.shape[0]))
    Df = np.zeros((len(names), B.shape[1]))
    for i, r in enumerate(names):
        if r in rows:
            Cf[i], Df[i] = C[rows.index(r)], D[rows.index(r)]
    return control.ss(A, B, Cf, Df, inputs=inputs, outputs=names, name="plant")


def loop_transfer(loop) -> control.StateSpace:
    """The negative-feedback loop transfer at the plant input, ``L = -K P``.

    ``P`` is the ride plant from the actuator forces the controller drives
    to the signals it reads, ``K`` the controller; with ``u = K y`` added to
    the plant input, breaking the loop at ``u`` gives the return ``-K P``
    in the negative-feedback convention of :func:`control.stability_margins`
    and :func:`control.disk_margins`. A discrete controller (``dt`` > 0)
    sees the plant discretized by zero-order hold at its sample time
    (:func:`control.c2d`); a loop's one-sample computation delay is part of
    its controller (``loop.controller``). An actuator bandwidth
    (:class:`~motocontrol.control.Actuator`) puts its first-order lag
    between the controller and the plant; of a force-limited loop, the
    unsaturated (small-signal) loop is given.

    Parameters
    ----------
    loop : ClosedLoop
        A linear closed loop (:func:`~motocontrol.control.close_loop`).

    Returns
    -------
    control.StateSpace
        Inputs the broken actuator inputs (``u_r``, ``u_f``), outputs the
        controller's return ``-u_r``, ``-u_f`` named ``L_u_r``, ``L_u_f``,
        the controller's sample time.

    Raises
    ------
    TypeError
        If ``loop`` is not a closed loop.
    ValueError
        If its controller is nonlinear, or discrete with ``dt = True``.

    See Also
    --------
    loop_diagnostics : margins, sensitivity peaks and static compliance from it.
    """
    model, K, _ = _parts(loop)
    dt = _dt(K)
    acts = list(K.output_labels)
    P = _plant(model, K.input_labels, acts)
    if dt > 0:
        P = control.c2d(P, dt, "zoh")
    info = getattr(loop, "info", None) or {}
    act = info.get("actuator")
    if getattr(act, "bandwidth_hz", None) is not None:
        K = control.append(*[act.lag(a, a) for a in acts]) * K
    L = -(K * P)
    return control.ss(L.A, L.B, L.C, L.D, L.dt, inputs=acts, outputs=[f"L_{a}" for a in acts],
                      name=f"L_{K.name}")


@dataclass(frozen=True)
class ActuatorMargins:
    """Loop-at-a-time margins at one actuator, the other loop closed.

    Attributes
    ----------
    actuator : str
        ``"u_r"`` or ``"u_f"``.
    gain_margin : float or None
        Gain margin [-] (factor). None: no phase crossover (the phase of
        the loop never reaches -180 deg on the grid), the gain may grow
        without bound.
    phase_margin_deg : float or None
        Phase margin [deg]: 180 deg plus the loop's phase at the gain
        crossover, in (-180, 180] (python-control's convention). A positive
        value is the phase lag the loop tolerates; a negative one, -105 deg
        say, means the loop's own phase leads (the loop tolerates a phase
        lead of 105 deg and a lag of 255 deg), not that it is unstable:
        stability is the closed-loop poles' and the disk margin's. None: no
        gain crossover (``|L|`` never crosses 1), the phase may change
        without bound.
    stability_margin : float
        Least distance of the loop's Nyquist curve to -1 [-].
    phase_crossover_hz : float or None
        Frequency of the gain margin [Hz] (None without a crossing; 0
        when the loop is real negative at DC: a real closed-loop pole
        crosses the origin at that gain).
    gain_crossover_hz : float or None
        Frequency of the phase margin [Hz] (None without a crossing).
    """

    actuator: str
    gain_margin: float | None
    phase_margin_deg: float | None
    stability_margin: float
    phase_crossover_hz: float | None
    gain_crossover_hz: float | None

    @property
    def gain_margin_db(self) -> float | None:
        """The gain margin in dB (None: no phase crossover, the gain may grow without bound)."""
        return None if self.gain_margin is None else 20 * math.log10(self.gain_margin)


@dataclass(frozen=True)
class LoopDiagnostics:
    """Margins, sensitivity peaks and static compliance of a closed loop.

    Attributes
    ----------
    name : str
        Loop name.
    margins : tuple of ActuatorMargins
        Loop-at-a-time margins, one per driven actuator.
    disk_margin : float
        MIMO balanced disk margin at the plant input [-] (alpha: the loop
        is stable for simultaneous gain and phase changes in the disk of
        that size at every actuator; 2 is the most a loop can have whose
        return vanishes at some frequency, as a strictly proper one does).
    disk_gain_margin_db : float or None
        Its symmetric gain margin [dB], ``20 log10((2 + alpha)/(2 -
        alpha))``. None: unbounded (a disk margin of 2 or more, e.g. the
        passive loop ``L = 0``: the disk then holds the whole positive
        real axis, any gain factor in (0, inf) is tolerated).
    disk_phase_margin_deg : float
        Its phase margin [deg], ``2 atan(alpha/2)``: finite for every
        disk margin (90 at 2, below 180 above).
    disk_margin_hz : float
        Frequency of the smallest disk margin [Hz] (0: the static point).
    sensitivity_peak : float
        Peak of the largest singular value of ``S = (I + L)^-1`` [-].
    sensitivity_peak_hz : float
        Its frequency [Hz].
    complementary_peak : float
        Peak of the largest singular value of ``T = L (I + L)^-1`` [-].
    complementary_peak_hz : float
        Its frequency [Hz].
    static_compliance : float
        Static sag of the sprung mass's centre of gravity per newton of a
        static vertical load on it, closed loop [m/N].
    passive_compliance : float
        The same of the passive suspension [m/N].
    controller_poles : numpy.ndarray
        The controller's own poles ([1/s], or z-plane for a discrete one).
    controller_stable : bool
        Whether the controller is stable by itself (every pole with a
        negative real part, or inside the unit circle; a static gain is).
    controller_dt : float
        The controller's sample time [s] (0: continuous).
    frequencies_hz : numpy.ndarray
        The evaluation grid [Hz]: by default from 0 (the static point,
        unless the loop has an integrator; module notes).
    sensitivity, complementary : numpy.ndarray
        Largest singular values of S and T on the grid [-].
    disk_margins : numpy.ndarray
        Balanced disk margin per frequency on the grid [-].
    """

    name: str
    margins: tuple
    disk_margin: float
    disk_gain_margin_db: float | None
    disk_phase_margin_deg: float
    disk_margin_hz: float
    sensitivity_peak: float
    sensitivity_peak_hz: float
    complementary_peak: float
    complementary_peak_hz: float
    static_compliance: float
    passive_compliance: float
    controller_poles: np.ndarray
    controller_stable: bool
    controller_dt: float
    frequencies_hz: np.ndarray
    sensitivity: np.ndarray
    complementary: np.ndarray
    disk_margins: np.ndarray

    @property
    def compliance_ratio(self) -> float:
        """Closed-loop over passive static compliance [-] (> 1: softer than the passive bike)."""
        return self.static_compliance / self.passive_compliance

    def margin(self, actuator: str) -> ActuatorMargins:
        """The loop-at-a-time margins at one actuator.

        Parameters
        ----------
        actuator : {"u_r", "u_f"}
            A driven actuator.

        Returns
        -------
        ActuatorMargins
            Its margins.
        """
        for m in self.margins:
            if m.actuator == actuator:
                return m
        raise ValueError(f"actuator {actuator!r} is not driven by {self.name!r}; it drives "
                         f"{[m.actuator for m in self.margins]}")

    def table(self) -> str:
        """Text table: one line per actuator, then the MIMO figures.

        Returns
        -------
        str
            Loop-at-a-time gain [dB] and phase [deg] margins per actuator,
            the disk margin, the S and T peaks, the compliance ratio; an
            unbounded margin (no crossover, or a disk margin of 2 or more)
            shows as ``none``.
        """
        head = ("actuator", "GM [dB]", "PM [deg]", "at [Hz]", "min |1+L|")
        rows = [(m.actuator, _fmt(m.gain_margin_db, ".1f"), _fmt(m.phase_margin_deg, ".1f"),
                 "-" if m.gain_crossover_hz is None else f"{m.gain_crossover_hz:.2f}",
                 f"{m.stability_margin:.3f}") for m in self.margins]
        cp = self.controller_poles
        worst = ("-" if cp.size == 0 else
                 f"{(np.abs(cp).max() if self.controller_dt > 0 else cp.real.max()):.4g}")
        lines = [text_table(head, rows, right=(1, 2, 3, 4)),
                 "PM: 180 deg + phase of L at |L| = 1, in (-180, 180]; negative: L leads "
                 "(a tolerated phase lead), not instability", "",
                 f"disk margin {self.disk_margin:.3f} (+-{_fmt(self.disk_gain_margin_db, '.1f')}"
                 f" dB, +-{self.disk_phase_margin_deg:.1f} deg) at {self.disk_margin_hz:.2f} Hz",
                 f"peak |S| {self.sensitivity_peak:.3f} at {self.sensitivity_peak_hz:.2f} Hz, "
                 f"peak |T| {self.complementary_peak:.3f} at {self.complementary_peak_hz:.2f} Hz",
                 f"static compliance {self.static_compliance:.4g} m/N, "
                 f"{self.compliance_ratio:.3g} x passive",
                 f"controller {'stable' if self.controller_stable else 'UNSTABLE'} "
                 f"({cp.size} poles, worst {worst})"]
        return "\n".join(lines)

    def to_pandas(self):
        """The figures as a one-row data frame (units in the column names).

        Returns
        -------
        pandas.DataFrame
            Columns ``controller``, ``disk_margin``, ``disk_gain_margin_db``,
            ``disk_phase_margin_deg``, ``disk_margin_hz``, ``s_peak``,
            ``s_peak_hz``, ``t_peak``, ``t_peak_hz``,
            ``static_compliance_m_per_n``, ``passive_compliance_m_per_n``,
            ``compliance_ratio``, ``controller_stable``, then per actuator
            ``gain_margin_db_<u>``, ``phase_margin_deg_<u>``,
            ``gain_crossover_hz_<u>``, ``stability_margin_<u>``. The
            columns that may lack a value (``disk_gain_margin_db``, the
            per-actuator gain and phase margins and the crossover
            frequency) have pandas' nullable ``Float64`` type, ``<NA>`` for
            an unbounded margin or a missing crossing.
        """
        import pandas as pd

        row = {"controller": self.name, "disk_margin": self.disk_margin,
               "disk_gain_margin_db": self.disk_gain_margin_db,
               "disk_phase_margin_deg": self.disk_phase_margin_deg,
               "disk_margin_hz": self.disk_margin_hz, "s_peak": self.sensitivity_peak,
               "s_peak_hz": self.sensitivity_peak_hz, "t_peak": self.complementary_peak,
               "t_peak_hz": self.complementary_peak_hz,
               "static_compliance_m_per_n": self.static_compliance,
               "passive_compliance_m_per_n": self.passive_compliance,
               "compliance_ratio": self.compliance_ratio,
               "controller_stable": self.controller_stable}
        for m in self.margins:
            row[f"gain_margin_db_{m.actuator}"] = m.gain_margin_db
            row[f"phase_margin_deg_{m.actuator}"] = m.phase_margin_deg
            row[f"gain_crossover_hz_{m.actuator}"] = m.gain_crossover_hz
            row[f"stability_margin_{m.actuator}"] = m.stability_margin
        df = pd.DataFrame([row])
        optional = ["disk_gain_margin_db"] + [f"{c}_{m.actuator}" for m in self.margins
                                              for c in ("gain_margin_db", "phase_margin_deg",
                                                        "gain_crossover_hz")]
        return df.astype({c: "Float64" for c in optional})

    def plot(self, *, fig=None) -> control.ControlPlot:
        """Largest singular values of S and T, and the disk margin, against frequency.

        Parameters
        ----------
        fig : matplotlib.figure.Figure, optional
            An empty figure to draw in.

        Returns
        -------
        control.ControlPlot
            Two axes in a column: ``sigma_max(S)`` and ``sigma_max(T)``
            [-] (log-log), and the disk margin [-] per frequency with its
            minimum marked; the grid's positive frequencies (a minimum at
            the static point 0 Hz is marked at the lowest of them).
        """
        fig = new_figure(fig, (7.5, 6.0))
        axes = np.atleast_2d(fig.subplots(2, 1, sharex=True, squeeze=False))
        lines = np.empty(axes.shape, dtype=object)
        pos = self.frequencies_hz > 0  # the static point (0 Hz) has no place on a log axis
        f = self.frequencies_hz[pos]
        ax = axes[0, 0]
        lines[0, 0] = (ax.loglog(f, self.sensitivity[pos],
                                 label=f"S, peak {self.sensitivity_peak:.3g}")
                       + ax.loglog(f, self.complementary[pos],
                                   label=f"T, peak {self.complementary_peak:.3g}"))
        ax.set_ylabel("largest singular value [-]")
        ax.legend(fontsize="small")
        ax.grid(True, which="both", alpha=0.25)
        ax = axes[1, 0]
        at = "0 Hz (static, drawn at the lowest frequency)" if self.disk_margin_hz == 0 else \
            f"{self.disk_margin_hz:.3g} Hz"
        lines[1, 0] = (ax.semilogx(f, self.disk_margins[pos], label="disk margin")
                       + ax.semilogx([max(self.disk_margin_hz, f[0])], [self.disk_margin], "o",
                                     label=f"min {self.disk_margin:.3g} at {at}"))
        ax.set_ylabel("balanced disk margin [-]")
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylim(0, min(2.5, max(1.2 * float(np.max(self.disk_margins)), 0.1)))
        ax.legend(fontsize="small")
        ax.grid(True, which="both", alpha=0.25)
        fig.suptitle(f"{self.name}: loop at the plant input (u_r, u_f)")
        return control.ControlPlot(lines, axes, fig)


def _fmt(value, spec: str) -> str:
    """A margin for a table: ``none`` when it is unbounded (None)."""
    return "none" if value is None else format(value, spec)


def _grid(L, dt: float, frequencies_hz, dense: bool = False) -> np.ndarray:
    if frequencies_hz is not None:
        f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
        if (f.ndim != 1 or f.size < 2 or not np.all(np.isfinite(f)) or np.any(f <= 0)
                or np.any(np.diff(f) <= 0)):
            raise ValueError("frequencies_hz [Hz] must be a 1-D, positive, finite, strictly "
                             "increasing grid of at least 2 points")
        if dt > 0 and f[-1] >= 0.5 / dt:
            raise ValueError(f"frequencies_hz [Hz] must stay below the Nyquist frequency "
                             f"{0.5 / dt:g} Hz of the discrete controller")
        return f
    n = L.ninputs
    closed = control.ss([], [], [], np.eye(n), dt=L.dt).feedback(L)
    # S, T and the disk margin peak at the closed loop's resonances; the crossings
    # of the loop-at-a-time margins also need the loop's own
    closed_poles = closed.poles() if L.nstates else np.zeros(0)
    loop_poles = L.poles() if L.nstates else np.zeros(0)
    return margin_grid(closed_poles, loop_poles, dt, dense=dense)


def margin_grid(closed_poles, loop_poles, dt: float = 0.0, *, dense: bool = False) -> np.ndarray:
    """The frequency grid [Hz] of the margins and sensitivity peaks of a loop.

    ``S = (I + L)^-1`` has the closed loop's poles and, as zeros, the
    loop's: the grid is log-spaced from two decades below the slowest of
    them (:func:`~motocontrol._grid.low_edge`) to 1 kHz (just below the
    Nyquist frequency of a discrete loop), refined around each lightly
    damped closed-loop pole (``dense``: also the loop's), and starts at 0 Hz
    unless the loop has an integrator (the extremum of a curve flat at low
    frequency is then at 0 Hz). :func:`disk_margin` and
    :func:`loop_diagnostics` sample on it; a population of loops samples
    each bike on its own grid from this function.

    Parameters
    ----------
    closed_poles : array_like
        Poles of the closed loop ``(I + L)^-1`` (s-plane [1/s]; z-plane
        [-] when ``dt`` > 0).
    loop_poles : array_like
        Poles of ``L`` (the plant's and the controller's), same plane.
    dt : float
        Sample time [s] of a discrete loop; 0 for continuous time.
    dense : bool
        Refine around the loop's poles too, 100 points per decade (the
        loop-at-a-time crossings); else 50 per decade around the closed
        loop's poles (the disk margin).

    Returns
    -------
    numpy.ndarray
        Sorted frequencies [Hz], no two within 1e-9 of each other (relative).
    """
    closed_poles = np.asarray(closed_poles, complex).ravel()
    loop_poles = np.asarray(loop_poles, complex).ravel()
    f_hi = _F_HI if dt == 0 else min(_F_HI, 0.5 / dt * (1 - 1e-6))
    if dt > 0:  # z-plane poles to s-plane
        closed_poles, loop_poles = (np.log(p[p != 0]) / dt for p in (closed_poles, loop_poles))
    f_lo, static = low_edge(np.concatenate([closed_poles, loop_poles]), _F_LO)
    poles = np.concatenate([closed_poles, loop_poles]) if dense else closed_poles
    if dense:
        f = refined_grid(poles, f_lo, f_hi)
    else:
        f = refined_grid(poles, f_lo, f_hi, per_decade=50, points=21, centre_points=21)
    # Two refinements about nearly equal poles leave points a rounding apart: one is
    # kept, so that a minimum's grid neighbours bracket it (they are distinct points)
    # and two routes to the same loop pick the same neighbours.
    f = f[np.concatenate([[True], np.diff(f) > 1e-9 * f[1:]])]
    return np.concatenate([[0.0], f]) if static else f


def _siso_margins(actuator: str, Li, f: np.ndarray, dt: float) -> ActuatorMargins:
    """Gain, phase and stability margins of a SISO loop, crossings refined on the exact response.

    The algorithm of :func:`control.stability_margins` for frequency data
    (sign changes on the grid, :func:`scipy.optimize.brentq` /
    :func:`scipy.optimize.minimize_scalar` between neighbours, the same
    selection: the gain margin closest to 1 in log, the phase margin
    smallest in magnitude), evaluated on the loop's exact response instead
    of a spline through sampled data: python-control's polynomial route
    overflows for loops of high order (an H-infinity controller) and its
    spline fit fails on grids refined around sharp resonances.
    """
    def ev(w):
        w = np.asarray(w, dtype=float)
        x = np.exp(1j * w * dt) if dt > 0 else 1j * w
        return np.asarray(Li(x.ravel(), warn_infinite=False), complex).reshape(w.shape)

    w = 2 * np.pi * f
    H = ev(w)

    def arg(x):
        return float(np.angle(-ev(x)))

    def mod(x):
        return float(np.abs(ev(x)) - 1.0)

    def dist(x):
        return float(np.abs(ev(x) + 1.0))

    a = np.angle(-H)
    k = np.where((np.diff(np.sign(a)) != 0) & (np.abs(np.diff(a)) < np.pi)
                 & (H.real[:-1] <= 0))[0]
    w180 = np.array([scipy.optimize.brentq(arg, w[i], w[i + 1]) for i in k])
    m = np.abs(H) - 1.0
    k = np.where(np.diff(np.sign(m)) != 0)[0]
    wc = np.array([scipy.optimize.brentq(mod, w[i], w[i + 1]) for i in k])
    d = np.abs(H + 1.0)
    j = int(np.argmin(d))
    lo, hi = w[max(j - 1, 0)], w[min(j + 1, w.size - 1)]
    sm = float(d[j])
    if hi > lo:
        res = scipy.optimize.minimize_scalar(dist, bounds=(lo, hi), method="bounded")
        sm = min(sm, float(res.fun))
    # a phase "crossing" where the curve passes through the origin (a zero of the loop on
    # the imaginary axis or at DC, |L| at round-off, below 1e-8 of its peak on the grid)
    # is no crossover: no finite gain takes that point to -1
    mag180 = np.abs(ev(w180)) if w180.size else np.zeros(0)
    keep = mag180 > _ZERO_LOOP_RTOL * float(np.abs(H).max())
    gm, w180 = 1.0 / mag180[keep], w180[keep]
    # 180 deg + the loop's phase at the gain crossover, in (-180, 180] (ActuatorMargins)
    pm = np.remainder(np.angle(ev(wc), deg=True), 360.0) - 180.0 if wc.size else np.zeros(0)
    pm = np.where(pm == -180.0, 180.0, pm)
    gain = phase = wpc = wgc = None  # None: no crossover, the margin is unbounded
    if gm.size:
        g = int(np.argmin(np.abs(np.log(gm))))
        gain, wpc = float(gm[g]), float(w180[g]) / (2 * np.pi)
    if pm.size:
        p = int(np.argmin(np.abs(pm)))
        phase, wgc = float(pm[p]), float(wc[p]) / (2 * np.pi)
    return ActuatorMargins(actuator, gain, phase, sm, wpc, wgc)


def disk_gain_phase(alpha: float) -> tuple:
    """Symmetric gain margin [dB] (None if unbounded) and phase margin [deg] of a balanced disk.

    The balanced disk of size ``alpha`` (skew 0) meets the real axis at
    ``(2 - alpha)/(2 + alpha)`` and ``(2 + alpha)/(2 - alpha)`` and the unit
    circle at the phases ``+- 2 atan(alpha/2)`` (P. Seiler, A. Packard and
    P. Gahinet, "An introduction to disk margins", IEEE Control Systems
    Magazine 40(5), 2020; what :func:`control.disk_margins` gives for
    ``alpha < 2``). From ``alpha = 2`` on, the disk holds the whole positive
    real axis: every gain factor is tolerated (None); the phase margin stays
    finite, 90 deg at 2 and below 180 deg above.

    Parameters
    ----------
    alpha : float
        The disk margin [-], >= 0.

    Returns
    -------
    gain_margin_db : float or None
        ``20 log10((2 + alpha)/(2 - alpha))`` [dB]; None from ``alpha = 2`` on.
    phase_margin_deg : float
        ``2 atan(alpha/2)`` [deg].
    """
    phase = math.degrees(2 * math.atan(alpha / 2))
    if alpha >= 2 * (1 - _DISK_TWO_RTOL):
        return None, phase
    return 20 * math.log10((2 + alpha) / (2 - alpha)), phase


def _disk_margins(L, w: np.ndarray) -> np.ndarray:
    """:func:`control.disk_margins` (skew 0) at each frequency, inf where ``S - I/2`` vanishes.

    Where ``S - I/2 = 0`` (a loop ``L = 1/(s + 1)`` at DC) slycot's ``ab13md``
    returns the structured singular value 0 and python-control divides by it
    (``ZeroDivisionError``); the disk margin there is infinite. Such a grid is
    evaluated point by point, those points as inf.
    """
    try:
        return np.asarray(control.disk_margins(L, w, skew=0.0, returnall=True)[0], float)
    except ZeroDivisionError:
        out = np.empty(w.size)
        for i, wi in enumerate(w):
            try:
                out[i] = float(np.ravel(control.disk_margins(L, np.array([wi]), skew=0.0,
                                                             returnall=True)[0])[0])
            except ZeroDivisionError:
                out[i] = np.inf
        return out


def _disk(L, f: np.ndarray, refine: bool = True):
    """Balanced disk margin on the grid, its minimum refined between grid neighbours."""
    w = 2 * np.pi * f
    dm = _disk_margins(L, w)
    k = int(np.argmin(dm))
    alpha, f_at = float(dm[k]), float(f[k])
    if refine and f.size > 2:
        lo, hi = f[max(k - 1, 0)], f[min(k + 1, f.size - 1)]
        fr = np.linspace(lo, hi, 41)
        d2 = _disk_margins(L, 2 * np.pi * fr)
        j = int(np.argmin(d2))
        if d2[j] < alpha:
            alpha, f_at = float(d2[j]), float(fr[j])
    if not math.isfinite(alpha):
        # ||S - I/2|| = 0 at every grid frequency: a loop L = I, not a plant of the model
        raise ValueError("the balanced disk margin of the loop is infinite on the grid "
                         "(S = (I + L)^-1 equals I/2 at every frequency): no margin to report")
    gain_db, phase_deg = disk_gain_phase(alpha)
    return alpha, gain_db, phase_deg, f_at, dm


def disk_margin(L, *, frequencies_hz=None) -> tuple:
    """Balanced (skew 0) disk margin of a square loop transfer on a trusted grid.

    :func:`control.disk_margins` on the grid of the module notes (from the
    poles of ``L`` and of its closed loop ``(I + L)^-1``), the minimum
    refined by 41 points between its grid neighbours.

    Parameters
    ----------
    L : control.StateSpace
        Square negative-feedback loop transfer (continuous, or discrete
        with a sample time).
    frequencies_hz : array_like, optional
        Use this grid [Hz] instead (no refinement).

    Returns
    -------
    alpha : float
        The disk margin [-] (0 to 2 for a loop whose return vanishes at
        some frequency, as a strictly proper one does).
    gain_margin_db : float or None
        Its symmetric gain margin [dB], ``20 log10((2 + alpha)/(2 -
        alpha))``; None from ``alpha = 2`` on (every gain factor in (0,
        inf) is tolerated).
    phase_margin_deg : float
        Its phase margin [deg], ``2 atan(alpha/2)`` (90 at ``alpha = 2``).
    frequency_hz : float
        Where it is smallest [Hz].

    Raises
    ------
    ValueError
        If ``L`` is not square, the grid is bad, or the disk margin is
        infinite (``(I + L)^-1 = I/2`` at every grid frequency).
    ControlDesignError
        If the closed loop ``(I + L)^-1`` is not stable: a margin is the
        distance to instability of a stable loop, and an unstable one has
        none (``1/(s - 2)`` closes to a pole at +1).

    See Also
    --------
    loop_diagnostics : the disk margin of a closed loop at the plant input.
    """
    if not isinstance(L, control.StateSpace):
        L = control.ss(L)
    if L.ninputs != L.noutputs:
        raise ValueError(f"L must be square, got {L.noutputs} outputs x {L.ninputs} inputs")
    dt = 0.0 if not L.dt else (None if L.dt is True else float(L.dt))
    if dt is None:
        raise ValueError("L is discrete-time with an unspecified sample time dt = True")
    _check_nominal(L, L.name)
    f = _grid(L, dt, frequencies_hz)
    dm, dgm, dpm, f_at, _ = _disk(L, f, refine=frequencies_hz is None)
    return dm, dgm, dpm, f_at


def _check_nominal(L, name: str) -> None:
    """Margins are of a stable loop: raise if ``(I + L)^-1`` is not stable."""
    if not L.nstates:
        return
    closed = control.ss([], [], [], np.eye(L.ninputs), dt=L.dt).feedback(L).poles()
    if L.dt:
        bad = closed[np.abs(closed) >= 1.0]
        where = "on or outside the unit circle (z-plane)"
    else:
        bad = closed[closed.real >= -1e-9 * np.maximum(1.0, np.abs(closed))]
        where = "with a non-negative real part [1/s]"
    if bad.size:
        raise ControlDesignError(
            f"closed loop {name!r} is not stable: (I + L)^-1 of its loop transfer has pole(s) "
            f"{', '.join(f'{p:.4g}' for p in bad[:6])} {where}; a margin is the distance of a "
            f"stable loop to instability, so it has no stability margins")


def check_disk_margin(loop, min_disk_margin) -> float:
    """Raise :class:`ControlDesignError` if a loop's disk margin is below a bound.

    Parameters
    ----------
    loop : ClosedLoop
        A linear closed loop.
    min_disk_margin : float
        The least balanced disk margin accepted [-], in (0, 2].

    Returns
    -------
    float
        The loop's disk margin [-] (at least ``min_disk_margin``).

    Raises
    ------
    TypeError
        If the bound is not a real number.
    ValueError
        If the bound is outside (0, 2].
    ControlDesignError
        If the loop's disk margin is below the bound (the message names
        the value, the bound, the loop and the frequency), or the loop is
        not stable.

    See Also
    --------
    loop_diagnostics : the disk margin with the other figures.
    """
    if isinstance(min_disk_margin, bool) or not isinstance(min_disk_margin, (int, float,
                                                                             np.floating,
                                                                             np.integer)):
        raise TypeError(f"min_disk_margin [-] must be a real number, got "
                        f"{type(min_disk_margin).__name__}")
    bound = float(min_disk_margin)
    if not (math.isfinite(bound) and 0 < bound <= 2):
        raise ValueError(f"min_disk_margin [-] must lie in (0, 2] (a balanced disk margin is "
                         f"at most 2), got {bound:g}")
    _, _, name = _parts(loop)
    L = loop_transfer(loop)
    _check_nominal(L, name)
    dm, _, _, f_at = disk_margin(L)
    if dm < bound:
        raise ControlDesignError(
            f"closed loop {name!r} has a disk margin of {dm:.3g} at the plant input (u_r, u_f; "
            f"smallest at {f_at:.3g} Hz), below min_disk_margin = {bound:g}: a fragile design")
    return dm


def static_compliance(model: MotorcycleModel, controller=None) -> float:
    """Static sag of the sprung mass per newton of a static vertical load on it.

    The DC gain (:func:`control.dcgain`) from a vertical force ``F_z`` on
    the sprung mass at its centre of gravity to the displacement ``z`` of
    that point, the ride plant closed by ``controller`` (joined by signal
    names with :func:`control.interconnect`), or passive without one.

    Parameters
    ----------
    model : MotorcycleModel
        The plant's model.
    controller : control.StateSpace, optional
        A linear controller (plant output names in, ``u_r``/``u_f`` out);
        None for the passive suspension.

    Returns
    -------
    float
        The DC gain ``z/F_z`` [m/N] (both positive upward): a downward
        static load of 1 N sags the centre of gravity by this much.

    Raises
    ------
    ValueError
        If the loop has no finite static response (a pole at the origin).
    UnstableSystemError
        If the loop is unstable: it does not settle under the load.

    See Also
    --------
    loop_diagnostics : reports it against the passive bike's.
    """
    if controller is None:
        P = _plant(model, (), ("u_r",), load=True, extra=("z",))
        g = control.dcgain(P[["z"], ["F_z"]])
    else:
        dt = _dt(controller)
        acts = list(controller.output_labels)
        P = _plant(model, controller.input_labels, acts, load=True, extra=("z",))
        if dt > 0:
            P = control.c2d(P, dt, "zoh")
        cl = control.ss(control.interconnect([P, controller], inputs=["F_z"], outputs=["z"],
                                             check_unused=False))
        # a static response is the limit of a settling one: an unstable loop has none
        check_steady_state(cl, [0], [0], what=f"the loop of controller {controller.name!r} "
                           f"under a static load", parts=(
                               (f"the controller {controller.name!r}",
                                np.linalg.eigvals(control.ss(controller).A)),))
        g = control.dcgain(cl)
    g = float(np.real(np.squeeze(g)))
    if not math.isfinite(g):
        raise ValueError("the loop has no finite static response to a load on the sprung mass "
                         "(a pole at the origin): its static compliance is infinite")
    return g


def loop_diagnostics(loop, *, frequencies_hz=None) -> LoopDiagnostics:
    """Margins at the plant input, S/T peaks, static compliance and controller stability.

    Parameters
    ----------
    loop : ClosedLoop
        A linear closed loop (:func:`~motocontrol.control.close_loop`).
    frequencies_hz : array_like, optional
        Evaluation grid [Hz], positive (default the refined grid of the
        module notes: 0 Hz unless the loop has an integrator, then 0.01 Hz
        or two decades below the slowest pole - 1 kHz, 50 points per
        decade, 42 points around every lightly damped pole, the disk
        margin's minimum refined).

    Returns
    -------
    LoopDiagnostics
        With ``disk_margin``, the per-actuator :class:`ActuatorMargins`,
        the S and T peaks, the static compliance against the passive bike
        and the controller's poles; ``table()``, ``to_pandas()``, ``plot()``.

    Raises
    ------
    TypeError
        If ``loop`` is not a closed loop.
    ValueError
        If its controller is nonlinear, or the grid is bad.
    ControlDesignError
        If the loop is not stable (built with ``check=False``): margins
        are those of a stable loop.

    Notes
    -----
    The frequency grid (:func:`loop_diagnostics`, ``frequencies_hz``):
    0 Hz (the static point, left out when ``L`` has a pole at zero frequency:
    an integrator, slower than 1e-6 Hz), then from 0.01 Hz, or two decades
    below the slowest pole of ``S`` (the closed loop's poles and, its zeros,
    the loop's; at the least 1e-6 Hz) if that is lower, to 1 kHz (or the
    Nyquist frequency of a discrete controller): below its slowest pole a
    response moves as ``(f/f_p)^2``, monotonically, so an extremum under the
    grid's first positive frequency is at 0 Hz, which the grid holds (an
    H-infinity design's disk margin and ``|S|`` peak are static: at the old
    0.01 Hz edge they were 2e-4 off, and the loop-at-a-time gain margin, a
    real pole crossing the origin, was missed). On it,
    50 log-spaced points per decade, plus 21 evenly spaced points over +- 12
    half-power bandwidths around every lightly damped pole of the closed loop
    and 21 more tangent-spaced ones, densest at the resonance (0.15 bandwidth
    apart: the sampled peak of a resonance of S or T is within 0.3 % of its
    true peak), and the disk margin's worst frequency refined by 41 more
    points between its grid neighbours (the crossings of the loop-at-a-time
    margins are found on a denser grid, 100 points per decade and 62 around
    every lightly damped pole of the closed loop and of ``L``). The refinement
    brings the minimum of the disk margin to within 1e-4 relative of its
    grid-free minimum (tested against the closed form ``2/sqrt(1 + 4k)`` of
    ``L = k/(s (s + 1))``).

    See Also
    --------
    loop_transfer : the loop transfer the margins are computed on.
    motocontrol.control.close_loop : ``min_disk_margin`` refuses a fragile design.
    motocontrol.control.compare_controllers : shows these figures per loop.
    control.disk_margins, control.stability_margins : the python-control routines used.

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd
    >>> d = cd.loop_diagnostics(cd.close_loop(mc.build_model(), cd.skyhook(2000.0)))
    >>> round(d.disk_margin, 2), round(d.margin("u_r").phase_margin_deg)
    (1.51, 107)
    """
    model, K, name = _parts(loop)
    dt = _dt(K)
    acts = list(K.output_labels)
    L = loop_transfer(loop)
    _check_nominal(L, name)
    f = _grid(L, dt, frequencies_hz)
    f_margin = f if frequencies_hz is not None else _grid(L, dt, None, dense=True)
    w = 2 * np.pi * f
    margins = []
    n = len(acts)
    for i, a in enumerate(acts):
        sel = np.zeros((n, n))
        for j in range(n):
            if j != i:
                sel[j, j] = 1.0
        Li = control.feedback(L, control.ss([], [], [], sel, dt=L.dt), sign=-1)[i, i]
        margins.append(_siso_margins(a, Li, f_margin, dt))
    dm, dgm, dpm, f_dm, dm_curve = _disk(L, f, refine=frequencies_hz is None)
    I = control.ss([], [], [], np.eye(n), dt=L.dt)
    S = I.feedback(L)
    mag, phase, _ = S.frequency_response(w)
    Sjw = np.moveaxis(np.asarray(mag).reshape(n, n, -1) *
                      np.exp(1j * np.asarray(phase).reshape(n, n, -1)), -1, 0)
    sv_S = np.linalg.svd(Sjw, compute_uv=False)[:, 0]
    sv_T = np.linalg.svd(np.eye(n)[None] - Sjw, compute_uv=False)[:, 0]
    kS, kT = int(np.argmax(sv_S)), int(np.argmax(sv_T))
    poles = np.asarray(K.poles()) if K.nstates else np.zeros(0, complex)
    if poles.size == 0:
        stable = True
    elif dt > 0:
        stable = bool(np.abs(poles).max() < 1.0)
    else:
        stable = bool(poles.real.max() < 0.0)
    return LoopDiagnostics(
        name, tuple(margins), dm, dgm, dpm, f_dm, float(sv_S[kS]), float(f[kS]),
        float(sv_T[kT]), float(f[kT]), static_compliance(model, K), static_compliance(model),
        poles, stable, dt, f, sv_S, sv_T, np.asarray(dm_curve, float))
