"""Text errata of chapter 1, each proved by computation (``data/errata_text.csv``; :data:`PROOFS`).

* T-1.1.3 — the text after (1.10) says Σ m v² equals half of v_O·Q + ω·K_O: it equals the whole;
* T-1.3.2 — a homogeneous ball's radius of gyration is √(2/5) of its radius, not the 4/7 task 1.1 assumes;
* T-1.3.4 — the printed π√(3/γ)/√ρ is √π times the period √(3π/(γρ)) of a low satellite;
* T-1.3.4-gamma — the practicum prints two values of γ;
* T-1.3.5 — the printed ½Mωₒ² is not an energy.

Examples
--------
>>> print(PROOFS["T-1.3.4"]())
Земля: √(3π/(γρ)) = 84,3\u00a0хв, надрукована формула дає 149,5\u00a0хв; відношення √π
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.formula import FormulaDimensionError
from gyrolab.core.invariants import InvariantError, check
from gyrolab.core.notation.expressions import expression_text
from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.symbols import symbol
from gyrolab.course.chapter1.formulas import (
    RADIUS_OF_GYRATION_FRACTION,
    BOOK_low_orbit_period_from_density,
    BOOK_orbital_kinetic_energy,
    gamma,
    low_orbit_period_from_density,
    orbital_rate,
    rho,
)
from gyrolab.course.planets import get_planet, gravitational_constant
from gyrolab.mechanics.points import PointMasses, angular_momentum_about_pole, kinetic_energy, momentum

__all__ = ["PROOFS"]


@disk_cached
def _check_double_kinetic_energy() -> str:
    rng = np.random.default_rng(11)
    body = PointMasses(rng.uniform(0.5, 2.0, 5), rng.normal(size=(5, 3)))
    v_o, w = rng.normal(size=3), rng.normal(size=3)
    direct = 0.5 * float(np.sum(body.masses * np.sum(body.point_velocities(v_o, w) ** 2, axis=1)))
    Q = momentum(body.mass, v_o, w, body.center_of_mass)
    K = angular_momentum_about_pole(body.mass, body.center_of_mass, v_o, body.inertia_matrix(), w)
    s = float(v_o @ Q + w @ K)
    check(
        np.isclose(2 * direct, s) and not np.isclose(2 * direct, s / 2),
        "Σ m v² should equal v_O·Q + ω·K_O, not half of it",
    )
    check(np.isclose(direct, kinetic_energy(v_o, Q, w, K)), "(1.10) should give ½ Σ m v²")
    return (
        f"Σ m v² = {reader_text(2 * direct, '.6f')}, vO·Q + ω·KO = {reader_text(s, '.6f')}, "
        f"половина суми = {reader_text(s / 2, '.6f')}"
    )


@disk_cached
def _check_homogeneous_ball_gyration() -> str:
    r, th, R_, rho_ = sp.symbols("r theta R rho", positive=True)
    # spherical coordinates, the integrand separates: ∫ρ(x²+y²)dV = ρ·∫r⁴dr·∫sin³θ dθ·2π
    J_axis = rho_ * sp.integrate(r**4, (r, 0, R_)) * sp.integrate(sp.sin(th) ** 3, (th, 0, sp.pi)) * 2 * sp.pi
    mass = rho_ * sp.integrate(r**2, (r, 0, R_)) * sp.integrate(sp.sin(th), (th, 0, sp.pi)) * 2 * sp.pi
    k_axis = sp.sqrt(sp.simplify(J_axis / (mass * R_**2)))
    check(
        k_axis == sp.sqrt(sp.Rational(2, 5)) and k_axis != RADIUS_OF_GYRATION_FRACTION,
        f"a homogeneous ball's r_in/R should be √(2/5), not 4/7; got {k_axis}",
    )
    return (
        f"{symbol('r_in').text}/R = {expression_text(k_axis)} ≈ {reader_text(float(k_axis), '.4f')}, а не 4/7 ≈ "
        f"{reader_text(4 / 7, '.4f')}"
    )


@disk_cached
def _check_density_period() -> str:
    Rs, gs, Ms, rhos, gams = sp.symbols("R g M rho gamma", positive=True)
    t_rg = 2 * sp.pi * sp.sqrt(Rs / gs)
    derived = sp.simplify(t_rg.subs(gs, gams * Ms / Rs**2).subs(Ms, rhos * sp.Rational(4, 3) * sp.pi * Rs**3))
    correct = low_orbit_period_from_density.expr.subs({rho: rhos, gamma: gams})
    book = BOOK_low_orbit_period_from_density.expr.subs({rho: rhos, gamma: gams})
    check(sp.simplify(derived - correct) == 0, "2π√(R/g) with g = γM/R² should be √(3π/(γρ))")
    check(sp.simplify(book / correct - sp.sqrt(sp.pi)) == 0, "the printed π√(3/γ)/√ρ should be √π times too large")
    earth = get_planet("earth")
    G = gravitational_constant()
    ours = low_orbit_period_from_density.evaluate(rho=earth.mean_density, gamma=G).to("min")
    printed = BOOK_low_orbit_period_from_density.evaluate(rho=earth.mean_density, gamma=G).to("min")
    ours_uk, printed_uk = (reader_text(v, ".1f") for v in (ours.magnitude, printed.magnitude))
    return f"Земля: √(3π/(γρ)) = {ours_uk}\u00a0хв, надрукована формула дає {printed_uk}\u00a0хв; відношення √π"


@disk_cached
def _check_two_gammas() -> str:
    a, b = gravitational_constant("practicum_text"), gravitational_constant("practicum_appendix")
    rel = float(abs(b - a) / b)
    check(a != b and rel < 2e-4, f"the two printed γ should differ, by less than 0.02 %; got {a} and {b}")
    percent, effect = (reader_text(v, f".{d}f") for v, d in ((100 * rel, 3), (50 * rel, 4)))
    return f"відносна різниця двох γ — {percent}\u00a0%, вплив на {symbol('T_c').text} — {effect}\u00a0%"


@disk_cached
def _check_orbital_energy_dimension() -> str:
    earth = get_planet("earth")
    w = orbital_rate.evaluate(T_orbit=earth.orbital_period)
    try:
        BOOK_orbital_kinetic_energy.evaluate(M=earth.mass, omega_o=w)
    except FormulaDimensionError as exc:
        return f"система одиниць відкидає надруковану формулу: ½Mωₒ² {exc.message_uk}"
    raise InvariantError("½Mω² passed the dimension check as an energy")


#: The text errata of chapter 1 and the functions that prove them (each returns its evidence as one line).
PROOFS = {
    "T-1.1.3": _check_double_kinetic_energy,
    "T-1.3.2": _check_homogeneous_ball_gyration,
    "T-1.3.4": _check_density_period,
    "T-1.3.4-gamma": _check_two_gammas,
    "T-1.3.5": _check_orbital_energy_dimension,
}
