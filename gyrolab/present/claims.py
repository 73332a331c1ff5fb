"""The claims the book makes about what its animations show, each checked on the animation's own frames.

A sentence beside a player («кути рамок — лише кілька градусів», «петель немає») is about the motion the reader
watches: its check reads the angles of that very player (:mod:`gyrolab.present.animation`), with the player's
default parameters, as the page shows it.  The claims about the model itself are in :mod:`gyrolab.course.claims`.

Examples
--------
>>> [c.id for c in CLAIMS]
['4-gimbal-angles', '4-compass-tilt', '4-gyropendulum-cusps']
"""

from __future__ import annotations

import math

import numpy as np

from gyrolab.core.claim import Claim
from gyrolab.core.invariants import check
from gyrolab.present.animation import gimbal_animation, gyrocompass_animation, gyropendulum_animation

__all__ = ["CLAIMS"]


def _gimbal_angles() -> str:
    """The gimbal player's frames deviate by a few degrees: more than one, less than five."""
    a = gimbal_animation()
    largest = [math.degrees(float(np.max(np.abs(v)))) for v in (a.x, a.y)]
    check(all(1.0 < d < 5.0 for d in largest), f"the frames' largest deviations {largest}° are not a few degrees")
    return f"largest |α| = {largest[0]:.2f}°, |β − β₀| = {largest[1]:.2f}°"


def _compass_tilt() -> str:
    """The compass player: the tilt stays above the horizon; its excess over the equilibrium tilt is largest when the
    axis crosses the meridian and changes sign at the westernmost azimuth."""
    periods = 2.0  # the player's default: what the page shows
    a = gyrocompass_animation(periods=periods)
    azimuth, tilt, t = a.x, a.y, a.trajectory.t
    check(float(tilt.min()) > 0, f"the tilt should stay above the horizon, down to {tilt.min():.3g} rad")
    excess = tilt - a.scene.marker[1]
    crossing = int(np.flatnonzero(np.diff(np.sign(azimuth)) != 0)[0])  # the first pass of the meridian (east → west)
    check(azimuth[crossing] > 0 > azimuth[crossing + 1], "the axis should first cross the meridian from east to west")
    peak = int(np.argmax(excess))
    period = t[-1] / periods
    check(abs(t[peak] - t[crossing]) < 0.01 * period, "the excess tilt should be largest at the meridian")
    west = int(np.argmin(azimuth))
    changes = np.flatnonzero(np.diff(np.sign(excess)) != 0)
    check(
        np.min(np.abs(t[changes] - t[west])) < 0.01 * period,
        "the excess tilt should change sign at the westernmost point",
    )
    return (
        f"tilt {math.degrees(tilt.min()) * 60:.2f}′…{math.degrees(tilt.max()) * 60:.2f}′ above the horizon; "
        f"meridian at {t[crossing] / 60:.1f} min with the largest excess, westernmost at {t[west] / 60:.1f} min"
    )


def _gyropendulum_cusps() -> str:
    """The gyropendulum player, released at rest: the apex never moves backward about the vertical (no loops), and
    it stops for an instant at every cusp."""
    a = gyropendulum_animation()
    steps = np.diff(np.unwrap(np.arctan2(a.y, a.x)))
    check(np.all(steps < 0) or np.all(steps > 0), "the apex's azimuth should change one way only (no loops)")
    speed = np.hypot(np.diff(a.x), np.diff(a.y))
    slowest = float(speed.min() / speed.max())
    check(slowest < 0.05, f"the apex should almost stop at the cusps, slowest/fastest = {slowest:.3g}")
    return f"azimuth monotone over {len(steps)} frames; slowest/fastest apex step {slowest:.2g}"


CLAIMS = (
    Claim("4-gimbal-angles", "chapter4", "Кути рамок — лише кілька градусів", _gimbal_angles),
    Claim(
        "4-compass-tilt",
        "chapter4",
        "Вісь проходить меридіан, коли її північний кінець піднятий найвище, і відходить далі на захід",
        _compass_tilt,
    ),
    Claim("4-gyropendulum-cusps", "chapter4", "дрібні арки з вістрями (петель немає)", _gyropendulum_cusps),
)
