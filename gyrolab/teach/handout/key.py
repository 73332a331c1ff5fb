"""The teacher's answer key and the variant table, as CSV and HTML.

* :func:`key_csv` — a row per answer of every student's variants (columns :data:`KEY_COLUMNS`, Ukrainian, as a
  teacher reads them): the answer's caption, our answer with its unit, the book's printed value beside it where the
  book prints one, and the erratum's cause where the printed value is wrong;
* :func:`key_html` — the same as a page: a table per task, a block of rows per student;
* :func:`variants_csv` — a row per student, a column per task.

The files are produced piece by piece (each function yields text; ``"".join(...)`` is the file), so a group of any
size is written in constant memory, and each (task, variant)'s cells are formatted once. Every CSV cell goes through
:func:`~gyrolab.teach.formats.spreadsheet.spreadsheet_safe`: a name such as ``=HYPERLINK(…)`` is shown by a
spreadsheet as text, never run as a formula (a program reading the files takes the apostrophe off with
:func:`~gyrolab.teach.formats.spreadsheet.spreadsheet_value`); a task is written «задача 2.12», never a bare «2.12»
a spreadsheet would turn into a date; the lines end with CR LF — the conventions of
:mod:`gyrolab.teach.formats.spreadsheet`, the one writer of gyrolab's CSV files. :func:`variants_xlsx` is the
variant table as a workbook, whose text cells a spreadsheet keeps as text (an ID ``0123``).

An answer is named by its caption (:attr:`~gyrolab.teach.typed.answers.Answer.caption`; in HTML
:attr:`~gyrolab.teach.typed.answers.Answer.caption_html`), never by its internal name (``theta_m``, ``dcm[1,2]``), a
variant by its number or name («7», «4 (Земля, n = 60 000 об/хв)», «Марс»:
:func:`~gyrolab.teach.handout.sheets.variant_value`), never its internal id (``mars``), an erratum by its cause
(«загублено множник ½»), an expression in Unicode mathematics (``−sin α sin γ cos β + cos α cos γ``): the key is the
teacher's to read.  No column holds an internal name, because no tool reads the key (``python -m gyrolab grade`` judges
the records of the personal notebooks and the answer forms).

Examples
--------
>>> from gyrolab.teach.handout.assign import assign_variants
>>> from gyrolab.teach.formats.group import parse_group
>>> a = assign_variants(parse_group("name,id\\n=1+1,KV-01\\n"), ["2.12"], seed=1)
>>> print("".join(key_csv(a)).replace("\\r\\n", "\\n"))  # doctest: +ELLIPSIS
№;ПІБ;ID;задача;варіант;величина;наше значення;одиниця;у практикумі;помилка практикуму
1;'=1+1;KV-01;задача 2.12;...;частота нутації (f, Гц);...
1;'=1+1;KV-01;задача 2.12;...;амплітуда нутації (ϑₘ, ″);...
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from typing import Iterator

from gyrolab.core.notation.numbers import reader_quantity, reader_unit, split_scale, spreadsheet_number
from gyrolab.core.notation.words import counted
from gyrolab.core.printed import PrintedNumber
from gyrolab.core.task import Task
from gyrolab.present.captions import variant_label, variant_value
from gyrolab.teach.formats.documents import html_page_halves
from gyrolab.teach.formats.group import Student
from gyrolab.teach.formats.spreadsheet import DELIMITER, LINE_END, csv_text, task_cell, xlsx_bytes
from gyrolab.teach.handout.assign import Assignment
from gyrolab.teach.typed.answers import Answer
from gyrolab.teach.typed.key import AnswerKey

__all__ = ["key_csv", "key_html", "variants_csv", "variants_xlsx"]

#: The key's columns: the student (number in the list, name, ID), the task and variant, the answer's caption
#: («величина»), our value and its unit, the book's printed value and the erratum's cause.
KEY_COLUMNS = (
    "№",
    "ПІБ",
    "ID",
    "задача",
    "варіант",
    "величина",
    "наше значення",
    "одиниця",
    "у практикумі",
    "помилка практикуму",
)


@dataclass(frozen=True)
class KeyRow:
    """One answer of one student's variant of one task."""

    no: int
    student: Student
    task: Task
    variant: str
    answer: Answer

    def cells(self) -> tuple[str, ...]:
        return (str(self.no), self.student.name, self.student.id, *_answer_cells(self.task, self.variant, self.answer))


def _answer_cells(task: Task, variant: str, a: Answer) -> tuple[str, ...]:
    """The answer's cells of a CSV row: a number as a Ukrainian-locale spreadsheet reads one (``7,935E+37``, the
    column's scale folded in) and the unit proper; a word or an expression (Unicode mathematics) as it is."""
    ours, unit, printed = a.ours_text, a.unit_text, a.printed_text
    if a.kind == "number":
        scale, base = split_scale(a.unit)
        ours = spreadsheet_number(a.ours_text, scale)
        printed = spreadsheet_number(a.printed_text, scale) if isinstance(a.printed, PrintedNumber) else a.printed_text
        unit = reader_unit(base, a.quantity_unit)
    if not a.from_practicum:  # our own task (chapter 5): the practicum printed no answer
        printed = ""
    cause = a.erratum.cause if a.erratum is not None else ""
    task_text = task_cell(task.id)  # «задача 2.12»: a bare «2.12» a spreadsheet would read as a date
    return (task_text, variant_value(variant, variant_label(task, variant)), a.caption, ours, unit, printed, cause)


def key_rows(assignment: Assignment, key: AnswerKey | None = None) -> list[KeyRow]:
    """Every answer of every student's variants, students in list order, tasks in the given order.

    >>> from gyrolab.teach.handout.assign import assign_variants
    >>> from gyrolab.teach.formats.group import parse_group
    >>> a = assign_variants(parse_group("id\\nKV-01\\n"), ["2.12"], seed=1)
    >>> [(r.answer.name, r.answer.printed_text) for r in key_rows(a)]  # doctest: +ELLIPSIS
    [('f', ...), ('theta_m', ...)]
    """
    key = key or AnswerKey(tasks=assignment.tasks)
    rows = []
    for i, student in enumerate(assignment.students):
        for task, variant in assignment.pairs(i):
            answers = key.answers(task, variant)
            rows += [KeyRow(i + 1, student, task, variant, a) for a in answers]
    return rows


def _csv_text(rows) -> str:
    """CSV lines of ``rows``, every cell made safe (:func:`gyrolab.teach.formats.spreadsheet.csv_text`)."""
    return csv_text(rows)


def key_csv(assignment: Assignment, key: AnswerKey | None = None) -> Iterator[str]:
    """The key as CSV text, a row per answer (columns :data:`KEY_COLUMNS`), a piece per student.

    A row is the student's cells and the answer's, each part formatted once: the answer's for
    each (task, variant), the student's for each student.
    """
    key = key or AnswerKey(tasks=assignment.tasks)
    tails: dict[tuple[str, str], list[str]] = {}
    yield _csv_text([KEY_COLUMNS])
    for i, student in enumerate(assignment.students):
        head = _csv_text([(str(i + 1), student.name, student.id)]).removesuffix(LINE_END)
        lines = []
        for task, variant in zip(assignment.tasks, assignment.table[i]):
            pair = (task.id, variant)
            if pair not in tails:
                tails[pair] = [_csv_text([_answer_cells(task, variant, a)]) for a in key.answers(task, variant)]
            lines += [f"{head}{DELIMITER}{tail}" for tail in tails[pair]]
        yield "".join(lines)


def _variant_rows(assignment: Assignment, start: int, stop: int):
    names = [{v: variant_value(v, variant_label(t, v)) for v in t.variants} for t in assignment.tasks]
    students = assignment.students
    for i in range(start, stop):
        yield [str(i + 1), students[i].name, students[i].id, *(names[j][v] for j, v in enumerate(assignment.table[i]))]


def _variant_header(assignment: Assignment) -> list[str]:
    # «задача 2.12»: a bare «2.12» a spreadsheet would read as a date
    return ["№", "ПІБ", "ID", *(task_cell(t.id) for t in assignment.tasks)]


def variants_csv(assignment: Assignment) -> Iterator[str]:
    """The variant table: a row per student, a column per task («задача 2.12»), each variant by its number or
    name; a piece per 1000 students."""
    yield _csv_text([_variant_header(assignment)])
    n = len(assignment.students)
    for start in range(0, n, 1000):
        yield _csv_text(_variant_rows(assignment, start, min(start + 1000, n)))


def variants_xlsx(assignment: Assignment) -> bytes:
    """The variant table as a workbook (``variants.xlsx``): every ID and name a text cell, so a spreadsheet keeps
    ``0123`` and ``1-2`` as they are (:mod:`gyrolab.teach.formats.spreadsheet`); the number in the list a number.

    >>> import io, openpyxl
    >>> from gyrolab.teach.handout.assign import assign_variants
    >>> from gyrolab.teach.formats.group import parse_group
    >>> a = assign_variants(parse_group("ПІБ;ID\\nКоваль Анна;0123\\n"), ["2.12"], seed=1)
    >>> rows = openpyxl.load_workbook(io.BytesIO(variants_xlsx(a))).active.iter_rows(values_only=True)
    >>> [row[:3] for row in rows]
    [('№', 'ПІБ', 'ID'), (1, 'Коваль Анна', '0123')]
    """
    rows = _variant_rows(assignment, 0, len(assignment.students))
    return xlsx_bytes([_variant_header(assignment), *([int(r[0]), *r[1:]] for r in rows)], "Варіанти")


def _key_cells(a: Answer) -> str:
    if a.kind == "number":  # as a Ukrainian reader writes it: 7,935·10³⁷ кг·м², 2,110·10²⁹ Дж
        ours = html.escape(reader_quantity(a.ours_text, a.unit, a.quantity_unit))
        printed = html.escape(
            reader_quantity(a.printed_text, a.unit, a.quantity_unit)
            if isinstance(a.printed, PrintedNumber)
            else a.printed_text
        )
    else:
        ours = html.escape(a.ours_text)
        printed = html.escape(a.printed_text)
    if not a.from_practicum:  # our own task (chapter 5): the practicum printed no answer
        printed = "—"
    if a.erratum is not None:
        printed = f'<span class="erratum">{printed} † {html.escape(a.erratum.cause)}</span>'
    return f"<td>{a.caption_html}</td><td>{ours}</td><td>{printed}</td>"


def key_html(assignment: Assignment, key: AnswerKey | None = None) -> Iterator[str]:
    """The key as an HTML page: a table per task, a block of rows per student (a piece per block)."""
    key = key or AnswerKey(tasks=assignment.tasks)
    head, tail = html_page_halves("Ключ відповідей")
    tasks = ", ".join(t.id for t in assignment.tasks)
    yield head
    yield (
        f"<h1>Ключ відповідей (для викладача)</h1>\n<p>Задачі: {html.escape(tasks)}; зерно генератора (--seed): "
        f"{html.escape(str(assignment.seed))}; у списку групи {counted(len(assignment.students), 'студент')}. «У "
        "практикумі» — відповідь, надрукована в практикумі («—» у задач, яких у практикумі немає); † — помилка "
        "практикуму (поруч — її причина), правильна відповідь — наша.</p>\n"
    )
    for j, task in enumerate(assignment.tasks):
        yield (
            f"<h2>Задача {html.escape(task.id)}. "
            f"{html.escape(task.title_uk)}</h2>\n<table><thead><tr><th>№</th><th>ПІБ</th><th>варіант</th><th>величина"
            "</th><th>наше значення</th><th>у практикумі</th></tr></thead><tbody>\n"
        )
        blocks: dict[str, tuple[int, str, str, str]] = {}
        for i, student in enumerate(assignment.students):
            variant = assignment.table[i][j]
            if variant not in blocks:
                answers = key.answers(task, variant)
                rest = "".join(f"<tr>{_key_cells(a)}</tr>\n" for a in answers[1:])
                first = _key_cells(answers[0]) if answers else ""
                blocks[variant] = (
                    len(answers),
                    html.escape(variant_value(variant, variant_label(task, variant))),
                    first,
                    rest,
                )
            n, label, first, rest = blocks[variant]
            if n:
                span = f' rowspan="{n}"'
                yield (
                    f"<tr><td{span}>{i + 1}</td><td{span}>{html.escape(student.label)}</td>"
                    f"<td{span}>{label}</td>{first}</tr>\n{rest}"
                )
        yield "</tbody></table>\n"
    yield tail.lstrip("\n")
