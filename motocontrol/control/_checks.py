"""Checks shared by the control modules: the error type, gains, pole locations."""

from __future__ import annotations

import math

import numpy as np

from .._validate import real_number

#: Wheel suffixes of the per-wheel signals, rear first.
WHEELS = ("r", "f")


class ControlDesignError(ValueError):
    """A controller that does not stabilize the loop, or an impossible request."""


# Shown where users meet it (tracebacks, the docs), not in this helper module.
ControlDesignError.__module__ = "motocontrol.control"


def gain(name: str, unit: str, value) -> float:
    """A non-negative finite real number, as a float.

    Parameters
    ----------
    name : str
        Argument name for the message.
    unit : str
        Its unit for the message.
    value : object
        The value to check.

    Returns
    -------
    float
        ``value`` as a float.

    Raises
    ------
    TypeError
        If ``value`` is not a real number (booleans included).
    ValueError
        If it is negative, NaN or infinite.
    """
    value = real_number(value, name, unit)  # the shared type check (huge integers too)
    if not math.isfinite(value) or value < 0:
        raise ValueError(f"{name} [{unit}] must be non-negative and finite, got {value!r}")
    return value


def pair(name: str, unit: str, value) -> tuple[float, float]:
    """A value per wheel: a scalar for both, or a (rear, front) pair.

    Parameters
    ----------
    name : str
        Argument name for the message.
    unit : str
        Its unit for the message.
    value : float or (float, float)
        One non-negative value for both wheels, or (rear, front).

    Returns
    -------
    tuple of float
        (rear, front).
    """
    if isinstance(value, (tuple, list, np.ndarray)):
        if len(value) != 2:
            raise ValueError(f"{name} [{unit}] must be a number or a (rear, front) pair")
        return gain(f"{name} (rear)", unit, value[0]), gain(f"{name} (front)", unit, value[1])
    v = gain(name, unit, value)
    return v, v


def check_stable(name: str, poles: np.ndarray) -> None:
    """Raise :class:`ControlDesignError` unless every pole has a negative real part.

    Parameters
    ----------
    name : str
        Design name for the message.
    poles : numpy.ndarray
        Closed-loop poles [1/s].

    Returns
    -------
    None
    """
    bad = poles[poles.real >= -1e-9 * np.maximum(1.0, np.abs(poles))]
    if bad.size:
        raise ControlDesignError(
            f"the {name} design does not stabilize the loop: closed-loop pole(s) "
            f"{', '.join(f'{p:.4g}' for p in bad[:6])} [1/s] have non-negative real part")


def check_stable_discrete(name: str, poles: np.ndarray) -> None:
    """Raise :class:`ControlDesignError` unless every z-plane pole lies inside the unit circle.

    Parameters
    ----------
    name : str
        Design name for the message.
    poles : numpy.ndarray
        Closed-loop poles of a discrete-time loop (z-plane) [-].

    Returns
    -------
    None
    """
    bad = poles[np.abs(poles) >= 1.0 - 1e-9]
    if bad.size:
        raise ControlDesignError(
            f"the {name} design does not stabilize the sampled-data loop: closed-loop "
            f"pole(s) {', '.join(f'{p:.4g}' for p in bad[:6])} (z-plane) have |z| >= 1")
