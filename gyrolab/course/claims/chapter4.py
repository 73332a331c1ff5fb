"""The claims of chapter 4 about how its instruments move, each checked against the full model.

The gyropendulum's frequencies come from the Jacobian of its full equations
(:func:`~gyrolab.mechanics.seam.linear_modes`), the gimbal gyroscope's drifts from its full nonlinear equations
(:func:`~gyrolab.course.confirmations.chapter4.gimbal_impact`), the compass's from its nonlinear precession
equations; a claim about a formula's own consequence (a symbol it does not contain, an extremum) is decided
symbolically.  The measurements are module functions, computed once per session: the tests plant contradicting ones.

Examples
--------
>>> [c.id for c in CLAIMS][:3]
['4-frequency-gap', '4-frequency-limits', '4-frequency-product']
>>> print(CLAIMS[0].verify())  # doctest: +ELLIPSIS
ω₂/ω₁ = ... for the reference instrument (task 4.1, variant 1, the Earth)
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import sympy as sp
from scipy.optimize import brentq, minimize_scalar

from gyrolab.core.claim import Claim
from gyrolab.core.invariants import check
from gyrolab.core.units import ureg
from gyrolab.course.chapter4 import formulas as sensing
from gyrolab.course.chapter4.tasks import planet_angular_rate, reference_instrument
from gyrolab.course.confirmations.chapter4 import (
    DEMO_GIMBAL,
    DEMO_ROTOR_J_E,
    RIM_IMPULSE,
    RIM_MASS,
    RIM_RADIUS,
    RIM_RPM,
    RIM_WIDTH,
    confirm_4_7,
    confirm_4_10,
    confirm_4_15,
    confirm_4_19,
    gimbal_impact,
    gimbal_step_drift,
)
from gyrolab.course.errata import proof
from gyrolab.course.experiments import gimbal_nutation, impulse_nutation
from gyrolab.course.planets import get_planet
from gyrolab.course.registry import get_task
from gyrolab.mechanics.models import gyropendulum, pendulous_gyrocompass
from gyrolab.mechanics.seam import equilibrium, linear_modes, simulate

__all__ = ["CLAIMS", "impact"]


# --- the gyropendulum: its frequencies from the Jacobian of the full equations --------------------------------------
@lru_cache(maxsize=None)
def _instrument() -> dict:
    """The reference instrument (task 4.1, variant 1) on the Earth, SI units."""
    ref = reference_instrument()
    si = {"J": "kg*m^2", "J_e": "kg*m^2", "m": "kg", "l": "m", "n": "rad/s"}
    out = {name: ref[name][0].to(unit).magnitude for name, unit in si.items()}
    return {**out, "spin": out.pop("n"), "g": get_planet("earth").gravity.to("m/s^2").magnitude}


@lru_cache(maxsize=None)
def _gyropendulum_roots(spin_factor: float = 1.0, l_factor: float = 1.0) -> dict:
    """ω₁ < ω₂ of the gyropendulum's full equations linearised at the vertical (the Jacobian's), with ε = J′mgl/H².

    The reference instrument at ``spin_factor`` times its spin, its centre of mass ``l_factor`` times as far."""
    i = _instrument()
    l, spin = i["l"] * l_factor, i["spin"] * spin_factor
    model = gyropendulum().bind(J=i["J"], J_e=i["J_e"], m=i["m"], l=l, g=i["g"])
    (w1, _), (w2, _) = linear_modes(model, model.initial_state(varphi_dot=spin))
    H, Jp, mgl = i["J"] * spin, i["J_e"] + i["m"] * l * l, i["m"] * i["g"] * l
    return {"omega_1": w1, "omega_2": w2, "H": H, "J_p": Jp, "mgl": mgl, "epsilon": Jp * mgl / H**2}


def _frequency_gap() -> str:
    r = _gyropendulum_roots()
    gap = r["omega_2"] / r["omega_1"]
    check(gap > 1e3, f"a fast rotor's two frequencies should lie far apart: ω₂/ω₁ = {gap:.3g}")
    return f"ω₂/ω₁ = {gap:.4g} for the reference instrument (task 4.1, variant 1, the Earth)"


def _frequency_limits() -> str:
    """(4.2) ω₁ ≈ mgl/H and (4.3) ω₂ ≈ H/J′ are the roots' limits: their errors fall off as ε = J′mgl/H²."""
    out = []
    for factor in (1.0, 0.1, 0.01):
        r = _gyropendulum_roots(factor)
        errors = (r["omega_1"] * r["H"] / r["mgl"] - 1, r["omega_2"] * r["J_p"] / r["H"] - 1)
        check(
            all(0.5 < abs(e) / r["epsilon"] < 2 for e in errors),
            f"at ε = {r['epsilon']:.3g} the roots' relative errors {errors} should be of order ε",
        )
        out.append(f"ε = {r['epsilon']:.2g}: {errors[0]:.3g}, {errors[1]:.3g}")
    return "relative errors of (4.2), (4.3) against the Jacobian's roots — " + "; ".join(out)


def _frequency_product() -> str:
    """ω₁ω₂ = mgl/J′ at any spin: the Jacobian's roots of a fast, a slow and a very slow rotor."""
    out = []
    for factor in (1.0, 0.05, 0.02):
        r = _gyropendulum_roots(factor)
        off = r["omega_1"] * r["omega_2"] * r["J_p"] / r["mgl"] - 1
        check(abs(off) < 1e-9, f"at ε = {r['epsilon']:.3g} ω₁ω₂J′/(mgl) − 1 = {off:.3g}")
        out.append(f"{off:.1e} at ε = {r['epsilon']:.2g}")
    return "ω₁ω₂J′/(mgl) − 1 = " + ", ".join(out)


def _spin_halved() -> str:
    """Halving the spin of the fast rotor: ω₁ doubles and ω₂ halves, to within the small parameter ε."""
    before, after = _gyropendulum_roots(1.0), _gyropendulum_roots(0.5)
    slow, fast = after["omega_1"] / before["omega_1"], after["omega_2"] / before["omega_2"]
    eps = after["epsilon"]
    check(abs(slow / 2 - 1) < 3 * eps and abs(fast / 0.5 - 1) < 3 * eps, f"ω₁ × {slow:.6g}, ω₂ × {fast:.6g}")
    return f"ω₁ × {slow:.6f}, ω₂ × {fast:.6f} (ε = {eps:.2g} after)"


def _product_and_difference() -> str:
    """Halving the spin exactly keeps ω₁ω₂ and halves ω₂ − ω₁ = H/J′ (a slow rotor, where the halving is not exact)."""
    before, after = _gyropendulum_roots(0.05), _gyropendulum_roots(0.025)
    product = after["omega_1"] * after["omega_2"] / (before["omega_1"] * before["omega_2"])
    difference = (after["omega_2"] - after["omega_1"]) / (before["omega_2"] - before["omega_1"])
    check(abs(product - 1) < 1e-9, f"the product should stay: × {product!r}")
    check(abs(difference - 0.5) < 1e-9, f"the difference should halve: × {difference!r}")
    exact = (after["omega_2"] - after["omega_1"]) * after["J_p"] / after["H"]
    check(abs(exact - 1) < 1e-9, f"ω₂ − ω₁ should be H/J′: × {exact!r}")
    slow = after["omega_1"] / before["omega_1"]
    return (
        f"slow rotor (ε = {after['epsilon']:.2g}): ω₁ × {slow:.4f}, product × {product:.10f}, "
        f"difference × {difference:.10f}"
    )


def _small_parameter() -> str:
    """The fast rotor of task 4.1 confirms the practicum's ratios to within ε = J′mgl/H² of order 10⁻⁴."""
    r = _gyropendulum_roots(0.5)
    check(1e-5 <= r["epsilon"] < 1e-3, f"ε = {r['epsilon']:.3g} is not of order 10⁻⁴")
    off = _gyropendulum_roots(0.5)["omega_1"] / _gyropendulum_roots(1.0)["omega_1"] / 2 - 1
    check(0.1 * r["epsilon"] < abs(off) < 3 * r["epsilon"], f"the ratio is off 2 by {off:.3g}, not by order ε")
    return f"ε = {r['epsilon']:.2g} after the change; ω₁'s ratio is off 2 by {off:.2g}"


def _ratio_two_over() -> str:
    """With ml² = Jₑ, moving the centre of mass to s·l makes ω₂ change 2/(1 + s²) times (the Jacobian's fast roots)."""
    i = _instrument()
    out = []
    for s in (2.0, 0.5):
        # choose l so that ml² = Jₑ, then move it
        base = math.sqrt(i["J_e"] / i["m"]) / i["l"]
        before, after = _gyropendulum_roots(1.0, base), _gyropendulum_roots(1.0, base * s)
        ratio = after["omega_2"] / before["omega_2"]
        expected = 2 / (1 + s * s)
        check(abs(ratio / expected - 1) < 3 * max(before["epsilon"], after["epsilon"]), f"s = {s}: ω₂ × {ratio:.6g}")
        out.append(f"s = {s:g}: ω₂ × {ratio:.6f}, 2/(1 + s²) = {expected:.6f}")
    return "; ".join(out)


def _top_characteristic() -> tuple:
    """The characteristic polynomial in ω of the linearised gyroscope on a pivot: pendulum (σ = 1) or top (σ = −1).

    Small angles x, y of the figure axis; L = ½J′(ẋ² + ẏ²) + ½H(xẏ − yẋ) − ½σ·mgl(x² + y²); a circular mode
    x + iy = e^{iωt} (either sense: ω of either sign)."""
    t = sp.Symbol("t", real=True)
    Jp, H, mgl = sp.symbols("J_p H mgl", positive=True)
    sigma, w = sp.symbols("sigma omega", real=True)
    x, y = sp.Function("x")(t), sp.Function("y")(t)
    L = Jp * (x.diff(t) ** 2 + y.diff(t) ** 2) / 2 + H * (x * y.diff(t) - y * x.diff(t)) / 2
    L -= sigma * mgl * (x**2 + y**2) / 2
    eqs = [sp.diff(L.diff(q.diff(t)), t) - L.diff(q) for q in (x, y)]
    mode = {x: sp.cos(w * t), y: sp.sin(w * t)}
    combined = (eqs[0] + sp.I * eqs[1]).subs(mode).doit() * sp.exp(-sp.I * w * t)
    return sp.expand(sp.simplify(sp.expand_complex(sp.expand(combined)))), (Jp, H, mgl, sigma, w)


def _top_stability() -> str:
    """The top (centre of mass above the pivot) oscillates only if H² > 4J′mgl; the pendulum at any H."""
    poly, (Jp, H, mgl, sigma, w) = _top_characteristic()
    roots = sp.solve(poly, w)
    check(len(roots) == 2, f"the characteristic equation should be a quadratic in ω, got {poly}")
    disc = sp.discriminant(sp.Poly(poly, w))
    top, pendulum = sp.factor(disc.subs(sigma, -1)), sp.factor(disc.subs(sigma, 1))
    check(sp.simplify(top - (H**2 - 4 * Jp * mgl)) == 0, f"the top's discriminant should be H² − 4J′mgl, got {top}")
    check(sp.simplify(pendulum - (H**2 + 4 * Jp * mgl)) == 0, f"the pendulum's should be H² + 4J′mgl, got {pendulum}")
    # the same Lagrangian's pendulum roots are the full model's (so the top's sign is the one the model would have)
    r = _gyropendulum_roots(0.05)
    values = {Jp: r["J_p"], H: r["H"], mgl: r["mgl"], sigma: 1}
    mine = sorted(abs(float(sp.N(q.subs(values)))) for q in roots)
    check(
        all(abs(a / b - 1) < 1e-9 for a, b in zip(mine, (r["omega_1"], r["omega_2"]))),
        f"the Lagrangian's pendulum roots {mine} differ from the full model's",
    )
    return f"discriminant: top {top}, pendulum {pendulum}; the pendulum's roots agree with the full model's Jacobian"


def _formulas_cross() -> str:
    """By (4.2) and (4.3) the slow frequency would exceed the fast one exactly when H² < J′mgl."""
    slow, fast = sensing.gyropendulum_slow_frequency, sensing.gyropendulum_fast_frequency
    names = {s.name: s for s in (*slow.parameters, *fast.parameters)}
    H, Jp, mgl = names["H"], names["{J'_e}"], names["g_pl"] * names["l"] * names["m"]
    crossing = sp.solve(sp.Eq(slow.expr, fast.expr), H)
    check(
        crossing and all(sp.simplify(h**2 - Jp * mgl) == 0 for h in crossing),
        f"the two formulas should meet at H² = J′mgl, got H = {crossing}",
    )
    below = {H: sp.Rational(1, 2), Jp: 1, names["g_pl"]: 1, names["l"]: 1, names["m"]: 1}
    check(bool(slow.expr.subs(below) > fast.expr.subs(below)), "below H² = J′mgl (4.2) should exceed (4.3)")
    return "(4.2) = (4.3) at H = √(J′mgl); at H = ½√(J′mgl) the «slow» formula gives 4 times the «fast» one"


def _variant_ratios() -> list:
    """H²/(4J′mgl) of each variant of task 4.1."""
    task = get_task("4.1")
    ratios = []
    for variant in task.variants:
        sol = task.solve(variant)
        given = {g.symbol: g.value for g in sol.given}
        m, l, g = given["m"].to("kg").magnitude, given["l"].to("m").magnitude, given["g_pl"].to("m/s^2").magnitude
        H, Jp = sol.results["H"].to("N*m*s").magnitude, sol.results["{J'_e}"].to("kg*m^2").magnitude
        ratios.append(H**2 / (4 * Jp * m * g * l))
    return ratios


def _variants_fast() -> str:
    """Every variant of task 4.1 has H² far above 4J′mgl."""
    ratios = _variant_ratios()
    check(min(ratios) > 1e3, f"H²/(4J′mgl) down to {min(ratios):.3g}")
    return f"H²/(4J′mgl) = {min(ratios):.3g}…{max(ratios):.3g} over the {len(ratios)} variants"


# --- the gimbal gyroscope after an impact (4.9, 4.20*) -----------------------------------------------------------
#: The gimbal of 4.20*'s confirmation: J, Jₑ kg·m², spin rad/s (H = 0,2 Н·м·с); impulses S/H = 0,005, 0,01, 0,02.
_GIMBAL_ROTOR = (1e-4, 6e-5, 2000.0)
_IMPULSES = (1e-3, 2e-3, 4e-3)


@lru_cache(maxsize=None)
def impact(impulse: float, axis: str, rtol: float = 1e-10) -> dict:
    """The full gimbal model after an instantaneous impact (``gimbal_impact``), with the run's β swing."""
    return gimbal_impact(DEMO_GIMBAL, *_GIMBAL_ROTOR, impulse, axis, rtol=rtol)


def _drift_slope() -> float:
    drifts = [abs(impact(s, "outer")["drift"]) for s in _IMPULSES]
    return float(np.polyfit(np.log(_IMPULSES), np.log(drifts), 1)[0])


def _drift_cubic() -> str:
    slope = _drift_slope()
    check(abs(slope - 3) < 0.01, f"the outer impact's drift should grow as S³: log–log slope {slope:.4f}")
    return f"⟨α̇⟩ ∝ S^{slope:.4f} over S/H = 0,005…0,02 (full gimbal model)"


def _drift_second_order() -> str:
    """A linear system's response, and its mean rate, is ∝ S; the drift is ∝ S³: the linearised equations have none."""
    slope = _drift_slope()
    check(slope > 2.5, f"the drift grows as S^{slope:.3f}: a linear effect would be ∝ S")
    return f"the drift grows as S^{slope:.3f}, not ∝ S as any effect of the linearised equations would"


def _drift_a_squared() -> str:
    """The drift over a²·tg β* is the same for every impulse: the drift ∝ a² at a given β* (measured a, β*)."""
    k = [r["drift"] / (r["a"] ** 2 * math.tan(r["beta_mean"])) for r in (impact(s, "outer") for s in _IMPULSES)]
    spread = max(map(abs, k)) / min(map(abs, k)) - 1
    check(spread < 1e-3, f"⟨α̇⟩/(a² tg β*) varies by {spread:.3g} over the impulses")
    return f"⟨α̇⟩/(a² tg β*) = {k[0]:.6g}…{k[-1]:.6g} s·rad⁻¹ (spread {spread:.1e}) over S/H = 0,005…0,02"


def _inner_no_drift() -> str:
    """After an impact about the inner axis the outer axis's momentum stays 0: α̇ is an odd function of β, and β swings
    symmetrically about 0, so ⟨α̇⟩ = 0 exactly.  The fit reads integration noise, which falls with the tolerance."""
    S = _IMPULSES[1]
    outer, inner, tight = impact(S, "outer"), impact(S, "inner"), impact(S, "inner", 1e-12)
    theta = S / inner["H"]
    check(abs(inner["beta_mean"]) < 1e-9 * theta, f"β* after the inner impact = {inner['beta_mean']:.3g} rad, not 0")
    ratio, tight_ratio = abs(inner["drift"] / outer["drift"]), abs(tight["drift"] / outer["drift"])
    check(ratio < 1e-8, f"the inner impact's drift is {ratio:.3g} of the outer's")
    check(tight_ratio < ratio, f"the inner drift {tight['drift']:.3g} should fall with the tolerance (noise)")
    return (
        f"β* = {inner['beta_mean']:.1e} rad; ⟨α̇⟩ = {inner['drift']:.1e} rad/s ({ratio:.0e} of the outer impact's "
        f"{outer['drift']:.3e}), {tight['drift']:.0e} at rtol 10⁻¹²: noise"
    )


def _impact_shift() -> str:
    S = _IMPULSES[1]
    outer, inner = impact(S, "outer"), impact(S, "inner")
    theta = S / outer["H"]
    shifts = (outer["beta_mean"] / theta, -inner["alpha_mean"] / theta)
    check(all(abs(x - 1) < 1e-3 for x in shifts), f"the mean shifts of the other axis are {shifts} S/H")
    return f"outer impact: β* = {shifts[0]:.5f} S/H; inner impact: mean α = −{shifts[1]:.5f} S/H"


def _impact_amplitudes() -> str:
    S = _IMPULSES[1]
    outer, inner = impact(S, "outer"), impact(S, "inner")
    theta, A, J3 = S / outer["H"], outer["A"], outer["J_3"]
    factors = (
        outer["alpha_amplitude"] / theta / math.sqrt(J3 / A),
        inner["beta_amplitude"] / theta / math.sqrt(A / J3),
    )
    check(all(abs(f - 1) < 1e-3 for f in factors), f"the amplitudes are {factors} times S/H·√(J₃/A), S/H·√(A/J₃)")
    return f"outer: α amplitude = {factors[0]:.5f}·S/H·√(J₃/A); inner: β amplitude = {factors[1]:.5f}·S/H·√(A/J₃)"


def _inner_stronger() -> str:
    S = _IMPULSES[1]
    outer, inner = impact(S, "outer"), impact(S, "inner")
    check(outer["A"] > outer["J_3"], f"the demo gimbal should have A > J₃: {outer['A']:.3g}, {outer['J_3']:.3g}")
    ratio = inner["beta_amplitude"] / outer["alpha_amplitude"]
    check(ratio > 1, f"the inner impact's swing is {ratio:.3g} of the outer's")
    return f"A/J₃ = {outer['A'] / outer['J_3']:.3g}: the inner impact's swing is {ratio:.4g} times the outer's"


def _corrected_J2() -> str:
    """The full gimbal's nutation frequency is (4.4) with the corrected J₂; with the printed J₂ it is over 20 % off."""
    r = gimbal_nutation(DEMO_GIMBAL, *_GIMBAL_ROTOR, 0.5, 1.0, periods=10)
    check(abs(r["lambda_error"]) < 1e-3, f"(4.4) with the corrected J₂ is {r['lambda_error']:.3g} off")
    check(abs(r["lambda_printed_J2_error"]) > 0.2, f"the printed J₂ is only {r['lambda_printed_J2_error']:.3g} off")
    return (
        f"at β* = {r['beta_mean']:.3f}: (4.4) off by {r['lambda_error']:.1e} with the corrected J₂, "
        f"{r['lambda_printed_J2_error']:+.3f} with the printed one"
    )


def _printed_J2_imaginary() -> str:
    evidence = proof("T-4.4-J2")
    check("A = −Jₑ < 0" in evidence and "уявну частоту" in evidence, f"the proof no longer says so: {evidence}")
    return evidence.split(". ")[0]


@lru_cache(maxsize=None)
def _step_run() -> dict:
    """The astatic gyroscope of 4.13 (task 4.9, variant 1; the demo gimbal) under its moment, suddenly applied."""
    sol = get_task("4.9").solve("1")
    J = next(g.value for g in sol.given if g.symbol == "J").to("kg*m^2").magnitude
    H = sol.results["H"].to("N*m*s").magnitude
    moment = abs(sol.results["alpha_dot"].to("rad/s").magnitude) * H
    return gimbal_step_drift(DEMO_GIMBAL, J, DEMO_ROTOR_J_E, H / J, moment, periods=6)


def _step_drift() -> str:
    """Drift L/H; the nutation the sudden moment excites stays far below a second of arc."""
    r = _step_run()
    off = r["drift"] / r["drift_formula"] - 1
    check(abs(off) < 1e-6, f"the drift is {off:.3g} off L/H")
    check(r["nutation"] < 1e-6, f"the nutation's amplitude is {r['nutation']:.3g} rad")
    return f"drift / (L/H) − 1 = {off:.1e}; nutation amplitude {r['nutation']:.1e} rad"


# --- the compass and its velocity error ----------------------------------------------------------------------------
#: The compass of the chapter's figure and animation: ω rad/s, latitude rad, m kg, g m/s², l m (the Earth).
_COMPASS = (7.292e-5, math.radians(45.0), 0.5, 9.8062, 0.02)


def _compass_frequency(H: float) -> float:
    """The compass's natural frequency: its nonlinear precession equations' Jacobian at the equilibrium."""
    omega, phi, m, g, l = _COMPASS
    model = pendulous_gyrocompass().bind(H=H, m=m, g_pl=g, l=l, omega_pl=omega, R_pl=6.378e6, varphi=phi, V_N=0.0)
    return linear_modes(model, equilibrium(model, np.zeros(2), rate_scale=omega))[0][0]


def _compass_condition() -> str:
    """The compass's precession equations, linearised at the equilibrium (the Jacobian): ω₀² differs from (4.8)'s
    (mgl/H)ω cos φ by a relative amount of order κ = Hω cos φ/(mgl), ten times larger for H ten times larger: (4.8)
    holds while κ ≪ 1."""
    out = []
    omega, phi, m, g, l = _COMPASS
    for H in (3.0, 30.0):
        w = _compass_frequency(H)
        kappa = H * omega * math.cos(phi) / (m * g * l)
        off = w * w / (m * g * l / H * omega * math.cos(phi)) - 1
        check(0.5 < off / kappa < 2, f"H = {H}: ω₀² is {off:.4g} off (4.8)², not of order κ = {kappa:.4g}")
        out.append(f"H = {H:g}: {off:.4g} (κ = {kappa:.4g})")
    return "ω₀²/((mgl/H)ω cos φ) − 1: " + "; ".join(out)


def _compass_periods() -> str:
    row = confirm_4_7().checks[0]
    excess = row.model / row.formula - 1
    check(0 < excess < 1e-2, f"the model's Moon/Earth period ratio is {excess:.3g} off (4.8)'s")
    return f"Moon/Earth period ratio: model {row.model:.6g}, (4.8) {row.formula:.6g} (+{excess:.2e})"


def _dead_zone(friction_moment: float, m: float, g: float, l: float) -> float:
    """The widest tilt friction still holds a pendulum at: the full pendulous moment mgl·sin δ equals the friction
    moment (found by root finding, not the small-angle formula δ = M_f/(mgl) of task 4.17)."""
    return brentq(lambda d: m * g * l * math.sin(d) - friction_moment, 0.0, math.pi / 2, xtol=1e-15, rtol=1e-14)


def _friction_cases(coulomb: bool = True) -> str:
    """4.17: a constant friction moment widens the dead zone g/g′ times on the Moon; a Coulomb one (∝ the load mg)
    leaves it as it is.  ``coulomb=False`` plants the other law: a «Coulomb» moment that does not follow the load."""
    p = _instrument()
    m, l, g_earth = p["m"], p["l"], p["g"]
    g_moon = get_planet("moon").gravity.to("m/s^2").magnitude
    constant = 1e-3 * m * g_earth * l  # a friction moment of 10⁻³ of the pendulous moment on the Earth
    ratio_constant = _dead_zone(constant, m, g_moon, l) / _dead_zone(constant, m, g_earth, l)
    k = constant / (m * g_earth)  # M_f = f·r·mg, the same on the Earth
    coulomb_moon = k * m * g_moon if coulomb else constant
    ratio_coulomb = _dead_zone(coulomb_moon, m, g_moon, l) / _dead_zone(constant, m, g_earth, l)
    neglected = _dead_zone(constant, m, g_moon, l) ** 2  # the small-angle formula's first neglected term, δ²/6
    check(
        abs(ratio_constant / (g_earth / g_moon) - 1) < neglected,
        f"constant friction: the dead zone grows {ratio_constant:.6g} times, not g/g′ = {g_earth / g_moon:.6g}",
    )
    check(abs(ratio_coulomb - 1) < 1e-9, f"Coulomb friction: the dead zone changes {ratio_coulomb:.6g} times")
    results = get_task("4.17").solve("1").results
    task_constant, task_coulomb = (results[name].to("").magnitude for name in ("delta", "delta_coulomb"))
    check(
        abs(task_constant / (g_earth / g_moon) - 1) < 1e-9 and abs(task_coulomb - 1) < 1e-12,
        f"task 4.17's ratios {task_constant:.6g}, {task_coulomb:.6g} are not g/g′ and 1",
    )
    return (
        f"mgl·sin δ = M_f on the Moon against the Earth: constant M_f {ratio_constant:.6g} times "
        f"(g/g′ = {g_earth / g_moon:.6g}), M_f ∝ mg {ratio_coulomb:.12g} times"
    )


def _only_the_drift_angle_grows(formulas=None) -> str:
    """§4.2: every error listed is constant and every drift a mean rate — none depends on time; what grows with time
    is only the angle α̇·t that a drift turns the axis by.  ``formulas`` plants another list."""
    listed = sensing.MOTION_PARAMETERS if formulas is None else formulas
    t = sp.Symbol("t")
    timed = [f.number for f in listed if t in f.expr.free_symbols or any(s.name == "t" for s in f.parameters)]
    check(not timed, f"({', '.join(timed)}) depend on the time t")
    drifts = [f for f in listed if "дрейф" in f.description_uk]
    rates = [
        f.number for f in drifts if ureg.Quantity(1, f.unit).dimensionality == ureg.Quantity(1, "1/s").dimensionality
    ]
    check(drifts and len(rates) == len(drifts), f"a drift of the list is not a rate: {[f.number for f in drifts]}")
    return (
        f"{len(listed)} formulas, none of the time t; the {len(drifts)} drifts ({', '.join(dict.fromkeys(rates))}) are "
        "rates, whose angle grows as α̇·t"
    )


def _linear_overstates() -> str:
    row = confirm_4_10().checks[0]
    over = abs(row.formula) / abs(row.model) - 1
    check(0 < over < 0.01, f"(4.16) overstates the exact error by {over:.3g}")
    return f"(4.16) {row.formula:.4f}°, exact {row.model:.4f}°: {over * 100:.2f} % more"


def _moon_ship_speed() -> str:
    moon = get_planet("moon")
    surface = (moon.radius * planet_angular_rate(moon)).to("m/s").magnitude * math.cos(math.radians(60.0))
    V = 60 / 3.6
    check(V > surface, f"the ship's {V:.3g} m/s should exceed the Moon's surface speed {surface:.3g} m/s")
    return f"60 км/год = {V:.3g} m/s against the Moon's Rω cos φ = {surface:.3g} m/s at 60°"


def _moon_error_near_90() -> str:
    c = confirm_4_15()
    error = abs(c.checks[1].model)
    check(80 < error < 90, f"the exact error on the Moon is {error:.3g}°")
    ratio, found = c.checks[0].model, c.checks[0].formula
    check(ratio < found / 3, f"the exact errors' ratio {ratio:.3g} is not much below {found:.3g}")
    return f"exact error on the Moon {error:.2f}°; ratio of the exact errors {ratio:.3g} against {found:.4g}"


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


# --- the rate gyro under vibration (4.13), the elastic unbalance (4.9, 4.12) --------------------------------------
def _rate_gyro_reading(H: float, c: float, u1: float, u2: float) -> float:
    """The quasi-static rate gyro's reading cβ = −H(u₁ cos β + u₂ sin β), solved for β, as the rate −cβ/H."""
    beta = brentq(lambda b: c * b + H * (u1 * math.cos(b) + u2 * math.sin(b)), -1.0, 1.0, xtol=1e-15)
    return -c * beta / H


def _vibration_quarter() -> str:
    """Vibration u_m sin νt about an axis at 45°: the reading's mean error, averaged over a period, is −Hu_m²/(4c)."""
    H, c, um = 0.1, 50.0, 0.03
    phases = np.linspace(0.0, 2 * math.pi, 2001)[:-1]
    errors = [
        _rate_gyro_reading(H, c, u, u) - u for u in um * np.sin(phases) / math.sqrt(2)
    ]  # u₁ = u₂: the axis at 45°
    mean = float(np.mean(errors))
    quarter = -H * um**2 / (4 * c)
    check(abs(mean / quarter - 1) < 1e-3, f"the mean error {mean:.5g} is not −Hu_m²/(4c) = {quarter:.5g}")
    return f"mean quasi-static error {mean:.6g} rad/s = {mean / quarter:.5f} × (−Hu_m²/(4c)); (2c) would be twice it"


def _product_at_45(components=(sp.cos, sp.sin)) -> str:
    """n_Xm n_Zm = n_m² cos θ sin θ for a vibration at θ to X is largest at 45°.  (``components`` plants others.)"""
    theta, n = sp.symbols("theta n_m", positive=True)
    product = (n * components[0](theta)) * (n * components[1](theta))
    extrema = sp.solve(sp.diff(product, theta), theta)
    check(sp.pi / 4 in extrema, f"the product n_Xm·n_Zm should peak at 45°, stationary at {extrema}")
    check(sp.simplify(product.subs(theta, sp.pi / 4) - n**2 / 2) == 0, "at 45° n_Xm n_Zm should be n_m²/2")
    check(sp.diff(product, theta, 2).subs(theta, sp.pi / 4) < 0, "45° should be a maximum")
    return "d/dθ (n_m cos θ · n_m sin θ) = 0 at θ = π/4, a maximum n_m²/2"


def _static_elastic_unbalance(deflection_z=None) -> str:
    """The weight's moment on a rotor displaced by its own weight through the suspension's compliances: the elastic
    deflections x = mg_X/c_X, z = mg_Z/c_Z give M = m(g_Z x − g_X z) = (mg)² sin θ cos θ (1/c_X − 1/c_Z).
    (``deflection_z`` plants another z(m, g_Z, c_Z).)"""
    m, g, c_X, c_Z = sp.symbols("m g c_X c_Z", positive=True)
    theta = sp.Symbol("theta", real=True)
    g_X, g_Z = g * sp.sin(theta), g * sp.cos(theta)
    z = m * g_Z / c_Z if deflection_z is None else deflection_z(m, g_Z, c_Z)
    moment = m * (g_Z * (m * g_X / c_X) - g_X * z)
    check(sp.simplify(moment - (m * g) ** 2 * sp.sin(theta) * sp.cos(theta) * (1 / c_X - 1 / c_Z)) == 0, "the moment")
    vanishes = [moment.subs(theta, 0), moment.subs(theta, sp.pi / 2), moment.subs(c_Z, c_X)]
    check(all(sp.simplify(v) == 0 for v in vanishes), "the moment should vanish along an axis or for equal stiffnesses")
    return "M = (mg)² sin θ cos θ (1/c_X − 1/c_Z): zero for gravity along X or Z, or for c_X = c_Z"


def _formula_lacks(formula, names: tuple, what: str) -> str:
    present = sorted(s.name for s in formula.parameters if s.name in names)
    check(not present, f"({formula.number}) contains {present}: {what}")
    used = ", ".join(s.name for s in formula.parameters)
    return f"({formula.number}) depends on {used} only: {what}"


def _overload_no_planet() -> str:
    return _formula_lacks(sensing.elastic_drift_overload, ("g_pl", "R_pl", "omega_pl"), "no datum of the planet")


def _east_no_rotation() -> str:
    return _formula_lacks(sensing.gyropendulum_east_error, ("omega_pl",), "no rotation of the planet")


def _south_no_north_speed() -> str:
    return _formula_lacks(sensing.gyropendulum_south_error, ("V_N",), "no north speed")


# --- the thin rims (4.19*), the Schuler period ------------------------------------------------------------------------
def _rim_frequency() -> str:
    row = confirm_4_19().checks[0]
    check(1 < row.model < 1.05, f"the narrower rim's λ changes × {row.model:.5g}")
    return f"λ after / before = {row.model:.5f} (full model)"


def _shell_factor(outside: bool = True) -> sp.Expr:
    """∫ sin θ dθ / |R_o − r| over a thin shell of radius r seen from R_o: 2/R_o outside the shell (sympy)."""
    r, Ro, d, th = sp.symbols("r R_o d theta", positive=True)
    shell = sp.integrate(sp.sin(th) / sp.sqrt(Ro**2 + r**2 - 2 * Ro * r * sp.cos(th)), (th, 0, sp.pi))
    shell = shell.subs(Ro, r + d if outside else r - d)
    roots = {p: sp.sqrt(sp.factor(p.base)) for p in shell.atoms(sp.Pow) if p.exp == sp.Rational(1, 2)}
    return sp.simplify(sp.simplify(shell.xreplace(roots)).subs(d, Ro - r if outside else r - Ro)), (r, Ro)


def _schuler_density_only(outside: bool = True) -> str:
    """A spherically symmetric planet: the potential of its shells, integrated over the sphere, gives at the surface
    g/R = (4/3)πγρ̄ for any density profile — a uniform one and one falling to zero at the surface, of one mean
    density, give one Schuler frequency.  (``outside`` = False plants the shell's potential seen from inside.)"""
    R, gamma, rho0 = sp.symbols("R gamma rho_0", positive=True)
    shell, (r, Ro) = _shell_factor(outside)
    values = []
    for profile in (rho0, 4 * rho0 * (1 - r / R)):  # one mean density ρ₀
        potential = -gamma * sp.integrate(2 * sp.pi * profile * r**2 * shell, (r, 0, R))
        g = sp.diff(potential, Ro).subs(Ro, R)
        mean = sp.integrate(4 * sp.pi * r**2 * profile, (r, 0, R)) / (sp.Rational(4, 3) * sp.pi * R**3)
        values.append(sp.simplify(g / R))
        check(sp.simplify(mean - rho0) == 0, f"the profile {profile} should have the mean density ρ₀")
    check(
        all(sp.simplify(v - sp.Rational(4, 3) * sp.pi * gamma * rho0) == 0 for v in values),
        f"g/R = {values}, not (4/3)πγρ̄ for every profile",
    )
    return "g/R = (4/3)πγρ̄ from the shells' potential, for ρ = ρ₀ and for ρ = 4ρ₀(1 − r/R): only ρ̄ enters"


# --- more of the chapter's sentences ------------------------------------------------------------------------------
def _gyropendulum_trace(delta_2_dot: float) -> tuple:
    """The gyropendulum of the chapter's animation (600 rpm, released tilted by 0,1 rad) over one slow period, with an
    initial rate ``delta_2_dot`` (rad/s) of the axis across the tilt: the apex speed's smallest and largest values."""
    model = gyropendulum().bind(J=5e-4, J_e=4e-4, m=0.5, l=0.02, g=9.8062)
    spin = 600 * math.pi / 30
    slow = linear_modes(model, model.initial_state(varphi_dot=spin))[0][0]
    run = simulate(
        model,
        model.initial_state(delta_1=0.1, delta_2_dot=delta_2_dot, varphi_dot=spin),
        (0.0, 2 * math.pi / slow),
        n_points=4001,
    )
    speed = np.hypot(run["delta_1_dot"], run["delta_2_dot"] * np.cos(run["delta_1"]))[200:]  # after the start itself
    return float(speed.min()), float(speed.max()), slow


def _cusps_from_rest() -> str:
    """Released at rest the apex stops at every cusp; given a start across the tilt (the slow precession's own rate)
    it never stops: the cusps come from the start at rest."""
    rest_min, rest_max, slow = _gyropendulum_trace(0.0)
    moving_min, moving_max, _ = _gyropendulum_trace(0.1 * slow)
    check(
        rest_min < 0.01 * rest_max, f"released at rest the apex's slowest is {rest_min / rest_max:.3g} of its fastest"
    )
    check(moving_min > 0.05 * moving_max, f"started moving the apex still stops: {moving_min / moving_max:.3g}")
    return (
        f"slowest/fastest apex speed {rest_min / rest_max:.1e} released at rest, "
        f"{moving_min / moving_max:.2f} started at the slow precession's rate"
    )


def _displacement_not_along_force(isotropic: bool = False) -> str:
    """A load F at θ to X on a suspension of stiffnesses c_X ≠ c_Z moves the centre of mass by (F_X/c_X, F_Z/c_Z): not
    along F unless c_X = c_Z or the load is along an axis.  (``isotropic`` plants one stiffness c_X for both.)"""
    F, c_X, c_Z = sp.symbols("F c_X c_Z", positive=True)
    theta = sp.Symbol("theta", real=True)
    load = (F * sp.cos(theta), F * sp.sin(theta))
    shift = (load[0] / c_X, load[1] / (c_X if isotropic else c_Z))
    cross = sp.factor(sp.simplify(load[0] * shift[1] - load[1] * shift[0]))
    expected = F**2 * sp.sin(theta) * sp.cos(theta) * (c_X - c_Z) / (c_X * c_Z)
    check(sp.simplify(cross - expected) == 0, f"load × displacement = {cross}")
    return f"load × displacement = {cross}: zero only for c_X = c_Z or θ = 0, π/2"


def _each_component_doubles(formula=None) -> str:
    """(4.12) with each component of amplitude n_m against the vibration n_m at 45° (components n_m/√2): twice.
    (``formula`` plants another drift law.)"""
    f = sensing.elastic_drift_overload if formula is None else formula
    names = {s.name: s for s in f.parameters}
    n = sp.Symbol("n_m", positive=True)
    ratio = sp.simplify(
        f.expr.subs({names["n_Xm"]: n, names["n_Zm"]: n})
        / f.expr.subs({names["n_Xm"]: n / sp.sqrt(2), names["n_Zm"]: n / sp.sqrt(2)})
    )
    check(ratio == 2, f"the drift with each component n_m is {ratio} times the 45° one")
    return f"(4.12): n_Xm = n_Zm = n_m against n_m/√2 each: × {ratio}"


def _north_error(latitude_deg: float) -> float:
    """The compass's exact equilibrium azimuth error (rad) at 60 km/h on a north course, latitude ``latitude_deg``."""
    omega = 7.292e-5
    model = pendulous_gyrocompass().bind(
        H=3.0, m=0.5, g_pl=9.8062, l=0.02, omega_pl=omega, R_pl=6.378e6, varphi=math.radians(latitude_deg), V_N=60 / 3.6
    )
    return abs(float(equilibrium(model, np.zeros(2), rate_scale=omega)[0]))


def _error_grows_with_latitude() -> str:
    errors = [math.degrees(_north_error(phi)) for phi in (0.0, 30.0, 60.0, 80.0)]
    check(all(a < b for a, b in zip(errors, errors[1:])), f"the error {errors}° does not grow with the latitude")
    check(errors[-1] > 5 * errors[0], f"from 0° to 80° the error grows only {errors[-1] / errors[0]:.3g} times")
    return "exact error at 0°, 30°, 60°, 80°: " + ", ".join(f"{e:.3f}°" for e in errors)


@lru_cache(maxsize=None)
def _rims() -> tuple:
    """4.19*'s two thin rims after the same impulse (the full model, 4 nutation periods): their runs and H."""
    r, b, mass = RIM_RADIUS, RIM_WIDTH, RIM_MASS
    spin = RIM_RPM * math.pi / 30
    out = []
    for width, m in ((b, mass), (b / 2, mass / 2)):
        J, J_e = m * r * r, m * r * r / 2 + m * width**2 / 12
        run = impulse_nutation(J, J_e, spin, RIM_IMPULSE, periods=4, samples_per_period=128)
        e = np.vstack([run["run"]["e_xi"], run["run"]["e_eta"], run["run"]["e_zeta"]])
        centre = e.mean(axis=1)
        out.append({**run, "shift": math.atan2(math.hypot(centre[0], centre[1]), centre[2])})
    return tuple(out)


def _rim_doubles() -> str:
    """Half as wide, half the H: the nutation's amplitude and the mean axis's shift both double (full model)."""
    wide, narrow = _rims()
    amplitude, shift = narrow["theta_m"] / wide["theta_m"], narrow["shift"] / wide["shift"]
    theta = RIM_IMPULSE / narrow["H"]
    check(abs(amplitude / 2 - 1) < theta**2 and abs(shift / 2 - 1) < theta**2, f"× {amplitude:.5g}, × {shift:.5g}")
    return f"amplitude × {amplitude:.5f}, mean shift × {shift:.5f} (S/H = {theta:.3g} after)"


def _rim_second_order() -> str:
    """The rims' λ and ϑₘ are off (4.1) and S/H by a relative amount of order (S/H)², not S/H."""
    out = []
    for r in _rims():
        theta = RIM_IMPULSE / r["H"]
        scaled = (r["lambda_error"] / theta**2, r["theta_m_error"] / theta**2)
        check(all(abs(x) < 1 for x in scaled), f"S/H = {theta:.3g}: errors / (S/H)² = {scaled}")
        out.append(f"S/H = {theta:.2g}: {scaled[0]:.3f}, {scaled[1]:.3f}")
    return "errors of λ and ϑₘ in units of (S/H)² — " + "; ".join(out)


def _reference_not_schuler() -> str:
    """The reference instrument's compass period on the Earth (the model's) against Schuler's 2π√(R/g)."""
    earth = get_planet("earth")
    schuler = 2 * math.pi * math.sqrt(earth.radius.to("m").magnitude / earth.gravity.to("m/s^2").magnitude)
    period = confirm_4_7().check("період на Землі").model
    check(
        abs(period / schuler - 1) > 0.1,
        f"the reference compass's {period / 60:.3g} min is Schuler's {schuler / 60:.3g}",
    )
    return f"reference compass {period / 60:.1f} min, Schuler {schuler / 60:.1f} min"


def _answers_4_1() -> list:
    """Task 4.1's printed answers beside ours: (printed ω₁, our ω₁, printed ω₂, our ω₂) a variant, rad/s."""
    task = get_task("4.1")
    printed = task.printed_answers()
    out = []
    for variant in task.variants:
        ours = task.solve(variant).results
        out.append(
            (
                printed[variant]["omega_1"][0],
                ours["omega_1"].to("rad/s").magnitude,
                printed[variant]["omega_2"][0],
                ours["omega_2"].to("rad/s").magnitude,
            )
        )
    return out


def _pi_missing() -> str:
    """Every printed cell of 4.1 is ours with Ω = n/30: ω₁ π times larger, ω₂ π times smaller; none is ours."""
    rows = _answers_4_1()
    explained = all(p1.agrees(w1 * math.pi) and p2.agrees(w2 / math.pi) for p1, w1, p2, w2 in rows)
    ours = sum(p1.agrees(w1) + p2.agrees(w2) for p1, w1, p2, w2 in rows)
    check(explained, "a printed cell of 4.1 is not our value with π dropped")
    check(ours == 0, f"{ours} printed cells of 4.1 agree with our values")
    return f"all {2 * len(rows)} printed cells round from ω₁·π and ω₂/π; none from our ω₁, ω₂"


CLAIMS = tuple(
    Claim(claim_id, "chapter4", words, check)
    for claim_id, words, check in (
        ("4-frequency-gap", "ротора їх розділяє величезний проміжок", _frequency_gap),
        (
            "4-frequency-limits",
            "наближення (4.2) і (4.3) — це границі його коренів для великого $H$",
            _frequency_limits,
        ),
        (
            "4-frequency-product",
            "Добуток частот $\\omega_1\\omega_2 = mgl/J'_e$ точний за будь-якої швидкості ротора",
            _frequency_product,
        ),
        ("4-top-stability", "коливання стійкі лише за умови $H^2 > 4J'_e mgl$", _top_stability),
        ("4-printed-J2", "надрукована формула дає від’ємне $A$ і уявну частоту", _printed_J2_imaginary),
        (
            "4-corrected-J2",
            "частота нутації повних рівнянь збігається з (4.4), якщо $J_2 = J_{1X} + J_e - J_{1Z}$",
            _corrected_J2,
        ),
        ("4-magnus-a-squared", "пропорційна квадрату амплітуди $a$ нутаційних коливань", _drift_a_squared),
        ("4-magnus-second-order", "ні лінеаризовані рівняння (це ефект другого порядку)", _drift_second_order),
        (
            "4-compass-condition",
            "наближення (4.8) справедливе, коли $mgl/H \\gg \\omega_{pl}\\cos\\varphi$",
            _compass_condition,
        ),
        ("4-variants-fast", "бо $H^2$ набагато більше за $4J'_e mgl$", _variants_fast),
        ("4-formulas-cross", "за ними повільна частота стала б більшою за швидку", _formulas_cross),
        ("4-roots-order", "відрізняються від них на величину порядку $J'_e mgl/H^2$", _frequency_limits),
        ("4-ratio-two-over", "відношення стає $2/(1 + s^2)$", _ratio_two_over),
        ("4-spin-halved", "зменшення $\\Omega$ удвічі подвоює повільну частоту і вдвічі зменшує швидку", _spin_halved),
        (
            "4-product-difference",
            "добуток частот зберігається, а різниця $\\omega_2 - \\omega_1 = H/J'_e$ зменшується вдвічі",
            _product_and_difference,
        ),
        ("4-small-parameter", "$J'_e mgl/H^2$ (порядку $10^{-4}$)", _small_parameter),
        (
            "4-compass-periods",
            "гірокомпаса на Місяці й на Землі модель дає трохи більшим, ніж формула (4.8)",
            _compass_periods,
        ),
        ("4-vibration-quarter", "виведення дає в знаменнику 4, а не 2", _vibration_quarter),
        (
            "4-only-drift-angle-grows",
            "з часом накопичується лише кут, на який через дрейф відходить вісь",
            _only_the_drift_angle_grows,
        ),
        ("4-constant-friction", "похибка зростає в $g_\\text{pl}/g'_\\text{pl}$ разів", _friction_cases),
        ("4-coulomb-friction", "обидва моменти зменшуються однаково і похибка не змінюється", _friction_cases),
        ("4-product-at-45", "цей добуток найбільший, коли вібрація напрямлена під 45° до обох осей", _product_at_45),
        (
            "4-overload-no-planet",
            "за практикумом, перевантаження в (4.12) відлічують у земних $g$",
            _overload_no_planet,
        ),
        (
            "4-static-elastic-unbalance",
            "якщо сила тяжіння напрямлена під кутом до обох осей жорсткості $X$ і $Z$, а жорсткості за ними різні",
            _static_elastic_unbalance,
        ),
        (
            "4-velocity-error-course",
            "Точна рівновага компаса найбільшу похибку дає на курсі, відхиленому від меридіана на захід",
            _velocity_error_course,
        ),
        (
            "4-east-no-rotation",
            "за практикумом, обертання планети до відхилення на схід (4.19) не входить",
            _east_no_rotation,
        ),
        (
            "4-south-no-north-speed",
            "за практикумом, відхилення на південь (4.20) від руху на північ не залежить",
            _south_no_north_speed,
        ),
        (
            "4-moon-error",
            "за точним законом вона наближається до 90°, а відношення похибок набагато менше за знайдене",
            _moon_error_near_90,
        ),
        (
            "4-step-drift",
            "дрейф дорівнює $L/H$, а нутація, яку розгойдує раптово прикладений момент, мізерна",
            _step_drift,
        ),
        ("4-linear-overstates", "лінійна формула трохи завищує похибку", _linear_overstates),
        ("4-moon-ship-speed", "На Місяці ж швидкість судна більша за швидкість точки поверхні", _moon_ship_speed),
        ("4-rim-frequency", "(трохи зростає, бо частка $b^2/12$ в $J_e$ зменшується)", _rim_frequency),
        ("4-impact-shift", "удар навколо однієї осі зсуває середнє положення навколо *іншої* на $S/H$", _impact_shift),
        (
            "4-impact-amplitudes",
            "дорівнює $S/H$, помноженому на $\\sqrt{J_3/A}$ для удару навколо зовнішньої осі або на $\\sqrt{A/J_3}$",
            _impact_amplitudes,
        ),
        ("4-inner-stronger", "удар навколо внутрішньої осі розгойдує вісь сильніше", _inner_stronger),
        ("4-magnus-cubic", "Швидкість цього дрейфу пропорційна $S^3$", _drift_cubic),
        ("4-inner-no-drift", "середній кут $\\beta$ лишається нульовим, і дрейфу немає зовсім", _inner_no_drift),
        ("4-schuler-density", "Період Шулера залежить лише від середньої густини планети", _schuler_density_only),
        ("4-cusps-from-rest", "Вістря з’являються тому, що в початковий момент вісь стояла нерухомо", _cusps_from_rest),
        (
            "4-displacement-not-along-force",
            "центр мас зміщується не вздовж сили інерції",
            _displacement_not_along_force,
        ),
        ("4-each-component-doubles", "дрейф удвічі більший", _each_component_doubles),
        ("4-error-grows-with-latitude", "Похибка швидко зростає з широтою", _error_grows_with_latitude),
        (
            "4-rim-doubles",
            "вдвічі більші і амплітуда нутаційних коливань, і зсув середнього положення осі $S/H$",
            _rim_doubles,
        ),
        (
            "4-rim-second-order",
            "від наближених формул повна модель відходить лише в другому порядку",
            _rim_second_order,
        ),
        ("4-reference-not-schuler", "Еталонний прилад цієї умови не задовольняє", _reference_not_schuler),
        (
            "4-pi-missing",
            "Тоді $\\omega_1 \\propto 1/\\Omega$ виходить у $\\pi$ разів більшою, а $\\omega_2 \\propto \\Omega$ — у "
            "$\\pi$ разів меншою",
            _pi_missing,
        ),
    )
)
