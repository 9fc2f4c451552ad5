"""One-third-octave bands (IEC 61260-1, base 10) and band r.m.s. values.

:func:`third_octave_bands` -> :class:`OneThirdOctaveBands`;
:func:`band_rms` (sampled signal) and :func:`line_spectrum_band_rms`
(sinusoid amplitudes) -> :class:`BandSpectrum`. Works on any signal: the
result has the unit of the input.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.fft
import scipy.signal

from .._validate import positive_finite, readonly, signal_array

__all__ = ["OneThirdOctaveBands", "third_octave_bands", "BandSpectrum", "band_rms",
           "line_spectrum_band_rms", "BINS_PER_BAND"]


def _bands_or_default(bands):
    if bands is None:
        return third_octave_bands(1.0, 80.0)
    if not isinstance(bands, OneThirdOctaveBands):
        raise TypeError(
            f"bands must be a OneThirdOctaveBands (from third_octave_bands()), "
            f"got {type(bands).__name__}")
    return bands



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
        Nominal, lower and upper band frequencies [Hz], ascending.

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
    f_min = positive_finite(f_min, "f_min", "Hz")
    f_max = positive_finite(f_max, "f_max", "Hz")
    if f_min > f_max:
        raise ValueError(f"f_min [Hz] = {f_min!r} must not exceed f_max [Hz] = {f_max!r}")
    x = np.arange(_band_index_of(f_min), _band_index_of(f_max) + 1)
    centre = _F_REF * _G ** (x / 3.0)
    edges = _F_REF * _G ** ((np.append(x, x[-1] + 1) - 0.5) / 3.0)
    nominal = [float(f"{_NOMINAL_MANTISSA[k % 10]}e{(k - k % 10) // 10 + 3}")
               for k in x.tolist()]
    return OneThirdOctaveBands(
        index=readonly(x, int), nominal=readonly(nominal), centre=readonly(centre),
        lower=readonly(edges[:-1]), upper=readonly(edges[1:]))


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
        rms = readonly(self.rms)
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
            index=readonly(b.index[keep], int), nominal=readonly(b.nominal[keep]),
            centre=readonly(b.centre[keep]), lower=readonly(b.lower[keep]),
            upper=readonly(b.upper[keep]))
        dropped = np.sum(self.rms[~keep] ** 2)
        return BandSpectrum(sub, self.rms[keep],
                            math.sqrt(self.out_of_band_rms ** 2 + dropped), self.method)

    def __repr__(self):
        return (f"BandSpectrum({len(self.bands)} bands {self.bands.nominal[0]:g}-"
                f"{self.bands.nominal[-1]:g} Hz, total_rms={self.total_rms:.4g}, "
                f"method={self.method!r})")


#: Frequency bins of the periodogram required across the narrowest (lowest) band.
BINS_PER_BAND = 4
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

    See Also
    --------
    line_spectrum_band_rms : the same bands from sinusoid amplitudes (exact steady state).
    motocontrol.standards.iso2631_1978.iso2631_1978_exposure : the verdict of a band spectrum.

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
    x = signal_array(signal)
    fs = positive_finite(fs, "fs", "Hz")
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
    needed = BINS_PER_BAND / width
    if duration < needed:
        raise ValueError(
            f"signal: the record of {x.size} samples at fs = {fs:g} Hz lasts "
            f"{duration:.4g} s, too short for the lowest band (nominal "
            f"{bands.nominal[0]:g} Hz, width {width:.4g} Hz): the frequency "
            f"resolution fs/N must be at most 1/{BINS_PER_BAND} of that width, "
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


