"""Drawing fresh variants: values of one's own for every numeric datum that the book's variants vary.

The range of each datum is derived from the book itself, once per task (:func:`task_spans`): every book variant is
solved and each numeric given datum's values collected by symbol.  A datum is drawn when

* the task's variants are numbered rows of a table (a named finite set — planets, bodies, rotation sequences — is
  assigned from the book, balanced, as without fresh variants);
* the book gives it two or more values, always under the same words (a datum whose words name the variant's planet,
  «прискорення вільного падіння на Марсі», belongs to the planet: it stays as the base variant has it, and so does a
  constant, a datum with one value across the book);
* it is one finite number (not an array), stated as a number (not as a fraction, «4/7»).

Two drawn data of one unit that every book variant orders alike (the rotor's J > Jₑ in 2.12, 2.13, 4.1) keep that
order in every fresh variant.

A drawn value lies in the book's span ``[min, max]`` widened by :data:`MARGIN` of the span on each side, but never
past half the smallest value of a datum the book gives positive (or half the largest of one it gives negative), so a
drawn value keeps the book's sign.  It is rounded as the book rounds its data: a multiple of the datum's *step*, the
coarsest power of ten every book value of it is a multiple of (J = 4, 5 ·10⁻⁴ кг·м²: steps of 10⁻⁴; Jₑ = 3; 3,5:
steps of 0,1·10⁻⁴), rounded to the most significant digits the book writes it with (F = 0,2; 7; 15 ·10⁻⁴ Н: two;
n = 20 000 … 60 000 об/хв: one), and written with the digits that value has.

Each student's fresh variant is a book variant (the base: the balanced book assignment, so a planet is still shared
out evenly) with all its drawable data drawn anew, from a generator seeded by the seed, the task and the student's
number — reproducible, and a student added to the end of the list leaves the others' variants as they were.  A
candidate is kept only if it is solved by the task's own solver (every datum checked against its domain where it
enters, every invariant of the solver held), every result is finite, every answer the self-check judges is judged
right when typed as the key prints it, and its data are neither a book variant's nor an earlier student's; otherwise it
is drawn again, :data:`MAX_TRIES` times at most, then a Ukrainian error names the task.

Examples
--------
>>> from gyrolab import get_task
>>> [(s.symbol, s.low, s.high, s.step) for s in task_spans(get_task("2.12"))][:2]
[('J', 0.00038, 0.00052, 0.0001), ('J_e', 0.00027, 0.00048, 1e-05)]
>>> task_spans(get_task("1.1")), task_spans(get_task("2.1"))  # planets, a rotation sequence: the book's own
((), ())
>>> variants = fresh_variants(get_task("2.12"), ["1", "2", "1"], seed=7)
>>> [v.id for v in variants], len({v.key() for v in variants})
(['ф1', 'ф2', 'ф3'], 3)
>>> variants == fresh_variants(get_task("2.12"), ["1", "2", "1"], seed=7)
True
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

import numpy as np

from gyrolab.core.invariants import InvariantError
from gyrolab.core.task import Solution, Task
from gyrolab.core.units import magnitude_in
from gyrolab.teach.typed.answers import Answer, solution_answers
from gyrolab.teach.typed.fresh import Datum, FreshVariant, extend_task, fresh_id, is_fresh
from gyrolab.teach.typed.judge import is_checkable, judge_answer
from gyrolab.teach.typed.verdict import Verdict

__all__ = [
    "MARGIN",
    "MAX_TRIES",
    "Span",
    "task_spans",
    "task_orders",
    "has_fresh",
    "fresh_variants",
    "drawn_variants",
    "capacity",
]

#: How far a drawn value may lie beyond the book's own values of its datum: this share of their span, on each side.
MARGIN = 0.2
#: How many candidates one student's fresh variant may take before the assignment is refused.
MAX_TRIES = 200


def _clean(x: float) -> float:
    """``x`` without the float noise of a product (``4 * 1e-05`` is ``4e-05``, not ``4.000000000000001e-05``)."""
    return float(f"{x:.12g}")


def _step(values) -> float:
    """The coarsest power of ten every value is a multiple of (10⁻¹⁵ at the finest)."""
    top = max(abs(v) for v in values)
    for k in range(int(math.floor(math.log10(top))) if top else 0, -16, -1):
        q = 10.0**k
        if all(abs(v / q - round(v / q)) < 1e-6 for v in values):
            return _clean(q)
    return 1e-15


def _digits(value: float) -> int:
    """The significant digits of ``value`` written without trailing zeros (30 000: one; 3,5·10⁻⁴: two)."""
    text = f"{abs(value):.12e}".split("e")[0].replace(".", "").rstrip("0")
    return max(1, len(text))


@dataclass(frozen=True)
class Span:
    """Where a drawn datum lies: ``[low, high]`` in ``unit`` (the book's values widened by :data:`MARGIN`), a multiple
    of ``step``; ``book`` is the book's own ``(min, max)``; ``shown`` the unit its «Дано» shows it in."""

    symbol: str
    unit: str
    shown: str
    low: float
    high: float
    step: float
    book: tuple[float, float]
    digits: int = 15

    @property
    def first(self) -> int:
        return math.ceil(self.low / self.step - 1e-9)

    @property
    def last(self) -> int:
        return math.floor(self.high / self.step + 1e-9)

    def _value(self, k: int) -> float:
        return float(f"{k * self.step:.{self.digits - 1}e}")

    @property
    def count(self) -> int:
        """How many values the span holds."""
        n = self.last - self.first + 1
        if n > 100_000:  # too many to list: every multiple of the step, a bound from above
            return n
        return len({v for v in map(self._value, range(self.first, self.last + 1)) if self.low <= v <= self.high})

    def draw(self, rng: random.Random) -> Datum:
        """A value of the span: a multiple of the step, rounded to the book's digits, within ``[low, high]``."""
        for _ in range(100):
            value = self._value(rng.randint(self.first, self.last))
            if self.low <= value <= self.high:
                break
        else:  # pragma: no cover - rounding sends nearly every multiple of the step back inside
            value = _clean(self.first * self.step)
        return Datum(self.symbol, value, self.unit, self.shown, _digits(value))


def _book_variants(task: Task) -> tuple[str, ...]:
    return tuple(v for v in task.variants if not is_fresh(v))


def _eligible(task: Task) -> bool:
    book = _book_variants(task)
    return len(book) >= 2 and all(v.isdigit() for v in book)


#: Of each task: its spans, its orders, and of each book variant the data key and the symbols of its data (what
#: :func:`drawn_variants` asks of the book's variants, found as the spans are, from one solve of each).
_SPANS: dict[str, tuple[tuple[Span, ...], tuple[tuple[str, str], ...], dict[str, tuple[tuple, frozenset]]]] = {}


def _spans(task: Task) -> tuple[tuple[Span, ...], tuple[tuple[str, str], ...], dict[str, tuple[tuple, frozenset]]]:
    if task.id not in _SPANS:
        _SPANS[task.id] = _derive_spans(task)
    return _SPANS[task.id]


def _orders(spans, rows: list[dict[str, float]]) -> tuple[tuple[str, str], ...]:
    """The pairs ``(a, b)`` of drawn data of one unit that every book variant giving both orders ``a < b`` (J > Jₑ of
    a gyroscope's rotor): a fresh variant keeps the book's order."""
    pairs = []
    for a in spans:
        for b in spans:
            both = [(row[a.symbol], row[b.symbol]) for row in rows if a.symbol in row and b.symbol in row]
            if a.unit == b.unit and a.symbol != b.symbol and both and all(x < y for x, y in both):
                pairs.append((a.symbol, b.symbol))
    return tuple(pairs)


def _derive_spans(task: Task):
    values: dict[str, list[float]] = {}
    words: dict[str, set] = {}
    units: dict[str, tuple[str, str]] = {}
    rows: list[dict[str, float]] = []
    book: dict[str, tuple[tuple, frozenset]] = {}
    for variant in _book_variants(task):
        rows.append({})
        solution = task.solve(variant)
        book[variant] = (_data_key(solution), frozenset(g.symbol for g in solution.given))
        for g in solution.given:
            magnitude = g.value.magnitude
            if g.exact or np.shape(magnitude) != () or isinstance(magnitude, bool):
                words.setdefault(g.symbol, set()).update({"", "exact"})  # never drawn
                continue
            own = f"{g.value.units:D}"  # pint's own names («newton * meter»), which it reads back
            unit, shown = units.setdefault(g.symbol, (own, g.display_unit or own))
            value = _clean(float(magnitude_in(g.value, unit)))
            values.setdefault(g.symbol, []).append(value)
            rows[-1][g.symbol] = value
            words.setdefault(g.symbol, set()).add(g.description_uk)
    spans = []
    for symbol, found in values.items():
        low, high = min(found), max(found)
        if low == high or len(words[symbol]) != 1 or not all(math.isfinite(v) for v in found):
            continue
        margin = MARGIN * (high - low)
        wide_low, wide_high = low - margin, high + margin
        if low > 0:
            wide_low = max(wide_low, low / 2)
        if high < 0:
            wide_high = min(wide_high, high / 2)
        unit, shown = units[symbol]
        digits = max(_digits(v) for v in found)
        spans.append(Span(symbol, unit, shown, _clean(wide_low), _clean(wide_high), _step(found), (low, high), digits))
    return tuple(spans), _orders(spans, rows), book


def task_spans(task: Task) -> tuple[Span, ...]:
    """The drawable data of ``task`` and where each is drawn (empty for a task whose variants are the book's only:
    a named finite set, symbolic data, a single variant).  Derived from the book's variants once per task."""
    return _spans(task)[0] if _eligible(task) else ()


def task_orders(task: Task) -> tuple[tuple[str, str], ...]:
    """The pairs ``(a, b)`` of drawn data that every book variant orders ``a < b``, and every fresh one keeps."""
    return _spans(task)[1] if _eligible(task) else ()


def has_fresh(task: Task) -> bool:
    """Whether ``--fresh-variants`` gives ``task`` fresh variants (it has drawable data)."""
    return bool(task_spans(task))


def capacity(task: Task) -> int:
    """How many different data the spans of ``task`` hold (an upper bound on its fresh variants per base)."""
    return math.prod(s.count for s in task_spans(task)) if has_fresh(task) else 0


def _data_key(solution) -> tuple:
    """A solved variant's given data, as numbers to compare: two variants with the same are the same variant."""
    return tuple(
        (g.symbol, f"{g.value.units:D}", _clean(float(g.value.magnitude)))
        if np.shape(g.value.magnitude) == ()
        else (g.symbol, str(g.value))
        for g in solution.given
    )


def _valid(task: Task, candidate: FreshVariant):
    """The candidate's solution and its answers if it passes every check (module docstring), else None."""
    extended = extend_task(task, [candidate], labelled=False)  # solved and judged, never shown
    try:
        solution = extended.solve(candidate.id)
        answers = solution_answers(extended, solution)
    except (ValueError, InvariantError, ArithmeticError):  # a datum out of its domain, a solver's invariant broken
        return None
    for value in solution.results.values():
        if not np.all(np.isfinite(np.asarray(value.magnitude, dtype=float))):
            return None
    checkable = [a for a in answers if is_checkable(a)]
    for a in checkable:
        if a.kind != "number":
            continue
        typed = f"{a.ours_text} {a.unit_text}".strip()
        if judge_answer(a, typed, others=answers).status is not Verdict.RIGHT:
            return None
    return solution, answers


def fresh_variants(task: Task, bases, seed) -> list[FreshVariant]:
    """A fresh variant of ``task`` for each student, in list order: student k (1-based) gets «фk», built on
    ``bases[k - 1]`` (see the module docstring and :func:`drawn_variants`)."""
    return [variant for variant, _, _ in drawn_variants(task, bases, seed)]


def drawn_variants(task: Task, bases, seed) -> list[tuple[FreshVariant, Solution, list[Answer]]]:
    """Each student's fresh variant (:func:`fresh_variants`) with the solution and the answers it was checked with:
    the assignment hands them to its answer key (:class:`gyrolab.teach.typed.key.AnswerKey`), which then need not
    solve the variant again.

    Raises
    ------
    ValueError
        In Ukrainian, if the task has no drawable data, or if a student's variant cannot be drawn distinct and
        valid in :data:`MAX_TRIES` tries (the group is larger than the task's spans allow).
    """
    spans, orders = task_spans(task), task_orders(task)
    if not spans:
        raise ValueError(f"задача {task.id} не має числових даних, які можна змінити: її варіанти — лише з практикуму")
    bases = list(bases)
    book = _spans(task)[2]
    taken = {key for key, _ in book.values()}
    out = []
    for number, base in enumerate(bases, start=1):
        if base not in book:
            raise ValueError(f"у задачі {task.id} немає варіанта «{str(base)[:40]}»")
        rng = random.Random(f"gyrolab-fresh/{seed}/{task.id}/{number}")
        own = book[base][1]
        drawn = [s for s in spans if s.symbol in own]
        for _ in range(MAX_TRIES):
            candidate = FreshVariant(fresh_id(number), base, tuple(s.draw(rng) for s in drawn))
            values = {d.symbol: d.value for d in candidate.data}
            if any(values[a] >= values[b] for a, b in orders if a in values and b in values):
                continue
            checked = _valid(task, candidate)
            if checked is None:
                continue
            key = _data_key(checked[0])
            if key in taken:
                continue
            taken.add(key)
            out.append((candidate, *checked))
            break
        else:
            raise ValueError(
                f"задача {task.id}: не вдалося скласти власний варіант студентові №{number} за {MAX_TRIES} спроб — "
                f"у межах даних задачі різних варіантів замало для групи з {len(bases)} студентів"
            )
    return out
