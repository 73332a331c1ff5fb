"""The answer checker: every variant of every task against the book's printed answers.

A result *agrees* when it rounds to the printed number at the printed
precision (:meth:`~gyrolab.core.printed.PrintedNumber.agrees`).  A disagreement is
acceptable only when an erratum (:mod:`gyrolab.core.errata`) explains it; an erratum
that no longer reproduces (our value changed, or its hypothesis no longer gives
the printed number) is a failure too.

Examples
--------
>>> from gyrolab import get_task
>>> rows = compare_task(get_task("1.3"))
>>> [(r.quantity, r.printed.text, r.ours_text, r.status) for r in rows]
[('K_C', '2e-3', '2e-3', 'agrees'), ('T', '7e-2', '7e-2', 'agrees')]
"""

from __future__ import annotations

from dataclasses import dataclass

from gyrolab.core.errata import Erratum, answer_errata
from gyrolab.core.printed import PrintedNumber, PrintedText
from gyrolab.core.task import Task
from gyrolab.core.units import magnitude_in

__all__ = ["Comparison", "AnswerMismatch", "compare_solution", "compare_task", "verify_task", "verify_all"]


class AnswerMismatch(AssertionError):
    """Our value disagrees with the book and no erratum explains it (or an erratum went stale)."""


@dataclass(frozen=True)
class Comparison:
    """One printed answer beside ours."""

    task: str
    variant: str
    quantity: str
    unit: str
    printed: PrintedNumber | PrintedText
    ours: float | str
    erratum: Erratum | None
    erratum_problem: str | None = None

    @property
    def agrees(self) -> bool:
        return self.printed.agrees(self.ours)

    @property
    def ours_text(self) -> str:
        """Our value formatted like the printed one."""
        return self.printed.format_like(self.ours)

    @property
    def status(self) -> str:
        """``agrees``, ``erratum`` (explained), ``MISMATCH`` (unexplained) or ``STALE ERRATUM``."""
        if self.erratum_problem:
            return "STALE ERRATUM"
        if self.agrees:
            return "agrees"
        return "erratum" if self.erratum is not None else "MISMATCH"

    @property
    def ok(self) -> bool:
        return self.status in ("agrees", "erratum")


def compare_solution(task: Task, solution) -> list[Comparison]:
    """Compare one solved variant with the book's printed answers for it (empty if none are printed)."""
    answers = task.printed_answers().get(solution.variant, {})
    errata = {e.quantity: e for e in answer_errata() if e.task == task.id and e.variant == solution.variant}
    rows = []
    for q in task.quantities:
        if q.name not in answers:
            continue
        printed, unit = answers[q.name]
        result = solution.result(q.name)
        ours = result if isinstance(printed, PrintedText) else magnitude_in(result, unit)
        erratum = errata.pop(q.name, None)
        problem = erratum.problem(task, printed, unit, ours) if erratum is not None else None
        rows.append(Comparison(task.id, solution.variant, q.name, unit, printed, ours, erratum, problem))
    for quantity, e in errata.items():
        raise AnswerMismatch(
            f"erratum {e.id} names task {task.id} variant {solution.variant!r} quantity {quantity!r}, which "
            "has no printed answer"
        )
    return rows


def compare_task(task: Task) -> list[Comparison]:
    """Compare every printed answer of ``task`` with our solutions (no exception on a mismatch:
    see :func:`verify_task`)."""
    answered = task.printed_answers()
    for e in answer_errata():
        if e.task == task.id and e.variant not in answered:
            raise AnswerMismatch(
                f"erratum {e.id} names task {task.id} variant {e.variant!r}, which has no printed answers"
            )
    return [row for variant in answered for row in compare_solution(task, task.solve(variant))]


def verify_task(task: Task) -> list[Comparison]:
    """:func:`compare_task`, raising :class:`AnswerMismatch` listing every problem."""
    rows = compare_task(task)
    bad = [r for r in rows if not r.ok]
    if bad:
        lines = []
        for r in bad:
            why = r.erratum_problem or "no erratum explains it"
            lines.append(
                f"task {r.task} {r.variant} {r.quantity}: printed {r.printed.text}, ours {r.ours_text} "
                f"[{r.unit}] — {r.status}: {why}"
            )
        raise AnswerMismatch("\n".join(lines))
    return rows


def verify_all(tasks) -> dict[str, list[Comparison]]:
    """Verify several tasks; returns the comparisons per task id."""
    return {t.id: verify_task(t) for t in tasks}
