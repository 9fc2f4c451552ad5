"""Robust stability of a closed loop over a box of uncertain parameters.

Over a box of parameters (``{name: (low, high)}``, absolute values in each
parameter's SI unit) the question is: how far may the box be scaled about
the nominal motorcycle, ``p = p_nom + beta (edge - p_nom)`` (``beta = 0``
the nominal bike, ``beta = 1`` the given box), before some bike in it is
unstable with the controller? :func:`robust_stability` answers with two
numbers and says which is proven:

* ``upper``: a destabilizing bike found by sampling the box (corners and
  Sobol points, the box grown when all are stable) and bisected along the
  ray from the nominal bike to the stability boundary: an upper bound on the
  margin, with the bike as ``witness``;
* ``lower``: a guaranteed lower bound. One parameter: the exact stability
  interval (:func:`stability_interval`, Fu and Barmish 1988). Several: a
  mixed real mu upper bound with D-G scalings, first on a frequency grid
  (a sampled value, not a proof between the grid points), then certified on
  the whole frequency axis, each interval of frequencies by one fixed
  scaling and a Hamiltonian eigenvalue test.

Both rest on :func:`parametric_lft`, the closed loop as an upper linear
fractional transformation in the normalized parameters: every stiffness,
damping and mass enters the descriptor form ``E x' = F x + G u`` affinely,
so closing ``w = Delta z`` reproduces the loop of the bike at those values
exactly; a parameter that enters nonlinearly (the geometry ``b``, ``p``)
is refused by name. The design page of the documentation ("Robust
stability over the bike's parameters") shows an example; the functions'
Notes give the method and the references.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping

import control
import numpy as np
import scipy.linalg

from .._validate import check_names, count
from ..control.loop import close_loop, feedback_by_names, loop_plant
from ..model import build_model
from ..parameters import PARAMETER_INFO, MotorcycleParameters
from ..signals import COORDINATES, FORCE_INPUTS, GROUND_INPUTS
from ..stability import boundary_tolerance, road_integrators
from ._mu import (LEVEL_ROOM, MuChannel, certify, frequency_grid, grid_mu, hurwitz,
                  import_cvxpy)
from .uncertainty import Uncertainty

__all__ = ["ParametricLFT", "parametric_lft", "StabilityInterval", "stability_interval",
           "RobustStability", "robust_stability"]

_FIELDS = tuple(PARAMETER_INFO)
_EPS = np.finfo(float).eps
#: Relative second difference [-] above which a parameter enters a matrix nonlinearly.
_AFFINE_RTOL = 1e-9
#: Relative accuracy [-] to which the slowest eigenvalue must be resolved: the model's
#: rule (a loop whose eigenvalues span more than 1e-4/eps is numerically degenerate).
_RESOLUTION = 1e-4
#: The stability interval's ends are sought within this many times max(|nominal|,
#: high - low) of the nominal value [-]: beyond, a mass or a damper tends to the
#: boundary only asymptotically (a mode freezes) and no end is resolved.
_WINDOW = 1e3
#: Relative agreement [-] the LFT must reach with the directly built loop.
_CHECK_RTOL = 1e-8
#: What each matrix of the descriptor form is, for the messages.
_GROUP_TEXT = {"M": "the mass matrix M", "C": "the damping matrix C",
               "K": "the stiffness matrix K", "K_w": "the road-input stiffness K_w",
               "B_f": "the force-input map B_f (the suspension geometry)",
               "Cq": "the output map (coordinate terms)", "Cv": "the output map (rate terms)",
               "Ca": "the output map (acceleration terms)",
               "Dw": "the output map (road-input terms)", "Df": "the output map (force terms)"}
_ROAD = tuple(GROUND_INPUTS)
_FORCES = ("F_tr", "F_tf", "u_r", "u_f")
_TREAD = ("c_tvr", "c_tvf")


def _describe(name: str) -> str:
    info = PARAMETER_INFO[name]
    return f"parameter {name!r} ({info.description}) [{info.unit}]"


def _unit(name: str) -> str:
    return PARAMETER_INFO[name].unit


# ----------------------------------------------------------------------- inputs
def _check_params(params) -> MotorcycleParameters:
    if not isinstance(params, MotorcycleParameters):
        raise TypeError(f"params must be a MotorcycleParameters, got {type(params).__name__}")
    return params


def _check_box(params: MotorcycleParameters, box) -> dict[str, tuple[float, float]]:
    """The box as {name: (low, high)} floats, each containing the nominal value.

    An :class:`~motocontrol.study.Uncertainty` stands for its box about ``params``.
    """
    if isinstance(box, Uncertainty):
        box = box.box(params)
    if not isinstance(box, Mapping) or not box:
        raise TypeError(f"box must be a study.Uncertainty or a non-empty mapping of parameter "
                        f"name -> (low, high) in the parameter's SI unit, got "
                        f"{type(box).__name__} {box!r}")
    names = check_names(list(box), "parameter", _FIELDS)
    out = {}
    for name in names:
        pair = box[name]
        try:
            lo, hi = (float(v) for v in pair)
        except (TypeError, ValueError):
            raise TypeError(f"the box of {_describe(name)} must be a (low, high) pair of real "
                            f"numbers, got {pair!r}") from None
        nom = getattr(params, name)
        if not (math.isfinite(lo) and math.isfinite(hi)) or not lo < hi:
            raise ValueError(f"the box of {_describe(name)} must be finite with low < high, got "
                             f"({lo!r}, {hi!r}) {_unit(name)}")
        if not lo <= nom <= hi:
            raise ValueError(
                f"the box of {_describe(name)}, [{lo:g}, {hi:g}] {_unit(name)}, does not contain "
                f"the nominal value {nom:g} {_unit(name)}: the box is scaled about the nominal "
                f"bike (p = p_nom + beta (edge - p_nom)), which must lie in it")
        for v in (lo, hi):  # the edges must be bikes (named error otherwise)
            params.replace(**{name: v})
        out[name] = (lo, hi)
    return out


def _linear_controller(controller) -> control.StateSpace:
    if not isinstance(controller, control.LTI):
        raise TypeError(f"controller must be a linear python-control system (StateSpace or "
                        f"TransferFunction), got {type(controller).__name__}")
    dt = controller.dt
    if dt not in (0, None):
        raise ValueError(f"controller {controller.name!r} is discrete-time (dt = {dt!r}): the "
                         f"sampled plant (a matrix exponential) is not affine in the parameters; "
                         f"give the continuous controller")
    if not isinstance(controller, control.StateSpace):
        controller = control.ss(controller, name=controller.name)
    return controller


# ----------------------------------------------------- descriptor form, affine in p
def _ride_block(model) -> np.ndarray:
    return next(b[0] for b in model.modal_blocks if COORDINATES.index("z") in b[0])


def _descriptor(params, coupling, keep, rows) -> dict[str, np.ndarray]:
    """The ride block's M, C, K, input maps and output map (second-order form) at ``params``."""
    model = build_model(params, coupling=coupling)
    rest = np.setdiff1d(np.arange(len(COORDINATES)), keep)
    for mat, g in ((model.M, "M"), (model.C, "C"), (model.K, "K")):
        if np.any(mat[np.ix_(keep, rest)]):
            raise ValueError(f"{_GROUP_TEXT[g]} couples the ride coordinates to the torsional "
                             f"ones at these parameters: the ride loop is not a subsystem")
    o = model.outputs
    k = np.ix_(rows, keep)
    return {"M": model.M[np.ix_(keep, keep)], "C": model.C[np.ix_(keep, keep)],
            "K": model.K[np.ix_(keep, keep)], "K_w": model.K_w[keep], "B_f": model.B_f[keep],
            "Cq": o.Cq[k], "Cv": o.Cv[k], "Ca": o.Ca[k], "Dw": o.Dw[rows], "Df": o.Df[rows]}


def _assemble(X, inputs, affine_part: bool):
    """``E, F, G, H, J, L`` of ``E x' = F x + G u``, ``y = H x + J x' + L u`` (x = [q, q']).

    With ``affine_part=False`` the constant identity blocks are left out
    (the slope of the matrices with respect to a parameter).
    """
    nq = X["M"].shape[0]
    eye = np.eye(nq) if affine_part else np.zeros((nq, nq))
    Z = np.zeros((nq, nq))
    E = np.block([[eye, Z], [Z, X["M"]]])
    F = np.block([[Z, eye], [-X["K"], -X["C"]]])
    ny, nu = X["Cq"].shape[0], len(inputs)
    G, L = np.zeros((2 * nq, nu)), np.zeros((ny, nu))
    for j, u in enumerate(inputs):
        if u in _ROAD:
            G[nq:, j], L[:, j] = X["K_w"][:, _ROAD.index(u)], X["Dw"][:, _ROAD.index(u)]
        else:
            G[nq:, j] = X["B_f"][:, FORCE_INPUTS.index(u)]
            L[:, j] = X["Df"][:, FORCE_INPUTS.index(u)]
    H = np.hstack([X["Cq"], X["Cv"]])
    J = np.hstack([np.zeros_like(X["Ca"]), X["Ca"]])
    return E, F, G, H, J, L


def _slope(name, lo, mid, hi, Xlo, Xmid, Xhi) -> dict[str, np.ndarray]:
    """The matrices' slope per unit of the normalized parameter; refuses a nonlinear one."""
    bad, slope = [], {}
    for g in Xmid:
        size = max(np.abs(Xlo[g]).max(initial=0.0), np.abs(Xhi[g]).max(initial=0.0))
        first = Xhi[g] - Xlo[g]
        second = Xhi[g] + Xlo[g] - 2.0 * Xmid[g]
        floor = 64 * _EPS * size
        if np.abs(second).max(initial=0.0) > _AFFINE_RTOL * np.abs(first).max(initial=0.0) \
                + floor:
            rel = np.abs(second).max() / max(np.abs(first).max(), floor)
            bad.append(f"{_GROUP_TEXT[g]} (second difference {rel:.2g} of the first)")
        d = first / 2.0
        d[np.abs(d) <= floor] = 0.0  # rounding of the large entries it does not change
        slope[g] = d
    if bad:
        raise ValueError(
            f"{_describe(name)} enters {', '.join(bad)} nonlinearly over [{lo:g}, {hi:g}] "
            f"{_unit(name)}: the closed loop is not an affine function of it and has no exact "
            f"LFT in one real parameter. Stiffnesses, dampings and masses enter affinely; the "
            f"geometry (b, p) does not: fix it, or study it by sampling")
    return slope


def _factor(N: np.ndarray, name: str):
    """``N = U V^T`` of the least rank (balanced SVD factors)."""
    if not np.any(N):
        return np.zeros((N.shape[0], 0)), np.zeros((N.shape[1], 0))
    U, S, Vt = np.linalg.svd(N, full_matrices=False)
    size = np.abs(N).max()
    for r in range(1, S.size + 1):
        if r < S.size and S[r] > 1e-13 * S[0]:
            continue
        Ub, Vb = U[:, :r] * np.sqrt(S[:r]), Vt[:r].T * np.sqrt(S[:r])
        if np.abs(N - Ub @ Vb.T).max() <= 1e-11 * size:
            return Ub, Vb
    raise ValueError(f"the contribution of {_describe(name)} has no accurate low-rank factor")


def _well_posed(Q: np.ndarray) -> np.ndarray:
    """``Q = I - D11 Delta``, checked invertible (the LFT closes there), else ValueError."""
    if Q.size and np.linalg.cond(Q) > 1e12:
        raise ValueError("the loop is not well posed at these parameter values (I - D11 Delta "
                         "is singular: a mass or inertia vanishes)")
    return Q


def _partial_close(mats, nw, shift, gain):
    """Close ``w = shift z + w'`` (shift diagonal) and scale the channel: ``z' = gain z``.

    ``mats = (A, B, C, D)`` with the first ``nw`` inputs and outputs the
    uncertainty channel; returns the new matrices (same layout).
    """
    A, B, C, D = mats
    B1, B2 = B[:, :nw], B[:, nw:]
    C1, C2 = C[:nw], C[nw:]
    D11, D12, D21, D22 = D[:nw, :nw], D[:nw, nw:], D[nw:, :nw], D[nw:, nw:]
    Dm = np.diag(shift)
    Q = _well_posed(np.eye(nw) - D11 @ Dm)
    W = np.linalg.solve(Q, np.eye(nw)) if nw else np.zeros((0, 0))
    T = Dm @ W
    Kg = np.diag(gain)
    A2 = A + B1 @ T @ C1
    B1n = B1 @ (np.eye(nw) + T @ D11)
    B2n = B2 + B1 @ T @ D12
    C1n, D11n, D12n = Kg @ W @ C1, Kg @ W @ D11, Kg @ W @ D12
    C2n = C2 + D21 @ T @ C1
    D21n = D21 @ (np.eye(nw) + T @ D11)
    D22n = D22 + D21 @ T @ D12
    return (A2, np.hstack([B1n, B2n]), np.vstack([C1n, C2n]),
            np.block([[D11n, D12n], [D21n, D22n]]))


def _resolvable(lam: np.ndarray) -> bool:
    """Whether eigenvalues span no more than double precision resolves (the model's rule).

    The rule of :func:`~motocontrol.build_model` for the undamped squared
    frequencies, applied to ``|lambda|^2``.
    """
    mag = np.abs(lam) ** 2
    return bool(mag.size == 0 or mag.max() <= _RESOLUTION / _EPS * mag.min())


# ------------------------------------------------------------------ the LFT
@dataclasses.dataclass(frozen=True, eq=False)
class ParametricLFT:
    """The closed loop as an upper LFT in normalized real parameters.

    ``p_i = centre_i + half_i delta_i``; ``delta_i`` in [-1, 1] spans the
    box. Closing the first :attr:`channels` inputs ``w`` of :attr:`system`
    by ``w = Delta z`` with ``Delta = diag(delta_i I_{r_i})`` (the first
    outputs ``z``) gives the closed loop of the bike at those values
    exactly (:meth:`closed`).

    Attributes
    ----------
    system : control.StateSpace
        ``M(s)``: inputs ``w_<name>[_k]`` then the loop's exogenous inputs,
        outputs ``z_<name>[_k]`` then the loop's outputs; the states of
        :func:`~motocontrol.control.close_loop`'s loop (position form).
    names : tuple of str
        The uncertain parameters, in block order.
    multiplicity : tuple of int
        ``r_i``, the rank of each parameter's contribution (0: it changes
        nothing the loop has).
    centre, half : tuple of float
        Centre and half-width of each parameter's interval [its unit].
    nominal : MotorcycleParameters
        The nominal bike (the parameters not in the box, and the point the
        box scales about).
    coupling : str
        The model's Eq 10 form.
    """

    system: control.StateSpace
    names: tuple
    multiplicity: tuple
    centre: tuple
    half: tuple
    nominal: MotorcycleParameters
    coupling: str

    @property
    def channels(self) -> int:
        """Number of uncertainty channels, ``sum r_i``."""
        return int(sum(self.multiplicity))

    @property
    def blocks(self) -> tuple:
        """``((name, r_i), ...)``, the block structure of ``Delta``."""
        return tuple(zip(self.names, self.multiplicity))

    @property
    def box(self) -> dict:
        """``{name: (low, high)}`` [each parameter's unit], the box ``delta`` in [-1, 1] spans."""
        return {n: (c - h, c + h) for n, c, h in zip(self.names, self.centre, self.half)}

    def _matrices(self):
        s = self.system
        return tuple(np.asarray(getattr(s, m), dtype=float) for m in "ABCD")

    def _expand(self, values) -> np.ndarray:
        return np.repeat(np.asarray(values, dtype=float), self.multiplicity)

    def _check_delta(self, delta) -> np.ndarray:
        d = np.asarray(delta, dtype=float).reshape(-1)
        if d.size != len(self.names) or not np.all(np.isfinite(d)):
            raise ValueError(f"delta must be {len(self.names)} finite values (one per "
                             f"parameter {list(self.names)}), got {delta!r}")
        return d

    def delta_of(self, values: Mapping) -> np.ndarray:
        """The normalized values of physical parameter values.

        Parameters
        ----------
        values : mapping of str to float
            Parameter values [their units]; a parameter of the box left out
            is at its nominal value.

        Returns
        -------
        numpy.ndarray
            ``delta_i = (p_i - centre_i) / half_i`` [-], in :attr:`names` order.

        Raises
        ------
        ValueError
            For a name that is not a parameter of the box.
        """
        unknown = [n for n in values if n not in self.names]
        if unknown:
            raise ValueError(f"parameter(s) {unknown} are not in the box {list(self.names)}")
        p = [float(values.get(n, getattr(self.nominal, n))) for n in self.names]
        return (np.asarray(p) - np.asarray(self.centre)) / np.asarray(self.half)

    def parameters(self, delta) -> MotorcycleParameters:
        """The bike at normalized values.

        Parameters
        ----------
        delta : array_like
            One normalized value per parameter [-].

        Returns
        -------
        MotorcycleParameters
            The nominal bike with ``p_i = centre_i + half_i delta_i``.

        Raises
        ------
        ValueError
            If ``delta`` has the wrong size, or a value is not an accepted
            parameter value (named by :class:`~motocontrol.MotorcycleParameters`).
        """
        d = self._check_delta(delta)
        return self.nominal.replace(**{n: c + h * v for n, c, h, v in
                                       zip(self.names, self.centre, self.half, d)})

    def state_matrix(self, delta) -> np.ndarray:
        """The closed loop's state matrix at normalized values.

        Parameters
        ----------
        delta : array_like
            One normalized value per parameter [-].

        Returns
        -------
        numpy.ndarray
            ``A + B1 Delta (I - D11 Delta)^-1 C1`` [1/s].

        Raises
        ------
        ValueError
            If ``delta`` has the wrong size or the loop is not well posed there.
        """
        d = self._expand(self._check_delta(delta))
        A, B1, C1, D11 = self._channel
        if not d.size:
            return A.copy()
        Q = _well_posed(np.eye(d.size) - D11 * d)
        return A + (B1 * d) @ np.linalg.solve(Q, C1)

    def closed(self, delta) -> control.StateSpace:
        """The closed loop of the bike at normalized values.

        Parameters
        ----------
        delta : array_like
            One normalized value per parameter [-].

        Returns
        -------
        control.StateSpace
            The loop's exogenous inputs and outputs, the same states as
            :func:`~motocontrol.control.close_loop` (position form).

        Raises
        ------
        ValueError
            If ``delta`` has the wrong size or the loop is not well posed there.
        """
        d = self._check_delta(delta)
        nw = self.channels
        A, B, C, D = _partial_close(self._matrices(), nw, self._expand(d), np.ones(nw))
        s = self.system
        return control.ss(A, B[:, nw:], C[nw:], D[nw:, nw:], inputs=s.input_labels[nw:],
                          outputs=s.output_labels[nw:], states=s.state_labels, name=s.name)

    def for_box(self, box: Mapping) -> "ParametricLFT":
        """The same loop normalized to another box of the same parameters.

        No model is built: the old normalized values are affine in the new
        ones, ``delta = (c' - c)/h + (h'/h) delta'``; the constant part is
        closed into the LFT and the channel scaled. The box may leave the
        parameters' accepted ranges (the LFT is the affine extension).

        Parameters
        ----------
        box : mapping of str to (float, float)
            ``{name: (low, high)}`` for every parameter of :attr:`names`
            [their units], low < high.

        Returns
        -------
        ParametricLFT
            Normalized to ``box``.

        Raises
        ------
        ValueError
            If the box names other parameters, has low >= high, or the loop
            is not well posed at the new centre.
        """
        if set(box) != set(self.names):
            raise ValueError(f"the box must give every parameter {list(self.names)}, got "
                             f"{list(box)}")
        lo = np.array([float(box[n][0]) for n in self.names])
        hi = np.array([float(box[n][1]) for n in self.names])
        if not np.all(np.isfinite(lo) & np.isfinite(hi) & (lo < hi)):
            raise ValueError(f"every interval of the box must be finite with low < high, got "
                             f"{dict(box)}")
        c0, h0 = np.asarray(self.centre), np.asarray(self.half)
        c1, h1 = (lo + hi) / 2, (hi - lo) / 2
        mats = _partial_close(self._matrices(), self.channels, self._expand((c1 - c0) / h0),
                              self._expand(h1 / h0))
        s = self.system
        sys = control.ss(*mats, inputs=s.input_labels, outputs=s.output_labels,
                         states=s.state_labels, name=s.name)
        return dataclasses.replace(self, system=sys, centre=tuple(c1), half=tuple(h1))

    def scaled(self, beta: float) -> "ParametricLFT":
        """The LFT of the box scaled by ``beta`` about the nominal bike.

        Parameters
        ----------
        beta : float
            Scaling [-] > 0: each edge moves to ``p_nom + beta (edge - p_nom)``.

        Returns
        -------
        ParametricLFT
            Normalized to the scaled box (:meth:`for_box`).

        Raises
        ------
        ValueError
            If ``beta`` is not positive and finite.
        """
        if not (isinstance(beta, (int, float)) and math.isfinite(beta) and beta > 0):
            raise ValueError(f"beta [-] must be positive and finite, got {beta!r}")
        box = {}
        for n, (lo, hi) in self.box.items():
            nom = getattr(self.nominal, n)
            box[n] = (nom + beta * (lo - nom), nom + beta * (hi - nom))
        return self.for_box(box)

    def uncertainty_channel(self) -> tuple:
        """The state-space ``M11(s)`` from ``w`` to ``z``.

        Returns
        -------
        tuple of numpy.ndarray
            ``(A, B1, C1, D11)`` (copies).
        """
        return tuple(m.copy() for m in self._channel)

    @functools.cached_property
    def _channel(self):
        A, B, C, D = self._matrices()
        nw = self.channels
        return A, B[:, :nw], C[:nw], D[:nw, :nw]


def _tread(params, box) -> bool:
    """Whether a bike of the box has tread damping (the road enters through its rate)."""
    return any(getattr(params, n) > 0 or (n in box and box[n][1] > 0) for n in _TREAD)


def parametric_lft(params: MotorcycleParameters, controller, box: Mapping | Uncertainty, *,
                   coupling: str = "paper", actuator_inputs: bool = False) -> ParametricLFT:
    """The closed loop as an upper LFT in the normalized uncertain parameters.

    Parameters
    ----------
    params : MotorcycleParameters
        The nominal bike.
    controller : control.StateSpace or control.TransferFunction
        A continuous linear controller joined by signal names, as for
        :func:`~motocontrol.control.close_loop`.
    box : Uncertainty or mapping of str to (float, float)
        A :class:`~motocontrol.study.Uncertainty` (its box about ``params``)
        or ``{name: (low, high)}``, absolute values [each parameter's unit],
        each interval containing the nominal value.
    coupling : {"paper", "absolute"}
        The model's Eq 10 form.
    actuator_inputs : bool
        Append an input ``d_<u>`` per controller output ``u``: a disturbance
        added at the plant input (the plant is driven by ``u + d_u``, the
        output ``u`` stays the controller's), so that the response from
        ``d`` to the controller outputs is ``S - I`` with ``S = (I + L)^-1``
        the input sensitivity (the disk margin's channel).

    Returns
    -------
    ParametricLFT
        ``M(s)`` with the uncertainty channels first; ``delta_i`` in [-1, 1]
        spans the box about its centre, ``p_i = centre_i + half_i delta_i``.

    Raises
    ------
    TypeError
        If ``params`` is not a MotorcycleParameters, ``controller`` not a
        linear python-control system, or ``box`` not a mapping of pairs.
    ValueError
        For an unknown parameter name, a bad interval (not finite, low >=
        high, not containing the nominal value, an edge that is no accepted
        value), a discrete-time controller, a parameter that enters the
        model nonlinearly (naming it, its unit and the matrices), or a
        controller that reads the road with tread damping in the box.
    RuntimeError
        If the LFT closed at the nominal values does not reproduce the
        directly built loop (an internal inconsistency).

    See Also
    --------
    robust_stability : the margin of the box, with a guaranteed lower bound.
    stability_interval : the exact interval of one parameter.

    Notes
    -----
    The model ``E x' = F x + G u``, ``y = H x + J x' + L u`` with ``x = [q,
    q']`` on the ride coordinates, ``E = blockdiag(I, M)``, ``F = [[0, I],
    [-K, -C]]``, ``G = [0; K_w B_f]`` (the columns of the loop's inputs) and
    the output map's coordinate, rate and acceleration terms. Each matrix is
    built at both ends and the centre of each interval (the others nominal);
    a parameter whose second difference is not zero to rounding (below 1e-9
    of the first) enters nonlinearly and is refused. The slope per unit of
    ``delta_i``, ``N_i = [[F_i, -E_i, G_i], [H_i, J_i, L_i]]``, is factored
    by an SVD, ``N_i = U_i V_i^T`` of rank ``r_i`` (balanced factors), which
    gives the channel ``z_i = V_i^T [x; x'; u]``, ``w_i = delta_i z_i`` and
    ``E_0 x' = F_0 x + G_0 u + U_i^x w_i`` (``U_i^y w_i`` on the outputs).
    Eliminating ``x' = E_0^-1 (...)`` makes it a standard state space; a
    mass (in ``E``) gives a direct term ``D11 = V^{x'} E_0^-1 U^x``. The
    controller is closed around this plant by the loop algebra of
    :func:`~motocontrol.control.close_loop`
    (:func:`~motocontrol.control.feedback_by_names`), the ``w`` channels
    being extra exogenous inputs. Two random points of the box check the
    joint dependence (no product of two parameters), and the LFT closed at
    the nominal values is compared with the directly built loop.

    With tread damping in the box (``c_tvr``, ``c_tvf`` > 0) the road
    enters through its rate, which no affine descriptor form carries; the
    LFT then has only the force inputs ``F_tr, F_tf`` (and a free actuator)
    as exogenous inputs, and its states are those of the position form (the
    state matrix is that of :func:`~motocontrol.control.close_loop` without
    its road integrators).

    The LFT form of parametric uncertainty: K. Zhou, J. C. Doyle and K.
    Glover, *Robust and Optimal Control*, Prentice Hall 1996, ch. 10
    ("Linear fractional transformation" and the parametric examples).

    Examples
    --------
    >>> import control
    >>> import motocontrol as mc
    >>> from motocontrol import study
    >>> par = mc.MotorcycleParameters.paper()
    >>> K = control.ss([], [], [], [[0.7 * par.c_r]], inputs=["defl_r_dot"], outputs=["u_r"])
    >>> lft = study.parametric_lft(par, K, {"c_r": (375.0, 1125.0), "m": (200.0, 260.0)})
    >>> lft.blocks
    (('c_r', 1), ('m', 1))
    """
    params = _check_params(params)
    box = _check_box(params, box)
    K = _linear_controller(controller)
    model0 = build_model(params, coupling=coupling)
    nominal = close_loop(model0, K, check=False)  # checks the names and the matrices
    plant0 = loop_plant(model0, (), K.input_labels)
    tread = _tread(params, box)
    inputs = [u for u in plant0.input_labels if not tread or u in _FORCES]
    road_reads = [u for u in K.input_labels if u not in plant0.output_labels]
    if tread and road_reads:
        raise ValueError(f"controller {K.name!r} reads {road_reads}; with tread damping in the "
                         f"box the road enters through its rate, which the LFT does not carry")
    outputs = list(plant0.output_labels)
    keep = _ride_block(model0)
    rows = [model0.outputs.names.index(o) for o in outputs]
    names = list(box)
    centre = {n: (lo + hi) / 2 for n, (lo, hi) in box.items()}
    half = {n: (hi - lo) / 2 for n, (lo, hi) in box.items()}

    def at(p):
        return _descriptor(p, coupling, keep, rows)

    slopes = {}
    for n in names:
        lo, hi = box[n]
        Xs = [at(params.replace(**{n: v})) for v in (lo, centre[n], hi)]
        slopes[n] = _slope(n, lo, centre[n], hi, *Xs)
    X0 = at(params.replace(**centre))
    # the joint dependence: no product of two parameters (two random points)
    rng = np.random.default_rng(20240601)
    for _ in range(2 if len(names) > 1 else 0):
        d = rng.uniform(-1, 1, len(names))
        X = at(params.replace(**{n: centre[n] + half[n] * v for n, v in zip(names, d)}))
        for g in X0:
            pred = X0[g] + sum(v * slopes[n][g] for n, v in zip(names, d))
            if np.abs(X[g] - pred).max(initial=0) > 1e-9 * max(np.abs(X[g]).max(initial=0), 1e-300):
                raise ValueError(
                    f"the parameters {names} enter {_GROUP_TEXT[g]} jointly nonlinearly (a "
                    f"product of two of them): the loop has no exact LFT in them together")
    E0, F0, G0, H0, J0, L0 = _assemble(X0, inputs, True)
    n, ny, nu = E0.shape[0], H0.shape[0], len(inputs)
    Ux, Uy, Vx, Vxd, Vu, mult, wn, zn = [], [], [], [], [], [], [], []
    for name in names:
        E, F, G, H, J, L = _assemble(slopes[name], inputs, False)
        N = np.block([[F, -E, G], [H, J, L]])
        U, V = _factor(N, name)
        r = U.shape[1]
        mult.append(r)
        Ux.append(U[:n]), Uy.append(U[n:])
        Vx.append(V[:n]), Vxd.append(V[n:2 * n]), Vu.append(V[2 * n:])
        tags = [""] if r == 1 else [f"_{k + 1}" for k in range(r)]
        wn += [f"w_{name}{t}" for t in tags]
        zn += [f"z_{name}{t}" for t in tags]
    Ux, Uy = np.hstack([np.zeros((n, 0))] + Ux), np.hstack([np.zeros((ny, 0))] + Uy)
    Vx, Vxd = np.hstack([np.zeros((n, 0))] + Vx), np.hstack([np.zeros((n, 0))] + Vxd)
    Vu = np.hstack([np.zeros((nu, 0))] + Vu)
    A = np.linalg.solve(E0, F0)
    Bu = np.linalg.solve(E0, G0)
    B1 = np.linalg.solve(E0, Ux)
    Cy, Dyu, Dyw = H0 + J0 @ A, L0 + J0 @ Bu, Uy + J0 @ B1
    Cz, Dzu, Dzw = Vx.T + Vxd.T @ A, Vu.T + Vxd.T @ Bu, Vxd.T @ B1
    states = [COORDINATES[i] for i in keep] + [f"{COORDINATES[i]}_dot" for i in keep]
    plant = control.ss(A, np.hstack([B1, Bu]), np.vstack([Cz, Cy]),
                       np.block([[Dzw, Dzu], [Dyw, Dyu]]), inputs=wn + inputs,
                       outputs=zn + outputs, states=states, name=plant0.name)
    exo = [u for u in inputs if u not in K.output_labels]
    outs = outputs + list(K.output_labels)
    dn = []
    if actuator_inputs:  # d_u: the actuator's columns again, driven from outside the loop
        cols = [len(wn) + inputs.index(a) for a in K.output_labels]
        dn = [f"d_{a}" for a in K.output_labels]
        plant = control.ss(plant.A, np.hstack([plant.B, np.asarray(plant.B)[:, cols]]),
                           plant.C, np.hstack([plant.D, np.asarray(plant.D)[:, cols]]),
                           inputs=wn + inputs + dn, outputs=zn + outputs, states=states,
                           name=plant0.name)
    sys = feedback_by_names(plant, K, wn + exo + dn, zn + outs, nominal.name)
    lft = ParametricLFT(sys, tuple(names), tuple(mult), tuple(centre[n] for n in names),
                        tuple(half[n] for n in names), params, coupling)
    _check_against(lft, nominal.system, tread, len(dn))
    return lft


def _check_against(lft: ParametricLFT, ref: control.StateSpace, tread: bool,
                   extra: int = 0) -> None:
    """The LFT closed at the nominal values against the directly built loop.

    ``extra`` trailing inputs (the actuator disturbances) are not the loop's.
    """
    got = lft.closed(lft.delta_of({}))
    n_in = got.ninputs - extra
    keep = np.setdiff1d(np.arange(ref.nstates), road_integrators(ref))
    Ar = np.asarray(ref.A)[np.ix_(keep, keep)]
    pairs = [(got.A, Ar)]
    if not tread:
        pairs += [(np.asarray(got.B)[:, :n_in], ref.B), (got.C, ref.C),
                  (np.asarray(got.D)[:, :n_in], ref.D)]
        if list(got.input_labels)[:n_in] != list(ref.input_labels) or \
                list(got.output_labels) != list(ref.output_labels):
            raise RuntimeError("the LFT's loop does not have the signals of close_loop's")
    for a, b in pairs:
        a, b = np.asarray(a), np.asarray(b)
        if a.shape != b.shape or np.abs(a - b).max(initial=0) > \
                _CHECK_RTOL * max(np.abs(b).max(initial=0), 1e-300):
            raise RuntimeError("the LFT closed at the nominal values differs from the loop "
                               "close_loop builds (internal inconsistency)")


# ------------------------------------------------- one parameter: the exact interval
def _bialternate(X: np.ndarray, Y: np.ndarray, I: np.ndarray, J: np.ndarray) -> np.ndarray:
    """``X (.) Y + Y (.) X`` on the antisymmetric pairs ``(i < j)``: the bialternate sum.

    ``(X kron Y + Y kron X)`` restricted to the antisymmetric tensors; for
    ``Y = I`` it is ``2 X (.) I``, whose eigenvalues are ``lambda_i +
    lambda_j`` (i < j) of X.
    """
    return (X[np.ix_(I, I)] * Y[np.ix_(J, J)] + Y[np.ix_(I, I)] * X[np.ix_(J, J)]
            - X[np.ix_(I, J)] * Y[np.ix_(J, I)] - Y[np.ix_(I, J)] * X[np.ix_(J, I)])


def _real_roots(values) -> np.ndarray:
    """Finite, nearly real generalized eigenvalues (liberal: each is verified later)."""
    v = np.asarray(values, dtype=complex)
    v = v[np.isfinite(v)]
    return np.unique(v[np.abs(v.imag) <= 1e-4 * np.maximum(1.0, np.abs(v))].real)


def _crossing_candidates(lft: ParametricLFT) -> list[tuple[float, str]]:
    """Every delta where an eigenvalue of the one-parameter loop may meet the imaginary axis.

    The pencil ``E(d) x' = F(d) x`` with ``E = I - d B1 Cd``, ``F = A + d B1
    (C1 - Cd A)`` and ``Cd B1 = D11`` is the LFT closed at ``d`` (push-through
    identity), affine in d. A real eigenvalue through 0: ``det F(d) = 0``;
    a pair through ``+-j omega``: the bialternate sum of the pencil is
    singular, a quadratic eigenvalue problem in d; a mass vanishing:
    ``det(I - d D11) = 0``.
    """
    A, B1, C1, D11 = lft.uncertainty_channel()
    n = A.shape[0]
    if not np.any(B1) or not np.any(C1) and not np.any(D11):
        return []
    if np.any(D11):
        Cd = np.linalg.lstsq(B1, np.eye(n), rcond=None)[0]  # left inverse of B1 on its range
        Cd = D11 @ Cd
        if np.abs(Cd @ B1 - D11).max() > 1e-9 * np.abs(D11).max():
            raise RuntimeError("the mass channel of the LFT has no descriptor form")
    else:
        Cd = np.zeros((B1.shape[1], n))
    Eh = B1 @ Cd
    Fh = B1 @ (C1 - Cd @ A)
    out = [(d, "real") for d in _real_roots(scipy.linalg.eigvals(A, -Fh))]
    I, J = np.triu_indices(n, 1)
    eye = np.eye(n)
    Q0 = _bialternate(A, eye, I, J)
    Q1 = _bialternate(Fh, eye, I, J) - _bialternate(A, Eh, I, J)
    Q2 = -_bialternate(Fh, Eh, I, J)
    m = Q0.shape[0]
    if not np.any(Q2):
        roots = scipy.linalg.eigvals(Q0, -Q1)
    else:
        Z, E = np.zeros((m, m)), np.eye(m)
        roots = scipy.linalg.eigvals(np.block([[Z, E], [-Q0, -Q1]]),
                                     np.block([[E, Z], [Z, Q2]]))
    out += [(d, "complex") for d in _real_roots(roots)]
    mu = np.linalg.eigvals(D11) if D11.size else np.zeros(0)
    out += [(1.0 / x.real, "singular") for x in mu
            if abs(x.imag) <= 1e-9 * abs(x) and abs(x) > 1e-14]
    return out


def _exact_ends(lft: ParametricLFT) -> dict:
    """The crossings nearest the nominal value on each side, each verified by eigenvalues.

    Returns ``{side: (delta_c, kind, omega, inside, outside)}`` for ``side``
    in ``(-1, +1)`` with an end: ``inside`` a delta just towards the
    nominal that is stable, ``outside`` one just beyond that is not (None
    for a touching crossing and for a vanishing mass, whose neighbourhood
    is not resolved).
    """
    d0 = float(lft.delta_of({})[0])
    stable0, _ = hurwitz(lft.state_matrix([d0]))
    if not stable0:
        raise ValueError(f"the nominal loop is not asymptotically stable: {_describe(lft.names[0])}"
                         f" has no stability interval about its nominal value")
    nom, h = getattr(lft.nominal, lft.names[0]), lft.half[0]
    window = _WINDOW * max(abs(nom), 2 * h) / h  # [-], about d0
    cands = [c for c in _crossing_candidates(lft) if abs(c[0] - d0) <= window]
    ends = {}
    for side in (-1, 1):
        mine = sorted((c for c in cands if side * (c[0] - d0) > 0), key=lambda c: abs(c[0] - d0))
        sing = next((c[0] for c in mine if c[1] == "singular"), None)
        for dc, kind in mine:
            if sing is not None and side * (dc - sing) >= 0:
                break  # at or beyond the vanishing mass
            A = lft.state_matrix([dc])
            lam = np.linalg.eigvals(A)
            k = int(np.argmin(np.abs(lam.real)))
            omega = abs(float(lam[k].imag))
            typical = float(np.median(np.abs(lam)))
            real = abs(lam[k]) <= 1e-5 * typical
            # a real crossing may be a double root at 0 (a mode losing its stiffness)
            rest = lam[np.abs(lam) > 1e-5 * typical] if real else lam
            if not _resolvable(rest):
                break  # beyond what double precision resolves: no end on this side
            step = 1e-7 * max(1.0, abs(dc))
            # a crossing: not stable just beyond it, or on the axis at it (a touch)
            outside = None
            for j in range(4):
                d = dc + side * step * 10.0 ** j
                if not hurwitz(lft.state_matrix([d]))[0]:
                    outside = d
                    break
            if outside is None and abs(lam[k].real) > 1e3 * boundary_tolerance(A):
                continue  # stable at and beyond it: a rounding root
            inside = None
            for j in range(4):
                d = dc - side * step * 10.0 ** j
                Ai = lft.state_matrix([d])
                ok, top = hurwitz(Ai)
                if ok:
                    inside = d
                    break
            if inside is None:
                if top <= 1e3 * boundary_tolerance(Ai):
                    break  # the loop only tends to the boundary there, unresolved: no end
                raise RuntimeError(f"the loop is not stable just inside the crossing of "
                                   f"{lft.names[0]} at delta = {dc:.12g}: an earlier crossing "
                                   f"was missed (internal inconsistency)")
            kind = "touch" if outside is None else "real" if real else "complex"
            ends[side] = (dc, kind, 0.0 if real else omega, inside, outside)
            break
        if side not in ends and sing is not None:
            ends[side] = (sing, "singular", None, None, None)
    # the values between the ends (where resolved) are stable: a check of the closed form
    lo = ends[-1][3 if ends[-1][3] is not None else 0] if -1 in ends else d0 - 3.0
    hi = ends[1][3 if ends[1][3] is not None else 0] if 1 in ends else d0 + 3.0
    for d in np.linspace(max(lo, d0 - 3.0), min(hi, d0 + 3.0), 43)[1:-1]:
        A = lft.state_matrix([d])
        lam = np.linalg.eigvals(A)
        if _resolvable(lam) and not hurwitz(A)[0]:
            raise RuntimeError(f"the loop is unstable at delta = {d:.6g} inside the computed "
                               f"stability interval of {lft.names[0]} (internal inconsistency)")
    return ends


@dataclasses.dataclass(frozen=True)
class StabilityInterval:
    """The exact stability interval of one parameter, the others nominal.

    Attributes
    ----------
    parameter : str
        The parameter.
    unit : str
        Its unit.
    nominal : float
        Its nominal value [unit].
    box : tuple of float
        The box ``(low, high)`` [unit] the margin refers to.
    lower, upper : float or None
        The interval's ends [unit]: the nearest values below and above the
        nominal where the loop stops being asymptotically stable (an
        eigenvalue on the imaginary axis, or a mass vanishing); None if
        there is none on that side. The ends may lie outside the
        parameter's accepted range (the loop's matrices are affine in it).
    lower_kind, upper_kind : str or None
        ``"real"`` (an eigenvalue through 0), ``"complex"`` (a pair through
        ``+-j omega``), ``"touch"`` (a pair reaches the axis and returns: the
        loop is only marginally stable at that value, e.g. a mode that no
        damper moves) or ``"singular"`` (the mass matrix loses rank).
    lower_frequency, upper_frequency : float or None
        ``omega`` [rad/s] of the crossing (0 for a real one).
    margin : float or None
        The largest scaling ``beta`` [-] of the box about the nominal value
        inside the interval; None if the interval is unbounded both ways.
    """

    parameter: str
    unit: str
    nominal: float
    box: tuple
    lower: float | None
    upper: float | None
    lower_kind: str | None
    upper_kind: str | None
    lower_frequency: float | None
    upper_frequency: float | None
    margin: float | None

    def __str__(self) -> str:
        def end(v, kind, w):
            if v is None:
                return "none"
            how = ("a real pole through 0" if kind == "real" else "the mass vanishes"
                   if kind == "singular" else f"a pair through +-j {w:.6g} rad/s"
                   if kind == "complex" else f"poles touch the axis at +-j {w:.6g} rad/s")
            return f"{v:.9g} {self.unit} ({how})"

        margin = "unbounded" if self.margin is None else f"{self.margin:.9g}"
        return (f"stability interval of {self.parameter} (nominal {self.nominal:g} {self.unit}):\n"
                f"  lower end  {end(self.lower, self.lower_kind, self.lower_frequency)}\n"
                f"  upper end  {end(self.upper, self.upper_kind, self.upper_frequency)}\n"
                f"  margin     beta = {margin} of the box [{self.box[0]:g}, {self.box[1]:g}]")


def _one_box(parameter, box, params) -> dict:
    if not isinstance(parameter, str):
        raise TypeError(f"parameter must be a parameter name, got {parameter!r}")
    (parameter,) = check_names([parameter], "parameter", _FIELDS)
    if isinstance(box, Mapping):
        if parameter not in box:
            raise ValueError(f"the box has no interval for {_describe(parameter)}")
        box = box[parameter]
    return _check_box(params, {parameter: box})


def _side_beta(nom, end, edge) -> float | None:
    if end is None or edge == nom:
        return None
    return (end - nom) / (edge - nom)


def stability_interval(params: MotorcycleParameters, controller, parameter: str, box, *,
                       coupling: str = "paper") -> StabilityInterval:
    """The exact stability interval of one parameter, every other parameter nominal.

    Parameters
    ----------
    params : MotorcycleParameters
        The nominal bike.
    controller : control.StateSpace or control.TransferFunction
        A continuous linear controller, as for
        :func:`~motocontrol.control.close_loop`.
    parameter : str
        The parameter (a stiffness, damping or mass: it must enter affinely).
    box : (float, float) or mapping
        The interval ``(low, high)`` [its unit] the margin refers to (or a
        box mapping that contains it); it must contain the nominal value.
    coupling : {"paper", "absolute"}
        The model's Eq 10 form.

    Returns
    -------
    StabilityInterval
        The ends, what crosses there, and the margin ``beta`` of the box.

    Raises
    ------
    TypeError
        For a bad type of an argument.
    ValueError
        For an unknown parameter, a bad interval, a parameter that enters
        nonlinearly (:func:`parametric_lft`), or a nominal loop that is not
        asymptotically stable.
    RuntimeError
        If the eigenvalue checks contradict the closed form (an internal
        inconsistency).

    See Also
    --------
    robust_stability : several parameters at once.
    parametric_lft : the loop as an LFT in the parameter.

    Notes
    -----
    On the LFT the parameter's loop is the pencil ``E(d) x' = F(d) x``,
    ``E = I - d B1 Cd``, ``F = A + d B1 (C1 - Cd A)`` with ``Cd B1 = D11``
    (``E = I`` for a stiffness or a damping, when ``A(d) = A0 + d A1``): by
    the push-through identity ``E^-1 F = A + d B1 (I - d D11)^-1 C1``. An
    eigenvalue meets the imaginary axis at a real ``d`` only where a real
    eigenvalue passes through 0, ``det F(d) = 0`` (the generalized
    eigenvalues of ``(A0, -A1)``), or a pair passes through ``+-j omega``,
    where two eigenvalues sum to zero and the bialternate sum of the pencil,
    ``F (.) E + E (.) F`` of size ``n(n-1)/2``, is singular (a quadratic
    eigenvalue problem in ``d``, linear without a mass). Stable at the
    nominal value, the loop stays stable up to the nearest such ``d`` on
    each side: the interval is exact, up to the eigenvalue solver's
    accuracy. Each candidate is verified: an eigenvalue of the loop on the
    axis there (within ``1e3`` times the package's boundary tolerance or
    1e-8 of the spectral radius), stable just inside; 41 values across the
    interval are checked stable too. A mass ends the interval where it
    vanishes (``det(I - d D11) = 0``) if nothing crosses first.

    M. Fu and B. R. Barmish, "Maximal unidirectional perturbation bounds
    for stability of polynomials and matrices", Systems & Control Letters
    11 (1988); the bialternate sum: A. T. Fuller, "Conditions for
    a matrix to have only characteristic roots with negative real parts",
    J. Math. Anal. Appl. 23 (1968) 71-98.

    Examples
    --------
    >>> import control
    >>> import motocontrol as mc
    >>> from motocontrol import study
    >>> par = mc.MotorcycleParameters.paper()
    >>> K = control.ss([], [], [], [[0.7 * par.c_r, 0.0], [0.0, par.c_f]],
    ...                inputs=["defl_r_dot", "defl_f_dot"], outputs=["u_r", "u_f"])
    >>> s = study.stability_interval(par, K, "c_r", (375.0, 1125.0))
    >>> round(s.lower, 6), round(s.margin, 6)  # no damping left: c_r = 0.7 c_r0, c_f cancelled
    (525.0, 0.6)
    """
    params = _check_params(params)
    box = _one_box(parameter, box, params)
    lft = parametric_lft(params, controller, box, coupling=coupling)
    (name,) = lft.names
    ends = _exact_ends(lft)
    c, h = lft.centre[0], lft.half[0]
    nom = getattr(params, name)
    lo, hi = box[name]

    def value(side):
        return float(c + h * ends[side][0]) if side in ends else None

    lower, upper = value(-1), value(1)
    betas = [b for b in (_side_beta(nom, lower, lo), _side_beta(nom, upper, hi)) if b is not None]
    return StabilityInterval(
        name, _unit(name), nom, (lo, hi), lower, upper,
        ends[-1][1] if -1 in ends else None, ends[1][1] if 1 in ends else None,
        *(None if side not in ends or ends[side][2] is None else float(ends[side][2])
          for side in (-1, 1)),
        float(min(betas)) if betas else None)


# ------------------------------------------------------------ the scaled box
def _extents(params, box):
    names = list(box)
    nom = np.array([getattr(params, n) for n in names])
    lo = np.array([box[n][0] for n in names])
    hi = np.array([box[n][1] for n in names])
    return names, nom, hi - nom, nom - lo


def _gauge(p, nom, up, down) -> float:
    """The least ``beta`` whose box (scaled about the nominal) contains ``p``."""
    d = np.asarray(p, dtype=float) - nom
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(d > 0, d / np.where(up > 0, up, np.nan),
                     np.where(d < 0, -d / np.where(down > 0, down, np.nan), 0.0))
    if np.any(np.isnan(g)):
        raise ValueError("a point outside the box's directions (internal)")
    return float(np.max(g, initial=0.0))


def _domain(params, box) -> float:
    """The largest ``beta`` for which every bike of the scaled box is an accepted parameter set."""
    best = np.inf
    for n, (lo, hi) in box.items():
        nom, info = getattr(params, n), PARAMETER_INFO[n]
        if info.rule == "saddle":
            low, high = -params.b, params.p - params.b
        elif info.bounds is not None:
            low, high = info.bounds
        else:
            low, high = -np.inf, np.inf
        if lo < nom:
            best = min(best, (nom - low) / (nom - lo))
        if hi > nom:
            best = min(best, (high - nom) / (hi - nom))
    return float(best)


def _corners_and_samples(n: int, samples: int, seed) -> np.ndarray:
    """Directions ``u`` in [-1, 1]^n: the corners (4096 random ones beyond 12 parameters), Sobol points."""
    import itertools

    from scipy.stats import qmc

    rng = np.random.default_rng(seed)
    if n <= 12:
        corners = np.array(list(itertools.product((-1.0, 1.0), repeat=n)))
    else:
        corners = rng.choice((-1.0, 1.0), size=(4096, n))
    m = max(0, int(math.ceil(math.log2(max(samples, 1)))))
    sob = 2.0 * qmc.Sobol(n, scramble=True, seed=rng).random_base2(m) - 1.0 if samples else \
        np.zeros((0, n))
    return np.vstack([corners, sob])


def _levels(cap: float) -> list[float]:
    out, b = [], 1.0
    while b < cap:
        out.append(b)
        b *= 2.0
    return out + [cap]


def _sampled_upper(lft, params, box, samples, seed, cap, check_bike):
    """The nearest unstable bike found along rays from the nominal, bisected to the boundary.

    Returns ``(upper, witness, evaluated, omega)``, ``omega`` [rad/s] the
    frequency of the witness's least stable pole; ``(None, None, evaluated,
    None)`` if every sampled bike is stable up to ``cap``.
    """
    names, nom, up, down = _extents(params, box)
    c, h = np.asarray(lft.centre), np.asarray(lft.half)
    U = _corners_and_samples(len(names), samples, seed)

    def point(u, t):
        return nom + t * np.where(u >= 0, u * up, u * down)

    def stable(p):
        return hurwitz(lft.state_matrix((p - c) / h))[0]

    evaluated, prev = 0, 0.0
    for beta in _levels(cap):
        bad = []
        for u in U:
            evaluated += 1
            if not stable(point(u, beta)):
                bad.append(u)
        if bad:
            break
        prev = beta
    else:
        return None, None, evaluated, None

    def bisect(u, lo, hi, steps):
        nonlocal evaluated
        for _ in range(steps):
            if (hi - lo) * _gauge(point(u, 1.0), nom, up, down) <= 1e-7 * hi:
                break
            mid = 0.5 * (lo + hi)
            evaluated += 1
            if stable(point(u, mid)):
                lo = mid
            else:
                hi = mid
        return lo, hi

    coarse = [(u, *bisect(u, prev, beta, 12)) for u in bad]
    coarse.sort(key=lambda x: x[2] * _gauge(point(x[0], 1.0), nom, up, down))
    fine = [(u, *bisect(u, lo, hi, 60)) for u, lo, hi in coarse[:8]]
    u, lo, hi = min(fine, key=lambda x: x[2] * _gauge(point(x[0], 1.0), nom, up, down))
    # the witness, re-evaluated as a bike through close_loop (stepped out if it rounds stable)
    for k in range(30):
        p = point(u, hi * (1.0 + 1e-9 * (2.0 ** k - 1.0)))
        bike = params.replace(**dict(zip(names, (float(v) for v in p))))
        if not check_bike(bike):
            lam = np.linalg.eigvals(lft.state_matrix((p - c) / h))
            return _gauge(p, nom, up, down), bike, evaluated, abs(lam[np.argmax(lam.real)].imag)
    raise RuntimeError("the sampled unstable bike re-evaluates as stable through close_loop "
                       "(internal inconsistency)")


def _bike_is_stable(controller, coupling):
    def check(bike) -> bool:
        loop = close_loop(build_model(bike, coupling=coupling), controller, check=False)
        sys = loop.system
        keep = np.setdiff1d(np.arange(sys.nstates), road_integrators(sys))
        return hurwitz(np.asarray(sys.A)[np.ix_(keep, keep)])[0]
    return check


# ------------------------------------------------ several parameters: mixed mu
def _mu_channel(lft: ParametricLFT, grid: np.ndarray) -> MuChannel:
    """``M11(s)`` of an LFT as a mu channel of real repeated scalars (empty blocks left out)."""
    A, B1, C1, D11 = lft.uncertainty_channel()
    nz = np.repeat(np.array(lft.multiplicity) > 0, lft.multiplicity)
    blocks = [(r, "real") for r in lft.multiplicity if r]
    return MuChannel(A, B1[:, nz], C1[nz], D11[np.ix_(nz, nz)], blocks, grid)


# ---------------------------------------------------------------- the margin
_LABEL_EXACT = "guaranteed: the exact one-parameter stability interval (Fu and Barmish 1988)"
_LABEL_CERT = ("guaranteed: mixed-mu D-G certificates covering every frequency (Hamiltonian "
               "test), nominal loop stable, well posed")
_LABEL_GRID = "mu upper bound on the frequency grid: not a proof between grid points"
_LABEL_UPPER = "sampled: a destabilizing bike, bisected along its ray to the boundary"


@dataclasses.dataclass(frozen=True, eq=False)
class RobustStability:
    """How far a box of parameters may be scaled about the nominal bike, every bike stable.

    ``beta`` scales the box about the nominal bike: each edge to ``p_nom +
    beta (edge - p_nom)``; ``beta = 1`` is the box given. The margin is the
    largest ``beta`` for which every bike in the scaled box has an
    asymptotically stable loop.

    Attributes
    ----------
    parameters : tuple of str
        The uncertain parameters.
    box : dict
        ``{name: (low, high)}`` [each parameter's unit], the box at ``beta = 1``.
    lower : float or None
        A lower bound on the margin [-]: proven when :attr:`guaranteed`,
        else the grid's mu value (labelled, no proof). None if neither
        exists.
    upper : float or None
        An upper bound [-]: the ``beta`` of :attr:`witness`. None if no
        unstable bike was found up to ``beta_max`` (or the accepted
        parameter ranges).
    witness : MotorcycleParameters or None
        A bike just beyond the boundary, not asymptotically stable through
        :func:`~motocontrol.control.close_loop` (``check=False``).
    guaranteed : bool
        Whether :attr:`lower` is proven.
    lower_label, upper_label : str
        What each bound is.
    method : str
        How the bounds were found (and why the lower one is not proven, if
        it is not).
    grid : float or None
        The mixed-mu bound on the frequency grid, ``1 / max mu`` [-] (several
        parameters): a sampled value, above the margin if the grid misses a
        sharp peak of mu (the certified ``lower`` never depends on it).
    frequencies : tuple of float
        The frequencies [rad/s] where one certificate hands over to the next.
    evaluated : int
        How many bikes the sampling evaluated.
    beta_max : float
        The largest ``beta`` searched [-].
    """

    parameters: tuple
    box: dict
    lower: float | None
    upper: float | None
    witness: MotorcycleParameters | None
    guaranteed: bool
    lower_label: str
    upper_label: str
    method: str
    grid: float | None
    frequencies: tuple
    evaluated: int
    beta_max: float

    @property
    def gap(self) -> float | None:
        """``upper - lower`` [-], None unless both exist."""
        if self.lower is None or self.upper is None:
            return None
        return self.upper - self.lower

    def to_pandas(self):
        """The bounds as a table.

        Returns
        -------
        pandas.DataFrame
            One row per bound (``lower``, ``upper``, ``mu grid``): ``beta``
            [-] (nullable), ``proven`` (bool), ``what``.
        """
        import pandas as pd

        rows = [("lower", self.lower, self.guaranteed, self.lower_label),
                ("upper", self.upper, False, self.upper_label)]
        if self.grid is not None:
            rows.append(("mu grid", self.grid, False, _LABEL_GRID))
        frame = pd.DataFrame(rows, columns=["bound", "beta", "proven", "what"])
        frame["beta"] = frame["beta"].astype("Float64")
        return frame

    def __str__(self) -> str:
        def show(v):
            return "none" if v is None else f"{v:.7g}"

        lines = [f"robust stability of {', '.join(self.parameters)} (beta scales the box "
                 f"about the nominal bike):"]
        for name, v, what in (("lower", self.lower, self.lower_label),
                              ("upper", self.upper, self.upper_label)):
            lines.append(f"  {name:<6} {show(v):>12}  {what}")
        if self.grid is not None and self.grid != self.lower:
            lines.append(f"  {'grid':<6} {show(self.grid):>12}  {_LABEL_GRID}")
        lines.append(f"  gap    {show(self.gap):>12}")
        lines.append(f"  {self.method}")
        return "\n".join(lines)


def _check_beta_max(beta_max) -> float:
    if isinstance(beta_max, bool) or not isinstance(beta_max, (int, float)) or \
            not math.isfinite(beta_max) or beta_max <= 0:
        raise ValueError(f"beta_max [-] must be positive and finite, got {beta_max!r}")
    return float(beta_max)


def _one_parameter(lft, params, box, check, cap, evaluated=0) -> RobustStability:
    """The margin of one parameter from its exact stability interval."""
    (name,) = lft.names
    names, nom, up, down = _extents(params, box)
    c, h = lft.centre[0], lft.half[0]
    ends = _exact_ends(lft)
    sides = {}
    for side, (dc, kind, omega, inside, outside) in ends.items():
        ext = (up if side > 0 else down)[0]
        if ext > 0:
            sides[side] = abs(c + h * dc - nom[0]) / ext
    if not sides:
        return RobustStability(
            (name,), box, cap, None, None, True, _LABEL_EXACT, _LABEL_UPPER,
            f"one parameter: no stability boundary of {name} in the box's directions within "
            f"{_WINDOW:g} max(|nominal|, high - low) of the nominal value; lower is the "
            f"searched limit beta_max (or the accepted range)", None, (), evaluated, cap)
    side = min(sides, key=sides.get)
    dc, kind, omega, inside, outside = ends[side]
    beta = float(sides[side])
    pc = c + h * dc
    how = {"real": "a real pole through 0", "complex": f"a pole pair through +-j {omega:.6g} "
           f"rad/s", "touch": f"a pole pair touching the axis at +-j {omega or 0.0:.6g} rad/s",
           "singular": "the mass vanishing"}[kind]
    witness, upper, note = None, None, ""
    dw = outside if outside is not None else dc if kind == "touch" else None
    if dw is not None:
        pw = float(c + h * dw)
        try:
            bike = params.replace(**{name: pw})
        except ValueError:
            note = f"; the bike beyond it ({name} = {pw:g} {_unit(name)}) is no accepted value"
        else:
            if not check(bike):
                witness, upper = bike, _gauge([pw], nom, up, down)
            elif kind != "touch":
                raise RuntimeError(f"the bike just beyond the crossing of {name} re-evaluates as "
                                   f"stable (internal inconsistency)")
            else:
                note = "; the touching point rounds to stable through close_loop"
    method = (f"one parameter: exact stability interval, boundary at {name} = {pc:.9g} "
              f"{_unit(name)} ({how}){note}")
    return RobustStability((name,), box, beta, upper, witness, True, _LABEL_EXACT,
                           _LABEL_UPPER, method, None, (), evaluated, cap)


def robust_stability(params: MotorcycleParameters, controller, box: Mapping | Uncertainty, *,
                     samples: int = 256, seed=0, beta_max: float = 4.0, grid_points: int = 32,
                     max_intervals: int = 100, coupling: str = "paper") -> RobustStability:
    """The stability margin of a box of uncertain parameters, bounded from both sides.

    Parameters
    ----------
    params : MotorcycleParameters
        The nominal bike (inside the box).
    controller : control.StateSpace or control.TransferFunction
        A continuous linear controller, as for
        :func:`~motocontrol.control.close_loop`.
    box : Uncertainty or mapping of str to (float, float)
        A :class:`~motocontrol.study.Uncertainty` (its box about
        ``params``, :meth:`~motocontrol.study.Uncertainty.box`) or
        ``{name: (low, high)}``, absolute values [each parameter's unit];
        stiffnesses, dampings and masses (they must enter the model
        affinely, :func:`parametric_lft`).
    samples : int
        Sobol points in the box besides its corners (rounded up to a power
        of two; 0 for the corners alone).
    seed : int or numpy.random.Generator, optional
        Seed of the sampling (the scrambled Sobol points, the corners beyond
        12 parameters).
    beta_max : float
        The largest ``beta`` [-] searched (the box is grown by doubling from
        1 while every sample is stable).
    grid_points : int
        Points of the logarithmic part of the frequency grid of the mu bound
        (the grid adds 0 and seven points around each pole of the loop).
    max_intervals : int
        The most D-G certificates the frequency axis may take.
    coupling : {"paper", "absolute"}
        The model's Eq 10 form.

    Returns
    -------
    RobustStability
        ``lower`` (proven when ``guaranteed``), ``upper`` with its
        ``witness``, the labels and the gap.

    Raises
    ------
    TypeError
        For a bad type of an argument.
    ValueError
        For a bad box or option, a parameter that enters nonlinearly, or a
        nominal loop that is not asymptotically stable.
    ImportError
        With several parameters, if cvxpy (with CLARABEL) is missing:
        ``pip install "motocontrol[robust]"``.
    RuntimeError
        If the bounds contradict each other or a sampled unstable bike
        re-evaluates as stable (an internal inconsistency).

    See Also
    --------
    stability_interval : the exact interval of one parameter.
    parametric_lft : the LFT both bounds rest on.
    motocontrol.control.close_loop : the loop of one bike.

    Notes
    -----
    **Scaling.** ``beta`` scales the box about the nominal bike, ``p =
    p_nom + beta (edge - p_nom)``: ``beta = 0`` is the nominal bike, 1 the
    box given; a box not centred on the nominal bike scales unevenly. A
    bike is stable when every pole of its loop has a real part below
    :func:`~motocontrol.stability.boundary_tolerance` of its state matrix
    (a marginal pole is not stable).

    **Upper bound.** Every corner of the box (4096 random ones beyond 12
    parameters) and ``samples`` scrambled Sobol points are evaluated at
    ``beta = 1``, 2, 4 ... up to ``beta_max`` (and the accepted parameter
    ranges) until one is unstable, through the LFT closed at the bike's
    values (the loop's state matrix, exact). The unstable directions are
    bisected along the ray from the nominal bike (12 steps each, the eight
    nearest to 1e-7 relative), and the nearest boundary bike, re-evaluated
    through :func:`~motocontrol.control.close_loop`, is the witness:
    ``upper`` is sampled, an upper bound on the margin.

    **Lower bound, one parameter.** The exact interval of
    :func:`stability_interval`: ``lower`` is the closed-form margin.

    **Lower bound, several parameters.** The box symmetric about the
    nominal bike that contains the given one (half-width ``max(high -
    p_nom, p_nom - low)``; the same box when it is centred) is the LFT's
    unit box; every bike of the box scaled by ``beta`` is stable when
    ``M11`` is stable and ``det(I - M11(j w) Delta) != 0`` for every ``w``
    in [0, inf] and every real ``|delta_i| <= beta``, i.e. ``mu(M11(j w)) <
    1/beta``. The mixed-mu upper bound with D-G scalings (Fan, Tits and
    Doyle 1991) in the LMI form of Young, Newlin and Doyle (1995): ``D =
    D^H > 0``, ``G = G^H``, block diagonal in the structure of ``Delta``, with ``M^H D M + j
    (G M - M^H G) - gamma^2 D < 0`` proves ``mu(M) < gamma``; cvxpy solves
    it with CLARABEL (trace of D fixed, the largest eigenvalue minimized)
    and every solution is checked in numpy (eigenvalues below -1e-9 of the
    terms' size), the solver's status never trusted alone. On the grid (0,
    ``grid_points`` log-spaced frequencies over the poles, seven points
    about each pole) the largest bound gives ``grid = 1/max mu``: a sampled
    value, not a proof between the grid points. The proof: one fixed (D,
    G) makes the inequality a frequency-domain inequality of the state
    space ``M11(s)``, singular exactly at the imaginary-axis eigenvalues of
    a Hamiltonian pencil (KYP); between them its sign is constant, checked
    at each eigenvalue and between them. Starting at ``w = 0`` each
    certificate is followed up to where it fails, a new one is solved
    there (raising the level to the mu bound there if the grid missed a
    peak), and the walk ends when a certificate holds to ``w = inf``
    (which proves well-posedness with a mass, ``det(I - D11 Delta) != 0``).
    The level reached, ``1/gamma``, is the guaranteed ``lower`` (up to
    ``beta_max``); it is at most ``grid`` and about 0.1 % below it
    unless a peak lies between grid points. If the walk fails (more than
    ``max_intervals`` certificates, or a sign change the Hamiltonian test
    missed), ``lower`` is the grid value and ``guaranteed`` is False, with
    the reason in ``method``.

    M. K. H. Fan, A. L. Tits and J. C. Doyle, "Robustness in the presence
    of mixed parametric uncertainty and unmodeled dynamics", IEEE TAC 36
    (1991) 25-38; P. M. Young, M. P. Newlin and J. C. Doyle, "Computing
    bounds for the mixed mu problem", Int. J. Robust Nonlinear Control 5
    (1995) 573-590 (the LMI form); the frequency sweep without gridding:
    T. Sideris, "Elimination of frequency search from robustness tests",
    IEEE TAC 37 (1992), and G. Ferreres and J.-M. Biannic, "A mu analysis
    technique without frequency gridding", ACC 1998; the Hamiltonian test
    of a frequency-domain inequality: S. Boyd, V. Balakrishnan and P.
    Kabamba, "A bisection method for computing the H-infinity norm",
    Math. Control Signals Systems 2 (1989) 207-219.

    Examples
    --------
    >>> import control
    >>> import motocontrol as mc
    >>> from motocontrol import study
    >>> par = mc.MotorcycleParameters.paper()
    >>> K = control.ss([], [], [], [[0.7 * par.c_r, 0.0], [0.0, par.c_f]],
    ...                inputs=["defl_r_dot", "defl_f_dot"], outputs=["u_r", "u_f"])
    >>> r = study.robust_stability(par, K, {"c_r": (375.0, 1125.0)})
    >>> round(r.lower, 6), round(r.upper, 6), r.guaranteed
    (0.6, 0.6, True)
    """
    params = _check_params(params)
    box = _check_box(params, box)
    beta_max = _check_beta_max(beta_max)
    samples = count("samples", samples, 0)
    grid_points = count("grid_points", grid_points, 2)
    max_intervals = count("max_intervals", max_intervals, 1)
    lft = parametric_lft(params, controller, box, coupling=coupling)
    K = _linear_controller(controller)
    check = _bike_is_stable(K, coupling)
    if not hurwitz(lft.state_matrix(lft.delta_of({})))[0]:
        raise ValueError(f"the nominal loop of controller {K.name!r} is not asymptotically "
                         f"stable: the box has no stability margin")
    cap = min(beta_max, 0.999 * _domain(params, box))
    if len(box) == 1:
        return _one_parameter(lft, params, box, check, cap)
    import_cvxpy()  # before the sampling: fail early without the optional dependency
    upper, witness, evaluated, crossing = _sampled_upper(lft, params, box, samples, seed, cap,
                                                         check)
    names, nom, up, down = _extents(params, box)
    half = np.maximum(up, down)
    sym = lft.for_box({n: (v - s, v + s) for n, v, s in zip(names, nom, half)})
    grid = frequency_grid(sym.uncertainty_channel()[0], grid_points)
    if crossing is not None:  # where the witness's pole crosses: the peak of its direction
        grid = np.unique(np.append(grid, crossing))
    ch = _mu_channel(sym, grid)
    # the margin is capped at beta_max: mu bounds below 1 / cap are not bisected
    gamma_grid, peak = grid_mu(ch, grid, crossing, 1.0 / cap) if ch.r else (0.0, None)
    beta_grid = min(cap, 1.0 / gamma_grid) if gamma_grid > 0 else cap
    at = (f"peak at {peak:.6g} rad/s" if peak is not None
          else f"every grid bound below 1/beta_max = {1.0 / cap:.6g}")
    level = max(gamma_grid * (1 + LEVEL_ROOM), 1.0 / cap) if peak is not None else 1.0 / cap
    gamma, switches, why = certify(ch, level, max_intervals) if ch.r else (level, (), None)
    symmetric = bool(np.all(up == down))
    where = "" if symmetric else (" (for the box symmetric about the nominal bike that contains "
                                  "the given one)")
    if why is None:
        lower = min(cap, 1.0 / gamma)
        if upper is not None and lower > upper * (1 + 1e-9):
            raise RuntimeError(f"the certified lower bound {lower:.9g} exceeds the sampled "
                               f"upper bound {upper:.9g} (internal inconsistency)")
        method = (f"{len(names)} parameters: mixed-mu D-G certificates on the whole frequency "
                  f"axis{where}, {len(switches) + 1} certificate(s); grid bound "
                  f"{beta_grid:.7g} ({at}); {evaluated} bikes sampled")
        guaranteed, label = True, _LABEL_CERT
    else:
        lower, guaranteed, label = beta_grid, False, _LABEL_GRID
        method = (f"{len(names)} parameters: no proof of the lower bound ({why}); lower is the "
                  f"grid's mu bound{where} ({at}); {evaluated} bikes sampled")
    if upper is None:
        method += f"; no unstable bike up to beta = {cap:.6g}"
    return RobustStability(tuple(names), box, float(lower), upper, witness, guaranteed, label,
                           _LABEL_UPPER, method, float(beta_grid), switches, evaluated, cap)
