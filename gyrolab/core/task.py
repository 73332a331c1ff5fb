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
ValueError: task 1.1 has no variant 'pluto'; choose one of: mercury, venus, earth, moon, mars, jupiter, saturn, uranus, neptune
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable, Mapping

import pint
import sympy as sp

from gyrolab.core.formula import Formula, quantity_latex
from gyrolab.core.printed import parse_answer
from gyrolab.core.tables import read_table

__all__ = ["Given", "Step", "Solution", "Calculation", "Quantity", "Task", "AnswerTable", "symbolic_solver", "ReadOnlyDict"]


class ReadOnlyDict(dict):
    """A dict that refuses changes.  A task's solution is shared by every caller (and its renderings are kept
    on disk), so its results, labels and symbolic parts are read-only; ``dict(...)`` gives a copy to change.

    >>> d = ReadOnlyDict(a=1)
    >>> d["a"] = 2
    Traceback (most recent call last):
    ...
    TypeError: a solution is shared and read-only: change a copy, dict(...)
    >>> import pickle; pickle.loads(pickle.dumps(d)) == {"a": 1}
    True
    """

    def _refuse(self, *args, **kwargs):
        raise TypeError("a solution is shared and read-only: change a copy, dict(...)")

    __setitem__ = __delitem__ = __ior__ = clear = pop = popitem = setdefault = update = _refuse

    def __reduce__(self):
        return (ReadOnlyDict, (dict(self),))


def _read_only(value):
    """Dicts (nested too) become :class:`ReadOnlyDict`, sympy's mutable matrices immutable ones."""
    if isinstance(value, dict):
        return ReadOnlyDict({k: _read_only(v) for k, v in value.items()})
    if isinstance(value, sp.MutableDenseMatrix):
        return sp.ImmutableMatrix(value)
    return value


@dataclass(frozen=True)
class Given:
    """One given datum of a task: symbol, what it is, and its value."""

    symbol: str
    description_uk: str
    value: pint.Quantity
    display_unit: str | None = None

    def latex(self) -> str:
        return f"{sp.latex(sp.Symbol(self.symbol))} = {quantity_latex(self.value, self.display_unit)}"


@dataclass(frozen=True)
class Step:
    """One step of a worked solution: the formula, its substitution, the result."""

    formula: Formula
    values: Mapping[str, pint.Quantity]
    result: pint.Quantity
    display_unit: str | None = None

    def latex(self) -> str:
        """``T_m = 2π√(L/g) = 2π√(1 м / 9.806 м/с²) = 2.006 с``."""
        f = self.formula
        if not f.parameters:  # a number: nothing to substitute
            return f"{f.latex()}"
        return (
            f"{f.latex()} = "
            f"{f.substitution_latex(self.values)} = {quantity_latex(self.result, self.display_unit)}"
        )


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
        for name in ("results", "labels", "symbolic"):  # shared by every caller: read-only (see Task.solve)
            object.__setattr__(self, name, _read_only(getattr(self, name) or {}))

    def result(self, name: str):
        """A result by name: a quantity, or a word for a qualitative result (a direction)."""
        if name in self.results:
            return self.results[name]
        if name in self.labels:
            return self.labels[name]
        raise KeyError(f"task {self.task_id} has no result {name!r}; results: {', '.join([*self.results, *self.labels])}")


class Calculation:
    """Builds a :class:`Solution` step by step: each formula's result becomes a value for later ones.

    Examples
    --------
    >>> import sympy as sp
    >>> from gyrolab.core.units import Q_
    >>> m, v = sp.symbols("m v", positive=True)
    >>> calc = Calculation()
    >>> calc.give("m", "маса", Q_(2, "kg")); calc.give("v", "швидкість", Q_(3, "m/s"))
    >>> calc.apply(Formula("Q", m * v, unit="kg*m/s"))
    <Quantity(6, 'kilogram * meter / second')>
    >>> calc.solution("demo", "1").results["Q"]
    <Quantity(6, 'kilogram * meter / second')>
    """

    def __init__(self, overrides: Mapping[str, pint.Quantity] | None = None):
        self._overrides = dict(overrides or {})
        self._given: list[Given] = []
        self._steps: list[Step] = []
        self._values: dict[str, pint.Quantity] = {}
        self._labels: dict[str, str] = {}

    def give(self, symbol: str, description_uk: str, value: pint.Quantity, display_unit: str | None = None) -> None:
        """Record a given datum (an override of the same name replaces it)."""
        if symbol in self._overrides:
            value = self._overrides.pop(symbol)
        if display_unit is None:
            display_unit = str(value.units)
        self._given.append(Given(symbol, description_uk, value, display_unit))
        self._values[symbol] = value

    def give_cell(self, table, row: dict, column: str, symbol: str, description_uk: str, display_unit: str | None = None) -> None:
        """Record a given datum read from a data table's cell (printed number × the column's unit)."""
        value = table.quantity(row, column)
        self.give(symbol, description_uk, value, display_unit or str(value.units))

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
            raise ValueError(f"overrides for unknown given data: {', '.join(self._overrides)}")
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
            raise ValueError(f"task {task_id} is symbolic: it has no given data to override (got {', '.join(overrides)})")
        return solve(variant)

    return solver


@dataclass(frozen=True)
class Quantity:
    """A result quantity of a task: its name in the solution, Ukrainian label and display unit."""

    name: str
    label_uk: str
    unit: str


@dataclass(frozen=True)
class AnswerTable:
    """Where a task's printed answers are: a data file, its key column, and the columns used.

    ``variant_of_key`` maps the file's key to the task's variant id; ``row_key``
    selects the rows for tasks that share one file.
    """

    filename: str
    key_column: str
    row_key: tuple | None = None
    variant_of_key: Callable[[str], str] = staticmethod(lambda k: k)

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
    """

    id: str
    title_uk: str
    variants: tuple[str, ...]
    variant_labels: Mapping[str, str]
    solver: Callable[..., Solution]
    quantities: tuple[Quantity, ...]
    answers: AnswerTable | None = None
    _solutions: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def chapter(self) -> int:
        return int(self.id.split(".")[0])

    def check_variant(self, variant) -> str:
        """Return the variant id, or raise a clear error naming the allowed ones."""
        if isinstance(variant, bool) or not isinstance(variant, (str, int)):
            raise TypeError(f"variant of task {self.id} must be a string or an integer, got {type(variant).__name__} {variant!r}")
        key = str(variant).strip()
        if key in self.variants:
            return key
        for v, label in self.variant_labels.items():
            if key.lower() == label.lower():
                return v
        raise ValueError(f"task {self.id} has no variant {variant!r}; choose one of: {', '.join(self.variants)}")

    def solve(self, variant, overrides: Mapping[str, pint.Quantity] | None = None) -> Solution:
        """Worked solution of one variant; ``overrides`` replace given data by symbol (used by errata).

        A variant's own solution (no overrides) is solved once per task object and the same object returned
        afterwards: views and figures of it may then be kept on disk (:func:`gyrolab.course.registry.is_registered_solution`).
        Its dictionaries and matrices are read-only for that reason; copy one (``dict(solution.results)``) to
        experiment with it.
        """
        key = self.check_variant(variant)
        if overrides:
            return self.solver(key, overrides)
        if key not in self._solutions:
            self._solutions[key] = self.solver(key, None)
        return self._solutions[key]

    def quantity(self, name: str) -> Quantity:
        for q in self.quantities:
            if q.name == name:
                return q
        raise KeyError(f"task {self.id} has no quantity {name!r}; quantities: {', '.join(q.name for q in self.quantities)}")

    def printed_answers(self) -> dict:
        """``{variant: {quantity: (PrintedNumber, printed unit)}}``; empty when the book prints none.

        A fresh dictionary each call (the parsed table is cached), so callers may modify it.
        """
        if self.answers is None:
            return {}
        return {v: dict(a) for v, a in _read_answers(self.answers, tuple(q.name for q in self.quantities)).items()}
