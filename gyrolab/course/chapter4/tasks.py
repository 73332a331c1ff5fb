"""Tasks 4.1–4.18 of chapter 4: behaviour of gyroscopic sensing elements (practicum, section 4).

The formulas are in :mod:`gyrolab.course.chapter4.formulas`.  Numeric tasks (4.1, 4.9, 4.10, 4.14)
solve their variant tables; the "how does it change" tasks (4.2–4.8, 4.11–4.18)
are answered by a *symbolic ratio*: the formula after the change divided by the
formula before it, in which every unchanged parameter must cancel (that is
checked), then evaluated from the planet data.  The starred tasks 4.19*–4.20*
are derivations (:mod:`.derivations`).

Examples
--------
>>> from gyrolab import get_task
>>> get_task("4.7").solve("1").labels["T_0"]
'Збільшиться в 12,7 раза'
>>> get_task("4.2").solve("3").labels["omega_2"]
'Зменшиться в 2,5 раза'
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache, partial
from typing import Mapping

import sympy as sp

from gyrolab.core.cache import disk_cached
from gyrolab.core.formula import Formula
from gyrolab.core.invariants import InvariantError
from gyrolab.core.notation.numbers import reader_number, reader_text
from gyrolab.core.notation.symbols import symbol_latex
from gyrolab.core.notation.words import counted
from gyrolab.core.printed import PrintedNumber, change_text, parse_printed
from gyrolab.core.tables import read_table
from gyrolab.core.task import ANY_FINITE, Calculation, Quantity, Task
from gyrolab.core.units import Q_, ureg
from gyrolab.course.chapter2.formulas import planet_rate, spin_momentum, spin_rate
from gyrolab.course.chapter4 import formulas as S
from gyrolab.course.chapter4.derivations import exact_gyropendulum_frequencies
from gyrolab.course.planets import get_planet

__all__ = ["TASKS", "planet_angular_rate", "reference_instrument", "planet_periods"]


# --- 4.1: the gyropendulum's two frequencies ------------------------------------------------------
def give_gyropendulum(calc: Calculation, variant: str) -> None:
    """The given data of table 4.1, variant ``variant``, and the planet's gravity."""
    table = read_table("tasks_4_1.csv")
    row = table.row("variant", variant)
    planet = get_planet(row["planet"])
    calc.give_cell(table, row, "J", "J", "осьовий момент інерції ротора", "kg*m^2")
    calc.give_cell(table, row, "J_e", "J_e", "центральний екваторіальний момент інерції", "kg*m^2")
    calc.give_cell(table, row, "m", "m", "маса гіромаятника", "kg")
    calc.give_cell(table, row, "n", "n", "частота обертання ротора", "rpm")
    calc.give_cell(table, row, "l", "l", "зміщення центра мас від точки підвісу", "cm")
    calc.give(
        "g_pl", f"прискорення вільного падіння {planet.on_uk}", planet.gravity, "m/s^2", digits=planet.digits("gravity")
    )


def _solve_gyropendulum(variant: str, overrides=None):
    calc = Calculation(overrides, task_id="4.1")
    give_gyropendulum(calc, variant)
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_momentum, "N*m*s")
    calc.apply(S.suspension_inertia, "kg*m^2")
    calc.apply(S.gyropendulum_slow_frequency, "rad/s")
    fast = calc.apply(S.gyropendulum_fast_frequency, "rad/s")
    slow = calc.value("omega_1")
    known = {k: calc.value(k) for k in ("H", "m", "g_pl", "l", S.J_ep.name)}
    exact = [f.evaluate(**{p.name: known[p.name] for p in f.parameters}) for f in exact_gyropendulum_frequencies()]
    worst = max(abs(float(a / e) - 1) for a, e in zip((slow, fast), exact))
    calc.label(
        "exact",
        f"точні корені (4.2*), (4.3*) — ω₁ = {reader_text(exact[0].to('rad/s').magnitude, '.6g')}\u00a0рад/с, ω₂ = "
        f"{reader_text(exact[1].to('rad/s').magnitude, '.6g')}\u00a0рад/с; наближені формули відрізняються від них "
        f"щонайбільше на {reader_text(worst, '.1e')} відносно",
    )
    return calc.solution("4.1", variant)


# --- 4.2: the top with m·l² = J_e, l scaled ---------------------------------------------------------
_scale = sp.Symbol("s", positive=True)


@lru_cache(maxsize=None)
def _top_ratio(formula: Formula) -> sp.Expr:
    """Frequency after l → s·l over the frequency before, for a top with m·l² = J_e (a rational function of s:
    cancel and factor give its lowest terms, as simplify would, without simplify's search)."""
    f = formula.expr.subs(S.J_ep, S.suspension_inertia.expr)
    ratio = sp.factor(sp.cancel((f.subs(S.l, _scale * S.l) / f).subs(S.m, S.J_e / S.l**2)))
    if ratio.free_symbols - {_scale}:
        raise InvariantError(f"the ratio {ratio} depends on more than the scale factor")
    return ratio


def _solve_top_scaling(variant: str, overrides=None):
    table = read_table("tasks_4_2.csv")
    row = table.row("variant", variant)
    factor = parse_printed(row["factor"])
    if row["change"] not in ("increase", "decrease"):
        raise ValueError(
            f"tasks_4_2.csv variant {variant}: change must be 'increase' or 'decrease', got {row['change']!r}"
        )
    scale = factor if row["change"] == "increase" else 1 / factor
    words = "збільшено" if row["change"] == "increase" else "зменшено"
    calc = Calculation(overrides, task_id="4.2")
    calc.give(
        "s",
        f"відношення нової відстані l до старої (l {words} в "
        f"{counted(reader_number(PrintedNumber.parse(row['factor']).text), 'раз')})",
        Q_(scale, "dimensionless"),
        "dimensionless",
        domain="positive",
    )
    for name, formula, what in (
        ("omega_1", S.gyropendulum_slow_frequency, "менша"),
        ("omega_2", S.gyropendulum_fast_frequency, "більша"),
    ):
        ratio = Formula(
            name,
            _top_ratio(formula),
            "dimensionless",
            description_uk=f"{what} частота — відношення її значень після зміни й до неї, якщо $ml^2 = J_e$",
            lhs_latex=f"{{{symbol_latex(name)}}}'/{{{symbol_latex(name)}}}",
            **formula.citation,
        )
        calc.label(name, change_text(calc.apply(ratio).magnitude))
    return calc.solution("4.2", variant)


# --- the "how does it change" tasks -----------------------------------------------------------------
def planet_angular_rate(planet):
    """ω_pl = 2π/T of a planet's rotation, by the same formula as chapter 2's holding moment (2.10–2.11)."""
    return planet_rate.evaluate(T_rot=planet.rotation_period)


#: Planet data a formula may use: symbol → (what — «{on}» is «на Місяці», «{of}» «Місяця» —, how to get it from a
#: Planet, its unit, the table's field for its digits).
PLANET_SYMBOLS = {
    "g_pl": ("прискорення вільного падіння {on}", lambda p: p.gravity, "m/s^2", "gravity"),
    "omega_pl": ("кутова швидкість власного обертання {of}", planet_angular_rate, "rad/s", None),
    "R_pl": ("радіус {of}", lambda p: p.radius, "km", "radius"),
    "rho_pl": ("середня густина {of}", lambda p: p.mean_density, "kg/m^3", "mean_density"),
}


def _planet_symbol(name: str, planet) -> sp.Symbol:
    """A planet datum's symbol in a "how does it change" task: ``g_pl_earth``, ``g_pl_moon`` — a Python name a student's
    notebook can use; the book writes the Earth's as the formula's own g_pl and the Moon's primed, g′_pl, as the ratio
    of the answers is written T′/T (the table of symbols)."""
    return sp.Symbol(f"{name}_{planet.id}")


def planet_symbol_values(planet) -> dict:
    """``{symbol: (description, quantity, display unit, digits)}`` of one planet's data."""
    return {
        _planet_symbol(name, planet): (
            what.format(on=planet.on_uk, of=planet.of_uk),
            get(planet),
            unit,
            planet.digits(field) if field else None,
        )
        for name, (what, get, unit, field) in PLANET_SYMBOLS.items()
    }


@dataclass(frozen=True)
class Change:
    """One answer of a "how does it change" task: a quantity given by a formula, before and after a change.

    Parameters
    ----------
    result : str
        Name of the result (the ratio new/old).
    label_uk : str
        What it is, e.g. «період власних коливань».
    formula : Formula
        The formula of the quantity (a frequency for ``period=True``).
    period : bool
        The task asks about the period ``2π/ω`` rather than the frequency ω.
    fixed : mapping
        Substitutions that state the task's conditions (``{"V_E": 0}``: a fixed base).
    reason_uk : str
        One sentence: why it changes this way.
    """

    result: str
    label_uk: str
    formula: Formula
    period: bool = False
    fixed: Mapping[str, object] = field(default_factory=dict)
    reason_uk: str = ""


def change_ratio(
    change: Change, scale: Mapping[str, object] | None = None, planets: tuple[str, str] | None = None
) -> sp.Expr:
    """The symbolic ratio new/old of ``change``'s quantity.

    ``scale`` multiplies parameters (``{"H": 1/2}``); ``planets`` = (from, to) moves
    the instrument: every planet datum of the formula is replaced by that
    planet's.  Every other parameter must cancel, otherwise the answer would
    depend on data the task does not give.

    Examples
    --------
    >>> change_ratio(Change("T", "період", S.two_degree_compass_frequency, period=True), planets=("earth", "moon"))
    sqrt(omega_pl_earth)/sqrt(omega_pl_moon)
    """
    expr = change.formula.expr.subs({sp.Symbol(k): v for k, v in change.fixed.items()})
    before, after = expr, expr
    allowed = set()
    if planets is not None:
        old, new = (get_planet(p) for p in planets)
        for name in PLANET_SYMBOLS:
            s = sp.Symbol(name)
            before, after = before.subs(s, _planet_symbol(name, old)), after.subs(s, _planet_symbol(name, new))
            allowed |= {_planet_symbol(name, old), _planet_symbol(name, new)}
    if scale:
        after = after.subs({sp.Symbol(k): v * sp.Symbol(k) for k, v in scale.items()}, simultaneous=True)
    # physical parameters are positive: that lets sqrt(γρ₁)/sqrt(γρ₂) cancel γ
    positive = {s: sp.Symbol(s.name, positive=True) for s in (before.free_symbols | after.free_symbols)}
    ratio = sp.simplify((after / before).xreplace(positive))
    ratio = sp.powsimp(sp.simplify(1 / ratio) if change.period else ratio, force=True)
    ratio = ratio.xreplace({v: k for k, v in positive.items()})
    leftover = ratio.free_symbols - allowed
    if leftover:
        raise ValueError(
            f"the ratio for {change.result} still depends on {', '.join(sorted(map(str, leftover)))}: "
            "the task does not fix them, so say how they change (scale) or hold them (fixed)"
        )
    return ratio


def _ratio_latex(change: Change) -> str:
    r"""``T'/T`` or ``\omega_1'/\omega_1``: the left-hand side of a ratio new/old."""
    base = "T" if change.period else symbol_latex(change.result)
    return f"{{{base}}}'/{{{base}}}"


@dataclass(frozen=True)
class ChangeTask:
    """A qualitative task: one scenario (a scale of parameters and/or a move between planets) and its answers."""

    id: str
    title_uk: str
    scenario_uk: str
    changes: tuple[Change, ...]
    scale: Mapping[str, object] = field(default_factory=dict)
    planets: tuple[str, str] | None = None

    def solve(self, variant: str = "1", overrides=None):
        calc = Calculation(overrides, task_id=self.id)
        calc.label("scenario", self.scenario_uk)
        values = {}
        if self.planets is not None:
            for p in self.planets:
                values.update(planet_symbol_values(get_planet(p)))
        given = set()
        registered = any(t is self for t in CHANGE_TASKS)  # the book's own task: its ratios are kept on disk
        for index, ch in enumerate(self.changes):
            ratio = _task_change_ratio(self.id, index) if registered else change_ratio(ch, self.scale, self.planets)
            for s in sorted(ratio.free_symbols, key=str):
                if s.name not in given:
                    what, q, unit, digits = values[s]
                    calc.give(
                        s.name, what, q, unit, digits=digits
                    )  # planet data: g, R, ρ, ω_pl — positive by their kind
                    given.add(s.name)
            what = "періодів" if ch.period else "значень"
            value = calc.apply(
                Formula(
                    ch.result,
                    ratio,
                    "dimensionless",
                    description_uk=f"{ch.label_uk} — відношення {what} після зміни й до неї",
                    lhs_latex=_ratio_latex(ch),
                    **ch.formula.citation,
                )
            )
            calc.label(ch.result, change_text(float(value.magnitude)))
            if ch.reason_uk:
                calc.label(f"{ch.result}_reason", ch.reason_uk)
        return calc.solution(self.id, variant)

    def task(self) -> Task:
        quantities = []
        for ch in self.changes:
            quantities += [Quantity(ch.result, ch.label_uk, ""), Quantity(f"{ch.result}_reason", "чому", "")]
        return Task(
            id=self.id,
            title_uk=self.title_uk,
            variants=("1",),
            variant_labels={"1": "єдиний варіант"},
            solver=lambda variant, overrides=None: self.solve(variant, overrides),
            quantities=tuple(quantities),
        )


@disk_cached
def _task_change_ratio(task_id: str, index: int) -> sp.Expr:
    """:func:`change_ratio` of change ``index`` of the book's qualitative task ``task_id`` (kept on disk:
    simplify is slow).

    Raises
    ------
    KeyError
        If no qualitative task has that id, or it has no change ``index``.
    """
    tasks = {t.id: t for t in CHANGE_TASKS}
    if task_id not in tasks or not 0 <= index < len(tasks[task_id].changes):
        raise KeyError(f"no change {index!r} of a qualitative task {task_id!r}; tasks: {', '.join(tasks)}")
    task = tasks[task_id]
    return change_ratio(task.changes[index], task.scale, task.planets)


_EARTH_MOON = ("earth", "moon")
_HALF = sp.Rational(1, 2)
_PENDULUM_POSITIVE = (("m", "positive"), ("g_pl", "positive"), ("l", "positive"))
_DRY_FRICTION_ERROR = Formula(
    "delta",
    sp.Symbol("M_f") / (S.m * S.g_pl * S.l),
    "rad",
    description_uk=r"застійна зона від моменту сухого тертя $M_f$: маятниковий момент $mgl\,\delta$ має його "
    r"переважити",
    section="4.2.2",
    domain=(*_PENDULUM_POSITIVE, ("M_f", "nonnegative")),
)
_COULOMB_FRICTION_ERROR = Formula(
    "delta",
    sp.Symbol("f_r") * S.m * S.g_pl / (S.m * S.g_pl * S.l),
    "rad",
    description_uk=r"те саме, якщо тертя кулонове: $M_f = f\,r\,mg$ пропорційний навантаженню на опори",
    section="4.2.2",
    domain=(("l", "positive"), ("f_r", "nonnegative")),  # m·g cancels
)
_ELASTIC_DRIFT_FOR_H = Formula(
    "alpha_dot",
    S.elastic_drift_overload.expr,
    "rad/s",
    "4.12",
    "дрейф від пружного дисбалансу",
    S.elastic_drift_overload.domain,
    section="4.1.2",
)

CHANGE_TASKS = (
    ChangeTask(
        "4.3",
        "Гіромаятник: кутову швидкість власного обертання зменшено вдвічі",
        "Ω → Ω/2, отже H = JΩ → H/2",
        (
            Change(
                "omega_1",
                "менша частота ω₁",
                S.gyropendulum_slow_frequency,
                reason_uk="ω₁ = mgl/H обернено пропорційна H.",
            ),
            Change(
                "omega_2", "більша частота ω₂", S.gyropendulum_fast_frequency, reason_uk="ω₂ = H/J′ₑ пропорційна H."
            ),
        ),
        scale={"H": _HALF},
    ),
    ChangeTask(
        "4.4",
        "Гіротахометр перенесено із Землі на Місяць",
        "той самий прилад на Місяці",
        (
            Change(
                "T_0",
                "період власних коливань",
                S.rate_gyro_frequency,
                period=True,
                reason_uk="ω₀ = √(c/J₁) залежить лише від жорсткості пружини й моменту інерції, а не від планети.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.5",
        "Гіромаятник перенесено на Місяць",
        "той самий прилад на Місяці",
        (
            Change(
                "omega_1",
                "менша частота ω₁",
                S.gyropendulum_slow_frequency,
                reason_uk="маятниковий момент mgl пропорційний прискоренню вільного падіння.",
            ),
            Change(
                "omega_2",
                "більша частота ω₂",
                S.gyropendulum_fast_frequency,
                reason_uk="нутаційна частота H/J′ₑ від прискорення вільного падіння не залежить.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.6",
        "Період Шулера на Місяці і на Землі",
        "гірокомпас на Місяці замість Землі",
        (
            Change("T_Sh", "період Шулера (через g і R)", S.schuler_frequency, period=True, reason_uk="T = 2π√(R/g)."),
            Change(
                "T_Sh_rho",
                "період Шулера (через густину)",
                S.schuler_frequency_from_density,
                period=True,
                reason_uk="T = √(3π/(γρ)) залежить лише від середньої густини планети.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.7",
        "Маятниковий гірокомпас перенесено на Місяць",
        "той самий прилад на тій самій широті Місяця",
        (
            Change(
                "T_0",
                "період власних коливань",
                S.pendulous_compass_frequency,
                period=True,
                reason_uk=r"$\omega_0^2 ∝ g_{\text{pl}}\omega_{\text{pl}}$: на Місяці менші і прискорення вільного "
                r"падіння, і кутова швидкість обертання.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.8",
        "Двоступеневий гірокомпас перенесено на Місяць",
        "той самий прилад на тій самій широті Місяця",
        (
            Change(
                "T_0",
                "період власних коливань",
                S.two_degree_compass_frequency,
                period=True,
                reason_uk=r"$\omega_0^2 ∝ \omega_{\text{pl}}$: напрямний момент дає лише обертання планети.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.11",
        "Гіромаятник на нерухомій основі на екваторі: Земля → Місяць",
        "нерухома основа (V = 0) на екваторі Місяця",
        (
            Change(
                "beta^*",
                "відхилення на південь",
                S.gyropendulum_south_error,
                fixed={"V_E": 0, "V_N": 0, "varphi_g": 0},
                reason_uk=r"$\beta^* = -H\omega_{\text{pl}}/(m g_{\text{pl}} l)$: відношення "
                r"$\omega_{\text{pl}}/g_{\text{pl}}$ на Місяці менше, ніж на Землі.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.12",
        "Гіромаятник, що швидко рухається на північ по екватору: Земля → Місяць",
        r"та сама швидкість $V_N$ на екваторі Місяця",
        (
            Change(
                "alpha^*",
                "відхилення на схід (від руху)",
                S.gyropendulum_east_error,
                reason_uk=r"$\alpha^* = -HV_N/(m g_{\text{pl}} l R_{\text{pl}})$: на Місяці менші і $g_{\text{pl}}$, і "
                r"$R_{\text{pl}}$ (поки кут $\alpha^*$ малий).",
            ),
            Change(
                "beta^*",
                "відхилення на південь (від обертання планети)",
                S.gyropendulum_south_error,
                fixed={"V_E": 0, "varphi_g": 0},
                reason_uk="як у задачі 4.11: рух на північ цієї складової не змінює.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.13",
        "Дрейф від пружного дисбалансу, якщо швидкість ротора вдвічі менша",
        "Ω → Ω/2, отже H → H/2",
        (
            Change(
                "alpha_dot", "швидкість дрейфу", _ELASTIC_DRIFT_FOR_H, reason_uk="дрейф (4.12) обернено пропорційний H."
            ),
        ),
        scale={"H": _HALF},
    ),
    ChangeTask(
        "4.15",
        "Швидкісна похибка гірокомпаса під час руху на північ: Земля → Місяць",
        r"та сама швидкість $V_N$ і широта на Місяці",
        (
            Change(
                "beta^*",
                "швидкісна похибка",
                S.compass_velocity_error,
                reason_uk=r"$\beta^* = -V_N/(R_{\text{pl}}\omega_{\text{pl}}\cos\varphi)$: швидкість точки поверхні "
                r"від обертання планети, "
                r"$R_{\text{pl}}\omega_{\text{pl}}\cos\varphi$, на Місяці набагато менша. Але (4.16) — лише "
                r"перший член точного закону "
                r"$\beta^* = -\operatorname{arctg}(V_N/(R_{\text{pl}}\omega_{\text{pl}}\cos\varphi))$, і це "
                r"відношення правильне лише для "
                r"швидкостей $V_N \ll R_{\text{pl}}\omega_{\text{pl}}\cos\varphi$ на обох планетах. На "
                r"Місяці ця швидкість — "
                "кілька метрів за секунду: для корабельних швидкостей похибка там уже не мала, за точним "
                "законом наближається "
                "до 90°, і зростає вона набагато менше, ніж у знайдене число разів.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.16",
        "Похибка двоступеневого гірокомпаса від хитавиці: Земля → Місяць",
        "та сама хитавиця і широта на Місяці",
        (
            Change(
                "beta_mean",
                "похибка від хитавиці",
                S.compass_rolling_error,
                reason_uk=r"похибка (4.18) обернено пропорційна $\omega_{\text{pl}}$.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.17",
        "Похибка гіромаятника від сухого тертя: Земля → Місяць",
        "той самий прилад на Місяці",
        (
            Change(
                "delta",
                "застійна зона (тертя не залежить від навантаження)",
                _DRY_FRICTION_ERROR,
                reason_uk="момент тертя той самий, а маятниковий момент mgl, що йому протидіє, на Місяці менший.",
            ),
            Change(
                "delta_coulomb",
                "застійна зона (кулонове тертя)",
                _COULOMB_FRICTION_ERROR,
                reason_uk="якщо тертя пропорційне вазі, обидва моменти зменшуються однаково.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
    ChangeTask(
        "4.18",
        "Похибка двоступеневого гірокомпаса від вертикального моменту: Земля → Місяць",
        "той самий момент і широта на Місяці",
        (
            Change(
                "beta^*",
                "похибка від моменту",
                S.compass_moment_error,
                reason_uk=r"похибка (4.17) обернено пропорційна $\omega_{\text{pl}}$.",
            ),
        ),
        planets=_EARTH_MOON,
    ),
)


# --- 4.9: maximum drift from elastic unbalance ------------------------------------------------------
overload_x = Formula(
    "n_Xm",
    S.n_m * sp.cos(sp.pi / 4),
    "dimensionless",
    "4.12",
    "складова перевантаження уздовж осі X у разі вібрації під 45°",
    (("n_m", "nonnegative"),),
    section="4.1.2",
)
overload_z = Formula(
    "n_Zm",
    S.n_m * sp.sin(sp.pi / 4),
    "dimensionless",
    "4.12",
    "складова перевантаження уздовж осі Z",
    (("n_m", "nonnegative"),),
    section="4.1.2",
)
drift_rate_magnitude = Formula(
    "omega_dr",
    sp.Abs(sp.Symbol("alpha_dot")),
    "deg/h",
    "4.12",
    "найбільша швидкість дрейфу за модулем",
    section="4.1.2",
)


def _solve_elastic_drift(variant: str, overrides=None):
    table = read_table("tasks_4_9.csv")
    row = table.row("variant", variant)
    earth = get_planet("earth")
    calc = Calculation(overrides, task_id="4.9")
    calc.give_cell(table, row, "J", "J", "осьовий момент інерції ротора", "kg*m^2")
    calc.give_cell(table, row, "m", "m", "маса рухомої частини", "kg")
    calc.give_cell(table, row, "n", "n", "частота обертання ротора", "rpm")
    calc.give_cell(table, row, "c_X", "c_X", "жорсткість уздовж X", "N/m")
    calc.give_cell(table, row, "c_Z", "c_Z", "жорсткість уздовж Z", "N/m")
    calc.give(
        "g",
        "прискорення вільного падіння на Землі, у земних g вимірюють перевантаження",
        earth.gravity,
        "m/s^2",
        digits=earth.digits("gravity"),
    )
    calc.give(
        "n_m",
        r"амплітуда перевантаження — у таблиці її немає, беремо 1 (дрейф пропорційний $n_m^2$)",
        Q_(1, "dimensionless"),
        "dimensionless",
        domain="nonnegative",
    )
    calc.apply(spin_rate, "rad/s")
    calc.apply(spin_momentum, "N*m*s")
    calc.apply(overload_x)
    calc.apply(overload_z)
    calc.apply(S.elastic_drift_overload, "deg/h")
    calc.apply(drift_rate_magnitude, "deg/h")
    calc.label("planet", f"від планети ({row['planet']}) відповідь не залежить: перевантаження відлічують у земних g")
    return calc.solution("4.9", variant)


# --- 4.10 and 4.14: the gyrocompass's velocity error --------------------------------------------------
def _solve_velocity_error(task_id: str, variant: str, overrides=None):
    earth = get_planet("earth")
    calc = Calculation(overrides, task_id=task_id)
    # V_N may be zero (at rest) or negative (a course to the south); the latitude must be off the poles, (4.16) divides
    # by cos φ
    calc.give(
        "V_N",
        r"швидкість корабля курсом точно на північ, за якого $V_N$ найбільша",
        Q_(60, "km/h"),
        "km/h",
        domain=ANY_FINITE,
    )
    calc.give("varphi_g", "широта", Q_(60, "deg"), "deg", domain="off_pole")
    calc.give("R_pl", "радіус Землі", earth.radius, "km", digits=earth.digits("radius"))
    calc.give("omega_pl", "кутова швидкість власного обертання Землі", planet_angular_rate(earth), "rad/s")
    calc.apply(S.compass_velocity_error, "deg")
    return calc.solution(task_id, variant)


# --- reference instrument and the periods that matter, per planet -----------------------------------
@lru_cache(maxsize=None)
def reference_instrument() -> dict:
    """The reference instrument of ``data/reference_instrument.csv`` as quantities by symbol."""
    table = read_table("reference_instrument.csv")
    return {
        row["symbol"]: (parse_printed(row["value"]) * ureg.parse_expression(row["unit"]), row["what"])
        for row in table.rows
    }


def planet_periods(planet_id: str) -> dict:
    """Schuler period and the reference instrument's natural periods on one planet (quantities of time)."""
    planet = get_planet(planet_id)
    ref = {k: v for k, (v, _) in reference_instrument().items()}
    H = spin_momentum.evaluate(J=ref["J"], Omega=spin_rate.evaluate(n=ref["n"]))
    J_ep = S.suspension_inertia.evaluate(J_e=ref["J_e"], m=ref["m"], l=ref["l"])
    omega_pl = planet_angular_rate(planet)
    frequencies = {
        "schuler": S.schuler_frequency.evaluate(g_pl=planet.gravity, R_pl=planet.radius),
        "pendulous_compass": S.pendulous_compass_frequency.evaluate(
            m=ref["m"], g_pl=planet.gravity, l=ref["l"], omega_pl=omega_pl, varphi=ref["varphi"], H=H
        ),
        "two_degree_compass": S.two_degree_compass_frequency.evaluate(
            H=H, omega_pl=omega_pl, varphi=ref["varphi"], J_1=ref["J_1"]
        ),
        "gyropendulum_slow": S.gyropendulum_slow_frequency.evaluate(m=ref["m"], g_pl=planet.gravity, l=ref["l"], H=H),
        "gyropendulum_fast": S.gyropendulum_fast_frequency.evaluate(H=H, **{S.J_ep.name: J_ep}),
    }
    return {k: 2 * math.pi * ureg.rad / w for k, w in frequencies.items()}


# --- the tasks ---------------------------------------------------------------------------------------
_FREQUENCIES = (
    Quantity("omega_1", "менша частота ω₁ (4.2)", "1/s"),
    Quantity("omega_2", "більша частота ω₂ (4.3)", "1/s"),
)


def _scaling_label(row: dict) -> str:
    """A variant of task 4.2 in words: «1: l зменшено в 2 рази» («÷» means a range in Ukrainian technical writing)."""
    done = "збільшено" if row["change"] == "increase" else "зменшено"
    return f"{row['variant']}: l {done} в {counted(reader_number(PrintedNumber.parse(row['factor']).text), 'раз')}"


TASKS = (
    Task.from_table(
        "4.1",
        "Частоти власних коливань гіромаятника",
        "tasks_4_1.csv",
        _solve_gyropendulum,
        _FREQUENCIES,
        label=lambda r: f"{r['variant']}: {r['planet']}, n = {r['n']} об/хв",
        answers="answers_4_1.csv",
    ),
    Task.from_table(
        "4.2",
        "Дзига з ml² = Jₑ: відстань центра мас змінено",
        "tasks_4_2.csv",
        _solve_top_scaling,
        (Quantity("omega_1", "менша частота ω₁", ""), Quantity("omega_2", "більша частота ω₂", "")),
        label=_scaling_label,
        answers="answers_4_2.csv",
        former_label=lambda r: f"{r['variant']}: l {'×' if r['change'] == 'increase' else '÷'} {r['factor']}",
    ),
    *(ct.task() for ct in CHANGE_TASKS if ct.id in ("4.3", "4.4", "4.5", "4.6", "4.7", "4.8")),
    Task.from_table(
        "4.9",
        "Найбільший дрейф від моменту пружного дисбалансу",
        "tasks_4_9.csv",
        _solve_elastic_drift,
        (Quantity("omega_dr", r"найбільша швидкість дрейфу за $n_m = 1$", "deg/h"),),
        label=lambda r: f"{r['variant']}: {r['planet']}, n = {r['n']} об/хв",
    ),
    Task(
        id="4.10",
        title_uk="Найбільша швидкісна похибка гірокомпаса",
        variants=("1",),
        variant_labels={"1": "60 км/год, φ = 60°"},
        solver=partial(_solve_velocity_error, "4.10"),
        quantities=(Quantity("beta^*", "швидкісна похибка", "deg"),),
    ),
    *(ct.task() for ct in CHANGE_TASKS if ct.id in ("4.11", "4.12", "4.13")),
    Task(
        id="4.14",
        title_uk="Найбільша швидкісна похибка гірокомпаса (повторює 4.10)",
        variants=("1",),
        variant_labels={"1": "60 км/год, φ = 60°"},
        solver=partial(_solve_velocity_error, "4.14"),
        quantities=(Quantity("beta^*", "швидкісна похибка", "deg"),),
    ),
    *(ct.task() for ct in CHANGE_TASKS if ct.id in ("4.15", "4.16", "4.17", "4.18")),
)
