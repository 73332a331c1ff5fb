"""The tasks of chapter 1: 1.1 (a planet's own rotation and low orbit), 1.2 (its orbital motion), 1.3–1.5 (rolling
bodies) — their solvers and :data:`TASKS`.

The variants of 1.1 and 1.2 are the planets of the practicum's appendix (:mod:`gyrolab.course.planets`); each of
1.3–1.5 has one variant, a row of ``data/tasks_1_3to5.csv``.

Examples
--------
>>> [t.id for t in TASKS]
['1.1', '1.2', '1.3', '1.4', '1.5']
>>> TASKS[4].variant_labels
{'bicycle': 'велосипед (два колеса, маса в ободах)'}
"""

from __future__ import annotations

from functools import partial

from gyrolab.core.tables import read_table
from gyrolab.core.task import AnswerTable, Calculation, Quantity, Task
from gyrolab.core.units import Q_, as_quantity
from gyrolab.course.chapter1.formulas import (
    RADIUS_OF_GYRATION_FRACTION,
    ROLLING_BODIES,
    central_moment_of_inertia,
    equivalent_pendulum_length,
    low_orbit_period,
    low_orbit_period_from_density,
    orbital_angular_momentum,
    orbital_kinetic_energy,
    orbital_moment_of_inertia,
    orbital_rate,
    pendulum_period,
    planet_moment_of_inertia,
    rolling_angular_momentum,
    rolling_rate,
    rolling_total_energy,
    rotational_energy,
    spin_angular_momentum,
    spin_kinetic_energy,
    spin_rate,
    translational_energy,
)
from gyrolab.course.planets import PLANET_IDS, get_planet, gravitational_constant, gravitational_constant_digits

__all__ = ["TASKS", "rolling_data", "solve_rolling"]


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
    calc.give(
        "k",
        r"відношення радіуса інерції $r_{\text{in}}$ до радіуса планети за умовою задачі",
        Q_(float(RADIUS_OF_GYRATION_FRACTION), ""),
        "",
        domain="positive",
        exact=str(RADIUS_OF_GYRATION_FRACTION),
    )
    calc.give(
        "T_rot",
        "період власного обертання (зоряна доба планети)",
        planet.rotation_period,
        "s",
        digits=planet.digits("rotation_period"),
    )
    calc.give("rho", "середня густина", planet.mean_density, "kg/m^3", digits=planet.digits("mean_density"))
    calc.give(
        "gamma", "гравітаційна стала", gravitational_constant(), "m^3/(kg*s^2)", digits=gravitational_constant_digits()
    )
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
    calc.give(
        "T_orbit", "період обігу планети по орбіті", planet.orbital_period, "s", digits=planet.digits("orbital_period")
    )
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
    for name, q, unit in (
        ("diameter", diameter, "m"),
        ("mass", mass, "kg"),
        ("speed", speed, "m/s"),
        ("total_mass", total_mass, "kg"),
    ):
        q = as_quantity(q, unit, name=name)
        if not q.magnitude > 0:
            raise ValueError(f"{name} must be positive, got {q:~P}")
    spec = ROLLING_BODIES[body]
    calc = Calculation(overrides, task_id=task_id)
    calc.give("R", "радіус кулі (колеса)", (diameter / 2).to("m"), "m")
    calc.give("m", "маса кулі (одного колеса)", mass.to("kg"), "kg")
    calc.give("m_bc", "маса всього тіла, що рухається", total_mass.to("kg"), "kg")
    calc.give("V", "швидкість центра мас", speed.to("m/s"), "m/s", domain="positive")  # as the speed argument above
    calc.give(
        "kappa",
        r"коефіцієнт $\kappa$ у $J_C = \kappa m R^2$",
        Q_(float(spec["kappa"]), ""),
        "",
        domain="positive",
        exact=str(spec["kappa"]),
    )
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


_PLANET_LABELS = {p: get_planet(p).name_uk for p in PLANET_IDS}
_ROLLING_QUANTITIES = (
    Quantity("K_C", "повний кінетичний момент відносно центра мас", "kg*m^2/s"),
    Quantity("T", "кінетична енергія", "J"),
)
_ROLLING_TITLES = {
    "1.3": "Суцільна куля котиться площиною",
    "1.4": "Порожня куля котиться площиною",
    "1.5": "Велосипед котиться площиною",
}
_ROLLING_BODY = {row["task"]: row["body"] for row in read_table("tasks_1_3to5.csv").rows}  # one row a task

#: The chapter's tasks in the book's order.  The planets are the variants of 1.1 and 1.2; each rolling body is the one
#: variant of its task, and its printed answers are its task's row of answers_1_3to5.csv.
TASKS = (
    Task(
        id="1.1",
        title_uk="Маятник, момент інерції, власне обертання, низький супутник",
        variants=PLANET_IDS,
        variant_labels=_PLANET_LABELS,
        solver=solve_planet_spin,
        quantities=(
            Quantity("T_m", "період маятника L = 1 м", "s"),
            Quantity("J", "момент інерції планети", "kg*m^2"),
            Quantity("H", "власний кінетичний момент", "kg*m^2/s"),
            Quantity("T", "кінетична енергія власного обертання", "J"),
            Quantity("T_c", "період низького супутника", "min"),
            Quantity("L_c", r"довжина маятника з періодом $T_c$", "km"),
        ),
        answers=AnswerTable("answers_1_1.csv", key_column="planet"),
    ),
    Task(
        id="1.2",
        title_uk="Орбітальний рух планети",
        variants=PLANET_IDS,
        variant_labels=_PLANET_LABELS,
        solver=solve_planet_orbit,
        quantities=(
            Quantity("J_o", "орбітальний момент інерції", "kg*m^2"),
            Quantity("H_o", "орбітальний кінетичний момент", "kg*m^2/s"),
            Quantity("T_o", "кінетична енергія орбітального руху", "J"),
        ),
        answers=AnswerTable("answers_1_2.csv", key_column="planet"),
    ),
    *(
        Task(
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
        for task_id, title_uk in _ROLLING_TITLES.items()
        for body in (_ROLLING_BODY[task_id],)
    ),
)
