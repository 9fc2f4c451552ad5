"""Input checks shared by every module: one definition of each, public names inside.

Each function returns the checked value (converted to float or a numpy
array) or raises TypeError (wrong type) or ValueError (bad value) with a
message naming the argument and its unit.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = ["plain", "real_array", "check_speed", "wheel_suffix", "positive_finite",
           "signal_array", "readonly", "count"]


def plain(value) -> str:
    """``repr`` of a value for an error message, numpy scalars as plain Python numbers."""
    if isinstance(value, np.generic):
        value = value.item()
    return repr(value)


def real_array(value, what: str) -> np.ndarray:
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
                raise TypeError(f"{expected}, got {type(x).__name__} {plain(x)}{where}")
        return arr.astype(float)
    names = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "bytes",
             "M": "datetimes", "m": "timedeltas"}
    got = names.get(kind, f"dtype {arr.dtype}")
    sample = f" (e.g. {plain(arr.flat[0])})" if arr.size and kind in "USb" else ""
    raise TypeError(f"{expected}, got {got}{sample}")


def wheel_suffix(wheel: str) -> str:
    if wheel == "rear":
        return "r"
    if wheel == "front":
        return "f"
    raise ValueError(f"wheel must be 'rear' or 'front', got {wheel!r}")


def check_speed(speed: float) -> float:
    if isinstance(speed, bool) or not isinstance(speed, numbers.Real):
        raise TypeError(f"speed U [m/s] must be a real number, got {type(speed).__name__}")
    speed = float(speed)
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed U [m/s] must be positive and finite, got {speed!r}")
    return speed


def positive_finite(value, name, unit):
    """Return ``value`` as float, or raise ValueError/TypeError naming it."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} [{unit}] must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} [{unit}] must be positive and finite, got {value!r}")
    return value


def signal_array(signal, name="signal"):
    """Validate a sampled signal: 1-D, non-empty, finite, not constant."""
    x = np.asarray(signal)
    if np.iscomplexobj(x):
        raise ValueError(f"{name} must be real-valued, got complex samples")
    try:
        x = x.astype(float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be an array of real numbers") from exc
    if x.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array of samples, got shape {x.shape}")
    if x.size == 0:
        raise ValueError(f"{name} is empty: it needs at least 2 samples")
    if not np.all(np.isfinite(x)):
        bad = int(np.flatnonzero(~np.isfinite(x))[0])
        raise ValueError(f"{name} contains NaN or infinite samples (first at index {bad})")
    if x.size < 2 or np.ptp(x) == 0.0:
        raise ValueError(
            f"{name} is constant (zero variance, {x.size} sample(s)): it has no "
            "vibration content to analyse")
    return x


def readonly(a, dtype=float):
    a = np.array(a, dtype=dtype)
    a.setflags(write=False)
    return a


def count(name: str, value) -> int:
    """A count: an integer >= 1 (TypeError for a non-integer type, ValueError below 1)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer >= 1 (a count), got {type(value).__name__} "
                        f"{plain(value)}")
    if value < 1:
        raise ValueError(f"{name} must be an integer >= 1, got {int(value)}")
    return int(value)
