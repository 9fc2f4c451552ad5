"""Tests of motocontrol.standards.iso8608: ISO 8608 PSDs and the synthetic profile.

Every numeric reference names its source in a comment.
"""

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.signal

from motocontrol.standards import iso8608 as road

# ISO 8608 geometric-mean Gd(n0) at n0 = 0.1 cycles/m, x 1e-6 m^3 (ISO 8608 road classification)
GD_N0_TABLE = {"A": 16, "B": 64, "C": 256, "D": 1024, "E": 4096, "F": 16384,
               "G": 65536, "H": 262144}


@pytest.mark.parametrize("road_class, gd0", GD_N0_TABLE.items())
def test_road_psd_class_values_and_waviness(road_class, gd0):
    # ISO 8608: Gd(n) = Gd(n0) (n/n0)^-2, n0 = 0.1 cycles/m
    n = np.array([0.011, 0.05, 0.1, 0.5, 2.83])
    expected = gd0 * 1e-6 * (n / 0.1) ** -2
    np.testing.assert_allclose(road.road_psd(n, road_class), expected, rtol=1e-14)
    assert road.road_psd(0.1, road_class) == pytest.approx(gd0 * 1e-6, rel=1e-15)


def test_road_classes_step_by_a_factor_four():
    # ISO 8608: successive classes differ by a factor 4 in Gd (6 dB in height)
    values = [road.road_psd(0.3, c) for c in road.ROAD_CLASSES]
    np.testing.assert_allclose(np.diff(np.log(values)), math.log(4), rtol=1e-12)
    assert road.ROAD_CLASSES == tuple("ABCDEFGH")


def test_temporal_psd_at_speed():
    # G(f) = Gd(f/U) / U, and the variance over [n1 U, n2 U] in time equals the
    # variance over [n1, n2] in space (closed form road_height_rms^2)
    speed = 22.0
    f = np.array([0.5, 2.0, 20.0])
    np.testing.assert_allclose(road.road_temporal_psd(f, "D", speed),
                               road.road_psd(f / speed, "D") / speed, rtol=1e-14)
    var, _ = scipy.integrate.quad(lambda fh: road.road_temporal_psd(fh, "D", speed),
                                  0.05 * speed, 2.0 * speed)
    assert var == pytest.approx(road.road_height_rms("D", 0.05, 2.0) ** 2, rel=1e-9)


def test_height_rms_closed_form_against_quadrature():
    var, _ = scipy.integrate.quad(lambda n: road.road_psd(n, "B"), 0.011, 2.83)
    assert road.road_height_rms("B") == pytest.approx(math.sqrt(var), rel=1e-10)


def test_profile_is_deterministic():
    a = road.synthetic_profile("C", 500.0, 0.1, seed=7)
    b = road.synthetic_profile("C", 500.0, 0.1, seed=7)
    c = road.synthetic_profile("C", 500.0, 0.1, seed=8)
    np.testing.assert_array_equal(a.height, b.height)
    np.testing.assert_array_equal(a.phases, b.phases)
    assert not np.array_equal(a.height, c.height)
    assert a.x.size == 5001 and a.x[0] == 0.0 and a.length == pytest.approx(500.0)
    assert a.height[0] == a.height[-1]  # periodic closure


def test_profile_equals_direct_cosine_sum():
    # the FFT evaluation must equal the defining sum A_k cos(2 pi n_k x + phi_k)
    prof = road.synthetic_profile("E", 120.0, 0.05, seed=3, n_min=0.05, n_max=4.0)
    x = prof.x
    direct = np.cos(2 * np.pi * np.outer(x, prof.spatial_frequencies) + prof.phases) @ prof.amplitudes
    np.testing.assert_allclose(prof.height, direct, rtol=0, atol=1e-12 * prof.rms)
    np.testing.assert_allclose(prof.height_at(x[:50]), prof.height[:50], rtol=0,
                               atol=1e-12 * prof.rms)
    # harmonics of 1/length inside [n_min, n_max], amplitude sqrt(2 Gd dn)
    dn = 1 / 120.0
    np.testing.assert_allclose(prof.spatial_frequencies / dn,
                               np.arange(6, 481), rtol=1e-12)
    np.testing.assert_allclose(prof.amplitudes,
                               np.sqrt(2 * road.road_psd(prof.spatial_frequencies, "E") * dn),
                               rtol=1e-14)


def test_profile_periodogram_of_one_period_is_the_class_psd():
    # over one period every line sits on one periodogram bin, so the boxcar
    # periodogram equals A_k^2 / (2 dn) = Gd(n_k) exactly (Parseval)
    prof = road.synthetic_profile("B", 1000.0, 0.1, seed=11)
    n, pxx = scipy.signal.periodogram(prof.height[:-1], fs=1 / prof.dx, window="boxcar",
                                      detrend=False, scaling="density")
    lines = np.rint(prof.spatial_frequencies * 1000.0).astype(int)
    np.testing.assert_allclose(pxx[lines], road.road_psd(n[lines], "B"), rtol=1e-9)
    off = np.ones(n.size, bool)
    off[lines] = False
    assert pxx[off].max() < 1e-20


def test_profile_welch_psd_matches_class_in_octaves():
    # Welch estimate (Hann, 50 % overlap, K segments) averaged over the m bins
    # of each octave; for a Gaussian-like record its relative standard
    # deviation is sqrt(1.06 * 1.94 / (K m)) (Hann overlap correlation 1.06,
    # adjacent-bin correlation 1 + 2(4/9) + 2/36 = 1.94). Random phases with
    # fixed line amplitudes scatter less than a Gaussian record, so this sigma
    # is conservative (observed |deviation| < 1 sigma over ten seeds). Tolerance 3 sigma.
    prof = road.synthetic_profile("D", 10000.0, 0.1, seed=2024)
    nperseg = 4096
    n, pxx = scipy.signal.welch(prof.height[:-1], fs=1 / prof.dx, window="hann",
                                nperseg=nperseg, noverlap=nperseg // 2)
    k_segments = (prof.x.size - 1 - nperseg) // (nperseg // 2) + 1
    for lo in 0.04 * 2.0 ** np.arange(6):  # octaves 0.04-0.08 ... 1.28-2.56 cycles/m
        sel = (n >= lo) & (n < 2 * lo)
        m = int(sel.sum())
        sigma = math.sqrt(1.06 * 1.94 / (k_segments * m))
        ratio = pxx[sel].mean() / road.road_psd(n[sel], "D").mean()
        assert abs(ratio - 1) < 3 * sigma, (lo, ratio, sigma)


def test_profile_rms_matches_class_integral():
    # sample r.m.s. over one period equals the line sum sqrt(sum A^2/2) (Parseval)
    prof = road.synthetic_profile("C", 2000.0, 0.05, seed=5)
    assert np.sqrt(np.mean(prof.height[:-1] ** 2)) == pytest.approx(prof.rms, rel=1e-12)
    # ... which is the midpoint rule of the Gd integral over
    # [n_min - dn/2, n_max + dn/2] (closed form; midpoint error (dn/n)^2/4 < 0.1 %)
    dn = 1 / 2000.0
    widened = road.road_height_rms("C", 0.011 - dn / 2, 2.83 + dn / 2)
    assert prof.rms == pytest.approx(widened, rel=1e-3)
    # and exceeds the integral over [n_min, n_max] (closed form) by about
    # dn/(2 n_min) in mean square: 2.3 % here, 1.1 % in r.m.s.
    exact = road.road_height_rms("C", 0.011, 2.83)
    assert prof.rms == pytest.approx(exact, rel=0.02)
    assert (prof.rms / exact) ** 2 - 1 == pytest.approx(dn / (2 * 0.011), rel=0.05)


@pytest.mark.parametrize("call, exc, match", [
    (lambda: road.road_psd(0.1, "I"), ValueError, "A, B, C, D, E, F, G, H"),
    (lambda: road.road_psd(0.1, "c"), ValueError, "road_class must be one of"),
    (lambda: road.road_psd(0.1, 3), TypeError, "road_class must be a string"),
    (lambda: road.road_psd(0.0, "A"), ValueError, r"n \[cycles/m\] must be positive"),
    (lambda: road.road_psd([0.1, -0.2], "A"), ValueError, r"n \[cycles/m\] must be positive"),
    (lambda: road.road_psd(np.nan, "A"), ValueError, r"n \[cycles/m\] contains NaN"),
    (lambda: road.road_temporal_psd(1.0, "A", 0.0), ValueError, r"speed \[m/s\] must be positive"),
    (lambda: road.road_temporal_psd(1.0, "A", -5.0), ValueError, r"speed \[m/s\]"),
    (lambda: road.road_temporal_psd(0.0, "A", 5.0), ValueError, r"frequencies_hz \[Hz\] must be positive"),
    (lambda: road.road_height_rms("A", 1.0, 0.5), ValueError, r"n_min \[cycles/m\]"),
    (lambda: road.synthetic_profile("A", 0.0, 0.1, 1), ValueError, r"length \[m\] must be positive"),
    (lambda: road.synthetic_profile("A", 100.0, -0.1, 1), ValueError, r"dx \[m\] must be positive"),
    (lambda: road.synthetic_profile("A", 100.05, 0.1, 1), ValueError, r"length \[m\] = 100.05 must be an integer multiple"),
    (lambda: road.synthetic_profile("A", 50.0, 0.1, 1), ValueError, r"length \[m\] = 50.0 is shorter than 1/n_min"),
    (lambda: road.synthetic_profile("A", 100.0, 0.2, 1), ValueError, r"n_max \[cycles/m\] = 2.83 must be below the Nyquist"),
    (lambda: road.synthetic_profile("A", 100.0, 0.1, 1, n_min=0.0), ValueError, r"n_min \[cycles/m\]"),
    (lambda: road.synthetic_profile("A", 100.0, 0.1, 1, n_min=2.0, n_max=1.0), ValueError, "must be below n_max"),
    (lambda: road.synthetic_profile("A", 100.0, 0.1, 1.5), TypeError, "seed must be an integer"),
    (lambda: road.synthetic_profile("A", 100.0, 0.1, None), TypeError, "seed must be an integer"),
    (lambda: road.synthetic_profile("A", 100.0, 0.1, -1), ValueError, "seed must be non-negative"),
    (lambda: road.synthetic_profile("Z", 100.0, 0.1, 1), ValueError, "A, B, C, D, E, F, G, H"),
])
def test_road_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call()
