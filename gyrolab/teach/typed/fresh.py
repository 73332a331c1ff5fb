"""Fresh variants: a variant of one's own, a book variant with its numeric given data replaced.

``assign --fresh-variants`` gives each student of a group, for every task whose data are parameters, a variant nobody
else has (:mod:`gyrolab.teach.handout.fresh` draws them).  A fresh variant is *a book variant and overrides of its
numeric given data* (:meth:`gyrolab.core.task.Task.solve` checks every override where it enters, as it checks the
book's own data), identified by an id that no table row has — «ф7» — and kept, data and all, in the teacher's
assignment record (:mod:`gyrolab.teach.formats.practical`).

:func:`extend_task` makes the task that knows an assignment's fresh variants: the book's task with the fresh ids added
to its variants and a solver that solves the base variant with the fresh data.  An
:class:`~gyrolab.teach.typed.key.AnswerKey` built with such tasks (``AnswerKey(tasks=…)``) serves the key, the sheets,
the personal notebooks, the self-check and ``grade`` exactly as it serves the book's variants; the engines
(:mod:`gyrolab.mechanics`, :mod:`gyrolab.core`) and the registry know nothing of assignments.  A fresh variant has no
printed answer (the book never printed one), so its answers are judged at
:data:`~gyrolab.teach.typed.judge.DEFAULT_SIGNIFICANT` digits, as any answer the book does not print.

Examples
--------
>>> from gyrolab import get_task
>>> fresh = FreshVariant("ф1", "3", (Datum("J", 4e-4, "kilogram * meter ** 2", "kg*m^2", 1),))
>>> task = extend_task(get_task("2.12"), [fresh])
>>> task.variants[-1], task.variant_labels["ф1"]
('ф1', 'ф1: J = 4·10⁻⁴\\xa0кг·м²')
>>> solution = task.solve("ф1")
>>> solution.variant, [g.text() for g in solution.given][:2]
('ф1', ['J = 4·10⁻⁴\\xa0кг·м²', 'Jₑ = 4·10⁻⁴\\xa0кг·м²'])
>>> FreshVariant.from_record("ф1", fresh.record()) == fresh
True
"""

from __future__ import annotations

import dataclasses
import math
import re
from dataclasses import dataclass
from typing import Iterable, Mapping

import pint

from gyrolab.core.task import Given, Solution, Task
from gyrolab.core.units import ureg

__all__ = ["FRESH_MARK", "Datum", "FreshVariant", "is_fresh", "fresh_id", "extend_task"]

#: The mark of a fresh variant's id, «ф7»: no variant table has a row so named.
FRESH_MARK = "ф"
_FRESH_ID = re.compile(rf"{FRESH_MARK}[1-9][0-9]{{0,5}}")


def is_fresh(variant) -> bool:
    """Whether ``variant`` is a fresh variant's id («ф7»), not a table row's.

    >>> is_fresh("ф7"), is_fresh("7"), is_fresh("ф"), is_fresh(7)
    (True, False, False, False)
    """
    return isinstance(variant, str) and bool(_FRESH_ID.fullmatch(variant))


def fresh_id(number: int) -> str:
    """The id of the fresh variant of student number ``number`` (1-based, list order): «ф7».

    >>> fresh_id(7)
    'ф7'
    """
    if isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= 999_999:
        raise ValueError(f"a fresh variant is numbered 1…999999 (the student's number), got {number!r:.40}")
    return f"{FRESH_MARK}{number}"


@dataclass(frozen=True)
class Datum:
    """One given datum of a fresh variant: its symbol, its value in ``unit`` (a pint unit's name), the unit it is shown
    in, and the significant digits it is printed with (as a table's cell gives them)."""

    symbol: str
    value: float
    unit: str
    shown: str
    digits: int

    def quantity(self) -> pint.Quantity:
        return ureg.Quantity(self.value, self.unit)

    def given(self, description_uk: str = "") -> Given:
        """The datum as a worked solution's «Дано» writes it."""
        return Given(self.symbol, description_uk, self.quantity(), self.shown, self.digits)

    def record(self) -> dict:
        return {"value": self.value, "unit": self.unit, "shown": self.shown, "digits": self.digits}


@dataclass(frozen=True)
class FreshVariant:
    """A fresh variant: its id («ф7»), the book variant it is built on, and the data that replace the base's."""

    id: str
    base: str
    data: tuple[Datum, ...]

    def __post_init__(self):
        if not is_fresh(self.id):
            raise ValueError(f"a fresh variant's id is {FRESH_MARK} and a number («ф7»), got {self.id!r:.40}")
        if not self.data:
            raise ValueError(f"fresh variant {self.id} replaces no datum of its base variant {self.base!r:.40}")

    def overrides(self) -> dict[str, pint.Quantity]:
        """The base variant's data this variant replaces, by symbol (:meth:`gyrolab.core.task.Task.solve`)."""
        return {d.symbol: d.quantity() for d in self.data}

    def key(self) -> tuple:
        """What makes two fresh variants of one base the same: their data's values."""
        return tuple((d.symbol, d.value, d.unit) for d in self.data)

    def label(self) -> str:
        """How a student reads the variant: its id and its data, «ф7: J = 4·10⁻⁴ кг·м², n = 30 000 об/хв»."""
        return f"{self.id}: " + ", ".join(d.given().text() for d in self.data)

    def record(self) -> dict:
        """The variant as the assignment record keeps it (:mod:`gyrolab.teach.formats.practical`)."""
        return {"base": self.base, "data": {d.symbol: d.record() for d in self.data}}

    @classmethod
    def from_record(cls, variant: str, entry: Mapping) -> "FreshVariant":
        """The fresh variant ``variant`` from its entry of a record (checked by
        :func:`gyrolab.teach.formats.practical.check_assignment`, which names a malformed field in Ukrainian)."""
        data = tuple(
            Datum(symbol, float(d["value"]), d["unit"], d["shown"], int(d["digits"]))
            for symbol, d in entry["data"].items()
        )
        return cls(variant, entry["base"], data)


def _fresh_solver(task: Task, fresh: Mapping[str, FreshVariant]):
    own = task.solver

    def solver(variant, overrides=None):
        if variant not in fresh:
            return own(variant, overrides)
        v = fresh[variant]
        solution: Solution = own(v.base, {**v.overrides(), **(overrides or {})})
        digits = {d.symbol: d for d in v.data}
        given = tuple(
            dataclasses.replace(g, digits=digits[g.symbol].digits, display_unit=digits[g.symbol].shown)
            if g.symbol in digits and not (overrides and g.symbol in overrides)
            else g
            for g in solution.given
        )
        return dataclasses.replace(solution, variant=variant, given=given)

    return solver


def extend_task(task: Task, fresh: Iterable[FreshVariant], labelled: bool = True) -> Task:
    """``task`` with the fresh variants added: their ids among its variants, their labels among its labels, and a
    solver that solves each on its base variant with its data (the book's variants solve as before).

    ``labelled=False`` leaves the labels out (a fresh variant is then named by its id alone): for drawing, where a
    candidate is only solved and judged, and its label — its data written out — would be made for nothing.

    Raises
    ------
    ValueError
        If a fresh variant's base is not a variant of the task, or two fresh variants share an id.
    """
    fresh = list(fresh)
    by_id: dict[str, FreshVariant] = {}
    for v in fresh:
        if v.base not in task.variants:
            raise ValueError(f"fresh variant {v.id} of task {task.id}: base {v.base!r:.40} is not one of its variants")
        if v.id in by_id or v.id in task.variants:
            raise ValueError(f"task {task.id} has two variants {v.id}")
        for d in v.data:
            if not math.isfinite(d.value):
                raise ValueError(f"fresh variant {v.id} of task {task.id}: {d.symbol} = {d.value} is not finite")
        by_id[v.id] = v
    if not by_id:
        return task
    return dataclasses.replace(
        task,
        variants=task.variants + tuple(by_id),
        variant_labels={**task.variant_labels, **{i: v.label() for i, v in by_id.items()}}
        if labelled
        else task.variant_labels,
        solver=_fresh_solver(task, by_id),
    )
