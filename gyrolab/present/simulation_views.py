"""The simulated motion beside the book's formulas and printed answers, as a table for the notebooks.

Every number as a Ukrainian reader writes it (the decimal comma, ·10ⁿ: :mod:`gyrolab.core.notation.numbers`), in the
Markdown and the plain text alike; the digits are those the view has always shown (six significant, the relative
difference with three).

Examples
--------
>>> from gyrolab import get_task
>>> view = SimulationComparisonView(get_task("2.13"), get_task("2.13").solve("1"))
>>> print(view._repr_markdown_().splitlines()[0])
**Задача 2.13, варіант 1: повні рівняння і наближені формули**
"""

from __future__ import annotations

from gyrolab.core.notation.numbers import reader_text, reader_unit
from gyrolab.core.task import Solution, Task
from gyrolab.course.experiments import textbook_comparison
from gyrolab.present.base import MarkdownView, markdown_table

__all__ = ["SimulationComparisonView"]


class SimulationComparisonView(MarkdownView):
    """A variant of task 2.12, 2.13 or 4.1 simulated: each quantity by the full equations,
    by the formula and as printed.

    A renderer for a variant picker: ``picker("2.12", render=SimulationComparisonView)``.
    """

    def __init__(self, task: Task, solution: Solution):
        self.comparison = textbook_comparison(task.id, solution.variant)

    def title(self) -> str:
        return (
            f"Задача {self.comparison.task_id}, варіант {self.comparison.variant}: повні рівняння і наближені формули"
        )

    def _text(self) -> str:
        c = self.comparison
        lines = [f"Задача {c.task_id}, варіант {c.variant}: моделювання | формула | відносна різниця | у практикумі"]
        for r in c.rows:
            printed = "—" if r.printed is None else reader_text(r.printed, ".4g")
            lines.append(
                f"  {r.label_uk}, {reader_unit(r.unit)}: {reader_text(r.simulated, '.6g')} | "
                f"{reader_text(r.formula, '.6g')} | {reader_text(r.relative_error, '.2e')} | {printed}"
            )
        return "\n".join(lines)

    def _markdown(self) -> str:
        rows = []
        for r in self.comparison.rows:
            printed = "—" if r.printed is None else reader_text(r.printed, ".4g")
            other = "; ".join(f"{k}: {reader_text(v, '.6g')}" for k, v in r.other.items()) or "—"
            rows.append(
                [
                    f"{r.label_uk}, {reader_unit(r.unit)}",
                    reader_text(r.simulated, ".6g"),
                    reader_text(r.formula, ".6g"),
                    reader_text(r.relative_error, ".2e"),
                    printed,
                    other,
                    r.note_uk,
                ]
            )  # a «|» in a note is escaped
        header = [
            "величина",
            "моделювання",
            "формула",
            "відносна різниця",
            "у практикумі",
            "уточнена модель",
            "примітка",
        ]
        return f"{self.heading()}\n\n" + markdown_table(header, rows)
