"""Unit helpers, and the check that an argument is a real number or array of them."""

from __future__ import annotations

import numbers

import numpy as np

__all__ = ["kmh"]


def _plain(value) -> str:
    """``repr`` of a value for an error message, numpy scalars as plain Python numbers."""
    if isinstance(value, np.generic):
        value = value.item()
    return repr(value)


def _real_array(value, what: str) -> np.ndarray:
    """``value`` as a real floating-point array, or a TypeError naming ``what``.

    Accepts a real number, a sequence or an array of real numbers (integers
    included); booleans, complex numbers, strings, None and other objects
    raise :class:`TypeError`. A floating-point array keeps its dtype (so the
    caller can tell a float32 grid from a float64 one); anything else becomes
    float64. A ragged nested sequence raises :class:`ValueError`. Values are
    not checked (NaN and inf pass).

    Parameters
    ----------
    value : object
        The argument.
    what : str
        Its name and unit as printed in errors, e.g. ``"timepts [s]"``.
    """
    expected = f"{what} must be a real number or an array of real numbers"
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{expected}, got {type(value).__name__} {value!r}")
    try:
        arr = np.asarray(value)
    except (ValueError, TypeError) as exc:  # ragged nesting, unconvertible objects
        raise ValueError(f"{expected} of a regular shape: {exc}") from None
    kind = arr.dtype.kind
    if kind == "f":
        return arr
    if kind in "iu":
        return arr.astype(float)
    if kind == "O":
        for i, x in enumerate(arr.flat):
            if isinstance(x, bool) or not isinstance(x, numbers.Real):
                where = f" (element {i})" if arr.ndim else ""
                raise TypeError(f"{expected}, got {type(x).__name__} {_plain(x)}{where}")
        return arr.astype(float)
    names = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "bytes",
             "M": "datetimes", "m": "timedeltas"}
    got = names.get(kind, f"dtype {arr.dtype}")
    sample = f" (e.g. {_plain(arr.flat[0])})" if arr.size and kind in "USb" else ""
    raise TypeError(f"{expected}, got {got}{sample}")


def kmh(v):
    """Convert a speed from km/h to m/s.

    A pure unit conversion: zero is allowed (it converts to 0 m/s), but the
    functions that need a wheel spin or a wheelbase delay then reject a
    speed that is not positive.

    Parameters
    ----------
    v : float or array_like
        Speed [km/h]: a real number or an array of real numbers, each finite
        and >= 0.

    Returns
    -------
    float or numpy.ndarray
        Speed [m/s]: a float for a scalar, a float64 array (same shape) for
        an array.

    Raises
    ------
    TypeError
        If ``v`` is not a real number or array of real numbers (None, a
        string, a boolean, a complex number).
    ValueError
        If a value is NaN, infinite or negative.

    Examples
    --------
    >>> kmh(72.0)
    20.0
    >>> kmh([36.0, 72.0])
    array([10., 20.])
    """
    what = "speed v [km/h]"
    arr = _real_array(v, what).astype(float)
    bad = ~np.isfinite(arr) | (arr < 0)
    if np.any(bad):
        i = int(np.flatnonzero(bad.ravel())[0])
        x = float(arr.ravel()[i])
        where = f" (element {i})" if arr.ndim else ""
        problem = "finite" if not np.isfinite(x) else "non-negative"
        raise ValueError(f"{what} must be {problem}, got {x:g}{where}")
    return arr / 3.6 if arr.ndim else float(arr) / 3.6
