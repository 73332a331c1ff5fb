"""Chapter 2: gyroscopic moment, precession and nutation — tasks 2.8–2.13 (practicum, sections 2.1.5–2.3.4).

The kinematics of rotations (tasks 2.1–2.2) lives in :mod:`gyrolab.rotations`.

Examples
--------
>>> from gyrolab import get_task
>>> round(get_task("2.8").solve("1").results["F"].to("N").magnitude)
15503
"""
from __future__ import annotations

import sympy as sp

from .formula import Formula
from .planets import get_planet
from .tables import read_table
from .task import AnswerTable, Calculation, Quantity, Task
from .units import Q_, ureg

__all__ = [
    "TASKS",
    "gyroscopic_moment",
    "nutation_frequency",
    "nutation_frequency_hz",
    "impulse_nutation_amplitude",
    "step_nutation_amplitude",
    "precession_rate",
]

m, r, n, J, J_e, H, Omega, omega, theta_m, T, M, l, F, dt, U, phi, lam = sp.symbols(
    "m r n J J_e H Omega omega theta_m T M l F Delta_t U varphi lambda"
)

# --- 2.1.5–2.1.6 and 2.3.3–2.3.4 --------------------------------------------------------------------
rotor_inertia = Formula("J", m * r**2, "kg*m^2", "1.3.2", "момент інерції ротора через радіус інерції")
spin_rate = Formula("Omega", n, "rad/s", "", "кутова швидкість власного обертання (n об/хв)")
spin_momentum = Formula("H", J * Omega, "N*m*s", "2.14", "власний кінетичний момент")
harmonic_rate_max = Formula("omega", 2 * sp.pi * theta_m / T, "rad/s", "", r"найбільша кутова швидкість хитавиці $\vartheta = \vartheta_m\sin(2\pi t/T)$")
turning_rate = Formula("omega", 2 * sp.pi / T, "rad/s", "", "кутова швидкість циркуляції")
gyroscopic_moment = Formula("M_gyr", H * omega, "N*m", "2.17", r"гіроскопічний момент $|\mathbf{H}\times\boldsymbol{\omega}|$, $\mathbf{H}\perp\boldsymbol{\omega}$")
M_gyr = sp.Symbol("M_gyr")
bearing_force = Formula("F", M_gyr / l, "N", "2.3.3", "додаткова сила в кожному підшипнику: пара сил на плечі l")
planet_rate = Formula("U", 2 * sp.pi / T, "rad/s", "", "кутова швидкість власного обертання планети")
horizontal_holding_moment = Formula("M", H * U * sp.sin(phi), "N*m", "2.16", r"момент, що утримує горизонтальний $\mathbf{H}$ (уздовж меридіана): $|\mathbf{U}\times\mathbf{H}| = HU\sin\varphi$")
vertical_holding_moment = Formula("M", H * U * sp.cos(phi), "N*m", "2.16", r"момент, що утримує вертикальний $\mathbf{H}$: $|\mathbf{U}\times\mathbf{H}| = HU\cos\varphi$")
nutation_frequency = Formula("lambda", H / J_e, "rad/s", "2.18", "кутова частота нутації")
nutation_frequency_hz = Formula("f", lam / (2 * sp.pi), "Hz", "2.18", r"частота нутації в герцах, $f = \lambda/2\pi$")
impulse_moment = Formula("M_e_dt", F * l * dt, "N*m*s", "2.3.4", "ударний імпульс моменту сил")
M_e_dt = sp.Symbol("M_e_dt")
impulse_nutation_amplitude = Formula("theta_m", M_e_dt / H, "arcsec", "2.19", "амплітуда нутації після удару")
precession_rate = Formula("omega_pr", M / H, "deg/h", "2.20", "кутова швидкість вимушеної прецесії")
step_nutation_amplitude = Formula("theta_m", M * J_e / H**2, "arcsec", "2.21", "амплітуда нутації після раптово прикладеного моменту")


def _row(filename: str, variant: str) -> tuple[dict, object]:
    table = read_table(filename)
    return table.row("variant", variant), table


def _given(calc: Calculation, table, row, column: str, symbol: str, description: str, unit: str | None = None):
    from .printed import parse_printed

    value = parse_printed(row[column]) * ureg.parse_expression(table.unit(column))
    calc.give(symbol, description, value, unit or str(value.units))


def _solve_bearing_force(filename: str, task_id: str, oscillation: str, variant: str, overrides=None):
    row, table = _row(filename, variant)
    calc = Calculation(overrides)
    _given(calc, table, row, "m", "m", "маса ротора (коліс)", "t")
    _given(calc, table, row, "r", "r", "радіус інерції", "m")
    _given(calc, table, row, "n", "n", "частота обертання", "rpm")
    _given(calc, table, row, "l", "l", "відстань між підшипниками", "m")
    period_column = f"T_{oscillation}"
    if row[period_column] != "—":
        _given(calc, table, row, period_column, "T", "період хитавиці", "s")
        _given(calc, table, row, "theta_m", "theta_m", "амплітуда хитавиці", "deg")
        rate = harmonic_rate_max
        calc.label("motion", "хитавиця")
    else:
        _given(calc, table, row, "T_turn", "T", "період циркуляції", "min")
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
    calc = Calculation(overrides)
    calc.give("T", f"період власного обертання ({planet.name_uk})", planet.rotation_period, "s")
    _given(calc, table, row, "latitude", "varphi", "широта", "deg")
    _given(calc, table, row, "H", "H", "кінетичний момент гіроскопа", "N*m*s")
    calc.apply(planet_rate, "rad/s")
    calc.apply(vertical_holding_moment if vertical else horizontal_holding_moment, "N*m")
    # direction: M = U × H; U = U(cos φ·N + sin φ·Up); H along the meridian (N) or the vertical (Up)
    phi_rad = calc.value("varphi").to("rad").magnitude
    import numpy as np

    u = np.array([0.0, np.cos(phi_rad), np.sin(phi_rad)])  # (E, N, Up)
    h = np.array([0.0, 0.0, 1.0]) if vertical else np.array([0.0, 1.0, 0.0])
    moment = np.cross(u, h)
    calc.label("direction", "Гориз." if abs(moment[2]) < 1e-12 * max(np.linalg.norm(moment), 1e-300) or np.linalg.norm(moment) == 0 else "не горизонтальний")
    return calc.solution(task_id, variant)


def _solve_impulse_nutation(variant: str, overrides=None):
    row, table = _row("tasks_2_12.csv", variant)
    calc = Calculation(overrides)
    _given(calc, table, row, "J", "J", "осьовий момент інерції", "kg*m^2")
    _given(calc, table, row, "J_e", "J_e", "екваторіальний момент інерції", "kg*m^2")
    _given(calc, table, row, "n", "n", "частота обертання ротора", "rpm")
    _given(calc, table, row, "F", "F", "сила удару", "N")
    _given(calc, table, row, "dt", "Delta_t", "тривалість удару", "s")
    _given(calc, table, row, "l", "l", "плече сили від точки підвісу", "m")
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_momentum, "N*m*s")
    calc.apply(nutation_frequency, "rad/s")
    calc.apply(nutation_frequency_hz, "Hz")
    calc.apply(impulse_moment, "N*m*s")
    calc.apply(impulse_nutation_amplitude, "arcsec")
    return calc.solution("2.12", variant)


def _solve_step_nutation(variant: str, overrides=None):
    row, table = _row("tasks_2_13.csv", variant)
    calc = Calculation(overrides)
    _given(calc, table, row, "J", "J", "осьовий момент інерції", "kg*m^2")
    _given(calc, table, row, "J_e", "J_e", "екваторіальний момент інерції", "kg*m^2")
    _given(calc, table, row, "n", "n", "частота обертання ротора", "rpm")
    _given(calc, table, row, "M", "M", "раптово прикладений момент", "N*m")
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_momentum, "N*m*s")
    calc.apply(precession_rate, "deg/h")
    calc.apply(nutation_frequency, "rad/s")
    calc.apply(nutation_frequency_hz, "Hz")
    calc.apply(step_nutation_amplitude, "arcsec")
    return calc.solution("2.13", variant)


def _variants(filename: str) -> tuple[str, ...]:
    return tuple(read_table(filename).column("variant"))


def _labels(filename: str, fmt) -> dict:
    return {row["variant"]: fmt(row) for row in read_table(filename).rows}


def _numeric_task(task_id, title_uk, filename, solver, quantities, label) -> Task:
    return Task(
        id=task_id,
        title_uk=title_uk,
        variants=_variants(filename),
        variant_labels=_labels(filename, label),
        solver=solver,
        quantities=quantities,
        answers=AnswerTable(f"answers_{task_id.replace('.', '_')}.csv", key_column="variant"),
    )


from functools import partial  # noqa: E402

_FORCE = (Quantity("F", "додаткова сила притискання в підшипниках", "N"),)
_HOLD = (Quantity("direction", "напрямок моменту", ""), Quantity("M", "момент, що утримує головну вісь", "N*m"))

TASKS = (
    _numeric_task(
        "2.8", "Турбіна корабля: сила в підшипниках від гіроскопічного моменту", "tasks_2_8.csv",
        partial(_solve_bearing_force, "tasks_2_8.csv", "2.8", "pitch"), _FORCE, lambda r: f"варіант {r['variant']}",
    ),
    _numeric_task(
        "2.9", "Гребні колеса пароплава: сила в підшипниках", "tasks_2_9.csv",
        partial(_solve_bearing_force, "tasks_2_9.csv", "2.9", "roll"), _FORCE, lambda r: f"варіант {r['variant']}",
    ),
    _numeric_task(
        "2.10", "Горизонтальний гіроскоп, нерухомий відносно поверхні планети", "tasks_2_10.csv",
        partial(_solve_holding_moment, "tasks_2_10.csv", "2.10", False), _HOLD,
        lambda r: f"{r['variant']}: {r['planet']}, {r['latitude']}°",
    ),
    _numeric_task(
        "2.11", "Вертикальний гіроскоп, нерухомий відносно поверхні планети", "tasks_2_11.csv",
        partial(_solve_holding_moment, "tasks_2_11.csv", "2.11", True), _HOLD,
        lambda r: f"{r['variant']}: {r['planet']}, {r['latitude']}°",
    ),
    _numeric_task(
        "2.12", "Нутація після ударного імпульсу", "tasks_2_12.csv", _solve_impulse_nutation,
        (Quantity("f", "частота нутації", "Hz"), Quantity("theta_m", "амплітуда нутації", "arcsec")),
        lambda r: f"варіант {r['variant']}",
    ),
    _numeric_task(
        "2.13", "Вимушена прецесія і нутація після раптово прикладеного моменту", "tasks_2_13.csv", _solve_step_nutation,
        (
            Quantity("f", "частота нутації", "Hz"),
            Quantity("theta_m", "амплітуда нутації", "arcsec"),
            Quantity("omega_pr", "кутова швидкість прецесії", "deg/h"),
        ),
        lambda r: f"варіант {r['variant']}",
    ),
)


# --- the practicum's printed matrices and the text errata of chapter 2 -------------------------------
from .errata import register_text_check  # noqa: E402
from .rotations import EULER, KRYLOV, RotationSequence, is_orthogonal, matrix_trig_zero  # noqa: E402


def book_krylov_matrix() -> sp.Matrix:
    """The practicum's matrix (2.20) for the Krylov angles, transcribed as printed."""
    psi, th, ph = KRYLOV.angles
    s, c = sp.sin, sp.cos
    return sp.Matrix(
        [
            [c(th) * c(ph), c(th) * s(ph), s(th)],
            [-c(psi) * s(ph) + s(psi) * c(ph) * s(th), c(psi) * c(ph) + s(psi) * s(ph) * s(th), -s(psi) * c(th)],
            [-s(psi) * s(ph) - c(psi) * c(ph) * s(th), s(psi) * c(ph) - c(psi) * s(ph) * s(th), c(psi) * c(th)],
        ]
    )


def book_euler_matrix() -> sp.Matrix:
    """The practicum's matrix (2.19) for the Euler angles, transcribed as printed."""
    psi, th, ph = EULER.angles
    s, c = sp.sin, sp.cos
    return sp.Matrix(
        [
            [c(th), s(th) * s(ph), s(th) * c(ph)],
            [s(psi) * s(th), c(psi) * c(ph) - s(psi) * s(ph) * c(th), -c(psi) * s(ph) - s(psi) * c(ph) * c(th)],
            [-c(psi) * s(th), s(psi) * c(ph) + c(psi) * s(ph) * c(th), -s(psi) * s(ph) + c(psi) * c(ph) * c(th)],
        ]
    )


@register_text_check("T-2.20")
def _check_krylov_sign() -> str:
    printed = book_krylov_matrix()
    psi, th, ph = KRYLOV.angles
    mirrored = RotationSequence(KRYLOV.axes, (psi, th, -ph)).dcm
    differs = [(i + 1, j + 1) for i in range(3) for j in range(3) if not matrix_trig_zero(sp.Matrix([printed[i, j] - KRYLOV.dcm[i, j]]))]
    assert is_orthogonal(printed) and matrix_trig_zero(printed - mirrored) and differs
    assert matrix_trig_zero(book_euler_matrix() - EULER.dcm)
    return f"(2.20) = A₁(ψ)A₂(ϑ)A₃(−φ); відрізняється від A₁(ψ)A₂(ϑ)A₃(φ) в елементах {', '.join(f'a{i}{j}' for i, j in differs)}; (2.19) збігається"


@register_text_check("T-2.10-unit")
def _check_holding_moment_unit() -> str:
    from .formula import FormulaDimensionError

    value = horizontal_holding_moment.evaluate(H=Q_(1, "N*m*s"), U=Q_(7.29e-5, "rad/s"), varphi=Q_(90, "deg"))
    try:
        Formula("M", horizontal_holding_moment.expr, "N").evaluate(H=Q_(1, "N*m*s"), U=Q_(7.29e-5, "rad/s"), varphi=Q_(90, "deg"))
    except FormulaDimensionError:
        return f"HU sin φ = {value:~P}; як сила (Н) формулу відкинуто системою одиниць"
    raise AssertionError("a moment passed as a force")
