"""Tasks 2.8–2.16: the gyroscopic moment, precession and nutation (practicum, sections 2.1.5–2.3.4).

The formulas of these sections — (2.14) the angular momentum, (2.17) the gyroscopic moment, (2.16) the moment
that holds the main axis fixed relative to a rotating planet, (2.18) the nutation frequency, (2.19) and (2.21)
the nutation amplitudes after an impact and under a suddenly applied moment, (2.20) the forced precession —
are :class:`~gyrolab.core.formula.Formula` objects; tasks 2.8–2.13 solve their variant tables with them.  The
starred tasks 2.14*–2.16* are worked with stated assumptions and set beside observed values
(``data/observed_values.csv``).  Tasks 2.1–2.7 (kinematics) are in :mod:`.rotations` and :mod:`.point`.

Examples
--------
>>> from gyrolab import get_task
>>> round(get_task("2.8").solve("1").results["F"].to("N").magnitude)
15503
"""
from __future__ import annotations

from functools import partial

import numpy as np
import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.derivation import Derivation
from gyrolab.core.formula import Formula
from gyrolab.core.invariants import check
from gyrolab.core.printed import PrintedNumber, parse_printed
from gyrolab.core.tables import read_table
from gyrolab.core.task import AnswerTable, Calculation, Quantity, Task
from gyrolab.core.units import Q_
from gyrolab.core.notation.numbers import reader_text
from gyrolab.core.notation.words import counted
from gyrolab.course.planets import get_planet

__all__ = [
    "TASKS",
    "STARRED_TASKS",
    "gyroscopic_moment",
    "nutation_frequency",
    "nutation_frequency_hz",
    "impulse_nutation_amplitude",
    "step_nutation_amplitude",
    "precession_rate",
    "derive_node_regression",
    "solve_starred",
    "observed",
]

m, r, n, J, J_e, H, Omega, omega, theta_m, T, M, l, F, dt, U, phi, lam = sp.symbols(
    "m r n J J_e H Omega omega theta_m T M l F Delta_t U varphi lambda"
)

# --- 2.1.5–2.1.6 and 2.3.3–2.3.4 --------------------------------------------------------------------
# Domains: masses, lengths, moments of inertia, periods and the rotor's H are positive (the formulas give magnitudes,
# and divide by l, T, J_e, H); amplitudes, the gyroscopic moment and the impact are magnitudes (≥ 0); a spin rate
# and a moment M of (2.20) may have either sign.
_POS = "positive"
_NONNEG = "nonnegative"
rotor_inertia = Formula("J", m * r**2, "kg*m^2", description_uk="момент інерції ротора через радіус інерції", section="1.3.2",
                        domain=(("m", _POS), ("r", _POS)))
spin_rate = Formula("Omega", n, "rad/s", description_uk="кутова швидкість власного обертання ротора")
spin_momentum = Formula("H", J * Omega, "N*m*s", "2.14", "власний кінетичний момент", (("J", _POS),), section="2.1.5")
harmonic_rate_max = Formula("omega", 2 * sp.pi * theta_m / T, "rad/s", description_uk=r"найбільша кутова швидкість хитавиці $\vartheta = \vartheta_m\sin(2\pi t/T)$",
                            domain=(("theta_m", _NONNEG), ("T", _POS)))
turning_rate = Formula("omega", 2 * sp.pi / T, "rad/s", description_uk="кутова швидкість циркуляції", domain=(("T", _POS),))
gyroscopic_moment = Formula("M_gyr", H * omega, "N*m", "2.17", r"гіроскопічний момент $|\mathbf{H}\times\boldsymbol{\omega}|$, $\mathbf{H}\perp\boldsymbol{\omega}$",
                            (("H", _POS), ("omega", _NONNEG)), section="2.1.5")
M_gyr = sp.Symbol("M_gyr")
bearing_force = Formula("F", M_gyr / l, "N", description_uk="додаткова сила в кожному підшипнику — пара сил на плечі l", section="2.3.3",
                        domain=(("M_gyr", _NONNEG), ("l", _POS)))
T_rot = sp.Symbol("T_rot")  # a planet's rotation period, its sidereal day, as in task 1.1
planet_rate = Formula("U", 2 * sp.pi / T_rot, "rad/s", description_uk="кутова швидкість власного обертання планети", domain=(("T_rot", _POS),))
horizontal_holding_moment = Formula("M", H * U * sp.sin(phi), "N*m", "2.16", r"момент, що утримує горизонтальний $\mathbf{H}$ уздовж меридіана, $|\mathbf{U}\times\mathbf{H}|$",
                                    (("H", _POS), ("U", _POS), ("varphi", "latitude")), section="2.1.5")
vertical_holding_moment = Formula("M", H * U * sp.cos(phi), "N*m", "2.16", r"момент, що утримує вертикальний $\mathbf{H}$, $|\mathbf{U}\times\mathbf{H}|$",
                                  (("H", _POS), ("U", _POS), ("varphi", "latitude")), section="2.1.5")
nutation_frequency = Formula("lambda", H / J_e, "rad/s", "2.18", "кутова частота нутації", (("H", _POS), ("J_e", _POS)), section="2.1.6")
nutation_frequency_hz = Formula("f", lam / (2 * sp.pi), "Hz", "2.18", r"частота нутації в герцах, $f = \lambda/2\pi$", (("lambda", _NONNEG),),
                                section="2.1.6")
impulse_moment = Formula("M_e_dt", F * l * dt, "N*m*s", description_uk="ударний імпульс моменту сил", section="2.3.4",
                         domain=(("F", _NONNEG), ("l", _POS), ("Delta_t", _POS)))
M_e_dt = sp.Symbol("M_e_dt")
impulse_nutation_amplitude = Formula("theta_m", M_e_dt / H, "arcsec", "2.19", "амплітуда нутації після удару", (("M_e_dt", _NONNEG), ("H", _POS)),
                                     section="2.1.6")
precession_rate = Formula("omega_pr", M / H, "deg/h", "2.20", "кутова швидкість вимушеної прецесії", (("H", _POS),), section="2.1.6")
step_nutation_amplitude = Formula("theta_m", M * J_e / H**2, "arcsec", "2.21", "амплітуда нутації після раптово прикладеного моменту",
                                  (("M", _NONNEG), ("J_e", _POS), ("H", _POS)), section="2.1.6")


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
    calc.give("T_rot", f"період власного обертання планети ({planet.name_uk})", planet.rotation_period, "s", digits=planet.digits("rotation_period"))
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


def _numeric_task(task_id, title_uk, filename, solver, quantities, label) -> Task:
    return Task(
        id=task_id,
        title_uk=title_uk,
        variants=read_table(filename).variants(),
        variant_labels=read_table(filename).variant_labels(label),
        solver=solver,
        quantities=quantities,
        answers=AnswerTable(f"answers_{task_id.replace('.', '_')}.csv", key_column="variant"),
    )


_FORCE = (Quantity("F", "додаткова сила притискання в підшипниках", "N"),)
_HOLD = (Quantity("direction", "напрям моменту", ""), Quantity("M", "момент, що утримує головну вісь", "N*m"))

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


T_pr, eps, J_ax, J_eq, T_day, T_sun, T_moon, inc = sp.symbols("T_pr epsilon J_ax J_eq T_day T_sun T_moon i")
precession_rate_from_period = Formula("omega_pr", 2 * sp.pi / T_pr, "rad/s", "2.16", "кутова швидкість прецесії", (("T_pr", _POS),), section="2.1.5")
earth_spin_momentum = Formula("H", J_ax * 2 * sp.pi / T_day, "N*m*s", "2.14", "власний кінетичний момент Землі", (("J_ax", _POS), ("T_day", _POS)),
                              section="2.1.5")
omega_pr_sym = sp.Symbol("omega_pr")
precession_moment = Formula("M", omega_pr_sym * H * sp.sin(eps), "N*m", "2.16", r"момент сил, що спричиняє прецесію, $|\boldsymbol\omega_{\text{pr}}\times\mathbf H|$",
                            (("omega_pr", _NONNEG), ("H", _POS), ("epsilon", "axis_angle")), section="2.1.5")
node_regression_period = Formula(
    "T_node", sp.Rational(4, 3) * T_sun**2 / (T_moon * sp.cos(inc)), "year", description_uk="період регресії вузлів місячної орбіти",
    section="2.2.4", task="2.15*", domain=(("T_sun", _POS), ("T_moon", _POS), ("i", "acute")),
)
free_nutation_period = Formula(
    "T_nut", T_day * J_eq / (J_ax - J_eq), "day", description_uk="період вільної нутації відносно тіла Землі",
    section="2.2.4", task="2.16*", domain=(("T_day", _POS), ("J_ax", _POS), ("J_eq", _POS), (J_ax - J_eq, _POS)),  # an oblate body
)


H_dyn = sp.Symbol("H_dyn")
euler_period_from_flattening = Formula(
    "T_Euler", T_day * (1 - H_dyn) / H_dyn, "day", description_uk=r"той самий період за спостережуваним динамічним стисненням $e = (J - J_e)/J$",
    section="2.2.4", task="2.16*", domain=(("T_day", _POS), ("H_dyn", _POS), (1 - H_dyn, _POS)),  # 0 < (J − J_e)/J < 1
)


def period_average(expr, angles) -> sp.Expr:
    """Mean of a trigonometric polynomial over full periods of ``angles``: its constant harmonic.

    With z = e^{iθ} every cos θ, sin θ becomes a Laurent polynomial in z; after expanding, the
    terms free of every z are the mean (all others average to zero over a period).  Exact.

    >>> x = sp.Symbol("x")
    >>> period_average(sp.sin(x) ** 2 + 3 * sp.cos(x), (x,))
    1/2
    """
    zs = sp.symbols(f"_z0:{len(angles)}")
    mapping = {}
    for theta, z in zip(angles, zs):
        mapping[sp.cos(theta)] = (z + 1 / z) / 2
        mapping[sp.sin(theta)] = (z - 1 / z) / (2 * sp.I)
    laurent = sp.expand(sp.expand(expr).xreplace(mapping))
    mean = sum((term for term in sp.Add.make_args(laurent) if not term.has(*zs)), sp.Integer(0))
    return sp.factor(sp.expand(mean))


@disk_cached
def derive_node_regression():
    """2.15*: the Sun's tidal torque on the Moon's orbit, taken as a ring, averaged over the orbit and the year.

    Returns the derivation; its last step is the regression rate (3/4)·n_S²/n_M·cos i, checked by sympy.
    """
    u, lon, i_, r_, m_, nS, nM = sp.symbols("u lambda i r m n_S n_M", positive=True)
    # ecliptic frame; the Moon's orbit plane is tilted by i about the line of nodes (the ecliptic x axis)
    rho = r_ * sp.Matrix([sp.cos(u), sp.sin(u) * sp.cos(i_), sp.sin(u) * sp.sin(i_)])
    s_hat = sp.Matrix([sp.cos(lon), sp.sin(lon), 0])
    tidal = nS**2 * (3 * rho.dot(s_hat) * s_hat - rho)  # G M_S / R³ = n_S² (Kepler's third law)
    torque = m_ * rho.cross(tidal)
    averaged = torque.applyfunc(lambda e: period_average(e, (u, lon)))
    H_ring = m_ * r_**2 * nM
    # the averaged torque lies along the line of nodes (x) and turns the orbit's normal about the ecliptic normal
    check(averaged[1] == 0 and averaged[2] == 0, f"the averaged tidal torque should lie along the line of nodes, got {averaged}")
    rate = sp.cancel(-averaged[0] / (H_ring * sp.sin(i_)))  # a quotient of monomials: cancel is exact, simplify took 0.2 s
    d = Derivation("Прецесія площини місячної орбіти (2.15*)")
    d.step(r"Місяць на орбіті — кільце радіуса $r$; припливна сила Сонця на одиницю маси, $GM_\odot/R^3 = n_\odot^2$", sp.Eq(sp.Symbol(r"\mathbf f"), sp.Symbol(r"n_\odot^2\,(3(\boldsymbol\rho\cdot\hat{\mathbf{s}})\hat{\mathbf{s}} - \boldsymbol\rho)")))
    d.step(r"момент $\bar{\mathbf{M}}$, усереднений за обертом Місяця ($u$) і за роком ($\lambda$), в осях екліптики (вісь $x$ — лінія вузлів)", averaged)
    d.step(r"кінетичний момент кільця $H = m r^2 n_☾$; із закону прецесії $\omega_{\text{pr}} = \bar{M}/(H\sin i)$", sp.Eq(sp.Symbol("omega_pr"), rate))
    d.step("збігається з формулою періоду регресії вузлів", sp.Eq(rate, sp.Rational(3, 4) * nS**2 / nM * sp.cos(i_), evaluate=False), check=True)
    return d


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
        calc.give("T_day", "зоряна доба, період власного обертання Землі", earth.rotation_period, "s", digits=earth.digits("rotation_period"))
        calc.give("epsilon", f"нахил осі до нормалі екліптики ({source})", obliquity, "deg", domain="axis_angle",
                  digits=_observed_digits("earth_obliquity"))
        calc.apply(precession_rate_from_period, "rad/s")
        calc.apply(earth_spin_momentum, "N*m*s")
        calc.apply(precession_moment, "N*m")
        period, psource = observed("earth_precession_period")
        calc.label("direction", "уздовж лінії рівнодення (перпендикулярно до осі Землі й до нормалі екліптики); момент прагне повернути площину екватора до площини екліптики")
        calc.label("observed", f"спостережуваний період прецесії {counted(reader_text(period.magnitude, 'g'), 'рік')} ({psource})")
    elif task_id == "2.15":
        calc.give("T_sun", "період обігу Землі навколо Сонця", earth.orbital_period, "day", digits=earth.digits("orbital_period"))
        calc.give("T_moon", "сидеричний період обігу Місяця, за значенням у секундах з додатка", moon.orbital_period, "day",
                  digits=moon.digits("orbital_period"))
        calc.give("i", "нахил орбіти Місяця до екліптики за умовою задачі, 5°9′", Q_(5 + 9 / 60, "deg"), "deg", domain="acute")
        calc.apply(node_regression_period, "year")
        period, psource = observed("moon_node_period")
        calc.label("observed", f"спостережуваний період {counted(reader_text(period.magnitude, 'g'), 'рік')} ({psource})")
    elif task_id == "2.16":
        calc.give("J_ax", "осьовий момент інерції Землі за умовою задачі", Q_(8.02e37, "kg*m^2"), "kg*m^2")
        calc.give("J_eq", "екваторіальний момент інерції Землі за умовою задачі", Q_(7.97e37, "kg*m^2"), "kg*m^2")
        calc.give("T_day", "зоряна доба, період власного обертання Землі", earth.rotation_period, "s", digits=earth.digits("rotation_period"))
        calc.apply(free_nutation_period, "day")
        flattening, fsource = observed("earth_dynamical_flattening")
        calc.give("H_dyn", f"динамічне стиснення Землі $e = (J - J_e)/J$ за спостереженнями ({fsource})", flattening, "", domain=_POS,
                  digits=_observed_digits("earth_dynamical_flattening"))
        calc.apply(euler_period_from_flattening, "day")
        period, psource = observed("chandler_period")
        calc.label("observed", f"спостережуваний період {counted(reader_text(period.magnitude, 'g'), 'доба')} ({psource})")
    else:
        raise ValueError(f"starred tasks are 2.14, 2.15, 2.16; got {task_id!r}")
    return calc.solution(task_id, "1")


def _starred_task(task_id: str, title_uk: str, quantities) -> Task:
    return Task(
        id=task_id, title_uk=title_uk, variants=("1",), variant_labels={"1": "єдиний варіант"},
        solver=lambda variant, overrides=None, _id=task_id: solve_starred(_id, overrides), quantities=quantities,
    )


STARRED_TASKS = (
    _starred_task("2.14", "Момент, що спричиняє прецесію Землі", (Quantity("M", "момент сил", "N*m"), Quantity("direction", "напрям моменту", ""))),
    _starred_task("2.15", "Період прецесії площини місячної орбіти", (Quantity("T_node", "період прецесії", "year"),)),
    _starred_task("2.16", "Період вільної нутації Землі", (Quantity("T_nut", "період нутації", "day"),)),
)
