"""Unit helpers."""

from __future__ import annotations

import numpy as np

__all__ = ["kmh"]


def kmh(v):
    """Convert a speed from km/h to m/s.

    Parameters
    ----------
    v : float or array_like
        Speed [km/h].

    Returns
    -------
    float or numpy.ndarray
        Speed [m/s].

    Examples
    --------
    >>> kmh(72.0)
    20.0
    >>> kmh([36.0, 72.0])
    array([10., 20.])
    """
    if isinstance(v, (str, bytes, bool)):
        raise TypeError(f"speed [km/h] must be a number or array of numbers, got {v!r}")
    arr = np.asarray(v, dtype=float)
    return arr / 3.6 if arr.ndim else float(arr) / 3.6
