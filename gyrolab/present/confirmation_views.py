"""The qualitative answers confirmed by the full model, as small Ukrainian tables for the notebooks.

:class:`ConfirmationView` shows, for each task named, the situation simulated, a row per quantity — the formula's
answer, the full model's, the tolerance the approximation allows and the verdict — then what else the full motion
shows and how well the runs kept their invariants.  Tasks whose instrument has no model in gyrolab are gathered in
one table at the end, with why.  Numbers are written as a Ukrainian reader writes them
(:mod:`gyrolab.core.notation.numbers`).

Examples
--------
>>> print(repr(ConfirmationView("4.4", "4.8")))
Задачі без моделі в gyrolab:
  4.4 — той самий гіротахометр на Місяці. Модель не застосовна: гіротахометра (двоступеневого гіроскопа з пружиною) в
  gyrolab немає; у (4.6) ω₀ = √(c/J₁) планети немає взагалі
  4.8 — двоступеневий гірокомпас на Місяці. Модель не застосовна: двоступеневого гірокомпаса в gyrolab немає
"""

from __future__ import annotations

import math

from gyrolab.core.notation.numbers import reader_number
from gyrolab.core.notation.words import capitalized, counted
from gyrolab.course.confirmations import DIRECTION_UK, NUMBER, Check, Confirmation, direction, general
from gyrolab.course.confirmations import chapter2 as confirmations2
from gyrolab.course.confirmations import chapter4 as confirmations4
from gyrolab.present.base import MarkdownView, markdown_table

__all__ = ["ConfirmationView", "confirmation"]


def confirmation(task_id: str) -> Confirmation:
    """The confirmation of one qualitative task of chapter 2 (2.14–2.16) or 4 (4.3–4.20)."""
    if task_id in confirmations2.CONFIRMATIONS:
        return confirmations2.confirm(task_id)
    if task_id in confirmations4.TASK_IDS:
        return confirmations4.confirm(task_id)
    raise ValueError(f"no confirmation for task {task_id!r}; there are 2.14–2.16 and 4.3–4.20")


def marked_numbers(text: str) -> str:
    """A confirmation's text with its marked numbers written as a Ukrainian reader writes them, each with the noun it
    counts agreeing with it.

    >>> from gyrolab.course.confirmations import number
    >>> marked_numbers("зростає в " + number(1.96928, noun="раз")), marked_numbers("за " + number(20, "d", "період"))
    ('зростає в 1,969 раза', 'за 20 періодів')
    """
    return NUMBER.sub(lambda m: counted(reader_number(m[1]), m[2]) if m[2] else reader_number(m[1]), text)


#: Significant digits of a value in a table: a step of 10⁻⁵ relative at least, far above the last-bit noise (≈ 10⁻¹⁰
#: relative) by which an integration on another CPU or libm may differ, so that the stored outputs compare exactly.
DIGITS = 5


def _value(x: float | None, ratio: bool = False, band: float = 0.0) -> str:
    if x is None:
        return "—"
    shown = reader_number(general(x, DIGITS))
    if ratio and math.isfinite(x) and x > 0:
        return f"{shown} ({DIRECTION_UK[direction(x, band)]})"
    return shown


def _absolute_value(x: float, tolerance: float) -> str:
    """A measured value of an absolute row, to two digits below its tolerance's (those are what the row can tell):
    a value at noise level, far inside the tolerance, is written 0 and reads the same on every machine."""
    step = 10.0 ** (math.floor(math.log10(tolerance)) - 2)
    rounded = round(x / step) * step
    return reader_number(general(rounded, 2)) if rounded else "0"


def _tolerance(c: Check) -> str:
    if c.formula is None:
        return "—"
    unit = f"\u00a0{c.absolute_unit_uk}" if c.absolute_unit_uk else ""
    if c.tolerance <= 0:
        return f"не визначено, бо параметр не малий: {marked_numbers(c.basis_uk)}" if c.basis_uk else "не визначено"
    bound = f"±{reader_number(f'{c.tolerance:.1e}')}{unit}"
    return f"{bound} ({marked_numbers(c.basis_uk)})" if c.basis_uk else bound


def _row_cells(c: Check) -> list[str]:
    model = (
        _absolute_value(c.model, c.tolerance)
        if c.absolute_unit_uk and c.tolerance > 0
        else _value(c.model, c.ratio, c.tolerance)
    )
    return [
        marked_numbers(c.label_uk),
        _value(c.formula, c.ratio, c.tolerance),
        model,
        _tolerance(c),
        marked_numbers(c.verdict_uk),
    ]


def _drift_text(c: Confirmation) -> str:
    if not math.isfinite(c.invariant_drift):
        return "рівняння цієї моделі не мають інваріантів, з якими можна звірити розв’язок"
    # a coarse bound, the same on every machine: the drift itself is rounding noise of order 1e-15 … 1e-9
    bound = next((b for b in (1e-12, 1e-10, 1e-8, 1e-6) if c.invariant_drift < b), None)
    shown = f"менше за {reader_number(f'{bound:.0e}')}" if bound else reader_number(f"{c.invariant_drift:.1e}")
    return (
        f"інваріанти руху ({', '.join(c.invariants_uk)}) збережено з відносною похибкою, "
        f"{shown.replace('менше', 'меншою')}"
    )


class ConfirmationView(MarkdownView):
    """The qualitative answers of the named tasks beside the full model's (Markdown for the book, plain text for nbval).

    >>> view = ConfirmationView("4.13")
    >>> print(view._repr_markdown_().splitlines()[0])
    **Задача 4.13** — повна модель: повні нелінійні рівняння розділу 3 для гіроскопа в кардановому підвісі
    """

    def __init__(self, *task_ids: str):
        if not task_ids:
            raise ValueError("name at least one task, e.g. ConfirmationView('4.3', '4.5')")
        self.confirmations = tuple(confirmation(t) for t in task_ids)

    @classmethod
    def of(cls, *confirmations: Confirmation) -> "ConfirmationView":
        """The view of confirmations already computed (no task looked up again)."""
        if not confirmations:
            raise ValueError("give at least one confirmation")
        view = cls.__new__(cls)
        view.confirmations = tuple(confirmations)
        return view

    def _modelled(self):
        return [c for c in self.confirmations if c.applicable]

    def _unmodelled(self):
        return [c for c in self.confirmations if not c.applicable]

    def _markdown(self) -> str:
        parts = []
        for c in self._modelled():
            lines = [
                f"**Задача {c.task_id}** — повна модель: {c.model_uk}",
                "",
                f"*Умови моделювання:* {marked_numbers(c.situation_uk)}.",
                "",
                markdown_table(
                    ["величина", "за формулою", "повна модель", "допуск (обґрунтування)", "висновок"],
                    [_row_cells(k) for k in c.checks],
                ),
                "",
            ]
            lines += [f"- {marked_numbers(n)}" for n in c.notes_uk]
            lines.append(f"- {_drift_text(c)}")
            lines += ["", f"**Висновок:** {marked_numbers(c.verdict_uk)}."]
            parts.append("\n".join(lines))
        rest = self._unmodelled()
        if rest:
            lines = [
                "**Задачі без моделі в gyrolab**",
                "",
                markdown_table(
                    ["задача", "умови", "висновок"],
                    [[c.task_id, c.situation_uk, c.verdict_uk] for c in rest],
                    escape=False,
                ),
            ]
            parts.append("\n".join(lines))
        return "\n\n".join(parts)

    def _text(self) -> str:
        out = []
        for c in self._modelled():
            out.append(f"Задача {c.task_id} — повна модель: {c.model_uk}")
            out.append(f"  умови моделювання: {marked_numbers(c.situation_uk)}")
            for k in c.checks:
                label, formula, model, tol, verdict = _row_cells(k)
                out.append(f"  {label}: формула {formula} | модель {model} | допуск {tol} | {verdict}")
            out += [f"  · {marked_numbers(n)}" for n in c.notes_uk]
            out.append(f"  · {_drift_text(c)}")
            out.append(f"  висновок: {marked_numbers(c.verdict_uk)}")
        rest = self._unmodelled()
        if rest:
            out.append("Задачі без моделі в gyrolab:")
            out += [f"  {c.task_id} — {c.situation_uk}. {capitalized(c.verdict_uk)}" for c in rest]
        return "\n".join(out)
