"""Measuring a simulated motion: frequency, amplitude, mean rate, mean level.

Small functions on sampled signals ``x(t)`` (numpy arrays), each tested on synthetic signals with
known answers in ``tests/test_measure.py``.  Frequencies are angular (rad/s).

* :func:`frequency_from_crossings` — upward zero crossings of the detrended signal, each located by
  interpolation (cubic through four samples, linear as a fallback), then the period as the slope of
  a least-squares line through the crossing times (robust to a few jittered crossings);
* :func:`spectrum_peak_frequency` — the peak of the windowed, zero-padded spectrum refined by a
  parabola through the log magnitudes of the three highest bins (needs uniform sampling);
* :func:`amplitude` — half the peak-to-peak range (after removing a mean or a line);
* :func:`sine_fit` — least squares on ``c + r·t + Σ (a_k cos kωt + b_k sin kωt)`` for a known ω;
  :func:`mean_rate` and :func:`mean_level` read its ``r`` and ``c``.  Without the harmonics a linear
  fit over a non-integer number of periods is biased by ~amplitude/duration; with them it is not.

Examples
--------
>>> t = np.linspace(0.0, 10.0, 2001)
>>> x = 0.3 + 0.05 * t + 2.0 * np.sin(3.0 * t + 0.4)
>>> round(frequency_from_crossings(t, x), 6)
3.0
>>> round(mean_rate(t, x, omega=3.0), 9), round(mean_level(t, x, omega=3.0), 9)
(0.05, 0.55)
>>> frequency_from_crossings(t, np.ones_like(t))
Traceback (most recent call last):
...
gyrolab.mechanics.measure.MeasurementError: the signal crosses its mean upward fewer than 2 times: cannot measure a
frequency (simulate longer)
"""

from __future__ import annotations

import numpy as np

__all__ = ["MeasurementError", "frequency_from_crossings", "amplitude", "sine_fit", "mean_rate", "mean_level"]


class MeasurementError(ValueError):
    """The signal does not allow the measurement (too short, not oscillating, irregular sampling)."""


def _arrays(t, x):
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or x.shape != t.shape:
        raise MeasurementError(f"t and x must be 1-D arrays of one length, got shapes {t.shape} and {x.shape}")
    if len(t) < 4:
        raise MeasurementError(f"need at least 4 samples, got {len(t)}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise MeasurementError("the samples must be finite")
    if np.any(np.diff(t) <= 0):
        raise MeasurementError("the times must increase strictly")
    return t, x


def detrended(t, x, detrend="linear") -> np.ndarray:
    """``x`` minus its mean (``"mean"``), minus its least-squares line (``"linear"``), or as is (``None``).

    >>> detrended([0, 1, 2, 3], [1.0, 3.0, 5.0, 7.0]).round(12).tolist()
    [0.0, 0.0, 0.0, 0.0]
    """
    t, x = np.asarray(t, dtype=float), np.asarray(x, dtype=float)
    if detrend is None:
        return x.copy()
    if detrend == "mean":
        return x - x.mean()
    if detrend == "linear":
        tc = t - t.mean()
        slope = np.dot(tc, x - x.mean()) / np.dot(tc, tc)
        return x - x.mean() - slope * tc
    raise ValueError(f"detrend must be 'linear', 'mean' or None, got {detrend!r}")


def _cubic_root(t4, x4, lo, hi):
    """The root in [lo, hi] of the cubic through four samples, or None."""
    tc = t4 - lo
    scale = hi - lo
    coeffs = np.polyfit(tc / scale, x4, 3)
    for r in np.roots(coeffs):
        if abs(r.imag) < 1e-9 and -1e-9 <= r.real <= 1 + 1e-9:
            return lo + r.real * scale
    return None


def zero_crossings(t, x, *, hysteresis: float = 0.0, interpolation: str = "cubic") -> np.ndarray:
    """Times at which ``x`` crosses zero upward.

    A crossing counts only after the signal has been below −``hysteresis`` (noise then gives one crossing,
    not a burst).  Each crossing is placed between the two samples that bracket it, by the cubic through four
    samples around it (``"cubic"``; falls back to linear at the ends) or linearly.

    >>> t = np.linspace(0, 4 * np.pi, 400)
    >>> (zero_crossings(t, np.sin(t)) / np.pi).round(6).tolist()
    [2.0]
    """
    t, x = _arrays(t, x)
    if interpolation not in ("cubic", "linear"):
        raise ValueError(f"interpolation must be 'cubic' or 'linear', got {interpolation!r}")
    out = []
    armed = x[0] < -hysteresis
    for i in range(len(x) - 1):
        if x[i] < -hysteresis:
            armed = True
        if armed and x[i] <= 0.0 < x[i + 1]:
            lo, hi = t[i], t[i + 1]
            root = None
            if interpolation == "cubic" and 1 <= i < len(x) - 2:
                root = _cubic_root(t[i - 1 : i + 3], x[i - 1 : i + 3], lo, hi)
            if root is None:
                root = lo - x[i] * (hi - lo) / (x[i + 1] - x[i])
            out.append(root)
            armed = False
    return np.array(out)


def frequency_from_crossings(t, x, *, detrend="linear", hysteresis: float = 0.0, interpolation: str = "cubic") -> float:
    """Angular frequency (rad/s) from the upward crossings of the detrended signal.

    The period is the slope of the least-squares line through the crossing times against their count.  A linear
    detrend (for a signal that drifts) is fitted jointly with the oscillation's first three harmonics — a line
    fitted alone is tilted by the oscillation itself and would bias the period; ``"mean"`` suits a signal that
    oscillates about a constant level (then an error in the level shifts every crossing alike).

    Raises
    ------
    MeasurementError
        Fewer than two crossings.
    """
    t, x = _arrays(t, x)
    crossings = _crossings(t, x, detrend, hysteresis, interpolation)
    if detrend == "linear":
        # a line fitted alone is tilted by the oscillation (sin over whole periods correlates with t), which
        # shifts the crossings progressively and biases the period: refit the line jointly with the
        # oscillation's harmonics at the frequency found so far, and look for the crossings again (until the
        # period settles; the error shrinks by an order of magnitude or so per pass)
        for _ in range(8):
            if len(crossings) < 2:
                break
            before = _period(crossings)
            fit = sine_fit(t, x, 2 * np.pi / before, harmonics=3)
            trend = fit["offset"] + fit["rate"] * (t - t.mean())
            crossings = _crossings(t, x - trend, None, hysteresis, interpolation)
            if len(crossings) >= 2 and abs(_period(crossings) / before - 1) < 1e-13:
                break
    if len(crossings) < 2:
        raise MeasurementError(
            "the signal crosses its mean upward fewer than 2 times: cannot measure a frequency (simulate longer)"
        )
    return float(2 * np.pi / _period(crossings))


def _period(crossings) -> float:
    return float(np.polyfit(np.arange(len(crossings)), crossings, 1)[0])


def _crossings(t, x, detrend, hysteresis, interpolation):
    return zero_crossings(t, detrended(t, x, detrend), hysteresis=hysteresis, interpolation=interpolation)


def spectrum_peak_frequency(t, x, *, detrend="linear", pad: int = 8) -> float:
    """Angular frequency (rad/s) of the highest peak of the Hann-windowed spectrum, refined by a parabola.

    The parabola goes through the logarithms of the three highest bins (zero padding by ``pad``).

    >>> t = np.arange(1000) * 0.01
    >>> round(spectrum_peak_frequency(t, np.cos(7.3 * t)), 3)
    7.3

    Raises
    ------
    MeasurementError
        Non-uniform sampling, or a peak at the end of the spectrum.
    """
    t, x = _arrays(t, x)
    dt = np.diff(t)
    if np.max(np.abs(dt - dt.mean())) > 1e-6 * dt.mean():
        raise MeasurementError("the spectrum needs uniform sampling")
    y = detrended(t, x, detrend) * np.hanning(len(x))
    n = int(2 ** np.ceil(np.log2(len(x) * max(pad, 1))))
    mag = np.abs(np.fft.rfft(y, n))
    k = int(np.argmax(mag[1:]) + 1)
    if k >= len(mag) - 1:
        raise MeasurementError("the spectrum peaks at the Nyquist frequency: sample more densely")
    a, b, c = np.log(mag[k - 1 : k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    return float(2 * np.pi * (k + shift) / (n * dt.mean()))


def amplitude(x, *, t=None, detrend="mean", refine: bool = True) -> float:
    """Half the peak-to-peak range of ``x`` after removing its mean (``"mean"``), line (``"linear"``, needs ``t``)
    or nothing (``None``: the range itself is unchanged by an offset anyway).

    The largest and smallest samples are refined by a parabola through their neighbours (for uniformly sampled
    smooth signals: an error of order (ωΔt)⁴ instead of (ωΔt)²); ``refine=False`` takes the samples as they are.

    >>> t = np.linspace(0.0, 10.0, 321)
    >>> round(amplitude(5.0 + 2.0 * np.sin(3.0 * t)), 5), round(amplitude(5.0 + 2.0 * np.sin(3.0 * t), refine=False), 4)
    (2.0, 1.9996)
    """
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        raise MeasurementError("no samples")
    if detrend == "linear":
        if t is None:
            raise ValueError("a linear detrend needs the times t")
        x = detrended(t, x, "linear")
    elif detrend not in ("mean", None):
        raise ValueError(f"detrend must be 'linear', 'mean' or None, got {detrend!r}")
    if not refine:
        return float((x.max() - x.min()) / 2)
    return float((_largest(x) + _largest(-x)) / 2)


def _largest(x) -> float:
    """The largest value of ``x``: every interior local maximum refined by the parabola through it and its
    neighbours (uniform sampling), and the two end samples as they are."""
    if len(x) < 3:
        return float(x.max())
    a, b, c = x[:-2], x[1:-1], x[2:]
    peak = (b >= a) & (b >= c)
    curvature = (a - 2 * b + c)[peak]
    refined = np.where(
        curvature < 0, b[peak] - (a[peak] - c[peak]) ** 2 / (8 * np.where(curvature < 0, curvature, -1.0)), b[peak]
    )
    return float(max(x[0], x[-1], *refined)) if refined.size else float(max(x[0], x[-1]))


def sine_fit(t, x, omega: float, harmonics: int = 1) -> dict:
    """Least squares ``x ≈ c + r·(t − t̄) + Σ_k (a_k cos kω(t − t̄) + b_k sin kω(t − t̄))``, ω known.

    Returns ``offset`` (c: the mean level at the middle time t̄), ``rate`` (r), ``amplitude`` and ``phase`` of the
    first harmonic (x ⊃ A sin(ωt + φ)), and ``rms`` of the residual.

    >>> t = np.linspace(0, 7, 500)
    >>> f = sine_fit(t, 1.5 * np.sin(2 * t + 0.3), 2.0)
    >>> round(f["amplitude"], 9), round(f["phase"], 9)
    (1.5, 0.3)
    """
    t, x = _arrays(t, x)
    if not (np.isfinite(omega) and omega > 0):
        raise MeasurementError(f"omega must be a positive frequency, got {omega!r}")
    if harmonics < 1:
        raise ValueError(f"harmonics must be ≥ 1, got {harmonics}")
    tm = t.mean()
    tc = t - tm
    columns = [np.ones_like(t), tc]
    for k in range(1, harmonics + 1):
        columns += [np.cos(k * omega * tc), np.sin(k * omega * tc)]
    A = np.column_stack(columns)
    coef, *_ = np.linalg.lstsq(A, x, rcond=None)
    a, b = coef[2], coef[3]  # a cos ωτ + b sin ωτ = A sin(ωτ + ψ), τ = t − t̄
    amp = float(np.hypot(a, b))
    phase = float(np.angle(np.exp(1j * (np.arctan2(a, b) - omega * tm))))  # referred to t = 0
    return {
        "offset": float(coef[0]),
        "rate": float(coef[1]),
        "amplitude": amp,
        "phase": phase,
        "rms": float(np.sqrt(np.mean((A @ coef - x) ** 2))),
    }


def mean_rate(t, x, *, omega: float | None = None, harmonics: int = 1) -> float:
    """The mean rate of change of ``x`` (a drift, a precession rate): the slope of a linear fit.

    With ``omega`` the fit also carries the oscillation's harmonics (:func:`sine_fit`), so a non-integer number of
    periods does not bias the slope.

    >>> t = np.linspace(0, 3.3, 800)
    >>> x = 0.01 * t + np.sin(5 * t)
    >>> abs(mean_rate(t, x) - 0.01) > 1e-2, round(mean_rate(t, x, omega=5.0), 12)
    (True, 0.01)
    """
    t, x = _arrays(t, x)
    if omega is None:
        return float(np.polyfit(t - t.mean(), x, 1)[0])
    return sine_fit(t, x, omega, harmonics)["rate"]


def mean_level(t, x, *, omega: float | None = None, harmonics: int = 1) -> float:
    """The mean level of ``x`` over the record (at its middle time),
    without the oscillation's bias if ``omega`` is given."""
    t, x = _arrays(t, x)
    if omega is None:
        return float(np.polyfit(t - t.mean(), x, 1)[1])
    return sine_fit(t, x, omega, harmonics)["offset"]
