"""Weighted measures of steady states given as lines, against closed forms and mpmath.

The references are independent of the harmonic convolution the code uses:
closed forms of a sinusoid (VDV = a_pk (3T/8)^(1/4) over whole periods, the
MTVV of a window holding whole periods equal to the r.m.s., the crest factor
sqrt(2)), the long-time mean of the fourth power of two incommensurate tones,
and for multi-tone signals the integrals and maxima computed by mpmath at 30
digits directly from the time signal.
"""

import math

import mpmath as mp
import numpy as np
import pytest

from motocontrol import standards
from motocontrol.standards import periodic as pr

mp.mp.dps = 30


def _signal(freqs_hz, amps):
    """y(t) = Re(sum Y_k exp(j 2 pi f_k t)) as an mpmath function.

    Written out in real arithmetic, sum Re(Y_k) cos(w_k t) - Im(Y_k) sin(w_k t).
    """
    lines = [(2 * mp.pi * mp.mpf(f), mp.mpf(complex(a).real), mp.mpf(complex(a).imag))
             for f, a in zip(freqs_hz, amps)]

    def y(t):
        acc = mp.mpf(0)
        for w, a_re, a_im in lines:
            c, s = mp.cos_sin(w * t)
            acc += a_re * c - a_im * s
        return acc
    return y


def _quad(f, points):
    """The integral of f over the intervals between ``points`` (mpmath, 30 digits).

    Gauss-Legendre: the integrands here (powers of trigonometric sums) are
    entire, and the rule reaches 30 digits with about half the nodes of
    tanh-sinh (both agree to the 30 digits on these cases).
    """
    return mp.quad(f, points, method="gauss-legendre")


def _weighted(name, freqs_hz, amps):
    return np.asarray(amps) * standards.weighting_response(name, 2 * np.pi * np.asarray(freqs_hz))


# --------------------------------------------------------------------- single sinusoid
@pytest.mark.parametrize("name", [None, "Wk", "Wd", "Wh"])
def test_vdv_of_a_sinusoid_over_whole_periods(name):
    f, a_pk = 5.0, 1.7
    T = 8 * 3600.0  # 144000 whole periods
    peak = a_pk * (1.0 if name is None else abs(standards.weighting_response(name, 2 * np.pi * f)))
    vdv = pr.line_vibration_dose_value([2 * np.pi * f], [a_pk * np.exp(0.4j)], name, duration=T)
    assert vdv == pytest.approx(peak * (3 * T / 8) ** 0.25, rel=1e-13)


@pytest.mark.parametrize("f_hz, tau", [(2.0, 1.0), (0.5, 2.0), (3.0, 1.0), (1.25, 0.8)])
def test_mtvv_of_a_sinusoid_with_whole_periods_in_the_window_is_its_rms(f_hz, tau):
    w = 2 * np.pi * f_hz
    rms = pr.line_weighted_rms([w], [2.0 - 1j], "Wk")
    assert pr.line_mtvv([w], [2.0 - 1j], "Wk", integration_time=tau) == pytest.approx(rms,
                                                                                   rel=1e-12)
    assert rms == pytest.approx(abs(2 - 1j) * abs(standards.weighting_response("Wk", w))
                                / math.sqrt(2), rel=1e-14)


@pytest.mark.parametrize("f_hz", [0.1, 0.3, 0.7, 1.6])
def test_mtvv_of_a_sinusoid_with_a_window_of_part_periods(f_hz):
    # y = cos(w t): y^2 = (1 + cos 2wt)/2, its 1 s average peaks at (1 + |sin(w)/w|)/2
    w = 2 * np.pi * f_hz
    exact = math.sqrt((1 + abs(math.sin(w) / w)) / 2)
    assert pr.line_mtvv([w], [1.0], None) == pytest.approx(exact, rel=1e-8)


@pytest.mark.parametrize("name", [None, "Wk", "We"])
def test_crest_factor_of_a_sinusoid_is_sqrt_2(name):
    cf = pr.line_crest_factor([2 * np.pi * 7.0], [0.3 + 0.9j], name)
    assert cf == pytest.approx(math.sqrt(2), abs=1e-8)
    assert cf <= math.sqrt(2) * (1 + 1e-12)  # the search never overshoots


# --------------------------------------------------------------------- multi-tone
#: Commensurate cases (frequencies [Hz], complex amplitudes): a 1 Hz fundamental with
#: harmonics that make w_a + w_b = w_c + w_d in more than the trivial ways (1 + 3 = 2 + 2).
CASES = [
    ((2.0, 3.0), (1.0, 0.6j)),
    ((1.0, 2.0, 3.0), (1.0, 0.5 - 0.3j, 0.7j)),
    ((0.4, 1.0), (0.8, 0.5 + 0.2j)),  # period 5 s, longer than tau = 1 s
    ((6.0, 9.0, 15.0), (0.4j, -1.0, 0.25)),  # period 1/3 s
]


@pytest.mark.parametrize("freqs, amps", CASES)
def test_vdv_of_several_tones_against_an_mpmath_integral(freqs, amps):
    period = pr.line_period(2 * np.pi * np.array(freqs))
    y = _signal(freqs, _weighted("Wk", freqs, amps))
    one_period = _quad(lambda t: y(t) ** 4, mp.linspace(0, period, 9))
    T = 3 * period
    ref = float((3 * one_period) ** 0.25)
    vdv = pr.line_vibration_dose_value(2 * np.pi * np.array(freqs), amps, "Wk", duration=T)
    assert vdv == pytest.approx(ref, rel=1e-12)


@pytest.mark.parametrize("freqs, amps", CASES)
def test_rms_and_msdv_of_several_tones_against_an_mpmath_integral(freqs, amps):
    omega = 2 * np.pi * np.array(freqs)
    period = pr.line_period(omega)
    y = _signal(freqs, _weighted("Wf", freqs, amps))
    square = _quad(lambda t: y(t) ** 2, mp.linspace(0, period, 9))
    assert pr.line_weighted_rms(omega, amps, "Wf") == pytest.approx(
        float(mp.sqrt(square / period)), rel=1e-12)
    msdv = pr.line_motion_sickness_dose_value(omega, amps, duration=5 * period)
    assert msdv == pytest.approx(float(mp.sqrt(5 * square)), rel=1e-12)


def _mp_max(f, df, lo, hi, n=600):
    """Max of f on [lo, hi] by mpmath: a grid of n + 1 points, then the root of f' = 0
    bracketed by the best point's neighbours (a maximum at an end is the end value)."""
    ts = [lo + (hi - lo) * mp.mpf(i) / n for i in range(n + 1)]
    values = [f(t) for t in ts]
    i = max(range(n + 1), key=lambda k: values[k])
    if 0 < i < n and df(ts[i - 1]) > 0 > df(ts[i + 1]):
        t = mp.findroot(df, (ts[i - 1], ts[i + 1]), solver="anderson")
        return max(values[i], f(t))
    return values[i]


def _mp_max_at_critical_points(f, df, lo, hi, n=600):
    """Max of f on [lo, hi] by mpmath where f is dear and f' cheap: f at the ends and at
    each maximum of f inside, a root of f' where it turns from + to - on a grid of n + 1
    points, refined by bisection-safe root finding (f is evaluated a dozen times, not n)."""
    ts = [lo + (hi - lo) * mp.mpf(i) / n for i in range(n + 1)]
    slopes = [df(t) for t in ts]
    if max(abs(d) for d in slopes) < mp.mpf(10) ** (5 - mp.mp.dps):  # f is constant
        return f(lo)  # (a window of whole periods: the running mean square is the mean)
    candidates = [lo, hi] + [mp.findroot(df, (ts[i], ts[i + 1]), solver="anderson")
                             for i in range(n) if slopes[i] > 0 > slopes[i + 1]]
    return max(f(t) for t in candidates)


@pytest.mark.parametrize("freqs, amps", CASES)
def test_mtvv_of_several_tones_against_mpmath(freqs, amps):
    omega = 2 * np.pi * np.array(freqs)
    period = mp.mpf(pr.line_period(omega))
    tau = mp.mpf(1)
    y = _signal(freqs, _weighted("Wk", freqs, amps))

    def m(t0):  # running mean square, a direct integral of the signal
        return _quad(lambda t: y(t) ** 2, [t0 - tau, t0]) / tau

    def dm(t0):
        return (y(t0) ** 2 - y(t0 - tau) ** 2) / tau

    ref = float(mp.sqrt(_mp_max_at_critical_points(m, dm, mp.mpf(0), period)))
    assert pr.line_mtvv(omega, amps, "Wk") == pytest.approx(ref, rel=1e-8)


@pytest.mark.parametrize("freqs, amps", CASES)
def test_crest_factor_of_several_tones_against_mpmath(freqs, amps):
    omega = 2 * np.pi * np.array(freqs)
    period = mp.mpf(pr.line_period(omega))
    b = _weighted("Wd", freqs, amps)
    y = _signal(freqs, b)
    dy = _signal(freqs, b * 1j * omega)
    peak = max(_mp_max(y, dy, mp.mpf(0), period),
               _mp_max(lambda t: -y(t), lambda t: -dy(t), mp.mpf(0), period))
    rms = pr.line_weighted_rms(omega, amps, "Wd")
    assert pr.line_crest_factor(omega, amps, "Wd") == pytest.approx(float(peak) / rms, abs=2e-8)


def test_fourth_power_mean_of_incommensurate_tones_is_the_long_time_average():
    # A cos(w1 t) + B cos(w2 t + p), w1/w2 irrational: <y^4> = 3A^4/8 + 3B^4/8 + 3A^2B^2/2
    A, B, T = 1.3, 0.7, 1000.0
    omega = [1.0, math.sqrt(2)]
    assert pr.line_period(omega) is None
    vdv = pr.line_vibration_dose_value(omega, [A, B * np.exp(1j)], None, duration=T)
    mean4 = 3 * A ** 4 / 8 + 3 * B ** 4 / 8 + 3 * A ** 2 * B ** 2 / 2
    assert vdv == pytest.approx((T * mean4) ** 0.25, rel=1e-13)
    # the same two tones an octave apart are commensurate: 2 w1 + ... adds the
    # quadruples w1 + w1 = w2 (+ 0): <y^4> gains 3/2 A^2 B^2 cos(2 phi - p) terms
    vdv2 = pr.line_vibration_dose_value([1.0, 2.0], [A, B], None, duration=T)
    y = _signal([1 / (2 * math.pi), 2 / (2 * math.pi)], [A, B])
    ref = _quad(lambda t: y(t) ** 4, mp.linspace(0, 2 * mp.pi, 9)) / (2 * mp.pi)
    assert vdv2 == pytest.approx(float((T * ref) ** 0.25), rel=1e-12)


def test_incommensurate_lines_need_a_duration_for_mtvv_and_peak():
    omega, amps = [2 * np.pi * 1.0, 2 * np.pi * math.sqrt(3)], [1.0, 0.5]
    with pytest.raises(ValueError, match=r"no common period.*give duration \[s\]"):
        pr.line_mtvv(omega, amps, None)
    with pytest.raises(ValueError, match=r"no common period.*give duration \[s\]"):
        pr.line_crest_factor(omega, amps, None)
    # over a record: a direct mpmath maximum of the running mean square, at the ends
    # and at every maximum inside (each turn of its slope on a 300-point grid)
    T = 4.0
    y = _signal([1.0, math.sqrt(3)], amps)

    def m(t0):
        return _quad(lambda t: y(t) ** 2, [t0 - 1, t0])

    def dm(t0):
        return y(t0) ** 2 - y(t0 - 1) ** 2

    ref = float(mp.sqrt(_mp_max_at_critical_points(m, dm, mp.mpf(1), mp.mpf(T), n=300)))
    assert pr.line_mtvv(omega, amps, None, duration=T) == pytest.approx(ref, rel=1e-8)
    assert pr.line_crest_factor(omega, amps, None, duration=T) <= 1.5 / pr.line_weighted_rms(
        omega, amps, None)


def test_a_record_shorter_than_one_period_searches_only_the_record():
    # 0.2 Hz: period 5 s; in a 1.5 s record the 1 s windows end in [1, 1.5] s; the
    # reference is the running mean square's mpmath maximum over those ends only
    w = 2 * np.pi * 0.2
    y = _signal([0.2], [1.0])

    def m(t0):
        return _quad(lambda t: y(t) ** 2, [t0 - 1, t0])

    def dm(t0):
        return y(t0) ** 2 - y(t0 - 1) ** 2

    ref = float(mp.sqrt(_mp_max_at_critical_points(m, dm, mp.mpf(1), mp.mpf(1.5), n=100)))
    assert pr.line_mtvv([w], [1.0], None, duration=1.5) == pytest.approx(ref, rel=1e-6)
    assert pr.line_mtvv([w], [1.0], None, duration=1.5) < pr.line_mtvv([w], [1.0], None)


# --------------------------------------------------------------------- the sampled route
def test_lines_agree_with_the_sampled_measures_of_a_whole_period_record():
    freqs, amps = np.array([2.0, 3.0, 7.0]), np.array([1.0, 0.4j, 0.2 - 0.1j])
    fs, T = 400.0, 4.0  # 8, 12 and 28 whole periods
    t = np.arange(int(fs * T)) / fs
    x = np.real(np.exp(2j * np.pi * np.outer(t, freqs)) @ amps)
    omega = 2 * np.pi * freqs
    vib = standards.weighted_vibration(x, fs, "Wk")
    assert pr.line_weighted_rms(omega, amps, "Wk") == pytest.approx(vib.a_w, rel=1e-12)
    assert pr.line_vibration_dose_value(omega, amps, "Wk", duration=T) == pytest.approx(
        vib.vdv, rel=1e-12)
    # sampled maxima fall short of the exact ones by the sampling, not more
    assert vib.mtvv <= pr.line_mtvv(omega, amps, "Wk", duration=T) * (1 + 1e-12)
    assert vib.mtvv == pytest.approx(pr.line_mtvv(omega, amps, "Wk", duration=T), rel=1e-3)
    assert vib.crest_factor == pytest.approx(pr.line_crest_factor(omega, amps, "Wk"), rel=1e-3)


def test_equal_frequencies_are_one_line_and_a_constant_counts_unweighted():
    assert pr.line_weighted_rms([3.0, 3.0], [1.0, 1.0], None) == pytest.approx(math.sqrt(2))
    assert pr.line_weighted_rms([0.0, 3.0], [2.0, 1.0], None) == pytest.approx(math.sqrt(4.5))
    assert pr.line_weighted_rms([0.0, 3.0], [2.0, 1.0], "Wk") == pytest.approx(
        abs(standards.weighting_response("Wk", 3.0)) / math.sqrt(2))
    assert pr.line_crest_factor([0.0], [2.0], None) == 1.0
    assert pr.line_mtvv([0.0, 2 * np.pi], [1.0, 0.0], None) == pytest.approx(1.0)
    assert pr.line_vibration_dose_value([], [], "Wk", duration=10.0) == 0.0


NINE = r"\('Wb', 'Wc', 'Wd', 'We', 'Wf', 'Wh', 'Wj', 'Wk', 'Wm'\)"


@pytest.mark.parametrize("call, error, message", [
    (lambda: pr.line_vibration_dose_value([1.0], [1.0], "Wk", duration=-1.0), ValueError,
     r"duration \[s\] must be positive and finite, got -1.0"),
    (lambda: pr.line_vibration_dose_value([1.0], [1.0], "Wk", duration=math.inf), ValueError,
     r"duration \[s\] must be positive and finite"),
    (lambda: pr.line_motion_sickness_dose_value([1.0], [1.0], duration=math.nan), ValueError,
     r"duration \[s\] must be positive and finite"),
    (lambda: pr.line_mtvv([1.0], [1.0], "Wk", integration_time=0.0), ValueError,
     r"integration_time \[s\] must be positive and finite"),
    (lambda: pr.line_mtvv([1.0], [1.0], "Wk", duration=0.5), ValueError,
     r"duration \[s\] = 0.5 is shorter than the integration_time \[s\] = 1"),
    (lambda: pr.line_weighted_rms([1.0], [1.0], "Wx"), ValueError,
     f"weighting must be one of {NINE}"),
    (lambda: pr.line_weighted_rms([1.0], [1.0], 4), TypeError, "weighting must be a weighting"),
    (lambda: pr.line_weighted_rms([-1.0], [1.0], None), ValueError,
     r"omega \[rad/s\] must be finite and non-negative"),
    (lambda: pr.line_weighted_rms([1.0, 2.0], [1.0], None), ValueError,
     r"amplitudes must have the shape of omega \(2,\)"),
    (lambda: pr.line_weighted_rms([1.0], [math.nan], None), ValueError,
     "amplitudes contain NaN"),
    (lambda: pr.line_weighted_rms([1.0], ["a"], None), TypeError, "amplitudes must be complex"),
    (lambda: pr.line_weighted_rms([[1.0]], [[1.0]], None), ValueError, "omega .* must be 1-D"),
    (lambda: pr.line_crest_factor([1.0], [0.0], None), ValueError, "zero signal"),
])
def test_bad_input_raises_naming_the_parameter(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_a_search_too_long_for_its_accuracy_raises():
    omega, amps = [2 * np.pi * 100.0, 2 * np.pi * 100.0 * math.sqrt(2)], [1.0, 1.0]
    with pytest.raises(ValueError, match=r"search over .* too long; give a shorter duration"):
        pr.line_mtvv(omega, amps, None, duration=3600.0)
