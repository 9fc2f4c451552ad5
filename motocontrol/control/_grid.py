"""Frequency grids for the loop diagnostics and norms, refined around lightly damped poles."""

from __future__ import annotations

import math

import numpy as np


def refined_grid(poles, f_lo: float, f_hi: float, *, per_decade: int = 100,
                 half_widths: float = 12.0, points: int = 41,
                 centre_points: int = 21) -> np.ndarray:
    """Log grid [Hz] on [f_lo, f_hi] with a linear patch around each oscillatory pole.

    Parameters
    ----------
    poles : array_like
        Poles [1/s]; each with positive imaginary part and natural frequency
        in the band gets ``points`` evenly spaced frequencies over +-
        ``half_widths`` half-power bandwidths ``zeta f_n`` (zeta floored at
        1e-6) around its natural frequency, and ``centre_points`` more
        spaced as ``tan`` of an even grid over the same span, densest at
        the resonance (21 points over +- 12 bandwidths are 0.15 bandwidth
        apart there: a sampled resonance peak is within 0.3 % of the true
        one).
    f_lo, f_hi : float
        Band [Hz], ``0 < f_lo < f_hi``.
    per_decade : int
        Log-spaced points per decade of the base grid.
    half_widths : float
        Half-width of each patch in half-power bandwidths.
    points : int
        Evenly spaced points per patch.
    centre_points : int
        Tangent-spaced points per patch.

    Returns
    -------
    numpy.ndarray
        Sorted unique frequencies [Hz].
    """
    decades = math.log10(f_hi / f_lo)
    grids = [np.logspace(math.log10(f_lo), math.log10(f_hi),
                         max(int(per_decade * decades) + 1, 50))]
    lam = np.asarray(poles, complex).ravel()
    for ev in lam[lam.imag > 0]:
        fn = abs(ev) / (2 * np.pi)
        zeta = max(-ev.real / abs(ev), 1e-6)
        if f_lo < fn < f_hi:
            # tangent spacing: dense at the resonance, +- half_widths at the ends
            x = np.concatenate([np.linspace(-half_widths, half_widths, points),
                                np.tan(np.linspace(-1.0, 1.0, centre_points)
                                       * math.atan(half_widths))])
            patch = fn + zeta * fn * x
            grids.append(patch[(patch >= f_lo) & (patch <= f_hi)])
    return np.unique(np.concatenate(grids))


def trapezoid(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Trapezoidal rule along the last axis.

    Parameters
    ----------
    y : numpy.ndarray
        Samples, last axis along ``x``.
    x : numpy.ndarray
        Abscissae.

    Returns
    -------
    numpy.ndarray
        The integral, one value per leading index.
    """
    return np.sum(0.5 * (y[..., 1:] + y[..., :-1]) * np.diff(x), axis=-1)
