"""The claims of chapter 2's prose about how a gyroscope's axis moves, each checked against the full model.

Every check runs the full equations of motion (:mod:`gyrolab.course.experiments`,
:mod:`gyrolab.course.confirmations`) or a symbolic identity, never the formula the sentence explains.  The claims the
animations make with their own pictures are in :mod:`gyrolab.present.claims`.

Examples
--------
>>> [c.id for c in CLAIMS]
['2-impulse-apex', '2-step-apex', '2-precession-rate-correction', '2-magnus-drift', '2-tidal-moment-shares']
>>> print(CLAIMS[0].verify())  # doctest: +ELLIPSIS
after the impulse the apex starts along the push (cos = 1.0000); the cone's centre lies toward +η at 5.650°, ...
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from gyrolab.core.claim import Claim
from gyrolab.core.invariants import check
from gyrolab.course.confirmations.chapter2 import steady_precession
from gyrolab.course.confirmations.chapter4 import DEMO_GIMBAL, gimbal_impact
from gyrolab.course.experiments import impulse_nutation, step_nutation

__all__ = ["CLAIMS"]

#: The rotor of the claims (J, Jₑ kg·m², spin rad/s): the one the chapter's nutation figures use.
_ROTOR = (5e-4, 3e-4, 200.0)
#: cos 1°: «along» a direction means within a degree of it.
_WITHIN_A_DEGREE = math.cos(math.radians(1.0))


def _apex(run) -> np.ndarray:
    return np.vstack([run["e_xi"], run["e_eta"], run["e_zeta"]])


def _direction(v) -> np.ndarray:
    return np.asarray(v) / float(np.linalg.norm(v))


def _impulse_apex() -> str:
    """Impulse S about +η: the push on the apex is along +ξ (ζ × ξ = η)."""
    r = impulse_nutation(*_ROTOR, 0.01, periods=4, samples_per_period=400)
    e = _apex(r["run"])
    first = float(_direction(e[:, 1] - e[:, 0]) @ (1.0, 0.0, 0.0))
    check(first > _WITHIN_A_DEGREE, f"the apex's first step should be along the push +ξ, cos = {first:.6f}")
    centre = e.mean(axis=1)
    tilt = math.atan(0.01 / r["H"])
    check(abs(centre[0]) < 1e-3 * tilt, f"the cone's centre should not lie toward the push, ξ = {centre[0]:.3g}")
    check(abs(centre[1] / math.sin(tilt) - 1) < 2e-2, f"the cone's centre should lie toward +η at {tilt:.4g} rad")
    return (
        f"after the impulse the apex starts along the push (cos = {first:.4f}); the cone's centre lies toward +η at "
        f"{math.degrees(math.asin(centre[1])):.3f}°, arctg(S/H) = {math.degrees(tilt):.3f}°"
    )


def _step_apex() -> str:
    """A moment about −η suddenly applied: the force on the apex is along −ξ."""
    r = step_nutation(*_ROTOR, 0.01, periods=4, samples_per_period=400)
    e = _apex(r["run"])
    first = float(_direction(e[:, 1] - e[:, 0]) @ (-1.0, 0.0, 0.0))
    check(first > _WITHIN_A_DEGREE, f"the apex's first step should be along the force −ξ, cos = {first:.6f}")
    mean = float(_direction(e[:, -1] - e[:, 0]) @ (0.0, -1.0, 0.0))  # after 4 whole nutation periods
    check(
        mean > _WITHIN_A_DEGREE, f"after whole nutation periods the axis should have gone toward −η, cos = {mean:.6f}"
    )
    return f"first step along the force (cos {first:.5f}), after 4 nutation periods toward the moment (cos {mean:.7f})"


def _precession_rate_correction() -> str:
    """Started at the law's rate, the full equations precess at a rate off by −(ω_pr/λ)·sin β₀: a slow effect the law
    drops, of order ω_pr/λ (the sign: slower when the moment pulls the axis toward the precession axis)."""
    out = []
    for beta0 in (math.pi / 6, math.pi / 2 - math.radians(5.15)):
        r = steady_precession(1.0, 0.5, 100.0, beta0, 1.0)
        eps = abs(r["rate_formula"]) / r["lambda"]
        off = r["rate"] / r["rate_formula"] - 1
        check(abs(off / (-eps * math.sin(beta0)) - 1) < 0.05, f"β₀ = {beta0:.4f}: rate off by {off:.3g}, not −ε sin β₀")
        out.append(f"{off:.3e} against −ε sin β₀ = {-eps * math.sin(beta0):.3e}")
    return "the precession rate of the full equations is off the law's by " + "; ".join(out)


def _magnus_drift() -> str:
    """The gimbal gyroscope after an impact about the outer axis drifts; the precession law gives no drift at all."""
    outer = gimbal_impact(DEMO_GIMBAL, 1e-4, 6e-5, 2000.0, 2e-3, "outer")["drift"]
    # the same measurement after an impact about the inner axis, where the frames keep β* = 0 and nothing drifts:
    # what the fit reads where there is no drift
    inner = gimbal_impact(DEMO_GIMBAL, 1e-4, 6e-5, 2000.0, 2e-3, "inner")["drift"]
    check(abs(outer) > 1e3 * abs(inner), f"the drift {outer:.3g} rad/s should stand out of the fit's {inner:.3g} rad/s")
    return f"mean drift ⟨α̇⟩ = {outer:.4g} rad/s after the outer impact ({inner:.2g} after the inner); the law's is 0"


def _tidal_moment_shares() -> str:
    """The moment of one body on the oblate Earth, ∝ (ŝ·k)(ŝ × k), vanishes only when that body is in the equator; with
    the Moon in the equator the Sun's share remains (it vanishes at the equinoxes)."""
    dec_moon, dec_sun = sp.symbols("delta_m delta_s", real=True)

    def share(dec):
        s = sp.Matrix([sp.cos(dec), 0, sp.sin(dec)])
        return s.dot(sp.Matrix([0, 0, 1])) * s.cross(sp.Matrix([0, 0, 1]))

    check(share(0) == sp.zeros(3, 1), "a body in the equatorial plane should exert no moment")
    size = sp.simplify(share(dec_sun).norm())
    check(sp.simplify(size - sp.Abs(sp.sin(2 * dec_sun)) / 2) == 0, f"|share| should be |sin 2δ|/2, got {size}")
    total = (share(0) + share(sp.rad(10))).norm()
    check(total.evalf() > 0.1, "with the Moon in the equator and the Sun at 10° the moment should remain")
    return "one body's moment ∝ |sin 2δ|/2 vanishes only at its own declination 0; Moon at 0°, Sun at 10°: |M| ≠ 0"


CLAIMS = (
    Claim("2-impulse-apex", "chapter2", "вершина осі рушає саме туди, куди її штовхнули, — уздовж сили", _impulse_apex),
    Claim("2-step-apex", "chapter2", "але в середньому йде до вектора моменту, під прямим кутом до сили", _step_apex),
    Claim(
        "2-precession-rate-correction",
        "chapter2",
        "поправку порядку $\\omega_{pr}/\\lambda$ до швидкості усталеної прецесії",
        _precession_rate_correction,
    ),
    Claim("2-magnus-drift", "chapter2", "віковий дрейф, який спричиняє сама нутація", _magnus_drift),
    Claim(
        "2-tidal-moment-shares",
        "chapter2",
        "Місяця зникає щоразу, коли Місяць перетинає площину екватора, а частка Сонця — у дні рівнодення",
        _tidal_moment_shares,
    ),
)
