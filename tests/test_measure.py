"""Measurement functions on synthetic signals with known answers (gyrolab.mechanics.measure)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gyrolab.mechanics import measure as M


def _grid(omega, periods, per_period=64, t0=0.0):
    return np.linspace(t0, t0 + periods * 2 * np.pi / omega, int(per_period * periods) + 1)


def test_frequency_of_sine_with_offset_and_drift():
    t = _grid(3.0, 10.37)
    x = 4.0 - 0.7 * t + 2.0 * np.sin(3.0 * t + 0.4)
    assert M.frequency_from_crossings(t, x) == pytest.approx(3.0, rel=1e-7)


def test_linear_detrend_alone_would_bias_the_period():
    """The joint refit matters: one pass of a plain line fit leaves a bias of ~1e-3 here."""
    t = _grid(3.0, 10.2)
    x = np.cos(3.0 * t)
    plain = M.zero_crossings(t, M.detrended(t, x, "linear"))
    biased = 2 * np.pi / np.polyfit(np.arange(len(plain)), plain, 1)[0]
    assert abs(biased / 3.0 - 1) > 1e-4
    assert M.frequency_from_crossings(t, x) == pytest.approx(3.0, rel=1e-7)


def test_frequency_of_damped_sine():
    t = _grid(5.0, 12.3)
    x = np.exp(-0.05 * t) * np.sin(5.0 * t)
    # crossings of a damped sine are evenly spaced: the damped frequency itself
    assert M.frequency_from_crossings(t, x, detrend=None) == pytest.approx(5.0, rel=1e-7)


def test_frequency_of_noisy_sine_needs_hysteresis():
    rng = np.random.default_rng(1)
    t = _grid(2.0, 40, per_period=100)
    x = np.sin(2.0 * t) + 0.05 * rng.standard_normal(t.size)
    assert M.frequency_from_crossings(t, x, hysteresis=0.3, interpolation="linear") == pytest.approx(2.0, rel=2e-4)
    assert len(M.zero_crossings(t, x, hysteresis=0.3)) == 40  # one per period
    assert len(M.zero_crossings(t, x)) > 40  # noise adds bursts without it


@settings(max_examples=40, deadline=None)
@given(
    omega=st.floats(0.1, 1e4),
    phase=st.floats(-np.pi, np.pi),
    offset=st.floats(-10, 10),
    periods=st.floats(3.2, 20.0),
    amp=st.floats(1e-9, 1e3),
)
def test_frequency_property(omega, phase, offset, periods, amp):
    t = _grid(omega, periods)
    x = offset + amp * np.sin(omega * t + phase)
    assert M.frequency_from_crossings(t, x, detrend="mean") == pytest.approx(omega, rel=1e-5)
    assert M.amplitude(x) == pytest.approx(amp, rel=1e-5)


def test_spectrum_peak_frequency():
    t = np.arange(4000) * 0.01
    x = 0.2 + np.cos(7.3 * t) + 0.1 * np.sin(20.0 * t)
    assert M.spectrum_peak_frequency(t, x) == pytest.approx(7.3, rel=1e-3)
    with pytest.raises(M.MeasurementError, match="uniform"):
        M.spectrum_peak_frequency(t**1.01, x)


def test_amplitude_with_drift():
    t = _grid(4.0, 8.0)
    x = 0.3 * t + 1.5 * np.cos(4.0 * t)
    assert M.amplitude(x, t=t, detrend="linear") == pytest.approx(1.5, rel=1e-2)
    assert M.sine_fit(t, x, 4.0)["amplitude"] == pytest.approx(1.5, rel=1e-10)


def test_sine_fit_and_mean_rate():
    t = np.linspace(0, 3.3, 800)
    x = 2.0 + 0.01 * t + 0.8 * np.sin(5 * t - 1.0) + 0.1 * np.cos(10 * t)
    fit = M.sine_fit(t, x, 5.0, harmonics=2)
    assert fit["rate"] == pytest.approx(0.01, rel=1e-9)
    assert fit["amplitude"] == pytest.approx(0.8, rel=1e-9)
    assert fit["phase"] == pytest.approx(-1.0, abs=1e-9)
    assert abs(M.mean_rate(t, x) - 0.01) > 1e-3  # the plain line is biased
    assert M.mean_level(t, x, omega=5.0, harmonics=2) == pytest.approx(2.0 + 0.01 * t.mean(), rel=1e-9)


@pytest.mark.parametrize(
    "t, x, match",
    [
        ([0, 1, 2], [0, 1, 0], "at least 4"),
        ([0, 2, 1, 3], [0, 1, 0, 1], "increase"),
        ([0, 1, 2, 3], [0, np.nan, 0, 1], "finite"),
        (np.linspace(0, 1, 50), np.linspace(0, 1, 50) ** 2, "fewer than 2"),
    ],
)
def test_bad_signals(t, x, match):
    with pytest.raises(M.MeasurementError, match=match):
        M.frequency_from_crossings(t, x, detrend="mean")


def test_bad_options():
    t = np.linspace(0, 10, 100)
    with pytest.raises(ValueError, match="detrend"):
        M.detrended(t, t, "quadratic")
    with pytest.raises(M.MeasurementError, match="omega"):
        M.sine_fit(t, np.sin(t), -1.0)
