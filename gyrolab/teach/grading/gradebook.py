"""The graded assignment written out: the gradebook for Moodle (CSV), the answers for a spreadsheet (CSV), the
page for the teacher (HTML), a feedback file per student, and the feedback as a zip Moodle takes back.

:func:`write_gradebook` writes, through :func:`gyrolab.core.folders.output_folder` (refused inside the project
and inside the submissions folder, written aside and swapped in, only its own files ever replaced):

* ``gradebook.csv`` (:func:`gradebook_csv`) — **only what Moodle imports** (Grades → Import → CSV file): a row per
  student with an ID, the columns ``ID``, ``ПІБ`` (left unmapped: for the teacher's eye), a column per task and
  ``Разом``.  **The weights, chosen deliberately: every task weighs the same.**  A task's grade is the share of its
  checkable answers that are right, 0–100 (:func:`moodle_grade`); «Разом» is the mean of the tasks' grades, 0–100
  (:func:`moodle_total`) — by points, task 2.1's nine answers made 9 of 20 points.  Grades are whole numbers (halves
  up), so no decimal separator can be misread (Moodle unformats a grade in its language's notation, and in English
  a comma is a thousands separator).  **A student who handed in nothing has empty cells, not 0** (Moodle reads an
  empty cell as no grade); a task without checkable answers is empty too (the teacher grades it).  **A student
  without an ID is left out** and named on the page: Moodle's importer (``grade/import/csv/classes/load_data.php``,
  ``prepare_import_grade_data``) skips the lookup for an empty identifier and then either aborts the whole import
  («user not found») or, after a row it did match, imports the row's grades into that previous student.  An ID the
  course does not know aborts the whole import too: the ID column must hold what Moodle maps users by — the users'
  *ID number* (or e-mail address).  The file is for a spreadsheet of the Ukrainian locale as well: the separator
  is a semicolon (Moodle's form has to be set to it: its default is the comma), UTF-8 with a byte-order mark
  (Moodle removes it), and a text cell that a spreadsheet would run as a formula (``=…``) is quoted with an
  apostrophe (:func:`gyrolab.teach.formats.spreadsheet.spreadsheet_safe`).  Every header is distinct, as Moodle's CSV
  reader requires.
* ``gradebook-answers.csv`` (:func:`answers_csv`) — for the teacher's spreadsheet, the rest: a row per answer of
  every student (the task, the variant, the answer, the verdict, the point, what was typed, the self-check's count
  of attempts — «—» in a notebook from before it was counted —, the slip the judge named, and the file); the group's
  page (:mod:`gyrolab.teach.grading.group`) is computed from it.
* ``gradebook-group.html`` and ``gradebook-group.pdf`` (:mod:`gyrolab.teach.grading.group`) — the group's picture
  for the teacher before the next class, every number computed from ``gradebook-answers.csv``.
* ``gradebook.html`` (:func:`gradebook_html`) — the assignment in the teacher's words (the course, the group, the
  tasks, the date of grading; its id only for reference), what was read (notebooks, notebooks with an answer and
  students kept apart: «handed in» is at least one typed answer), the table (each task's points and maximum with a
  mark per answer, its attempts beside it and its verdict and what was typed in the mark's tooltip; the total,
  Moodle's grade, «Здано»), the students left out of ``gradebook.csv``, and the problems.  Everything that comes from
  a submission is escaped.
* ``відгуки/NN_<slug>.md`` (:func:`feedback_markdown`) — for each student, in Ukrainian: per task the points and
  each answer's verdict (right, imprecise, wrong unit, the book's erratum value, wrong, unreadable, missing) and what
  to revisit — never a correct value: our own sentences for a right or missing answer, and for any other the
  self-check's own sentence, as the student saw it (the sign, 2π or ω = 2πf, the unit, the digits, the book's
  misprint, «вкажіть одиницю»), which names units, digits and hints but no value (its examples of how to write an
  answer are no answer of any task: ``tests/test_typed_corpus.py`` checks it).
* ``відгуки-Moodle.zip`` (:func:`feedback_zip`) — when the submissions came from Moodle: the same feedback in
  the folders Moodle's «Upload multiple feedback files in a zip» matches to its participants.

Examples
--------
>>> from gyrolab.teach.grading.model import AnswerGrade, Gradebook, StudentGrade, TaskGrade
>>> t = TaskGrade("2.12", "Нутація", "1", "варіант 1", (AnswerGrade("f", "частота нутації", "right", typed="1 Гц"),
...               AnswerGrade("theta_m", "амплітуда нутації", "missing")))
>>> nothing = TaskGrade("2.12", "Нутація", "2", "варіант 2", (AnswerGrade("f", "частота нутації", "missing"),))
>>> book = Gradebook("0123456789abcdef", ("2.12",), (StudentGrade(1, "KV-01", "=Коваль", (t,), ("a.ipynb",)),
...                  StudentGrade(2, "KV-02", "Мельник", (nothing,), ()), StudentGrade(3, "", "Бойко", (nothing,), ())),
...                  ())
>>> print("".join(gradebook_csv(book)).lstrip("\ufeff"), end="")
ID;ПІБ;Задача 2.12;Разом
KV-01;'=Коваль;50;50
KV-02;Мельник;;
"""

from __future__ import annotations

import datetime
import html
import io
import math
import zipfile
from fractions import Fraction
from pathlib import Path
from typing import Iterator

from babel.dates import format_date

from gyrolab.core.folders import OutputFolder, OutputRefused, output_folder
from gyrolab.core.notation.words import capitalized, counted
from gyrolab.present.captions import variant_phrase
from gyrolab.teach.formats.documents import COURSE_UK, html_page_halves, markdown_escape, student_fields
from gyrolab.teach.formats.group import Student
from gyrolab.teach.formats.spreadsheet import csv_text, spreadsheet_safe, task_cell
from gyrolab.teach.grading.group import write_group
from gyrolab.teach.grading.model import (
    AnswerGrade,
    Gradebook,
    StudentGrade,
    TaskGrade,
)
from gyrolab.teach.grading.text import shown
from gyrolab.teach.typed.verdict import Verdict

__all__ = [
    "gradebook_folder",
    "write_files",
    "gradebook_csv",
    "answers_csv",
    "gradebook_html",
    "feedback_zip",
    "moodle_grade",
    "moodle_total",
    "moodle_rows",
    "MOODLE_FEEDBACK_ZIP",
]

#: The folder of the students' feedback, a file each (Ukrainian, as ``assign``'s для_студентів and для_викладача).
FEEDBACK_FOLDER = "відгуки"
#: The first columns of ``gradebook.csv``: the ID (what Moodle maps users by) and the name (left unmapped: for the
#: teacher's eye); a column per task and «Разом» follow.
MOODLE_HEAD = ("ID", "ПІБ")
#: The columns of ``gradebook-answers.csv``, a row per answer.
ANSWERS_HEAD = (
    "№",
    "ПІБ",
    "ID",
    "Задача",
    "Варіант",
    "Величина",
    "Результат",
    "Бал",
    "Введено",
    "Спроб",
    "Помилка",
    "Файл",
)
#: The feedback as Moodle's «Upload multiple feedback files in a zip» takes it (:func:`feedback_zip`).
MOODLE_FEEDBACK_ZIP = "відгуки-Moodle.zip"
#: A verdict's mark in the gradebook's page and the feedback.
MARKS = {
    "right": "✓",
    "imprecise": "≈",
    "wrong_unit": "✗",
    "no_unit": "✗",
    "book_erratum": "†",
    "wrong": "✗",
    "unreadable": "?",
    "missing": "○",
}  # not «—»: after a list's «-» it would read as two dashes

#: What to revisit after each kind of mistake (said once per task).
_REVISIT = {
    "imprecise": "округлення: записуйте відповідь із тією кількістю значущих цифр, з якою дано умову",
    "wrong_unit": "одиниці вимірювання: у яких одиницях шукана величина і як їх переводити",
    "no_unit": "одиниці вимірювання: відповідь — число з одиницею",
    "book_erratum": "таблиці відповідей практикуму: у цьому місці там помилка (див. перелік помилок) — перерахуйте "
    "самостійно",
    "wrong": "хід розв’язку: формули, підстановка даних і переведення одиниць",
    "unreadable": "запис відповіді: число з одиницею (як «1,5 м/с» чи «42 Гц») або вираз через позначення задачі, "
    "аргументи функцій — у дужках",
    "missing": "знайдіть кожну шукану величину й перевірте відповідь самоперевіркою",
}
#: The same after a test (no self-check in its notebooks: ``assign --mode контрольна``).
_REVISIT_TEST = {**_REVISIT, "missing": "знайдіть кожну шукану величину й запишіть її в клітинку відповіді"}


def _number(x) -> str:
    """A number for a spreadsheet of the Ukrainian locale: a whole number as it is, else with a decimal comma.

    >>> _number(3), _number(2.5), _number(4.0)
    ('3', '2,5', '4')
    """
    return str(x) if isinstance(x, int) else f"{x:g}".replace(".", ",")


def _csv_line(cells) -> str:
    return csv_text([cells], guard=False)  # the cells a formula could hide in are guarded by the caller


def moodle_grade(points: int, maximum: int) -> Fraction | None:
    """A task's grade for Moodle, 0–100: the share of its answers that are right (None for a task without
    checkable answers, which the teacher grades).

    >>> moodle_grade(9, 9), moodle_grade(1, 3), moodle_grade(0, 0)
    (Fraction(100, 1), Fraction(100, 3), None)
    """
    return Fraction(100 * points, maximum) if maximum else None


def moodle_total(s: StudentGrade) -> Fraction | None:
    """«Разом» for Moodle, 0–100: the mean of the task grades (:func:`moodle_grade`) — every task weighs the same,
    whatever its number of answers (by points, task 2.1's nine answers outweighed all the others) — or None when
    no task has checkable answers."""
    grades = [g for t in s.tasks if (g := moodle_grade(t.points, t.maximum)) is not None]
    return sum(grades, Fraction(0)) / len(grades) if grades else None


def _whole(x: Fraction | None) -> str:
    """A grade as a whole number, halves rounded up (no decimal separator for Moodle's import to misread), or
    empty.

    >>> _whole(Fraction(100, 3)), _whole(Fraction(5, 2)), _whole(None)
    ('33', '3', '')
    """
    return "" if x is None else str(math.floor(x + Fraction(1, 2)))


def moodle_rows(book: Gradebook) -> list[StudentGrade]:
    """The students who go into ``gradebook.csv``: those with an ID (a row with an empty ID is not matched by
    Moodle, which then aborts the import — or gives its grades to the row before it, see the module docstring)."""
    return [s for s in book.students if s.id.strip()]


def gradebook_csv(book: Gradebook) -> Iterator[str]:
    """``gradebook.csv`` for Moodle's import, a piece per student (see the module docstring for the format and why)."""
    yield _csv_line(list(MOODLE_HEAD) + [f"Задача {t}" for t in book.tasks] + ["Разом"])
    for s in moodle_rows(book):
        cells = [spreadsheet_safe(shown(s.id, 200)), spreadsheet_safe(shown(s.name, 200))]
        if not s.submitted:  # nothing handed in: no grade, not a zero
            cells += [""] * (len(s.tasks) + 1)
        else:
            cells += [_whole(moodle_grade(t.points, t.maximum)) for t in s.tasks] + [_whole(moodle_total(s))]
        yield _csv_line(cells)


def answers_csv(book: Gradebook) -> Iterator[str]:
    """``gradebook-answers.csv`` for the teacher's spreadsheet: a row per answer of every student — the points and
    their maximum live here and in the page, not in the file Moodle imports; what was typed, the verdict, the
    self-check's count of attempts («—» in a notebook from before it was counted) and the file."""
    yield _csv_line(ANSWERS_HEAD)
    for s in book.students:
        person = [str(s.number), spreadsheet_safe(shown(s.name, 200)), spreadsheet_safe(shown(s.id, 200))]
        for t in s.tasks:
            for v in t.verdicts:
                yield _csv_line(
                    person
                    + [
                        task_cell(t.task),
                        spreadsheet_safe(_variant_text(t)),
                        spreadsheet_safe(v.caption),
                        v.status.word,
                        _number(v.points),
                        spreadsheet_safe(v.typed),
                        _attempts(v),
                        spreadsheet_safe(v.slip),
                        spreadsheet_safe(v.source),
                    ]
                )


def _attempts(v: AnswerGrade) -> str:
    """The self-check's count of attempts of an answer, «—» when not recorded (or nothing typed)."""
    return str(v.attempts) if v.attempts is not None and v.typed else "—"


# --------------------------------------------------------------------- the teacher's page


def _e(text) -> str:
    return html.escape(shown(text, 400), quote=True)


def _mark(v: AnswerGrade) -> str:
    tip = f"{v.caption}: {v.status.word}"
    if v.typed:
        tip += f"; введено «{v.typed}»"
    if v.status != Verdict.RIGHT and v.message:
        tip += f"; самоперевірка: {v.message}"
    if v.typed:
        tip += f"; спроб: {_attempts(v)}"
    if v.source:
        tip += f" ({v.source})"
    count = f"<sub>{_attempts(v)}</sub>" if v.typed else ""
    return f'<span class="v-{v.status}" title="{_e(tip)}">{MARKS[v.status]}{count}</span>'


def _counts(t: TaskGrade) -> str:
    counts: dict[str, int] = {}
    for v in t.verdicts:
        counts[v.status] = counts.get(v.status, 0) + 1
    return "; ".join(f"{Verdict(status).word}: {n}" for status, n in counts.items())


def _variant_text(t: TaskGrade) -> str:
    """«варіант 3», «варіант «Меркурій»», «варіант 4 (Земля, 90°)»,
    «єдиний варіант» (:func:`~gyrolab.teach.handout.sheets.variant_phrase`)."""
    return variant_phrase(t.variant, t.variant_label)


def _task_cell(t: TaskGrade) -> str:
    return (
        f"<td><b>{t.points}/{t.maximum}</b> <small>{_e(_variant_text(t))}</small><br>"
        f'<span class="marks">{"".join(_mark(v) for v in t.verdicts)}</span><br><small>{_e(_counts(t))}</small></td>'
    )


_STYLE = (
    "<style>.v-right{color:#070}.v-imprecise,.v-book_erratum{color:#a60}.v-wrong,.v-wrong_unit,.v-no_unit{color:#a00}"
    ".v-unreadable,.v-missing{color:#666}.marks{font-size:1.2em;letter-spacing:.1em}body{max-width:none;margin:1em "
    "2em}</style>\n"
)


def _title(book: Gradebook) -> str:
    """The assignment in the teacher's words: the group (when the record has it) and the tasks.

    >>> from gyrolab.teach.grading.model import Gradebook
    >>> _title(Gradebook("0123", ("1.1", "2.12"), (), (), group="ЛА-31"))
    'група ЛА-31, задачі 1.1, 2.12'
    """
    tasks = f"{'задача' if len(book.tasks) == 1 else 'задачі'} {', '.join(book.tasks)}"
    return f"група {shown(book.group, 80)}, {tasks}" if book.group else tasks


def _teams_text(book: Gradebook) -> str:
    """What team submissions change, for the page's head; ``""`` for a group that handed in one by one."""
    if not book.teams:
        return ""
    return (
        "<p>Подання командні (--teams): теки Moodle названо за командами, тож кожен блокнот оцінено для студента, "
        "якого називають його метадані; два блокноти одного студента з різних тек не оцінено, доки Ви не вирішите "
        "(--owner). Відгуків для Moodle не записано: командна тека — не тека студента.</p>\n"
    )


def _held_text(book: Gradebook) -> str:
    """«; не оцінено ні для кого (конфлікт власника чи Ваше рішення --owner) — 2» where notebooks were held, else «»."""
    if not book.held:
        return ""
    return f"; не оцінено ні для кого (конфлікт власника чи Ваше рішення --owner) — {book.held}"


def gradebook_html(book: Gradebook, today: datetime.date | None = None) -> Iterator[str]:
    """``gradebook.html``: the assignment named in the teacher's words (course, group, tasks, the date of grading;
    its id only as a reference), what was read (notebooks, notebooks with answers, students), the table (student,
    each task's points with a mark per answer and its attempts, the total, Moodle's grade) and the problems."""
    head, tail = html_page_halves("Журнал оцінок")
    yield head.replace("</head>", _STYLE + "</head>", 1)
    submitted = sum(s.submitted for s in book.students)
    no_id = [s for s in book.students if not s.id.strip()]
    when = format_date(today or datetime.date.today(), format="long", locale="uk")
    yield (
        f"<h1>Журнал оцінок: {_e(_title(book))}</h1>\n<p>Практикум «{_e(COURSE_UK)}»; оцінено {html.escape(when)} "
        f"(завдання {_e(book.assignment)} — для довідки).</p>\n<p>У списку групи "
        f"{counted(len(book.students), 'студент')}. Прочитано {counted(book.notebooks, 'блокнот')} цього завдання, "
        f"з них із хоча б однією відповіддю — {book.answered}{_held_text(book)}; здали роботу (хоча б одну "
        f"відповідь) — {counted(submitted, 'студент')}.</p>\n{_teams_text(book)}"
        f"<p>Бал — кількість правильних відповідей; максимум — кількість відповідей, які можна "
        f"перевірити у варіанті студента. Позначки: {MARKS['right']} правильно, {MARKS['imprecise']} округлено надто "
        f"грубо, {MARKS['book_erratum']} значення, надруковане в практикумі з помилкою, {MARKS['wrong']} неправильно "
        f"або неправильна одиниця, {MARKS['unreadable']} не вдалося прочитати, {MARKS['missing']} немає відповіді; "
        "мале число біля позначки — скільки разів студент перевіряв відповідь самоперевіркою («—»: блокнот не "
        "рахував спроб). Підказка, що з’являється під курсором над позначкою, показує введену відповідь і файл, з "
        "якого її взято.</p>\n"
        "<p>Оцінка для Moodle (gradebook.csv): кожна задача важить однаково — частка її правильних відповідей від 0 "
        "до 100, «Разом» — середнє задач (так задача з дев’ятьма відповідями не переважує решту); хто нічого не "
        "здав, отримує порожню клітинку, а не 0.</p>\n"
    )
    if no_id:
        names = ", ".join(_e(s.label) for s in no_id[:10]) + (" …" if len(no_id) > 10 else "")
        yield (
            f"<p>У списку групи немає ідентифікатора: {counted(len(no_id), 'студент')} ({names}) — їх немає в "
            "gradebook.csv (Moodle не зіставив би такого рядка й зупинив би імпорт); оцінки внесіть вручну.</p>\n"
        )
    yield "<table><thead><tr><th>№</th><th>ПІБ</th>"
    yield "".join(f"<th>Задача {_e(t)}</th>" for t in book.tasks)
    yield "<th>Разом</th><th>Для Moodle</th><th>Здано</th><th>файли</th></tr></thead><tbody>\n"
    for s in book.students:
        files = "<br>".join(_e(src) for src in s.sources) or "не надіслано"
        grade = _whole(moodle_total(s)) if s.submitted else ""
        yield (
            f"<tr><td>{s.number}</td><td>{_e(s.label)}</td>{''.join(_task_cell(t) for t in s.tasks)}"
            f"<td><b>{s.total}/{s.maximum}</b></td><td>{grade or '—'}</td><td>{'так' if s.submitted else 'ні'}</td>"
            f"<td><small>{files}</small></td></tr>\n"
        )
    yield "</tbody></table>\n"
    yield f"<h2>Проблеми ({len(book.problems)})</h2>\n"
    if book.problems:
        yield (
            "<ul>\n"
            + "".join(f"<li><code>{_e(p.source)}</code>: {_e(p.reason)}</li>\n" for p in book.problems)
            + "</ul>\n"
        )
    else:
        yield "<p>Проблем немає: кожен файл прочитано й оцінено.</p>\n"
    yield tail.lstrip("\n")


# --------------------------------------------------------------------- the students' feedback


#: What the feedback says of a right or a missing answer, and of one graded without the check's message; a wrong
#: answer's line is the self-check's own sentence (:func:`_said`), which hints (the sign, 2π, a factor of ten, the
#: unit, the digits) but never names our value.
_FEEDBACK = {
    "right": "правильно.",
    "missing": "відповіді немає.",
    "book_erratum": "Ви навели значення з практикуму, але в практикумі тут помилка — перерахуйте самостійно.",
    "imprecise": "значення правильне, але округлене надто грубо — дайте стільки значущих цифр, скільки їх у даних.",
    "wrong_unit": "одиниця не та: ця величина вимірюється в інших одиницях.",
    "no_unit": "без одиниці: число без одиниці вимірювання не є відповіддю.",
    "wrong": "неправильно.",
    "unreadable": "відповідь не вдалося прочитати — запишіть число з одиницею (напр. «12,5 Н·м») або вираз.",
}


def _said(v: AnswerGrade) -> str:
    """What the self-check said of a wrong answer, as the student saw it (the sign, 2π, the unit, the digits, the
    book's misprint, «вкажіть одиницю»: a hint, never our value); the fixed sentence of :data:`_FEEDBACK` for a right
    or missing answer, and for an answer graded without a message."""
    if v.status in (Verdict.RIGHT, Verdict.MISSING) or not v.message.strip():
        return _FEEDBACK[v.status]
    return v.message


def _verdict_line(v: AnswerGrade) -> str:
    """A verdict for the student: the self-check's own sentence (:func:`_said`), which names no value.

    >>> print(_verdict_line(AnswerGrade("omega_1", "кутова швидкість (ω₁, с⁻¹)", "wrong",
    ...       "Неправильно. Схоже, загублено або додано зайвий множник 2π.")))
    - ✗ кутова швидкість (ω₁, с⁻¹) — Неправильно. Схоже, загублено або додано зайвий множник 2π.
    """
    return f"- {MARKS[v.status]} {markdown_escape(v.caption)} — {markdown_escape(_said(v))}"


def _task_section(t: TaskGrade, mode: str = "practice") -> list[str]:
    points = (
        f"Бали: {t.points} з {t.maximum}."
        if t.maximum
        else "Її розв’язок (рівняння) оцінює викладач: автоматичних балів за неї немає."
    )
    heading = f"{markdown_escape(capitalized(_variant_text(t)))}. {points}"
    lines = [f"## Задача {t.task}. {markdown_escape(t.title)}", "", heading, ""]
    if t.by_teacher:
        lines += [f"Викладач оцінює за вашим розв’язком: {markdown_escape('; '.join(t.by_teacher))}.", ""]
    lines += [_verdict_line(v) for v in t.verdicts]
    hints = _REVISIT_TEST if mode == "test" else _REVISIT
    revisit = [hints[status] for status in dict.fromkeys(v.status for v in t.verdicts) if status in hints]
    if revisit:
        lines += ["", f"Що повторити в задачі {t.task}:", ""] + [f"- {r}." for r in revisit]
    return lines + [""]


def feedback_markdown(book: Gradebook, s: StudentGrade) -> str:
    """The feedback of one student (Markdown, Ukrainian): each task's points, each answer's verdict, what to revisit.

    A letter to one person: the polite «Ви», «Ваш» with a capital letter; the student named by «ПІБ» and «ID»
    (a neutral word, whoever the student is); every count agrees with its noun («1 бал», «22 бали»).
    """
    lines = ["# Відгук на практичну роботу", ""]
    lines += [f"**{field}:** {markdown_escape(shown(value, 200))}  " for field, value in student_fields(s.name, s.id)]
    lines += [
        f"Практикум «{COURSE_UK}»  ",
        f"Разом: {counted(s.total, 'бал')}, найбільше можна — {counted(s.maximum, 'бал')} (1 бал за кожну "
        "правильну відповідь).",
        "",
    ]
    if not s.submitted:
        lines += ["Ваших відповідей не отримано: не знайдено ні Вашого блокнота, ні рядків форми відповідей.", ""]
    for t in s.tasks:
        lines += _task_section(t, book.mode)
    return "\n".join(lines)


def feedback_file_stem(book: Gradebook, s: StudentGrade) -> str:
    """``"07_KV-07"``: the number in the list (as many digits as the group needs) and the student's slug, as ``assign``
    names the student's sheet."""
    width = max(2, len(str(len(book.students))))
    return f"{s.number:0{width}d}_{Student(s.number, shown(s.name, 200), shown(s.id, 200)).slug()}"


def gradebook_folder(out, submissions=None, *, overwrite: bool = False):
    """The output folder of ``grade`` (a context manager, :func:`gyrolab.core.folders.output_folder`), checked before
    anything is graded: refused when it is, lies inside or holds the ``submissions`` folder, or a folder of the project.

    Raises
    ------
    gyrolab.core.folders.OutputRefused, FileExistsError, NotADirectoryError
        As :func:`gyrolab.core.folders.output_folder`; nothing is written then.
    """
    protect = []
    if submissions is not None:
        inbox, target = Path(submissions).resolve(), Path(out).resolve() if str(out).strip() else None
        if target is not None and (target == inbox or inbox in target.parents):
            how = "це і є тека" if target == inbox else "вона лежить у теці"
            raise OutputRefused(
                f"у теку {out} не записано нічого: {how} зданих робіт {submissions}; виберіть теку поза нею"
            )
        protect.append(inbox)
    return output_folder(out, overwrite=overwrite, protect=protect, what="grade")


def feedback_zip(book: Gradebook, today: datetime.date | None = None) -> bytes | None:
    """The feedback of every student whose work came from a Moodle folder, as a zip for Moodle's «Upload multiple
    feedback files in a zip» (the assignment's «Feedback files» must be on), or None when no submission came from
    Moodle.

    Each file lies in the folder ``<full name>_<participant id>_assignfeedback_file`` — the name and the number of
    the student's Moodle folder in the downloaded submissions: Moodle's importer
    (``mod/assign/feedback/file/importziplib.php``, ``is_valid_filename_for_import``) splits each folder's name at
    «_» into at least four parts, takes the second as the participant id and the third and fourth as the feedback
    plugin (``assignfeedback``, ``file``), and skips any other file.
    """
    if not book.participants:
        return None
    stamp = (today or datetime.date.today()).timetuple()[:3] + (0, 0, 0)
    by_number = {s.number: s for s in book.students}
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", compression=zipfile.ZIP_DEFLATED) as z:
        for number, name, pid in book.participants:
            s = by_number[number]
            info = zipfile.ZipInfo(f"{name}_{pid}_assignfeedback_file/{feedback_file_stem(book, s)}.md", stamp)
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, feedback_markdown(book, s).encode("utf-8"))
    return buffer.getvalue()


def write_files(folder: OutputFolder, book: Gradebook) -> None:
    """Write ``gradebook.csv``, ``gradebook-answers.csv``, ``gradebook.html``, the group's picture
    (``gradebook-group.html`` and ``.pdf``, :mod:`gyrolab.teach.grading.group`), ``відгуки/``
    (:data:`FEEDBACK_FOLDER`) and, for submissions from Moodle, :data:`MOODLE_FEEDBACK_ZIP` into an open output
    folder."""
    folder.write("gradebook.csv", gradebook_csv(book), encoding="utf-8-sig")
    answers = "".join(answers_csv(book))
    folder.write("gradebook-answers.csv", answers, encoding="utf-8-sig")
    folder.write("gradebook.html", gradebook_html(book))
    write_group(folder, answers, _title(book))  # the group's picture, computed from gradebook-answers.csv alone
    for s in book.students:
        folder.write(f"{FEEDBACK_FOLDER}/{feedback_file_stem(book, s)}.md", feedback_markdown(book, s))
    archive = feedback_zip(book)
    if archive is not None:
        folder.write_bytes(MOODLE_FEEDBACK_ZIP, archive)


def write_gradebook(book: Gradebook, out, submissions=None, *, overwrite: bool = False) -> list[Path]:
    """Write ``gradebook.csv``, ``gradebook.html`` and ``відгуки/`` into ``out`` (see the module docstring).

    Parameters
    ----------
    book : Gradebook
    out : str or Path
        A new folder, or (with ``overwrite``) an earlier output of ``grade``.
    submissions : str or Path, optional
        The submissions folder, which ``out`` may not be, lie in or hold.
    overwrite : bool
        Replace the files an earlier run wrote (each only if unchanged since); other files are kept.

    Returns
    -------
    list of Path
        The files written.

    Raises
    ------
    gyrolab.core.folders.OutputRefused, FileExistsError, NotADirectoryError
        As :func:`gradebook_folder`; nothing is written then.
    """
    with gradebook_folder(out, submissions, overwrite=overwrite) as folder:
        write_files(folder, book)
    return folder.written
