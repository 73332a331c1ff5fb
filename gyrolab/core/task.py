"""The task spine: a task, its variants, a worked solution and the printed answers.

Every numbered task of the practicum is a :class:`Task`.  Its variants come
from a data table; ``solve(variant)`` returns a :class:`Solution` with the given
data, the steps (formula → substitution → result, with units) and the results.
Where the book prints answers, :meth:`Task.printed_answers` reads them from
``gyrolab/data``: they are used only to compare.

Examples
--------
>>> from gyrolab import get_task
>>> sol = get_task("1.1").solve("earth")
>>> sol.results["T_m"]
<Quantity(2.00645..., 'second')>
>>> get_task("1.1").solve("pluto")
Traceback (most recent call last):
...
ValueError: task 1.1 has no variant 'pluto'; choose one of: mercury, venus, earth, moon, mars, jupiter, saturn, uranus,
neptune
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable, Mapping

import numpy as np
import pint
import sympy as sp

from gyrolab.core.formula import DOMAIN_RULES, Formula, all_finite
from gyrolab.core.notation.numbers import quantity_latex, quantity_text, reader_latex, significant
from gyrolab.core.notation.symbols import symbol, symbol_latex
from gyrolab.core.notation.units import unit_latex, unit_text
from gyrolab.core.printed import PrintedNumber, parse_answer
from gyrolab.core.tables import Table, read_table
from gyrolab.core.units import ureg

__all__ = [
    "Given",
    "Step",
    "Solution",
    "Calculation",
    "Quantity",
    "Task",
    "AnswerTable",
    "Curves",
    "symbolic_solver",
    "ANY_FINITE",
]


@dataclass(frozen=True)
class Given:
    r"""One given datum of a task: symbol, what it is, and its value — written with the digits its source gives.

    ``digits`` is the number of significant digits the task's table prints the datum with (``"0,05"``: one,
    ``"30 000"``: five); a datum the task states exactly (``None``) is written with at most four, trailing zeros
    dropped.  ``exact`` is a value the task states as a fraction (``"4/7"``), written so.

    >>> from gyrolab.core.units import Q_
    >>> Given("l", "плече сили", Q_(5, "cm"), "m", digits=1).text(), Given("kappa", "коефіцієнт", Q_(0.4, "")).latex()
    ('l = 0,05\xa0м', '\\kappa = 0{,}4')
    >>> (
    ...     Given("k", "частка", Q_(4 / 7, ""), exact="4/7").latex(),
    ...     Given("Delta_t", "тривалість", Q_(1e-3, "s"), "s", digits=1).text(),
    ... )
    ('k = \\frac{4}{7}', 'Δt = 1·10⁻³\xa0с')
    """

    symbol: str
    description_uk: str
    value: pint.Quantity
    display_unit: str | None = None
    digits: int | None = None
    exact: str = ""

    def _shown(self) -> pint.Quantity:
        return self.value.to(self.display_unit) if self.display_unit else self.value

    def value_latex(self) -> str:
        """The datum's value (and unit) in TeX, as the worked solution's «Дано» writes it."""
        if self.exact:
            numerator, _, denominator = self.exact.partition("/")
            number = rf"\frac{{{numerator}}}{{{denominator}}}" if denominator else self.exact
            unit = unit_latex(self._shown().units)
            return number + (rf"\ {unit}" if unit else "")
        return quantity_latex(self._shown(), digits=self.digits, trim=self.digits is None)

    def value_text(self) -> str:
        """The datum's value (and unit) as plain text."""
        if self.exact:
            unit = unit_text(self._shown().units)
            return self.exact + (f"\u00a0{unit}" if unit else "")
        return quantity_text(self._shown(), digits=self.digits, trim=self.digits is None)

    def latex(self) -> str:
        """``symbol = value`` in TeX."""
        return f"{symbol_latex(self.symbol)} = {self.value_latex()}"

    def text(self) -> str:
        """``symbol = value`` as plain text (the book's symbol in Unicode)."""
        return f"{symbol(self.symbol).text} = {self.value_text()}"


@dataclass(frozen=True)
class Step:
    """One step of a worked solution: the formula, its substitution, the result."""

    formula: Formula
    values: Mapping[str, pint.Quantity]
    result: pint.Quantity
    display_unit: str | None = None

    def latex(self, written: Mapping | None = None) -> str:
        r"""The step in TeX: formula = substitution = result, every number as a reader writes it.

        ``written`` says how the solution writes each value (:meth:`Solution.written`; see
        :meth:`~gyrolab.core.formula.Formula.substitution_latex`).  A formula that is one of its parameters under
        another name is a conversion.  One whose factor is a simple multiple of π (об/хв to рад/с) is written as the
        equation of numerical values the textbooks write, «Ω = πn/30 = π·30 000/30 = 3142 рад/с» (n the number of об/хв)
        — never «Ω = n», which reads as a false equality of the numbers; another shows the value in its own unit, then
        in the result's; one in the same unit, once.

        >>> import sympy as sp
        >>> from gyrolab.core.units import Q_
        >>> spin = Formula("Omega", sp.Symbol("n"), "rad/s")
        >>> print(Step(spin, {"n": Q_(30000, "rpm")}, Q_(30000, "rpm").to("rad/s")).latex({"n": ("rpm", 5, False)}))
        \Omega = \frac{\pi n}{30} = \frac{\pi \cdot 30\,000}{30} = 3142\ \text{рад}/\text{с}
        >>> print(
        ...     Step(Formula("r", sp.Symbol("s"), ""), {"s": Q_(0.5, "")}, Q_(0.5, "")).latex({"s": (None, None, True)})
        ... )
        r = s = 0{,}5
        """
        f = self.formula
        if not f.parameters:  # a number: nothing to substitute
            return f"{f.latex()}"
        result = quantity_latex(self.result, self.display_unit)
        if f.expr in f.parameters:  # the formula is one of its parameters: a conversion of units, or none
            numerical = self._numerical_value_latex(written or {}, result)
            if numerical:
                return f"{f.lhs_latex or symbol_latex(f.symbol)} = {numerical}"
            return f"{f.latex()} = {self._conversion_latex(written or {}, result)}"
        return f"{f.latex()} = {f.substitution_latex(self.values, written)} = {result}"

    def numerical_value_formula(self) -> sp.Expr | None:
        """For a conversion by a multiple of π (об/хв to рад/с), the equation of numerical values it stands for —
        ``pi*n/30`` — else None.

        >>> from gyrolab.core.units import Q_
        >>> Step(
        ...     Formula("Omega", sp.Symbol("n"), "rad/s"), {"n": Q_(30, "rpm")}, Q_(30, "rpm").to("rad/s")
        ... ).numerical_value_formula()
        pi*n/30
        """
        f = self.formula
        if not f.parameters or f.expr not in f.parameters:
            return None
        target = self.result.to(self.display_unit) if self.display_unit else self.result
        ratio = self._pi_ratio(self.values[f.expr.name], target)
        return None if ratio is None else ratio * sp.pi * f.expr

    def _pi_ratio(self, value, target):
        """The factor of a conversion from ``value``'s unit to ``target``'s over π, as a fraction p/q, or None."""
        factor = ureg.Quantity(1, value.units).to(target.units).magnitude
        if abs(factor - 1) < 1e-12:
            return None
        ratio = sp.nsimplify(factor / math.pi, rational=True, tolerance=1e-12)
        return ratio if ratio.is_Rational and ratio.q <= 360 and abs(ratio.p) <= 360 else None

    def _numerical_value_latex(self, written: Mapping, result: str) -> str:
        r"""``\frac{\pi n}{30} = \frac{\pi \cdot 30\,000}{30} = …`` for a conversion by a multiple of π, else ``""``."""
        name = self.formula.expr.name
        unit, digits, trim = written.get(name, (None, None, False))
        value = self.values[name].to(unit) if unit else self.values[name]
        target = self.result.to(self.display_unit) if self.display_unit else self.result
        ratio = self._pi_ratio(value, target)
        if ratio is None:
            return ""
        number = reader_latex(significant(float(value.magnitude), digits or 4, trim=trim))
        pi = r"\pi" if ratio.p == 1 else rf"{ratio.p}\pi"

        def written_as(operand: str, joint: str) -> str:
            top = f"{pi}{joint}{operand}"
            return top if ratio.q == 1 else rf"\frac{{{top}}}{{{ratio.q}}}"

        times = r" \cdot "
        return f"{written_as(symbol_latex(name), ' ')} = {written_as(number, times)} = {result}"

    def _conversion_latex(self, written: Mapping, result: str) -> str:
        name = self.formula.expr.name
        unit, digits, trim = written.get(name, (None, None, False))
        value = self.values[name].to(unit) if unit else self.values[name]
        shown = quantity_latex(value, digits=digits, trim=trim)
        target = self.result.to(self.display_unit) if self.display_unit else self.result
        factor = ureg.Quantity(1, value.units).to(target.units).magnitude
        if abs(factor - 1) < 1e-12:
            return shown
        ratio = sp.nsimplify(factor / math.pi, rational=True, tolerance=1e-12)
        if not ratio.is_Rational or ratio.q > 360 or abs(ratio.p) > 360:  # not a simple multiple of π: no factor shown
            return f"{shown} = {result}"
        pi = r"\pi" if ratio.p == 1 else rf"{ratio.p}\pi"
        times = pi if ratio.q == 1 else rf"\frac{{{pi}}}{{{ratio.q}}}"
        number = reader_latex(significant(float(value.magnitude), digits or 4, trim=trim))
        return rf"{shown} = {number} \cdot {times}\ {unit_latex(target.units)} = {result}"


@dataclass(frozen=True)
class Solution:
    """The worked solution of one variant of one task."""

    task_id: str
    variant: str
    given: tuple[Given, ...]
    steps: tuple[Step, ...]
    results: Mapping[str, pint.Quantity]
    labels: Mapping[str, str] = None
    symbolic: Mapping[str, object] = None

    def __post_init__(self):
        for name in ("labels", "symbolic"):  # optional: an empty mapping when not given
            if getattr(self, name) is None:
                object.__setattr__(self, name, {})

    def written(self) -> dict:
        """How the solution writes each value it substitutes, ``name → (unit, digits, trim)``: a given datum in its
        unit with the digits its source gives (:class:`Given`), a result in the unit its step shows, with four."""
        shown = {g.symbol: (g.display_unit, g.digits, g.digits is None) for g in self.given}
        shown.update({s.formula.symbol: (s.display_unit or s.formula.unit, None, False) for s in self.steps})
        return shown

    def result(self, name: str):
        """A result by name: a quantity, or a word for a qualitative result (a direction)."""
        if name in self.results:
            return self.results[name]
        if name in self.labels:
            return self.labels[name]
        raise KeyError(
            f"task {self.task_id} has no result {name!r}; results: {', '.join([*self.results, *self.labels])}"
        )


#: The domain a given datum has by default, by its physical kind (its dimension): (unit, rule of
#: :data:`~gyrolab.core.formula.DOMAIN_RULES`, what it is — for the message).  A kind whose rule is ``None`` — a
#: velocity, a force, a moment, an angular momentum — may be zero or signed in one task and not in another, so its
#: :meth:`Calculation.give` must say which values it may take (``domain=``); so must a datum of no dimension (an angle,
#: a ratio, a count), which matches no kind.
GIVEN_KINDS = (
    ("kg", "positive", "a mass"),
    ("m", "positive", "a length"),
    ("kg*m^2", "positive", "a moment of inertia"),
    ("kg/m^3", "positive", "a density"),
    ("s", "positive", "a period or a duration"),
    ("1/s", "positive", "a rate of rotation"),
    ("m/s^2", "positive", "an acceleration of gravity"),
    ("m^3/(kg*s^2)", "positive", "the gravitational constant"),
    ("N/m", "positive", "a stiffness"),
    ("m/s", None, "a velocity"),
    ("N", None, "a force"),
    ("N*m", None, "a moment of force"),
    ("N*m*s", None, "an angular momentum"),
)

#: ``Calculation.give(..., domain=ANY_FINITE)``: any finite value — the widest domain a given datum may have.
ANY_FINITE = "finite"


def _shown(q: pint.Quantity) -> str:
    """A value as an error message repeats it: at most 80 characters (an integer of 400 digits is cut short)."""
    try:
        text = f"{q:~P}"
    except ValueError:  # an integer too long for str() (more than sys.get_int_max_str_digits() digits)
        text = f"an integer of thousands of digits {q.units:~P}"
    return text if len(text) <= 80 else text[:79] + "…"


def _names(symbols) -> str:
    """Symbols as an error message lists them: each as it is, or quoted when it holds a line break or is long; at most
    five."""
    symbols = list(symbols)
    shown = [s if isinstance(s, str) and s.isprintable() and len(s) <= 60 else f"{s!r:.60}" for s in symbols[:5]]
    return ", ".join(shown + (["…"] if len(symbols) > 5 else []))


@lru_cache(maxsize=None)
def _kind(units) -> tuple:
    """``(default rule, what it is)`` of a datum in ``units`` by :data:`GIVEN_KINDS`; ``(None, "")`` for no kind."""
    one = ureg.Quantity(1, units)
    for unit, rule, what in GIVEN_KINDS:
        if one.is_compatible_with(unit):
            return rule, what
    return None, ""


class Calculation:
    """Builds a :class:`Solution` step by step: each formula's result becomes a value for later ones.

    Every given datum is checked where it enters (:meth:`give`): it must be a finite quantity of the datum's
    dimension, within the datum's domain — declared by the give, or the default of its physical kind
    (:data:`GIVEN_KINDS`: masses, lengths, moments of inertia, densities, periods, rates of rotation, g, γ and
    stiffnesses are positive).  An override (an erratum's hypothesis, a student's "what if") is checked the same
    way, and the error names the task (``task_id``), the symbol, the value and what is allowed.

    Examples
    --------
    >>> import sympy as sp
    >>> from gyrolab.core.units import Q_
    >>> m, v = sp.symbols("m v", positive=True)
    >>> calc = Calculation()
    >>> calc.give("m", "маса", Q_(2, "kg")); calc.give("v", "швидкість", Q_(3, "m/s"), domain="nonnegative")
    >>> calc.apply(Formula("Q", m * v, unit="kg*m/s"))
    <Quantity(6, 'kilogram * meter / second')>
    >>> calc.solution("demo", "1").results["Q"]
    <Quantity(6, 'kilogram * meter / second')>
    >>> Calculation({"m": Q_(-2, "kg")}, task_id="demo").give("m", "маса", Q_(2, "kg"))
    Traceback (most recent call last):
    ...
    ValueError: task demo, m = -2 kg is not allowed: it needs a positive value (a mass)
    """

    def __init__(self, overrides: Mapping[str, pint.Quantity] | None = None, task_id: str | None = None):
        self._overrides = dict(overrides or {})
        self._task_id = task_id
        self._given: list[Given] = []
        self._steps: list[Step] = []
        self._values: dict[str, pint.Quantity] = {}
        self._labels: dict[str, str] = {}

    def _where(self) -> str:
        return f"task {self._task_id}, " if self._task_id else ""

    def give(
        self,
        symbol: str,
        description_uk: str,
        value: pint.Quantity,
        display_unit: str | None = None,
        domain: str | None = None,
        *,
        digits: int | None = None,
        exact: str = "",
    ) -> None:
        """Record a given datum (an override of the same name replaces it), checked against its domain.

        Parameters
        ----------
        symbol, description_uk : str
            The datum's symbol and what it is, in Ukrainian.
        value : pint.Quantity
            The task's value (an override of ``symbol`` replaces it, and must have its dimension).
        display_unit : str, optional
            The unit to show it in (the value's own by default).
        domain : str, optional
            The values the datum may take: a rule of :data:`~gyrolab.core.formula.DOMAIN_RULES`, or
            :data:`ANY_FINITE`; by default that of its kind (:data:`GIVEN_KINDS`).
        digits : int, optional
            The significant digits the source prints the datum with (:attr:`Given.digits`); ``None`` for a datum
            stated exactly.
        exact : str, optional
            A value the task states as a fraction, ``"4/7"`` (:attr:`Given.exact`).  An override drops both: what a
            reader sees is the value used.

        Raises
        ------
        TypeError
            If the value (or its override) is not a pint quantity.
        ValueError
            If an override has another dimension; if the value is not finite or not in the domain (the message
            names the task, the symbol, the value and what is allowed); if the datum has no kind and no ``domain``.
        """
        where = self._where()
        own = value
        if symbol in self._overrides:
            value = self._overrides.pop(symbol)
            digits, exact = None, ""
        for q in (own, value):
            if not isinstance(q, pint.Quantity):
                raise TypeError(f"{where}{symbol} must be a pint Quantity, got {type(q).__name__} {q!r:.80}")
        default, what = _kind(own.units)
        kind = f" ({what})" if what else ""
        if value is not own and not value.is_compatible_with(own):
            raise ValueError(
                f"{where}{symbol} = {_shown(value)} has the wrong dimension: it needs {what or 'a quantity'} "
                f"in units like {own.units:~P}"
            )
        rule = default if domain is None else domain
        if rule is None:
            raise ValueError(
                f"{where}given datum {symbol} ({what or 'a dimensionless number'}) has no default domain: say which "
                f"values it may take, domain= one of {', '.join(DOMAIN_RULES)} or {ANY_FINITE!r}"
            )
        if rule != ANY_FINITE and rule not in DOMAIN_RULES:
            raise ValueError(
                f"{where}{symbol}: domain {rule!r} is not one of {', '.join(DOMAIN_RULES)} or {ANY_FINITE!r}"
            )
        if value is not own and np.shape(value.magnitude) != np.shape(own.magnitude):
            shape = "a single number" if not np.shape(own.magnitude) else f"an array of shape {np.shape(own.magnitude)}"
            raise ValueError(
                f"{where}{symbol} = {_shown(value)} must be {shape}, as the task's own value is; got shape "
                f"{np.shape(value.magnitude)}"
            )
        if not all_finite(value):
            raise ValueError(f"{where}{symbol} = {_shown(value)} is not allowed: it needs a finite value{kind}")
        if rule != ANY_FINITE:
            test, allowed = DOMAIN_RULES[rule]
            if not test(value):
                raise ValueError(f"{where}{symbol} = {_shown(value)} is not allowed: it needs {allowed}{kind}")
        if display_unit is None:
            display_unit = str(value.units)
        self._given.append(Given(symbol, description_uk, value, display_unit, digits, exact))
        self._values[symbol] = value

    def give_cell(
        self,
        table,
        row: dict,
        column: str,
        symbol: str,
        description_uk: str,
        display_unit: str | None = None,
        domain: str | None = None,
    ) -> None:
        """Record a given datum read from a data table's cell (printed number × the column's unit), with the digits
        the table prints it with; see :meth:`give`."""
        value = table.quantity(row, column)
        self.give(
            symbol,
            description_uk,
            value,
            display_unit or str(value.units),
            domain,
            digits=PrintedNumber.parse(row[column]).significant,
        )

    def apply(self, formula: Formula, display_unit: str | None = None) -> pint.Quantity:
        """Evaluate ``formula`` on the values known so far, record the step, return the result."""
        needed = {s.name: self._values[s.name] for s in formula.parameters if s.name in self._values}
        result = formula.evaluate(**needed)
        self._steps.append(Step(formula, needed, result, display_unit))
        self._values[formula.symbol] = result
        return result

    def value(self, symbol: str) -> pint.Quantity:
        """A given datum or an intermediate result by symbol."""
        return self._values[symbol]

    def label(self, name: str, text: str) -> None:
        """Record a qualitative result (a word, e.g. the direction of a moment)."""
        self._labels[name] = text

    def solution(self, task_id: str, variant: str) -> Solution:
        if self._overrides:
            given = ", ".join(g.symbol for g in self._given) or "none"
            raise ValueError(
                f"{self._where()}overrides for unknown given data: {_names(self._overrides)} (the given data: {given})"
            )
        results = {s.formula.symbol: s.result for s in self._steps}
        return Solution(task_id, variant, tuple(self._given), tuple(self._steps), results, dict(self._labels))


def symbolic_solver(task_id: str, solve: Callable[[str], "Solution"]) -> Callable:
    """The spine's ``solver(variant, overrides)`` for a symbolic task: ``solve(variant)`` (usually cached), after
    refusing overrides — a symbolic task has no given data that an erratum could replace.

    >>> solver = symbolic_solver("2.1", lambda v: v)
    >>> solver("3")
    '3'
    >>> solver("3", {"J": 1})
    Traceback (most recent call last):
    ...
    ValueError: task 2.1 is symbolic: it has no given data to override (got J)
    """

    def solver(variant, overrides=None):
        if overrides:
            raise ValueError(f"task {task_id} is symbolic: it has no given data to override (got {_names(overrides)})")
        return solve(variant)

    return solver


@dataclass(frozen=True)
class Quantity:
    """A result quantity of a task: its name in the solution, Ukrainian label and display unit."""

    name: str
    label_uk: str
    unit: str


#: Who wrote a task's answer table (:attr:`AnswerTable.source`): the practicum, or gyrolab for its own tasks.
ANSWER_SOURCES = ("practicum", "gyrolab")


@dataclass(frozen=True)
class AnswerTable:
    """Where a task's printed answers are: a data file, its key column, and the columns used.

    ``filename`` names a table of ``gyrolab/data`` or is a path (:func:`~gyrolab.core.tables.read_table`);
    ``variant_of_key`` maps the file's key to the task's variant id; ``row_key`` selects the rows for tasks
    that share one file.  ``source`` says who wrote the answers: ``"practicum"`` (the book printed them) or
    ``"gyrolab"`` (our own tasks beyond the practicum, whose answer table we keep), so a page never calls our own
    answers the practicum's.

    >>> AnswerTable("tasks_5_1.csv", "variant", source="ours")
    Traceback (most recent call last):
    ...
    ValueError: the answers of tasks_5_1.csv: source must be one of 'practicum', 'gyrolab', got 'ours'
    """

    filename: object
    key_column: str
    row_key: tuple | None = None
    variant_of_key: Callable[[str], str] = staticmethod(lambda k: k)
    source: str = "practicum"

    def __post_init__(self):
        if self.source not in ANSWER_SOURCES:
            raise ValueError(
                f"the answers of {self.filename}: source must be one of "
                f"{', '.join(map(repr, ANSWER_SOURCES))}, got {self.source!r:.80}"
            )

    def read(self, quantities) -> dict:
        table = read_table(self.filename)
        answers = {}
        for row in table.rows:
            if self.row_key is not None and row[self.row_key[0]] != self.row_key[1]:
                continue
            variant = self.variant_of_key(row[self.key_column])
            answers[variant] = {
                q: (parse_answer(row[q]), table.unit(q)) for q in quantities if q in table.units and row[q]
            }
        return answers


@dataclass(frozen=True)
class Curves:
    """A task's figure as data: curves y(x) over one abscissa, computed by the course from a variant's solution and
    drawn by a generic function of :mod:`gyrolab.present` (the course computes, present draws).

    Parameters
    ----------
    x, y : str
        The symbols of the abscissa and the ordinate (names of the table of symbols,
        :mod:`gyrolab.core.notation.symbols`).
    x_unit, y_unit : str
        The units the values are in (pint's names, ``"rpm"``, ``"kJ"``).
    x_values : tuple of float
        The abscissa, in ``x_unit``.
    lines : tuple of (str, tuple of float)
        Each curve: its Ukrainian label and its values, in ``y_unit``, one per abscissa value.
    point : (float, float), optional
        The variant's own (x, y), marked on the curves.

    Every value is a plain finite float, so a figure of simple arguments is kept on disk (:mod:`gyrolab.core.cache`).

    Examples
    --------
    >>> c = Curves("n", "rpm", (0.0, 1000.0), "T", "kJ", (("J = 0,5 кг·м²", (0.0, 2.74)),), point=(1000.0, 2.74))
    >>> c.lines[0][0], c.point
    ('J = 0,5 кг·м²', (1000.0, 2.74))
    >>> Curves("n", "rpm", (0.0, 1000.0), "T", "kJ", (("J", (0.0,)),))
    Traceback (most recent call last):
    ...
    ValueError: curve 'J' of T(n) has 1 values for 2 abscissae
    """

    x: str
    x_unit: str
    x_values: tuple[float, ...]
    y: str
    y_unit: str
    lines: tuple[tuple[str, tuple[float, ...]], ...]
    point: tuple[float, float] | None = None

    def __post_init__(self):
        object.__setattr__(self, "x_values", tuple(float(v) for v in self.x_values))
        object.__setattr__(
            self, "lines", tuple((str(label), tuple(float(v) for v in values)) for label, values in self.lines)
        )
        if not self.lines:
            raise ValueError(f"a figure {self.y}({self.x}) needs at least one curve")
        for label, values in self.lines:
            if len(values) != len(self.x_values):
                raise ValueError(
                    f"curve {label!r} of {self.y}({self.x}) has {len(values)} values for {len(self.x_values)} abscissae"
                )
        numbers = (*self.x_values, *(v for _, values in self.lines for v in values), *(self.point or ()))
        if not all(math.isfinite(v) for v in numbers):
            raise ValueError(f"a figure {self.y}({self.x}) has a value that is not finite (NaN or infinite)")


@lru_cache(maxsize=None)
def _read_answers(answers: AnswerTable, quantities: tuple) -> dict:
    return answers.read(quantities)


@dataclass(frozen=True)
class Task:
    """A numbered task of the practicum.

    Parameters
    ----------
    id : str
        The book's number, e.g. ``"1.1"``.
    title_uk : str
        A short Ukrainian title.
    variants : tuple of str
        Variant ids (from the task's variant table).
    variant_labels : mapping
        Ukrainian label of each variant, for pickers and tables.
    solver : callable
        ``solver(variant, overrides) -> Solution``.
    quantities : tuple of Quantity
        The results the task asks for, in the book's order.
    answers : AnswerTable, optional
        Where the printed answers are.
    former_labels : mapping, optional
        Labels a variant was shown under before (old label → variant id). :meth:`check_variant` still accepts
        them, so an answer form written from an older key names its variant as it did.
    figure : callable, optional
        ``figure(solution) -> Curves``: the arrays of the task's figure for one variant's solution (drawn by
        :mod:`gyrolab.present`); ``None`` for a task without one.
    """

    id: str
    title_uk: str
    variants: tuple[str, ...]
    variant_labels: Mapping[str, str]
    solver: Callable[..., Solution]
    quantities: tuple[Quantity, ...] = ()
    answers: AnswerTable | None = None
    former_labels: Mapping[str, str] = field(default_factory=dict)
    figure: Callable[[Solution], Curves] | None = None

    @classmethod
    def from_table(
        cls,
        id: str,
        title_uk: str,
        table,
        solver: Callable[..., Solution],
        quantities: tuple[Quantity, ...] = (),
        *,
        label: Callable[[dict], str] | None = None,
        answers=None,
        former_label: Callable[[dict], str] | None = None,
        figure: Callable[[Solution], Curves] | None = None,
        answers_source: str = "practicum",
    ) -> "Task":
        """A task whose variants are the rows of its variant table (the ``variant`` column), read once.

        Parameters
        ----------
        id, title_uk, solver, quantities
            As for :class:`Task`.
        table : str, path or Table
            The variant table: a table of ``gyrolab/data`` by name (``"tasks_4_1.csv"``), a path, or a table already
            read (:func:`~gyrolab.core.tables.read_table`).
        label : callable, optional
            ``label(row)``: a variant's Ukrainian label; «варіант N» by default.
        answers : str, path or AnswerTable, optional
            Where the printed answers are: a table (by name or path) keyed by the same ``variant`` column — the
            variant table itself when its columns named after the task's quantities hold the printed answers — or an
            :class:`AnswerTable`; none by default.
        former_label : callable, optional
            ``former_label(row)``: the label a variant was shown under before (:attr:`former_labels`).
        figure : callable, optional
            ``figure(solution) -> Curves`` (:attr:`figure`).
        answers_source : str
            Who wrote the answers given by name or path (:attr:`AnswerTable.source`): ``"practicum"`` by default.

        Examples
        --------
        >>> task = Task.from_table("2.8", "Турбіна корабля", "tasks_2_8.csv", solver=None, answers="answers_2_8.csv")
        >>> task.variants[:3], task.variant_labels["2"], task.answers.key_column
        (('1', '2', '3'), 'варіант 2', 'variant')
        >>> Task.from_table("2.8", "Турбіна корабля", "tasks_2_8.csv", solver=None, answers=8)
        Traceback (most recent call last):
        ...
        TypeError: task 2.8: answers must name a table of printed answers (a file name or a path) or be an AnswerTable,
        got int 8
        """
        rows = table if isinstance(table, Table) else read_table(table)
        label = label or (lambda row: f"варіант {row['variant']}")
        if answers is not None and not isinstance(answers, AnswerTable):
            if not isinstance(answers, (str, os.PathLike)):
                raise TypeError(
                    f"task {id}: answers must name a table of printed answers (a file name or a path) or be an "
                    f"AnswerTable, got {type(answers).__name__} {answers!r:.80}"
                )
            answers = AnswerTable(answers, key_column="variant", source=answers_source)
        former = {former_label(row): row["variant"] for row in rows.rows} if former_label else {}
        return cls(
            id=id,
            title_uk=title_uk,
            variants=rows.variants(),
            variant_labels=rows.variant_labels(label),
            solver=solver,
            quantities=tuple(quantities),
            answers=answers,
            former_labels=former,
            figure=figure,
        )

    @property
    def chapter(self) -> int:
        return int(self.id.split(".")[0])

    def check_variant(self, variant) -> str:
        """Return the variant id, or raise a clear error naming the allowed ones."""
        if isinstance(variant, bool) or not isinstance(variant, (str, int)):
            raise TypeError(
                f"variant of task {self.id} must be a string or an integer, got {type(variant).__name__} "
                f"{variant!r:.80}"
            )
        key = str(variant).strip()
        if key in self.variants:
            return key
        for v, label in self.variant_labels.items():
            if key.lower() == label.lower():
                return v
        for label, v in self.former_labels.items():
            if key.lower() == label.lower():
                return v
        raise ValueError(f"task {self.id} has no variant {variant!r:.80}; choose one of: {', '.join(self.variants)}")

    def solve(self, variant, overrides: Mapping[str, pint.Quantity] | None = None) -> Solution:
        """Worked solution of one variant; ``overrides`` replace given data by symbol (used by errata).

        Each override is checked where its datum enters, as the datum itself is (:meth:`Calculation.give`): a finite
        quantity of the datum's dimension within its domain, else a ``ValueError`` naming the task, the symbol, the
        value and what is allowed.

        Each call solves afresh (a numeric variant in milliseconds; a symbolic task's solver keeps its derivation
        on disk, :mod:`gyrolab.core.cache`), so the solution is the caller's own to change.

        Raises
        ------
        TypeError
            If ``overrides`` is not a mapping, or one of its keys is not a string.
        """
        variant = self.check_variant(variant)
        if overrides is not None:
            if not isinstance(overrides, Mapping):
                raise TypeError(
                    f"overrides of task {self.id} must be a mapping of given data's symbols to pint quantities "
                    f"(e.g. {{'L': Q_(2, 'm')}}), got {type(overrides).__name__} {overrides!r:.80}"
                )
            for key in overrides:
                if not isinstance(key, str):
                    raise TypeError(
                        f"task {self.id}: an override's key must be the symbol of a given datum (a string), "
                        f"got {type(key).__name__} {key!r:.80}"
                    )
        return self.solver(variant, overrides or None)

    def quantity(self, name: str) -> Quantity:
        for q in self.quantities:
            if q.name == name:
                return q
        raise KeyError(
            f"task {self.id} has no quantity {name!r}; quantities: {', '.join(q.name for q in self.quantities)}"
        )

    def printed_answers(self) -> dict:
        """``{variant: {quantity: (PrintedNumber, printed unit)}}``; empty when the book prints none.

        A fresh dictionary each call (the parsed table is cached), so callers may modify it.
        """
        if self.answers is None:
            return {}
        names = tuple(q.name for q in self.quantities)
        # the package's tables are parsed once per process; a table given by its path, on every call
        parsed = (
            self.answers.read(names)
            if isinstance(self.answers.filename, os.PathLike)
            else _read_answers(self.answers, names)
        )
        return {v: dict(a) for v, a in parsed.items()}
