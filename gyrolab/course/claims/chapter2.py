"""The claims of chapter 2 about how a gyroscope's axis moves, each checked against the full model.

Every check runs the full equations of the balanced symmetric gyroscope (:mod:`gyrolab.course.experiments`,
:mod:`gyrolab.course.confirmations`), an exact solution or a symbolic identity, never the formula the sentence explains.
The runs are module functions, computed once per session (several claims read one run); the tests plant contradicting
ones.

Examples
--------
>>> [c.id for c in CLAIMS][:2]
['2-toward-moment', '2-neglect-equatorial']
>>> print(CLAIMS[0].verify())  # doctest: +ELLIPSIS
first step along the force (cos ...), after 4 nutation periods toward the moment (cos ...)
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import sympy as sp

from gyrolab.core.claim import Claim
from gyrolab.core.invariants import check
from gyrolab.course.chapter2.tasks import observed, solve_starred
from gyrolab.course.claims.chapter4 import impact
from gyrolab.course.confirmations.chapter2 import (
    confirm_2_14,
    confirm_2_15,
    confirm_2_16,
    free_wobble,
    steady_precession,
)
from gyrolab.course.experiments import impulse_nutation, step_nutation
from gyrolab.course.planets import get_planet, gravitational_constant
from gyrolab.course.registry import get_task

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
    r = _impulse_run()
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
    r = _step_run()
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
    drops, of order ω_pr/λ (the sign: slower when the moment pulls the axis toward the precession axis).  The third
    angle is the Earth's of confirmation 2.14 (β₀ = 90° − 23,44°), whose note «відрізняються від закону прецесії на
    ωₚᵣ/λ ≈ 1·10⁻⁷» states this law where its 10⁻⁷ is below what the run resolves."""
    out = []
    for beta0 in (math.pi / 6, math.pi / 2 - math.radians(5.15), math.pi / 2 - math.radians(23.44)):
        r = steady_precession(1.0, 0.5, 100.0, beta0, 1.0)
        eps = abs(r["rate_formula"]) / r["lambda"]
        off = r["rate"] / r["rate_formula"] - 1
        check(abs(off / (-eps * math.sin(beta0)) - 1) < 0.05, f"β₀ = {beta0:.4f}: rate off by {off:.3g}, not −ε sin β₀")
        out.append(f"{off:.3e} against −ε sin β₀ = {-eps * math.sin(beta0):.3e}")
    # the axis perpendicular to the precession axis (β₀ = 0, task 2.13's case): no first-order correction
    r = steady_precession(1.0, 0.5, 100.0, 0.0, 1.0)
    eps = abs(r["rate_formula"]) / r["lambda"]
    off = r["rate"] / r["rate_formula"] - 1
    check(abs(off) < 3 * eps**2, f"β₀ = 0: rate off by {off:.3g}, not of second order in ε = {eps:.3g}")
    out.append(f"at β₀ = 0 {off:.2e} = {off / eps**2:.3g} ε²")
    return "the precession rate of the full equations is off the law's by " + "; ".join(out)


def _magnus_drift() -> str:
    """The gimbal gyroscope after an impact about the outer axis drifts; the precession law gives no drift at all."""
    outer = impact(2e-3, "outer")["drift"]
    # the same measurement after an impact about the inner axis, where the frames keep β* = 0 and nothing drifts:
    # what the fit reads where there is no drift
    inner = impact(2e-3, "inner")["drift"]
    check(abs(outer) > 1e3 * abs(inner), f"the drift {outer:.3g} rad/s should stand out of the fit's {inner:.3g} rad/s")
    return f"mean drift ⟨α̇⟩ = {outer:.4g} rad/s after the outer impact ({inner:.2g} after the inner); the law's is 0"


def _tidal_share(declination) -> sp.Matrix:
    """One body's moment on the oblate Earth, ∝ (ŝ·k)(ŝ × k), for the body at ``declination`` (k: the Earth's axis)."""
    s, k = sp.Matrix([sp.cos(declination), 0, sp.sin(declination)]), sp.Matrix([0, 0, 1])
    return s.dot(k) * s.cross(k)


def _tidal_moment_shares() -> str:
    """The moment of one body on the oblate Earth, ∝ (ŝ·k)(ŝ × k), vanishes only when that body is in the equator; with
    the Moon in the equator the Sun's share remains (it vanishes at the equinoxes)."""
    dec_sun = sp.Symbol("delta_s", real=True)
    share = _tidal_share
    check(share(0) == sp.zeros(3, 1), "a body in the equatorial plane should exert no moment")
    size = sp.simplify(share(dec_sun).norm())
    check(sp.simplify(size - sp.Abs(sp.sin(2 * dec_sun)) / 2) == 0, f"|share| should be |sin 2δ|/2, got {size}")
    total = (share(0) + share(sp.rad(10))).norm()
    check(total.evalf() > 0.1, "with the Moon in the equator and the Sun at 10° the moment should remain")
    return "one body's moment ∝ |sin 2δ|/2 vanishes only at its own declination 0; Moon at 0°, Sun at 10°: |M| ≠ 0"


def _cycloid_speed() -> str:
    """Under a sudden moment the apex's speed runs from zero (at the cusps) to 2ω_pr (full model, 4 periods)."""
    r = _step_run()
    e = _apex(r["run"])
    speed = np.linalg.norm(np.diff(e, axis=1), axis=0) / np.diff(r["run"].t) / (0.01 / r["H"])  # in units of ω_pr
    check(float(speed.min()) < 0.01, f"the apex should stop at the cusps, slowest {speed.min():.3g} ω_pr")
    check(abs(float(speed.max()) - 2) < 1e-3, f"the apex's top speed should be 2 ω_pr, got {speed.max():.5f} ω_pr")
    return f"apex speed {speed.min():.4f}…{speed.max():.5f} ω_pr (sampled 400 times a nutation period)"


def _pulse_periods() -> list:
    """λΔt/2π of each variant of task 2.12: how many nutation periods its push lasts."""
    task = get_task("2.12")
    periods = []
    for variant in task.variants:
        solution = task.solve(variant)
        dt = next(g.value for g in solution.given if g.symbol == "Delta_t").to("s").magnitude
        periods.append(solution.results["lambda"].to("rad/s").magnitude * dt / (2 * math.pi))
    return periods


def _pulse_lengths() -> str:
    """Task 2.12's variants: the push lasts λΔt/2π nutation periods, from a fifth to almost six."""
    periods = _pulse_periods()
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


# --- the runs several claims read ---------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def _impulse_run(impulse: float = 0.01, duration: float = 0.0) -> dict:
    """The rotor after an impulse about +η (4 nutation periods, 400 samples each): the full model."""
    return impulse_nutation(*_ROTOR, impulse, duration=duration, periods=4, samples_per_period=400)


@lru_cache(maxsize=None)
def _step_run(moment: float = 0.01, rotor: tuple = _ROTOR) -> dict:
    """The rotor (J, Jₑ, spin) under a moment about −η suddenly applied (4 nutation periods, 400 samples each): the
    full model."""
    return step_nutation(*rotor, moment, periods=4, samples_per_period=400)


def _toward_moment() -> str:
    """The chapter's opening: the axis moves toward the moment vector, at right angles to the force."""
    return _step_apex()


def _neglect_equatorial() -> str:
    """The nutation comes with Jₑ: with J and Jₑ four times smaller at the same H (the spin four times faster) its
    amplitude is four times smaller and its frequency four times higher (full model), so the nutation vanishes with the
    equatorial part Jₑω_e of the angular momentum."""
    J, J_e, spin = _ROTOR
    big, small = _step_run(), _step_run(rotor=(J / 4, J_e / 4, spin * 4))
    amplitude, frequency = small["theta_m"] / big["theta_m"], small["lambda"] / big["lambda"]
    check(abs(amplitude * 4 - 1) < 1e-2 and abs(frequency / 4 - 1) < 1e-2, f"Jₑ/4: ϑₘ × {amplitude}, λ × {frequency}")
    return f"J, Jₑ → J/4, Jₑ/4 at the same H: nutation amplitude × {amplitude:.4f}, frequency × {frequency:.4f}"


def _law_direction(law: int = 1) -> str:
    """A consequence of the law (2.16) itself: with ω_pr ⊥ H, ω_pr × H = M gives ė = ω_pr × e = M/H — the apex moves
    along M, at the constant rate M/H.  (``law`` = −1 plants the opposite law, H × ω_pr = M.)"""
    H = sp.Symbol("H", positive=True)
    Mx, My = sp.symbols("M_x M_y", real=True)
    e, M = sp.Matrix([0, 0, 1]), sp.Matrix([Mx, My, 0])
    w = sp.Matrix(sp.symbols("w_x w_y w_z", real=True))
    solution = sp.solve(list((law * w.cross(H * e) - M)) + [w.dot(e)], list(w), dict=True)
    check(len(solution) == 1, f"ω_pr × H = M with ω_pr ⊥ H should fix ω_pr, got {solution}")
    velocity = w.subs(solution[0]).cross(e)
    check(sp.simplify(velocity - M / H) == sp.zeros(3, 1), f"the apex's velocity should be M/H, got {velocity.T}")
    return "from (2.16): ė = ω_pr × e = M/H — along M, at |M|/H"


def _nutation_small() -> str:
    """The nutation's amplitude, measured, is the measured ω_pr/λ: small for a fast rotor."""
    r = _step_run()
    eps = r["omega_pr"] / r["lambda"]
    off = r["theta_m"] / abs(eps) - 1
    check(abs(eps) < 1e-2, f"ω_pr/λ = {eps:.3g}: not a fast rotor")
    check(abs(off) < 3 * eps * eps + 1e-6, f"ϑₘ is {off:.3g} off the measured ω_pr/λ")
    return f"ϑₘ = {r['theta_m']:.4e} rad, measured |ω_pr|/λ = {abs(eps):.4e} (off by {off:.1e})"


def _cone_frequency() -> str:
    """After the impulse the axis circles K at exactly √(H² + S²)/Jₑ (the free body's exact solution)."""
    r = _impulse_run()
    exact = math.hypot(r["H"], 0.01) / _ROTOR[1]
    off = r["lambda"] / exact - 1
    check(abs(off) < 1e-6, f"the cone's frequency is {off:.3g} off √(H² + S²)/Jₑ")
    return f"λ = {r['lambda']:.8g} rad/s, √(H² + S²)/Jₑ = {exact:.8g} rad/s"


def _circle_about_momentum() -> str:
    """After the impulse the apex keeps one angle to K = Hζ + Sη (the exact direction of the new angular momentum)."""
    r = _impulse_run()
    e = _apex(r["run"])
    K = _direction((0.0, 0.01, r["H"]))
    angle = np.arccos(np.clip(K @ e, -1, 1))
    spread = float(np.ptp(angle) / np.mean(angle))
    check(spread < 1e-6, f"the apex's angle to K varies by {spread:.3g} of itself")
    return f"angle between the axis and K: {math.degrees(float(np.mean(angle))):.5f}°, varying by {spread:.1e}"


def _cycloid_geometry() -> str:
    """Under the sudden moment the apex's fall toward the force peaks at 2ϑₘ and advances 2πω_pr/λ per arch."""
    r = _step_run()
    run = r["run"]
    beta, alpha = np.asarray(run["beta"]), np.asarray(run["alpha"])
    eps = abs(r["omega_pr"]) / r["lambda"]
    height = float(np.ptp(beta)) / (2 * eps)
    cusps = [
        i for i in range(1, len(beta) - 1) if abs(beta[i]) <= abs(beta[i - 1]) and abs(beta[i]) <= abs(beta[i + 1])
    ]
    pitch = float(np.mean(np.abs(np.diff(alpha[cusps])))) / (2 * math.pi * eps)
    check(abs(height - 1) < 1e-3 and abs(pitch - 1) < 1e-2, f"height {height:.5g}·2ϑₘ, pitch {pitch:.5g}·2πω_pr/λ")
    return f"arch height = {height:.5f}·2ω_pr/λ, step = {pitch:.4f}·2πω_pr/λ over {len(cusps)} cusps"


def _approximation_order() -> str:
    """(2.18), (2.19) after an instantaneous impulse: the errors are of order ϑ² (ϑ = S/H = 0,1 and 0,2)."""
    out = []
    for S in (0.01, 0.02):
        r = _impulse_run(S)
        theta = S / r["H"]
        scaled = (r["lambda_error"] / theta**2, r["theta_m_error"] / theta**2)
        check(all(0.1 < abs(x) < 1 for x in scaled), f"S/H = {theta:.3g}: errors / ϑ² = {scaled}")
        out.append(f"S/H = {theta:.2g}: λ {scaled[0]:.3f}ϑ², ϑₘ {scaled[1]:.3f}ϑ²")
    return "; ".join(out)


def _errors_fall_squared() -> str:
    """Both figures' errors grow as the square of the small parameter: after an impulse (Fig. 2.9, S/H) the errors of
    λ and ϑₘ, under a sudden moment (Fig. 2.10, ω_pr/λ) those of ω_pr, λ and ϑₘ — each measured at the parameter and
    at twice it."""
    slopes = []
    for key in ("lambda_error", "theta_m_error"):
        errors = [abs(_impulse_run(S)[key]) for S in (0.01, 0.02)]
        slopes.append(math.log(errors[1] / errors[0]) / math.log(2))
    J, J_e, spin = _ROTOR
    H = J * spin
    runs = [_step_run(moment=eps * H**2 / J_e) for eps in (0.01, 0.02)]  # ω_pr/λ = M·Jₑ/H²
    for key in ("omega_pr_error", "lambda_error", "theta_m_error"):
        slopes.append(math.log(abs(runs[1][key]) / abs(runs[0][key])) / math.log(2))
    check(all(s > 1.9 for s in slopes), f"the errors grow as the parameter to the powers {slopes}")
    return (
        f"after an impulse the errors of λ and ϑₘ grow as ϑ^{slopes[0]:.3f}, ϑ^{slopes[1]:.3f}; under a sudden moment "
        f"those of ω_pr, λ and ϑₘ as ε^{slopes[2]:.3f}, ε^{slopes[3]:.3f}, ε^{slopes[4]:.3f}"
    )


def _finite_pulse() -> str:
    """A rectangular pulse of duration Δt (λΔt = 5,24, as the longest of task 2.12): the cone's angle is S/H·|sinc|."""
    S = 0.01
    H = _ROTOR[0] * _ROTOR[2]
    lam = H / _ROTOR[1]
    dt = 5.24 / lam
    r = _impulse_run(S, dt)
    x = lam * dt / 2
    factor = r["theta_m"] / (S / H * abs(math.sin(x) / x))
    check(abs(factor - 1) < 3 * (S / H) ** 2, f"the cone's angle is {factor:.5g} times S/H·|sinc|")
    return f"λΔt = 5,24: ϑₘ = {factor:.5f}·S/H·|sin(λΔt/2)/(λΔt/2)| (sinc = {abs(math.sin(x) / x):.4f})"


def _slow_rotor_diverges() -> str:
    """A slow rotor under a large moment (ω_pr/λ = 0,3): the formulas miss the motion by more than 10 %."""
    J, J_e, _ = _ROTOR
    r = _step_run(moment=0.3 * (J * 20.0) ** 2 / J_e, rotor=(J, J_e, 20.0))
    errors = {k: r[k] for k in ("omega_pr_error", "lambda_error", "theta_m_error")}
    worst = max(abs(v) for v in errors.values())
    check(worst > 0.1, f"at ω_pr/λ = 0,3 the formulas' errors are only {errors}")
    return "at ω_pr/λ = 0,3: " + ", ".join(f"{k.split('_error')[0]} {v:+.3f}" for k, v in errors.items())


def _averaged_tidal_moment() -> sp.Matrix:
    """MacCullagh's moment 3γm/d³·ŝ × (Iŝ) on the oblate Earth (I = A + (C − A)kkᵀ), averaged over the body's circular
    orbit in the ecliptic (normal n, the Earth's axis k tilted by ε toward +x), with the constant 3γm/d³ = 1."""
    A, C, eps, u = sp.symbols("A C epsilon u", positive=True)
    k = sp.Matrix([sp.sin(eps), 0, sp.cos(eps)])
    inertia = A * sp.eye(3) + (C - A) * k * k.T
    s = sp.Matrix([sp.cos(u), sp.sin(u), 0])
    moment = s.cross(inertia * s)
    return sp.simplify(moment.applyfunc(lambda f: sp.integrate(f, (u, 0, 2 * sp.pi)) / (2 * sp.pi))), (A, C, eps, k)


def _tidal_direction() -> str:
    """The averaged moment turns the Earth's axis toward the ecliptic's normal (equator toward the ecliptic)."""
    M, (A, C, eps, k) = _averaged_tidal_moment()
    n = sp.Matrix([0, 0, 1])
    rate = sp.simplify((M.cross(k)).dot(n))  # d(k·n)/dt for a rotation of k about M: its sign
    sample = rate.subs({A: 1, C: sp.Rational(11, 10), eps: sp.rad(sp.Rational(23439, 1000))})
    check(sample > 0, f"the axis should turn toward the normal: d(k·n) ∝ {rate}")
    return f"d(k·n)/dt ∝ {rate} > 0 for C > A, 0 < ε < 90°"


def _tidal_line() -> str:
    """The averaged moment is perpendicular to the Earth's axis and to the ecliptic's normal: the line of equinoxes."""
    M, (A, C, eps, k) = _averaged_tidal_moment()
    n = sp.Matrix([0, 0, 1])
    check(sp.simplify(M.dot(k)) == 0 and sp.simplify(M.dot(n)) == 0, f"the averaged moment {M.T} is not ⊥ k, n")
    check(sp.simplify(M.cross(k.cross(n))) == sp.zeros(3, 1), "the averaged moment should lie along k × n")
    return f"⟨M⟩ = {list(M)}: ⊥ k and ⊥ n, along k × n"


def _moon_twice_sun() -> str:
    """The tidal moments scale as γm/d³: the Moon's (from the table) against the Sun's n⊕² (Kepler)."""
    moon, earth = get_planet("moon"), get_planet("earth")
    gamma = gravitational_constant().to("m^3/(kg*s^2)").magnitude
    moon_share = gamma * moon.mass.to("kg").magnitude / moon.orbit_radius.to("m").magnitude ** 3
    sun_share = (2 * math.pi / earth.orbital_period.to("s").magnitude) ** 2
    ratio = moon_share / sun_share
    check(1.8 < ratio < 2.5, f"the Moon's share is {ratio:.3g} times the Sun's")
    return f"γm☾/d☾³ = {moon_share:.4g} s⁻², γm☉/d☉³ = n☉² = {sun_share:.4g} s⁻²: ratio {ratio:.3f}"


def _node_period_shorter() -> str:
    c = confirm_2_15()
    row = c.checks[0]
    seen = observed("moon_node_period")[0].to("year").magnitude
    check(row.formula < seen and row.model < seen, f"the periods {row.formula}, {row.model} are not below {seen}")
    check(seen / row.formula - 1 < 0.1, "«дещо»: the difference should be within 10 %")
    return f"first approximation {row.formula:.4g} years, full ring model {row.model:.4g}, observed {seen:.4g}"


def _node_small_ratio() -> str:
    """n☉/n☾ ≈ 0,075; the observed period differs from the ring's by a first-order amount in it (between its square
    and itself)."""
    sol = solve_starred("2.15")
    T_s, T_m = (next(g.value for g in sol.given if g.symbol == s).to("s").magnitude for s in ("T_sun", "T_moon"))
    ratio = T_m / T_s
    check(abs(ratio - 0.075) < 0.0005, f"n☉/n☾ = {ratio:.4g}")
    seen = observed("moon_node_period")[0].to("year").magnitude
    off = seen / confirm_2_15().checks[0].model - 1
    check(ratio**2 < off < ratio, f"the remaining difference {off:.3g} is not of first order in {ratio:.3g}")
    return f"n☉/n☾ = {ratio:.4f}; observed / ring − 1 = {off:.4f}, between (n☉/n☾)² and n☉/n☾"


def _wobble_rate() -> str:
    J, J_e = 1.0, 0.9
    r = free_wobble(J, J_e, 10.0, wobble=1e-4)
    exact = (J - J_e) / J_e * r["omega_z"]
    check(abs(r["nu"] / exact - 1) < 1e-8, f"ν = {r['nu']!r}, not (J − Jₑ)ω_z/Jₑ = {exact!r}")
    return f"ν = {r['nu']:.10f} rad/s, (J − Jₑ)ω_z/Jₑ = {exact:.10f} rad/s"


def _pole_sense() -> str:
    """The angular velocity circles the figure axis in the body the same way as the body spins for an oblate body
    (J > Jₑ, as the Earth), the other way for a prolate one (ν > 0: the spin's sense)."""
    oblate, prolate = (free_wobble(J, J_e, 10.0, wobble=1e-4)["nu"] for J, J_e in ((1.0, 0.9), (0.9, 1.0)))
    check(oblate > 0 > prolate, f"ν = {oblate:.4g} (J > Jₑ), {prolate:.4g} (J < Jₑ)")
    return f"ν = {oblate:+.4g} rad/s for J > Jₑ (the spin's sense), {prolate:+.4g} rad/s for J < Jₑ"


def _chandler_three_times() -> str:
    c = confirm_2_16()
    period = c.check("період обходу полюса відносно тіла (дані задачі)").model
    chandler = observed("chandler_period")[0].to("day").magnitude
    ratio = chandler / period
    check(2.5 < ratio < 3, f"the task's period is {ratio:.3g} times shorter than Chandler's")
    return f"full model {period:.4g} days with the task's data, Chandler {chandler:.4g}: {ratio:.3f} times"


def _flattening_twice() -> str:
    sol = solve_starred("2.16")
    J, J_e = (next(g.value for g in sol.given if g.symbol == s).to("kg*m^2").magnitude for s in ("J_ax", "J_eq"))
    true = next(g.value for g in sol.given if g.symbol == "H_dyn").to("").magnitude
    ratio = (J - J_e) / J / true
    check(1.8 < ratio < 2, f"the task's flattening is {ratio:.3g} times the true one")
    return f"(J − Jₑ)/J = {(J - J_e) / J:.4g} against {true:.5g}: {ratio:.3f} times"


def _rest_of_lengthening() -> str:
    """With the true flattening the rigid body's period (full model) is still below Chandler's: a rest remains."""
    period = confirm_2_16().check("період обходу полюса відносно тіла (спостережуване стиснення)").model
    chandler = observed("chandler_period")[0].to("day").magnitude
    check(period < 0.8 * chandler, f"the rigid period {period:.4g} days leaves no lengthening to {chandler:.4g}")
    return f"rigid Earth, true flattening: {period:.4g} days; Chandler {chandler:.4g} days"


def _axis_to_moment() -> str:
    row = confirm_2_14().check("кут між зміщенням осі і вектором M")
    check(row.agrees, f"the axis's displacement makes {row.model:.3g} rad with M (allowed {row.tolerance:.2g})")
    return (
        f"angle between the axis's displacement and M: {row.model:.2e} rad (first neglected term {row.tolerance:.1e})"
    )


def _retrograde() -> str:
    """The Earth's axis under the averaged moment (toward the ecliptic's normal ξ, spin and orbit positive about ξ)
    precesses with α̇ < 0: against the orbital motion."""
    sol = solve_starred("2.14")
    given = {g.symbol: g.value for g in sol.given}
    J = given["J_ax"].to("kg*m^2").magnitude
    J_e = next(g.value for g in solve_starred("2.16").given if g.symbol == "J_eq").to("kg*m^2").magnitude
    spin = 2 * math.pi / given["T_day"].to("s").magnitude
    eps = given["epsilon"].to("rad").magnitude
    r = steady_precession(J, J_e, spin, math.pi / 2 - eps, sol.results["M"].to("N*m").magnitude, periods=4)
    check(r["rate"] < 0, f"the precession rate {r['rate']:.3g} rad/s is not retrograde")
    return f"α̇ = {r['rate']:.4e} rad/s < 0 (period {2 * math.pi / abs(r['rate']) / 3.15576e7:.0f} years)"


def _ring_slower() -> str:
    row = confirm_2_15().checks[0]
    slower = row.model / row.formula - 1
    check(0 < slower < 0.01, f"the ring's period is {slower:.3g} off the formula's")
    return f"ring {row.model:.5g} years against the law's {row.formula:.5g}: {slower * 100:.2f} % slower"


def _correction_small() -> str:
    row = confirm_2_15().checks[0]
    seen = observed("moon_node_period")[0].to("year").magnitude
    correction, difference = row.model / row.formula - 1, seen / row.formula - 1
    check(correction < 0.1 * difference, f"the correction {correction:.3g} is not much below {difference:.3g}")
    return f"correction {correction * 100:.2f} % against the observed difference {difference * 100:.1f} %"


def _gyroscopic_moment(turning: int = 1) -> str:
    """The supports turn the axis at ω: they apply M = dH/dt = ω × H, so the gyroscope acts on them with −M = H × ω.
    (``turning`` = −1 plants a vector that turns the other way, dH/dt = H × ω.)"""
    w = sp.Matrix(sp.symbols("w_1:4", real=True))
    H = sp.Matrix(sp.symbols("H_1:4", real=True))
    applied = turning * w.cross(H)  # the Résal theorem: dH/dt of a vector turning at ω
    reaction = -applied
    check(sp.simplify(reaction - H.cross(w)) == sp.zeros(3, 1), "the reaction should be H × ω")
    return "−(ω × H) = H × ω for any ω, H (sympy)"


#: The ship's axes (along, across, up) and the tasks' rotors: 2.8's along the ship, pitching about the transverse axis
#: or turning; 2.9's paddle wheels across it, rolling about the longitudinal axis or turning.
_SHIP_CASES = {"2.8": (np.eye(3)[0], (np.eye(3)[1], np.eye(3)[2])), "2.9": (np.eye(3)[1], (np.eye(3)[0], np.eye(3)[2]))}


def _perpendicular_rates() -> str:
    """2.8: the rotor along the ship, pitching about the transverse axis or turning about the vertical; 2.9: the wheels
    across the ship, rolling about the longitudinal axis or turning: each rate ⊥ the rotor's axis, so |ω × H| = Hω."""
    for task, (axis, rates) in _SHIP_CASES.items():
        for rate in rates:
            check(abs(float(np.linalg.norm(np.cross(rate, axis))) - 1) < 1e-12, f"{task}: a rate not ⊥ the axis")
    return "pitching and turning (2.8), rolling and turning (2.9): |ω × H| = Hω in all four"


def _moment_to_hold(H_direction, latitude: float) -> np.ndarray:
    """M = U × H (unit U, H) holding the axis still on the surface; axes (east, north, up)."""
    U = np.array([0.0, math.cos(latitude), math.sin(latitude)])
    return np.cross(U, np.asarray(H_direction, dtype=float))


def _moment_horizontal() -> str:
    phi = math.radians(50.0)
    out = []
    for name, H in (("north", (0, 1, 0)), ("vertical", (0, 0, 1))):
        M = _moment_to_hold(H, phi)
        check(abs(M[2]) < 1e-15 and abs(M @ np.asarray(H, dtype=float)) < 1e-15, f"H {name}: M = {M}")
        out.append(f"H {name}: M = ({M[0]:.3f}, {M[1]:.3f}, {M[2]:.3f})")
    return "; ".join(out) + " (east, north, up; φ = 50°)"


def _moment_east() -> str:
    phi = math.radians(50.0)
    M = _moment_to_hold((1, 0, 0), phi)
    check(abs(float(np.linalg.norm(M)) - 1) < 1e-12 and abs(M[2]) > 0.1, f"H east: M = {M}")
    return f"H east: M = ({M[0]:.3f}, {M[1]:.3f}, {M[2]:.3f})·HU, |M| = HU, vertical part −cos φ"


CLAIMS = tuple(
    Claim(claim_id, "chapter2", words, check)
    for claim_id, words, check in (
        ("2-toward-moment", "рухається до вектора моменту, тобто під прямим кутом до сили", _toward_moment),
        (
            "2-neglect-equatorial",
            "знехтувати екваторіальною складовою $J_e\\boldsymbol\\omega_e$, а з нею — нутацією",
            _neglect_equatorial,
        ),
        (
            "2-law-direction",
            "за практикумом, вісь гіроскопа рухається до вектора моменту зі сталою кутовою швидкістю",
            _law_direction,
        ),
        ("2-nutation-small", "амплітуда яких для швидкого гіроскопа мала", _nutation_small),
        (
            "2-precession-rate-correction",
            "поправку порядку $(\\omega_{pr}/\\lambda)\\cos\\theta$ до швидкості усталеної прецесії",
            _precession_rate_correction,
        ),
        ("2-magnus-drift", "віковий дрейф, який спричиняє сама нутація", _magnus_drift),
        ("2-gyroscopic-moment", "він діє на опори гіроскопічним моментом", _gyroscopic_moment),
        ("2-cone-frequency", "головна вісь описує навколо нього конус з частотою", _cone_frequency),
        (
            "2-cycloid-speed",
            "її миттєва швидкість змінюється від нуля (у вістрях циклоїди) до $2\\omega_{pr}$",
            _cycloid_speed,
        ),
        (
            "2-circle-about-momentum",
            "описує коло (рис. 2.4) навколо нового положення кінетичного моменту",
            _circle_about_momentum,
        ),
        (
            "2-cycloid-geometry",
            "висота арок циклоїди дорівнює $2\\vartheta_m$, а крок — $2\\pi\\omega_{pr}/\\lambda$",
            _cycloid_geometry,
        ),
        (
            "2-approximation-order",
            "якщо знехтувати членами порядку $\\vartheta^2$ і вважати удар миттєвим",
            _approximation_order,
        ),
        ("2-pulse-lengths", "удар триває від п’ятої частини до майже шести періодів нутації", _pulse_lengths),
        ("2-finite-pulse", "помноженому на $|\\sin(\\lambda\\Delta t/2)/(\\lambda\\Delta t/2)|$", _finite_pulse),
        ("2-impulse-apex", "вершина осі рушає саме туди, куди її штовхнули, — уздовж сили", _impulse_apex),
        (
            "2-cone-centre",
            "обходить конус нутації, центр якого — нове положення кінетичного моменту",
            _circle_about_momentum,
        ),
        ("2-step-apex", "але в середньому йде до вектора моменту, під прямим кутом до сили", _step_apex),
        (
            "2-slow-rotor-diverges",
            "За повільного ротора й великого моменту наближення розходяться з моделюванням",
            _slow_rotor_diverges,
        ),
        (
            "2-errors-fall-squared",
            "похибка спадає як квадрат (або вищий степінь) малого параметра",
            _errors_fall_squared,
        ),
        (
            "2-tidal-line",
            "він напрямлений уздовж лінії рівнодення (перпендикулярно до осі Землі й до нормалі екліптики)",
            _tidal_line,
        ),
        ("2-tidal-direction", "прагне повернути площину екватора до площини екліптики", _tidal_direction),
        (
            "2-tidal-moment-shares",
            "Місяця зникає щоразу, коли Місяць перетинає площину екватора, а частка Сонця — у дні рівнодення",
            _tidal_moment_shares,
        ),
        ("2-moon-twice-sun", "внесок Місяця приблизно вдвічі більший", _moon_twice_sun),
        ("2-node-period-shorter", "Перше наближення дає дещо коротший період, ніж спостерігають", _node_period_shorter),
        ("2-node-small-ratio", "$n_\\odot/n_☾ \\approx 0{,}075$", _node_small_ratio),
        (
            "2-wobble-rate",
            "Вектор кутової швидкості обходить вісь фігури з кутовою швидкістю $\\Omega (J - J_e)/J_e$",
            _wobble_rate,
        ),
        ("2-chandler-three-times", "Дані задачі дають період майже втричі коротший", _chandler_three_times),
        ("2-flattening-twice", "майже вдвічі більшому за справжнє", _flattening_twice),
        ("2-rest-of-lengthening", "а решту подовження", _rest_of_lengthening),
        ("2-axis-to-moment", "а її вісь рухається прямо до вектора моменту", _axis_to_moment),
        ("2-retrograde", "прецесія зворотна, назустріч орбітальному рухові", _retrograde),
        (
            "2-law-drops-term",
            "Закон прецесії відкидає член порядку $\\omega_{pr}/\\lambda$",
            _precession_rate_correction,
        ),
        ("2-ring-slower", "кільце прецесує трохи повільніше, ніж за формулою", _ring_slower),
        ("2-correction-small", "ця поправка значно менша за різницю зі спостережуваним періодом", _correction_small),
        (
            "2-free-wobble-amplitude",
            "якщо $\\Omega$ — проєкція кутової швидкості на вісь фігури, не залежить від амплітуди",
            _free_wobble_amplitude,
        ),
        ("2-pole-sense", "полюс обходить вісь фігури в той самий бік, у який обертається Земля", _pole_sense),
        ("2-perpendicular-rates", "кутові швидкості перпендикулярні до осі ротора", _perpendicular_rates),
        (
            "2-moment-horizontal",
            "в обох випадках момент горизонтальний і перпендикулярний до $\\mathbf H$",
            _moment_horizontal,
        ),
        ("2-moment-east", "потрібен момент $HU$, що має й вертикальну складову", _moment_east),
    )
)
