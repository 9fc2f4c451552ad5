"""Mixed-mu upper bounds with D-G scalings, on a frequency grid and on the whole axis.

The machinery of :func:`~motocontrol.study.robust_stability`,
:func:`~motocontrol.study.robust_disk_margin` and
:func:`~motocontrol.study.worst_gain_bound`: :class:`MuChannel` (a
stable ``M(s)``, its block structure of real and complex scalars and the
D-G LMI), :func:`grid_mu` (the bound on a grid), :func:`certify` (fixed
certificates followed along the axis by a Hamiltonian test), and
:class:`GainLMI` with :func:`gain_levels` (the worst gain over the blocks
at one frequency: one SDP, and any certificate's level in closed form).
"""

from __future__ import annotations

import collections
import copy
import math
import threading
import warnings

import numpy as np
import scipy.linalg

from ..stability import STABILITY_EPS_FACTOR, boundary_tolerance

__all__ = ["NEEDS_CVXPY", "G_BOUND", "LEVEL_ROOM", "BLOCK_KINDS", "import_cvxpy", "hurwitz",
           "balance", "MuChannel", "frequency_grid", "grid_mu", "walk", "holds_on", "Missed",
           "certify", "GainLMI", "gain_levels"]

_EPS = np.finfo(float).eps
NEEDS_CVXPY = ('the mixed-mu bounds need cvxpy with the CLARABEL solver: pip install '
               '"motocontrol[robust]"')
#: The bound on the D-G scaling G, times the level gamma (D has trace r): keeps the
#: certificates moderate, so that each holds over a wide band of frequencies.
G_BOUND = 10.0
#: The certified level is this much above the grid's mu bound [-] (room for the peaks
#: between grid points; each further peak raises the level to its own mu bound).
LEVEL_ROOM = 1e-3
#: The kinds of uncertainty block: a repeated real scalar, a repeated complex scalar.
BLOCK_KINDS = ("real", "complex")


def import_cvxpy():
    """cvxpy, checked to have the CLARABEL solver.

    Returns
    -------
    module
        ``cvxpy``.

    Raises
    ------
    ImportError
        If cvxpy or its CLARABEL solver is missing (naming the extra).
    """
    try:
        import cvxpy as cp
    except ImportError as exc:
        raise ImportError(NEEDS_CVXPY) from exc
    if "CLARABEL" not in cp.installed_solvers():
        raise ImportError(NEEDS_CVXPY)
    return cp


def hurwitz(A: np.ndarray) -> tuple[bool, float]:
    """Whether a state matrix is asymptotically stable by the package's boundary rule.

    The rule's tolerance (:func:`~motocontrol.stability.boundary_tolerance`)
    is at most ``10 eps ||A||_1``; it is computed only when the largest real
    part is that close to the axis.

    Parameters
    ----------
    A : numpy.ndarray
        The state matrix [1/s].

    Returns
    -------
    stable : bool
        Every eigenvalue's real part below the boundary tolerance.
    top : float
        The largest real part [1/s] (``-inf`` without states).
    """
    lam = np.linalg.eigvals(A)
    top = float(lam.real.max()) if lam.size else -np.inf
    bound = STABILITY_EPS_FACTOR * _EPS * max(1.0, np.abs(A).sum(axis=0).max(initial=0.0))
    if abs(top) > bound:
        return top < 0, top
    return top < -boundary_tolerance(A), top


def balance(gains: np.ndarray, sweeps: int) -> np.ndarray:
    """Scalars ``s`` equalizing the off-diagonal row and column sums of ``s_i g_ij / s_j`` (Osborne).

    Parameters
    ----------
    gains : numpy.ndarray
        Nonnegative square matrix of block gains.
    sweeps : int
        Sweeps of the iteration.

    Returns
    -------
    numpy.ndarray
        The scalars, geometric mean 1.
    """
    s = np.ones(gains.shape[0])
    for _ in range(sweeps):
        for i in range(s.size):
            row = sum(gains[i, j] * s[i] / s[j] for j in range(s.size) if j != i)
            col = sum(gains[j, i] * s[j] / s[i] for j in range(s.size) if j != i)
            if row > 0 and col > 0:
                s[i] *= (col / row) ** 0.5
    return s / np.exp(np.mean(np.log(s))) if s.size else s


#: The compiled LMIs, by kind, block structure and size, with a lock each: every channel
#: (or gain SDP) of one structure solves the same problem, whose parameters are the
#: response and the levels (compiling one is slow; solving it with new parameters is not).
#: The least recently used beyond ``COMPILED_KEPT`` are dropped (each holds some 17 MB).
_COMPILED: collections.OrderedDict = collections.OrderedDict()
_COMPILED_LOCK = threading.Lock()
COMPILED_KEPT = 8


def _solve_compiled(key: tuple, compile_, solvers: dict, assign, read):
    """Solve the shared problem of ``key`` with CLARABEL as if its caller had compiled it.

    Parameters
    ----------
    key : tuple
        The problem's kind, block structure and size.
    compile_ : callable
        ``compile_()`` gives ``(cp, problem, ...)``, called once per key.
    solvers : dict
        The caller's own solver state by key: cvxpy keeps a problem's last
        CLARABEL solver and may solve its next data with it (updated, not
        built anew); each caller keeps its own, so that its results do not
        depend on what the others solved.
    assign : callable
        ``assign(compiled)`` sets the parameters.
    read : callable
        ``read(compiled)`` gives the result from the variables.

    Returns
    -------
    object or None
        ``read``'s result; None if the solver fails.
    """
    with _COMPILED_LOCK:
        entry = _COMPILED.get(key)
        if entry is None:
            entry = _COMPILED[key] = (compile_(), threading.Lock())
            while len(_COMPILED) > COMPILED_KEPT:  # a solve under way keeps its own entry
                _COMPILED.popitem(last=False)
        _COMPILED.move_to_end(key)
    compiled, lock = entry
    cp, prob = compiled[:2]
    # cvxpy keeps a problem's last solver in the attribute _solver_cache (cvxpy 1.5 - 1.9);
    # without it, each solve builds its solver anew (no state shared between callers)
    swap = hasattr(prob, "_solver_cache")
    with lock:
        assign(compiled)
        if swap:
            prob._solver_cache = solvers.get(key, {})
        try:
            with warnings.catch_warnings():  # "inaccurate": every solution is checked
                warnings.simplefilter("ignore", UserWarning)
                prob.solve(solver="CLARABEL", **({} if swap else {"warm_start": False}))
        except cp.error.SolverError:
            return None
        finally:
            if swap:
                solvers[key] = prob._solver_cache
        return read(compiled)


def _cp_block_diag(cp, blocks, sizes):
    """The cvxpy block-diagonal matrix of ``blocks`` (None: a zero block) of ``sizes``."""
    return cp.bmat([[blocks[i] if i == j and blocks[i] is not None
                     else cp.Constant(np.zeros((a, b)))
                     for j, b in enumerate(sizes)] for i, a in enumerate(sizes)])


class MuChannel:
    """A stable ``M(s)``, balanced by a constant block-scalar scaling, and its D-G LMI.

    The uncertainty ``Delta = diag(delta_1 I_{r_1}, ...)`` has one block per
    entry of ``blocks``: a repeated real scalar (``"real"``) or a repeated
    complex scalar (``"complex"``). The LMI of Young, Newlin and Doyle (1995)
    for ``mu(M) < gamma``: ``D`` > 0 and ``G`` Hermitian, block diagonal in
    the structure of ``Delta`` (a full block of size ``r_i`` each, ``G`` zero
    on the complex blocks), with ``M^H D M + j (G M - M^H G) - gamma^2 D <
    0``; in the Schur form ``[[-gamma^2 D + j (G M - M^H G), M^H D], [D M,
    -D]] < 0``, affine in (D, G) with M a parameter, compiled once.

    Parameters
    ----------
    A, B, C, D : numpy.ndarray
        ``M(s) = C (s I - A)^-1 B + D`` [its units], ``B`` with ``sum r_i``
        columns, ``C`` and ``D`` with ``sum r_i`` rows.
    blocks : sequence of (int, str)
        ``(r_i, kind)`` per block, in the order of the channels, ``r_i`` >= 1.
    grid : numpy.ndarray
        Frequencies [rad/s] of the balancing (the peak block gains over them).

    Raises
    ------
    ValueError
        For a block of size below 1, an unknown kind, or matrices whose
        sizes do not match the blocks.

    Attributes
    ----------
    A, B1, C1, D11 : numpy.ndarray
        The balanced state space.
    mult : list of int
        ``r_i``.
    kinds : list of str
        Each block's kind.
    r : int
        ``sum r_i``.
    blocks : list of slice
        Each block's channels.
    """

    def __init__(self, A, B, C, D, blocks, grid):
        blocks = [(int(k), str(kind)) for k, kind in blocks]
        bad = [b for b in blocks if b[0] < 1 or b[1] not in BLOCK_KINDS]
        if bad:
            raise ValueError(f"every block must be (size >= 1, kind in {BLOCK_KINDS}), got "
                             f"{bad}")
        self.mult = [k for k, _ in blocks]
        self.kinds = [kind for _, kind in blocks]
        self.r = int(sum(self.mult))
        A, B, C, D = (np.asarray(m, dtype=float) for m in (A, B, C, D))
        if B.shape[1] != self.r or C.shape[0] != self.r or D.shape != (self.r, self.r):
            raise ValueError(f"M(s) must have {self.r} inputs and outputs (the blocks), got B "
                             f"{B.shape}, C {C.shape}, D {D.shape}")
        self.A = A
        idx = np.cumsum([0] + self.mult)
        self.blocks = [slice(idx[i], idx[i + 1]) for i in range(len(self.mult))]
        # block-scalar balancing from the peak block gains over the grid
        gains = np.zeros((len(self.mult), len(self.mult)))
        for w in grid:
            M = self._response(A, B, C, D, w)
            for i, si in enumerate(self.blocks):
                for j, sj in enumerate(self.blocks):
                    gains[i, j] = max(gains[i, j], np.linalg.norm(M[si, sj], 2))
        S = np.repeat(balance(gains, 200), self.mult)
        self.B1, self.C1, self.D11 = B / S, C * S[:, None], D * S[:, None] / S
        self._solvers = {}

    def rows_scaled(self, scale) -> "MuChannel":
        """The same channel with its outputs scaled, ``diag(scale) M(s)``.

        The balancing scalars commute with the diagonal scaling; the
        compiled LMIs are shared (they take M as a parameter).

        Parameters
        ----------
        scale : array_like
            One factor [-] per channel (``r`` values).

        Returns
        -------
        MuChannel
            The scaled channel.

        Raises
        ------
        ValueError
            If ``scale`` does not have ``r`` finite values.
        """
        s = np.asarray(scale, dtype=float).reshape(-1)
        if s.size != self.r or not np.all(np.isfinite(s)):
            raise ValueError(f"scale must be {self.r} finite factors, got {scale!r}")
        out = copy.copy(self)  # shares _solvers
        out.C1, out.D11 = self.C1 * s[:, None], self.D11 * s[:, None]
        return out

    @staticmethod
    def _response(A, B, C, D, w):
        if np.isinf(w):
            return D.astype(complex)
        return C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B) + D

    def response(self, w: float) -> np.ndarray:
        """``M(j w)`` of the balanced channel.

        Parameters
        ----------
        w : float
            Frequency [rad/s], ``inf`` for the direct term.

        Returns
        -------
        numpy.ndarray
            The complex ``r x r`` matrix.
        """
        return self._response(self.A, self.B1, self.C1, self.D11, w)

    def _compile(self, points: int):
        """The LMI at ``points`` frequencies sharing one (D, G), as a DPP problem."""
        cp = import_cvxpy()
        r = self.r
        Mps = [cp.Parameter((r, r), complex=True) for _ in range(points)]
        tau = cp.Parameter(nonneg=True)
        gmax = cp.Parameter(nonneg=True)
        s = cp.Variable()
        real = [kind == "real" for kind in self.kinds]
        if all(k == 1 for k in self.mult) and all(real):  # real scalars: D, G diagonal (faster)
            dv, gv = cp.Variable(r), cp.Variable(r)
            D, G = cp.diag(dv), cp.diag(gv)
            cons = [cp.sum(dv) == r, dv >= 1e-6, gv <= gmax, gv >= -gmax]
            Ds, Gs = [dv], [gv]
        elif all(k == 1 for k in self.mult):  # scalars, some complex: G zero on those
            nr = sum(real)
            dv, gv = cp.Variable(r), cp.Variable(max(nr, 1))
            pick = np.zeros((r, max(nr, 1)))
            pick[np.flatnonzero(real), np.arange(nr)] = 1.0
            D, G = cp.diag(dv), cp.diag(pick @ gv)
            cons = [cp.sum(dv) == r, dv >= 1e-6, gv <= gmax, gv >= -gmax]
            Ds, Gs = [dv], [(pick, gv)]
        else:
            Ds = [cp.Variable((k, k), hermitian=True) for k in self.mult]
            Gs = [cp.Variable((k, k), hermitian=True) if re else cp.Constant(np.zeros((k, k)))
                  for k, re in zip(self.mult, real)]
            D, G = _cp_block_diag(cp, Ds, self.mult), _cp_block_diag(cp, Gs, self.mult)
            cons = [sum(cp.real(cp.trace(d)) for d in Ds) == r]
            for k, d, g, re in zip(self.mult, Ds, Gs, real):
                cons.append(d >> 1e-6 * np.eye(k))
                if re:
                    cons += [g << gmax * np.eye(k), g >> -gmax * np.eye(k)]
        for Mp in Mps:
            X = cp.bmat([[-tau * D + 1j * (G @ Mp - Mp.H @ G), Mp.H @ D], [D @ Mp, -D]])
            cons.append((X + X.H) / 2 << s * np.eye(2 * r))
        return cp, cp.Problem(cp.Minimize(s), cons), Mps, tau, gmax, Ds, Gs

    @staticmethod
    def phi(M, D, G, tau):
        """``M^H D M + j (G M - M^H G) - tau D`` (Hermitian part) and its rounding margin.

        Parameters
        ----------
        M, D, G : numpy.ndarray
            The response and the scalings.
        tau : float
            The squared level ``gamma^2``.

        Returns
        -------
        P : numpy.ndarray
            The Hermitian matrix of the inequality.
        margin : float
            ``1e-9`` times the size of its terms: ``P`` must be below ``-margin``.
        """
        P = M.conj().T @ D @ M + 1j * (G @ M - M.conj().T @ G) - tau * D
        P = (P + P.conj().T) / 2
        nM = np.linalg.norm(M, 2)
        size = np.linalg.norm(D, 2) * (nM ** 2 + tau) + 2 * np.linalg.norm(G, 2) * nM
        return P, 1e-9 * size

    def top(self, w, D, G, tau) -> float:
        """The largest eigenvalue of the certificate's inequality at ``w`` [rad/s].

        Parameters
        ----------
        w : float
            Frequency [rad/s].
        D, G : numpy.ndarray
            The certificate.
        tau : float
            ``gamma^2``.

        Returns
        -------
        float
            The largest eigenvalue of :meth:`phi`.
        """
        return float(np.linalg.eigvalsh(self.phi(self.response(w), D, G, tau)[0]).max())

    def negative(self, w, D, G, tau) -> bool:
        """Whether the certificate's inequality holds at ``w`` [rad/s] strictly, with a margin.

        Parameters
        ----------
        w : float
            Frequency [rad/s].
        D, G : numpy.ndarray
            The certificate.
        tau : float
            ``gamma^2``.

        Returns
        -------
        bool
            The largest eigenvalue of :meth:`phi` below minus its margin.
        """
        P, m = self.phi(self.response(w), D, G, tau)
        return bool(np.linalg.eigvalsh(P).max() < -m)

    def _solution(self, Ds, Gs):
        if len(Ds) == 1 and Ds[0].ndim == 1:
            D = np.diag(Ds[0].value).astype(complex)
            g = Gs[0]
            G = np.diag(g[0] @ g[1].value if isinstance(g, tuple) else g.value).astype(complex)
        else:
            D = scipy.linalg.block_diag(*[d.value for d in Ds]).astype(complex)
            G = scipy.linalg.block_diag(*[np.asarray(g.value) for g in Gs]).astype(complex)
        return (D + D.conj().T) / 2, (G + G.conj().T) / 2

    def solve(self, w, gamma: float):
        """A (D, G) that proves ``mu(M(j w)) < gamma`` at each frequency of ``w``; None if none.

        The solution is verified in numpy at each frequency.

        Parameters
        ----------
        w : float or array_like
            One frequency [rad/s] or several sharing the certificate.
        gamma : float
            The level [-].

        Returns
        -------
        tuple of numpy.ndarray or None
            ``(D, G)``, or None when the solver finds none that verifies.

        Raises
        ------
        ImportError
            If cvxpy (with CLARABEL) is missing.
        """
        ws = np.atleast_1d(np.asarray(w, dtype=float))
        responses = [self.response(x) for x in ws]

        def assign(compiled):
            _, _, Mps, tau, gmax, _, _ = compiled
            for Mp, Mw in zip(Mps, responses):
                Mp.value = Mw
            tau.value, gmax.value = gamma ** 2, G_BOUND * gamma

        def read(compiled):
            Ds, Gs = compiled[5:]
            return None if any(d.value is None for d in Ds) else self._solution(Ds, Gs)

        sol = _solve_compiled(("mu", tuple(self.mult), tuple(self.kinds), ws.size),
                              lambda: self._compile(ws.size), self._solvers, assign, read)
        if sol is None:
            return None
        D, G = sol
        if np.linalg.eigvalsh(D).min() <= 1e-12 * np.linalg.norm(D, 2):
            return None
        ok = all(self.negative(x, D, G, gamma ** 2) for x in ws)
        return (D, G) if ok else None

    def mu_bound(self, w: float, low: float = 0.0) -> float:
        """The D-G upper bound of mu at ``w`` [rad/s], to 1e-4 relative (bisection).

        Parameters
        ----------
        w : float
            Frequency [rad/s].
        low : float
            A level [-] known not to be certified (the bisection starts there).

        Returns
        -------
        float
            The least certified level found [-].

        Raises
        ------
        RuntimeError
            If no certificate is found even at the scaled norm.
        """
        hi = self.scaled_norm(w) * (1 + 1e-6) + 1e-300
        for _ in range(20):  # a scaled D with G = 0 proves it; the solver should too
            if self.solve(w, hi) is not None:
                break
            hi *= 2.0
        else:
            raise RuntimeError(f"no D-G certificate at {w:.6g} rad/s even at the scaled norm")
        lo = max(low, 1e-6 * hi)
        if lo >= hi or self.solve(w, lo) is not None:
            return lo
        while hi > lo * (1 + 1e-4):
            mid = math.sqrt(lo * hi)
            if self.solve(w, mid) is None:
                lo = mid
            else:
                hi = mid
        return hi

    def scaled_norm(self, w: float) -> float:
        """``sigma_max(S M S^-1)`` for a block-scalar ``S`` balancing ``|M(j w)|``: above the bound.

        Parameters
        ----------
        w : float
            Frequency [rad/s].

        Returns
        -------
        float
            The scaled norm [-].
        """
        M = self.response(w)
        gains = np.array([[np.linalg.norm(M[a, b], 2) for b in self.blocks] for a in self.blocks])
        S = np.repeat(balance(gains, 30), self.mult)
        return float(min(np.linalg.norm(M, 2), np.linalg.norm(M * S[:, None] / S, 2)))

    def crossings(self, D, G, tau) -> np.ndarray:
        """Frequencies [rad/s] >= 0 where the certificate's inequality may become singular.

        The imaginary-axis eigenvalues of the Hamiltonian pencil of the
        frequency-domain inequality ``[X; I]^H Theta [X; I] < 0``, ``X = (j w I
        - A)^-1 B1``: ``Phi(w)`` is singular exactly where ``j w`` is a
        generalized eigenvalue of ``[[A, 0, B], [-Q, -A^H, -S], [S^H, B^H,
        R]]`` against ``diag(I, I, 0)`` (A having none on the axis). Taken
        liberally (each is checked by evaluating Phi).

        Parameters
        ----------
        D, G : numpy.ndarray
            The certificate.
        tau : float
            ``gamma^2``.

        Returns
        -------
        numpy.ndarray
            The candidate frequencies, sorted.
        """
        A, B, C, D11 = self.A, self.B1, self.C1, self.D11
        n, r = A.shape[0], self.r
        Pi = np.block([[D, -1j * G], [1j * G, -tau * D]])
        T = np.block([[C, D11], [np.zeros((r, n)), np.eye(r)]])
        Th = T.conj().T @ Pi @ T
        Q, S, R = Th[:n, :n], Th[:n, n:], Th[n:, n:]
        H = np.block([[A, np.zeros((n, n)), B],
                      [-Q, -A.conj().T, -S],
                      [S.conj().T, B.conj().T, R]])
        E = scipy.linalg.block_diag(np.eye(2 * n), np.zeros((r, r)))
        lam = scipy.linalg.eigvals(H, E)
        lam = lam[np.isfinite(lam)]
        rho = max(1.0, np.abs(np.linalg.eigvals(A)).max())
        near = lam[np.abs(lam.real) <= 1e-2 * np.abs(lam) + 1e-6 * rho]
        w = near.imag
        return np.unique(np.maximum(w[w >= -1e-9 * rho], 0.0))


def frequency_grid(A: np.ndarray, points: int) -> np.ndarray:
    """Frequencies [rad/s]: 0, a log grid over the loop's poles, and each pole's peak region.

    Parameters
    ----------
    A : numpy.ndarray
        The loop's state matrix [1/s].
    points : int
        Points of the logarithmic part (a decade beyond the poles each way).

    Returns
    -------
    numpy.ndarray
        The sorted grid, seven points about each pole pair added.
    """
    lam = np.linalg.eigvals(A)
    mag = np.abs(lam[np.abs(lam) > 0])
    lo, hi = (mag.min() / 10, mag.max() * 10) if mag.size else (0.1, 1e3)
    out = [0.0] + list(np.geomspace(lo, hi, max(points, 2)))
    for p in lam[lam.imag > 0]:
        z = min(1.0, -p.real / abs(p)) if abs(p) else 1.0
        out += [p.imag * (1 + z * k) for k in (-2, -1, -0.5, 0, 0.5, 1, 2) if 1 + z * k > 0]
    return np.unique(np.asarray(out))


def grid_mu(ch: MuChannel, grid: np.ndarray, first=None,
            floor: float = 0.0) -> tuple[float, float | None]:
    """The largest D-G mu bound over the grid and its frequency.

    A frequency whose scaled norm (an upper bound of its D-G bound) is below
    the largest bound found so far is skipped, as is one whose LMI is
    feasible at that level. ``first`` (a grid frequency, the likely peak) is
    bounded first. Bounds below ``floor`` are not needed: where every
    frequency is proven below it, the result is ``(floor, None)`` without
    bisecting any.

    Parameters
    ----------
    ch : MuChannel
        The channel.
    grid : numpy.ndarray
        Frequencies [rad/s].
    first : float, optional
        The frequency [rad/s] to bound first.
    floor : float
        The least bound of interest [-].

    Returns
    -------
    bound : float
        The largest bound [-] (or ``floor``).
    where : float or None
        Its frequency [rad/s] (None: every frequency below ``floor``).
    """
    sig = np.array([ch.scaled_norm(w) for w in grid])
    best, where = float(floor), None
    order = list(np.argsort(-sig))
    if first is not None:
        i = int(np.argmin(np.abs(grid - first)))
        order.remove(i)
        order.insert(0, i)
    for i in order:
        if sig[i] <= best:
            break
        if best > 0 and ch.solve(grid[i], best * (1 + 1e-9)) is not None:
            continue
        best, where = ch.mu_bound(grid[i], best), float(grid[i])
    return best, where


class Missed(Exception):
    """The Hamiltonian test missed a sign change of the inequality (at ``args[0]`` rad/s)."""


def walk(ch: MuChannel, cert, tau, w0):
    """From ``w0`` upwards: the last frequency the certificate proves and where it fails.

    Between two singular frequencies of the Hamiltonian pencil the
    inequality keeps its sign; it is checked at each and between them. A
    sign change is located by bisection; it must lie within 1e-6 (relative)
    of a singular frequency of the pencil.

    Parameters
    ----------
    ch : MuChannel
        The channel.
    cert : tuple of numpy.ndarray
        ``(D, G)``.
    tau : float
        ``gamma^2``.
    w0 : float
        The start [rad/s], where the certificate holds.

    Returns
    -------
    r : float
        The inequality holds on ``[w0, r]`` [rad/s].
    fail : float or None
        Where it fails just above [rad/s]; None: it holds up to infinity,
        ``R = Phi(inf) < 0`` included.

    Raises
    ------
    Missed
        If a sign change lies at no singular frequency of the pencil (the
        test cannot be trusted there).
    """
    D, G = cert
    cands = ch.crossings(D, G, tau)

    def neg(w):
        return ch.negative(w, D, G, tau)

    def change(a, b):
        """``a`` proven, ``b`` not: where the proof ends; a true sign change must be the pencil's."""
        lo, hi = a, b
        for _ in range(200):
            if hi - lo <= 1e-13 * hi:
                break
            m = 0.5 * (lo + hi)
            lo, hi = (m, hi) if neg(m) else (lo, m)
        # below the margin but still negative: no singular frequency need be near
        if ch.top(hi, D, G, tau) >= 0 and not np.any(np.abs(cands - hi) <= 1e-6 * max(hi, 1.0)):
            raise Missed(hi)
        return lo, hi

    a = w0
    for c in cands[cands > w0]:
        mid = 0.5 * (a + c)
        if not neg(mid):
            return change(a, mid)
        if not neg(c):
            return change(mid, c)
        a = c
    last = a
    for w in (2 * a + 1.0, 10 * (a + 1.0), 1e3 * (a + 1.0)):
        if not neg(w):
            return change(last, w)
        last = w
    if not neg(np.inf):
        raise Missed(np.inf)
    return np.inf, None


def holds_on(ch: MuChannel, cert, tau, a: float, b: float) -> bool:
    """Whether the certificate's inequality holds on the whole of ``[a, b]``.

    Parameters
    ----------
    ch : MuChannel
        The channel.
    cert : tuple of numpy.ndarray
        ``(D, G)``.
    tau : float
        ``gamma^2``.
    a, b : float
        The interval [rad/s].

    Returns
    -------
    bool
        At both ends, at each singular frequency of the pencil between and
        between each two.
    """
    D, G = cert
    pts = [a] + [c for c in ch.crossings(D, G, tau) if a < c < b] + [b]
    for x, y in zip(pts[:-1], pts[1:]):
        if not (ch.negative(x, D, G, tau) and ch.negative(0.5 * (x + y), D, G, tau)):
            return False
    return ch.negative(b, D, G, tau)


def certify(ch: MuChannel, gamma0: float, max_intervals: int, ceiling: float = math.inf):
    """Cover [0, inf] with D-G certificates at one level ``gamma`` >= ``gamma0``.

    Each certificate is solved with room, at ``gamma / (1 + room/2)``, so
    that it holds on a band about its frequency, not a sliver; where none
    exists the level is raised to the mu bound there with room (and by the
    climb since the last raise, in case the peak lies further on). The
    certificates found before stay valid at a higher level (``Phi``
    decreases as gamma grows).

    Parameters
    ----------
    ch : MuChannel
        The channel.
    gamma0 : float
        The starting level [-].
    max_intervals : int
        The most certificates.
    ceiling : float
        The level [-] not to exceed: a raise above it ends the walk (no proof
        at the ceiling).

    Returns
    -------
    gamma : float or None
        The level certified on the whole axis [-]; None on failure.
    switches : tuple of float
        The frequencies [rad/s] where one certificate hands over to the next.
    reason : str or None
        Why it failed (None on success).
    """
    if not hurwitz(ch.A)[0]:
        return None, (), "the LFT's nominal loop is not asymptotically stable"
    gamma = gamma0
    w, prev, switches = 0.0, None, []
    lam = np.abs(np.linalg.eigvals(ch.A))
    first = 0.1 * (lam[lam > 0].min() if np.any(lam > 0) else 1.0)
    ahead = 0.5  # the second frequency of a certificate, w (1 + ahead) [-]
    for _ in range(max_intervals):
        inner = gamma / (1 + LEVEL_ROOM / 2)
        # one certificate for w and a frequency ahead (it then holds on a wider band)
        cert = ch.solve([w, w * (1 + ahead) if w > 0 else first], inner)
        ahead = 2 * ahead if cert is not None else max(ahead / 4, 1e-4)
        if cert is None:
            cert = ch.solve(w, inner)
        if cert is None:  # a peak above the level between grid points: raise the level
            mu = ch.mu_bound(w, inner)
            gamma = max(gamma, mu * (1 + LEVEL_ROOM) + max(0.0, mu - inner))
            if gamma > ceiling:
                return None, (), (f"the mu bound at {w:.6g} rad/s, {mu:.6g}, leaves no room "
                                  f"below the level {ceiling:.6g}")
            cert = ch.solve(w, gamma / (1 + LEVEL_ROOM / 2))
            if cert is None:
                return None, (), f"no D-G certificate found at {w:.6g} rad/s"
        tau = gamma ** 2
        if prev is not None and not holds_on(ch, cert, tau, prev, w):
            return None, (), (f"the certificates found at {w:.6g} rad/s and below do not "
                              f"overlap")
        try:
            r, fail = walk(ch, cert, tau, w)
        except Missed as miss:
            return None, (), (f"the Hamiltonian test missed a sign change of the D-G "
                              f"inequality near {miss.args[0]:.6g} rad/s")
        if fail is None:
            return gamma, tuple(switches), None
        switches.append(float(fail))
        prev, w = r, fail
    return None, (), (f"{max_intervals} certificates did not cover the frequency axis "
                      f"(max_intervals)")


#: The bound on the entries of D and G of a gain certificate (the performance channel's d is 1).
GAIN_SCALING_BOUND = 1e6
#: Strictness of the gain SDP's inequality [-] (the matrices are normalized to about 1).
_GAIN_STRICT = 0.0


def _gain_margin(nM, D, G, tau):
    """The rounding margin of :func:`gain_levels`' inequality, as :meth:`MuChannel.phi`'s."""
    nD = max(np.linalg.norm(D, 2), 1.0)
    return 1e-9 * (nD * (nM ** 2 + tau) + 2 * np.linalg.norm(G, 2) * nM)


def _gain_form(Mw, D, G):
    """``Mw^H D~ Mw + j (G~ Mw - Mw^H G~) - diag(D, 0)`` (Hermitian part), stacked over ``Mw``."""
    r = D.shape[0]
    Dt = scipy.linalg.block_diag(D, np.ones((1, 1))).astype(complex)
    Gt = scipy.linalg.block_diag(G, np.zeros((1, 1))).astype(complex)
    MH = np.conj(np.swapaxes(Mw, -1, -2))
    P = MH @ Dt @ Mw + 1j * (Gt @ Mw - MH @ Gt)
    P[..., :r, :r] -= D
    return (P + np.conj(np.swapaxes(P, -1, -2))) / 2


def gain_levels(Mw, D, G, norms=None) -> np.ndarray:
    """The least verified ``gamma^2`` a fixed (D, G) proves for the worst gain, at each ``Mw``.

    ``Mw = [[M11, m12], [m21, m22]]`` (``M11`` on the ``r`` uncertainty
    channels, the last row and column the performance channel): for every
    ``Delta`` of the structure with ``|delta_i| <= 1``, ``|F_u(Mw, Delta)| <
    gamma`` follows (main loop theorem with the D-G bound) when ``Mw^H D~
    Mw + j (G~ Mw - Mw^H G~) - diag(D, gamma^2) < 0``, ``D~ = diag(D, 1)``,
    ``G~ = diag(G, 0)``. Writing the first terms ``P = [[P11, p12], [p21,
    p22]]``, that holds iff ``P11 < 0`` and ``gamma^2 > p22 - p21 P11^-1
    p12`` (Schur complement); the level returned is that value with a
    rounding margin ``eps`` (``P - diag(0, gamma^2) < -eps I`` exactly, with
    ``eps`` 1e-9 of the terms' size), re-checked by its eigenvalues.

    Parameters
    ----------
    Mw : numpy.ndarray
        ``(..., r + 1, r + 1)`` complex matrices.
    D, G : numpy.ndarray
        A certificate: ``D`` > 0 and ``G`` Hermitian, ``r x r``, block
        diagonal in the structure.
    norms : numpy.ndarray, optional
        ``||Mw||_2`` per matrix (computed when not given).

    Returns
    -------
    numpy.ndarray
        ``gamma^2`` per matrix (shape ``Mw.shape[:-2]``); ``inf`` where
        the certificate proves no level (``P11`` not below the margin, or
        the check fails).
    """
    Mw = np.asarray(Mw, dtype=complex)
    shape = Mw.shape[:-2]
    Mw = Mw.reshape((-1,) + Mw.shape[-2:])
    nM = np.linalg.norm(Mw, 2, axis=(-2, -1)) if norms is None else \
        np.asarray(norms, dtype=float).reshape(-1)
    r = D.shape[0]
    P = _gain_form(Mw, D, G)
    P11, p12, p22 = P[..., :r, :r], P[..., :r, r:], P[..., r, r].real
    # a first level, to size the margin, then the level with the margin eps
    top = np.linalg.eigvalsh(P11)[..., -1]
    s0 = np.full(p22.shape, np.inf)
    ok = top < 0
    if np.any(ok):
        x = np.linalg.solve(P11[ok], p12[ok])
        s0[ok] = p22[ok] - np.real(np.conj(np.swapaxes(p12[ok], -1, -2)) @ x)[..., 0, 0]
    eps = _gain_margin(nM, D, G, 2 * np.maximum(np.where(ok, s0, 0.0), 0.0)) * 2
    ok &= top < -eps
    tau = np.full(p22.shape, np.inf)
    if np.any(ok):
        A11 = P11[ok] + eps[ok][:, None, None] * np.eye(r)
        x = np.linalg.solve(A11, p12[ok])
        t = p22[ok] + eps[ok] - np.real(np.conj(np.swapaxes(p12[ok], -1, -2)) @ x)[..., 0, 0]
        tau[ok] = np.maximum(t * (1 + 1e-12), 0.0) + 1e-300
    # the check: every eigenvalue below minus the margin at that level
    fin = np.isfinite(tau)
    if np.any(fin):
        X = P[fin].copy()
        X[..., r, r] -= tau[fin]
        bad = np.linalg.eigvalsh(X)[..., -1] >= -_gain_margin(nM[fin], D, G, tau[fin])
        tau[np.flatnonzero(fin)[bad]] = np.inf
    return tau.reshape(shape)


class GainLMI:
    """The worst gain over a block structure at one frequency, as one SDP (compiled once).

    For ``Mw`` as in :func:`gain_levels`: minimize ``t = gamma^2`` over
    ``D`` > 0, ``G`` Hermitian (block diagonal, ``G`` zero on the complex
    blocks), in the Schur form ``[[j (G~ Mw - Mw^H G~) - diag(D, t), Mw^H
    D~], [D~ Mw, -D~]] < 0`` (linear in D, G, t, with ``Mw`` a parameter).

    Parameters
    ----------
    blocks : sequence of (int, str)
        ``(r_i, kind)`` per uncertainty block, as for :class:`MuChannel`.

    Raises
    ------
    ValueError
        For a block of size below 1 or an unknown kind.
    """

    def __init__(self, blocks):
        blocks = [(int(k), str(kind)) for k, kind in blocks]
        bad = [b for b in blocks if b[0] < 1 or b[1] not in BLOCK_KINDS]
        if bad:
            raise ValueError(f"every block must be (size >= 1, kind in {BLOCK_KINDS}), got "
                             f"{bad}")
        self.mult = [k for k, _ in blocks]
        self.kinds = [kind for _, kind in blocks]
        self.r = int(sum(self.mult))
        self._solvers = {}

    def _compile(self):
        cp = import_cvxpy()
        n = self.r + 1
        Mp = cp.Parameter((n, n), complex=True)
        t = cp.Variable(nonneg=True)
        Ds = [cp.Variable((k, k), hermitian=True) for k in self.mult]
        Gs = [cp.Variable((k, k), hermitian=True) if kind == "real" else None
              for k, kind in zip(self.mult, self.kinds)]
        bound = GAIN_SCALING_BOUND
        cons = []
        for k, d, g in zip(self.mult, Ds, Gs):
            cons += [d >> 1e-6 * np.eye(k), d << bound * np.eye(k)]
            if g is not None:
                cons += [g << bound * np.eye(k), g >> -bound * np.eye(k)]
        one = cp.Constant(np.ones((1, 1)))
        sizes = self.mult + [1]
        Dt = _cp_block_diag(cp, Ds + [one], sizes)
        Gt = _cp_block_diag(cp, Gs + [None], sizes)
        Dr_t = _cp_block_diag(cp, Ds + [cp.reshape(t, (1, 1), order="C")], sizes)
        X = cp.bmat([[1j * (Gt @ Mp - Mp.H @ Gt) - Dr_t, Mp.H @ Dt], [Dt @ Mp, -Dt]])
        cons.append((X + X.H) / 2 << -_GAIN_STRICT * np.eye(2 * n))
        return cp, cp.Problem(cp.Minimize(t), cons), Mp, t, Ds, Gs

    def solve(self, Mw):
        """The SDP's (D, G) at one ``Mw``, with its verified level; None if the solver finds none.

        Parameters
        ----------
        Mw : numpy.ndarray
            The ``(r + 1) x (r + 1)`` complex matrix.

        Returns
        -------
        tuple or None
            ``(D, G, t, tau)``: the certificate, the solver's ``gamma^2``
            and the verified one of :func:`gain_levels` (finite); None when
            the solver fails or its certificate proves no level.

        Raises
        ------
        ImportError
            If cvxpy (with CLARABEL) is missing.
        """
        def assign(compiled):
            compiled[2].value = np.asarray(Mw, dtype=complex)

        def read(compiled):
            _, _, _, t, Ds, Gs = compiled
            if t.value is None or any(d.value is None for d in Ds):
                return None
            D = scipy.linalg.block_diag(*[np.asarray(d.value) for d in Ds]).astype(complex)
            G = scipy.linalg.block_diag(*[np.asarray(g.value) if g is not None else
                                          np.zeros((k, k)) for k, g in zip(self.mult, Gs)])
            return D, G, float(t.value)

        sol = _solve_compiled(("gain", tuple(self.mult), tuple(self.kinds)), self._compile,
                              self._solvers, assign, read)
        if sol is None:
            return None
        D, G, t_value = sol
        D, G = (D + D.conj().T) / 2, (G.astype(complex) + G.conj().T) / 2
        if np.linalg.eigvalsh(D).min() <= 1e-12 * np.linalg.norm(D, 2):
            return None
        tau = float(gain_levels(Mw, D, G))
        if not math.isfinite(tau):
            return None
        return D, G, t_value, tau
