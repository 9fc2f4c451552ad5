"""A bound on the worst road comfort and road norms over a box of parameters, per frequency.

:func:`worst_gain_bound` bounds the worst ``a_w`` on an ISO 8608 road, or
a road norm, over every bike of a box of stiffnesses, dampings and masses:
at each frequency of a grid the worst gain from the road to the output has
a mixed-mu (D-G) upper bound on the loop's parametric LFT, and the bounds
are integrated by the grid's trapezoidal rule.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .. import standards
from .._grid import refined_grid, road_grid, trapezoid
from .._validate import check_speed, count
from ..parameters import MotorcycleParameters
from ..signals import DEFAULT_POINT, SIGNALS
from ..units import kmh
from ._mu import GainLMI, gain_levels, import_cvxpy
from .robust import parametric_lft, robust_stability
from .uncertainty import unit_box_points

__all__ = ["NORM_METRICS", "GAIN_METRICS", "WorstGainBound", "worst_gain_bound"]

#: The road-norm metrics: the band figures of :func:`~motocontrol.control.road_norms`
#: (0.5-80 Hz, the exact wheelbase delay) largest over the speeds: the RMS of the
#: suspension travel, the dynamic tire loads and the actuator forces on the road, and
#: the H-infinity norm from the road velocity to the Wk-weighted saddle acceleration.
NORM_METRICS = {"rms_defl_r": ("defl_r", "rms_band", "m"),
                "rms_defl_f": ("defl_f", "rms_band", "m"),
                "rms_F_tire_r": ("F_tire_r", "rms_band", "N"),
                "rms_F_tire_f": ("F_tire_f", "rms_band", "N"),
                "rms_u_r": ("u_r", "rms_band", "N"),
                "rms_u_f": ("u_f", "rms_band", "N"),
                "hinf_a_w": ("a_w", "hinf_band", "(m/s^2)/(m/s)")}
#: The metrics :func:`worst_gain_bound` bounds, and their units.
GAIN_METRICS = {"a_w": "m/s^2", **{name: unit for name, (_, _, unit) in NORM_METRICS.items()}}

LABEL = ("mu bound over the whole box at each frequency of the grid (D-G certificates, "
         "proven there); the integral is the trapezoidal rule on that grid, not a proof "
         "between grid points")
#: The most corners of the box whose loops' resonances join the grid and the sampled curve.
MAX_CORNERS = 16
#: A frequency whose bound exceeds the sampled worst gain by this much more than at the
#: neighbouring SDP frequencies gets its own SDP [-].
_LOOSE = 0.02


@dataclasses.dataclass(frozen=True, eq=False)
class WorstGainBound:
    """A bound on the worst ``a_w`` or road norm over a box, per frequency of a grid.

    Attributes
    ----------
    metric : str
        ``"a_w"`` [m/s^2] or a road norm of :data:`NORM_METRICS`.
    unit : str
        The metric's unit.
    value : float or None
        The bound, the largest over :attr:`speeds` [unit]; None without one
        (an unstable bike in the box, stability not proven, or no
        certificate at a grid frequency: :attr:`method` says which).
    values : numpy.ndarray or None
        The bound at each speed [unit].
    speeds : tuple of float
        The forward speeds U [m/s].
    speed : float or None
        The speed of :attr:`value` [m/s]; the arrays below are at it.
    frequency_hz : numpy.ndarray
        The grid [Hz] (empty without a bound).
    gain : numpy.ndarray
        The proven bound at each grid frequency on the gain the metric
        integrates, over every bike of the box: ``|W H v|`` [(m/s^2)/m] for
        ``a_w``, ``|W H v / (j w)|`` [unit/(m/s)] for a road norm (``W`` the
        weighting where the metric has one, ``v`` the two road inputs with
        the wheelbase delay).
    nominal_gain : numpy.ndarray
        The nominal bike's gain at each grid frequency (same unit).
    sampled_gain : numpy.ndarray
        The largest gain of the sampled bikes (the nominal, the corners,
        Sobol points) at each grid frequency: a lower bound on the worst.
    sampled : float or None
        The largest metric of the sampled bikes on the same grid [unit]: a
        lower bound on the worst there.
    envelope : float or None
        The metric of :attr:`sampled_gain` [unit], the sampled bikes' largest
        gain at each frequency (no one bike's): at most :attr:`value`; the
        bound exceeds it by the mu bound's conservatism, :attr:`sampled` by
        that and by different bikes being worst at different frequencies.
    nominal : float or None
        The nominal bike's metric on the same grid [unit].
    guaranteed : bool
        False: proven at the grid frequencies only (:attr:`label`).
    label : str
        What :attr:`value` is.
    method : str
        How it was found (or why there is none).
    parameters : tuple of str
        The uncertain parameters.
    box : dict
        ``{name: (low, high)}`` [each parameter's unit].
    certificates : int
        SDPs solved (D-G certificates, each reused over the grid).
    """

    metric: str
    unit: str
    value: float | None
    values: np.ndarray | None
    speeds: tuple
    speed: float | None
    frequency_hz: np.ndarray
    gain: np.ndarray
    nominal_gain: np.ndarray
    sampled_gain: np.ndarray
    sampled: float | None
    envelope: float | None
    nominal: float | None
    guaranteed: bool
    label: str
    method: str
    parameters: tuple
    box: dict
    certificates: int

    @property
    def ratio(self) -> float | None:
        """``value / sampled`` [-]: how far the bound lies above the sampled worst (>= 1)."""
        if self.value is None or not self.sampled:
            return None
        return self.value / self.sampled

    def to_pandas(self):
        """The per-frequency gains at :attr:`speed` as a table.

        Returns
        -------
        pandas.DataFrame
            One row per grid frequency: ``frequency_hz`` [Hz], ``bound``,
            ``nominal``, ``sampled`` (the gains, in the unit of
            :attr:`gain`).
        """
        import pandas as pd

        return pd.DataFrame({"frequency_hz": self.frequency_hz, "bound": self.gain,
                             "nominal": self.nominal_gain, "sampled": self.sampled_gain})

    def __str__(self) -> str:
        head = (f"bound on the worst {self.metric} over the box of "
                f"{', '.join(self.parameters)}:")
        if self.value is None:
            return f"{head}\n  none: {self.method}"
        lines = [head, f"  bound   {self.value:.6g} {self.unit} at {self.speed:.4g} m/s: "
                       f"{self.label}",
                 f"  sampled {self.sampled:.6g} {self.unit} (the worst of the sampled bikes "
                 f"on the same grid; ratio {self.ratio:.4g})",
                 f"  envelope {self.envelope:.6g} {self.unit} (their largest gain at each "
                 f"frequency, integrated: no one bike's)",
                 f"  nominal {self.nominal:.6g} {self.unit}", f"  {self.method}"]
        return "\n".join(lines)


def _output(lft, metric, point, weighting):
    """(the LFT output row, the weighting name or None, the derivative: divide by j w)."""
    outs = list(lft.system.output_labels)
    if metric == "a_w":
        name = DEFAULT_POINT if point is None else point
        if not isinstance(name, str) or SIGNALS.get(name) is None or \
                SIGNALS[name].unit != "m/s^2" or name not in outs:
            accel = [o for o in outs if SIGNALS.get(o) is not None and SIGNALS[o].unit == "m/s^2"]
            raise ValueError(f"point must be an acceleration output [m/s^2] of the loop "
                             f"({accel}), got {point!r}")
        standards.check_weighting(weighting)
        return outs.index(name), weighting, False
    if point is not None:
        raise ValueError(f"point is for metric 'a_w' only, not {metric!r}")
    output = NORM_METRICS[metric][0]
    name = "z_saddle_ddot" if output == "a_w" else output
    if name not in outs:
        raise ValueError(f"the loop has no output {name!r} for metric {metric!r}")
    return outs.index(name), ("Wk" if output == "a_w" else None), True


def _responses(A, B, C, D, w):
    """``C (j w I - A)^-1 B + D`` at each frequency, shape (F, rows, cols)."""
    n = A.shape[0]
    Z = 1j * w[:, None, None] * np.eye(n) - A
    return C @ np.linalg.solve(Z, np.broadcast_to(B, (w.size,) + B.shape)) + D


def _closed(Mw, deltas):
    """``|F_u(Mw, Delta)|`` for each Delta (rows of ``deltas``, expanded), shape (S, F)."""
    r = Mw.shape[-1] - 1
    M11, m12, m21, m22 = Mw[:, :r, :r], Mw[:, :r, r:], Mw[:, r:, :r], Mw[:, r, r]
    out = np.empty((len(deltas), Mw.shape[0]))
    for i, d in enumerate(deltas):
        x = np.linalg.solve(np.eye(r) - M11 * d[None, None, :], m12)
        out[i] = np.abs(m22 + (m21 @ (d[:, None] * x))[:, 0, 0])
    return out


def _balanced(Mw, mult, sweeps=30):
    """``T Mw T^-1`` per frequency, ``T = diag(s_i I_{r_i}, 1)`` equalizing the block gains.

    Block scalars commute with ``Delta``: every bike's gain, and the bound, are unchanged.
    The Osborne iteration of :func:`~motocontrol.study._mu.balance` on each frequency's
    block gains, vectorized.
    """
    sl = np.cumsum([0] + list(mult) + [1])
    m = len(sl) - 1
    g = np.stack([np.stack([np.linalg.norm(Mw[:, a:b, c:d], 2, axis=(-2, -1))
                            for c, d in zip(sl[:-1], sl[1:])], axis=-1)
                  for a, b in zip(sl[:-1], sl[1:])], axis=-2)  # (F, m, m)
    s = np.ones((Mw.shape[0], m))
    off = ~np.eye(m, dtype=bool)
    for _ in range(sweeps):
        for i in range(m - 1):  # the performance channel keeps s = 1
            ratio = s[:, i:i + 1] / s
            row = np.sum(np.where(off[i], g[:, i, :] * ratio, 0.0), axis=-1)
            col = np.sum(np.where(off[i], g[:, :, i] / ratio, 0.0), axis=-1)
            good = (row > 0) & (col > 0)
            s[good, i] *= np.sqrt(col[good] / row[good])
    t = np.repeat(s, np.diff(sl), axis=1)
    return Mw * t[:, :, None] / t[:, None, :]


class _Certifier:
    """The per-frequency worst gain of one speed's ``Mw`` on a grid, by reused certificates."""

    def __init__(self, lmi, Mw, mult, low):
        self.lmi = lmi
        r = Mw.shape[-1] - 1
        # exact rescalings per frequency: the performance row divided by a sampled bike's
        # gain there (the bound is then about 1 and scales back by it; the row's norm where
        # that gain is zero), then the block gains balanced (a similarity)
        scale = np.where(low > 0, low, np.linalg.norm(Mw[:, r, :], axis=-1))
        scale = np.where(scale > 0, scale, 1.0)
        Ms = Mw.copy()
        Ms[:, r, :] /= scale[:, None]
        self.Ms, self.factor = _balanced(Ms, mult), scale
        self.norms = np.linalg.norm(self.Ms, 2, axis=(-2, -1))
        self.tau = np.full(Mw.shape[0], np.inf)  # the least verified gamma^2 (scaled)
        self.solved = {}  # grid index -> (solver's t, verified tau), scaled
        self.certs = []

    def add(self, k: int) -> bool:
        """One SDP at grid index ``k``; its certificate is tried at every frequency."""
        if k in self.solved:
            return False
        out = self.lmi.solve(self.Ms[k])
        self.solved[k] = None if out is None else out[2:]
        if out is None:
            return False
        D, G = out[:2]
        self.certs.append((D, G))
        self.tau = np.minimum(self.tau, gain_levels(self.Ms, D, G, self.norms))
        return True

    def gain(self) -> np.ndarray:
        """The proven bound on the gain at each frequency (``inf`` where none)."""
        return np.sqrt(self.tau) * self.factor


def _frequency_gains(cert, anchors, sampled, refine):
    """Refine the certificates: where none holds, and where the bound is loose."""
    for k in anchors:
        cert.add(int(k))
    for _ in range(refine):
        new = []
        bad = np.flatnonzero(~np.isfinite(cert.tau))
        if bad.size:  # the middle of each run of frequencies without a certificate
            runs = np.split(bad, np.flatnonzero(np.diff(bad) > 1) + 1)
            new += [int(run[len(run) // 2]) for run in runs]
        gain = cert.gain()
        ratio = np.where(np.isfinite(gain), gain / np.maximum(sampled, 1e-300), np.nan)
        pts = sorted(k for k, v in cert.solved.items() if v is not None)
        for a, b in zip(pts[:-1], pts[1:]):
            if b - a < 2:
                continue
            seg = ratio[a + 1:b]
            if np.all(np.isnan(seg)):
                continue
            j = a + 1 + int(np.nanargmax(seg))
            if ratio[j] > (1 + _LOOSE) * max(ratio[a], ratio[b]):
                new.append(j)
        added = [cert.add(k) for k in sorted(set(new))]
        if not any(added):
            break
    for k in np.flatnonzero(~np.isfinite(cert.tau)):  # the last ones: each its own SDP
        cert.add(int(k))
    return cert.gain()


def _grid(metric, poles, corner_poles, speed):
    """The common grid [Hz]: the library's grid of the nominal loop, and the corners' resonances."""
    if metric == "a_w":
        lo, hi = (v * speed for v in standards.ISO8608_N_RANGE)
        f = road_grid(poles, lo, hi)
    else:
        lo, hi = standards.ISO2631_1_RANGE_HZ
        f = refined_grid(poles, lo, hi)
    if len(corner_poles):
        f = np.union1d(f, refined_grid(np.concatenate(corner_poles), lo, hi, per_decade=10))
    return f


def worst_gain_bound(params: MotorcycleParameters, controller, box_or_uncertainty,
                     metric: str = "a_w", road_class: str = "C", speeds=(kmh(80.0),), *,
                     point: str | None = None, weighting: str = "Wk", anchors: int = 24,
                     refine: int = 3, samples: int = 16, seed=0,
                     coupling: str = "paper") -> WorstGainBound:
    """A bound on the worst ``a_w`` or road norm over every bike of a box, per frequency.

    Parameters
    ----------
    params : MotorcycleParameters
        The nominal bike (inside the box), without tread damping.
    controller : control.StateSpace or control.TransferFunction
        A continuous linear controller, as for
        :func:`~motocontrol.control.close_loop`.
    box_or_uncertainty : Uncertainty or mapping of str to (float, float)
        A :class:`~motocontrol.study.Uncertainty` (its box about ``params``)
        or ``{name: (low, high)}``, absolute values [each parameter's unit]:
        stiffnesses, dampings and masses (:func:`~motocontrol.study.parametric_lft`),
        no tread damping.
    metric : str
        ``"a_w"``, the ISO 2631-1 weighted ``a_w`` [m/s^2] at ``point`` on
        the ISO 8608 road, as :meth:`~motocontrol.study.LoopBatch.road_comfort`;
        or a road norm of :data:`NORM_METRICS` (the band RMS of the travel
        [m], tire loads [N], actuator forces [N] from the road velocity, or
        ``"hinf_a_w"`` [(m/s^2)/(m/s)]), as
        :meth:`~motocontrol.study.LoopBatch.road_norms`.
    road_class : str
        ISO 8608 class "A" ... "H".
    speeds : float or sequence of float
        Forward speeds U [m/s]; the bound is the largest over them.
    point : str, optional
        The acceleration output of ``a_w`` (default the saddle); only with
        ``metric="a_w"``.
    weighting : {"Wk", "Wd"}
        ISO 2631-1 weighting of ``a_w`` (``"hinf_a_w"`` is Wk-weighted).
    anchors : int
        Log-spaced frequencies of the first SDPs (the nominal loop's
        resonances are added).
    refine : int
        Rounds of further SDPs where no certificate holds or the bound is
        loose.
    samples : int
        Sobol points of the sampled curve (rounded up to a power of two; 0
        for the nominal and the corners alone).
    seed : int or numpy.random.Generator, optional
        Seed of the Sobol points.
    coupling : {"paper", "absolute"}
        The model's Eq 10 form.

    Returns
    -------
    WorstGainBound
        The bound (None with the reason when the box is not proven stable),
        per speed and per frequency, with the nominal and sampled gains.

    Raises
    ------
    TypeError
        If ``params`` is not a MotorcycleParameters, for a bad box or
        controller type, or a count that is not an integer.
    ValueError
        For an unknown metric, a bad road class, speed, point, weighting or
        count, a box with tread damping (the LFT then has no road inputs),
        a discrete-time controller or a parameter that enters nonlinearly
        (:func:`~motocontrol.study.parametric_lft`).
    ImportError
        If cvxpy (with CLARABEL) is missing: ``pip install "motocontrol[robust]"``.
    RuntimeError
        If a per-frequency bound lies below a sampled bike's gain (an
        internal inconsistency).

    See Also
    --------
    worst_case : the sampled worst bike (``bound=True`` adds this bound).
    robust_stability : the proof that every bike of the box is stable.
    motocontrol.study.LoopBatch.road_comfort : ``a_w`` of each bike.

    Notes
    -----
    **Per frequency.** :func:`~motocontrol.study.parametric_lft` gives
    ``M(s)`` with the uncertainty channels ``w -> z`` first; the road enters
    at both wheels, the rear one delayed by the wheelbase, ``v(w) = [e^(-j w
    p/U), 1]`` on ``(zg_r, zg_f)``, and ``c`` picks the output. At one
    frequency the delay is a number: ``Mw = [[M11, M12 v], [c M21, c M22
    v]]`` and every bike's response is ``F_u(Mw, Delta)``, ``Delta =
    diag(delta_i I_{r_i})`` real, ``|delta_i| <= 1``. By the main loop
    theorem (Packard and Doyle 1993) with the D-G upper bound of mixed mu
    (Fan, Tits and Doyle 1991; the LMI of Young, Newlin and Doyle 1995) on
    ``diag(Delta, delta_p)`` (``delta_p`` a complex performance scalar),
    ``|F_u(Mw, Delta)| < gamma`` for every such ``Delta`` if ``D > 0`` and
    ``G`` Hermitian, block diagonal, give ``Mw^H D~ Mw + j (G~ Mw - Mw^H
    G~) - diag(D, gamma^2) < 0`` with ``D~ = diag(D, 1)``, ``G~ = diag(G,
    0)`` (the performance block's scaling normalized to ``gamma^2``): linear
    in ``(D, G, gamma^2)``, so minimizing ``gamma^2`` is one SDP (cvxpy,
    CLARABEL). For a fixed ``(D, G)`` the least ``gamma^2`` is a Schur
    complement in closed form; each SDP's certificate is evaluated at every
    grid frequency and the least verified level kept (each checked in numpy
    by its eigenvalues with a margin of 1e-9 of the terms' size, never the
    solver's word). SDPs are solved at ``anchors`` log-spaced frequencies
    and the nominal loop's resonances, then (``refine`` rounds) where no
    certificate holds and between two SDP frequencies where the ratio of
    the bound to the sampled worst gain exceeds theirs by 2 %; a frequency
    still without a certificate gets its own SDP. The performance channel
    is rescaled per frequency and the uncertainty channels balanced (exact
    scalings: the gain bound is unchanged).

    **The metric.** The grid is the library's grid of the nominal loop for
    the metric and speed (:meth:`~motocontrol.study.LoopBatch.road_comfort`'s
    road grid over the ISO 8608 band at ``U``, or
    :meth:`~motocontrol.study.LoopBatch.road_norms`' refined grid over 0.5-80
    Hz) joined with patches about the resonances of the loops at the box's
    corners (up to 16 corners). ``a_w^2`` of every bike on that grid is the
    trapezoidal rule of ``|W|^2 S |H v|^2`` (``S`` the road's temporal PSD)
    with nonnegative weights, so ``trapezoid(|W|^2 S gamma_k^2)`` bounds it
    at every bike of the box; the same for the band RMS norms, and
    ``"hinf_a_w"`` is the largest bound over the grid. This is proven at the
    grid frequencies, not between them: a bike's own ``a_w`` uses its own
    grid, equal to the common grid's value to the quadrature error (hence
    ``guaranteed`` False). The bound needs every bike stable (an unstable
    bike has no ``a_w``): :func:`~motocontrol.study.robust_stability` must
    prove a margin above 1, else there is no bound and ``method`` says why.

    A. Packard and J. Doyle, "The complex structured singular value",
    Automatica 29 (1993) 71-109 (the main loop theorem); M. K. H. Fan, A. L.
    Tits and J. C. Doyle, "Robustness in the presence of mixed parametric
    uncertainty and unmodeled dynamics", IEEE TAC 36 (1991) 25-38; P. M.
    Young, M. P. Newlin and J. C. Doyle, "Computing bounds for the mixed mu
    problem", Int. J. Robust Nonlinear Control 5 (1995) 573-590; ISO
    8608:2016 and ISO 2631-1:1997 (the road and the weighting).

    Examples
    --------
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd, study
    >>> P = mc.MotorcycleParameters.paper()
    >>> b = study.worst_gain_bound(P, cd.skyhook(2000.0), {"c_r": (600.0, 900.0)},
    ...                            "rms_defl_r", anchors=8, samples=0)
    >>> b.guaranteed, bool(b.value >= b.sampled >= 0)
    (False, True)
    """
    if not isinstance(params, MotorcycleParameters):
        raise TypeError(f"params must be a MotorcycleParameters, got {type(params).__name__}")
    if metric not in GAIN_METRICS:
        raise ValueError(f"metric must be one of {list(GAIN_METRICS)}, got {metric!r}")
    standards.gd_n0(road_class)
    U = tuple(check_speed(u) for u in np.atleast_1d(np.asarray(speeds, dtype=float)))
    if not U:
        raise ValueError("speeds [m/s] must give at least one speed")
    anchors = count("anchors", anchors, 2)
    refine = count("refine", refine, 0)
    samples = count("samples", samples, 0)
    lft = parametric_lft(params, controller, box_or_uncertainty, coupling=coupling)
    ins = list(lft.system.input_labels)
    if "zg_r" not in ins or "zg_f" not in ins:
        raise ValueError("with tread damping (c_tvr, c_tvf > 0 in the nominal bike or the box) "
                         "the road enters through its rate and the parametric LFT has no road "
                         "inputs: no bound of the road response; leave tread damping out of "
                         "the box")
    row, wname, rate = _output(lft, metric, point, weighting)
    import_cvxpy()
    names, box = tuple(lft.names), lft.box
    unit = GAIN_METRICS[metric]

    def none(method):
        empty = np.zeros(0)
        return WorstGainBound(metric, unit, None, None, U, None, empty, empty, empty, empty,
                              None, None, None, False, "", method, names, box, 0)

    rs = robust_stability(params, controller, box, samples=0, coupling=coupling)
    if not (rs.guaranteed and rs.lower is not None and rs.lower > 1.0):
        low = "none" if rs.lower is None else f"{rs.lower:.6g}"
        return none(f"no bound: every bike of the box must be proven stable (an unstable bike "
                    f"has no {metric}), but robust_stability gives the margin {low} "
                    f"({'proven' if rs.guaranteed else 'not proven'}; above 1 needed): "
                    f"{rs.method}")
    A, B, C, D = (np.asarray(getattr(lft.system, m), dtype=float) for m in "ABCD")
    keep = np.repeat(np.array(lft.multiplicity) > 0, lft.multiplicity)
    zc = np.flatnonzero(keep)
    cols = np.concatenate([zc, [ins.index("zg_r"), ins.index("zg_f")]])
    rows = np.concatenate([zc, [row]])
    B, C, D = B[:, cols], C[rows], D[np.ix_(rows, cols)]
    blocks = [(r, "real") for r in lft.multiplicity if r]
    mult = [r for r, _ in blocks]
    r = zc.size
    lmi = GainLMI(blocks)
    nominal_d = lft.delta_of({})
    # the nominal, the corners (up to MAX_CORNERS of them), scrambled Sobol points
    deltas = np.vstack([nominal_d[None, :], unit_box_points(
        len(names), samples, seed, int(math.log2(MAX_CORNERS)))])
    expand = np.repeat(deltas[:, np.array(lft.multiplicity) > 0], mult, axis=1)
    poles = np.linalg.eigvals(lft.state_matrix(nominal_d))
    corner_poles = [np.linalg.eigvals(lft.state_matrix(x)) for x in deltas[1:1 + 2 ** len(names)]
                    ] if 2 ** len(names) <= MAX_CORNERS else []
    p = params.p
    per_speed, kept, solved = [], None, 0
    for u in U:
        f = _grid(metric, poles, corner_poles, u)
        w = 2 * np.pi * f
        R = _responses(A, B, C, D, w)
        v = np.exp(-1j * w * p / u)
        Mw = np.empty((w.size, r + 1, r + 1), complex)
        Mw[:, :, :r] = R[:, :, :r]
        Mw[:, :, r] = R[:, :, r] * v[:, None] + R[:, :, r + 1]
        scale = np.ones(w.size) if wname is None else \
            np.abs(standards.weighting_response(wname, w))
        if rate:
            scale = scale / w
        sampled_k = _closed(Mw, expand) * scale  # (S, F)
        nominal_k = sampled_k[0]
        cert = _Certifier(lmi, Mw, mult, sampled_k.max(axis=0) / scale)
        lam = poles[(poles.imag > 0)]
        peaks = [int(np.argmin(np.abs(f - x))) for x in np.abs(lam) / (2 * np.pi)
                 if f[0] < x < f[-1]]
        logs = [int(np.argmin(np.abs(np.log(f) - x)))
                for x in np.linspace(np.log(f[0]), np.log(f[-1]), anchors)]
        gain = _frequency_gains(cert, sorted(set(logs + peaks)), sampled_k.max(axis=0) / scale,
                                refine) * scale
        solved += len(cert.solved)
        if not np.all(np.isfinite(gain)):
            k = int(np.flatnonzero(~np.isfinite(gain))[0])
            return none(f"no bound: no D-G certificate of the worst gain at {f[k]:.6g} Hz "
                        f"({u:.4g} m/s)")
        if np.any(gain < sampled_k.max(axis=0) * (1 - 1e-6)):
            raise RuntimeError("a per-frequency bound lies below a sampled bike's gain "
                               "(internal inconsistency)")
        top = sampled_k.max(axis=0)
        curves = (gain, nominal_k, top)
        if metric == "a_w":
            psd = standards.road_temporal_psd(f, road_class, u)
            figure = [np.sqrt(trapezoid(g ** 2 * psd, f)) for g in curves]
            sampled = float(np.sqrt(trapezoid(sampled_k ** 2 * psd, f)).max())
        elif NORM_METRICS[metric][1] == "hinf_band":
            figure = [g.max() for g in curves]
            sampled = float(sampled_k.max())
        else:
            phi0 = 4 * np.pi ** 2 * standards.ISO8608_N0 ** 2 * standards.gd_n0(road_class) * u
            figure = [np.sqrt(phi0 * trapezoid(g ** 2, f)) for g in curves]
            sampled = float(np.sqrt(phi0 * trapezoid(sampled_k ** 2, f)).max())
        per_speed.append((float(figure[0]), float(figure[1]), sampled, float(figure[2])))
        if kept is None or figure[0] > kept[0]:
            kept = (float(figure[0]), u, f, gain, nominal_k, top)
    values = np.array([v[0] for v in per_speed])
    i = int(np.argmax(values))
    method = (f"{len(names)} parameter(s), every bike proven stable (robust_stability "
              f"margin {rs.lower:.6g}); {solved} SDP(s) over {len(U)} speed(s), each "
              f"certificate evaluated at every grid frequency ({kept[2].size} at the worst "
              f"speed); {len(deltas)} bikes sampled")
    return WorstGainBound(metric, unit, kept[0], values, U, kept[1], kept[2], kept[3], kept[4],
                          kept[5], float(max(v[2] for v in per_speed)), per_speed[i][3],
                          per_speed[i][1], False, LABEL, method, names, box, solved)
