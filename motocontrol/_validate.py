"""Input checks shared by every module: one definition of each, public names inside.

Each function returns the checked value (converted to float or a numpy
array) or raises TypeError (wrong type) or ValueError (bad value) with a
message naming the argument and its unit.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from .limits import MAX_SPEED, MIN_SPEED

__all__ = ["plain", "real_array", "check_speed", "wheel_suffix", "positive_finite",
           "available_memory", "check_memory",
           "signal_array", "readonly", "count", "number_text", "real_number",
           "check_names", "check_finite_result", "check_continuous"]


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
        try:
            return arr.astype(float)
        except OverflowError:
            raise ValueError(f"{what} must be finite: an element is an integer too large for a "
                             f"floating-point number (above 1.8e308)") from None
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
        If ``speed`` is not positive and finite, or outside
        :data:`~motocontrol.limits.MIN_SPEED` (0.1 km/h) to
        :data:`~motocontrol.limits.MAX_SPEED` (125 m/s, 450 km/h).
    """
    speed = real_number(speed, "speed U", "m/s")
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed U [m/s] must be positive and finite, got {speed!r}")
    if speed > MAX_SPEED:
        raise ValueError(
            f"speed U [m/s] = {speed:.6g} m/s ({speed * 3.6:.6g} km/h) is above the largest "
            f"accepted forward speed, MAX_SPEED = {MAX_SPEED:g} m/s ({MAX_SPEED * 3.6:g} km/h)")
    if speed < MIN_SPEED:
        raise ValueError(
            f"speed U [m/s] = {speed:.6g} m/s ({speed * 3.6:.6g} km/h) is below the smallest "
            f"accepted forward speed, MIN_SPEED = {MIN_SPEED:.6g} m/s ({MIN_SPEED * 3.6:g} km/h): "
            f"every excitation would lie below the standards' bands")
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
    value = real_number(value, name, unit)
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


def count(name: str, value, least: int = 1) -> int:
    """A count: an integer >= ``least`` (TypeError for a non-integer type, ValueError below).

    Parameters
    ----------
    name : str
        How errors name the argument.
    value : int
        The count [-].
    least : int
        The smallest value accepted (default 1).

    Returns
    -------
    int
        ``value`` as a Python int.

    Raises
    ------
    TypeError
        If ``value`` is not an integer (booleans included).
    ValueError
        If ``value`` is below ``least``.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer >= {least} (a count), got "
                        f"{type(value).__name__} {plain(value)}")
    if value < least:
        raise ValueError(f"{name} must be an integer >= {least}, got {int(value)}")
    return int(value)


def number_text(value) -> str:
    """A number for an error message, without printing a huge integer in full.

    Parameters
    ----------
    value : object
        The value to show.

    Returns
    -------
    str
        ``plain(value)``, except for an integer of more than 30 digits, which
        is described by its number of digits (Python refuses to print one of
        more than 4300 digits).
    """
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        v = int(value)
        if v.bit_length() > 100:
            digits = int((abs(v).bit_length() - 1) * math.log10(2)) + 1
            if abs(v) >= 10 ** digits:
                digits += 1
            return f"an integer of {digits} digits"
    try:
        return plain(value)
    except ValueError:  # a repr that Python refuses (e.g. a huge Fraction)
        return f"a {type(value).__name__} too large to print"


def real_number(value, name: str, unit: str) -> float:
    """A real number as a Python float; a huge integer is a ValueError, not an OverflowError.

    Parameters
    ----------
    value : float
        The argument, in ``unit``.
    name : str
        Its name as printed in errors.
    unit : str
        Its unit as printed in errors (in brackets after ``name``).

    Returns
    -------
    float
        ``value`` [``unit``] as a Python float (NaN and inf pass: the caller
        checks the range).

    Raises
    ------
    TypeError
        If ``value`` is not a real number (booleans, strings, None, complex
        numbers included).
    ValueError
        If ``value`` is too large for a floating-point number (an integer
        above about 1.8e308).
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} [{unit}] must be a real number, got {type(value).__name__} "
                        f"{number_text(value)}")
    try:
        return float(value)
    except OverflowError:
        raise ValueError(f"{name} [{unit}] must be finite, got {number_text(value)}, too large "
                         f"for a floating-point number (above 1.8e308)") from None


def check_names(value, what: str, known) -> tuple[str, ...]:
    """Signal names (one name or a sequence of distinct known names) as a tuple.

    The one check of every ``outputs=`` and ``inputs=`` argument.

    Parameters
    ----------
    value : str or sequence of str
        One name or several.
    what : str
        What the names are, as printed in errors (``"output"``, ``"input"``).
    known : sequence of str
        The accepted names.

    Returns
    -------
    tuple of str
        The names, in the order given (an empty sequence gives ``()``).

    Raises
    ------
    TypeError
        If ``value`` is neither a string nor an iterable of strings (e.g.
        ``outputs=3``), or an element is not a string.
    ValueError
        If the sequence names one signal twice, or holds an unknown name
        (with the closest known names as a "did you mean" suggestion, else
        the list of known names).
    """
    import difflib

    if isinstance(value, str):
        value = [value]
    if isinstance(value, (bytes, bytearray, numbers.Number)) or not hasattr(value, "__iter__"):
        raise TypeError(f"{what}s must be an {what} name or a sequence of {what} names, got "
                        f"{type(value).__name__} {number_text(value)}")
    names = tuple(value)
    for n in names:
        if not isinstance(n, str):
            raise TypeError(f"{what}s must be {what} names (strings), got {type(n).__name__} "
                            f"{number_text(n)} among them")
    known = tuple(known)
    unknown = [n for n in names if n not in known]
    if unknown:
        hints = []
        for n in unknown:
            # a short name ('head') first suggests the names it is a word of, accelerations
            # first ('z_head_ddot'), then the names spelled alike
            words = sorted((k for k in known if n in k.split("_")),
                           key=lambda k: (not k.endswith("_ddot"), len(k)))
            close = list(dict.fromkeys(words[:2]
                                       + difflib.get_close_matches(n, known, n=3, cutoff=0.6)))[:3]
            if close:
                hints.append(f"{n!r}: did you mean {' or '.join(repr(c) for c in close)}?")
        if len(hints) == len(unknown):
            raise ValueError(f"unknown {what} name(s) {unknown}; " + "; ".join(hints))
        raise ValueError(f"unknown {what} name(s) {unknown}" + "".join(f"; {h}" for h in hints)
                         + f"; known {what}s are: {', '.join(known)}")
    seen, dup = set(), []
    for n in names:
        if n in seen and n not in dup:
            dup.append(n)
        seen.add(n)
    if dup:
        raise ValueError(f"{what}s name the same {what} more than once: {dup}; give each "
                         f"{what} once")
    return names


def check_finite_result(values, what: str, inputs: str) -> None:
    """Safety net: raise if a computed result holds NaN or inf.

    Parameters
    ----------
    values : array_like
        The computed numbers (any unit).
    what : str
        What they are, e.g. ``"steady-state amplitudes of z_ddot"``.
    inputs : str
        The inputs they came from, as printed in the error (speed,
        excitations, parameters).

    Raises
    ------
    ValueError
        If any value is not finite, naming ``what`` and ``inputs``.
    """
    a = np.asarray(values)
    if a.dtype.kind in "fc" and not np.all(np.isfinite(a)):
        raise ValueError(f"the {what} came out non-finite (NaN or inf) for {inputs}: the inputs "
                         f"are beyond what double precision resolves; refusing to return them")


def check_continuous(system, what: str = "system"):
    """Refuse a discrete-time python-control system where only continuous time is supported.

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
        f"systems only here (dt = 0): pass the continuous-time system (before control.c2d), "
        f"or design it in continuous time")


def available_memory() -> int | None:
    """Memory available to this process's new allocations [bytes] (``MemAvailable``).

    Returns
    -------
    int or None
        None where the system does not say (no ``/proc/meminfo``).
    """
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


#: Share of the available memory one request may take [-].
MEMORY_SHARE = 0.8


def check_memory(nbytes: float, what: str, hint: str) -> None:
    """Refuse work whose arrays would not fit in the available memory, before allocating them.

    Parameters
    ----------
    nbytes : float
        The estimated size of the arrays [bytes].
    what : str
        What needs them, with the argument that sets the size (e.g.
        ``"a batch of 200000000 parameter sets"``).
    hint : str
        What to do instead.

    Raises
    ------
    ValueError
        If ``nbytes`` exceeds :data:`MEMORY_SHARE` of the available memory,
        naming both sizes.
    """
    avail = available_memory()
    if avail is not None and nbytes > MEMORY_SHARE * avail:
        raise ValueError(f"{what} needs about {nbytes / 2**30:.3g} GiB of memory, more than the "
                         f"{avail / 2**30:.3g} GiB available; {hint}")
