"""The claims of chapters 2 and 4 about how a gyroscope's axis moves, each checked against the full model.

Every check runs the full equations of motion (:mod:`gyrolab.course.experiments`,
:mod:`gyrolab.course.confirmations`) or a symbolic identity, never the formula the sentence explains.  The claims the
animations make with their own pictures are in :mod:`gyrolab.present.claims`.

Examples
--------
>>> [c.id for c in CLAIMS]
['2-impulse-apex', '2-step-apex', '2-precession-rate-correction', '2-magnus-drift', '2-tidal-moment-shares',
'2-cycloid-speed', '2-pulse-lengths', '2-free-wobble-amplitude', '4-velocity-error-course',
'4-static-elastic-unbalance']
>>> print(CLAIMS[0].verify())  # doctest: +ELLIPSIS
after the impulse the apex starts along the push (cos = 1.0000); the cone's centre lies toward +η at 5.650°, ...
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp
from scipy.optimize import minimize_scalar

from gyrolab.core.claim import Claim
from gyrolab.core.invariants import check
from gyrolab.course.confirmations.chapter2 import free_wobble, steady_precession
from gyrolab.course.confirmations.chapter4 import DEMO_GIMBAL, gimbal_impact
from gyrolab.course.experiments import impulse_nutation, step_nutation
from gyrolab.course.registry import get_task
from gyrolab.mechanics.models import pendulous_gyrocompass
from gyrolab.mechanics.seam import equilibrium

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


def _cycloid_speed() -> str:
    """Under a sudden moment the apex's speed runs from zero (at the cusps) to 2ω_pr (full model, 4 periods)."""
    r = step_nutation(*_ROTOR, 0.01, periods=4, samples_per_period=400)
    e = _apex(r["run"])
    speed = np.linalg.norm(np.diff(e, axis=1), axis=0) / np.diff(r["run"].t) / (0.01 / r["H"])  # in units of ω_pr
    check(float(speed.min()) < 0.01, f"the apex should stop at the cusps, slowest {speed.min():.3g} ω_pr")
    check(abs(float(speed.max()) - 2) < 1e-3, f"the apex's top speed should be 2 ω_pr, got {speed.max():.5f} ω_pr")
    return f"apex speed {speed.min():.4f}…{speed.max():.5f} ω_pr (sampled 400 times a nutation period)"


def _pulse_lengths() -> str:
    """Task 2.12's variants: the push lasts λΔt/2π nutation periods, from a fifth to almost six."""
    task = get_task("2.12")
    periods = []
    for variant in task.variants:
        solution = task.solve(variant)
        dt = next(g.value for g in solution.given if g.symbol == "Delta_t").to("s").magnitude
        periods.append(solution.results["lambda"].to("rad/s").magnitude * dt / (2 * math.pi))
    check(
        0.2 <= min(periods) < 0.25 and 5.5 < max(periods) < 6, f"the pushes last {min(periods)}…{max(periods)} periods"
    )
    return f"the pushes of the {len(periods)} variants last {min(periods):.3f}…{max(periods):.3f} nutation periods"


def _free_wobble_amplitude() -> str:
    """The free nutation of a rigid symmetric body: ν/ω_z = (J − Jₑ)/Jₑ at any amplitude (ω_z: the angular velocity's
    component on the figure axis)."""
    exact = (1.0 - 0.9) / 0.9
    runs = [free_wobble(1.0, 0.9, 10.0, wobble=w) for w in (1e-6, 1e-2)]
    ratios = [r["nu"] / r["omega_z"] for r in runs]
    check(all(abs(r / exact - 1) < 1e-8 for r in ratios), f"ν/ω_z should be (J − Jₑ)/Jₑ = {exact} at any amplitude")
    return f"ν/ω_z = {ratios[0]:.10f} at a wobble of 10⁻⁶, {ratios[1]:.10f} at 10⁻²; (J − Jₑ)/Jₑ = {exact:.10f}"


def _velocity_error_course() -> str:
    """The compass on a ship at 60 km/h, latitude 60°: the exact equilibrium's azimuth error is largest on a course
    arcsin x west of north (x = V/(Rω cos φ), first order), and larger than on the north course by x²/2 (second)."""
    V, phi, R, omega = 60 / 3.6, math.radians(60.0), 6.378e6, 7.292e-5
    base = pendulous_gyrocompass()

    def error(course: float) -> float:
        model = base.bind(
            H=3.0,
            m=0.5,
            g_pl=9.8062,
            l=0.02,
            omega_pl=omega,
            R_pl=R,
            varphi=phi,
            V_N=V * math.cos(course),
            V_E=V * math.sin(course),
        )
        return abs(float(equilibrium(model, np.zeros(2), rate_scale=omega)[0]))

    x = V / (R * omega * math.cos(phi))
    worst = minimize_scalar(lambda K: -error(K), bounds=(-0.3, 0.3), method="bounded", options={"xatol": 1e-7}).x
    check(
        abs(worst + math.asin(x)) < math.radians(0.05), f"the worst course {math.degrees(worst):.3f}° is not −arcsin x"
    )
    excess = error(worst) / error(0.0) - 1
    check(abs(excess / (x * x / 2) - 1) < 0.1, f"the worst error exceeds the north course's by {excess:.3g}, not x²/2")
    return (
        f"worst course {math.degrees(worst):.3f}° (−arcsin x = {-math.degrees(math.asin(x)):.3f}°); "
        f"its error exceeds the north course's by {excess:.4g}, x²/2 = {x * x / 2:.4g}"
    )


def _static_elastic_unbalance() -> str:
    """The weight's moment on a rotor displaced by its own weight through the suspension's compliances: the elastic
    deflections x = mg_X/c_X, z = mg_Z/c_Z give M = m(g_Z x − g_X z) = (mg)² sin θ cos θ (1/c_X − 1/c_Z)."""
    m, g, c_X, c_Z = sp.symbols("m g c_X c_Z", positive=True)
    theta = sp.Symbol("theta", real=True)
    g_X, g_Z = g * sp.sin(theta), g * sp.cos(theta)
    moment = m * (g_Z * (m * g_X / c_X) - g_X * (m * g_Z / c_Z))
    check(sp.simplify(moment - (m * g) ** 2 * sp.sin(theta) * sp.cos(theta) * (1 / c_X - 1 / c_Z)) == 0, "the moment")
    vanishes = [moment.subs(theta, 0), moment.subs(theta, sp.pi / 2), moment.subs(c_Z, c_X)]
    check(all(sp.simplify(v) == 0 for v in vanishes), "the moment should vanish along an axis or for equal stiffnesses")
    return "M = (mg)² sin θ cos θ (1/c_X − 1/c_Z): zero for gravity along X or Z, or for c_X = c_Z"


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
    Claim(
        "2-cycloid-speed",
        "chapter2",
        "її миттєва швидкість змінюється від нуля (у вістрях циклоїди) до $2\\omega_{pr}$",
        _cycloid_speed,
    ),
    Claim(
        "2-pulse-lengths",
        "chapter2",
        "удар триває від п’ятої частини до майже шести періодів нутації",
        _pulse_lengths,
    ),
    Claim(
        "2-free-wobble-amplitude",
        "chapter2",
        "якщо $\\Omega$ — проєкція кутової швидкості на вісь фігури, не залежить від амплітуди",
        _free_wobble_amplitude,
    ),
    Claim(
        "4-velocity-error-course",
        "chapter4",
        "Точна рівновага компаса найбільшу похибку дає на курсі, відхиленому від меридіана на захід",
        _velocity_error_course,
    ),
    Claim(
        "4-static-elastic-unbalance",
        "chapter4",
        "якщо сила тяжіння напрямлена під кутом до обох осей жорсткості $X$ і $Z$, а жорсткості за ними різні",
        _static_elastic_unbalance,
    ),
)
