"""Unit helpers, and the check that an argument is a real number or array of them."""

from __future__ import annotations

import numpy as np

from ._validate import real_array
from .limits import KMH_PER_M_S

__all__ = ["kmh", "to_kmh"]


def _speeds(v, what: str) -> np.ndarray:
    """``v`` as a float array of finite, non-negative speeds, or an error naming ``what``."""
    arr = real_array(v, what).astype(float)
    bad = ~np.isfinite(arr) | (arr < 0)
    if np.any(bad):
        i = int(np.flatnonzero(bad.ravel())[0])
        x = float(arr.ravel()[i])
        where = f" (element {i})" if arr.ndim else ""
        problem = "finite" if not np.isfinite(x) else "non-negative"
        raise ValueError(f"{what} must be {problem}, got {x:g}{where}")
    return arr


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
    arr = _speeds(v, what)
    return arr / KMH_PER_M_S if arr.ndim else float(arr) / KMH_PER_M_S


def to_kmh(v):
    """Convert a speed from m/s to km/h (the inverse of :func:`kmh`).

    Parameters
    ----------
    v : float or array_like
        Speed [m/s]: a real number or an array of them, each finite and >= 0.

    Returns
    -------
    float or numpy.ndarray
        Speed [km/h]: a float for a scalar, a float64 array for an array,
        rounded to 1e-9 km/h, so that a speed given in km/h to nine
        decimals comes back as given (``to_kmh(kmh(60.0))`` is ``60.0``,
        not ``60.00000000000001``: tables of results can be selected by
        speed).

    Raises
    ------
    TypeError
        If ``v`` is not a real number or array of real numbers.
    ValueError
        If a value is NaN, infinite or negative.

    Examples
    --------
    >>> to_kmh(20.0)
    72.0
    >>> to_kmh(kmh(60.0))
    60.0
    """
    what = "speed v [m/s]"
    arr = _speeds(v, what)
    return np.round(arr * KMH_PER_M_S, 9) if arr.ndim else round(float(arr) * KMH_PER_M_S, 9)
