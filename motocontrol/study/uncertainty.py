"""Uncertain parameters: a box of parameter sets around a nominal motorcycle.

:class:`Uncertainty` names parameters and their ranges, like MATLAB's
``ureal``, for the studies of a population or of a worst case:

* a range ``(low, high)`` is a relative deviation [-], the parameter being
  ``nominal (1 + x)``, unless the parameter is named in ``absolute`` (then
  the bounds are in the parameter's unit); asymmetric ranges are allowed,
  the nominal must lie inside;
* a :class:`~motocontrol.study.Uniform` or :class:`~motocontrol.study.Normal`
  instead of a range gives the law of the samples, read by the same rule;
  its support is the range (a normal without bounds has no box).

The nominal is a :class:`~motocontrol.MotorcycleParameters` given to each
method (default :meth:`~motocontrol.MotorcycleParameters.paper`). Every set
in the box is checked as a parameter set before anything is returned: the
constraints are intervals and half-planes (``0 < b < p``, the saddle within
the wheelbase), so a box whose corners are valid sets holds only valid
sets. :meth:`Uncertainty.corners` and :meth:`Uncertainty.sample` give
tables of whole parameter sets, ready for :class:`~motocontrol.ModelBatch`;
:meth:`Uncertainty.to_delta` and :meth:`Uncertainty.from_delta` map them to
the normalized coordinates of the box, ``-1 ... 1`` per parameter.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
import math
import numbers

import numpy as np

from .._validate import check_memory, count, real_array
from ..limits import MAX_CORNER_PARAMETERS
from ..parameters import PARAMETER_INFO, MotorcycleParameters
from .distributions import Normal, Uniform, uniform_draws

__all__ = ["Uncertainty", "unit_box_points"]

_FIELDS = tuple(f.name for f in dataclasses.fields(MotorcycleParameters))
# The fields whose constraints couple them (0 < b < p, -b <= x_saddle <= p - b):
# checked together, at every corner of their box; every other field alone.
_GEOMETRY = ("p", "b", "x_saddle")
# uniform_draws keeps its numbers within [eps, 1 - eps]: the draws of a normal
# without bounds reach its ppf there (about 8.1 standard deviations).
_EPS = np.finfo(float).eps


def _what(name: str) -> str:
    info = PARAMETER_INFO[name]
    return f"uncertain parameter '{name}' ({info.description}) [{info.unit}]"


def _real(name: str, key: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{_what(name)}: {key} must be a real number, got "
                        f"{type(value).__name__} {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{_what(name)}: {key} must be finite, got {value!r}")
    return x


@functools.lru_cache(maxsize=1)
def _paper() -> MotorcycleParameters:
    return MotorcycleParameters.paper()


def _base(base) -> MotorcycleParameters:
    if base is None:
        return _paper()
    if not isinstance(base, MotorcycleParameters):
        raise TypeError(f"base must be a MotorcycleParameters, got {type(base).__name__}")
    return base


def _scale(value) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"scale must be a real number, got {type(value).__name__} {value!r}")
    s = float(value)
    if not (math.isfinite(s) and s >= 0):
        raise ValueError(f"scale [-] must be finite and >= 0 (0: the nominal, 1: the box as "
                         f"given), got {value!r}")
    return s


@dataclasses.dataclass(frozen=True)
class _Entry:
    """One uncertain parameter: its range or distribution, in the coordinates given."""

    name: str
    relative: bool
    low: float  # the range, or the distribution's support (may be infinite)
    high: float
    distribution: Uniform | Normal | None

    def limits(self, bounded: bool) -> tuple[float, float]:
        """The range the values can take [-, or the unit]; the draws' reach if unbounded."""
        lo, hi = self.low, self.high
        if math.isfinite(lo) and math.isfinite(hi):
            return lo, hi
        if bounded:
            raise ValueError(f"{_what(self.name)}: its distribution {self.distribution!r} has "
                             f"no bounds, so no box and no corners; give it low and high")
        d = self.distribution
        return (lo if math.isfinite(lo) else float(d.ppf(_EPS)),
                hi if math.isfinite(hi) else float(d.ppf(1.0 - _EPS)))

    def to_absolute(self, x, nominal: float, s: float):
        """Values in the parameter's unit from values in the given coordinates."""
        if self.relative:
            return nominal * (1.0 + s * x)
        return x if s == 1.0 else nominal + s * (x - nominal)


def _entry(name: str, spec, absolute: bool) -> _Entry:
    info = PARAMETER_INFO[name]
    coords = f"[{info.unit}]" if absolute else "(relative deviations [-])"
    if isinstance(spec, (Uniform, Normal)):
        if spec.relative and absolute:
            raise ValueError(f"{_what(name)}: is named in absolute but its distribution says "
                             f"relative=True; choose one")
        # the coordinates are this entry's: a relative name's law is relative
        low, high, dist = spec.low, spec.high, dataclasses.replace(spec, relative=not absolute)
    elif isinstance(spec, (tuple, list)) and len(spec) == 2:
        low, high, dist = _real(name, "low", spec[0]), _real(name, "high", spec[1]), None
    else:
        raise TypeError(f"{_what(name)}: give a range (low, high) {coords} or a Uniform or "
                        f"Normal distribution, got {type(spec).__name__} {spec!r}")
    if not low < high:
        why = (" (a zero-width range is no uncertainty: leave the parameter out)"
               if low == high else "")
        raise ValueError(f"{_what(name)}: the range {coords} needs low < high, got low = "
                         f"{low:g}, high = {high:g}{why}")
    entry = _Entry(name, not absolute, low, high, dist)
    if not absolute:
        if not low <= 0.0 <= high:
            raise ValueError(f"{_what(name)}: the relative range [{low:g}, {high:g}] must hold "
                             f"0, the nominal")
        reach = entry.limits(bounded=False)[0]
        if info.rule in ("positive", "nonnegative") and (
                reach <= -1.0 if info.rule == "positive" else reach < -1.0):
            sign = "positive" if info.rule == "positive" else "non-negative"
            raise ValueError(f"{_what(name)}: must stay {sign}, but the relative deviation "
                             f"x reaches {reach:g}, where nominal (1 + x) <= 0"
                             + (" (a normal without bounds reaches about 8.1 sd below its "
                                "mean in the samples: give it low)" if dist is not None
                                and math.isinf(low) else ""))
    return entry


def _check_sets(names, lo, hi, base: MotorcycleParameters, s: float) -> None:
    """Raise unless every set of the box [lo, hi] (absolute) is a valid parameter set."""
    geometry = []
    for name, a, b in zip(names, lo, hi):
        if name in _GEOMETRY:
            geometry.append((name, a, b))
            continue
        for end, v in (("low", a), ("high", b)):
            try:
                base.replace(**{name: v})
            except ValueError as err:
                raise ValueError(f"{_what(name)}: the {end} end of its box at scale {s:g} is "
                                 f"not a valid value: {err}") from None
    for corner in itertools.product(*[((n, a), (n, b)) for n, a, b in geometry]):
        try:
            base.replace(**dict(corner))
        except ValueError as err:
            at = ", ".join(f"{n} = {v:g} m" for n, v in corner)
            raise ValueError(f"the corner {at} of the uncertainty's box at scale {s:g} is not a "
                             f"valid parameter set: {err}") from None


@dataclasses.dataclass(frozen=True, init=False, repr=False)
class Uncertainty:
    """Uncertain parameters of the motorcycle, each a range or a distribution.

    Immutable, compared by value and picklable.

    Parameters
    ----------
    ranges : mapping of str to (float, float), Uniform or Normal
        Field name of :class:`~motocontrol.MotorcycleParameters` to its
        range ``(low, high)``, ``low < high``, or a distribution; relative
        deviations [-] (the parameter ``nominal (1 + x)``; ``low <= 0 <=
        high``) unless the name is in ``absolute``. A distribution is read
        by the same rule (its own ``relative`` flag True for an absolute
        name is refused as a contradiction).
    absolute : str or sequence of str
        The names whose bounds (or distribution) are absolute values in the
        parameter's unit; the nominal must lie between them.
    scale : float
        Factor on every range about the nominal (> 0; :meth:`scaled`).

    Raises
    ------
    TypeError
        For a range that is not a pair of real numbers or a distribution,
        or a name that is not a string.
    ValueError
        For an unknown parameter (listing the parameters), a non-finite
        bound, ``low >= high``, a relative range without 0, one that makes
        a positive parameter non-positive, or an absolute name without a
        range; each naming the parameter and its unit.

    Examples
    --------
    >>> from motocontrol import study
    >>> unc = study.Uncertainty({"c_r": (-0.5, 0.5), "k_r": (20e3, 30e3)}, absolute=["k_r"])
    >>> unc.box()                           # the paper's c_r = 750 N s/m, k_r = 24 000 N/m
    {'c_r': (375.0, 1125.0), 'k_r': (20000.0, 30000.0)}
    >>> len(unc.corners()), unc.nominal_delta().round(3).tolist()
    (4, [0.0, -0.2])
    """

    entries: tuple
    scale: float

    def __init__(self, ranges, absolute=(), *, scale: float = 1.0):
        if not hasattr(ranges, "items") or not ranges:
            raise TypeError(f"ranges must be a non-empty mapping of parameter name to range or "
                            f"distribution, got {type(ranges).__name__}")
        names = list(ranges)
        if not isinstance(absolute, str) and not hasattr(absolute, "__iter__"):
            raise TypeError(f"absolute must be a parameter name or a sequence of names, got "
                            f"{type(absolute).__name__} {absolute!r}")
        absolute = [absolute] if isinstance(absolute, str) else list(absolute)
        for n in names + absolute:
            if not isinstance(n, str):
                raise TypeError(f"parameter names must be strings, got {type(n).__name__} "
                                f"{n!r}")
        unknown = [n for n in names if n not in _FIELDS]
        if unknown:
            import difflib

            near = difflib.get_close_matches(unknown[0], _FIELDS, n=3)
            hint = f" (did you mean {' or '.join(map(repr, near))}?)" if near else ""
            raise ValueError(f"unknown parameter {unknown[0]!r}{hint}; the parameters are: "
                             f"{', '.join(_FIELDS)}")
        stray = [n for n in absolute if n not in ranges]
        if stray:
            raise ValueError(f"absolute names {stray[0]!r}, which has no range; give it one or "
                             f"leave it out of absolute")
        s = _scale(scale)
        if s == 0:
            raise ValueError("scale must be > 0: at 0 the box is the nominal alone (for the "
                             "nominal, use box(scale=0) or the base set itself)")
        entries = tuple(_entry(n, ranges[n], n in absolute) for n in names)
        object.__setattr__(self, "entries", entries)
        object.__setattr__(self, "scale", s)

    # ------------------------------------------------------------- the box
    @property
    def names(self) -> tuple[str, ...]:
        """The uncertain parameters, in the order given (the columns of a delta)."""
        return tuple(e.name for e in self.entries)

    @property
    def absolute(self) -> tuple[str, ...]:
        """The names whose bounds are absolute values."""
        return tuple(e.name for e in self.entries if not e.relative)

    def scaled(self, s: float) -> Uncertainty:
        """The same uncertainty with every range scaled about the nominal.

        Parameters
        ----------
        s : float
            Factor [-], > 0 (0.5: half the deviations; 2: twice).

        Returns
        -------
        Uncertainty
            A new uncertainty whose :attr:`scale` is this one's times ``s``.
        """
        s = _scale(s)
        if s == 0:
            raise ValueError("s must be > 0: scaled(0) would be no uncertainty (for the "
                             "nominal, use box(scale=0) or the base set itself)")
        new = object.__new__(Uncertainty)
        object.__setattr__(new, "entries", self.entries)
        object.__setattr__(new, "scale", self.scale * s)
        return new

    def _bounds(self, base, scale, bounded: bool):
        """(base, scale, lo, hi): the checked absolute box, arrays (k,)."""
        base = _base(base)
        s = self.scale * _scale(scale)
        lo, hi = np.empty(len(self.entries)), np.empty(len(self.entries))
        for i, e in enumerate(self.entries):
            a, b = e.limits(bounded)
            nominal = getattr(base, e.name)
            unit = PARAMETER_INFO[e.name].unit
            if e.relative and nominal == 0.0:
                raise ValueError(f"{_what(e.name)}: is 0 in the base set, which a relative "
                                 f"range keeps at 0; give absolute bounds")
            if not e.relative and not a <= nominal <= b:
                raise ValueError(f"{_what(e.name)}: the nominal {nominal:g} {unit} lies outside "
                                 f"its absolute range [{a:g}, {b:g}] {unit}")
            ends = sorted((float(e.to_absolute(a, nominal, s)),
                           float(e.to_absolute(b, nominal, s))))
            if not all(math.isfinite(v) for v in ends):
                raise ValueError(f"{_what(e.name)}: its box at scale {s:g} is not finite "
                                 f"({ends[0]:g} ... {ends[1]:g} {unit})")
            lo[i], hi[i] = ends
        _check_sets(self.names, lo, hi, base, s)
        return base, s, lo, hi

    def box(self, base: MotorcycleParameters | None = None,
            scale: float = 1.0) -> dict[str, tuple[float, float]]:
        """The bounds of every uncertain parameter in its unit.

        Parameters
        ----------
        base : MotorcycleParameters, optional
            The nominal set; default :meth:`MotorcycleParameters.paper`.
        scale : float
            Factor [-] on the ranges about the nominal, >= 0, times
            :attr:`scale` (0: the nominal; above 1 while the sets stay valid).

        Returns
        -------
        dict of str to (float, float)
            Name to ``(lo, hi)`` [its unit], ``lo <= hi``; a distribution's
            support.

        Raises
        ------
        ValueError
            For a distribution without bounds, a relative range of a
            parameter that is 0 in ``base``, an absolute range without the
            nominal, or a set of the box that is not a valid parameter set
            (naming the parameter, its unit and the end).
        """
        _, _, lo, hi = self._bounds(base, scale, bounded=True)
        return {n: (float(a), float(b)) for n, a, b in zip(self.names, lo, hi)}

    def _frame(self, base: MotorcycleParameters, columns: dict, n: int):
        import pandas as pd

        return pd.DataFrame({f: columns[f] if f in columns else np.full(n, getattr(base, f))
                             for f in _FIELDS})

    def corners(self, base: MotorcycleParameters | None = None, scale: float = 1.0):
        """Every corner of the box: the 2**k sets with each parameter at an end.

        Parameters
        ----------
        base : MotorcycleParameters, optional
            The nominal set; default :meth:`MotorcycleParameters.paper`.
        scale : float
            Factor [-] on the ranges about the nominal (:meth:`box`).

        Returns
        -------
        pandas.DataFrame
            2**k rows, one column per field of
            :class:`~motocontrol.MotorcycleParameters` [its unit] (the
            others at ``base``), in :func:`itertools.product` order over
            (low, high): row ``j`` has parameter ``i`` at its high end when
            bit ``k - 1 - i`` of ``j`` is set.

        Raises
        ------
        ValueError
            For more than :data:`~motocontrol.limits.MAX_CORNER_PARAMETERS`
            parameters, or a box that :meth:`box` refuses.
        """
        k = len(self.entries)
        if k > MAX_CORNER_PARAMETERS:
            raise ValueError(f"{k} uncertain parameters have 2**{k} corners, more than the "
                             f"2**{MAX_CORNER_PARAMETERS} (MAX_CORNER_PARAMETERS) enumerated; "
                             f"sample the box instead (sample)")
        base, _, lo, hi = self._bounds(base, scale, bounded=True)
        high = np.array(list(itertools.product((False, True), repeat=k)), bool).reshape(-1, k)
        at = np.where(high, hi, lo)
        return self._frame(base, {n: at[:, i] for i, n in enumerate(self.names)}, len(at))

    def sample(self, n: int, base: MotorcycleParameters | None = None, *,
               method: str = "random", seed: int = 0, scale: float = 1.0):
        """Parameter sets drawn in the box (uniform) or from the distributions.

        Parameters
        ----------
        n : int
            Number of sets (a power of two for ``"sobol"``).
        base : MotorcycleParameters, optional
            The nominal set; default :meth:`MotorcycleParameters.paper`.
        method : {"random", "sobol"}
            Independent draws or a scrambled Sobol sequence
            (:func:`~motocontrol.study.uniform_draws`, one dimension per
            parameter, in :attr:`names` order).
        seed : int
            Seed of the draws.
        scale : float
            Factor [-] on the ranges about the nominal (:meth:`box`): a
            draw ``x`` is ``nominal (1 + scale x)`` (relative) or
            ``nominal + scale (x - nominal)`` (absolute).

        Returns
        -------
        pandas.DataFrame
            ``n`` rows, one column per field of
            :class:`~motocontrol.MotorcycleParameters` [its unit] (the
            others at ``base``).

        Raises
        ------
        ValueError
            For a box that :meth:`box` refuses (a normal without bounds: the
            box its draws can reach, about 8.1 standard deviations), a bad
            ``n``, ``method`` or ``seed``, or too little memory.
        """
        base, s, _, _ = self._bounds(base, scale, bounded=False)
        n = count("n", n)
        check_memory(2.0 * n * len(_FIELDS) * 8, f"a sample of n = {n} parameter sets",
                     "sample fewer at a time")
        u = uniform_draws(n, len(self.entries), seed=seed, method=method)
        cols = {}
        for i, e in enumerate(self.entries):
            x = (e.distribution.ppf(u[:, i]) if e.distribution is not None
                 else e.low + u[:, i] * (e.high - e.low))
            cols[e.name] = e.to_absolute(x, getattr(base, e.name), s)
        return self._frame(base, cols, len(u))

    # ---------------------------------------------------- normalized coordinates
    def nominal_delta(self, base: MotorcycleParameters | None = None) -> np.ndarray:
        """Where the nominal lies in the normalized coordinates (:meth:`to_delta`).

        Parameters
        ----------
        base : MotorcycleParameters, optional
            The nominal set; default :meth:`MotorcycleParameters.paper`.

        Returns
        -------
        numpy.ndarray
            Shape (k,) [-], within [-1, 1]; 0 for a symmetric range.
        """
        return self.to_delta(_base(base), base)

    def to_delta(self, values, base: MotorcycleParameters | None = None) -> np.ndarray:
        """Normalized coordinates of parameter values in the box.

        ``delta_i = (x_i - c_i) / h_i``, with ``c_i`` and ``h_i`` the centre
        and half-width of parameter ``i``'s box (:meth:`box`, at
        :attr:`scale`): -1 and +1 are its lower and upper ends, 0 its centre,
        which is the nominal only for a symmetric range
        (:meth:`nominal_delta`). Values outside the box give ``|delta| > 1``.

        Parameters
        ----------
        values : pandas.DataFrame or MotorcycleParameters
            A table with a column per uncertain parameter [its unit] (other
            columns ignored), or one parameter set.
        base : MotorcycleParameters, optional
            The nominal set; default :meth:`MotorcycleParameters.paper`.

        Returns
        -------
        numpy.ndarray
            Shape (n, k) for a table, (k,) for one set [-], columns in
            :attr:`names` order.

        Raises
        ------
        TypeError
            For ``values`` of another type or a non-real column.
        ValueError
            For a missing column, a non-finite value, or a box that
            :meth:`box` refuses.
        """
        _, _, lo, hi = self._bounds(base, 1.0, bounded=True)
        if isinstance(values, MotorcycleParameters):
            x = np.array([getattr(values, n) for n in self.names])
        elif hasattr(values, "columns") and hasattr(values, "to_numpy"):
            missing = [n for n in self.names if n not in values.columns]
            if missing:
                raise ValueError(f"values lack the column(s) of uncertain parameter(s) "
                                 f"{missing}")
            x = real_array(values[list(self.names)].to_numpy(), "values")
        else:
            raise TypeError(f"values must be a pandas DataFrame or a MotorcycleParameters, got "
                            f"{type(values).__name__}")
        if not np.all(np.isfinite(x)):
            raise ValueError("values must be finite (a NaN or inf among the uncertain columns)")
        return (x - (lo + hi) / 2) / ((hi - lo) / 2)

    def from_delta(self, delta, base: MotorcycleParameters | None = None):
        """Parameter sets at normalized coordinates (the inverse of :meth:`to_delta`).

        Parameters
        ----------
        delta : array_like
            Shape (k,) or (n, k) [-], within [-1, 1] (1e-9 beyond is taken
            as the end: a round trip's rounding); -1 and +1 give the box's
            ends exactly.
        base : MotorcycleParameters, optional
            The nominal set; default :meth:`MotorcycleParameters.paper`.

        Returns
        -------
        MotorcycleParameters or pandas.DataFrame
            One set for ``delta`` of shape (k,); for (n, k) a table of n
            rows, one column per field [its unit].

        Raises
        ------
        TypeError
            For a non-real ``delta``.
        ValueError
            For a wrong shape, a value outside [-1, 1] or not finite, or a
            box that :meth:`box` refuses.
        """
        d = real_array(delta, "delta [-]").astype(float)
        k = len(self.entries)
        if d.ndim not in (1, 2) or d.shape[-1] != k:
            raise ValueError(f"delta must have shape ({k},) or (n, {k}), one column per "
                             f"uncertain parameter {self.names}, got {d.shape}")
        if not np.all(np.abs(d) <= 1.0 + 1e-9):  # NaN fails too
            raise ValueError("delta must lie within [-1, 1], the box (a larger box: scaled), "
                             "and be finite")
        base, _, lo, hi = self._bounds(base, 1.0, bounded=True)
        d = np.clip(d, -1.0, 1.0)
        x = np.where(d == 1.0, hi, np.where(d == -1.0, lo, (lo + hi) / 2 + d * (hi - lo) / 2))
        if d.ndim == 1:
            return base.replace(**{n: float(v) for n, v in zip(self.names, x)})
        return self._frame(base, {n: x[:, i] for i, n in enumerate(self.names)}, len(x))

    # ------------------------------------------------------------- description
    def to_pandas(self, base: MotorcycleParameters | None = None):
        """One row per uncertain parameter: its range as given and its box.

        Parameters
        ----------
        base : MotorcycleParameters, optional
            The nominal set; default :meth:`MotorcycleParameters.paper`.

        Returns
        -------
        pandas.DataFrame
            Columns ``name``, ``unit``, ``kind`` (``"relative"``,
            ``"absolute"`` or ``"distribution"``), ``relative`` (whether
            ``low`` and ``high`` are relative deviations [-]), ``low``,
            ``high`` (as given; a distribution's support, possibly
            infinite), ``distribution`` (its text, else ``""``),
            ``nominal``, ``box_low``, ``box_high`` [the unit] (:meth:`box`
            at :attr:`scale`; for a distribution without bounds, the reach
            of its draws as :meth:`sample` checks it).

        Raises
        ------
        ValueError
            For a box that :meth:`sample` refuses.
        """
        import pandas as pd

        base, _, lo, hi = self._bounds(base, 1.0, bounded=False)
        rows = [{"name": e.name, "unit": PARAMETER_INFO[e.name].unit,
                 "kind": "distribution" if e.distribution is not None
                 else ("relative" if e.relative else "absolute"),
                 "relative": e.relative, "low": e.low, "high": e.high,
                 "distribution": "" if e.distribution is None else repr(e.distribution),
                 "nominal": getattr(base, e.name), "box_low": a, "box_high": b}
                for e, a, b in zip(self.entries, lo, hi)]
        return pd.DataFrame(rows)

    def __repr__(self) -> str:
        parts = []
        for e in self.entries:
            unit = "" if e.relative else f" {PARAMETER_INFO[e.name].unit}"
            what = (f"[{e.low:g}, {e.high:g}]" if e.distribution is None
                    else type(e.distribution).__name__)
            parts.append(f"{e.name}: {'relative' if e.relative else 'absolute'} {what}{unit}")
        scale = "" if self.scale == 1.0 else f", scale={self.scale:g}"
        return f"Uncertainty({'; '.join(parts)}{scale})"


def unit_box_points(k: int, samples: int, seed, max_corner_parameters: int) -> np.ndarray:
    """Points of the normalized box [-1, 1]^k: its corners, then scrambled Sobol points.

    Parameters
    ----------
    k : int
        Dimensions (uncertain parameters).
    samples : int
        Sobol points (rounded up to a power of two; 0 for none).
    seed : int or numpy.random.Generator
        Seed of the scrambled Sobol sequence.
    max_corner_parameters : int
        The corners (``2^k`` of them) are included up to this many dimensions.

    Returns
    -------
    numpy.ndarray
        Shape (points, k): the corners (if included) first.
    """
    from scipy.stats import qmc

    rows = [np.zeros((0, k))]
    if k <= max_corner_parameters:
        rows.append(np.array(list(itertools.product((-1.0, 1.0), repeat=k))).reshape(-1, k))
    if samples:
        m = int(math.ceil(math.log2(samples)))
        rows.append(2.0 * qmc.Sobol(k, scramble=True, seed=seed).random_base2(m) - 1.0)
    return np.vstack(rows)
