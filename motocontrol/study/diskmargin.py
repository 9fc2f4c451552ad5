"""The worst disk margin of a closed loop over a box of uncertain parameters, bounded.

:func:`robust_disk_margin` (the role of MATLAB's ``wcdiskmargin``) bounds
the smallest balanced disk margin at the plant input over every bike of a
box of stiffnesses, dampings and masses: from above by the worst bike of a
sample (with the bike), from below by mixed-mu certificates on the loop's
parametric LFT with a complex disk per actuator loop.
"""

from __future__ import annotations

import dataclasses
import math

import control
import numpy as np

from ..control.diagnostics import disk_gain_phase, loop_transfer
from ..control.loop import close_loop
from .._validate import count
from ..model import build_model
from ..parameters import MotorcycleParameters
from ._mu import LEVEL_ROOM, MuChannel, certify, frequency_grid, hurwitz, import_cvxpy
from .batch import ModelBatch
from .loops import balanced_disk_margin
from .population import bike_by_bike, population_figures
from .robust import parametric_lft
from .uncertainty import unit_box_points

__all__ = ["RobustDiskMargin", "robust_disk_margin"]

LABEL_CERT = ("guaranteed: mixed-mu D-G certificates of the parameters and the disks covering "
              "every frequency (Hamiltonian test), loop at the box centre stable")
LABEL_GRID = "mu bound on the frequency grid: not a proof between grid points"
LABEL_UPPER = "sampled: the smallest disk margin of the bikes evaluated, with its witness"
#: The most parameters whose 2^k corners are sampled.
MAX_CORNERS = 10
#: Relative rooms [-] below the grid value at which the whole axis is certified, in turn.
_ROOMS = (LEVEL_ROOM, 4 * LEVEL_ROOM, 16 * LEVEL_ROOM, 64 * LEVEL_ROOM)


@dataclasses.dataclass(frozen=True, eq=False)
class RobustDiskMargin:
    """The worst balanced disk margin over a box of parameters, bounded from both sides.

    Attributes
    ----------
    parameters : tuple of str
        The uncertain parameters.
    box : dict
        ``{name: (low, high)}`` [each parameter's unit].
    lower : float or None
        A lower bound on the worst disk margin [-]: proven when
        :attr:`guaranteed`, else the grid's mu value (labelled, no proof).
        None when a bike of the box is unstable, or the box's stability is
        not shown on the grid.
    upper : float or None
        An upper bound [-]: the disk margin of :attr:`witness`. None when a
        sampled bike is unstable.
    witness : MotorcycleParameters or None
        The bike of the least disk margin sampled; the most unstable one
        when :attr:`unstable`.
    guaranteed : bool
        Whether :attr:`lower` is proven.
    unstable : bool
        Whether a bike of the box was found unstable with the controller
        (then no bike's disk margin bounds anything: no number).
    lower_label, upper_label : str
        What each bound is.
    method : str
        How the bounds were found (and why the lower one is not proven, if
        it is not).
    grid : float or None
        The largest disk size [-] the mu bound passes at every grid frequency.
    frequency : float or None
        The grid frequency [rad/s] that sets :attr:`grid`.
    frequencies : tuple of float
        The frequencies [rad/s] where one certificate hands over to the next.
    evaluated : int
        Bikes sampled.
    """

    parameters: tuple
    box: dict
    lower: float | None
    upper: float | None
    witness: MotorcycleParameters | None
    guaranteed: bool
    unstable: bool
    lower_label: str
    upper_label: str
    method: str
    grid: float | None
    frequency: float | None
    frequencies: tuple
    evaluated: int

    @property
    def gap(self) -> float | None:
        """``upper - lower`` [-], None unless both exist."""
        if self.lower is None or self.upper is None:
            return None
        return self.upper - self.lower

    @property
    def gain_margin_db(self) -> float | None:
        """The symmetric gain margin [dB] of the disk :attr:`lower`, ``20 log10((2 + a)/(2 - a))``.

        None without a lower bound or from ``a = 2`` on (every gain factor tolerated).
        """
        return None if self.lower is None else disk_gain_phase(self.lower)[0]

    @property
    def phase_margin_deg(self) -> float | None:
        """The phase margin [deg] of the disk :attr:`lower`, ``2 atan(a/2)``."""
        return None if self.lower is None else disk_gain_phase(self.lower)[1]

    def to_pandas(self):
        """The bounds as a table.

        Returns
        -------
        pandas.DataFrame
            One row per bound (``lower``, ``upper``, ``mu grid``): ``disk_margin``
            [-] (nullable), ``gain_margin_db`` [dB], ``phase_margin_deg``
            [deg], ``proven`` (bool), ``what``.
        """
        import pandas as pd

        rows = [("lower", self.lower, self.guaranteed, self.lower_label),
                ("upper", self.upper, False, self.upper_label)]
        if self.grid is not None:
            rows.append(("mu grid", self.grid, False, LABEL_GRID))
        frame = pd.DataFrame(rows, columns=["bound", "disk_margin", "proven", "what"])
        gp = [disk_gain_phase(v) if v is not None else (None, None) for v in frame["disk_margin"]]
        frame.insert(2, "gain_margin_db", [g for g, _ in gp])
        frame.insert(3, "phase_margin_deg", [p for _, p in gp])
        for c in ("disk_margin", "gain_margin_db", "phase_margin_deg"):
            frame[c] = frame[c].astype("Float64")
        return frame

    def __str__(self) -> str:
        head = f"robust disk margin of {', '.join(self.parameters)} (balanced, at the plant input):"
        if self.unstable:
            return (f"{head}\n  a bike of the box is UNSTABLE with the controller: no disk "
                    f"margin\n  {self.method}")

        def show(v):
            return "none" if v is None else f"{v:.7g}"

        lines = [head]
        for name, v, what in (("lower", self.lower, self.lower_label),
                              ("upper", self.upper, self.upper_label)):
            lines.append(f"  {name:<6} {show(v):>12}  {what}")
        if self.grid is not None and self.grid != self.lower:
            lines.append(f"  {'grid':<6} {show(self.grid):>12}  {LABEL_GRID}")
        lines.append(f"  gap    {show(self.gap):>12}")
        if self.lower is not None:
            g = self.gain_margin_db
            gain = "any gain" if g is None else f"+-{g:.4g} dB"
            lines.append(f"  lower as a disk: gain alone {gain}, or phase alone "
                         f"+-{self.phase_margin_deg:.4g} deg, in every loop at once")
        lines.append(f"  {self.method}")
        return "\n".join(lines)


def _sampled(lft, controller, samples, seed, coupling):
    """(margins masked where unstable, stable, spectral abscissa, frequency [rad/s], bikes)."""
    k = len(lft.names)  # the centre, the corners (up to MAX_CORNERS parameters), Sobol
    X = np.vstack([np.zeros((1, k)), unit_box_points(k, samples, seed, MAX_CORNERS)])
    bikes = [lft.parameters(x) for x in X]
    batch = ModelBatch(bikes, coupling=coupling)
    if bike_by_bike(batch, controller):  # tread damping: the single-bike route
        figs = population_figures(batch.to_pandas(), controller, coupling=coupling)
        return figs.disk_margin, figs.stable, figs.spectral_abscissa, None, bikes
    loops = batch.close_loop(controller)
    stable = loops.is_stable()
    abscissa = loops.poles().real.max(axis=1)
    if not stable.all():
        return None, stable, abscissa, None, bikes
    return loops.disk_margins(), stable, abscissa, 2 * np.pi * loops.disk_margin_hz, bikes


def _actuators(lft, controller) -> int:
    """How many disks: the controller's outputs, the LFT's last inputs and outputs (checked)."""
    names = list(control.ss(controller).output_labels)
    na = len(names)
    s = lft.system
    if list(s.input_labels[-na:]) != [f"d_{a}" for a in names] or \
            list(s.output_labels[-na:]) != names:
        raise RuntimeError("the LFT's last inputs and outputs are not the disturbances and the "
                           "outputs of the controller (internal inconsistency)")
    return na


def _check_channel(lft, controller, na: int) -> None:
    """The LFT's ``d -> u`` map at the box centre against ``S - I`` of the single-bike route.

    ``S = (I + L)^-1`` with ``L`` the loop transfer at the plant input
    (:func:`~motocontrol.control.loop_transfer` of the centre bike's
    :func:`~motocontrol.control.close_loop`), at three frequencies: the
    channel every certificate rests on is the library's disk margin's.
    """
    centre = lft.parameters(np.zeros(len(lft.names)))
    L = loop_transfer(close_loop(build_model(centre, coupling=lft.coupling), controller,
                                 check=False))
    A, B, C, D = (np.asarray(getattr(lft.system, m), dtype=float) for m in "ABCD")
    eye = np.eye(na)
    for w in 2 * np.pi * np.array([0.7, 7.0, 70.0]):
        M = C[-na:] @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B[:, -na:]) + D[-na:, -na:]
        S = np.linalg.inv(eye + np.atleast_2d(L(1j * w)))
        if np.abs(M - (S - eye)).max() > 1e-8 * max(1.0, np.abs(S).max()):
            raise RuntimeError(f"the LFT's disturbance channel differs from the input "
                               f"sensitivity of the box centre's loop at {w:.4g} rad/s "
                               f"(internal inconsistency)")


def _disk_channel(lft, grid, na: int):
    """``N(s)`` from ``[w; d]`` to ``[z; e]``, ``e = u + d/2``, as a mu channel."""
    A, B, C, D = (np.asarray(getattr(lft.system, m), dtype=float) for m in "ABCD")
    nz = np.repeat(np.array(lft.multiplicity) > 0, lft.multiplicity)
    cols = np.concatenate([np.flatnonzero(nz), np.arange(B.shape[1] - na, B.shape[1])])
    rows = np.concatenate([np.flatnonzero(nz), np.arange(C.shape[0] - na, C.shape[0])])
    Dn = D[np.ix_(rows, cols)].copy()
    Dn[-na:, -na:] += 0.5 * np.eye(na)  # e = u_K + d/2: S - I/2 at the box centre
    blocks = [(r, "real") for r in lft.multiplicity if r] + [(1, "complex")] * na
    return MuChannel(A, B[:, cols], C[rows], Dn, blocks, grid)


def _scale(ch: MuChannel, na: int, alpha: float) -> MuChannel:
    return ch.rows_scaled(np.concatenate([np.ones(ch.r - na), np.full(na, alpha)]))


def _passes(ch, na, alpha, w) -> bool:
    """Whether a D-G certificate proves ``mu(N_alpha(j w)) < 1``.

    A balanced scaled norm below 1 is one (``G = 0``) without an LMI.
    """
    scaled = _scale(ch, na, alpha)
    return scaled.scaled_norm(w) < 1.0 - 1e-9 or scaled.solve(w, 1.0) is not None


def _grid_disk(ch, na, grid, first, start):
    """The largest disk ``alpha`` the mu bound passes at every grid frequency, and where it is set.

    Frequencies are visited from the likely worst (``first``, then the least
    disk margin of the loop at the box centre); one that passes at the
    value so far costs one LMI, one that does not is bisected (1e-4 of the
    value). Returns ``(alpha, frequency)``; ``(0.0, w)`` when the box's
    stability (``alpha = 0``) fails at ``w``.
    """
    def centre(w):  # the disk margin of the loop at the box centre, at w (an upper bound)
        M = ch.response(w)[-na:, -na:]
        if na <= 2:
            return float(balanced_disk_margin(M + 0.5 * np.eye(na)))
        return 1.0 / max(np.linalg.norm(M, 2), 1e-300)

    order = list(np.argsort([centre(w) for w in grid]))
    if first is not None:
        i = int(np.argmin(np.abs(grid - first)))
        order.remove(i)
        order.insert(0, i)
    best, where = float(start), None
    for i in order:
        w = float(grid[i])
        if _passes(ch, na, best, w):
            continue
        if not _passes(ch, na, 0.0, w):
            return 0.0, w
        lo, hi = 0.0, best
        while hi - lo > 1e-4 * hi:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if _passes(ch, na, mid, w) else (lo, mid)
        best, where = lo, w
    return best, where


def robust_disk_margin(params: MotorcycleParameters, controller, box_or_uncertainty, *,
                       samples: int = 64, seed=0, grid_points: int = 32,
                       max_intervals: int = 100, coupling: str = "paper") -> RobustDiskMargin:
    """The worst balanced disk margin over a box of parameters, a guaranteed lower bound and a sampled upper one.

    Parameters
    ----------
    params : MotorcycleParameters
        The nominal bike (inside the box).
    controller : control.StateSpace or control.TransferFunction
        A continuous linear controller, as for
        :func:`~motocontrol.control.close_loop`.
    box_or_uncertainty : Uncertainty or mapping of str to (float, float)
        A :class:`~motocontrol.study.Uncertainty` (its box about ``params``)
        or ``{name: (low, high)}``, absolute values [each parameter's unit];
        stiffnesses, dampings and masses (they must enter the model
        affinely, :func:`~motocontrol.study.parametric_lft`).
    samples : int
        Sobol points in the box besides its centre and corners (rounded up
        to a power of two; 0 for the centre and corners alone).
    seed : int or numpy.random.Generator, optional
        Seed of the scrambled Sobol points.
    grid_points : int
        Points of the logarithmic part of the frequency grid of the mu bound
        (the grid adds 0, seven points around each pole of the loop and the
        witness's worst frequency).
    max_intervals : int
        The most D-G certificates the frequency axis may take.
    coupling : {"paper", "absolute"}
        The model's Eq 10 form.

    Returns
    -------
    RobustDiskMargin
        ``lower`` (proven when ``guaranteed``), ``upper`` with its
        ``witness``, the labels, the gap and the disk's gain and phase.

    Raises
    ------
    TypeError
        For a bad type of an argument.
    ValueError
        For a bad box or option, a parameter that enters nonlinearly, a
        discrete-time controller, a controller reading the road with tread
        damping in the box (:func:`~motocontrol.study.parametric_lft`).
    ImportError
        If cvxpy (with CLARABEL) is missing: ``pip install "motocontrol[robust]"``.
    RuntimeError
        If the LFT's disturbance channel at the box centre differs from the
        input sensitivity of the single-bike route, or its loop there is
        unstable while the sampled centre bike is stable (an internal
        inconsistency).

    See Also
    --------
    robust_stability : how far the box may grow with every bike stable.
    worst_case : the sampled worst disk margin, refined (``bound=True`` adds this bound).
    motocontrol.control.disk_margin : the disk margin of one loop.

    Notes
    -----
    **Disk margin.** The balanced (skew 0) multi-loop disk margin at the
    plant input, as :func:`~motocontrol.control.disk_margin` and
    :meth:`~motocontrol.study.LoopBatch.disk_margins` give it: ``alpha = 1
    / max_w mu(S(j w) - I/2)`` with ``S = (I + L)^-1`` the input
    sensitivity and one complex scalar per actuator loop, all at once. A
    disturbance ``d`` is added at the plant input (the plant is driven by
    ``u + d``) and ``e = u + d/2`` is read: from ``d`` to ``e`` the loop is
    ``S - I/2``, and closing ``d = delta e`` multiplies the controller's
    output by ``f = (1 + delta/2)/(1 - delta/2)``, a point of the balanced
    disk of radius ``|delta|``.

    **Upper bound.** The box's centre, its corners (up to 10 parameters)
    and ``samples`` scrambled Sobol points, each bike's disk margin by
    :meth:`~motocontrol.study.LoopBatch.disk_margins` (the single-bike
    route with tread damping): the least is ``upper``, its bike the
    ``witness``. A bike found unstable ends the study: no bike has a disk
    margin to bound (``unstable``, no number).

    **Lower bound.** :func:`~motocontrol.study.parametric_lft` with the
    actuator inputs gives ``N(s)`` from ``[w; d]`` to ``[z; e]``; scaling
    the ``e`` rows by ``alpha`` gives ``N_alpha``. Every bike of the box
    (real ``|delta_i| <= 1``) keeps a stable loop under every simultaneous
    disk perturbation of size ``alpha`` iff ``N`` is stable and
    ``mu(N_alpha(j w)) < 1`` on ``[0, inf]`` for ``Delta = diag(delta_i
    I_{r_i}, delta_c1, ...)`` (real repeated scalars, complex scalars): the
    main loop theorem; then every bike's disk margin exceeds ``alpha``. The
    D-G upper bound of mu (``D`` > 0 block diagonal, ``G`` Hermitian on the
    real blocks and zero on the complex ones) bounds it; on the frequency
    grid the largest passing ``alpha`` is bisected (``grid``, a sampled
    value), then the whole axis is certified at level 1 for ``alpha =
    grid/(1 + room)`` (room 1e-3, then 4e-3, 1.6e-2, 6.4e-2 when a peak
    between grid points defeats it), each fixed (D, G) followed along the
    frequency axis by a Hamiltonian eigenvalue test as in
    :func:`~motocontrol.study.robust_stability`. If no room succeeds,
    ``lower`` is the grid value and ``guaranteed`` is False, with the
    reason in ``method``.

    P. Seiler, A. Packard and P. Gahinet, "An introduction to disk
    margins", IEEE Control Systems Magazine 40(5) (2020) 78-95; A. Packard
    and J. Doyle, "The complex structured singular value", Automatica 29
    (1993) 71-109 (the main loop theorem); M. K. H. Fan, A. L. Tits and J.
    C. Doyle, "Robustness in the presence of mixed parametric uncertainty
    and unmodeled dynamics", IEEE TAC 36 (1991) 25-38; P. M. Young, M. P.
    Newlin and J. C. Doyle, "Computing bounds for the mixed mu problem",
    Int. J. Robust Nonlinear Control 5 (1995) 573-590; S. Boyd, V.
    Balakrishnan and P. Kabamba, "A bisection method for computing the
    H-infinity norm", Math. Control Signals Systems 2 (1989) 207-219.

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd, study
    >>> P = mc.MotorcycleParameters.paper()
    >>> r = study.robust_disk_margin(P, cd.skyhook(2000.0), {"c_r": (600.0, 900.0)},
    ...                              samples=0)
    >>> r.guaranteed, bool(r.lower <= r.upper)
    (True, True)
    """
    if not isinstance(params, MotorcycleParameters):
        raise TypeError(f"params must be a MotorcycleParameters, got {type(params).__name__}")
    samples = count("samples", samples, 0)
    grid_points = count("grid_points", grid_points, 2)
    max_intervals = count("max_intervals", max_intervals, 1)
    lft = parametric_lft(params, controller, box_or_uncertainty, coupling=coupling,
                         actuator_inputs=True)
    import_cvxpy()  # before the sampling: fail early without the optional dependency
    names, box = lft.names, lft.box
    margins, stable, abscissa, omega, bikes = _sampled(lft, controller, samples, seed, coupling)
    evaluated = len(bikes)

    def result(lower, upper, witness, guaranteed, unstable, label, method, grid=None,
               frequency=None, switches=()):
        return RobustDiskMargin(tuple(names), box, lower, upper, witness, guaranteed, unstable,
                                label, LABEL_UPPER, method, grid, frequency, tuple(switches),
                                evaluated)

    if not stable.all():
        i = int(np.argmax(abscissa))
        return result(None, None, bikes[i], False, True, "",
                      f"{evaluated} bikes sampled: one has an unstable loop (spectral abscissa "
                      f"{abscissa[i]:.4g} 1/s), so no bike's disk margin bounds the box's")
    m = np.ma.filled(margins, np.nan)
    k = int(np.nanargmin(m))
    upper, witness = float(m[k]), bikes[k]
    w_witness = None if omega is None else float(np.ma.filled(omega, np.nan)[k])
    grid = frequency_grid(np.asarray(lft.system.A, dtype=float), grid_points)
    if w_witness is not None and math.isfinite(w_witness):
        grid = np.unique(np.append(grid, w_witness))
    na = _actuators(lft, controller)
    _check_channel(lft, controller, na)
    ch = _disk_channel(lft, grid, na)
    if not hurwitz(ch.A)[0]:  # the centre is sampled: stable (internal)
        raise RuntimeError("the LFT's loop at the box centre is unstable although the sampled "
                           "centre bike is stable (internal inconsistency)")
    alpha_grid, peak = _grid_disk(ch, na, grid, w_witness, upper)
    if alpha_grid == 0.0:
        return result(None, upper, witness, False, False, LABEL_GRID,
                      f"{len(names)} parameter(s): the box's stability is not shown on the grid "
                      f"(the real mu bound reaches 1 at {peak:.6g} rad/s): no lower bound; "
                      f"{evaluated} bikes sampled", 0.0, peak)
    at = "" if peak is None else f" (set at {peak:.6g} rad/s)"
    why = None
    for room in _ROOMS:
        alpha = alpha_grid / (1 + room)
        gamma, switches, why = certify(_scale(ch, na, alpha), 1.0, max_intervals, ceiling=1.0)
        if why is None:
            break
        if "max_intervals" in why:
            break  # more room does not shorten the walk by much
    if why is None:
        method = (f"{len(names)} parameter(s), {na} disk(s): mixed-mu D-G certificates on the "
                  f"whole frequency axis at alpha = grid/(1 + {room:g}), {len(switches) + 1} "
                  f"certificate(s); grid value {alpha_grid:.7g}{at}; {evaluated} bikes sampled")
        return result(float(alpha), upper, witness, True, False, LABEL_CERT, method, alpha_grid,
                      peak, switches)
    method = (f"{len(names)} parameter(s), {na} disk(s): no proof of the lower bound ({why}); "
              f"lower is the grid's mu value{at}; {evaluated} bikes sampled")
    return result(float(alpha_grid), upper, witness, False, False, LABEL_GRID, method,
                  alpha_grid, peak)
