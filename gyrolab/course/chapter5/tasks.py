"""Tasks 5.1–5.4 of «Поза практикумом» (ours, not the practicum's): the settling compass, the manoeuvre, the
rate-integrating gyro, coning in a strapdown unit.

The variant tables ``tasks_5_1.csv`` … ``tasks_5_4.csv`` are our own; their answer columns are gyrolab's answers,
written to three significant digits as a printed answer would be, so that the checker, the self-check and the key
work on them as on the practicum's.  Every compass task is on the Earth (the planet data of
:mod:`gyrolab.course.planets`).

Examples
--------
>>> [t.id for t in TASKS]
['5.1', '5.2', '5.3', '5.4']
>>> r = TASKS[0].solve("1").results
>>> round(float(r["t_s"].to("h").magnitude), 2)
1.86
"""

from __future__ import annotations

from gyrolab.core.tables import read_table
from gyrolab.core.task import ANY_FINITE, Calculation, Quantity, Task
from gyrolab.course.chapter4.tasks import planet_angular_rate
from gyrolab.course.chapter5 import formulas as F
from gyrolab.course.planets import get_planet

__all__ = ["TASKS", "solve_5_1", "solve_5_2", "solve_5_3", "solve_5_4"]


def _earth(calc: Calculation, radius: bool = False) -> None:
    earth = get_planet("earth")
    calc.give("g_pl", "прискорення вільного падіння на Землі", earth.gravity, "m/s^2", digits=earth.digits("gravity"))
    if radius:
        calc.give("R_pl", "радіус Землі", earth.radius, "km", digits=earth.digits("radius"))
    calc.give("omega_pl", "кутова швидкість власного обертання Землі", planet_angular_rate(earth), "rad/s")


def _compass(calc: Calculation, table, row: dict) -> None:
    """The compass of tasks 5.1 and 5.2: its rotor's H, its mass, the pendulum's offset, the latitude."""
    calc.give_cell(table, row, "H", "H", "кінетичний момент гіроскопа", "N*m*s", "positive")
    calc.give_cell(table, row, "m", "m", "маса гірокомпаса", "kg")
    calc.give_cell(table, row, "l", "l", "зміщення центра мас нижче точки підвісу", "cm")
    calc.give_cell(table, row, "varphi", "varphi", "широта", "deg", "off_pole")


def solve_5_1(variant: str, overrides=None):
    """5.1: a pendulous gyrocompass with an eccentric damper — ω₀, ζ, the damping factor, settling time, α_з."""
    table = read_table("tasks_5_1.csv")
    row = table.row("variant", variant)
    calc = Calculation(overrides, task_id="5.1")
    _compass(calc, table, row)
    calc.give_cell(
        table, row, "epsilon_d", "epsilon_d", "відношення зміщення пальця демпфера до його плеча", "", "positive"
    )
    _earth(calc)
    calc.apply(F.damped_compass_frequency, "rad/s")
    calc.apply(F.compass_damping_ratio, "")
    calc.apply(F.compass_damping_factor, "")
    calc.apply(F.settling_time, "h")
    calc.apply(F.damping_error, "arcmin")
    return calc.solution("5.1", variant)


def solve_5_2(variant: str, overrides=None):
    """5.2: the manoeuvre — Schuler's H for this pendulum and the first-kind deviation of the given compass."""
    table = read_table("tasks_5_2.csv")
    row = table.row("variant", variant)
    calc = Calculation(overrides, task_id="5.2")
    _compass(calc, table, row)
    calc.give_cell(table, row, "Delta_V", "Delta_V", "зміна північної швидкості за маневр", "m/s", ANY_FINITE)
    _earth(calc, radius=True)
    calc.apply(F.schuler_momentum, "N*m*s")
    calc.apply(F.first_kind_deviation, "arcmin")
    return calc.solution("5.2", variant)


def solve_5_3(variant: str, overrides=None):
    """5.3: the rate-integrating gyro — its time constant, gain and the output angle after a step of input rate."""
    table = read_table("tasks_5_3.csv")
    row = table.row("variant", variant)
    calc = Calculation(overrides, task_id="5.3")
    calc.give_cell(table, row, "H", "H", "кінетичний момент ротора", "N*m*s", "positive")
    calc.give_cell(table, row, "J", "J", "момент інерції поплавця відносно вихідної осі", "kg*m^2")
    calc.give_cell(table, row, "D", "D", "коефіцієнт в’язкого опору демпфера", "N*m*s", "positive")
    calc.give_cell(table, row, "omega_in", "omega_in", "стрибок вхідної кутової швидкості", "deg/s", ANY_FINITE)
    calc.give_cell(table, row, "t", "t", "час після стрибка", "ms")
    calc.apply(F.float_time_constant, "ms")
    calc.apply(F.integrating_gain, "")
    calc.apply(F.step_response, "deg")
    return calc.solution("5.3", variant)


def solve_5_4(variant: str, overrides=None):
    """5.4: coning in a strapdown unit — the rectified rate the gyro along the cone's axis reads, and the drift of the
    one- and two-sample attitude algorithms."""
    table = read_table("tasks_5_4.csv")
    row = table.row("variant", variant)
    calc = Calculation(overrides, task_id="5.4")
    calc.give_cell(table, row, "f_con", "f_con", "частота конічного руху", "Hz", "positive")
    calc.give_cell(table, row, "alpha_con", "alpha_con", "півкут конуса", "arcmin", "positive")
    calc.give_cell(table, row, "f_samp", "f_samp", "частота опитування гіроскопів", "Hz", "positive")
    calc.apply(F.coning_angular_frequency, "rad/s")
    calc.apply(F.algorithm_step, "ms")
    calc.apply(F.coning_step_angle, "rad")
    calc.apply(F.coning_rectified_rate, "deg/h")
    calc.apply(F.coning_drift_one_sample, "deg/h")
    calc.apply(F.coning_drift_two_sample, "deg/h")
    return calc.solution("5.4", variant)


TASKS = (
    Task.from_table(
        "5.1",
        "Гірокомпас, що заспокоюється",
        "tasks_5_1.csv",
        solve_5_1,
        (
            Quantity("zeta", "відносне загасання", ""),
            Quantity("f", "фактор загасання", ""),
            Quantity("t_s", "час заспокоєння", "h"),
            Quantity("alpha_d", "похибка від загасання", "arcmin"),
        ),
        answers="tasks_5_1.csv",
        answers_source="gyrolab",
        label=lambda r: f"{r['variant']}: φ = {r['varphi']}°, ε = {r['epsilon_d']}",
    ),
    Task.from_table(
        "5.2",
        "Маневр і балістична девіація першого роду",
        "tasks_5_2.csv",
        solve_5_2,
        (
            Quantity("H_Sh", "кінетичний момент настроювання на період Шулера", "N*m*s"),
            Quantity("alpha_I", "балістична девіація першого роду", "arcmin"),
        ),
        answers="tasks_5_2.csv",
        answers_source="gyrolab",
    ),
    Task.from_table(
        "5.3",
        "Інтегрувальний гіроскоп після стрибка кутової швидкості",
        "tasks_5_3.csv",
        solve_5_3,
        (
            Quantity("tau", "стала часу", "ms"),
            Quantity("k_int", "передавальний коефіцієнт", ""),
            Quantity("theta", "кут виходу", "deg"),
        ),
        answers="tasks_5_3.csv",
        answers_source="gyrolab",
    ),
    Task.from_table(
        "5.4",
        "Конічний рух у безплатформному блоці",
        "tasks_5_4.csv",
        solve_5_4,
        (
            Quantity("omega_rect", "стала швидкість, яку показує гіроскоп осі конуса", "deg/h"),
            Quantity("epsilon_1", "дрейф алгоритму з одним приростом на крок", "deg/h"),
            Quantity("epsilon_2", "дрейф алгоритму з двома приростами на крок", "deg/h"),
        ),
        answers="tasks_5_4.csv",
        answers_source="gyrolab",
    ),
)
