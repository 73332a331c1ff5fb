"""Errata as data: where the book's printed values or text are wrong, and why.

Two kinds, both in ``gyrolab/data``:

* ``errata_answers.csv`` — a printed answer that disagrees with ours beyond its
  printed precision: task, variant, quantity, the printed value, ours (at the
  printed precision), the cause, the evidence, and a *hypothesis* that the
  checker recomputes: ``factor X`` (the book's number is ours times X; X may use ``pi``) or
  ``round_twice`` (the book rounded twice, first to one digit more),
  ``truncated`` (the book dropped the digits instead of rounding),
  ``override SYMBOL=VALUE UNIT`` (solving with that given datum changed gives
  the book's number), or ``typo`` (no arithmetic explains it; the evidence
  says how the book's own numbers show the slip, and a test checks that).
* ``errata_text.csv`` — a formula or claim in the theory text, or a datum of
  a planet table, that is wrong; each is proved by a function of the chapter it
  belongs to (:data:`gyrolab.course.errata.PROOFS`).

An erratum must keep reproducing: if our value changes, or the hypothesis no
longer yields the printed value, the checker fails.

Examples
--------
>>> e = next(e for e in answer_errata() if e.id == "A-1.1-earth-T_m")
>>> e.printed, e.ours, e.hypothesis
('2.007', '2.006', 'round_twice')
"""

from __future__ import annotations

from dataclasses import dataclass
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal
from functools import lru_cache

import sympy as sp

from gyrolab.core.tables import read_table
from gyrolab.core.units import as_quantity, magnitude_in

__all__ = ["Erratum", "TextErratum", "answer_errata", "text_errata"]


@dataclass(frozen=True)
class Erratum:
    """A printed answer that is wrong, with its cause and a recomputable hypothesis."""

    id: str
    task: str
    variant: str
    quantity: str
    printed: str
    ours: str
    cause: str
    evidence: str
    hypothesis: str

    @property
    def chapter(self) -> int:
        return int(self.task.split(".")[0])

    @property
    def hypothesis_uk(self) -> str:
        """The hypothesis in words, for the errata page."""
        kind, _, arg = self.hypothesis.partition(" ")
        factor = arg.replace("pi", "π")
        return {
            "factor": f"надруковане = наше{factor[1:]}"
            if factor.startswith("1/")
            else f"надруковане = {factor} · наше",
            "round_twice": "подвійне округлення нашого значення дає надруковане",
            "truncated": "відкидання зайвих цифр (без округлення) дає надруковане",
            "override": f"розв’язок з {arg} дає надруковане",
            "typo": "описка: арифметика її не пояснює; власні числа практикуму в тому самому рядку її спростовують",
        }.get(kind, self.hypothesis)

    def hypothesis_value(self, task, printed, unit: str, ours: float) -> float | None:
        """The number the hypothesis predicts the book printed, in the printed ``unit``.

        ``ours`` is our value in that unit; only ``override`` needs to solve the task again.
        """
        kind, _, arg = self.hypothesis.partition(" ")
        if kind == "factor":
            return ours * _factor(arg)
        if kind == "round_twice":
            return _round_twice(ours, printed)
        if kind == "truncated":
            return _truncate(ours, printed)
        if kind == "override":
            symbol, _, value = arg.partition("=")
            solution = task.solve(self.variant, overrides={symbol.strip(): as_quantity(value.strip(), name=symbol)})
            return magnitude_in(solution.result(self.quantity), unit)
        if kind == "typo":
            return None
        raise ValueError(
            f"erratum {self.id}: unknown hypothesis {self.hypothesis!r}; "
            "use 'factor X', 'round_twice', 'truncated', 'override SYMBOL=VALUE UNIT' or 'typo'"
        )

    def problem(self, task, printed, unit: str, ours: float) -> str | None:
        """Why this erratum no longer reproduces, or ``None`` when it does (``ours`` in the printed ``unit``)."""
        if printed.text != self.printed:
            return f"the answer table prints {printed.text}, the erratum says {self.printed}"
        if printed.agrees(ours):
            return f"our value {printed.format_like(ours)} now agrees with the book"
        if printed.format_like(ours) != self.ours:
            return f"our value is now {printed.format_like(ours)}, the erratum records {self.ours}"
        predicted = self.hypothesis_value(task, printed, unit, ours)
        if predicted is not None and not printed.agrees(predicted):
            return (
                f"hypothesis '{self.hypothesis}' gives {printed.format_like(predicted)}, not the printed {printed.text}"
            )
        return None


def _factor(text: str) -> float:
    """The number of a ``factor`` hypothesis: ``"2"``, ``"1e4"``, ``"pi"``, ``"1/pi"``.

    >>> _factor("1e4"), round(_factor("1/pi"), 6)
    (10000.0, 0.31831)
    >>> _factor("x")
    Traceback (most recent call last):
    ...
    ValueError: factor 'x' is not a number (use digits, 'pi', '*' and '/')
    """
    try:
        value = sp.parse_expr(
            text,
            local_dict={"pi": sp.pi},
            global_dict={"Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational},
        )
        return float(value)
    except (TypeError, ValueError, SyntaxError, NameError):
        raise ValueError(f"factor {text!r} is not a number (use digits, 'pi', '*' and '/')") from None


def _round_twice(x: float, printed) -> float:
    """Round ``x`` half-up to one digit more than printed, then again to the printed digits.

    This is what a hand calculation does when an intermediate result is written
    down with one extra digit: 2.00645 → 2.0065 → 2.007 (a single rounding gives 2.006).

    >>> from gyrolab.core.printed import PrintedNumber
    >>> _round_twice(2.0064553, PrintedNumber.parse("2.007"))
    2.007
    """
    scale = Decimal(10) ** printed.exponent
    mantissa = Decimal(repr(x)) / scale
    once = mantissa.quantize(Decimal(1).scaleb(-(printed.decimals + 1)), rounding=ROUND_HALF_UP)
    twice = once.quantize(Decimal(1).scaleb(-printed.decimals), rounding=ROUND_HALF_UP)
    return float(twice * scale)


def _truncate(x: float, printed) -> float:
    """Drop the digits after the printed ones instead of rounding: 262.62 → 262.

    >>> from gyrolab.core.printed import PrintedNumber
    >>> _truncate(262.62, PrintedNumber.parse("262"))
    262.0
    """
    scale = Decimal(10) ** printed.exponent
    mantissa = Decimal(repr(x)) / scale
    return float(mantissa.quantize(Decimal(1).scaleb(-printed.decimals), rounding=ROUND_DOWN) * scale)


@dataclass(frozen=True)
class TextErratum:
    """A wrong formula or claim in the theory text of a seed."""

    id: str
    chapter: str
    where: str
    printed: str
    corrected: str
    cause: str
    evidence: str


@lru_cache(maxsize=None)
def answer_errata() -> tuple[Erratum, ...]:
    """All errata of printed answers."""
    table = read_table("errata_answers.csv")
    return tuple(Erratum(**row) for row in table.rows)


@lru_cache(maxsize=None)
def text_errata() -> tuple[TextErratum, ...]:
    """All errata of the theory text."""
    table = read_table("errata_text.csv")
    return tuple(TextErratum(**row) for row in table.rows)
