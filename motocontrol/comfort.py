"""Ride comfort: one-third-octave analysis, ISO 2631:1978 boundaries, ISO 2631-1:1997 weighting.

This module is independent of the motorcycle model: it works on sampled
signals, on line spectra (sinusoid amplitudes from a steady-state solver) and
on frequency grids.

Contents
--------
One-third-octave bands (IEC 61260-1, base 10)
    :func:`third_octave_bands` -> :class:`OneThirdOctaveBands`
Band r.m.s. values
    :func:`band_rms` (sampled signal), :func:`line_spectrum_band_rms`
    (sinusoid amplitudes); both return a :class:`BandSpectrum`.
ISO 2631:1978 vertical boundaries
    :func:`iso2631_1978_boundary`, :func:`iso2631_1978_exposure`
    -> :class:`ExposureVerdict`.
ISO 2631-1:1997 frequency weighting
    :func:`weighting_filter` (``control.TransferFunction``),
    :func:`weighting_response` (complex response on an ``omega`` grid),
    :func:`frequency_weighted_signal`, :func:`weighted_rms`,
    :func:`vibration_dose_value`, :func:`mtvv`, :func:`crest_factor`,
    :func:`weighted_vibration` -> :class:`WeightedVibration`,
    :func:`comfort_reaction` -> :class:`ComfortReaction`.

Sources (secondary, as reproduced in the project's design notes DESIGN.md;
see the note on each table): IEC 61260-1 for the band definition,
ISO 2631:1978 for the vertical boundaries, ISO 2631-1:1997 Annex A / ISO 8041
for the weighting filters, ISO 2631-1:1997 Annex C for the comfort reaction
scale.

Units: frequencies in Hz (arguments named ``*_hz`` or ``frequencies``),
angular frequencies ``omega`` in rad/s, accelerations in m/s^2 (any unit
works for the band and weighting functions: the result has the unit of the
input), exposure times in hours.
"""

from __future__ import annotations

import functools
import math
import numbers
from dataclasses import dataclass

import control
import numpy as np
import scipy.fft
import scipy.signal

__all__ = [
    "OneThirdOctaveBands",
    "third_octave_bands",
    "BandSpectrum",
    "band_rms",
    "line_spectrum_band_rms",
    "ISO2631_1978_SOURCE",
    "ISO2631_1978_KINDS",
    "ISO2631_1978_EXPOSURES_H",
    "iso2631_1978_boundary",
    "ExposureVerdict",
    "iso2631_1978_exposure",
    "WEIGHTING_NAMES",
    "ISO2631_1_RANGE_HZ",
    "weighting_filter",
    "weighting_response",
    "frequency_weighted_signal",
    "weighted_rms",
    "vibration_dose_value",
    "mtvv",
    "crest_factor",
    "WeightedVibration",
    "weighted_vibration",
    "ComfortReaction",
    "comfort_reaction",
]


# ---------------------------------------------------------------------------
# validation helpers
# ---------------------------------------------------------------------------

def _positive_finite(value, name, unit):
    """Return ``value`` as float, or raise ValueError/TypeError naming it."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} [{unit}] must be a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} [{unit}] must be positive and finite, got {value!r}")
    return value


def _signal_array(signal, name="signal"):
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


def _bands_or_default(bands):
    if bands is None:
        return third_octave_bands(1.0, 80.0)
    if not isinstance(bands, OneThirdOctaveBands):
        raise TypeError(
            f"bands must be a OneThirdOctaveBands (from third_octave_bands()), "
            f"got {type(bands).__name__}")
    return bands


def _readonly(a, dtype=float):
    a = np.array(a, dtype=dtype)
    a.setflags(write=False)
    return a


# ---------------------------------------------------------------------------
# one-third-octave bands (IEC 61260-1, base 10)
# ---------------------------------------------------------------------------

#: Octave frequency ratio of IEC 61260-1 base-10 filters, G = 10^(3/10).
_G = 10.0 ** (3.0 / 10.0)
#: Reference frequency [Hz] of IEC 61260-1.
_F_REF = 1000.0
#: Mantissas of the nominal mid-band frequencies (IEC 61260-1 Annex E /
#: ISO 266 R10 series), for band index x = 0..9 modulo 10.
_NOMINAL_MANTISSA = ("1", "1.25", "1.6", "2", "2.5", "3.15", "4", "5", "6.3", "8")


def _band_index_of(frequency_hz):
    """Index x of the band [f_m G^-1/6, f_m G^1/6) that contains the frequency."""
    return int(math.floor(10.0 * math.log10(frequency_hz / _F_REF) + 0.5))


@dataclass(frozen=True, eq=False)
class OneThirdOctaveBands:
    """A contiguous set of one-third-octave bands (IEC 61260-1, base 10).

    Build it with :func:`third_octave_bands`. All arrays are read-only and
    have one entry per band, in ascending frequency.

    Attributes
    ----------
    index : numpy.ndarray of int
        Band number x of IEC 61260-1 (x = 0 is the 1000 Hz band, x = -30 the
        1 Hz band).
    nominal : numpy.ndarray
        Nominal mid-band frequency [Hz] (the label: 1, 1.25, 1.6, 2, ... ).
    centre : numpy.ndarray
        Exact mid-band frequency f_m = 1000 G^(x/3) [Hz], G = 10^(3/10).
    lower, upper : numpy.ndarray
        Band edges f_m G^(-1/6) and f_m G^(+1/6) [Hz]. Adjacent bands share
        their edge value exactly (``upper[i] == lower[i + 1]``).
    """

    index: np.ndarray
    nominal: np.ndarray
    centre: np.ndarray
    lower: np.ndarray
    upper: np.ndarray

    def __len__(self):
        return int(self.index.size)

    def find(self, frequencies_hz):
        """Position of the band containing each frequency, -1 if in none.

        Bands are half-open, ``lower <= f < upper``: a frequency exactly on
        the edge between two bands belongs to the upper one (the band whose
        lower edge it is); the top band's upper edge is outside.

        Parameters
        ----------
        frequencies_hz : array_like
            Frequencies [Hz].

        Returns
        -------
        int or numpy.ndarray of int
            Position 0 .. len(bands) - 1 into this object's arrays, or -1;
            an int for a scalar frequency.

        Examples
        --------
        >>> bands = third_octave_bands(1.0, 80.0)
        >>> bands.find([0.5, 1.0, 6.3, 100.0]).tolist()
        [-1, 0, 8, -1]
        """
        f = np.asarray(frequencies_hz, dtype=float)
        edges = np.append(self.lower, self.upper[-1])
        pos = np.searchsorted(edges, f, side="right") - 1
        pos = np.where((pos >= len(self)) | ~np.isfinite(f), -1, pos).astype(int)
        return int(pos) if pos.ndim == 0 else pos

    def __repr__(self):
        return (f"OneThirdOctaveBands({len(self)} bands, nominal "
                f"{self.nominal[0]:g} Hz to {self.nominal[-1]:g} Hz)")


def third_octave_bands(f_min=1.0, f_max=80.0):
    """One-third-octave bands of IEC 61260-1 (base 10) covering a frequency range.

    The bands returned run from the band containing ``f_min`` to the band
    containing ``f_max`` (so nominal labels may be passed directly:
    ``third_octave_bands(1, 80)`` gives the 20 bands labelled 1 ... 80 Hz).
    Band x has exact centre f_m = 1000 G^(x/3) [Hz] with G = 10^(3/10), edges
    f_m G^(-1/6) and f_m G^(1/6), and the nominal label of the R10 series
    (... 0.8, 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8, 10 ...), which
    extends to any decade.

    Parameters
    ----------
    f_min, f_max : float
        Lowest and highest frequency to cover [Hz]; 0 < f_min <= f_max.

    Returns
    -------
    OneThirdOctaveBands

    Raises
    ------
    ValueError
        If a frequency is not positive and finite, or f_min > f_max.

    Examples
    --------
    >>> bands = third_octave_bands(1.0, 80.0)
    >>> len(bands)
    20
    >>> bands.nominal[:5].tolist()
    [1.0, 1.25, 1.6, 2.0, 2.5]
    >>> print(f"{bands.centre[-1]:.4f} {bands.lower[0]:.4f} {bands.upper[0]:.4f}")
    79.4328 0.8913 1.1220
    """
    f_min = _positive_finite(f_min, "f_min", "Hz")
    f_max = _positive_finite(f_max, "f_max", "Hz")
    if f_min > f_max:
        raise ValueError(f"f_min [Hz] = {f_min!r} must not exceed f_max [Hz] = {f_max!r}")
    x = np.arange(_band_index_of(f_min), _band_index_of(f_max) + 1)
    centre = _F_REF * _G ** (x / 3.0)
    edges = _F_REF * _G ** ((np.append(x, x[-1] + 1) - 0.5) / 3.0)
    nominal = [float(f"{_NOMINAL_MANTISSA[k % 10]}e{(k - k % 10) // 10 + 3}")
               for k in x.tolist()]
    return OneThirdOctaveBands(
        index=_readonly(x, int), nominal=_readonly(nominal), centre=_readonly(centre),
        lower=_readonly(edges[:-1]), upper=_readonly(edges[1:]))


# ---------------------------------------------------------------------------
# band r.m.s.
# ---------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class BandSpectrum:
    """R.m.s. value per one-third-octave band.

    Attributes
    ----------
    bands : OneThirdOctaveBands
        The bands.
    rms : numpy.ndarray
        R.m.s. value in each band, in the unit of the analysed quantity
        ([m/s^2] for an acceleration).
    out_of_band_rms : float
        R.m.s. of the content outside all bands (mean removed for sampled
        signals), same unit.
    method : str
        How the values were obtained (``"periodogram, hann window"``,
        ``"periodogram, boxcar window"`` or ``"line spectrum"``).
    """

    bands: OneThirdOctaveBands
    rms: np.ndarray
    out_of_band_rms: float
    method: str

    def __post_init__(self):
        if not isinstance(self.bands, OneThirdOctaveBands):
            raise TypeError("bands must be a OneThirdOctaveBands")
        rms = _readonly(self.rms)
        if rms.shape != (len(self.bands),):
            raise ValueError(
                f"rms must have one value per band ({len(self.bands)}), got shape {rms.shape}")
        if not np.all(np.isfinite(rms)) or np.any(rms < 0):
            raise ValueError("rms [unit of the signal] must be finite and non-negative")
        object.__setattr__(self, "rms", rms)
        object.__setattr__(self, "out_of_band_rms", float(self.out_of_band_rms))

    @property
    def total_rms(self):
        """R.m.s. over all bands together (power sum of the band values)."""
        return float(np.sqrt(np.sum(self.rms ** 2)))

    def select(self, f_min, f_max):
        """The bands from the one containing ``f_min`` to the one containing ``f_max``.

        Parameters
        ----------
        f_min, f_max : float
            Frequency range [Hz], as in :func:`third_octave_bands`.

        Returns
        -------
        BandSpectrum
            The sub-spectrum; the power of the dropped bands is added to
            ``out_of_band_rms``.

        Raises
        ------
        ValueError
            If no band of this spectrum lies in the range.
        """
        wanted = third_octave_bands(f_min, f_max).index
        keep = np.isin(self.bands.index, wanted)
        if not np.any(keep):
            raise ValueError(
                f"no band of this spectrum (nominal {self.bands.nominal[0]:g} Hz to "
                f"{self.bands.nominal[-1]:g} Hz) lies in f_min..f_max = "
                f"{f_min:g}..{f_max:g} Hz")
        b = self.bands
        sub = OneThirdOctaveBands(
            index=_readonly(b.index[keep], int), nominal=_readonly(b.nominal[keep]),
            centre=_readonly(b.centre[keep]), lower=_readonly(b.lower[keep]),
            upper=_readonly(b.upper[keep]))
        dropped = np.sum(self.rms[~keep] ** 2)
        return BandSpectrum(sub, self.rms[keep],
                            math.sqrt(self.out_of_band_rms ** 2 + dropped), self.method)

    def __repr__(self):
        return (f"BandSpectrum({len(self.bands)} bands {self.bands.nominal[0]:g}-"
                f"{self.bands.nominal[-1]:g} Hz, total_rms={self.total_rms:.4g}, "
                f"method={self.method!r})")


#: Frequency bins of the periodogram required across the narrowest (lowest) band.
_BINS_PER_BAND = 4
_WINDOWS = ("hann", "boxcar")


def band_rms(signal, fs, bands=None, *, window="hann"):
    """One-third-octave band r.m.s. values of a sampled signal.

    Method: FFT (periodogram) with ideal band-edge integration. The mean is
    removed, the record is windowed, and the one-sided power spectral
    density (``scipy.signal.periodogram``, density scaling, which is
    power-correct for any window) is summed, bin by bin, over the bins whose
    frequency lies in each band ``[lower, upper)`` (Parseval). This is the
    same ideal-band definition as :func:`line_spectrum_band_rms`, so the two
    routes agree; it is exact for periodic records with the boxcar window,
    consistent for stationary records, fast (one FFT) and free of the start-up
    transients of a recursive filter bank. (A real IEC 61260-1 filter bank
    splits a tone near a band edge between two bands; the ideal bands here
    put it in one.)

    Parameters
    ----------
    signal : array_like
        1-D samples, e.g. acceleration [m/s^2], uniformly spaced in time.
    fs : float
        Sampling rate [Hz].
    bands : OneThirdOctaveBands, optional
        Bands to evaluate; default ``third_octave_bands(1, 80)``.
    window : {"hann", "boxcar"}, optional
        ``"hann"`` (default) for records that are not an integer number of
        periods: its leakage falls off fast, so a tone more than about two
        bins from a band edge is assigned to its band. ``"boxcar"`` for
        periodic records holding an integer number of periods of every
        component: then every tone falls on one bin and the result is exact.

    Returns
    -------
    BandSpectrum
        R.m.s. per band in the unit of ``signal``.

    Raises
    ------
    ValueError
        If the signal is empty, constant, or not finite; if ``fs`` [Hz] is
        not positive; if the upper edge of the top band is not below the
        Nyquist frequency fs/2; if the record is too short: the frequency
        resolution fs/N must be at most a quarter of the narrowest (lowest)
        band's width, i.e. the duration at least 4/(upper - lower) of the
        lowest band (17.33 s for the 1 Hz band, so that a tone in the band's
        middle keeps the Hann main lobe inside it); if ``window`` is unknown.

    Examples
    --------
    >>> import numpy as np
    >>> fs = 1000.0
    >>> t = np.arange(int(20 * fs)) / fs
    >>> a = 1.5 * np.sin(2 * np.pi * 6.3 * t)          # 1.5 m/s^2 peak at 6.3 Hz
    >>> spec = band_rms(a, fs)
    >>> print(f"{spec.rms[spec.bands.find(6.3)]:.4f}")  # 1.5/sqrt(2)
    1.0607
    """
    x = _signal_array(signal)
    fs = _positive_finite(fs, "fs", "Hz")
    bands = _bands_or_default(bands)
    if window not in _WINDOWS:
        raise ValueError(f"window must be one of {_WINDOWS}, got {window!r}")
    nyquist = fs / 2.0
    if bands.upper[-1] >= nyquist:
        raise ValueError(
            f"fs [Hz] = {fs:g} is too low for the top band (nominal "
            f"{bands.nominal[-1]:g} Hz, upper edge {bands.upper[-1]:.4g} Hz): the "
            f"Nyquist frequency fs/2 = {nyquist:g} Hz must exceed the upper edge, "
            f"i.e. fs > {2 * bands.upper[-1]:.4g} Hz")
    duration = x.size / fs
    width = bands.upper[0] - bands.lower[0]
    needed = _BINS_PER_BAND / width
    if duration < needed:
        raise ValueError(
            f"signal: the record of {x.size} samples at fs = {fs:g} Hz lasts "
            f"{duration:.4g} s, too short for the lowest band (nominal "
            f"{bands.nominal[0]:g} Hz, width {width:.4g} Hz): the frequency "
            f"resolution fs/N must be at most 1/{_BINS_PER_BAND} of that width, "
            f"i.e. the record must last at least {needed:.4g} s "
            "(or choose bands starting higher)")
    f, psd = scipy.signal.periodogram(x, fs=fs, window=window, detrend="constant",
                                      return_onesided=True, scaling="density")
    power = psd * (fs / x.size)  # mean square per bin [unit^2]
    pos = bands.find(f)
    inside = pos >= 0
    band_power = np.bincount(pos[inside], weights=power[inside], minlength=len(bands))
    out_power = float(np.sum(power[~inside]))
    return BandSpectrum(bands, np.sqrt(band_power), math.sqrt(out_power),
                        f"periodogram, {window} window")


def line_spectrum_band_rms(frequencies_hz, amplitudes, bands=None):
    """One-third-octave band r.m.s. values of a sum of sinusoids.

    The signal is ``sum_k |A_k| cos(2 pi f_k t + arg A_k)``. The r.m.s. of
    one line is ``|A_k| / sqrt(2)``; lines in the same band add in power
    (distinct frequencies are orthogonal). Lines given twice at the same
    frequency are first added as complex amplitudes (coherently).

    Band membership follows :meth:`OneThirdOctaveBands.find`: bands are
    half-open ``[lower, upper)``, so a line exactly on the edge between two
    bands goes to the upper band. Lines outside all bands (including a 0 Hz
    line) count in ``out_of_band_rms``.

    Parameters
    ----------
    frequencies_hz : array_like
        Line frequencies [Hz], finite and non-negative.
    amplitudes : array_like
        Peak amplitudes of the lines, same shape: complex (phase included) or
        real and non-negative, e.g. [m/s^2].
    bands : OneThirdOctaveBands, optional
        Bands to evaluate; default ``third_octave_bands(1, 80)``.

    Returns
    -------
    BandSpectrum
        R.m.s. per band in the unit of ``amplitudes``; ``method`` is
        ``"line spectrum"``.

    Raises
    ------
    ValueError
        On empty input, mismatched shapes, NaN/infinite or negative
        frequencies [Hz], NaN/infinite amplitudes, negative real amplitudes,
        or a frequency repeated with real amplitudes (their phases are
        needed to add them).

    Examples
    --------
    >>> spec = line_spectrum_band_rms([6.3, 7.0, 20.14], [1.0, 1.0, 0.5])
    >>> print(f"{spec.rms[spec.bands.find(6.3)]:.4f}")  # sqrt(0.5 + 0.5)
    1.0000
    >>> print(f"{spec.total_rms:.4f}")
    1.0607
    """
    f = np.atleast_1d(np.asarray(frequencies_hz, dtype=float))
    a = np.atleast_1d(np.asarray(amplitudes))
    bands = _bands_or_default(bands)
    if f.ndim != 1:
        raise ValueError(f"frequencies_hz [Hz] must be 1-D, got shape {f.shape}")
    if f.size == 0:
        raise ValueError("frequencies_hz [Hz] is empty: give at least one line")
    if a.shape != f.shape:
        raise ValueError(
            f"amplitudes must have the shape of frequencies_hz {f.shape}, got {a.shape}")
    if not np.all(np.isfinite(f)):
        raise ValueError("frequencies_hz [Hz] contains NaN or infinite values")
    if np.any(f < 0):
        raise ValueError(
            f"frequencies_hz [Hz] must be non-negative, got {f[f < 0][0]!r}")
    if np.iscomplexobj(a):
        a = a.astype(complex)
        if not np.all(np.isfinite(a)):
            raise ValueError("amplitudes [unit of the signal] contains NaN or infinite values")
    else:
        try:
            a = a.astype(float)
        except (TypeError, ValueError) as exc:
            raise TypeError("amplitudes must be real or complex numbers") from exc
        if not np.all(np.isfinite(a)):
            raise ValueError("amplitudes [unit of the signal] contains NaN or infinite values")
        if np.any(a < 0):
            raise ValueError(
                "amplitudes [unit of the signal] are peak amplitudes and must be "
                f"non-negative when real (pass complex values for a phase), got {a[a < 0][0]!r}")
    unique_f, inverse = np.unique(f, return_inverse=True)
    if unique_f.size < f.size:
        if not np.iscomplexobj(a):
            dup = unique_f[np.bincount(inverse) > 1][0]
            raise ValueError(
                f"frequencies_hz [Hz]: {dup:g} Hz appears more than once with real "
                "amplitudes; give complex amplitudes (with phase) so coincident "
                "lines can be added, or add them yourself")
        summed = np.zeros(unique_f.size, dtype=complex)
        np.add.at(summed, inverse, a)
        f, a = unique_f, summed
    power = np.abs(a) ** 2 / 2.0
    pos = bands.find(f)
    inside = pos >= 0
    band_power = np.bincount(pos[inside], weights=power[inside], minlength=len(bands))
    return BandSpectrum(bands, np.sqrt(band_power), math.sqrt(float(np.sum(power[~inside]))),
                        "line spectrum")


# ---------------------------------------------------------------------------
# ISO 2631:1978 vertical boundaries
# ---------------------------------------------------------------------------

ISO2631_1978_SOURCE = (
    "ISO 2631:1978 'Guide for the evaluation of human exposure to whole-body "
    "vibration', vertical (a_z) fatigue-decreased proficiency boundary, r.m.s. "
    "m/s^2 at the 4-8 Hz plateau, with its frequency law (f^-1/2 for 1-4 Hz, "
    "flat 4-8 Hz, proportional to f for 8-80 Hz) and the reduced comfort "
    "(FDP/3.15, -10 dB) and exposure limit (2 FDP, +6 dB) boundaries. "
    "Secondary source: the project's design notes (DESIGN.md), which "
    "reproduce the standard's values; the standard's own table rounds the law "
    "(e.g. 1 h: 2.36 at 1 Hz, 1.5 at 10 Hz, 11.8 at 80 Hz). The 1978 edition "
    "is superseded by ISO 2631-1.")

#: Exposure times of the ISO 2631:1978 boundaries [h]: 1, 16, 25 min, 1, 2.5, 4, 8, 16, 24 h.
ISO2631_1978_EXPOSURES_H = (1 / 60, 16 / 60, 25 / 60, 1.0, 2.5, 4.0, 8.0, 16.0, 24.0)
#: Fatigue-decreased proficiency boundary on the 4-8 Hz plateau [m/s^2 r.m.s.],
#: one value per entry of ISO2631_1978_EXPOSURES_H. Source: ISO2631_1978_SOURCE.
_FDP_PLATEAU = (2.8, 2.12, 1.8, 1.18, 0.71, 0.53, 0.315, 0.212, 0.14)
#: Boundary kinds and their factor on the FDP boundary (ISO 2631:1978).
_KIND_FACTOR = {
    "fatigue_decreased_proficiency": 1.0,
    "reduced_comfort": 1.0 / 3.15,
    "exposure_limit": 2.0,
}
ISO2631_1978_KINDS = tuple(_KIND_FACTOR)
_KIND_TEXT = {
    "fatigue_decreased_proficiency": "fatigue-decreased proficiency",
    "reduced_comfort": "reduced comfort",
    "exposure_limit": "exposure limit",
}
_LOG_T = np.log(np.array(ISO2631_1978_EXPOSURES_H))
_LOG_P = np.log(np.array(_FDP_PLATEAU))
_F_RANGE_1978 = (1.0, 80.0)


def _check_kind(kind):
    if kind not in _KIND_FACTOR:
        raise ValueError(f"kind must be one of {ISO2631_1978_KINDS}, got {kind!r}")
    return _KIND_FACTOR[kind]


def _frequency_shape_1978(f):
    """ISO 2631:1978 a_z frequency law relative to the 4-8 Hz plateau."""
    f = np.asarray(f, dtype=float)
    return np.where(f < 4.0, np.sqrt(4.0 / f), np.where(f <= 8.0, 1.0, f / 8.0))


def _plateau_1978(exposure_h):
    """FDP plateau level [m/s^2] at an exposure time, log-log interpolated."""
    return float(np.exp(np.interp(math.log(exposure_h), _LOG_T, _LOG_P)))


def _format_time(hours):
    if hours < 1.0 - 1e-12:
        return f"{hours * 60:.3g} min"
    return f"{hours:.3g} h"


def iso2631_1978_boundary(frequencies_hz, exposure_h, kind):
    """ISO 2631:1978 vertical (a_z) boundary value [m/s^2 r.m.s.].

    The boundary is ``factor(kind) * P(T) * S(f)``: P(T) the fatigue-decreased
    proficiency (FDP) level on the 4-8 Hz plateau at exposure time T (table in
    ``ISO2631_1978_EXPOSURES_H`` / source ``ISO2631_1978_SOURCE``), S(f) the
    frequency law, (4/f)^(1/2) for 1-4 Hz, 1 for 4-8 Hz, f/8 for 8-80 Hz,
    and the factor 1 (FDP), 1/3.15 (reduced comfort) or 2 (exposure limit).
    Between the standard's exposure times P is interpolated linearly in
    log(level) against log(time), i.e. as a power law between neighbours: the
    standard presents its exposure dependence on logarithmic scales and its
    times are roughly geometric, so log-log is the scale on which the
    tabulated curve is smooth; there is no extrapolation beyond 1 min-24 h.

    Parameters
    ----------
    frequencies_hz : float or array_like
        Frequencies [Hz] within 1-80 Hz. For a one-third-octave band pass its
        nominal centre (the standard tabulates its boundaries per nominal
        band); :func:`iso2631_1978_exposure` does so.
    exposure_h : float
        Exposure time [h], 1/60 (1 min) to 24.
    kind : {"fatigue_decreased_proficiency", "reduced_comfort", "exposure_limit"}
        Which boundary.

    Returns
    -------
    float or numpy.ndarray
        Boundary r.m.s. acceleration [m/s^2], shaped like ``frequencies_hz``.

    Raises
    ------
    ValueError
        On an unknown kind, a frequency outside 1-80 Hz or not finite, or an
        exposure time that is not positive or lies outside 1 min-24 h.

    Examples
    --------
    >>> print(f"{iso2631_1978_boundary(1.0, 1.0, 'fatigue_decreased_proficiency'):.3f}")
    2.360
    >>> print(f"{iso2631_1978_boundary(6.3, 4.0, 'reduced_comfort'):.4f}")  # 0.53/3.15
    0.1683
    """
    factor = _check_kind(kind)
    if isinstance(exposure_h, bool) or not isinstance(exposure_h, numbers.Real):
        raise TypeError(f"exposure_h [h] must be a real number, got {exposure_h!r}")
    exposure_h = float(exposure_h)
    if not math.isfinite(exposure_h) or exposure_h <= 0:
        raise ValueError(f"exposure_h [h] must be positive and finite, got {exposure_h!r}")
    t_lo, t_hi = ISO2631_1978_EXPOSURES_H[0], ISO2631_1978_EXPOSURES_H[-1]
    if not (t_lo * (1 - 1e-12) <= exposure_h <= t_hi * (1 + 1e-12)):
        raise ValueError(
            f"exposure_h [h] = {exposure_h!r} is outside the standard's range "
            f"1 min ({t_lo:.6g} h) to 24 h")
    f = np.asarray(frequencies_hz, dtype=float)
    if not np.all(np.isfinite(f)):
        raise ValueError("frequencies_hz [Hz] contains NaN or infinite values")
    lo, hi = _F_RANGE_1978
    if np.any((f < lo) | (f > hi)):
        bad = f[(f < lo) | (f > hi)].flat[0]
        raise ValueError(
            f"frequencies_hz [Hz]: {bad:g} Hz is outside the ISO 2631:1978 range 1-80 Hz")
    value = factor * _plateau_1978(exposure_h) * _frequency_shape_1978(f)
    return float(value) if value.ndim == 0 else value


@dataclass(frozen=True)
class ExposureVerdict:
    """Allowed exposure time of a band spectrum under an ISO 2631:1978 boundary.

    Attributes
    ----------
    kind : str
        Boundary kind (one of ``ISO2631_1978_KINDS``).
    exposure_h : float
        Longest exposure [h] for which every band stays at or under the
        boundary. With ``relation == "<"`` it is 1/60 (the spectrum exceeds
        even the 1 min boundary); with ``relation == ">="`` it is 24 (the
        spectrum is under the 24 h boundary).
    relation : str
        ``"="`` (interpolated within 1 min-24 h), ``"<"`` or ``">="``.
    limiting_band_hz : float or None
        Nominal centre [Hz] of the band that reaches the boundary first;
        None when no band has any content.
    verdict : str
        Plain text, e.g. ``"between the 2.5 h and 4 h reduced comfort boundaries"``.
    """

    kind: str
    exposure_h: float
    relation: str
    limiting_band_hz: float | None
    verdict: str

    @property
    def exposure_text(self):
        """The exposure time as text, e.g. ``"3.16 h"``, ``"< 1 min"``, ``">= 24 h"``."""
        prefix = "" if self.relation == "=" else self.relation + " "
        return prefix + _format_time(self.exposure_h)


def iso2631_1978_exposure(spectrum, kind):
    """Longest exposure for which a band spectrum stays under an ISO 2631:1978 boundary.

    Every band is compared with the boundary at its nominal centre
    frequency. Because all boundaries share one time dependence P(T) (see
    :func:`iso2631_1978_boundary`), the limiting band is the one with the
    largest ratio ``rms / (factor * S(f_nominal))`` (the first such band on a
    tie), and the allowed time is where P(T) equals that ratio, found with
    the same log-log interpolation. A result within 1e-9 (relative) of one
    of the standard's times is reported as on that boundary.

    Parameters
    ----------
    spectrum : BandSpectrum
        Band r.m.s. values [m/s^2]; all its bands must lie within 1-80 Hz
        (nominal): use ``spectrum.select(1, 80)`` for a wider spectrum.
    kind : {"fatigue_decreased_proficiency", "reduced_comfort", "exposure_limit"}
        Which boundary.

    Returns
    -------
    ExposureVerdict

    Raises
    ------
    ValueError
        On an unknown kind or bands outside 1-80 Hz.

    Examples
    --------
    >>> spec = line_spectrum_band_rms([6.3], [0.3])  # 0.212 m/s^2 r.m.s. at 6.3 Hz
    >>> v = iso2631_1978_exposure(spec, "reduced_comfort")
    >>> v.verdict
    'between the 2.5 h and 4 h reduced comfort boundaries'
    >>> v.exposure_text, v.limiting_band_hz
    ('2.76 h', 6.3)
    """
    if not isinstance(spectrum, BandSpectrum):
        raise TypeError(f"spectrum must be a BandSpectrum, got {type(spectrum).__name__}")
    factor = _check_kind(kind)
    nominal = spectrum.bands.nominal
    lo, hi = _F_RANGE_1978
    if nominal[0] < lo or nominal[-1] > hi:
        raise ValueError(
            f"spectrum: bands nominal {nominal[0]:g}-{nominal[-1]:g} Hz go beyond the "
            "ISO 2631:1978 range 1-80 Hz; use spectrum.select(1, 80)")
    text = _KIND_TEXT[kind]
    t = ISO2631_1978_EXPOSURES_H
    names = [_format_time(ti) for ti in t]
    ratio = spectrum.rms / (factor * _frequency_shape_1978(nominal))
    if not np.any(ratio > 0):
        return ExposureVerdict(kind, t[-1], ">=", None,
                               f"below the {names[-1]} {text} boundary (no content in the bands)")
    k = int(np.argmax(ratio))
    q = float(ratio[k])
    band = float(nominal[k])
    p = np.array(_FDP_PLATEAU)
    on = np.flatnonzero(np.isclose(q, p, rtol=1e-9, atol=0.0))
    if on.size:
        i = int(on[0])
        return ExposureVerdict(kind, t[i], "=", band, f"on the {names[i]} {text} boundary")
    if q > p[0]:
        return ExposureVerdict(kind, t[0], "<", band, f"above the {names[0]} {text} boundary")
    if q < p[-1]:
        return ExposureVerdict(kind, t[-1], ">=", band, f"below the {names[-1]} {text} boundary")
    exposure = float(np.exp(np.interp(math.log(q), _LOG_P[::-1], _LOG_T[::-1])))
    i = int(np.searchsorted(-p, -q))  # p[i - 1] > q > p[i]
    return ExposureVerdict(kind, exposure, "=", band,
                           f"between the {names[i - 1]} and {names[i]} {text} boundaries")


# ---------------------------------------------------------------------------
# ISO 2631-1:1997 frequency weighting
# ---------------------------------------------------------------------------

#: Parameters of the ISO 2631-1:1997 Annex A / ISO 8041 weighting filters
#: (frequencies [Hz], quality factors [-]). Source: DESIGN.md (secondary),
#: which reproduces the standard's filter parameters. ``None`` marks an absent Hs.
_WEIGHTINGS = {
    "Wk": dict(f1=0.4, f2=100.0, q1=1 / math.sqrt(2), q2=1 / math.sqrt(2),
               f3=12.5, f4=12.5, q4=0.63, f5=2.37, q5=0.91, f6=3.35, q6=0.91),
    "Wd": dict(f1=0.4, f2=100.0, q1=1 / math.sqrt(2), q2=1 / math.sqrt(2),
               f3=2.0, f4=2.0, q4=0.63, f5=None, q5=None, f6=None, q6=None),
}
#: Names accepted by :func:`weighting_filter`.
WEIGHTING_NAMES = tuple(_WEIGHTINGS)


def _check_weighting(name):
    if not isinstance(name, str):
        raise TypeError(f"weighting must be a weighting name (str), one of {WEIGHTING_NAMES}, "
                        f"got {type(name).__name__} {name!r}")
    if name not in _WEIGHTINGS:
        raise ValueError(f"weighting must be one of {WEIGHTING_NAMES}, got {name!r}")
    return _WEIGHTINGS[name]


#: Frequency range of ISO 2631-1:1997 for health, comfort and perception [Hz]
#: (clause 1, Scope); the weighted measures need fs/2 at or above its top.
ISO2631_1_RANGE_HZ = (0.5, 80.0)
#: Shortest record [s] the weighted measures accept: the standard's running
#: r.m.s. integration time (ISO 2631-1:1997, 6.3.1, tau = 1 s recommended),
#: the shortest averaging it uses. One period of the 0.5 Hz lower limit (2 s)
#: would also resolve content down there, but would reject legitimate
#: evaluations of records whose content lies well above it (e.g. 1.5 s of a
#: wheel nonuniformity at 6 Hz or more, as compare_controllers uses).
_MIN_WEIGHTED_RECORD_S = 1.0


def _weighted_record(signal, fs):
    """Validate a record for the weighted measures: (samples, fs)."""
    x = _signal_array(signal)
    fs = _positive_finite(fs, "fs", "Hz")
    top = ISO2631_1_RANGE_HZ[1]
    if fs / 2.0 < top:
        raise ValueError(
            f"fs [Hz] = {fs:g} is too low for the ISO 2631-1 frequency range "
            f"{ISO2631_1_RANGE_HZ[0]:g}-{top:g} Hz: the Nyquist frequency fs/2 = {fs / 2:g} Hz "
            f"must be at least {top:g} Hz, i.e. fs >= {2 * top:g} Hz")
    duration = x.size / fs
    if duration < _MIN_WEIGHTED_RECORD_S * (1.0 - 1e-9):
        raise ValueError(
            f"signal: the record of {x.size} samples at fs = {fs:g} Hz lasts {duration:.4g} s, "
            f"shorter than the {_MIN_WEIGHTED_RECORD_S:g} s minimum of the weighted measures "
            f"(the ISO 2631-1 running r.m.s. integration time, its shortest averaging)")
    return x, fs


def weighting_filter(name):
    """ISO 2631-1:1997 frequency weighting as an analog transfer function.

    The ISO 8041 form H(s) = Hh Hl Ht Hs with s = j 2 pi f, w_i = 2 pi f_i:

    - band limiting high-pass  Hh = 1 / (1 + w1/(Q1 s) + (w1/s)^2)
    - band limiting low-pass   Hl = 1 / (1 + s/(Q2 w2) + (s/w2)^2)
    - a-v transition           Ht = (1 + s/w3) / (1 + s/(Q4 w4) + (s/w4)^2)
    - upward step              Hs = (1 + s/(Q5 w5) + (s/w5)^2) /
      (1 + s/(Q6 w6) + (s/w6)^2) (w5/w6)^2

    Wk (vertical, seat): f1 0.4, f2 100, Q1 = Q2 = 1/sqrt(2), f3 = f4 = 12.5,
    Q4 0.63, f5 2.37, Q5 0.91, f6 3.35, Q6 0.91 (Hz). Wd (horizontal): f1 0.4,
    f2 100, Q1 = Q2 = 1/sqrt(2), f3 = f4 = 2.0, Q4 0.63, no Hs.

    Parameters
    ----------
    name : {"Wk", "Wd"}
        Weighting name.

    Returns
    -------
    control.TransferFunction
        SISO, continuous time, acceleration in -> weighted acceleration out
        (dimensionless gain), with system name ``name``. A new object on
        every call.

    Raises
    ------
    ValueError
        If ``name`` is not a known weighting (the message lists them).
    TypeError
        If ``name`` is not a string.

    Examples
    --------
    >>> import numpy as np
    >>> Wk = weighting_filter("Wk")
    >>> print(f"{abs(Wk(2j * np.pi * 6.3)):.3f}")
    1.054
    """
    p = _check_weighting(name)
    w1, w2, w3, w4 = (2 * math.pi * p[k] for k in ("f1", "f2", "f3", "f4"))
    # each factor multiplied out to polynomials in s
    hh = control.tf([1.0, 0.0, 0.0], [1.0, w1 / p["q1"], w1 ** 2])
    hl = control.tf([w2 ** 2], [1.0, w2 / p["q2"], w2 ** 2])
    ht = control.tf([w4 ** 2 / w3, w4 ** 2], [1.0, w4 / p["q4"], w4 ** 2])
    h = hh * hl * ht
    if p["f5"] is not None:
        w5, w6 = 2 * math.pi * p["f5"], 2 * math.pi * p["f6"]
        # (w5/w6)^2 * (1 + s/(Q5 w5) + (s/w5)^2) / (1 + s/(Q6 w6) + (s/w6)^2)
        h = h * control.tf([1.0, w5 / p["q5"], w5 ** 2], [1.0, w6 / p["q6"], w6 ** 2])
    return control.tf(h.num[0][0], h.den[0][0], name=name)


@functools.lru_cache(maxsize=None)
def _cached_filter(name):
    return weighting_filter(name)


def weighting_response(name, omega):
    """Complex frequency response of an ISO 2631-1 weighting on an omega grid.

    Evaluates the transfer function of :func:`weighting_filter` at
    ``s = j omega`` with python-control (``TransferFunction.__call__``,
    vectorised; about 7 ms for 10^5 frequencies); use it for closed-form weighted r.m.s. values such as
    ``a_w^2 = integral |W(j 2 pi f)|^2 |H(j 2 pi f)|^2 S(f) df``.

    Parameters
    ----------
    name : {"Wk", "Wd"}
        Weighting name.
    omega : array_like
        Angular frequencies [rad/s], finite.

    Returns
    -------
    numpy.ndarray of complex
        W(j omega) (dimensionless), shaped like ``omega``.

    Raises
    ------
    ValueError
        On an unknown weighting or non-finite ``omega``.
    TypeError
        If ``name`` is not a string.

    Examples
    --------
    >>> import numpy as np
    >>> w = weighting_response("Wd", 2 * np.pi * np.array([0.0, 1.0]))
    >>> print(np.round(np.abs(w), 3).tolist())
    [0.0, 1.011]
    """
    _check_weighting(name)
    w = np.asarray(omega, dtype=float)
    if not np.all(np.isfinite(w)):
        raise ValueError("omega [rad/s] contains NaN or infinite values")
    response = _cached_filter(name)(1j * w.ravel(), squeeze=True)
    return np.asarray(response, dtype=complex).reshape(w.shape)


def _settling_time(name):
    """Time [s] for the weighting's impulse response to decay by e^-40."""
    poles = _cached_filter(name).poles()
    return 40.0 / float(np.min(-poles.real))


def frequency_weighted_signal(signal, fs, weighting, *, periodic=True):
    """Apply an ISO 2631-1 frequency weighting to a sampled signal.

    Method: frequency-domain multiplication. The record's FFT is multiplied
    by the exact analog response W(j 2 pi f_k) at each bin and transformed
    back. This applies the weighting exactly, with no bilinear-transform
    frequency warping or sampling-rate dependence of the filter, and is
    fast (one FFT pair).

    Parameters
    ----------
    signal : array_like
        1-D acceleration samples [m/s^2], uniformly spaced.
    fs : float
        Sampling rate [Hz].
    weighting : {"Wk", "Wd"}
        Weighting name.
    periodic : bool, optional
        True (default): the record is taken as one period of a periodic
        signal (circular convolution). This is the exact steady-state
        weighted response of a periodic record holding an integer number of
        periods, without a start-up transient. False: the weighting filter
        starts from rest at the first sample (the causal response, as a
        meter switched on at t = 0 would give); computed exactly by padding
        with zeros past the filter's settling time (impulse response decayed
        by e^-40), so there is no wrap-around.

    Returns
    -------
    numpy.ndarray
        Weighted signal [m/s^2], same length.

    Raises
    ------
    ValueError
        On an empty, constant or non-finite signal; ``fs`` [Hz] not
        positive or below 160 Hz (the Nyquist frequency fs/2 must reach
        the top of the ISO 2631-1 range, 80 Hz, clause 1); a record
        shorter than 1 s (the standard's running r.m.s. integration time,
        its shortest averaging; records of content near the 0.5 Hz lower
        limit need at least one period, 2 s, to resolve it); an unknown
        weighting.
    TypeError
        If ``weighting`` is not a string.

    Notes
    -----
    These checks apply to every weighted measure (:func:`weighted_rms`,
    :func:`vibration_dose_value`, :func:`mtvv`, :func:`crest_factor`,
    :func:`weighted_vibration`), which all weight through this function.
    """
    _check_weighting(weighting)
    x, fs = _weighted_record(signal, fs)
    n = x.size
    m = n if periodic else scipy.fft.next_fast_len(
        n + int(math.ceil(_settling_time(weighting) * fs)), real=True)
    spectrum = np.fft.rfft(x, m)
    omega = 2 * np.pi * np.fft.rfftfreq(m, 1.0 / fs)
    return np.fft.irfft(spectrum * weighting_response(weighting, omega), m)[:n]


def weighted_rms(signal, fs, weighting, *, periodic=True):
    """Frequency-weighted r.m.s. acceleration a_w (ISO 2631-1:1997, Eq. 1).

    ``a_w = sqrt(mean(a_w(t)^2))`` of :func:`frequency_weighted_signal`.

    Parameters
    ----------
    signal : array_like
        1-D acceleration samples [m/s^2].
    fs : float
        Sampling rate [Hz].
    weighting : {"Wk", "Wd"}
        Weighting name (multiplying factors k are not applied).
    periodic : bool, optional
        See :func:`frequency_weighted_signal`.

    Returns
    -------
    float
        a_w [m/s^2].

    Raises
    ------
    ValueError, TypeError
        As :func:`frequency_weighted_signal`: a bad signal, ``fs`` [Hz]
        below 160 Hz, a record shorter than 1 s, an unknown weighting.

    Examples
    --------
    >>> import numpy as np
    >>> fs = 500.0
    >>> t = np.arange(int(10 * fs)) / fs
    >>> a = 2.0 * np.sin(2 * np.pi * 4.0 * t)   # 40 whole periods
    >>> aw = weighted_rms(a, fs, "Wk")
    >>> w4 = abs(weighting_response("Wk", 2 * np.pi * 4.0))
    >>> print(f"{aw:.6f} {2.0 / np.sqrt(2) * w4:.6f}")
    1.367801 1.367801
    """
    y = frequency_weighted_signal(signal, fs, weighting, periodic=periodic)
    return float(np.sqrt(np.mean(y ** 2)))


def vibration_dose_value(signal, fs, weighting, *, periodic=True):
    """Fourth-power vibration dose value VDV (ISO 2631-1:1997, Eq. 3).

    ``VDV = (integral a_w(t)^4 dt)^(1/4)`` over the record, the integral
    taken as the sum of samples times 1/fs.

    Parameters
    ----------
    signal : array_like
        1-D acceleration samples [m/s^2].
    fs : float
        Sampling rate [Hz].
    weighting : {"Wk", "Wd"}
        Weighting name.
    periodic : bool, optional
        See :func:`frequency_weighted_signal`.

    Returns
    -------
    float
        VDV [m/s^1.75].

    Raises
    ------
    ValueError, TypeError
        As :func:`frequency_weighted_signal`: a bad signal, ``fs`` [Hz]
        below 160 Hz, a record shorter than 1 s, an unknown weighting.
    """
    fs = _positive_finite(fs, "fs", "Hz")
    y = frequency_weighted_signal(signal, fs, weighting, periodic=periodic)
    return float((np.sum(y ** 4) / fs) ** 0.25)


def _running_rms_max(y, fs, integration_time):
    tau = _positive_finite(integration_time, "integration_time", "s")
    n_tau = int(round(tau * fs))
    if n_tau < 1:
        raise ValueError(
            f"integration_time [s] = {tau:g} is shorter than one sample at fs = {fs:g} Hz")
    if n_tau > y.size:
        raise ValueError(
            f"signal: the record lasts {y.size / fs:.4g} s, shorter than the MTVV "
            f"integration_time [s] = {tau:g}")
    c = np.concatenate(([0.0], np.cumsum(y ** 2)))
    mean_square = (c[n_tau:] - c[:-n_tau]) / n_tau
    return float(np.sqrt(max(float(np.max(mean_square)), 0.0)))


def mtvv(signal, fs, weighting, *, integration_time=1.0, periodic=True):
    """Maximum transient vibration value MTVV (ISO 2631-1:1997, Eqs. 4-5).

    The largest running r.m.s. of the weighted signal, with linear
    integration over ``integration_time``:
    ``a_w(t0) = sqrt(1/tau * integral_{t0-tau}^{t0} a_w(t)^2 dt)``,
    MTVV = max over t0 (windows lying wholly inside the record; the window
    holds round(tau fs) samples).

    Parameters
    ----------
    signal : array_like
        1-D acceleration samples [m/s^2].
    fs : float
        Sampling rate [Hz].
    weighting : {"Wk", "Wd"}
        Weighting name.
    integration_time : float, optional
        tau [s]; 1 s as recommended by the standard.
    periodic : bool, optional
        See :func:`frequency_weighted_signal`.

    Returns
    -------
    float
        MTVV [m/s^2].

    Raises
    ------
    ValueError, TypeError
        As :func:`frequency_weighted_signal` (a bad signal, ``fs`` [Hz]
        below 160 Hz, a record shorter than 1 s, an unknown weighting), and
        if the record is shorter than ``integration_time`` [s].
    """
    fs = _positive_finite(fs, "fs", "Hz")
    y = frequency_weighted_signal(signal, fs, weighting, periodic=periodic)
    return _running_rms_max(y, fs, integration_time)


def crest_factor(signal, fs, weighting, *, periodic=True):
    """Crest factor: peak of the weighted signal over its r.m.s. a_w [-].

    Parameters
    ----------
    signal : array_like
        1-D acceleration samples [m/s^2].
    fs : float
        Sampling rate [Hz].
    weighting : {"Wk", "Wd"}
        Weighting name.
    periodic : bool, optional
        See :func:`frequency_weighted_signal`.

    Returns
    -------
    float
        ``max |a_w(t)| / a_w`` (sqrt(2) for a sinusoid).

    Raises
    ------
    ValueError, TypeError
        As :func:`frequency_weighted_signal`: a bad signal, ``fs`` [Hz]
        below 160 Hz, a record shorter than 1 s, an unknown weighting.
    """
    y = frequency_weighted_signal(signal, fs, weighting, periodic=periodic)
    return float(np.max(np.abs(y)) / np.sqrt(np.mean(y ** 2)))


@dataclass(frozen=True)
class WeightedVibration:
    """ISO 2631-1:1997 basic and additional evaluation of one signal.

    Attributes
    ----------
    weighting : str
        Weighting used ("Wk" or "Wd"); no multiplying factor k applied.
    a_w : float
        Frequency-weighted r.m.s. acceleration [m/s^2].
    vdv : float
        Fourth-power vibration dose value [m/s^1.75].
    mtvv : float
        Maximum transient vibration value, linear integration [m/s^2].
    crest_factor : float
        Peak over r.m.s. of the weighted signal [-].
    duration_s : float
        Record duration N/fs [s].
    integration_time_s : float
        MTVV integration time [s].
    """

    weighting: str
    a_w: float
    vdv: float
    mtvv: float
    crest_factor: float
    duration_s: float
    integration_time_s: float

    @property
    def mtvv_ratio(self):
        """MTVV / a_w [-] (ISO 2631-1 suggests the additional methods above 1.5)."""
        return self.mtvv / self.a_w

    @property
    def reaction(self):
        """Annex C comfort reaction of ``a_w`` (see :func:`comfort_reaction`)."""
        return comfort_reaction(self.a_w)


def weighted_vibration(signal, fs, weighting, *, integration_time=1.0, periodic=True):
    """a_w, VDV, MTVV and crest factor of a signal from a single weighting pass.

    Same definitions as :func:`weighted_rms`, :func:`vibration_dose_value`,
    :func:`mtvv` and :func:`crest_factor`.

    Parameters
    ----------
    signal : array_like
        1-D acceleration samples [m/s^2].
    fs : float
        Sampling rate [Hz].
    weighting : {"Wk", "Wd"}
        Weighting name.
    integration_time : float, optional
        MTVV integration time [s].
    periodic : bool, optional
        See :func:`frequency_weighted_signal`.

    Returns
    -------
    WeightedVibration

    Raises
    ------
    ValueError, TypeError
        As :func:`frequency_weighted_signal`: a bad signal, ``fs`` [Hz]
        below 160 Hz, a record shorter than 1 s or than
        ``integration_time``, an unknown weighting.
    """
    fs = _positive_finite(fs, "fs", "Hz")
    y = frequency_weighted_signal(signal, fs, weighting, periodic=periodic)
    a_w = float(np.sqrt(np.mean(y ** 2)))
    return WeightedVibration(
        weighting=weighting, a_w=a_w, vdv=float((np.sum(y ** 4) / fs) ** 0.25),
        mtvv=_running_rms_max(y, fs, integration_time),
        crest_factor=float(np.max(np.abs(y)) / a_w), duration_s=y.size / fs,
        integration_time_s=float(integration_time))


#: ISO 2631-1:1997 Annex C comfort reactions (public transport), ranges of
#: a_w [m/s^2]; each range is taken as lower <= a_w < upper.
_COMFORT_SCALE = (
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, math.inf),
)


@dataclass(frozen=True)
class ComfortReaction:
    """Comfort reaction of ISO 2631-1:1997 Annex C for a weighted r.m.s. value.

    Attributes
    ----------
    a_w : float
        Weighted r.m.s. acceleration [m/s^2] (overall total value).
    labels : tuple of str
        Every reaction whose range contains ``a_w`` (the standard's ranges
        overlap), from mildest to strongest; one or two labels.
    """

    a_w: float
    labels: tuple

    def __str__(self):
        return " / ".join(self.labels)


def comfort_reaction(a_w):
    """Likely comfort reaction to a weighted r.m.s. acceleration (ISO 2631-1 Annex C).

    The standard's ranges overlap: < 0.315 not uncomfortable; 0.315-0.63 a
    little uncomfortable; 0.5-1 fairly uncomfortable; 0.8-1.6 uncomfortable;
    1.25-2.5 very uncomfortable; > 2 extremely uncomfortable [m/s^2]. Every
    range containing ``a_w`` is returned, each range taken as
    ``lower <= a_w < upper`` (so 0.63 is "fairly uncomfortable" only, and
    every value has at least one label).

    Parameters
    ----------
    a_w : float
        Weighted r.m.s. acceleration [m/s^2], finite and non-negative.

    Returns
    -------
    ComfortReaction

    Raises
    ------
    ValueError
        If ``a_w`` [m/s^2] is negative or not finite.

    Examples
    --------
    >>> comfort_reaction(0.9).labels
    ('fairly uncomfortable', 'uncomfortable')
    >>> str(comfort_reaction(0.2))
    'not uncomfortable'
    """
    if isinstance(a_w, bool) or not isinstance(a_w, numbers.Real):
        raise TypeError(f"a_w [m/s^2] must be a real number, got {a_w!r}")
    a_w = float(a_w)
    if not math.isfinite(a_w) or a_w < 0:
        raise ValueError(f"a_w [m/s^2] must be finite and non-negative, got {a_w!r}")
    labels = tuple(label for label, lo, hi in _COMFORT_SCALE if lo <= a_w < hi)
    return ComfortReaction(a_w, labels)
