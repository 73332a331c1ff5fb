"""Chapter 1: main dynamic quantities — tasks 1.1–1.5 (practicum, sections 1.2–1.3).

The formulas of section 1.3 are :class:`~gyrolab.core.formula.Formula` objects, so
the notebook typesets exactly what is computed.  Where the practicum's text
prints a formula that is wrong, the wrong one is kept too (``BOOK_*``) so that
the errata page can show, by computation, why it is wrong.

Examples
--------
>>> from gyrolab.core.units import Q_
>>> low_orbit_period.evaluate(R=Q_(6378, "km"), g=Q_(9.8062, "m/s^2")).to("min")
<Quantity(84.45..., 'minute')>
>>> low_orbit_period_from_density.evaluate(rho=Q_(5515, "kg/m^3"), gamma=Q_(6.6738e-11, "m^3/(kg*s^2)")).to("min")
<Quantity(84.33..., 'minute')>
"""
from __future__ import annotations

from functools import partial

import numpy as np
import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.derivation import Derivation
from gyrolab.core.formula import Formula, FormulaDimensionError
from gyrolab.core.invariants import InvariantError, check
from gyrolab.core.tables import read_table
from gyrolab.core.task import AnswerTable, Calculation, Quantity, Task
from gyrolab.core.units import Q_, as_quantity
from gyrolab.core.notation.expressions import expression_text
from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.symbols import symbol
from gyrolab.course.planets import PLANET_IDS, get_planet, gravitational_constant, gravitational_constant_digits
from gyrolab.mechanics.points import PointMasses, angular_momentum_about_pole, kinetic_energy, momentum

__all__ = [
    "pendulum_period",
    "planet_moment_of_inertia",
    "spin_rate",
    "spin_angular_momentum",
    "spin_kinetic_energy",
    "low_orbit_period",
    "low_orbit_period_from_density",
    "equivalent_pendulum_length",
    "orbital_moment_of_inertia",
    "orbital_rate",
    "orbital_angular_momentum",
    "orbital_kinetic_energy",
    "BOOK_orbital_kinetic_energy",
    "BOOK_low_orbit_period_from_density",
    "RADIUS_OF_GYRATION_FRACTION",
    "ROLLING_BODIES",
    "solve_rolling",
    "derive_low_orbit_period",
    "derive_momentum",
    "derive_inertia_matrix",
    "derive_kinetic_energy",
    "TASKS",
    "PROOFS",
]

L, g, M, R, k, J, omega, T_rot, rho, gamma = sp.symbols("L g M R k J omega T_rot rho gamma")
T_c, R_o, J_o, omega_o, T_orbit = sp.symbols("T_c R_o J_o omega_o T_orbit")
m, V, n, kappa, J_C, m_total = sp.symbols("m V n kappa J_C m_bc")

#: The practicum's assumption for task 1.1: the planet's radius of gyration is 4/7 of its radius.
RADIUS_OF_GYRATION_FRACTION = sp.Rational(4, 7)

# --- 1.3.1 – 1.3.4: a planet's own rotation and its low orbit ---------------------------------
def _positive(*names: str) -> tuple:
    """The domain ``((name, "positive"), ...)``: masses, lengths, moments of inertia, periods, g, γ, ρ."""
    return tuple((name, "positive") for name in names)


pendulum_period = Formula("T_m", 2 * sp.pi * sp.sqrt(L / g), "s", description_uk="період математичного маятника", section="1.3.1",
                          domain=_positive("L", "g"))
planet_moment_of_inertia = Formula("J", M * (k * R) ** 2, "kg*m^2", description_uk=r"момент інерції планети $J = M r_{\text{in}}^2$ з радіусом інерції $r_{\text{in}} = kR$", section="1.3.2",
                                   domain=_positive("M", "k", "R"))
spin_rate = Formula("omega", 2 * sp.pi / T_rot, "rad/s", description_uk="кутова швидкість власного обертання", section="1.3.3", domain=_positive("T_rot"))
spin_angular_momentum = Formula("H", J * omega, "kg*m^2/s", description_uk="власний кінетичний момент", section="1.3.3", domain=_positive("J"))
spin_kinetic_energy = Formula("T", J * omega**2 / 2, "J", description_uk="кінетична енергія власного обертання", section="1.3.3", domain=_positive("J"))
low_orbit_period = Formula("T_c", 2 * sp.pi * sp.sqrt(R / g), "s", description_uk="період обертання низького супутника", section="1.3.4",
                           domain=_positive("R", "g"))
low_orbit_period_from_density = Formula(
    "T_rho", sp.sqrt(3 * sp.pi / (gamma * rho)), "s", description_uk="той самий період, для перевірки — лише через середню густину",
    section="1.3.4", note="виправлено", domain=_positive("gamma", "rho"),
)
equivalent_pendulum_length = Formula(
    "L_c", g * (T_c / (2 * sp.pi)) ** 2, "m", description_uk=r"довжина маятника з періодом $T_c$", section="1.2", task="1.1 е)",
    domain=_positive("g", "T_c"),
)

# --- 1.3.5 – 1.3.6: orbital motion ----------------------------------------------------------------
orbital_moment_of_inertia = Formula("J_o", M * R_o**2, "kg*m^2", description_uk="орбітальний момент інерції", section="1.3.6",
                                    domain=_positive("M", "R_o"))
orbital_rate = Formula("omega_o", 2 * sp.pi / T_orbit, "rad/s", description_uk="орбітальна кутова швидкість", section="1.3.5", domain=_positive("T_orbit"))
orbital_angular_momentum = Formula("H_o", J_o * omega_o, "kg*m^2/s", description_uk="орбітальний кінетичний момент", section="1.3.5",
                                   domain=_positive("J_o"))
orbital_kinetic_energy = Formula("T_o", J_o * omega_o**2 / 2, "J", description_uk="кінетична енергія орбітального руху", section="1.3.5",
                                 domain=_positive("J_o"))

# --- formulas as the practicum's text prints them, where they are wrong (see the errata) --------
#: 1.3.5 prints T_o = ½ M ω_o², which is not an energy (kg/s²): see erratum T-1.3.5.
BOOK_orbital_kinetic_energy = Formula("T_o", M * omega_o**2 / 2, "J", section="1.3.5", note="як надруковано", domain=_positive("M"))
#: 1.3.4 prints T_c = π√(3/γ)/√ρ, which is √π times too large: see erratum T-1.3.4.
BOOK_low_orbit_period_from_density = Formula(
    "T_c", sp.pi * sp.sqrt(3 / gamma) / sp.sqrt(rho), "s", section="1.3.4", note="як надруковано", domain=_positive("gamma", "rho")
)

# --- 1.3.7: rolling bodies --------------------------------------------------------------------------
#: Moment of inertia about the centre as a fraction κ of m R², and the number of rolling parts.
ROLLING_BODIES = {
    "solid_ball": {"kappa": sp.Rational(2, 5), "count": 1, "label_uk": "суцільна куля"},
    "hollow_ball": {"kappa": sp.Rational(2, 3), "count": 1, "label_uk": "порожня куля (тонка сфера)"},
    "bicycle": {"kappa": sp.Integer(1), "count": 2, "label_uk": "велосипед (два колеса, маса в ободах)"},
}
rolling_rate = Formula("omega", V / R, "rad/s", description_uk="кутова швидкість кочення без ковзання", section="1.3.7", domain=_positive("R"))
central_moment_of_inertia = Formula("J_C", kappa * m * R**2, "kg*m^2", description_uk="момент інерції відносно центра", section="1.3.7",
                                    domain=_positive("kappa", "m", "R"))
rolling_angular_momentum = Formula("K_C", n * J_C * omega, "kg*m^2/s", "1.4", "кінетичний момент відносно центра мас", _positive("n", "J_C"),
                                   section="1.3.7")
translational_energy = Formula("T_1", m_total * V**2 / 2, "J", "1.10", "енергія поступального руху", _positive(m_total.name), section="1.3.7")
rotational_energy = Formula("T_2", n * J_C * omega**2 / 2, "J", "1.10", "енергія обертального руху", _positive("n", "J_C"), section="1.3.7")
T_1, T_2 = sp.symbols("T_1 T_2")
rolling_total_energy = Formula("T", T_1 + T_2, "J", "1.10", "повна кінетична енергія", (("T_1", "nonnegative"), ("T_2", "nonnegative")),
                               section="1.3.7")


def _planet_task_given(calc: Calculation, planet) -> None:
    calc.give("M", "маса планети", planet.mass, "kg", digits=planet.digits("mass"))
    calc.give("R", "радіус поверхні", planet.radius, "km", digits=planet.digits("radius"))
    calc.give("g", "прискорення вільного падіння", planet.gravity, "m/s^2", digits=planet.digits("gravity"))


def solve_planet_spin(variant: str, overrides=None):
    """Task 1.1 for one planet: pendulum, moment of inertia, spin, low orbit, equivalent pendulum."""
    planet = get_planet(variant)
    calc = Calculation(overrides, task_id="1.1")
    calc.give("L", "довжина маятника", Q_(1, "m"), "m")
    _planet_task_given(calc, planet)
    calc.give("k", r"відношення радіуса інерції $r_{\text{in}}$ до радіуса планети за умовою задачі", Q_(float(RADIUS_OF_GYRATION_FRACTION), ""), "",
              domain="positive", exact=str(RADIUS_OF_GYRATION_FRACTION))
    calc.give("T_rot", "період власного обертання (зоряна доба планети)", planet.rotation_period, "s", digits=planet.digits("rotation_period"))
    calc.give("rho", "середня густина", planet.mean_density, "kg/m^3", digits=planet.digits("mean_density"))
    calc.give("gamma", "гравітаційна стала", gravitational_constant(), "m^3/(kg*s^2)", digits=gravitational_constant_digits())
    calc.apply(pendulum_period, "s")
    calc.apply(planet_moment_of_inertia, "kg*m^2")
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_angular_momentum, "kg*m^2/s")
    calc.apply(spin_kinetic_energy, "J")
    calc.apply(low_orbit_period, "min")
    calc.apply(low_orbit_period_from_density, "min")
    calc.apply(equivalent_pendulum_length, "km")
    return calc.solution("1.1", variant)


def solve_planet_orbit(variant: str, overrides=None):
    """Task 1.2 for one planet: orbital moment of inertia, angular momentum and kinetic energy."""
    planet = get_planet(variant)
    calc = Calculation(overrides, task_id="1.2")
    calc.give("M", "маса планети", planet.mass, "kg", digits=planet.digits("mass"))
    calc.give("R_o", "радіус орбіти", planet.orbit_radius, "km", digits=planet.digits("orbit_radius"))
    calc.give("T_orbit", "період обігу планети по орбіті", planet.orbital_period, "s", digits=planet.digits("orbital_period"))
    calc.apply(orbital_moment_of_inertia, "kg*m^2")
    calc.apply(orbital_rate, "rad/s")
    calc.apply(orbital_angular_momentum, "kg*m^2/s")
    calc.apply(orbital_kinetic_energy, "J")
    return calc.solution("1.2", variant)


def rolling_data(task_id: str) -> dict:
    row = read_table("tasks_1_3to5.csv").row("task", task_id)
    data = {
        "body": row["body"],
        "diameter": as_quantity(row["diameter"], "m", name="diameter"),
        "mass": as_quantity(row["mass"], "kg", name="mass"),
        "speed": as_quantity(row["speed"], "m/s", name="speed"),
    }
    data["total_mass"] = as_quantity(row["total_mass"], "kg", name="total_mass") if row["total_mass"] else data["mass"]
    return data


def solve_rolling(task_id: str, body: str, diameter, mass, speed, total_mass=None, overrides=None):
    """Angular momentum about the centre of mass and kinetic energy of a body rolling without slipping.

    Parameters
    ----------
    task_id : str
        Used to label the solution.
    body : {"solid_ball", "hollow_ball", "bicycle"}
        Mass distribution (see :data:`ROLLING_BODIES`).
    diameter, mass, speed : pint.Quantity
        Diameter of the ball or wheel, mass of the ball or of one wheel, speed of the centre.
    total_mass : pint.Quantity, optional
        Mass of the whole moving body (the bicycle); the ball's own mass by default.

    Raises
    ------
    ValueError
        For an unknown body, or a non-positive diameter, mass or speed.

    Examples
    --------
    >>> from gyrolab.core.units import Q_
    >>> s = solve_rolling("x", "solid_ball", Q_(10, "cm"), Q_(100, "g"), Q_(1, "m/s"))
    >>> s.results["K_C"], s.results["T"]
    (<Quantity(0.002, 'kilogram * meter ** 2 / second')>, <Quantity(0.07, 'joule')>)
    >>> solve_rolling("x", "cube", Q_(1, "m"), Q_(1, "kg"), Q_(1, "m/s"))
    Traceback (most recent call last):
    ...
    ValueError: unknown rolling body 'cube'; known: solid_ball, hollow_ball, bicycle
    """
    if body not in ROLLING_BODIES:
        raise ValueError(f"unknown rolling body {body!r}; known: {', '.join(ROLLING_BODIES)}")
    total_mass = mass if total_mass is None else total_mass
    for name, q, unit in (("diameter", diameter, "m"), ("mass", mass, "kg"), ("speed", speed, "m/s"), ("total_mass", total_mass, "kg")):
        q = as_quantity(q, unit, name=name)
        if not q.magnitude > 0:
            raise ValueError(f"{name} must be positive, got {q:~P}")
    spec = ROLLING_BODIES[body]
    calc = Calculation(overrides, task_id=task_id)
    calc.give("R", "радіус кулі (колеса)", (diameter / 2).to("m"), "m")
    calc.give("m", "маса кулі (одного колеса)", mass.to("kg"), "kg")
    calc.give("m_bc", "маса всього тіла, що рухається", total_mass.to("kg"), "kg")
    calc.give("V", "швидкість центра мас", speed.to("m/s"), "m/s", domain="positive")  # as the speed argument above
    calc.give("kappa", r"коефіцієнт $\kappa$ у $J_C = \kappa m R^2$", Q_(float(spec["kappa"]), ""), "", domain="positive", exact=str(spec["kappa"]))
    calc.give("n", "кількість тіл, що обертаються", Q_(spec["count"], ""), "", domain="positive")
    calc.apply(rolling_rate, "rad/s")
    calc.apply(central_moment_of_inertia, "kg*m^2")
    calc.apply(rolling_angular_momentum, "kg*m^2/s")
    calc.apply(translational_energy, "J")
    calc.apply(rotational_energy, "J")
    calc.apply(rolling_total_energy, "J")
    return calc.solution(task_id, body)


def _solve_rolling_task(task_id: str, variant: str, overrides=None):
    data = rolling_data(task_id)
    if variant != data["body"]:
        raise ValueError(f"task {task_id} has only the variant {data['body']!r}, got {variant!r}")
    return solve_rolling(task_id, overrides=overrides, **data)


def _planet_labels():
    return {p: get_planet(p).name_uk for p in PLANET_IDS}




def _planet_task(task_id: str, title_uk: str, solver, quantities) -> Task:
    """A task whose variants are the planets and whose answers are in answers_<id>.csv."""
    return Task(
        id=task_id,
        title_uk=title_uk,
        variants=PLANET_IDS,
        variant_labels=_planet_labels(),
        solver=solver,
        quantities=quantities,
        answers=AnswerTable(f"answers_{task_id.replace('.', '_')}.csv", key_column="planet"),
    )


TASK_1_1 = _planet_task(
    "1.1",
    "Маятник, момент інерції, власне обертання, низький супутник",
    solve_planet_spin,
    (
        Quantity("T_m", "період маятника L = 1 м", "s"),
        Quantity("J", "момент інерції планети", "kg*m^2"),
        Quantity("H", "власний кінетичний момент", "kg*m^2/s"),
        Quantity("T", "кінетична енергія власного обертання", "J"),
        Quantity("T_c", "період низького супутника", "min"),
        Quantity("L_c", r"довжина маятника з періодом $T_c$", "km"),
    ),
)

TASK_1_2 = _planet_task(
    "1.2",
    "Орбітальний рух планети",
    solve_planet_orbit,
    (
        Quantity("J_o", "орбітальний момент інерції", "kg*m^2"),
        Quantity("H_o", "орбітальний кінетичний момент", "kg*m^2/s"),
        Quantity("T_o", "кінетична енергія орбітального руху", "J"),
    ),
)

_ROLLING_QUANTITIES = (
    Quantity("K_C", "повний кінетичний момент відносно центра мас", "kg*m^2/s"),
    Quantity("T", "кінетична енергія", "J"),
)


def _rolling_task(task_id: str, title_uk: str) -> Task:
    body = rolling_data(task_id)["body"]
    return Task(
        id=task_id,
        title_uk=title_uk,
        variants=(body,),
        variant_labels={body: ROLLING_BODIES[body]["label_uk"]},
        solver=partial(_solve_rolling_task, task_id),
        quantities=_ROLLING_QUANTITIES,
        answers=AnswerTable(
            "answers_1_3to5.csv", key_column="task", row_key=("task", task_id), variant_of_key=lambda _k, b=body: b
        ),
    )


TASKS = (
    TASK_1_1,
    TASK_1_2,
    _rolling_task("1.3", "Суцільна куля котиться площиною"),
    _rolling_task("1.4", "Порожня куля котиться площиною"),
    _rolling_task("1.5", "Велосипед котиться площиною"),
)


# --- derivations of sections 1.1 and 1.3 --------------------------------------------------------
@disk_cached
def derive_low_orbit_period():
    """1.3.4: from the balance of gravity and the centripetal force to T_c = 2π√(R/g) and T_c = √(3π/(γρ))."""
    ms, Vs, Rs, gs, ws, Ts, Ms, rhos, gams = sp.symbols("m V_c R g omega_c T_c M rho gamma", positive=True)
    d = Derivation("Період низького супутника (1.3.4)")
    balance = sp.Eq(ms * gs, ms * Vs**2 / Rs)
    d.step(r"сила тяжіння врівноважує відцентрову силу на коловій орбіті радіуса $R$", balance)
    with_T = balance.subs(Vs, ws * Rs).subs(ws, 2 * sp.pi / Ts)
    d.step(r"$V_c = \omega_c R$, $\omega_c = 2\pi/T_c$", with_T)
    T_squared = sp.cancel(with_T.rhs * Ts**2 / with_T.lhs)
    T_solution = sp.sqrt(T_squared)
    d.step(r"множимо обидві частини на $T_c^2/(mg)$ і добуваємо корінь", sp.Eq(Ts, T_solution))
    d.step(r"перевірка: цей $T_c$ задовольняє рівняння рівноваги", sp.Eq(with_T.lhs, with_T.rhs.subs(Ts, T_solution), evaluate=False), check=True)
    d.step("збігається з формулою (1.3.4), за якою gyrolab обчислює період у задачі 1.1", sp.Eq(T_solution, low_orbit_period.expr.subs({R: Rs, g: gs}), evaluate=False), check=True)
    via_density = sp.simplify(T_solution.subs(gs, gams * Ms / Rs**2).subs(Ms, rhos * sp.Rational(4, 3) * sp.pi * Rs**3))
    d.step(r"$g = \gamma M/R^2$, $M = 4\pi\rho R^3/3$, і радіус скорочується", sp.Eq(Ts, via_density))
    d.step("збігається з формулою через густину, за якою gyrolab перевіряє (1.3.4)", sp.Eq(via_density, low_orbit_period_from_density.expr.subs({rho: rhos, gamma: gams}), evaluate=False), check=True)
    Ls = sp.Symbol("L_c", positive=True)
    L_solution = sp.simplify(gs * (T_solution / (2 * sp.pi)) ** 2)
    d.step(r"маятник з тим самим періодом: з $2\pi\sqrt{L_c/g} = T_c$ маємо $L_c = g\,(T_c/2\pi)^2$, тобто $L_c = R$", sp.Eq(Ls, L_solution))
    d.step(r"перевірка: маятник довжиною $L_c$ має період $T_c$", sp.Eq(2 * sp.pi * sp.sqrt(L_solution / gs), T_solution, evaluate=False), check=True)
    return d


def _symbolic_points(n: int):
    masses = sp.symbols(f"m_1:{n + 1}", positive=True)
    rhos = [sp.Matrix(sp.symbols(f"x_{i} y_{i} z_{i}")) for i in range(1, n + 1)]
    v_o = sp.Matrix(sp.symbols("v_Ox v_Oy v_Oz"))
    w = sp.Matrix(sp.symbols("omega_x omega_y omega_z"))
    return masses, rhos, v_o, w


@disk_cached
def derive_momentum(n: int = 3):
    """(1.1)–(1.2): the momentum of n points of a rigid body equals m·(v_O + ω × ρ_C), checked by sympy."""
    masses, rhos, v_o, w = _symbolic_points(n)
    m = sum(masses)
    rho_c = sum((mi * r for mi, r in zip(masses, rhos)), sp.zeros(3, 1)) / m
    d = Derivation(f"Імпульс тіла з {n} точок (1.1)–(1.2)")
    q_sum = sum((mi * (v_o + w.cross(r)) for mi, r in zip(masses, rhos)), sp.zeros(3, 1))
    d.step(r"сума імпульсів точок; швидкість кожної $\mathbf{v}_i = \mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_i$", sp.Eq(sp.Symbol(r"\mathbf{Q}"), sp.Symbol(r"\sum_i m_i (\mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_i)")))
    d.step(
        r"та сама сума дорівнює $m(\mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_C)$, де $\boldsymbol{\rho}_C = \sum_i m_i\boldsymbol{\rho}_i / m$ (перевірено покомпонентно)",
        sp.Eq(sp.Symbol(r"\mathbf{Q}"), sp.Symbol(r"m(\mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_C)")),
        check=sp.Eq(q_sum, m * (v_o + w.cross(rho_c))),
    )
    return d


@disk_cached
def derive_inertia_matrix():
    """(1.5)–(1.9): ρ × (ω × ρ) = (ρ²E − ρρᵀ)ω, whence the axial moments (1.6) and products of inertia (1.7)."""
    x, y, z = sp.symbols("x y z")
    rho = sp.Matrix([x, y, z])
    w = sp.Matrix(sp.symbols("omega_x omega_y omega_z"))
    inertia_density = (rho.dot(rho)) * sp.eye(3) - rho * rho.T
    d = Derivation("Обертальна частина моменту імпульсу (1.5)–(1.9)")
    d.step(r"подвійний векторний добуток $\boldsymbol{\rho}\times(\boldsymbol{\omega}\times\boldsymbol{\rho})$ для одного елемента маси $dm$", sp.Eq(rho.cross(w.cross(rho)), inertia_density * w), check=True)
    d.step("матриця під інтегралом: на діагоналі — осьові моменти (1.6), поза нею — відцентрові моменти (1.7) зі знаком «мінус»", inertia_density)
    d.step(
        r"матриця симетрична, отже $I_{OP} = I_{OP}^{T}$ для будь-якого тіла",
        sp.Eq(sp.Symbol("I_{OP}"), sp.Symbol("I_{OP}^{T}")),
        check=sp.Eq(inertia_density, inertia_density.T, evaluate=False),
    )
    return d


@disk_cached
def derive_kinetic_energy(n: int = 2):
    """(1.10): ½ Σ m_i v_i² = ½ (v_O·Q + ω·K_O) for a rigid body, checked by sympy for n points."""
    masses, rhos, v_o, w = _symbolic_points(n)
    vs = [v_o + w.cross(r) for r in rhos]
    T_direct = sum(mi * v.dot(v) for mi, v in zip(masses, vs)) / 2
    Q = sum((mi * v for mi, v in zip(masses, vs)), sp.zeros(3, 1))
    K = sum((mi * r.cross(v) for mi, r, v in zip(masses, rhos, vs)), sp.zeros(3, 1))
    d = Derivation(f"Кінетична енергія тіла з {n} точок (1.10)")
    d.step(r"означення: половина суми $m_i v_i^2$, де $\mathbf{v}_i = \mathbf{v}_O + \boldsymbol{\omega}\times\boldsymbol{\rho}_i$", sp.Eq(sp.Symbol("T"), sp.Symbol(r"\frac{1}{2}\sum_i m_i \mathbf{v}_i\cdot\mathbf{v}_i")))
    d.step(
        r"$\mathbf{v}_i\cdot\mathbf{v}_i = \mathbf{v}_i\cdot\mathbf{v}_O + \mathbf{v}_i\cdot(\boldsymbol{\omega}\times\boldsymbol{\rho}_i)$, а $\mathbf{v}_i\cdot(\boldsymbol{\omega}\times\boldsymbol{\rho}_i) = \boldsymbol{\omega}\cdot(\boldsymbol{\rho}_i\times\mathbf{v}_i)$; підсумовуючи, дістаємо (1.10) (перевірено в координатах)",
        sp.Eq(sp.Symbol("T"), sp.Symbol(r"\frac{1}{2}\left(\mathbf{v}_O\cdot\mathbf{Q} + \boldsymbol{\omega}\cdot\mathbf{K}_O\right)")),
        check=sp.Eq(T_direct, (v_o.dot(Q) + w.dot(K)) / 2),
    )
    return d


# --- proofs of the text errata of chapter 1 (see gyrolab/data/errata_text.csv) -------------------


@disk_cached
def _check_double_kinetic_energy() -> str:
    rng = np.random.default_rng(11)
    body = PointMasses(rng.uniform(0.5, 2.0, 5), rng.normal(size=(5, 3)))
    v_o, w = rng.normal(size=3), rng.normal(size=3)
    direct = 0.5 * float(np.sum(body.masses * np.sum(body.point_velocities(v_o, w) ** 2, axis=1)))
    Q = momentum(body.mass, v_o, w, body.center_of_mass)
    K = angular_momentum_about_pole(body.mass, body.center_of_mass, v_o, body.inertia_matrix(), w)
    s = float(v_o @ Q + w @ K)
    check(np.isclose(2 * direct, s) and not np.isclose(2 * direct, s / 2), "Σ m v² should equal v_O·Q + ω·K_O, not half of it")
    check(np.isclose(direct, kinetic_energy(v_o, Q, w, K)), "(1.10) should give ½ Σ m v²")
    return (f"Σ m v² = {reader_text(2 * direct, '.6f')}, vO·Q + ω·KO = {reader_text(s, '.6f')}, "
            f"половина суми = {reader_text(s / 2, '.6f')}")


@disk_cached
def _check_homogeneous_ball_gyration() -> str:
    r, th, R_, rho_ = sp.symbols("r theta R rho", positive=True)
    # spherical coordinates, the integrand separates: ∫ρ(x²+y²)dV = ρ·∫r⁴dr·∫sin³θ dθ·2π
    J_axis = rho_ * sp.integrate(r**4, (r, 0, R_)) * sp.integrate(sp.sin(th) ** 3, (th, 0, sp.pi)) * 2 * sp.pi
    mass = rho_ * sp.integrate(r**2, (r, 0, R_)) * sp.integrate(sp.sin(th), (th, 0, sp.pi)) * 2 * sp.pi
    k_axis = sp.sqrt(sp.simplify(J_axis / (mass * R_**2)))
    check(k_axis == sp.sqrt(sp.Rational(2, 5)) and k_axis != RADIUS_OF_GYRATION_FRACTION, f"a homogeneous ball's r_in/R should be √(2/5), not 4/7; got {k_axis}")
    return f"{symbol('r_in').text}/R = {expression_text(k_axis)} ≈ {reader_text(float(k_axis), '.4f')}, а не 4/7 ≈ {reader_text(4 / 7, '.4f')}"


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
