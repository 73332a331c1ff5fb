"""The tasks of chapter 2: 2.1–2.16, and the numeric solvers of 2.8–2.13 and of the starred tasks 2.14*–2.16*.

Tasks 2.1–2.7 are symbolic (:mod:`.derivations` solves them); 2.8–2.13 solve their variant tables with the
formulas of :mod:`.formulas`; the starred tasks 2.14*–2.16* are worked with stated assumptions and set beside
observed values (``data/observed_values.csv``).

Examples
--------
>>> from gyrolab import get_task
>>> round(get_task("2.8").solve("1").results["F"].to("N").magnitude)
15503
>>> [t.id for t in TASKS][:3], len(TASKS)
(['2.1', '2.2', '2.3'], 16)
"""

from __future__ import annotations

from functools import partial

import numpy as np

from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.tex import plain_text
from gyrolab.core.notation.words import counted
from gyrolab.core.printed import PrintedNumber, parse_printed
from gyrolab.core.tables import read_table
from gyrolab.core.task import Calculation, Quantity, Task, symbolic_solver
from gyrolab.core.units import Q_
from gyrolab.course.chapter2.derivations import (
    SEQUENCES_TABLE_2_2,
    SEQUENCES_TABLE_2_3,
    VERTICAL_C,
    former_sequence_labels,
    sequence_labels,
    solve_angular_velocity,
    solve_dcm,
    solve_gimbal_dcm,
    solve_gimbal_rates,
    solve_point,
)
from gyrolab.course.chapter2.formulas import (
    bearing_force,
    earth_spin_momentum,
    euler_period_from_flattening,
    free_nutation_period,
    gyroscopic_moment,
    harmonic_rate_max,
    horizontal_holding_moment,
    impulse_moment,
    impulse_nutation_amplitude,
    node_regression_period,
    nutation_frequency,
    nutation_frequency_hz,
    planet_rate,
    precession_moment,
    precession_rate,
    precession_rate_from_period,
    rotor_inertia,
    spin_momentum,
    spin_rate,
    step_nutation_amplitude,
    turning_rate,
    vertical_holding_moment,
)
from gyrolab.course.planets import get_planet

__all__ = ["TASKS", "solve_starred", "observed"]

_POS = "positive"
_NONNEG = "nonnegative"


# --- 2.8–2.13: the variant tables -----------------------------------------------------------------------
def _row(filename: str, variant: str) -> tuple[dict, object]:
    table = read_table(filename)
    return table.row("variant", variant), table


def _solve_bearing_force(filename: str, task_id: str, oscillation: str, variant: str, overrides=None):
    row, table = _row(filename, variant)
    calc = Calculation(overrides, task_id=task_id)
    calc.give_cell(table, row, "m", "m", "маса ротора (коліс)", "t")
    calc.give_cell(table, row, "r", "r", "радіус інерції", "m")
    calc.give_cell(table, row, "n", "n", "частота обертання", "rpm")
    calc.give_cell(table, row, "l", "l", "відстань між підшипниками", "m")
    period_column = f"T_{oscillation}"
    if row[period_column] != "—":
        calc.give_cell(table, row, period_column, "T", "період хитавиці", "s")
        calc.give_cell(table, row, "theta_m", "theta_m", "амплітуда хитавиці", "deg", domain=_NONNEG)
        rate = harmonic_rate_max
        calc.label("motion", "хитавиця")
    else:
        calc.give_cell(table, row, "T_turn", "T", "період циркуляції", "min")
        rate = turning_rate
        calc.label("motion", "циркуляція")
    calc.apply(rotor_inertia, "kg*m^2")
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_momentum, "N*m*s")
    calc.apply(rate, "rad/s")
    calc.apply(gyroscopic_moment, "N*m")
    calc.apply(bearing_force, "N")
    return calc.solution(task_id, variant)


def _solve_holding_moment(filename: str, task_id: str, vertical: bool, variant: str, overrides=None):
    row, table = _row(filename, variant)
    planet = get_planet(row["planet"])
    calc = Calculation(overrides, task_id=task_id)
    calc.give(
        "T_rot",
        f"період власного обертання планети ({planet.name_uk})",
        planet.rotation_period,
        "s",
        digits=planet.digits("rotation_period"),
    )
    calc.give_cell(table, row, "latitude", "varphi", "широта", "deg", domain="latitude")
    calc.give_cell(table, row, "H", "H", "кінетичний момент гіроскопа", "N*m*s", domain=_POS)
    calc.apply(planet_rate, "rad/s")
    calc.apply(vertical_holding_moment if vertical else horizontal_holding_moment, "N*m")
    # direction: M = U × H; U = U(cos φ·N + sin φ·Up); H along the meridian (N) or the vertical (Up)
    phi_rad = calc.value("varphi").to("rad").magnitude
    u = np.array([0.0, np.cos(phi_rad), np.sin(phi_rad)])  # (E, N, Up)
    h = np.array([0.0, 0.0, 1.0]) if vertical else np.array([0.0, 1.0, 0.0])
    moment = np.cross(u, h)
    horizontal = abs(moment[2]) <= 1e-12 * np.linalg.norm(moment)
    calc.label("direction", "горизонтальний" if horizontal else "не горизонтальний")  # the book prints «Гориз.»
    return calc.solution(task_id, variant)


def _give_rotor(calc: Calculation, table, row) -> None:
    """The rotor of tasks 2.12–2.13: axial and equatorial moments of inertia and the spin rate."""
    calc.give_cell(table, row, "J", "J", "осьовий момент інерції", "kg*m^2")
    calc.give_cell(table, row, "J_e", "J_e", "екваторіальний момент інерції", "kg*m^2")
    calc.give_cell(table, row, "n", "n", "частота обертання ротора", "rpm")


def _solve_impulse_nutation(variant: str, overrides=None):
    row, table = _row("tasks_2_12.csv", variant)
    calc = Calculation(overrides, task_id="2.12")
    _give_rotor(calc, table, row)
    calc.give_cell(table, row, "F", "F", "сила удару", "N", domain=_NONNEG)
    calc.give_cell(table, row, "dt", "Delta_t", "тривалість удару", "s")
    calc.give_cell(table, row, "l", "l", "плече сили від точки підвісу", "m")
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_momentum, "N*m*s")
    calc.apply(nutation_frequency, "rad/s")
    calc.apply(nutation_frequency_hz, "Hz")
    calc.apply(impulse_moment, "N*m*s")
    calc.apply(impulse_nutation_amplitude, "arcsec")
    return calc.solution("2.12", variant)


def _solve_step_nutation(variant: str, overrides=None):
    row, table = _row("tasks_2_13.csv", variant)
    calc = Calculation(overrides, task_id="2.13")
    _give_rotor(calc, table, row)
    calc.give_cell(table, row, "M", "M", "раптово прикладений момент", "N*m", domain=_NONNEG)  # (2.21) is an amplitude
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_momentum, "N*m*s")
    calc.apply(precession_rate, "deg/h")
    calc.apply(nutation_frequency, "rad/s")
    calc.apply(nutation_frequency_hz, "Hz")
    calc.apply(step_nutation_amplitude, "arcsec")
    return calc.solution("2.13", variant)


# --- starred tasks 2.14*–2.16*: stated assumptions, compared with observed values ---------------------
def observed(quantity: str):
    """An observed value (with its source) from ``data/observed_values.csv``."""
    table = read_table("observed_values.csv")
    row = table.row("quantity", quantity)
    value = parse_printed(row["value"])
    return (Q_(value, row["unit"]) if row["unit"] else Q_(value, "")), row["source"]


def _observed_digits(quantity: str) -> int:
    """The significant digits an observed value is printed with in ``data/observed_values.csv``."""
    return PrintedNumber.parse(read_table("observed_values.csv").row("quantity", quantity)["value"]).significant


def solve_starred(task_id: str, overrides=None):
    """2.14*, 2.15*, 2.16*: a worked solution with stated assumptions and the observed value beside it.

    ``overrides`` replace given data by symbol, as for every task (checked against their domains).
    """
    earth, moon = get_planet("earth"), get_planet("moon")
    calc = Calculation(overrides, task_id=task_id)
    if task_id == "2.14":
        obliquity, source = observed("earth_obliquity")
        calc.give("T_pr", "період прецесії за умовою задачі", Q_(25776, "year"), "year")
        calc.give("J_ax", "осьовий момент інерції Землі за умовою задачі 2.16", Q_(8.02e37, "kg*m^2"), "kg*m^2")
        calc.give(
            "T_day",
            "зоряна доба, період власного обертання Землі",
            earth.rotation_period,
            "s",
            digits=earth.digits("rotation_period"),
        )
        calc.give(
            "epsilon",
            f"нахил осі до нормалі екліптики ({source})",
            obliquity,
            "deg",
            domain="axis_angle",
            digits=_observed_digits("earth_obliquity"),
        )
        calc.apply(precession_rate_from_period, "rad/s")
        calc.apply(earth_spin_momentum, "N*m*s")
        calc.apply(precession_moment, "N*m")
        period, psource = observed("earth_precession_period")
        calc.label(
            "direction",
            "уздовж лінії рівнодення (перпендикулярно до осі Землі й до нормалі екліптики); момент прагне "
            "повернути площину екватора до площини екліптики",
        )
        calc.label(
            "observed",
            f"спостережуваний період прецесії {counted(reader_text(period.magnitude, 'g'), 'рік')} ({psource})",
        )
    elif task_id == "2.15":
        calc.give(
            "T_sun",
            "період обігу Землі навколо Сонця",
            earth.orbital_period,
            "day",
            digits=earth.digits("orbital_period"),
        )
        calc.give(
            "T_moon",
            "сидеричний період обігу Місяця, за значенням у секундах з додатка",
            moon.orbital_period,
            "day",
            digits=moon.digits("orbital_period"),
        )
        calc.give(
            "i", "нахил орбіти Місяця до екліптики за умовою задачі, 5°9′", Q_(5 + 9 / 60, "deg"), "deg", domain="acute"
        )
        calc.apply(node_regression_period, "year")
        period, psource = observed("moon_node_period")
        calc.label(
            "observed", f"спостережуваний період {counted(reader_text(period.magnitude, 'g'), 'рік')} ({psource})"
        )
    elif task_id == "2.16":
        calc.give("J_ax", "осьовий момент інерції Землі за умовою задачі", Q_(8.02e37, "kg*m^2"), "kg*m^2")
        calc.give("J_eq", "екваторіальний момент інерції Землі за умовою задачі", Q_(7.97e37, "kg*m^2"), "kg*m^2")
        calc.give(
            "T_day",
            "зоряна доба, період власного обертання Землі",
            earth.rotation_period,
            "s",
            digits=earth.digits("rotation_period"),
        )
        calc.apply(free_nutation_period, "day")
        flattening, fsource = observed("earth_dynamical_flattening")
        calc.give(
            "H_dyn",
            f"динамічне стиснення Землі $e = (J - J_e)/J$ за спостереженнями ({fsource})",
            flattening,
            "",
            domain=_POS,
            digits=_observed_digits("earth_dynamical_flattening"),
        )
        calc.apply(euler_period_from_flattening, "day")
        period, psource = observed("chandler_period")
        calc.label(
            "observed", f"спостережуваний період {counted(reader_text(period.magnitude, 'g'), 'доба')} ({psource})"
        )
    else:
        raise ValueError(f"starred tasks are 2.14, 2.15, 2.16; got {task_id!r}")
    return calc.solution(task_id, "1")


_DCM_CHECKS = (
    Quantity("methods_agree", "обидва способи дають ту саму матрицю", ""),
    Quantity("orthogonal", "матриця ортогональна", ""),
)
_FORCE = (Quantity("F", "додаткова сила притискання в підшипниках", "N"),)
_HOLD = (Quantity("direction", "напрям моменту", ""), Quantity("M", "момент, що утримує головну вісь", "N*m"))
_NUTATION = (Quantity("f", "частота нутації", "Hz"), Quantity("theta_m", "амплітуда нутації", "arcsec"))


def _planet_label(row: dict) -> str:
    return f"{row['variant']}: {row['planet']}, {row['latitude']}°"


#: The chapter's tasks in the book's order.
TASKS = (
    # 2.1–2.4: a variant is a rotation sequence of table 2.2 (2.1, 2.2) or 2.3 (2.3, 2.4)
    *(
        Task(
            id=task_id,
            title_uk=title_uk,
            variants=tuple(str(v) for v in table),
            variant_labels=sequence_labels(table),
            former_labels=former_sequence_labels(table),
            solver=symbolic_solver(task_id, partial(solver, task_id)),
            quantities=quantities,
        )
        for task_id, title_uk, table, solver, quantities in (
            ("2.1", "Матриця напрямних косинусів двома способами", SEQUENCES_TABLE_2_2, solve_dcm, _DCM_CHECKS),
            ("2.2", "Проєкції кутової швидкості", SEQUENCES_TABLE_2_2, solve_angular_velocity, ()),
            ("2.3", "Орієнтація рухомого об’єкта", SEQUENCES_TABLE_2_3, solve_dcm, _DCM_CHECKS),
            ("2.4", "Кутова швидкість рухомого об’єкта", SEQUENCES_TABLE_2_3, solve_angular_velocity, ()),
        )
    ),
    # 2.5–2.6: the variants are the vertical axis of the base (the table after task 2.5)
    *(
        Task(
            id=task_id,
            title_uk=title_uk,
            variants=tuple(VERTICAL_C),
            # the base's axis by its letter and «основи», not «x_c»: a switch's option is plain text, and there
            # «xc» reads as a name of two letters (Unicode has no subscript c)
            variant_labels={v: f"{v}: вертикальна — вісь {n[0]} основи" for v, n in VERTICAL_C.items()},
            former_labels={
                **{f"{v}: вертикально {n}": v for v, n in VERTICAL_C.items()},
                **{f"{v}: вертикальна вісь {plain_text(f'${n}$')}": v for v, n in VERTICAL_C.items()},
            },
            solver=symbolic_solver(task_id, solver),
            quantities=quantities,
        )
        for task_id, title_uk, solver, quantities in (
            ("2.5", "Гіроскоп у кардановому підвісі: матриця ротор–основа", solve_gimbal_dcm, _DCM_CHECKS),
            ("2.6", "Гіроскоп у кардановому підвісі: кутові швидкості рамок і ротора", solve_gimbal_rates, ()),
        )
    ),
    Task.from_table(
        "2.7", "Швидкість і прискорення точки в обертовому тілі", "tasks_2_7.csv", symbolic_solver("2.7", solve_point)
    ),
    Task.from_table(
        "2.8",
        "Турбіна корабля: сила в підшипниках від гіроскопічного моменту",
        "tasks_2_8.csv",
        partial(_solve_bearing_force, "tasks_2_8.csv", "2.8", "pitch"),
        _FORCE,
        answers="answers_2_8.csv",
    ),
    Task.from_table(
        "2.9",
        "Гребні колеса пароплава: сила в підшипниках",
        "tasks_2_9.csv",
        partial(_solve_bearing_force, "tasks_2_9.csv", "2.9", "roll"),
        _FORCE,
        answers="answers_2_9.csv",
    ),
    Task.from_table(
        "2.10",
        "Горизонтальний гіроскоп, нерухомий відносно поверхні планети",
        "tasks_2_10.csv",
        partial(_solve_holding_moment, "tasks_2_10.csv", "2.10", False),
        _HOLD,
        label=_planet_label,
        answers="answers_2_10.csv",
    ),
    Task.from_table(
        "2.11",
        "Вертикальний гіроскоп, нерухомий відносно поверхні планети",
        "tasks_2_11.csv",
        partial(_solve_holding_moment, "tasks_2_11.csv", "2.11", True),
        _HOLD,
        label=_planet_label,
        answers="answers_2_11.csv",
    ),
    Task.from_table(
        "2.12",
        "Нутація після ударного імпульсу",
        "tasks_2_12.csv",
        _solve_impulse_nutation,
        _NUTATION,
        answers="answers_2_12.csv",
    ),
    Task.from_table(
        "2.13",
        "Вимушена прецесія і нутація після раптово прикладеного моменту",
        "tasks_2_13.csv",
        _solve_step_nutation,
        (*_NUTATION, Quantity("omega_pr", "кутова швидкість прецесії", "deg/h")),
        answers="answers_2_13.csv",
    ),
    # 2.14*–2.16*: one variant each
    *(
        Task(
            id=task_id,
            title_uk=title_uk,
            variants=("1",),
            variant_labels={"1": "єдиний варіант"},
            solver=lambda variant, overrides=None, _id=task_id: solve_starred(_id, overrides),
            quantities=quantities,
        )
        for task_id, title_uk, quantities in (
            (
                "2.14",
                "Момент, що спричиняє прецесію Землі",
                (Quantity("M", "момент сил", "N*m"), Quantity("direction", "напрям моменту", "")),
            ),
            ("2.15", "Період прецесії площини місячної орбіти", (Quantity("T_node", "період прецесії", "year"),)),
            ("2.16", "Період вільної нутації Землі", (Quantity("T_nut", "період нутації", "day"),)),
        )
    ),
)
