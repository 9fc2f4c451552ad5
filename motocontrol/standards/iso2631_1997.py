"""ISO 2631-1:1997 frequency weighting, weighted measures and comfort reaction.

:func:`weighting_filter` (``control.TransferFunction``),
:func:`weighting_response` (complex response on an ``omega`` grid),
:func:`frequency_weighted_signal`, :func:`weighted_rms`,
:func:`vibration_dose_value`, :func:`mtvv`, :func:`crest_factor`,
:func:`weighted_vibration` -> :class:`WeightedVibration`,
:func:`comfort_reaction` -> :class:`ComfortReaction`.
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

from .._validate import positive_finite, signal_array

__all__ = ["WEIGHTING_NAMES", "ISO2631_1_RANGE_HZ", "check_weighting", "weighting_filter",
           "weighting_response", "frequency_weighted_signal", "weighted_rms",
           "vibration_dose_value", "mtvv", "crest_factor", "WeightedVibration",
           "weighted_vibration", "ComfortReaction", "comfort_reaction", "COMFORT_SCALE"]


# ISO 2631-1:1997 frequency weighting
# ---------------------------------------------------------------------------

#: Parameters of the ISO 2631-1:1997 Annex A / ISO 8041 weighting filters
#: (frequencies [Hz], quality factors [-]): ISO 2631-1:1997, Annex A, Table A.2,
#: in the factored form Hh Hl Ht Hs of ISO 8041. ``None`` marks an absent Hs.
_WEIGHTINGS = {
    "Wk": dict(f1=0.4, f2=100.0, q1=1 / math.sqrt(2), q2=1 / math.sqrt(2),
               f3=12.5, f4=12.5, q4=0.63, f5=2.37, q5=0.91, f6=3.35, q6=0.91),
    "Wd": dict(f1=0.4, f2=100.0, q1=1 / math.sqrt(2), q2=1 / math.sqrt(2),
               f3=2.0, f4=2.0, q4=0.63, f5=None, q5=None, f6=None, q6=None),
}
#: Names accepted by :func:`weighting_filter`.
WEIGHTING_NAMES = tuple(_WEIGHTINGS)


def check_weighting(name):
    """Check an ISO 2631-1:1997 weighting name and give its filter parameters.

    Parameters
    ----------
    name : str
        A name in :data:`WEIGHTING_NAMES`: ``"Wk"`` (vertical) or ``"Wd"``
        (horizontal).

    Returns
    -------
    dict
        The filter parameters of Annex A, Table A.2: corner frequencies
        ``f1`` ... ``f6`` [Hz] and quality factors ``q1`` ... ``q6`` [-]
        (None where the Hs stage is absent).

    Raises
    ------
    TypeError
        If ``name`` is not a string.
    ValueError
        If ``name`` is not a known weighting.
    """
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
    x = signal_array(signal)
    fs = positive_finite(fs, "fs", "Hz")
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
    p = check_weighting(name)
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
    check_weighting(name)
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
    check_weighting(weighting)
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
    fs = positive_finite(fs, "fs", "Hz")
    y = frequency_weighted_signal(signal, fs, weighting, periodic=periodic)
    return float((np.sum(y ** 4) / fs) ** 0.25)


def _running_rms_max(y, fs, integration_time):
    tau = positive_finite(integration_time, "integration_time", "s")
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
    fs = positive_finite(fs, "fs", "Hz")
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
        a_w [m/s^2], VDV [m/s^1.75], MTVV [m/s^2] and crest factor [-].

    Raises
    ------
    ValueError, TypeError
        As :func:`frequency_weighted_signal`: a bad signal, ``fs`` [Hz]
        below 160 Hz, a record shorter than 1 s or than
        ``integration_time``, an unknown weighting.

    See Also
    --------
    weighted_rms, vibration_dose_value, mtvv, crest_factor : the measures one by one.
    weighting_filter : the Wk and Wd weightings as control.TransferFunction.
    motocontrol.ride.random_road_comfort : a_w of the model on a random road, in closed form.
    """
    fs = positive_finite(fs, "fs", "Hz")
    y = frequency_weighted_signal(signal, fs, weighting, periodic=periodic)
    a_w = float(np.sqrt(np.mean(y ** 2)))
    return WeightedVibration(
        weighting=weighting, a_w=a_w, vdv=float((np.sum(y ** 4) / fs) ** 0.25),
        mtvv=_running_rms_max(y, fs, integration_time),
        crest_factor=float(np.max(np.abs(y)) / a_w), duration_s=y.size / fs,
        integration_time_s=float(integration_time))


#: ISO 2631-1:1997 Annex C comfort reactions (public transport) to a_w [m/s^2]:
#: (reaction, from, to), each range taken as from <= a_w < to; the ranges overlap
#: as the standard prints them.
COMFORT_SCALE = (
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
        ``a_w`` [m/s^2] and the labels of every range containing it.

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
    labels = tuple(label for label, lo, hi in COMFORT_SCALE if lo <= a_w < hi)
    return ComfortReaction(a_w, labels)

