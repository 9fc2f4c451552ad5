"""The 10-DOF motorcycle ride model: M, C, K from the energy terms, and its state space.

The model is the paper's Eq 14, ``M q'' + C q' + K q = Q``, with the
generalized coordinates of Eq 15 (:data:`COORDINATES`)::

    q = [phi_wr, phi_tr, z_wr, z_tr, phi_wf, phi_tf, z_wf, z_tf, z, mu]

``w`` = wheel disc, ``t`` = tire rigid ring, ``r``/``f`` = rear/front, ``z``
= sprung-mass bounce [m] (positive up), ``mu`` = pitch [rad] (positive
nose-up; the front suspension at ``+(p - b)`` from the centre of gravity, the
rear at ``-b``). M, C and K are assembled one energy term at a time
(:func:`energy_elements`); speed enters through the excitations only. The
suspension coupling of Eq 10 is ``coupling="paper"`` (as printed, which
reproduces Table 1) or ``"absolute"`` (as Fig 1 draws). Ground and run-out
enter through the tread spring and damper, realized exactly by a state
shift; with tread damping the ring accelerations and tire forces respond to
the input rate directly, and ``state_space(road_input="velocity")`` takes the
road rates so that every output is proper. The documentation's model page
derives each of these.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from types import SimpleNamespace
from typing import Sequence

import control
import numpy as np
import scipy.linalg

from ._validate import check_names
from .parameters import MotorcycleParameters
from .signals import (BIODYNAMIC_OUTPUTS, COORDINATES, FORCE_INPUTS, GROUND_INPUTS,
                      GROUND_RATE_INPUTS, RIDER_COORDINATES, SADDLE_FORCE, SIGNALS)

__all__ = [
    "COUPLINGS",
    "OUTPUT_FIELDS",
    "RIDERS",
    "ROAD_INPUT_FORMS",
    "EnergyElement",
    "OutputMap",
    "MotorcycleModel",
    "build_model",
    "check_model",
    "energy_elements",
    "output_map",
    "suspension_coefficients",
]

#: Accepted values of ``coupling``.
COUPLINGS = ("paper", "absolute")
#: Accepted values of ``road_input`` (:meth:`MotorcycleModel.state_space`).
ROAD_INPUT_FORMS = ("position", "velocity")
_IDX = {name: i for i, name in enumerate(COORDINATES)}

#: Accepted values of ``rider`` (:func:`build_model`).
RIDERS = ("rigid", "none", "biodynamic")
#: Parameters :func:`output_map` reads (a batch passes arrays of them).
OUTPUT_FIELDS = ("x_saddle", "b", "p", "k_tvr", "k_tvf", "c_tvr", "c_tvf", "x_handlebar",
                  "z_handlebar", "x_footrest")

# Relative accuracy [-] to which the slowest eigenvalue of the model must be
# resolved in double precision (MotorcycleModel._check_resolvable).
_RESOLUTION = 1e-4

# Relative size [-] below which a static output gain Cq T + Dw of the velocity
# realization is rounding of an exact zero (a translation-invariant output:
# deflections and tire forces, whose terms cancel for the rigid static motion).
_STATIC_RTOL = 1e-9


def _outlier(values: np.ndarray) -> int:
    """Index (0 or -1) of the end of ascending ``values`` farther from their median.

    Tells whether the fastest or the slowest mode makes the spread too wide
    (a non-positive slowest value is measured by its magnitude).
    """
    med = float(np.median(values))
    hi = values[-1] / med
    lo = med / max(abs(values[0]), np.finfo(float).tiny)
    return -1 if hi >= lo else 0


@dataclass(frozen=True)
class EnergyElement:
    """One term of the paper's kinetic, potential or dissipation energy.

    ``kind="inertia"``: ``T = 1/2 value (a . q')^2``;
    ``kind="spring"``: ``V = 1/2 value (a . q - g . w)^2``;
    ``kind="damper"``: ``F = 1/2 value (a . q' - g . w')^2``,
    with ``w`` the ground inputs :data:`GROUND_INPUTS`.

    Attributes
    ----------
    name : str
        What the element is.
    equation : int
        The paper's equation number holding the term.
    kind : str
        ``"inertia"``, ``"spring"`` or ``"damper"``.
    value : float
        Mass [kg], inertia [kg m^2], stiffness or damping in the units of
        the parameter ``parameter``.
    parameter : str
        Name of the :class:`~motocontrol.MotorcycleParameters` field.
    a : numpy.ndarray
        Coefficients over :data:`COORDINATES` (shape (10,)).
    g : numpy.ndarray
        Coefficients over :data:`GROUND_INPUTS` (shape (4,)).
    """

    name: str
    equation: int
    kind: str
    value: float
    parameter: str
    a: np.ndarray
    g: np.ndarray


def _vec(**coeffs) -> np.ndarray:
    """Coefficients over :data:`COORDINATES`, shape ``(..., 10)``.

    A coefficient may be an array (one value per parameter set of a batch):
    the leading shape is the broadcast shape of the coefficients, ``()`` for
    scalars.
    """
    return _coefficients(COORDINATES, coeffs)


def _gvec(**coeffs) -> np.ndarray:
    """Coefficients over :data:`GROUND_INPUTS`, shape ``(..., 4)`` (as :func:`_vec`)."""
    return _coefficients(GROUND_INPUTS, coeffs)


def _coefficients(names, coeffs) -> np.ndarray:
    shapes = {np.shape(c) for c in coeffs.values()}
    shape = () if shapes == {()} else np.broadcast_shapes(*shapes)  # () for one parameter set
    v = np.zeros(shape + (len(names),))
    for name, c in coeffs.items():
        v[..., names.index(name)] = c
    return v


def suspension_coefficients(params: MotorcycleParameters, coupling: str) -> dict[str, np.ndarray]:
    """Coefficients over :data:`COORDINATES` of each suspension's deflection (Eq 10).

    The deflection is positive in extension (sprung mass and wheel apart):
    ``z - b mu - Z_Wr [- Z_Tr]`` (rear), ``z + (p - b) mu - Z_Wf [- Z_Tf]``
    (front); the bracketed ring term is present for ``coupling="paper"``.

    Parameters
    ----------
    params : MotorcycleParameters
        The motorcycle (``b``, ``p`` [m]).
    coupling : {"paper", "absolute"}
        The Eq 10 form (see :func:`build_model`).

    Returns
    -------
    dict of str to numpy.ndarray
        ``{"r": a_r, "f": a_f}``: the deflection of each suspension is
        ``a . q`` [m] for the coordinates ``q`` in :data:`COORDINATES` order.
    """
    _check_coupling(coupling)
    ring = 1.0 if coupling == "paper" else 0.0
    b, p = params.b, params.p
    return {
        "r": _vec(z=1.0, mu=-b, z_wr=-1.0, z_tr=-ring),
        "f": _vec(z=1.0, mu=p - b, z_wf=-1.0, z_tf=-ring),
    }


def energy_elements(params: MotorcycleParameters, coupling: str = "paper") -> list[EnergyElement]:
    """Every inertia, spring and damper term of Eqs 3-13, one element each.

    Parameters
    ----------
    params : MotorcycleParameters
        The motorcycle (masses [kg], inertias [kg m^2], stiffnesses and
        dampings, radii [m]).
    coupling : {"paper", "absolute"}
        Form of the suspension terms of Eqs 10 and 13 (see module notes).

    Returns
    -------
    list of EnergyElement
        Kinetic terms first (Eqs 3-7), then the tire springs and dampers
        (Eqs 8-9, 11-12) and the suspension (Eqs 10, 13).
    """
    P = params
    nog = np.zeros(len(GROUND_INPUTS))
    el: list[EnergyElement] = []

    def add(name, eq, kind, par, a, g=nog, scale=1.0):
        el.append(EnergyElement(name, eq, kind, getattr(P, par) * scale, par, a, g))

    # Kinetic energy, Eqs 3-7. The spin Omega_0 drops out of Lagrange's
    # equations (Omega_0 constant), leaving I phi'^2 for every spin term.
    for s, side, eq_t, eq_w in (("r", "rear", 3, 5), ("f", "front", 4, 6)):
        R = getattr(P, f"R_{s}")
        add(f"{side} tire ring spin", eq_t, "inertia", f"I_t{s}", _vec(**{f"phi_t{s}": 1.0}))
        add(f"{side} tire ring vertical", eq_t, "inertia", f"m_t{s}", _vec(**{f"z_t{s}": 1.0}))
        add(f"{side} tire ring rolling (m_T (phi_T' R)^2)", eq_t, "inertia", f"m_t{s}",
            _vec(**{f"phi_t{s}": R}))
        add(f"{side} wheel disc spin", eq_w, "inertia", f"I_w{s}", _vec(**{f"phi_w{s}": 1.0}))
        add(f"{side} wheel disc vertical", eq_w, "inertia", f"m_w{s}", _vec(**{f"z_w{s}": 1.0}))
    add("sprung mass pitch", 7, "inertia", "I", _vec(mu=1.0))
    add("sprung mass bounce", 7, "inertia", "m", _vec(z=1.0))

    # Potential energy, Eqs 8-9 (tire-wheel), and dissipation, Eqs 11-12.
    for s, side, eq_v, eq_f in (("r", "rear", 8, 11), ("f", "front", 9, 12)):
        R = getattr(P, f"R_{s}")
        tread_a = _vec(**{f"z_t{s}": 1.0})
        tread_g = _gvec(**{f"zg_{s}": 1.0, f"e_{s}": 1.0})
        vert = _vec(**{f"z_w{s}": 1.0, f"z_t{s}": -1.0})
        longi = _vec(**{f"phi_t{s}": R})
        tors = _vec(**{f"phi_w{s}": 1.0, f"phi_t{s}": -1.0})
        for kind, eq, pre in (("spring", eq_v, "k"), ("damper", eq_f, "c")):
            add(f"{side} tire tread (ring to road, with run-out)", eq, kind, f"{pre}_tv{s}",
                tread_a, tread_g)
            add(f"{side} tire vertical (disc to ring)", eq, kind, f"{pre}_v{s}", vert)
            add(f"{side} tire longitudinal", eq, kind, f"{pre}_l{s}", longi)
            add(f"{side} tire torsional (disc to ring)", eq, kind, f"{pre}_theta_{s}", tors)

    # Suspension, Eq 10 (springs) and Eq 13 (dampers).
    susp = suspension_coefficients(P, coupling)
    for s, side in (("r", "rear"), ("f", "front")):
        add(f"{side} suspension", 10, "spring", f"k_{s}", susp[s])
        add(f"{side} suspension", 13, "damper", f"c_{s}", susp[s])
    return el


@dataclass(frozen=True)
class OutputMap:
    """Outputs in second-order form.

    Each output is ``y = Cq q + Cv q' + Ca q'' + Dw w + Dwd w' + Df f`` with
    ``w`` the ground inputs and ``f`` the force inputs. All arrays have one
    row per name.
    """

    names: tuple[str, ...]
    units: tuple[str, ...]
    descriptions: tuple[str, ...]
    Cq: np.ndarray
    Cv: np.ndarray
    Ca: np.ndarray
    Dw: np.ndarray
    Dwd: np.ndarray
    Df: np.ndarray


def output_map(params, susp: dict[str, np.ndarray],
               names: Sequence[str] | None = None) -> OutputMap:
    """Every named output in second-order form (:class:`OutputMap`).

    Parameters
    ----------
    params : MotorcycleParameters or object
        The motorcycle (``x_saddle``, ``b``, ``p`` [m], ``k_tv*`` [N/m],
        ``c_tv*`` [N s/m]); an object whose attributes are arrays (one value
        per parameter set of a batch) gives arrays with that leading shape.
    susp : dict of str to numpy.ndarray
        The suspension deflection coefficients
        (:func:`suspension_coefficients` of the same parameters).
    names : sequence of str, optional
        Only these outputs, in this order (default: every output).

    Returns
    -------
    OutputMap
        Arrays of shape ``(..., n_outputs, 10)`` (coordinates) and
        ``(..., n_outputs, 4)`` (ground inputs), leading shape ``()`` for
        one parameter set.
    """
    P = params
    shape = np.broadcast_shapes(*(np.shape(getattr(P, f)) for f in OUTPUT_FIELDS))
    n, ng, nf = len(COORDINATES), len(GROUND_INPUTS), len(FORCE_INPUTS)
    rows = []  # (name, Cq, Cv, Ca, Dw, Dwd); units and descriptions from SIGNALS
    Z = np.zeros(n)
    Zg = np.zeros(ng)
    for c in COORDINATES:
        rows.append((c, _vec(**{c: 1.0}), Z, Z, Zg, Zg))
    for c in COORDINATES:
        rows.append((f"{c}_dot", Z, _vec(**{c: 1.0}), Z, Zg, Zg))
    for c in COORDINATES:
        rows.append((f"{c}_ddot", Z, Z, _vec(**{c: 1.0}), Zg, Zg))
    for name, x in (("z_saddle", P.x_saddle), ("z_susp_r", -P.b), ("z_susp_f", P.p - P.b)):
        a = _vec(z=1.0, mu=x)
        rows.append((name, a, Z, Z, Zg, Zg))
        rows.append((f"{name}_dot", Z, a, Z, Zg, Zg))
        rows.append((f"{name}_ddot", Z, Z, a, Zg, Zg))
    for s in ("r", "f"):
        a = susp[s]
        rows.append((f"defl_{s}", a, Z, Z, Zg, Zg))
        rows.append((f"defl_{s}_dot", Z, a, Z, Zg, Zg))
    for s in ("r", "f"):
        k = np.asarray(getattr(P, f"k_tv{s}"), float)[..., None]
        c = np.asarray(getattr(P, f"c_tv{s}"), float)[..., None]
        a = _vec(**{f"z_t{s}": 1.0})
        g = _gvec(**{f"zg_{s}": 1.0, f"e_{s}": 1.0})
        rows.append((f"F_tire_{s}", -k * a, -c * a, Z, k * g, c * g))
    # Frame points (rigid-body kinematics of the sprung mass, mu positive nose-up): a
    # point at x forward of and h above the CG moves z + x mu up and -h mu forward.
    for name, a in (("z_seat_ddot", _vec(z=1.0, mu=P.x_saddle)),
                    ("z_handlebar_ddot", _vec(z=1.0, mu=P.x_handlebar)),
                    ("x_handlebar_ddot", _vec(mu=-np.asarray(P.z_handlebar, float))),
                    ("z_footrest_ddot", _vec(z=1.0, mu=P.x_footrest))):
        rows.append((name, Z, Z, a, Zg, Zg))
    if names is not None:
        by_name = {r[0]: r for r in rows}
        rows = [by_name[nm] for nm in names]
    names = tuple(r[0] for r in rows)

    def stack(j, width):
        # most entries are the shared zero rows Z, Zg: write only the others
        out = np.zeros(shape + (len(rows), width))
        for i, r in enumerate(rows):
            if r[j] is not Z and r[j] is not Zg:
                out[..., i, :] = r[j]
        return out

    return OutputMap(
        names=names, units=tuple(SIGNALS[nm].unit for nm in names),
        descriptions=tuple(SIGNALS[nm].description for nm in names),
        Cq=stack(1, n), Cv=stack(2, n), Ca=stack(3, n), Dw=stack(4, ng), Dwd=stack(5, ng),
        Df=np.zeros(shape + (len(names), nf)),
    )


class MotorcycleModel:
    """The linear 10-DOF model ``M q'' + C q' + K q = K_w w + C_w w' + B_f f``.

    Build with :func:`build_model`.

    Attributes
    ----------
    params : MotorcycleParameters
        The parameter set the model was built from.
    coupling : str
        ``"paper"`` or ``"absolute"`` (Eq 10 form).
    M, C, K : numpy.ndarray
        Mass, damping and stiffness matrices (10 x 10, Eq 15 order).
    K_w, C_w : numpy.ndarray
        Ground-input stiffness and damping (10 x 4, columns
        :data:`GROUND_INPUTS`); the paper's K' and C' (Eqs 17-18) with a run-out
        column per tire added.
    B_f : numpy.ndarray
        Force-input map (10 x 6, columns :data:`FORCE_INPUTS`).
    elements : list of EnergyElement
        The energy terms M, C, K were assembled from.
    outputs : OutputMap
        Every named output in second-order form.

    Notes
    -----
    State vector of :meth:`state_space` (20 states)::

        x = [phi_wr, phi_tr, z_wr, z_tr, phi_wf, phi_tf, z_wf, z_tf, z, mu,
             phi_wr_dot, ..., mu_dot]

    where the rate states of ``z_tr``, ``z_tf`` are shifted by
    ``-(c_tv/m_T)(zg + e)`` when the tread damping is nonzero (module notes).
    """

    def __init__(self, params: MotorcycleParameters, coupling: str = "paper",
                 rider: str = "rigid", body=None):
        if not isinstance(params, MotorcycleParameters):
            raise TypeError(
                f"params must be a MotorcycleParameters, got {type(params).__name__}")
        _check_coupling(coupling)
        _check_rider(rider)
        if body is not None and rider != "biodynamic":
            raise ValueError(f"body (a BiodynamicRider) is for rider='biodynamic' only, got "
                             f"rider={rider!r}")
        if rider == "biodynamic":
            from .rider import BiodynamicRider

            body = BiodynamicRider.boileau_rakheja_1998() if body is None else body
            if not isinstance(body, BiodynamicRider):
                raise TypeError(f"body must be a BiodynamicRider, got {type(body).__name__}")
        self.params = params
        self.coupling = coupling
        self.rider = rider
        self.body = body
        susp = suspension_coefficients(params, coupling)
        self._susp = susp  # over the ten motorcycle coordinates (output_map)
        elements = energy_elements(params, coupling)
        if rider == "rigid":
            self.coordinates, self.force_inputs = COORDINATES, FORCE_INPUTS
        else:
            params.check_rider()
            elements, self.coordinates, self.force_inputs, susp = _rider_elements(
                params, elements, susp, rider, body)
        self.inputs = GROUND_INPUTS + self.force_inputs
        self._idx = {name: i for i, name in enumerate(self.coordinates)}
        self.elements = elements
        n, ng = len(self.coordinates), len(GROUND_INPUTS)
        M, C, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        K_w, C_w = np.zeros((n, ng)), np.zeros((n, ng))
        for e in self.elements:
            if e.kind == "inertia":
                M += e.value * np.outer(e.a, e.a)
            elif e.kind == "spring":
                K += e.value * np.outer(e.a, e.a)
                K_w += e.value * np.outer(e.a, e.g)
            else:
                C += e.value * np.outer(e.a, e.a)
                C_w += e.value * np.outer(e.a, e.g)
        # Generalized forces of the force inputs (virtual work).
        fi = self.force_inputs
        B_f = np.zeros((n, len(fi)))
        for s in ("r", "f"):
            B_f[self._idx[f"z_t{s}"], fi.index(f"F_t{s}")] = 1.0  # Eqs 20, 24, 27
            B_f[self._idx[f"phi_t{s}"], fi.index(f"T_t{s}")] = 1.0  # Eq 20
            B_f[:, fi.index(f"u_{s}")] = susp[s]  # along the suspension, Eq 10
        if rider == "none":  # the saddle force, up on the rider, down on the bike at x_saddle
            B_f[:, fi.index(SADDLE_FORCE)] = -_vec(z=1.0, mu=params.x_saddle)
        self._check_finite(M, C, K, K_w, C_w)
        if rider != "rigid":
            _check_sprung_inertia(params, M, self._idx, rider, body)
        for arr in (M, C, K, K_w, C_w, B_f):
            arr.setflags(write=False)  # the model is immutable (cached decompositions)
        self.M, self.C, self.K = M, C, K
        self.K_w, self.C_w, self.B_f = K_w, C_w, B_f
        self._check_resolvable()
        self.outputs = self._output_map()

    def _check_finite(self, *matrices: np.ndarray) -> None:
        """Refuse matrices that overflowed, naming the energy term and its parameter.

        The parameter bounds of :data:`~motocontrol.PARAMETER_INFO` keep every
        term finite; this is the safety net behind them (e.g. a term
        ``m_T R^2`` that overflows).
        """
        if all(np.all(np.isfinite(a)) for a in matrices):
            return
        for e in self.elements:
            term = e.value * np.outer(e.a, np.concatenate([e.a, e.g]))
            if not np.all(np.isfinite(term)):
                value, unit, description = self._parameter(e.parameter)
                raise ValueError(
                    f"the {e.name} term (Eq {e.equation}) of the model overflows: parameter "
                    f"{e.parameter!r} ({description}) [{unit}] = "
                    f"{value:g} with the geometry of the term gives "
                    f"a non-finite matrix entry")
        raise ValueError("the model matrices came out non-finite (overflow in their sums); "
                         "the parameter set spans too many orders of magnitude")

    def _check_resolvable(self) -> None:
        """Reject a parameter set whose modes double precision cannot resolve.

        Every eigen-solver on M, C, K (the modal table, the modal FRF, the
        state matrix) makes round-off errors of about ``eps`` times the
        largest eigenvalue. When masses, inertias, stiffnesses or dampings
        span too many orders of magnitude (say a sprung mass of 1e-30 kg on
        a 24 000 N/m spring, a 1e17 rad/s mode), the slow modes drown in that
        round-off: ``K phi = w^2 M phi`` returns a negative ``w^2`` and the
        state matrix of this passive system returns unstable eigenvalues.
        Such a set is refused here, naming the spring or damper and the
        inertia behind the outlying rate, instead of giving wrong modes or
        NaNs later. The limit: the slowest eigenvalue (``w^2`` of the
        undamped problem, ``|lambda|`` of the state matrix) must be at least
        ``eps/1e-4`` of the fastest, i.e. resolved to about 1e-4 relative.
        """
        limit = _RESOLUTION / np.finfo(float).eps
        M, C, K = self.M, self.C, self.K
        w2 = scipy.linalg.eigh(K, M, eigvals_only=True)
        if not (w2[0] > 0 and w2[-1] <= limit * w2[0]):
            fast = _outlier(w2) == -1
            slow = (f"the slowest comes out at w^2 = {w2[0]:.3g} (rad/s)^2, unresolved"
                    if w2[0] <= 0 else f"the slowest {np.sqrt(w2[0]) / (2 * np.pi):.3g} Hz")
            raise ValueError(
                f"the parameter set gives a numerically degenerate model: its undamped "
                f"natural frequencies span more than double precision resolves (the fastest "
                f"{np.sqrt(w2[-1]) / (2 * np.pi):.3g} Hz, {slow}; the ratio of squared "
                f"frequencies must stay below {limit:.2g}). {self._culprit(fast, ('spring',))}")
        n = len(self.coordinates)
        Minv = np.diag(1.0 / np.diag(M)) if _is_diagonal(M) else np.linalg.inv(M)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
        mag = np.sort(np.abs(np.linalg.eigvals(A)))
        if not (mag[0] > 0 and mag[-1] <= limit * mag[0]):
            raise ValueError(
                f"the parameter set gives a numerically degenerate model: the eigenvalues of "
                f"its state matrix span more than double precision resolves (|lambda| from "
                f"{mag[0]:.3g} to {mag[-1]:.3g} 1/s; the ratio must stay below {limit:.2g}). "
                f"{self._culprit(True, ('spring', 'damper'))}")

    def _culprit(self, fastest: bool, kinds: tuple[str, ...]) -> str:
        """Name the spring or damper with the fastest (or slowest) rate and its inertia.

        A spring k on the coordinate combination ``a`` has the rate
        ``sqrt(k a^T M^-1 a)`` [rad/s], a damper c the rate ``c a^T M^-1 a``
        [1/s]; the coordinate of ``a`` with the largest ``a_i^2/M_ii`` is
        the inertia it mostly acts on.
        """
        Minv = np.linalg.inv(self.M)
        best = None
        for e in self.elements:
            if e.kind not in kinds or e.value == 0:
                continue
            g = float(e.a @ Minv @ e.a)
            rate = np.sqrt(e.value * g) if e.kind == "spring" else e.value * g
            if best is None or (rate > best[0] if fastest else rate < best[0]):
                best = (rate, e)
        rate, e = best
        i = int(np.argmax(e.a**2 / np.diag(self.M)))
        inertias = []
        for el in self.elements:
            if el.kind == "inertia" and el.a[i] != 0 and el.parameter not in inertias:
                inertias.append(el.parameter)

        def show(name):
            value, unit, _ = self._parameter(name)
            return f"{name} = {value:g} {unit}"

        info = SimpleNamespace(description=self._parameter(e.parameter)[2])
        acting = (f" acting on coordinate '{self.coordinates[i]}' of inertia "
                  f"{', '.join(show(n) for n in inertias)}" if fastest else "")
        return (f"The {'fastest' if fastest else 'slowest'} rate, about {rate:.3g} "
                f"{'rad/s' if e.kind == 'spring' else '1/s'}, comes from the {e.kind} "
                f"{show(e.parameter)} ({info.description}){acting}; check these for a value "
                f"off by orders of magnitude")

    def _parameter(self, name: str):
        """``(value, unit, description)`` of a parameter an energy element names.

        A :class:`MotorcycleParameters` field, or ``"<segment>:<field>"`` of
        the biodynamic rider (:attr:`body`).
        """
        from .parameters import PARAMETER_INFO

        if name in PARAMETER_INFO:
            info = PARAMETER_INFO[name]
            return getattr(self.params, name), info.unit, info.description
        seg, field = name.split(":")
        k = self.body.names.index(seg)
        unit = {"masses": "kg", "stiffness": "N/m", "damping": "N s/m"}[field]
        return (getattr(self.body, field)[k], unit,
                f"biodynamic rider {self.body.descriptions[k]}, {field}")

    # ----------------------------------------------------------------- outputs
    def _output_map(self) -> OutputMap:
        base = output_map(self.params, self._susp)
        if self.rider == "rigid":
            return base
        return _rider_output_map(self, base)

    @property
    def output_names(self) -> tuple[str, ...]:
        """Every output name, in order."""
        return self.outputs.names

    @property
    def state_names(self) -> tuple[str, ...]:
        """The 20 state names: coordinates, then rates with suffix ``_dot``."""
        return self.coordinates + tuple(f"{c}_dot" for c in self.coordinates)

    def _second_order(self):
        """Outputs as ``y = Yq q + Yv q' + Yw w + Ywd w' + Yf f`` (q'' eliminated)."""
        o = self.outputs
        Minv = np.diag(1.0 / np.diag(self.M)) if _is_diagonal(self.M) else np.linalg.inv(self.M)
        Yq = o.Cq - o.Ca @ Minv @ self.K
        Yv = o.Cv - o.Ca @ Minv @ self.C
        Yw = o.Dw + o.Ca @ Minv @ self.K_w
        Ywd = o.Dwd + o.Ca @ Minv @ self.C_w
        Yf = o.Df + o.Ca @ Minv @ self.B_f
        return Minv, Yq, Yv, Yw, Ywd, Yf

    @property
    def improper_outputs(self) -> tuple[str, ...]:
        """Outputs that respond directly to the ground-input rate (nonzero c_tv).

        These have no proper state-space form; see the module notes.
        """
        _, _, _, _, Ywd, _ = self._second_order()
        scale = np.abs(Ywd).max(axis=1)
        return tuple(n for n, s in zip(self.outputs.names, scale) if s > 0.0)

    # ------------------------------------------------------------ state space
    def realization(self, outputs: Sequence[str] | None = None):
        """State-space matrices including the input-rate term, for any outputs.

        ``x' = A x + B u``, ``y = C x + D u + E u'``, with ``E`` nonzero only
        for the outputs in :attr:`improper_outputs` and only in the ground
        and run-out columns. :meth:`state_space` is this with ``E = 0``
        required; the frequency-domain functions use ``E`` exactly
        (``H(s) = C (sI - A)^-1 B + D + s E``).

        Parameters
        ----------
        outputs : sequence of str, optional
            Output names (default: all, in :attr:`output_names` order).

        Returns
        -------
        names : tuple of str
            The output names, in row order.
        A, B, C, D, E : numpy.ndarray
            State-space matrices in SI units: A (20 x 20), B (20 x 10,
            columns :data:`INPUTS`), C (n x 20), D and E (n x 10).
        """
        outputs = self.outputs.names if outputs is None else self.check_outputs(outputs)
        idx = [self.outputs.names.index(n) for n in outputs]
        Minv, Yq, Yv, Yw, Ywd, Yf = self._second_order()
        n, nf = len(self.coordinates), len(self.force_inputs)
        # State shift v = q' - S w with S = M^-1 C_w keeps the c_tv w' term exact.
        S = Minv @ self.C_w
        A = np.block([[np.zeros((n, n)), np.eye(n)],
                      [-Minv @ self.K, -Minv @ self.C]])
        Bw = np.vstack([S, Minv @ (self.K_w - self.C @ S)])
        Bf = np.vstack([np.zeros((n, nf)), Minv @ self.B_f])
        C = np.hstack([Yq, Yv])[idx]
        D = np.hstack([(Yw + Yv @ S)[idx], Yf[idx]])
        E = np.hstack([Ywd[idx], np.zeros((len(idx), nf))])
        return tuple(outputs), A, np.hstack([Bw, Bf]), C, D, E

    @property
    def proper_outputs(self) -> tuple[str, ...]:
        """The outputs the position-input realization has: all but :attr:`improper_outputs`.

        Pass it as ``outputs`` to :meth:`state_space` for a model with tread
        damping in the position form (or use ``road_input="velocity"``, which
        has every output).
        """
        improper = self.improper_outputs
        return tuple(n for n in self.outputs.names if n not in improper)

    def _check_position_outputs(self, outputs, allowed, where: str) -> list[str]:
        """Outputs of a position-input realization: the default, or the given names, checked."""
        improper = self.improper_outputs
        if outputs is None:
            if improper:
                raise ValueError(
                    f"with tread damping c_tvr, c_tvf [N s/m] > 0 the output(s) "
                    f"{list(improper)} respond directly to the rate of the ground/run-out input "
                    f"and have no position-input realization, so the default output list of "
                    f"{where} would leave them out and shift the others; use "
                    f"road_input='velocity' (every output, rate inputs) or pass the outputs "
                    f"explicitly (outputs=model.proper_outputs)")
            return list(allowed)
        outputs = list(self.check_outputs(outputs))
        bad = [n for n in outputs if n in improper]
        if bad:
            raise ValueError(
                f"output(s) {bad} respond directly to the rate of the ground/run-out input "
                f"through the tread damping c_tv [N s/m] > 0 and have no proper position-input "
                f"form; use road_input='velocity', the frequency-domain functions, or set "
                f"c_tvr = c_tvf = 0")
        return outputs

    def _velocity_system(self, outputs, keep, name: str) -> control.StateSpace:
        """The velocity-input realization on the states ``keep`` (module notes)."""
        n = len(self.coordinates)
        coords = np.asarray([i for i in keep if i < n])
        rows = [self.outputs.names.index(o) for o in outputs]
        Minv, Yq, Yv, _, Ywd, Yf = self._second_order()
        o = self.outputs
        # Static response of the coordinates to the road heights, K T = K_w
        # (the torsional blocks have no road input: their rows of T are 0).
        T = np.linalg.solve(self.K, self.K_w)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ self.K, -Minv @ self.C]])
        Bw = np.vstack([-T, Minv @ self.C_w])
        Bf = np.vstack([np.zeros((n, len(self.force_inputs))), Minv @ self.B_f])
        G0 = o.Cq[rows][:, coords] @ T[coords] + o.Dw[rows]
        # each output's scale: the largest sum of its static terms over the road inputs
        size = (np.abs(o.Cq[rows][:, coords]) @ np.abs(T[coords])
                + np.abs(o.Dw[rows])).max(axis=1, keepdims=True)
        G0 = np.where(np.abs(G0) <= _STATIC_RTOL * size, 0.0, G0)
        wcols = [j for j in range(len(GROUND_INPUTS)) if np.any(Bw[keep, j])]
        fcols = [j for j in range(len(self.force_inputs)) if np.any(Bf[keep, j])]
        ints = [j for j in wcols if np.any(G0[:, j])]
        ni = len(ints)
        Av = scipy.linalg.block_diag(A[np.ix_(keep, keep)], np.zeros((ni, ni)))
        Bv = np.block([[Bw[np.ix_(keep, wcols)], Bf[np.ix_(keep, fcols)]],
                       [np.eye(len(wcols))[[wcols.index(j) for j in ints]],
                        np.zeros((ni, len(fcols)))]])
        C = np.hstack([Yq, Yv])[np.ix_(rows, keep)]
        Cv = np.hstack([C, G0[:, ints]])
        Dv = np.hstack([Ywd[np.ix_(rows, wcols)], Yf[np.ix_(rows, fcols)]])
        states = [f"{self.coordinates[i]}_rel" if i < n else self.state_names[i] for i in keep]
        states += [GROUND_INPUTS[j] for j in ints]
        inputs = [GROUND_RATE_INPUTS[j] for j in wcols] + [self.force_inputs[j] for j in fcols]
        return control.ss(Av, Bv, Cv, Dv, inputs=inputs, outputs=list(outputs), states=states,
                          name=name)

    def state_space(self, outputs: Sequence[str] | None = None,
                    name: str = "motorcycle", *,
                    road_input: str = "position") -> control.StateSpace:
        """The model as a named :class:`control.StateSpace`.

        Parameters
        ----------
        outputs : sequence of str, optional
            Output names to include, in this order (default: every output,
            :attr:`output_names`).
        name : str
            System name for :func:`control.interconnect`.
        road_input : {"position", "velocity"}
            ``"position"``: inputs :data:`INPUTS` (ground and run-out
            displacements [m] and the forces), 20 states
            :attr:`state_names`. ``"velocity"``: inputs
            :data:`~motocontrol.signals.VELOCITY_INPUTS` (ground and
            run-out rates [m/s] and the forces), 20 states (coordinates
            relative to their static response to the road, ``<c>_rel``,
            and the true rates) plus an integrator state per road input
            that a chosen output depends on statically (module notes);
            every output has this form, whatever the tread damping.

        Returns
        -------
        control.StateSpace
            The chosen inputs, states and outputs.

        Raises
        ------
        ValueError
            For an unknown output name or ``road_input``; in the position
            form, for an output that responds to the ground-input rate
            (nonzero tread damping), and for the default output list of a
            model with tread damping (which would leave those out and shift
            the others: use ``road_input="velocity"`` or
            ``outputs=model.proper_outputs``).

        Examples
        --------
        >>> from motocontrol import build_model
        >>> sys = build_model().state_space()
        >>> sys.nstates, sys.ninputs
        (20, 10)
        >>> sys.input_labels[:4]
        ['zg_r', 'zg_f', 'e_r', 'e_f']
        >>> vel = build_model().state_space(road_input="velocity")
        >>> vel.nstates, vel.input_labels[:2], vel.state_labels[-4:]
        (24, ['zg_r_dot', 'zg_f_dot'], ['zg_r', 'zg_f', 'e_r', 'e_f'])
        """
        _check_road_input(road_input)
        if road_input == "velocity":
            outputs = self.outputs.names if outputs is None else self.check_outputs(outputs)
            return self._velocity_system(outputs, np.arange(2 * len(self.coordinates)), name)
        outputs = self._check_position_outputs(outputs, self.outputs.names, "state_space()")
        names, A, B, C, D, _ = self.realization(outputs)
        return control.ss(A, B, C, D, inputs=list(self.inputs), outputs=list(names),
                          states=list(self.state_names), name=name)

    def ride_state_space(self, outputs: Sequence[str] | None = None,
                         name: str = "motorcycle_ride", *,
                         road_input: str = "position") -> control.StateSpace:
        """The vertical/pitch subsystem: the model without its torsional blocks.

        The torsional pairs (phi_w, phi_t) of each wheel share no mass,
        damping or stiffness term with the rest (:attr:`modal_blocks`); only
        the ring torques T_tr, T_tf drive them and they drive no vertical
        output. This is the exact 12-state ride model (z_wr, z_tr, z_wf,
        z_tf, z, mu and their rates) with the inputs that reach it
        (``zg_r, zg_f, e_r, e_f, F_tr, F_tf, u_r, u_f``). With the paper's
        zero tire damping the torsional modes are undamped, so controller
        design and stability checks use this subsystem.

        Parameters
        ----------
        outputs : sequence of str, optional
            Outputs that do not involve a torsional coordinate (default:
            all such outputs, in :attr:`output_names` order).
        name : str
            System name.
        road_input : {"position", "velocity"}
            As in :meth:`state_space`: ``"velocity"`` takes the rates
            ``zg_r_dot, zg_f_dot, e_r_dot, e_f_dot`` and has every ride
            output whatever the tread damping (12 states plus the road
            integrators the chosen outputs need: none for accelerations,
            rates, deflections and tire forces).

        Returns
        -------
        control.StateSpace
            The inputs that reach the ride block, its states, the chosen
            outputs.

        Raises
        ------
        ValueError
            For an unknown output or ``road_input``, an output that involves
            a torsional coordinate, or, in the position form, one that
            responds to the input rate (and the default list of a model with
            tread damping, as in :meth:`state_space`).
        """
        _check_road_input(road_input)
        n = len(self.coordinates)
        block = next(b for b in self.modal_blocks if self._idx["z"] in b[0])[0]
        keep = np.concatenate([block, block + n])
        _, A, B, C, D, E = self.realization(None)
        drop = np.setdiff1d(np.arange(2 * n), keep)
        ok = np.all(C[:, drop] == 0, axis=1)
        ride = [o for o, k in zip(self.outputs.names, ok) if k]
        if outputs is not None:
            bad = [o for o in self.check_outputs(outputs) if o not in ride]
            if bad:
                raise ValueError(f"output(s) {bad} involve the torsional coordinates and are "
                                 f"not outputs of the ride subsystem")
        if road_input == "velocity":
            outputs = ride if outputs is None else self.check_outputs(outputs)
            return self._velocity_system(outputs, keep, name)
        improper = self.improper_outputs
        outputs = self._check_position_outputs(
            outputs, [o for o in ride if o not in improper], "ride_state_space()")
        inputs = [u for j, u in enumerate(self.inputs) if np.any(B[keep, j])]
        cols = [self.inputs.index(u) for u in inputs]
        rows = [self.outputs.names.index(o) for o in outputs]
        states = [self.state_names[i] for i in keep]
        return control.ss(A[np.ix_(keep, keep)], B[np.ix_(keep, cols)],
                          C[np.ix_(rows, keep)], D[np.ix_(rows, cols)], inputs=inputs,
                          outputs=list(outputs), states=states, name=name)

    @functools.cached_property
    def modal_blocks(self) -> tuple:
        """Eigen-decomposition of the state matrix per uncoupled block (cached).

        The coordinates split into blocks that share no mass, damping or
        stiffness term (with the paper's structure: the rear and front
        torsional pairs and the vertical/pitch block). For each block the
        first-order system of its coordinates is diagonalized,
        ``A_b = V_b diag(lambda_b) V_b^-1``. Returns a tuple of
        ``(coordinate indices, lambda_b, displacement rows of V_b,
        V_b^-1 B_b, cond(V_b))``, with ``B_b`` the block's rows of the
        input matrix of :meth:`realization` (all inputs).
        """
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import connected_components

        n = len(self.coordinates)
        pattern = (self.M != 0) | (self.C != 0) | (self.K != 0)
        ncomp, labels = connected_components(csr_matrix(pattern), directed=False)
        _, A, B, _, _, _ = self.realization(self.outputs.names[:1])
        blocks = []
        for c in range(ncomp):
            idx = np.flatnonzero(labels == c)
            rows = np.concatenate([idx, idx + n])
            Ab = A[np.ix_(rows, rows)]
            lam, V = np.linalg.eig(Ab)
            blocks.append((idx, lam, V[: len(idx)], np.linalg.solve(V, B[rows]),
                           float(np.linalg.cond(V))))
        return tuple(blocks)

    def check_outputs(self, outputs: Sequence[str]) -> tuple[str, ...]:
        """Validate output names (one name or a sequence) and return them as a tuple.

        The one check of every ``outputs=`` argument (:func:`~motocontrol._validate.check_names`).

        Parameters
        ----------
        outputs : str or sequence of str
            Output names (see :attr:`output_names`), each at most once.

        Returns
        -------
        tuple of str
            The names, in the order given.

        Raises
        ------
        TypeError
            If ``outputs`` is not a name or a sequence of names (e.g. ``3``).
        ValueError
            For a name given twice (naming it), or an unknown name (with a
            "did you mean" suggestion).
        """
        if isinstance(outputs, str):
            outputs = [outputs]
        if isinstance(outputs, Sequence):
            only = [o for o in outputs if isinstance(o, str) and o not in self.outputs.names
                    and (o in BIODYNAMIC_OUTPUTS or o in RIDER_COORDINATES
                         or o[:-4] in RIDER_COORDINATES or o[:-5] in RIDER_COORDINATES)]
            if only:
                raise ValueError(
                    f"output(s) {only} belong to the biodynamic rider: build the model with "
                    f"build_model(params, rider='biodynamic'); this model has rider="
                    f"{self.rider!r}, whose seat-pan output is z_seat_ddot")
        return check_names(outputs, "output", self.outputs.names)

    def __repr__(self) -> str:
        return (f"MotorcycleModel(coupling={self.coupling!r}, rider={self.rider!r}, "
                f"{len(self.coordinates)} coordinates, "
                f"{len(self.inputs)} inputs, {len(self.outputs.names)} outputs)")


def build_model(params: MotorcycleParameters | None = None, *,
                coupling: str = "paper", rider: str = "rigid",
                body=None) -> MotorcycleModel:
    """Build the 10-DOF model from a parameter set.

    Parameters
    ----------
    params : MotorcycleParameters, optional
        Default :meth:`MotorcycleParameters.paper`.
    coupling : {"paper", "absolute"}
        Form of Eq 10/13: ``"paper"`` as printed (reproduces Table 1),
        ``"absolute"`` with the absolute wheel displacement (module notes).
    rider : {"rigid", "none", "biodynamic"}
        ``"rigid"`` (the paper's): the rider is part of the rigid sprung
        mass ``m``, ``I``. ``"none"``: the motorcycle without its rider:
        ``m_rider`` comes out of ``m`` and ``I_rider + m_rider (x_saddle^2
        + z_rider^2)`` out of ``I`` (the rider's own pitch inertia and its
        parallel-axis term, the rider's centre of gravity at ``x_saddle``
        and ``z_rider`` above the CG), and the model gains the input
        ``F_saddle`` [N] (up on the rider, down on the motorcycle at the
        saddle) for a rider system joined by :func:`control.interconnect`
        (:meth:`~motocontrol.rider.BiodynamicRider.saddle_system`).
        ``"biodynamic"``: the seat pan ``z_seat`` on the saddle cushion and
        the biodynamic rider ``body`` on it, added to M, C, K; only their
        vertical translation at ``x_saddle`` (``body.mass + m_seat``) comes
        out of the sprung mass, the rest of the rider (legs on the
        footrests, arms, pitch inertia) stays rigid on it
        (:func:`~motocontrol.rider.seated_parameters`).
    body : BiodynamicRider, optional
        The rider model of ``rider="biodynamic"`` (default
        :meth:`~motocontrol.rider.BiodynamicRider.boileau_rakheja_1998`).

    Returns
    -------
    MotorcycleModel
        The model: M, C, K, the input maps and every named output.

    Raises
    ------
    TypeError
        If ``params`` is not a :class:`~motocontrol.MotorcycleParameters`
        (or ``body`` not a :class:`~motocontrol.rider.BiodynamicRider`).
    ValueError
        For an unknown ``coupling`` or ``rider``, ``body`` without
        ``rider="biodynamic"``, a rider whose removal leaves the sprung
        mass without positive mass or pitch inertia (naming ``m_rider``,
        ``I_rider``, ``z_rider``), a biodynamic rider heavier than
        ``m_rider``, or a parameter set that double
        precision cannot resolve: the slowest eigenvalue of the model (``w^2``
        of ``K phi = w^2 M phi``, ``|lambda|`` of the state matrix) below
        ``eps/1e-4`` (about 2e-12) of the fastest, e.g. a sprung mass of
        1e-30 kg. The message names the spring or damper and the inertia
        behind the outlying rate.

    See Also
    --------
    motocontrol.parameters.MotorcycleParameters.paper : The paper's parameter set (the default).
    motocontrol.model.MotorcycleModel.state_space : The model as a python-control system.
    motocontrol.modal.modal_table : Natural frequencies, damping and mode shapes (Table 1).
    motocontrol.frequency.frf : Frequency response of an output to an input.
    motocontrol.simulation.simulate : Time response to excitations.
    motocontrol.simulation.steady_state : Exact steady state under periodic excitations.

    Examples
    --------
    >>> from motocontrol import build_model
    >>> model = build_model()
    >>> model.M.shape, model.coupling
    ((10, 10), 'paper')
    >>> build_model(rider="biodynamic").state_space().nstates
    30
    """
    if params is None:
        params = MotorcycleParameters.paper()
    return MotorcycleModel(params, coupling, rider, body)


def check_model(model) -> "MotorcycleModel":
    """Return ``model`` if it is a :class:`MotorcycleModel`, else raise TypeError.

    Parameters
    ----------
    model : object
        The argument to check.

    Returns
    -------
    MotorcycleModel
        ``model`` itself.

    Raises
    ------
    TypeError
        If ``model`` is not a :class:`MotorcycleModel`.
    """
    if not isinstance(model, MotorcycleModel):
        raise TypeError(f"model must be a MotorcycleModel, got {type(model).__name__}")
    return model


def _check_coupling(coupling: str) -> None:
    if coupling not in COUPLINGS:
        raise ValueError(f"coupling must be one of {COUPLINGS}, got {coupling!r}")


def _check_rider(rider: str) -> None:
    if rider not in RIDERS:
        raise ValueError(f"rider must be one of {RIDERS} (the rider rigid on the sprung mass, "
                         f"no rider, or the biodynamic rider on the saddle cushion), got "
                         f"{rider!r}")


def _pad(a: np.ndarray, n: int) -> np.ndarray:
    return np.concatenate([a, np.zeros(n - a.shape[-1])])


def _rider_elements(params: MotorcycleParameters, elements, susp, rider: str, body):
    """The energy terms of ``rider="none"`` or ``"biodynamic"`` (:func:`build_model`).

    Returns the elements over the extended coordinates, the coordinates,
    the force inputs and the suspension coefficients over the coordinates.
    """
    P = params
    nog = np.zeros(len(GROUND_INPUTS))
    saddle = _vec(z=1.0, mu=P.x_saddle)  # vertical motion of the saddle point
    if rider == "none":
        coords, force_inputs = COORDINATES, FORCE_INPUTS + (SADDLE_FORCE,)
        extra = [
            EnergyElement("rider taken out of the sprung mass: vertical motion at x_saddle", 7,
                          "inertia", -P.m_rider, "m_rider", saddle, nog),
            EnergyElement("rider taken out of the sprung mass: own pitch inertia and fore-aft "
                          "motion at z_rider (I_rider + m_rider z_rider^2)", 7, "inertia",
                          -(P.I_rider + P.m_rider * P.z_rider ** 2), "I_rider",
                          _vec(mu=1.0), nog),
        ]
        return list(elements) + extra, coords, force_inputs, susp
    from .rider import check_rider_mass

    check_rider_mass(P, body)
    rider_coords = ("z_seat",) + body.names
    coords = COORDINATES + rider_coords
    n = len(coords)

    def vec(**c):
        return _coefficients(coords, c)

    out = [replace(e, a=_pad(e.a, n)) for e in elements]
    out.append(EnergyElement(
        "seat pan and seated segments taken out of the sprung mass: vertical motion at "
        "x_saddle", 7, "inertia", -(body.mass + P.m_seat), "m_rider", _pad(saddle, n), nog))
    out.append(EnergyElement("seat pan (saddle cushion top)", 0, "inertia", P.m_seat, "m_seat",
                             vec(z_seat=1.0), nog))
    cushion = _pad(-saddle, n) + vec(z_seat=1.0)
    out.append(EnergyElement("saddle cushion", 0, "spring", P.k_seat, "k_seat", cushion, nog))
    out.append(EnergyElement("saddle cushion", 0, "damper", P.c_seat, "c_seat", cushion, nog))
    below = "z_seat"
    for k, (c, what) in enumerate(zip(body.names, body.descriptions)):
        out.append(EnergyElement(f"rider {what}", 0, "inertia", body.masses[k], f"{c}:masses",
                                 vec(**{c: 1.0}), nog))
        a = vec(**{c: 1.0, below: -1.0})
        out.append(EnergyElement(f"rider {what} to {below}", 0, "spring", body.stiffness[k],
                                 f"{c}:stiffness", a, nog))
        out.append(EnergyElement(f"rider {what} to {below}", 0, "damper", body.damping[k],
                                 f"{c}:damping", a, nog))
        below = c
    return out, coords, FORCE_INPUTS, {s: _pad(a, n) for s, a in susp.items()}


def _check_sprung_inertia(params: MotorcycleParameters, M: np.ndarray, idx, rider: str,
                          body) -> None:
    """Refuse a rider whose removal leaves the sprung mass non-positive (z, mu block of M)."""
    from .parameters import PARAMETER_INFO

    i, j = idx["z"], idx["mu"]
    block = M[np.ix_([i, j], [i, j])]
    if block[0, 0] > 0 and np.linalg.det(block) > 0:
        return
    P = params
    if rider == "none":
        what = (f"m_rider = {P.m_rider:g} kg, I_rider = {P.I_rider:g} kg m^2 at x_saddle = "
                f"{P.x_saddle:g} m, z_rider = {P.z_rider:g} m")
    else:
        what = (f"the biodynamic rider's {body.mass:g} kg and m_seat = {P.m_seat:g} kg at "
                f"x_saddle = {P.x_saddle:g} m")
    info = PARAMETER_INFO["I_rider"]
    raise ValueError(
        f"parameter 'I_rider' ({info.description}) [{info.unit}]: taking the rider ({what}) out "
        f"of the sprung mass m = {P.m:g} kg, I = {P.I:g} kg m^2 leaves it without positive "
        f"mass and pitch inertia (mass {block[0, 0]:g} kg, pitch inertia about the CG "
        f"{block[1, 1]:g} kg m^2); check m_rider, I_rider, z_rider and I")


def _rider_output_map(model: "MotorcycleModel", base: OutputMap) -> OutputMap:
    """The output map of a model with ``rider="none"`` or ``"biodynamic"``.

    The paper's outputs and the frame points keep their names, order and
    rows (padded to the extra coordinates and force input), except that
    ``rider="none"`` has no ``z_seat_ddot`` (the seat pan belongs to the
    rider system joined to it, whose output it is); the biodynamic
    rider replaces ``z_seat_ddot`` by its seat-pan coordinate and appends
    ``z_head_ddot`` and its coordinates, rates and accelerations.
    """
    n, nf = len(model.coordinates), len(model.force_inputs)
    pad = n - len(COORDINATES)
    Cq, Cv, Ca = (np.hstack([X, np.zeros((X.shape[0], pad))]) for X in (base.Cq, base.Cv,
                                                                       base.Ca))
    Df = np.zeros((len(base.names), nf))
    names, units, descr = list(base.names), list(base.units), list(base.descriptions)
    if model.rider == "none":  # the seat pan is the rider system's (saddle_system)
        keep = [k for k, nm in enumerate(names) if nm != "z_seat_ddot"]
        return OutputMap(tuple(names[k] for k in keep), tuple(units[k] for k in keep),
                         tuple(descr[k] for k in keep), Cq[keep], Cv[keep], Ca[keep],
                         base.Dw[keep], base.Dwd[keep], Df[keep])
    rows_q, rows_v, rows_a = [Cq], [Cv], [Ca]
    body = model.body
    e = np.eye(n)
    Ca[names.index("z_seat_ddot")] = e[model._idx["z_seat"]]
    extra = [("z_head_ddot", 2, body.head)]
    for c in ("z_seat",) + body.names:
        extra += [(c, 0, c), (f"{c}_dot", 1, c), (f"{c}_ddot", 2, c)]
    what = dict(zip(body.names, body.descriptions), z_seat="seat pan")
    ng = base.Dw.shape[1]
    for name, order, c in extra:
        if name in names:
            continue
        row = [np.zeros((1, n)) for _ in range(3)]
        row[order][0] = e[model._idx[c]]
        for lst, r in zip((rows_q, rows_v, rows_a), row):
            lst.append(r)
        names.append(name)
        if name in SIGNALS:
            units.append(SIGNALS[name].unit)
            descr.append(SIGNALS[name].description)
        else:
            units.append(("m", "m/s", "m/s^2")[order])
            descr.append(f"{('displacement', 'velocity', 'acceleration')[order]} of the "
                         f"biodynamic rider's {what[c]}")
    k = len(names) - len(base.names)
    return OutputMap(tuple(names), tuple(units), tuple(descr), np.vstack(rows_q),
                     np.vstack(rows_v), np.vstack(rows_a),
                     np.vstack([base.Dw, np.zeros((k, ng))]),
                     np.vstack([base.Dwd, np.zeros((k, ng))]),
                     np.vstack([Df, np.zeros((k, nf))]))


def _check_road_input(road_input: str) -> None:
    if road_input not in ROAD_INPUT_FORMS:
        raise ValueError(f"road_input must be one of {ROAD_INPUT_FORMS} (ground and run-out "
                         f"displacements [m] or their rates [m/s]), got {road_input!r}")


def _is_diagonal(a: np.ndarray) -> bool:
    return np.count_nonzero(a - np.diag(np.diag(a))) == 0


def generalized_eigen(model: MotorcycleModel):
    """Undamped natural frequencies [rad/s] and M-normalised shapes of (K, M).

    Parameters
    ----------
    model : MotorcycleModel
        The model.

    Returns
    -------
    omega : numpy.ndarray
        Undamped natural frequencies [rad/s], ascending (negative eigenvalues
        from rounding clipped to 0).
    shapes : numpy.ndarray
        Mode shapes as columns, normalised so that ``shapes.T @ M @ shapes = I``.
    """
    w2, vecs = scipy.linalg.eigh(model.K, model.M)
    return np.sqrt(np.clip(w2, 0.0, None)), vecs
