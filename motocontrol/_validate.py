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
    """``repr`` of a value for an error message, numpy scalars as plain Python numbers.

    Parameters
    ----------
    value : object
        The value to show.

    Returns
    -------
    str
        Its ``repr``; a numpy scalar is first converted to the Python number.
    """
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

    Returns
    -------
    numpy.ndarray
        ``value`` as a floating-point array (its own float dtype kept,
        otherwise float64), in the unit of ``what``.

    Raises
    ------
    TypeError
        If ``value`` (or an element) is not a real number.
    ValueError
        If ``value`` is a ragged nested sequence.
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
    """The suffix of a wheel's names in the model: ``"r"`` (rear) or ``"f"`` (front).

    Parameters
    ----------
    wheel : {"rear", "front"}
        The wheel.

    Returns
    -------
    str
        ``"r"`` or ``"f"``.

    Raises
    ------
    ValueError
        If ``wheel`` is neither ``"rear"`` nor ``"front"``.
    """
    if wheel == "rear":
        return "r"
    if wheel == "front":
        return "f"
    raise ValueError(f"wheel must be 'rear' or 'front', got {wheel!r}")


def check_speed(speed: float) -> float:
    """A forward speed, checked to be a positive finite real number.

    Parameters
    ----------
    speed : float
        Forward speed U [m/s].

    Returns
    -------
    float
        ``speed`` [m/s] as a Python float.

    Raises
    ------
    TypeError
        If ``speed`` is not a real number (booleans included).
    ValueError
        If ``speed`` is not positive and finite.
    """
    if isinstance(speed, bool) or not isinstance(speed, numbers.Real):
        raise TypeError(f"speed U [m/s] must be a real number, got {type(speed).__name__}")
    speed = float(speed)
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed U [m/s] must be positive and finite, got {speed!r}")
    return speed


def positive_finite(value, name, unit):
    """Return ``value`` as float, or raise ValueError/TypeError naming it.

    Parameters
    ----------
    value : float
        The quantity, in ``unit``.
    name : str
        Its name as printed in errors.
    unit : str
        Its unit as printed in errors (in brackets after ``name``).

    Returns
    -------
    float
        ``value`` [``unit``] as a Python float.

    Raises
    ------
    TypeError
        If ``value`` is not a real number (booleans included).
    ValueError
        If ``value`` is not positive and finite.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} [{unit}] must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} [{unit}] must be positive and finite, got {value!r}")
    return value


def signal_array(signal, name="signal"):
    """Validate a sampled signal: 1-D, non-empty, finite, not constant.

    Parameters
    ----------
    signal : array_like
        The samples, in the signal's own unit (e.g. [m/s^2]).
    name : str, optional
        How errors name the argument; default ``"signal"``.

    Returns
    -------
    numpy.ndarray
        The samples as a 1-D float array, in the unit of ``signal``.

    Raises
    ------
    TypeError
        If the samples are not real numbers.
    ValueError
        If the samples are complex, not 1-D, empty, contain NaN or inf, or
        are constant.
    """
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
    """A read-only copy of an array.

    Parameters
    ----------
    a : array_like
        The values (any unit; kept as given).
    dtype : data-type, optional
        The dtype of the copy; default float.

    Returns
    -------
    numpy.ndarray
        A new array of ``a`` with its ``writeable`` flag cleared.
    """
    a = np.array(a, dtype=dtype)
    a.setflags(write=False)
    return a


def count(name: str, value) -> int:
    """A count: an integer >= 1 (TypeError for a non-integer type, ValueError below 1).

    Parameters
    ----------
    name : str
        How errors name the argument.
    value : int
        The count [-].

    Returns
    -------
    int
        ``value`` as a Python int.

    Raises
    ------
    TypeError
        If ``value`` is not an integer (booleans included).
    ValueError
        If ``value`` is below 1.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer >= 1 (a count), got {type(value).__name__} "
                        f"{plain(value)}")
    if value < 1:
        raise ValueError(f"{name} must be an integer >= 1, got {int(value)}")
    return int(value)


def check_continuous(system, what: str = "system"):
    """Refuse a discrete-time python-control system (they are not supported yet).

    Parameters
    ----------
    system : object
        A python-control system (anything with a ``dt`` attribute), or any
        other object, which passes unchanged.
    what : str
        How the error names the system (e.g. ``"controller 'lqr'"``).

    Returns
    -------
    object
        ``system``, unchanged, when it is continuous-time (``dt`` 0) or
        timebase-free (``dt`` None, e.g. a static gain).

    Raises
    ------
    ValueError
        If ``system`` is discrete-time (``dt`` True or a sample time > 0),
        naming ``dt``.
    """
    dt = getattr(system, "dt", 0)
    if dt is None or (not isinstance(dt, bool) and isinstance(dt, numbers.Real) and dt == 0):
        return system
    shown = "True (unspecified sample time)" if dt is True else f"{plain(dt)} s"
    raise ValueError(
        f"{what} is discrete-time (dt = {shown}); motocontrol evaluates continuous-time "
        f"systems only (dt = 0): pass the continuous-time system (before control.c2d), "
        f"or design it in continuous time")
