"""The formulas of chapter 1 (practicum, sections 1.2–1.3): a planet's own rotation and low orbit, its orbital
motion, rolling bodies.

Each is a :class:`~gyrolab.core.formula.Formula`, so the notebook typesets exactly what is computed.  Where the
practicum's text prints a formula that is wrong, the printed one is kept too (``BOOK_*``), so that the errata page
can show by computation why it is wrong (:mod:`.errata`).  :data:`FORMULAS` lists them all.

Examples
--------
>>> from gyrolab.core.units import Q_
>>> low_orbit_period.evaluate(R=Q_(6378, "km"), g=Q_(9.8062, "m/s^2")).to("min")
<Quantity(84.45..., 'minute')>
>>> low_orbit_period_from_density.evaluate(rho=Q_(5515, "kg/m^3"), gamma=Q_(6.6738e-11, "m^3/(kg*s^2)")).to("min")
<Quantity(84.33..., 'minute')>
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.formula import Formula

__all__ = ["FORMULAS", "low_orbit_period", "low_orbit_period_from_density"]

L, g, M, R, k, J, omega, T_rot, rho, gamma = sp.symbols("L g M R k J omega T_rot rho gamma")
T_c, R_o, J_o, omega_o, T_orbit = sp.symbols("T_c R_o J_o omega_o T_orbit")
m, V, n, kappa, J_C, m_total = sp.symbols("m V n kappa J_C m_bc")

#: The practicum's assumption for task 1.1: the planet's radius of gyration is 4/7 of its radius.
RADIUS_OF_GYRATION_FRACTION = sp.Rational(4, 7)


# --- 1.3.1 – 1.3.4: a planet's own rotation and its low orbit ---------------------------------
def _positive(*names: str) -> tuple:
    """The domain ``((name, "positive"), ...)``: masses, lengths, moments of inertia, periods, g, γ, ρ."""
    return tuple((name, "positive") for name in names)


pendulum_period = Formula(
    "T_m",
    2 * sp.pi * sp.sqrt(L / g),
    "s",
    description_uk="період математичного маятника",
    section="1.3.1",
    domain=_positive("L", "g"),
)
planet_moment_of_inertia = Formula(
    "J",
    M * (k * R) ** 2,
    "kg*m^2",
    description_uk=r"момент інерції планети $J = M r_{\text{in}}^2$ з радіусом інерції $r_{\text{in}} = kR$",
    section="1.3.2",
    domain=_positive("M", "k", "R"),
)
spin_rate = Formula(
    "omega",
    2 * sp.pi / T_rot,
    "rad/s",
    description_uk="кутова швидкість власного обертання",
    section="1.3.3",
    domain=_positive("T_rot"),
)
spin_angular_momentum = Formula(
    "H", J * omega, "kg*m^2/s", description_uk="власний кінетичний момент", section="1.3.3", domain=_positive("J")
)
spin_kinetic_energy = Formula(
    "T",
    J * omega**2 / 2,
    "J",
    description_uk="кінетична енергія власного обертання",
    section="1.3.3",
    domain=_positive("J"),
)
low_orbit_period = Formula(
    "T_c",
    2 * sp.pi * sp.sqrt(R / g),
    "s",
    description_uk="період обертання низького супутника",
    section="1.3.4",
    domain=_positive("R", "g"),
)
low_orbit_period_from_density = Formula(
    "T_rho",
    sp.sqrt(3 * sp.pi / (gamma * rho)),
    "s",
    description_uk="той самий період, для перевірки — лише через середню густину",
    section="1.3.4",
    note="виправлено",
    domain=_positive("gamma", "rho"),
)
equivalent_pendulum_length = Formula(
    "L_c",
    g * (T_c / (2 * sp.pi)) ** 2,
    "m",
    description_uk=r"довжина маятника з періодом $T_c$",
    section="1.2",
    task="1.1 е)",
    domain=_positive("g", "T_c"),
)

# --- 1.3.5 – 1.3.6: orbital motion ----------------------------------------------------------------
orbital_moment_of_inertia = Formula(
    "J_o",
    M * R_o**2,
    "kg*m^2",
    description_uk="орбітальний момент інерції",
    section="1.3.6",
    domain=_positive("M", "R_o"),
)
orbital_rate = Formula(
    "omega_o",
    2 * sp.pi / T_orbit,
    "rad/s",
    description_uk="орбітальна кутова швидкість",
    section="1.3.5",
    domain=_positive("T_orbit"),
)
orbital_angular_momentum = Formula(
    "H_o",
    J_o * omega_o,
    "kg*m^2/s",
    description_uk="орбітальний кінетичний момент",
    section="1.3.5",
    domain=_positive("J_o"),
)
orbital_kinetic_energy = Formula(
    "T_o",
    J_o * omega_o**2 / 2,
    "J",
    description_uk="кінетична енергія орбітального руху",
    section="1.3.5",
    domain=_positive("J_o"),
)

# --- formulas as the practicum's text prints them, where they are wrong (see the errata) --------
#: 1.3.5 prints T_o = ½ M ω_o², which is not an energy (kg/s²): see erratum T-1.3.5.
BOOK_orbital_kinetic_energy = Formula(
    "T_o", M * omega_o**2 / 2, "J", section="1.3.5", note="як надруковано", domain=_positive("M")
)
#: 1.3.4 prints T_c = π√(3/γ)/√ρ, which is √π times too large: see erratum T-1.3.4.
BOOK_low_orbit_period_from_density = Formula(
    "T_c",
    sp.pi * sp.sqrt(3 / gamma) / sp.sqrt(rho),
    "s",
    section="1.3.4",
    note="як надруковано",
    domain=_positive("gamma", "rho"),
)

# --- 1.3.7: rolling bodies --------------------------------------------------------------------------
#: Moment of inertia about the centre as a fraction κ of m R², and the number of rolling parts.
ROLLING_BODIES = {
    "solid_ball": {"kappa": sp.Rational(2, 5), "count": 1, "label_uk": "суцільна куля"},
    "hollow_ball": {"kappa": sp.Rational(2, 3), "count": 1, "label_uk": "порожня куля (тонка сфера)"},
    "bicycle": {"kappa": sp.Integer(1), "count": 2, "label_uk": "велосипед (два колеса, маса в ободах)"},
}
rolling_rate = Formula(
    "omega",
    V / R,
    "rad/s",
    description_uk="кутова швидкість кочення без ковзання",
    section="1.3.7",
    domain=_positive("R"),
)
central_moment_of_inertia = Formula(
    "J_C",
    kappa * m * R**2,
    "kg*m^2",
    description_uk="момент інерції відносно центра",
    section="1.3.7",
    domain=_positive("kappa", "m", "R"),
)
rolling_angular_momentum = Formula(
    "K_C",
    n * J_C * omega,
    "kg*m^2/s",
    "1.4",
    "кінетичний момент відносно центра мас",
    _positive("n", "J_C"),
    section="1.3.7",
)
translational_energy = Formula(
    "T_1", m_total * V**2 / 2, "J", "1.10", "енергія поступального руху", _positive(m_total.name), section="1.3.7"
)
rotational_energy = Formula(
    "T_2", n * J_C * omega**2 / 2, "J", "1.10", "енергія обертального руху", _positive("n", "J_C"), section="1.3.7"
)
T_1, T_2 = sp.symbols("T_1 T_2")
rolling_total_energy = Formula(
    "T",
    T_1 + T_2,
    "J",
    "1.10",
    "повна кінетична енергія",
    (("T_1", "nonnegative"), ("T_2", "nonnegative")),
    section="1.3.7",
)

#: Every formula of the chapter, in the book's order (the printed forms beside the corrected ones).
FORMULAS = (
    pendulum_period,
    planet_moment_of_inertia,
    spin_rate,
    spin_angular_momentum,
    spin_kinetic_energy,
    low_orbit_period,
    low_orbit_period_from_density,
    BOOK_low_orbit_period_from_density,
    equivalent_pendulum_length,
    orbital_rate,
    orbital_angular_momentum,
    orbital_kinetic_energy,
    BOOK_orbital_kinetic_energy,
    orbital_moment_of_inertia,
    rolling_rate,
    central_moment_of_inertia,
    rolling_angular_momentum,
    translational_energy,
    rotational_energy,
    rolling_total_energy,
)
