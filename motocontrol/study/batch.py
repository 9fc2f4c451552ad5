"""Many parameter sets at once: stacked matrices, modes and exact steady states.

A :class:`ModelBatch` holds N parameter sets (a pandas DataFrame, a mapping
of arrays, or a list of :class:`~motocontrol.MotorcycleParameters`) and their
models as stacked arrays, ``M``, ``C``, ``K`` of shape (N, 10, 10), built
from the same energy elements as :func:`~motocontrol.build_model`
(:func:`~motocontrol.model.energy_elements` with one value per set). Its
results are those of the single-model functions row by row (tested to 1e-9):

* :meth:`ModelBatch.modal_frequencies` and :meth:`ModelBatch.damping_ratios`,
  the columns of :func:`~motocontrol.modal_table`;
* :meth:`ModelBatch.frf`, the exact frequency response
  (:func:`~motocontrol.frf_array`);
* :meth:`ModelBatch.steady_state` and :meth:`ModelBatch.steady_state_rms`,
  the exact steady state under periodic excitations at many speeds
  (:func:`~motocontrol.steady_state_sweep`).

Why by hand
-----------
numpy's linear algebra is batched (``eigvalsh``, ``eig``, ``solve`` on
stacks), but no library evaluates the frequency response of N different
second-order systems at N x S different frequencies: python-control and
scipy take one system at a time, which is what a loop over
:func:`~motocontrol.build_model` costs. The batch diagonalizes each
uncoupled block of each set once (a stacked ``numpy.linalg.eig``) and sums
the modal terms for all sets and frequencies in one array expression; where
a modal sum would cancel (where the sum of the terms' magnitudes exceeds
``MODAL_CANCELLATION_LIMIT`` = 10 times the set's peak over the requested
frequencies: far above a block's fastest mode, or a channel that passes
through the chassis near a zero)
or a block's eigenvectors are ill-conditioned, those entries are solved
directly, as :func:`~motocontrol.frf_array` does.

Validation
----------
Every row is checked as :class:`~motocontrol.MotorcycleParameters` and
:func:`~motocontrol.build_model` check one set (vectorized); the first row
that fails raises that set's own error, prefixed with the row (its position
and, for a DataFrame, its index label), and nothing is returned.
"""

from __future__ import annotations

import dataclasses
import functools
import numbers
from collections.abc import Mapping, Sequence
from types import SimpleNamespace

import numpy as np
import scipy.optimize
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

from .._validate import check_memory, check_names, check_speed, real_array
from ..excitation import as_excitation_list
from ..limits import MODAL_CANCELLATION_LIMIT, MODAL_COND_LIMIT
from ..model import (OUTPUT_FIELDS, build_model, energy_elements, output_map,
                     suspension_coefficients)
from ..parameters import PARAMETER_INFO, MotorcycleParameters
from ..signals import COORDINATES, FORCE_INPUTS, GROUND_INPUTS, INPUTS
from .loops import LoopBatch
from .steady import BatchSteadyState

__all__ = ["ModelBatch", "BatchPlant", "close_loops"]

_FIELDS = tuple(f.name for f in dataclasses.fields(MotorcycleParameters))
#: Memory a parameter set of a batch holds [bytes] (its matrices, output maps and
#: eigen-decompositions: about 20 kB measured, with room for the work arrays).
_BYTES_PER_SET = 40_000
_REQUIRED = tuple(f.name for f in dataclasses.fields(MotorcycleParameters)
                  if f.default is dataclasses.MISSING)
_DEFAULTS = {f.name: f.default for f in dataclasses.fields(MotorcycleParameters)
             if f.default is not dataclasses.MISSING}

# Relative accuracy to which the slowest eigenvalue must be resolved, as for
# one model (MotorcycleModel's resolution check).
_RESOLUTION = 1e-4
# Entries of the (rows, frequencies, modes) intermediates of one chunk of
# rows: about 4 MB of complex numbers, so that they stay in the cache.
_CHUNK_ENTRIES = 1 << 18
# Bytes of line responses a batch keeps for its later steady states (the
# oldest go first): excitations of one kind, wheel and line at the same
# speeds share their responses, whatever their amplitudes.
_LINE_CACHE_BYTES = 1 << 28


@functools.lru_cache(maxsize=None)
def _output_names(coupling: str) -> tuple[str, ...]:
    """Every output name of the model, in :func:`~motocontrol.model.output_map` order."""
    return output_map(SimpleNamespace(**{f: 0.0 for f in OUTPUT_FIELDS}),
                      suspension_coefficients(SimpleNamespace(b=0.5, p=1.0), coupling)).names


def _column(name: str, value, labels) -> np.ndarray:
    """One parameter column as float64 (n,), or the error of its first bad row."""
    if isinstance(value, (list, tuple)):
        # a Python sequence: each element's own type counts (numpy would turn
        # True into 1.0 and a mixture with a string into strings)
        arr = np.empty(len(value), object)
        arr[:] = value
    else:
        arr = np.asarray(value)
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ValueError(f"parameter '{name}' must be one value per parameter set (a 1-D "
                         f"column), got shape {arr.shape}")
    if arr.dtype.kind in "iuf":
        return arr.astype(float)
    if arr.dtype.kind == "O" and all(type(v) in (float, int) for v in arr.tolist()):
        try:
            return arr.astype(float)
        except OverflowError:
            pass  # an integer beyond the float range: named below
    # booleans, complex numbers, strings, objects (huge integers): the first
    # row whose value one parameter set refuses raises that set's error
    for i, v in enumerate(arr.tolist()):
        info = PARAMETER_INFO[name]
        where = _row_text(i, labels)
        if isinstance(v, bool) or not isinstance(v, numbers.Real):
            raise TypeError(f"{where}: parameter '{name}' ({info.description}) [{info.unit}] "
                            f"must be a real number, got {type(v).__name__} {v!r}")
        try:
            float(v)
        except OverflowError:
            raise ValueError(f"{where}: parameter '{name}' ({info.description}) [{info.unit}] "
                             f"must be finite, got an integer too large for a floating-point "
                             f"number (accepted: {info.bounds_text})") from None
    return np.array([float(v) for v in arr.tolist()])


def _row_text(i: int, labels) -> str:
    if labels is None or labels[i] == i:
        return f"parameter set {i}"
    return f"parameter set {i} (index {labels[i]!r})"


@dataclasses.dataclass(frozen=True)
class BatchPlant:
    """The ride subsystem of every set of a batch as stacked state-space matrices.

    Row ``i`` is :meth:`~motocontrol.MotorcycleModel.ride_state_space` of
    the batch's model ``i`` (position road input): ``x' = A x + B u``,
    ``y = C x + D u``.

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        Shapes (N, 12, 12), (N, 12, n_in), (N, n_out, 12), (N, n_out, n_in), SI units.
    inputs, outputs, states : tuple of str
        The signal names, in the order of the columns and rows.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    inputs: tuple
    outputs: tuple
    states: tuple


class ModelBatch:
    """N motorcycle models, vectorized over the parameter sets.

    Parameters
    ----------
    params : pandas.DataFrame, mapping of str to array_like, or sequence of MotorcycleParameters
        The parameter sets: one column (or key) per
        :class:`~motocontrol.MotorcycleParameters` field, one row per set; a
        scalar in a mapping applies to every set. Fields that
        ``MotorcycleParameters`` defaults (the tire dampings, ``x_saddle``)
        may be left out.
    base : MotorcycleParameters, optional
        Fields the table leaves out are taken from it (e.g. a table of the
        varied fields only, around ``MotorcycleParameters.paper()``).
    coupling : {"paper", "absolute"}
        Form of Eq 10 (:func:`~motocontrol.build_model`).

    Attributes
    ----------
    coupling : str
        The Eq 10 form.
    M, C, K : numpy.ndarray
        Mass, damping and stiffness matrices, shape (N, 10, 10), read-only.
    K_w, C_w : numpy.ndarray
        Ground-input stiffness and damping maps, shape (N, 10, 4).
    B_f : numpy.ndarray
        Force-input map, shape (N, 10, 6).

    Raises
    ------
    TypeError
        For an unknown field, a missing field without ``base``, or a value
        that is not a real number (naming the row and the field).
    ValueError
        For columns of different lengths, an empty table, or a row that
        :class:`~motocontrol.MotorcycleParameters` or
        :func:`~motocontrol.build_model` refuses (that set's error, prefixed
        with the row).

    Examples
    --------
    >>> import numpy as np
    >>> import motocontrol as mc
    >>> P = mc.MotorcycleParameters.paper()
    >>> batch = mc.ModelBatch({"k_tvf": P.k_tvf * np.array([0.9, 1.0, 1.1])}, base=P)
    >>> len(batch), batch.K.shape
    (3, (3, 10, 10))
    >>> batch.modal_frequencies()[1, :2].round(2)     # the paper's set: Table 1
    array([1.87, 2.67])
    """

    def __init__(self, params, *, base: MotorcycleParameters | None = None,
                 coupling: str = "paper"):
        if base is not None and not isinstance(base, MotorcycleParameters):
            raise TypeError(f"base must be a MotorcycleParameters, got {type(base).__name__}")
        raw, labels = self._raw_columns(params)
        unknown = set(raw) - set(_FIELDS)
        if unknown:
            raise TypeError(f"unknown parameter(s) {sorted(unknown)} in the batch; known "
                            f"parameters are: {', '.join(_FIELDS)}")
        missing = [f for f in _REQUIRED if f not in raw]
        if missing and base is None:
            raise TypeError(f"the batch lacks the parameter(s) {missing}; give them as "
                            f"columns or pass base=MotorcycleParameters(...) for the fields "
                            f"that do not vary")
        lengths = {k: np.shape(v)[0] for k, v in raw.items() if np.ndim(v) == 1}
        if len(set(lengths.values())) > 1:
            raise ValueError(f"the parameter columns differ in length: {lengths}")
        n = next(iter(lengths.values())) if lengths else 1
        if n == 0:
            raise ValueError("the batch is empty: give at least one parameter set")
        check_memory(n * _BYTES_PER_SET, f"a batch of {n} parameter sets",
                     "split it into batches of fewer sets (a Monte Carlo does, chunk_size)")
        if labels is not None and len(labels) != n:
            labels = None
        self._labels = labels
        cols = {}
        for f in _FIELDS:
            if f in raw:
                col = _column(f, raw[f], labels)
            else:
                col = np.array([getattr(base, f) if base is not None else _DEFAULTS[f]], float)
            cols[f] = np.broadcast_to(col, (n,)).copy()
            cols[f].setflags(write=False)
        self._cols = cols
        self._n = n
        self._validate_rows()
        self.coupling = coupling
        self._assemble(coupling)

    # ----------------------------------------------------------- construction
    @staticmethod
    def _raw_columns(params):
        try:
            import pandas as pd
        except ImportError:  # pragma: no cover - pandas is a dependency
            pd = None
        if pd is not None and isinstance(params, pd.DataFrame):
            names = [str(k) for k in params.columns]
            repeated = sorted({k for k in names if names.count(k) > 1})
            if repeated:
                raise ValueError(f"params: each parameter must be one column, got "
                                 f"{', '.join(map(repr, repeated))} more than once")
            labels = list(params.index)
            return {str(k): v.to_numpy() for k, v in params.items()}, labels
        if isinstance(params, Mapping):
            if not params:
                raise ValueError("the batch is empty: a mapping of parameter columns needs at "
                                 "least one column (for the base set alone, pass [base])")
            return {str(k): v for k, v in params.items()}, None
        if isinstance(params, MotorcycleParameters):
            params = [params]
        if isinstance(params, Sequence) and not isinstance(params, (str, bytes)):
            items = list(params)
            for i, p in enumerate(items):
                if not isinstance(p, MotorcycleParameters):
                    raise TypeError(f"parameter set {i} must be a MotorcycleParameters, got "
                                    f"{type(p).__name__}")
            if not items:
                raise ValueError("the batch is empty: give at least one parameter set")
            return {f: np.array([getattr(p, f) for p in items]) for f in _FIELDS}, None
        raise TypeError(f"params must be a pandas DataFrame, a mapping of parameter name to "
                        f"values, or a list of MotorcycleParameters, got {type(params).__name__}")

    def _raise_row(self, i: int, fallback: str) -> None:
        """Raise row i's own error (as one parameter set or one model), prefixed."""
        where = _row_text(i, self._labels)
        try:
            params = self.params(i)
            if hasattr(self, "coupling"):
                build_model(params, coupling=self.coupling)
        except (TypeError, ValueError) as err:
            raise type(err)(f"{where}: {err}") from None
        raise ValueError(f"{where}: {fallback}")

    def _validate_rows(self) -> None:
        c = self._cols
        bad = np.zeros(self._n, bool)
        for f in _FIELDS:
            info = PARAMETER_INFO[f]
            v = c[f]
            ok = np.isfinite(v)
            if info.rule == "positive":
                ok &= v > 0
            elif info.rule == "nonnegative":
                ok &= v >= 0
            if info.bounds is not None:
                ok &= (v >= info.bounds[0]) & (v <= info.bounds[1])
            bad |= ~ok
        b, p, x = c["b"], c["p"], c["x_saddle"]
        bad |= ~((0.0 < b) & (b < p))
        bad |= ~((-b <= x) & (x <= p - b))
        if bad.any():
            self._raise_row(int(np.argmax(bad)), "the parameter set is refused")

    def _assemble(self, coupling: str) -> None:
        n, nc, ng = self._n, len(COORDINATES), len(GROUND_INPUTS)
        P = SimpleNamespace(**self._cols)
        elements = energy_elements(P, coupling)
        M, C, K = (np.zeros((n, nc, nc)) for _ in range(3))
        K_w, C_w = np.zeros((n, nc, ng)), np.zeros((n, nc, ng))
        with np.errstate(over="ignore", invalid="ignore"):
            for e in elements:
                # an element touches one to four coordinates: update only those
                nz = np.flatnonzero(np.any(np.reshape(e.a, (-1, nc)) != 0, axis=0))
                an = np.broadcast_to(e.a[..., nz], (n, nz.size))
                v = np.broadcast_to(e.value, (n,))[:, None, None]
                outer = v * an[:, :, None] * an[:, None, :]
                sq = (slice(None), nz[:, None], nz[None, :])
                if e.kind == "inertia":
                    M[sq] += outer
                    continue
                gz = np.flatnonzero(np.any(np.reshape(e.g, (-1, ng)) != 0, axis=0))
                target, target_w = (K, K_w) if e.kind == "spring" else (C, C_w)
                target[sq] += outer
                if gz.size:
                    g = np.broadcast_to(e.g[..., gz], (n, gz.size))
                    target_w[:, nz[:, None], gz[None, :]] += v * an[:, :, None] * g[:, None, :]
        susp = {s: np.broadcast_to(a, (n, nc)) for s, a in
                suspension_coefficients(P, coupling).items()}
        B_f = np.zeros((n, nc, len(FORCE_INPUTS)))
        idx = {c: i for i, c in enumerate(COORDINATES)}
        for s in ("r", "f"):
            B_f[:, idx[f"z_t{s}"], FORCE_INPUTS.index(f"F_t{s}")] = 1.0
            B_f[:, idx[f"phi_t{s}"], FORCE_INPUTS.index(f"T_t{s}")] = 1.0
            B_f[:, :, FORCE_INPUTS.index(f"u_{s}")] = susp[s]
        finite = np.ones(n, bool)
        for a in (M, C, K, K_w, C_w):
            finite &= np.isfinite(a).all(axis=(1, 2))
        if not finite.all():
            self._raise_row(int(np.argmin(finite)), "the model matrices came out non-finite")
        for a in (M, C, K, K_w, C_w, B_f):
            a.setflags(write=False)
        self.M, self.C, self.K = M, C, K
        self.K_w, self.C_w, self.B_f = K_w, C_w, B_f
        self._susp = susp
        self._maps: dict = {}
        self._residues: dict = {}
        self._line_cache: dict = {}  # (input, outputs, wheel, multiple, speeds) -> (N, S, out)
        self._diagonal_mass = not np.any(M - np.einsum("nii->ni", M)[:, :, None]
                                         * np.eye(nc)[None])
        self._output_names = _output_names(coupling)
        self._blocks = self._diagonalize()
        self._undamped()
        self._check_resolvable()

    def _undamped(self) -> None:
        """Undamped eigenvalues w^2 and M-normalised shapes of every set (stacked).

        Block by block (the blocks of :meth:`_diagonalize`, which M and K
        share), ``K_b phi = w^2 M_b phi`` as the symmetric problem
        ``L^-1 K_b L^-T`` with ``M_b = L L^T``; then sorted per set.
        """
        n, nc = self._n, len(COORDINATES)
        w2 = np.empty((n, nc))
        phi = np.zeros((n, nc, nc))
        col = 0
        for b in self._blocks:
            if self._diagonal_mass:
                Li = np.einsum("ni,ij->nij", 1.0 / np.sqrt(np.einsum("nii->ni", b.Mb)),
                               np.eye(b.idx.size))
            else:
                Li = np.linalg.inv(np.linalg.cholesky(b.Mb))  # M > 0
            Kt = Li @ b.Kb @ np.swapaxes(Li, 1, 2)
            wb, y = np.linalg.eigh(0.5 * (Kt + np.swapaxes(Kt, 1, 2)))
            k = b.idx.size
            w2[:, col:col + k] = wb
            phi[:, b.idx, col:col + k] = np.swapaxes(Li, 1, 2) @ y  # phi^T M phi = I
            col += k
        order = np.argsort(w2, axis=1, kind="stable")
        self._w2 = np.take_along_axis(w2, order, axis=1)
        self._phi = np.take_along_axis(phi, order[:, None, :], axis=2)

    def _diagonalize(self) -> tuple:
        """Per uncoupled block: coordinates, eigenvalues, vectors (stacked over sets)."""
        pattern = ((self.M != 0) | (self.C != 0) | (self.K != 0)).any(axis=0)
        ncomp, comp = connected_components(csr_matrix(pattern), directed=False)
        blocks = []
        for b in range(ncomp):
            idx = np.flatnonzero(comp == b)
            nb = idx.size
            Mb = self.M[:, idx][:, :, idx]
            Kb = self.K[:, idx][:, :, idx]
            Cb = self.C[:, idx][:, :, idx]
            A = np.zeros((self._n, 2 * nb, 2 * nb))
            A[:, :nb, nb:] = np.eye(nb)
            A[:, nb:, :nb] = -np.linalg.solve(Mb, Kb)
            A[:, nb:, nb:] = -np.linalg.solve(Mb, Cb)
            lam, V = np.linalg.eig(A)
            with np.errstate(all="ignore"):
                Vi = np.linalg.inv(V)
                # 1-norm condition number of the eigenvectors (exact, not an
                # estimate: both norms are column sums)
                cond = (np.abs(V).sum(axis=1).max(axis=1)
                        * np.abs(Vi).sum(axis=1).max(axis=1))
            good = np.isfinite(cond) & (cond < MODAL_COND_LIMIT)
            Vi = np.where(good[:, None, None], Vi, 0.0)
            blocks.append(SimpleNamespace(idx=idx, lam=lam, Vq=V[:, :nb], Vi=Vi[:, :, nb:],
                                          Mb=Mb, Cb=Cb, Kb=Kb, modal=good))
        return tuple(blocks)

    def _check_resolvable(self) -> None:
        limit = _RESOLUTION / np.finfo(float).eps
        w2 = self._w2
        bad = ~((w2[:, 0] > 0) & (w2[:, -1] <= limit * w2[:, 0]))
        mag = np.abs(np.concatenate([b.lam for b in self._blocks], axis=1))
        bad |= ~((mag.min(axis=1) > 0) & (mag.max(axis=1) <= limit * mag.min(axis=1)))
        if bad.any():
            self._raise_row(int(np.argmax(bad)), "its modes are not resolved in double precision")

    # ------------------------------------------------------------- accessors
    def __len__(self) -> int:
        return self._n

    def __repr__(self) -> str:
        return f"ModelBatch({self._n} parameter sets, coupling={self.coupling!r})"

    def params(self, i: int) -> MotorcycleParameters:
        """The parameter set of one row.

        Parameters
        ----------
        i : int
            Row, 0 ... N - 1 (negative counts from the end).

        Returns
        -------
        MotorcycleParameters
            The row's parameters.
        """
        if isinstance(i, bool) or not isinstance(i, numbers.Integral):
            raise TypeError(f"row must be an integer, got {type(i).__name__}")
        if not -self._n <= i < self._n:
            raise IndexError(f"row {i} is outside the batch of {self._n} parameter sets")
        return MotorcycleParameters(**{f: float(self._cols[f][i]) for f in _FIELDS})

    def model(self, i: int):
        """The single model of one row (:func:`~motocontrol.build_model`).

        Parameters
        ----------
        i : int
            Row, 0 ... N - 1.

        Returns
        -------
        MotorcycleModel
            Its model, with the batch's coupling.
        """
        return build_model(self.params(i), coupling=self.coupling)

    def column(self, name: str) -> np.ndarray:
        """One parameter over the sets, shape (N,), read-only.

        Parameters
        ----------
        name : str
            A :class:`~motocontrol.MotorcycleParameters` field.

        Returns
        -------
        numpy.ndarray
            Its values [the field's unit, :data:`~motocontrol.PARAMETER_INFO`].
        """
        (name,) = check_names(name, "parameter", _FIELDS)
        return self._cols[name]

    def to_pandas(self):
        """The parameter sets as a DataFrame, one row per set, one column per field.

        Returns
        -------
        pandas.DataFrame
            Values in SI units; the index is the input table's index, if it
            had one.
        """
        import pandas as pd

        return pd.DataFrame({f: self._cols[f] for f in _FIELDS},
                            index=self._labels if self._labels is not None else None)

    @property
    def output_names(self) -> tuple[str, ...]:
        """Every output name, in the order of :attr:`MotorcycleModel.output_names`."""
        return self._output_names

    def _output_map(self, outputs: tuple):
        """The second-order output map of some outputs, (N, n_out, ...) arrays (cached)."""
        om = self._maps.get(outputs)
        if om is None:
            P = SimpleNamespace(**self._cols)
            om = self._maps[outputs] = output_map(P, self._susp, names=outputs)
        return om

    # ---------------------------------------------------------------- modes
    def modal_frequencies(self) -> np.ndarray:
        """Undamped natural frequencies [Hz] of every set, shape (N, 10), ascending per row.

        The column ``frequency_hz`` of :func:`~motocontrol.modal_table`
        (``K phi = w^2 M phi``), by a stacked symmetric eigen-solver on
        ``L^-1 K L^-T`` with ``M = L L^T``.

        Returns
        -------
        numpy.ndarray
            Frequencies [Hz].
        """
        return np.sqrt(np.clip(self._w2, 0.0, None)) / (2 * np.pi)

    def mode_shapes(self) -> np.ndarray:
        """Undamped mode shapes of every set, shape (N, 10, 10), read-only.

        Column ``j`` of row ``i`` is the shape of mode ``j`` (the order of
        :meth:`modal_frequencies`) over :data:`~motocontrol.COORDINATES`,
        normalised to unit modal mass, ``phi^T M phi = I``.

        Returns
        -------
        numpy.ndarray
            The shapes [coordinate unit per sqrt(kg)].
        """
        phi = self._phi.view()
        phi.setflags(write=False)
        return phi

    def damping_ratios(self) -> np.ndarray:
        """Damping ratio [-] of each mode, shape (N, 10), in :meth:`modal_frequencies` order.

        As :func:`~motocontrol.modal_table`: the 20 eigenvalues of the state
        matrix are assigned to the 10 undamped modes (each twice) by the
        largest total mass-weighted MAC between the damped eigenvectors and
        the undamped shapes; a conjugate pair gives ``-Re(lambda)/|lambda|``,
        two real (overdamped) eigenvalues ``-(l1 + l2)/(2 sqrt(l1 l2))``.

        Returns
        -------
        numpy.ndarray
            Damping ratios (0 for an undamped mode).

        Raises
        ------
        ValueError
            If a set's overdamped mode has a non-negative real eigenvalue
            (not resolved in double precision), naming the row.
        """
        n, nc = self._n, len(COORDINATES)
        lam = np.concatenate([b.lam for b in self._blocks], axis=1)  # (N, 20)
        psi = np.zeros((n, nc, 2 * nc), complex)
        col = 0
        for b in self._blocks:
            k = b.lam.shape[1]
            psi[:, b.idx, col:col + k] = b.Vq
            col += k
        M, phi = self.M, self._phi
        num = np.abs(np.swapaxes(phi, 1, 2) @ M @ psi) ** 2
        den = np.real(np.einsum("nij,nik,nkj->nj", psi.conj(), M, psi))
        mac = num / (np.einsum("nij,nik,nkj->nj", phi, M, phi)[:, :, None] * den[:, None, :])
        pairs = np.empty((n, nc, 2), int)
        for r in range(n):
            rows, cols = scipy.optimize.linear_sum_assignment(-np.vstack([mac[r], mac[r]]))
            order = np.argsort(rows, kind="stable")
            pairs[r] = cols[order].reshape(2, nc).T
        l1 = np.take_along_axis(lam, pairs[:, :, 0], axis=1)
        l2 = np.take_along_axis(lam, pairs[:, :, 1], axis=1)
        osc = (l1.imag != 0) | (l2.imag != 0)
        ev = np.where(np.abs(l1.imag) >= np.abs(l2.imag), l1, l2)
        with np.errstate(invalid="ignore", divide="ignore"):
            zeta_osc = -ev.real / np.abs(ev)
            zeta_osc = np.where(np.abs(zeta_osc) < 1e-12, 0.0, zeta_osc)
            w = np.sqrt(l1.real * l2.real)
            zeta_over = -(l1.real + l2.real) / (2 * w)
        over_bad = ~osc & ~((l1.real < 0) & (l2.real < 0))
        if over_bad.any():
            r, j = np.argwhere(over_bad)[0]
            raise ValueError(
                f"{_row_text(int(r), self._labels)}: mode {j + 1}: the state matrix gives the "
                f"real eigenvalues {l1[r, j].real:.6g} and {l2[r, j].real:.6g} 1/s, which a "
                f"passive model cannot have; the modes of this set are not resolved in double "
                f"precision")
        return np.where(osc, zeta_osc, zeta_over)

    def ride_plant(self, outputs: Sequence[str]) -> BatchPlant:
        """The ride subsystem of every set, stacked (:class:`BatchPlant`).

        As :meth:`~motocontrol.MotorcycleModel.ride_state_space` of each
        set (the same formulas: ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` on the
        vertical/pitch block, the outputs with ``q''`` eliminated), for
        the closed loops of a population.

        Parameters
        ----------
        outputs : str or sequence of str
            Outputs of the ride block (no torsional coordinate).

        Returns
        -------
        BatchPlant
            The inputs that reach the block (``zg_r, zg_f, e_r, e_f, F_tr,
            F_tf, u_r, u_f``), its 12 states, the outputs.

        Raises
        ------
        ValueError
            For an unknown output or one that involves a torsional
            coordinate, or a set with tread damping (``c_tvr`` or ``c_tvf``
            [N s/m] > 0: its outputs respond to the road rate, which the
            position form does not have).
        """
        outs = check_names(outputs, "output", self.output_names)
        tread = (self._cols["c_tvr"] > 0) | (self._cols["c_tvf"] > 0)
        if tread.any():
            raise ValueError(
                f"{_row_text(int(np.argmax(tread)), self._labels)} has tread damping (c_tvr or "
                f"c_tvf [N s/m] > 0): its outputs respond to the road rate, and the stacked "
                f"ride plant is the position form without it; close that bike with "
                f"control.close_loop (which takes the velocity form), or set c_tvr = c_tvf = 0")
        nc = len(COORDINATES)
        zi = COORDINATES.index("z")
        blk = next(b for b in self._blocks if zi in b.idx)
        idx = blk.idx
        om = self._output_map(tuple(outs))
        others = np.setdiff1d(np.arange(nc), idx)
        touch = [o for k, o in enumerate(outs)
                 if np.any(om.Cq[:, k, others]) or np.any(om.Cv[:, k, others])
                 or np.any(om.Ca[:, k, others])]
        if touch:
            raise ValueError(f"output(s) {touch} involve the torsional coordinates and are not "
                             f"outputs of the ride subsystem")
        n, k = self._n, idx.size
        Mb, Cb, Kb = blk.Mb, blk.Cb, blk.Kb
        if self._diagonal_mass:
            Minv = np.einsum("ni,ij->nij", 1.0 / np.einsum("nii->ni", Mb), np.eye(k))
        else:
            Minv = np.linalg.inv(Mb)
        A = np.zeros((n, 2 * k, 2 * k))
        A[:, :k, k:] = np.eye(k)
        A[:, k:, :k] = -Minv @ Kb
        A[:, k:, k:] = -Minv @ Cb
        forces = np.concatenate([self.K_w, self.B_f], axis=2)[:, idx]  # (N, k, 10)
        reach = [j for j in range(len(INPUTS)) if np.any(forces[:, :, j])]
        Fin = forces[:, :, reach]
        B = np.concatenate([np.zeros((n, k, len(reach))), Minv @ Fin], axis=1)
        Ca = om.Ca[:, :, idx]
        C = np.concatenate([om.Cq[:, :, idx] - Ca @ Minv @ Kb, om.Cv[:, :, idx] - Ca @ Minv @ Cb],
                           axis=2)
        direct = np.concatenate([om.Dw, om.Df], axis=2)[:, :, reach]
        D = direct + Ca @ Minv @ Fin
        states = tuple(COORDINATES[i] for i in idx) + tuple(f"{COORDINATES[i]}_dot" for i in idx)
        for a in (A, B, C, D):
            a.setflags(write=False)
        return BatchPlant(A, B, C, D, tuple(INPUTS[j] for j in reach), tuple(outs), states)

    def close_loop(self, controller, *, name: str | None = None,
                   outputs=None) -> LoopBatch:
        """Join one linear controller to every set, by signal names (:class:`~motocontrol.study.loops.LoopBatch`).

        Parameters
        ----------
        controller : control.LTI
            A continuous-time linear controller, as for
            :func:`~motocontrol.control.close_loop`.
        name : str, optional
            The loops' name (default the controller's).
        outputs : sequence of str, optional
            Plant outputs to expose beside the performance outputs.

        Returns
        -------
        LoopBatch
            The closed loops.

        Raises
        ------
        TypeError
            If the controller is not a python-control system.
        ValueError
            For a nonlinear or discrete-time controller, signals the plant
            lacks, or an ill-posed loop.
        """
        return LoopBatch(self, controller, name=name, outputs=outputs)

    # ----------------------------------------------------- frequency response
    def _line(self, s: np.ndarray, outputs: tuple, j: int) -> np.ndarray:
        """Outputs' response to input column j at s = j omega of each set, (N, S, n_out).

        ``s`` has shape (N, S) (its own frequencies per set). Per block the
        response is ``sum_p s^p sum_k R_pk / (s - lambda_k)`` with the
        residues ``R_pk`` of the powers ``p`` of the output map and the
        input's rate term (:meth:`_block_residues`), one stacked product
        per power; entries whose modal sum cancels are solved directly.
        """
        om = self._output_map(outputs)
        kin, cin, Dw, Dwd = self._input_columns(om, j)
        y = Dw[:, None, :] + s[..., None] * Dwd[:, None, :]  # (N, S, out)
        solve = np.zeros(s.shape, bool)
        # frequencies that are 0 in every set (a constant line): where every
        # term carries a power of s they add exactly 0 and are not summed
        live = s.any(axis=0)
        for bi, b in enumerate(self._blocks):
            res = self._block_residues(bi, outputs, j, om, kin, cin)
            if not res:
                continue  # the input does not reach this block, or no output sees it
            cols = slice(None) if live.all() or min(res) == 0 else np.flatnonzero(live)
            sb = s[:, cols]
            if sb.shape[1] == 0:
                continue
            # rows in chunks whose (rows, S, modes) intermediates stay in cache
            step = max(1, _CHUNK_ENTRIES // (sb.shape[1] * b.lam.shape[1]))
            for r0 in range(0, self._n, step):
                rs = slice(r0, r0 + step)
                part, bound = _modal_sum(sb[rs], b.lam[rs], res, rs)
                # against each set's and output's peak over the frequencies of
                # this call, as frf_array does per channel
                peak = np.abs(part).max(axis=1, keepdims=True)
                bad = (bound > MODAL_CANCELLATION_LIMIT * peak).any(axis=-1)
                solve[rs, cols] |= bad
                solve[rs] |= ~b.modal[rs, None]
                y[rs, cols] += part
        if solve.any():
            rows, cols = np.nonzero(solve)
            y[rows, cols] = self._solved(s[rows, cols], rows, om, kin, cin, Dw, Dwd)
        return y

    def _input_columns(self, om, j: int):
        """Input maps (kin, cin: (N, 10)) and feed-throughs (Dw, Dwd: (N, out)) of input j."""
        name = INPUTS[j]
        if name in GROUND_INPUTS:
            g = GROUND_INPUTS.index(name)
            return self.K_w[:, :, g], self.C_w[:, :, g], om.Dw[:, :, g], om.Dwd[:, :, g]
        kin = self.B_f[:, :, FORCE_INPUTS.index(name)]
        Dw = om.Df[:, :, FORCE_INPUTS.index(name)]
        return kin, np.zeros_like(kin), Dw, np.zeros_like(Dw)

    def _block_residues(self, bi: int, outputs: tuple, j: int, om, kin, cin) -> dict:
        """``{p: (R_p, |R_p|)}``, residues (N, modes, out) of the powers of s (cached).

        ``Q = sum_k Vq_k (wk_k + s wc_k)/(s - lambda_k)`` with ``wk = Vi M^-1
        kin``, ``wc = Vi M^-1 cin``, and the outputs ``(Cq + s Cv + s^2 Ca) Q``:
        the numerator of mode k is ``sum_p s^p R_pk``. Empty if the input
        does not reach the block or no output sees it.
        """
        key = (bi, outputs, j)
        res = self._residues.get(key)
        if res is not None:
            return res
        b = self._blocks[bi]
        idx = b.idx
        kb, cb = kin[:, idx], cin[:, idx]
        maps = [m[:, :, idx] for m in (om.Cq, om.Cv, om.Ca)]
        res = {}
        if (kb.any() or cb.any()) and any(m.any() for m in maps):
            Minv = (np.einsum("ni,ij->nij", 1.0 / np.einsum("nii->ni", b.Mb), np.eye(idx.size))
                    if self._diagonal_mass else np.linalg.inv(b.Mb))
            wk = (b.Vi @ (Minv @ kb[..., None]))[..., 0]  # (N, modes)
            wc = (b.Vi @ (Minv @ cb[..., None]))[..., 0]
            # stored as (N, out, modes): the products run over the modes with
            # the frequencies as the long inner axis
            coef = [m @ b.Vq if m.any() else None for m in maps]  # (N, out, modes)
            for q, c in enumerate(coef):  # output power q (q, q', q'')
                for r, w in ((0, wk), (1, wc)):  # input power r (kin, s cin)
                    if c is None or not w.any():
                        continue
                    term = c * w[:, None, :]
                    res[q + r] = res.get(q + r, 0.0) + term
            res = {p: SimpleNamespace(R=R, absR=np.abs(R)) for p, R in res.items()}
        self._residues[key] = res
        return res

    def _solved(self, s, rows, om, kin, cin, Dw, Dwd) -> np.ndarray:
        """The response at flagged (set, frequency) entries by direct solves, (F, out)."""
        ss = s[:, None, None]
        Z = ss**2 * self.M[rows] + ss * self.C[rows] + self.K[rows]
        q = np.linalg.solve(Z, (kin[rows] + s[:, None] * cin[rows])[..., None])[..., 0]
        out_map = om.Cq[rows] + ss * om.Cv[rows] + ss**2 * om.Ca[rows]
        return np.einsum("foi,fi->fo", out_map, q) + Dw[rows] + s[:, None] * Dwd[rows]

    def frf(self, omega, outputs: Sequence[str], inputs: Sequence[str]) -> np.ndarray:
        """Exact frequency responses of every set on one frequency grid.

        Row ``i`` equals :func:`~motocontrol.frf_array` of ``model(i)``.

        Parameters
        ----------
        omega : array_like
            Angular frequencies [rad/s], >= 0, shape (F,).
        outputs : str or sequence of str
            Output names (:attr:`output_names`).
        inputs : str or sequence of str
            Input names (:data:`~motocontrol.INPUTS`).

        Returns
        -------
        numpy.ndarray
            Complex, shape (N, n_out, n_in, F), in output unit per input unit.
        """
        w = real_array(omega, "omega [rad/s]").astype(float)
        if w.ndim != 1 or not np.all(np.isfinite(w)) or np.any(w < 0):
            raise ValueError("omega [rad/s] must be a 1-D array of finite values >= 0")
        outs = check_names(outputs, "output", self.output_names)
        ins = check_names(inputs, "input", INPUTS)
        s = np.broadcast_to(1j * w, (self._n, w.size))
        H = np.empty((self._n, len(outs), len(ins), w.size), complex)
        for c, name in enumerate(ins):
            H[:, :, c, :] = np.swapaxes(self._line(s, tuple(outs), INPUTS.index(name)), 1, 2)
        _check_finite(H, "frequency responses")
        return H

    # ------------------------------------------------------------ steady state
    def steady_state(self, excitations, speeds, outputs: Sequence[str]) -> BatchSteadyState:
        """Exact steady states under periodic excitations, every set at every speed.

        Row ``i``, speed ``j`` equals :func:`~motocontrol.steady_state` of
        ``model(i)`` at ``speeds[j]`` (its lines grouped by wheel and
        multiple of the spin rate).

        Parameters
        ----------
        excitations : Excitation or list of Excitation
            Periodic ones (MassImbalance, Eccentricity, OutOfRoundness),
            the same for every set; each is checked against every set's
            wheel (its physical bound), naming the row.
        speeds : array_like
            Forward speeds U [m/s], positive, shape (S,).
        outputs : str or sequence of str
            Output names.

        Returns
        -------
        BatchSteadyState
            Line frequencies and output amplitudes per set, speed and line.
        """
        outs = tuple(check_names(outputs, "output", self.output_names))
        lines = self.line_groups(excitations, speeds)
        N, S = self._n, lines.speeds.size
        Y = np.zeros((len(lines.groups), N, S, len(outs)), complex)  # line group first
        for name, entries in lines.by_input.items():
            for gi, a in entries:
                H = self._line_response(name, outs, lines.groups[gi], lines.speeds,
                                        lines.omega[gi])
                Y[gi] += H * a[..., None]
        _check_finite(Y, "steady-state amplitudes")
        return BatchSteadyState(lines.speeds, tuple(outs), np.moveaxis(lines.omega, 0, -1),
                                np.moveaxis(Y, 0, -1), lines.groups)

    def line_groups(self, excitations, speeds) -> SimpleNamespace:
        """The lines periodic excitations put on each set's inputs, grouped.

        The lines of :meth:`steady_state`: per group (wheel, multiple of its
        spin rate; the constant part of both wheels is one group) the
        frequencies of every set at every speed and the complex amplitude
        each input gets there; a closed loop of the same bikes
        (:meth:`~motocontrol.study.loops.LoopBatch.steady_state`) answers
        the same lines.

        Parameters
        ----------
        excitations : Excitation or list of Excitation
            Periodic ones, as :meth:`steady_state`.
        speeds : array_like
            Forward speeds U [m/s], positive, shape (S,).

        Returns
        -------
        types.SimpleNamespace
            ``speeds`` (S,) [m/s], ``groups`` (tuple of (wheel suffix,
            multiple)), ``omega`` (G, N, S) [rad/s], ``by_input`` (input name
            to a list of (group index, amplitude (N, S) [input unit])).

        Raises
        ------
        ValueError
            For a non-periodic excitation, bad speeds, or an excitation
            beyond a set's physical bound (naming the row).
        """
        items = as_excitation_list(excitations, allow_empty=False)
        U = np.atleast_1d(real_array(speeds, "speeds [m/s]").astype(float))
        if U.ndim != 1 or U.size == 0:
            raise ValueError("speeds [m/s] must be a non-empty 1-D array")
        U = np.array([check_speed(float(u)) for u in U])
        for e in items:
            if not e.periodic:
                raise ValueError(f"{type(e).__name__} is not periodic: the steady state needs "
                                 f"periodic excitations (MassImbalance, Eccentricity, "
                                 f"OutOfRoundness)")
            self._check_fit(e)
        P = SimpleNamespace(**{f: v[:, None] for f, v in self._cols.items()})
        groups: dict[tuple, dict] = {}
        spins = {}
        for e in items:
            sfx = e.suffix
            W = U[None, :] / self._cols[f"R_{sfx}"][:, None]  # (N, S)
            spins[sfx] = W
            for k, amps in e.lines(P, W):
                key = ("", 0) if k == 0 else (sfx, k)
                g = groups.setdefault(key, {})
                for name, a in amps.items():
                    g[name] = g.get(name, 0.0) + np.broadcast_to(a, W.shape)
        keys = sorted(groups, key=lambda kk: (kk[1], kk[0]))
        N, S = self._n, U.size
        omega = np.zeros((len(keys), N, S))
        by_input: dict[str, list] = {}
        for gi, key in enumerate(keys):
            sfx, k = key
            if k:
                np.multiply(spins[sfx], k, out=omega[gi])
            for name, a in groups[key].items():
                if np.any(a != 0):
                    by_input.setdefault(name, []).append((gi, a))
        return SimpleNamespace(speeds=U, groups=tuple(keys), omega=omega, by_input=by_input)

    def _line_response(self, name: str, outs: tuple, key: tuple, U: np.ndarray,
                       omega: np.ndarray) -> np.ndarray:
        """The outputs' response to input ``name`` at one line group, (N, S, out), kept.

        A line group (wheel, multiple of its spin) at given speeds is at the
        same frequencies whatever excites it, so its response is computed
        once per batch (each group in a call of its own: the result does
        not depend on which groups came before) and kept up to
        ``_LINE_CACHE_BYTES``.
        """
        ck = (name, outs, key, U.tobytes())
        H = self._line_cache.get(ck)
        if H is None:
            # the constant part: one static response per set, kept as (N, 1, out)
            s = omega[:, :1] if key[1] == 0 else omega
            H = self._line(1j * s, outs, INPUTS.index(name))
            H.setflags(write=False)
            cache = self._line_cache
            cache[ck] = H
            total = sum(h.nbytes for h in cache.values())
            while total > _LINE_CACHE_BYTES and len(cache) > 1:
                total -= cache.pop(next(iter(cache))).nbytes  # the oldest
        return np.broadcast_to(H, omega.shape + (len(outs),))

    def steady_state_rms(self, excitations, speeds, output: str) -> np.ndarray:
        """RMS of one output in the exact steady state, every set at every speed.

        Parameters
        ----------
        excitations : Excitation or list of Excitation
            Periodic ones, as :meth:`steady_state`.
        speeds : array_like
            Forward speeds U [m/s], shape (S,).
        output : str
            One output name.

        Returns
        -------
        numpy.ndarray
            RMS [the output's unit], shape (N, S); row ``i`` equals
            :func:`~motocontrol.steady_state_sweep` of ``model(i)``.
        """
        (name,) = check_names(output, "output", self.output_names)
        return self.steady_state(excitations, speeds, [name]).rms[..., 0]

    def _check_fit(self, excitation) -> None:
        """Each set against the excitation's physical bound (its check_fit), naming the row."""
        rows = self.__dict__.get("_fit_rows")
        if rows is None:
            fields = ("R_r", "R_f", "m_wr", "m_wf", "m_tr", "m_tf")
            vals = [self._cols[f].tolist() for f in fields]
            rows = self._fit_rows = [SimpleNamespace(**dict(zip(fields, v))) for v in zip(*vals)]
        for i, row in enumerate(rows):
            try:
                excitation.check_fit(row)
            except ValueError as err:
                raise ValueError(f"{_row_text(i, self._labels)}: {err}") from None


def _modal_sum(s, lam, res, rs):
    """``sum_p s^p sum_k R_pk/(s - lambda_k)`` and the sum of the terms' magnitudes.

    ``s`` (rows, S), ``lam`` (rows, modes), residues (rows, out, modes);
    returns two (rows, S, out) arrays. The intermediates are laid out
    (rows, modes, S), the frequencies innermost.
    """
    if not s.real.any():  # s = j omega: 1/(s - lambda) in real arithmetic, |.| with it
        # s - lambda = -a + j(omega - b); 1/(s - lambda) = (-a - j(omega - b))/|s - lambda|^2
        a = lam.real[:, :, None]  # (rows, modes, 1)
        nim = lam.imag[:, :, None] - s.imag[:, None, :]  # b - omega, (rows, modes, S)
        inv2 = nim * nim
        inv2 += a * a
        np.reciprocal(inv2, out=inv2)  # 1/|s - lambda|^2
        G = np.empty(inv2.shape, complex)
        np.multiply(-a, inv2, out=G.real)
        np.multiply(nim, inv2, out=G.imag)
        aG = np.sqrt(inv2, out=inv2)
    else:
        G = s[:, None, :] - lam[:, :, None]  # (rows, modes, S)
        np.reciprocal(G, out=G)
        aG = np.abs(G)
    part, bound = 0.0, 0.0
    for p, r in res.items():
        term = r.R[rs] @ G  # (rows, out, S)
        size = r.absR[rs] @ aG
        if p:
            term = term * s[:, None, :] ** p
            size = size * np.abs(s)[:, None, :] ** p
        part = part + term
        bound = bound + size
    return np.swapaxes(part, 1, 2), np.swapaxes(bound, 1, 2)


def _check_finite(values: np.ndarray, what: str) -> None:
    if not np.all(np.isfinite(values)):
        bad = np.argwhere(~np.isfinite(values))[0]
        raise ValueError(f"the batch's {what} came out non-finite (parameter set {bad[0]}); "
                         f"this is a bug or a parameter set at the edge of double precision")


def close_loops(params, controller, *, base=None, coupling: str = "paper",
                name: str | None = None, outputs=None) -> "LoopBatch":
    """Join one linear controller to every bike of a population, by signal names.

    Parameters
    ----------
    params : ModelBatch, pandas.DataFrame, mapping or sequence of MotorcycleParameters
        The bikes (anything :class:`~motocontrol.ModelBatch` takes, or a batch).
    controller : control.LTI
        A continuous-time linear controller reading plant outputs (or
        exogenous inputs) and driving ``u_r`` and/or ``u_f``.
    base : MotorcycleParameters, optional
        Fields the table leaves out (not with a batch).
    coupling : {"paper", "absolute"}
        Form of Eq 10 (not with a batch).
    name : str, optional
        The loops' name (default the controller's).
    outputs : sequence of str, optional
        Plant outputs to expose beside the performance outputs.

    Returns
    -------
    LoopBatch
        The closed loops.

    Raises
    ------
    TypeError
        If the controller is not a python-control system.
    ValueError
        For a discrete-time controller, signals the plant lacks, an
        ill-posed loop, or what :class:`~motocontrol.ModelBatch` refuses.

    Examples
    --------
    >>> import numpy as np
    >>> import motocontrol as mc
    >>> from motocontrol import control as cd
    >>> P = mc.MotorcycleParameters.paper()
    >>> from motocontrol.study import close_loops
    >>> loops = close_loops({"c_r": P.c_r * np.array([0.5, 1.0, 1.5])}, cd.skyhook(2000.0),
    ...                     base=P)
    >>> loops.is_stable().tolist()
    [True, True, True]
    """
    if isinstance(params, ModelBatch):
        if base is not None:
            raise ValueError("base is for a table of parameters; a ModelBatch has its sets")
        batch = params
    else:
        batch = ModelBatch(params, base=base, coupling=coupling)
    return LoopBatch(batch, controller, name=name, outputs=outputs)
