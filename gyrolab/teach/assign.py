"""Variants for a group of students: a deterministic, balanced assignment, the sheets and the answer key.

The group list
--------------
A CSV file (UTF-8, with or without a byte-order mark) whose first line is a header.
The separator is a comma, a semicolon (what a spreadsheet in the Ukrainian locale
saves) or a tab, whichever the header uses.  Two columns are recognised, in any order
and any letter case; other columns are ignored:

* the student's name: ``name``, ``ПІБ``, ``ім'я`` or ``студент``;
* the student's ID (record-book number, e-mail…): ``id``, ``номер`` or ``№``.

At least one of them must be present, and every row must fill each recognised
column.  IDs must be unique; without an ID column, names must be.  Blank lines and
lines starting with ``#`` are skipped.  The order of the rows is the order of the
list: neighbours in it get different variants.

The assignment
--------------
For each task the students, in list order, take the variants of a fresh random
permutation of the task's variants, block after block (a block never starts with
the variant that ended the previous one).  Hence the counts of a task's variants
differ by at most 1, and two neighbours in the list never share a variant when the
task has two or more.  Each task draws from its own ``random.Random`` seeded by the
seed and the task number, so the same group, tasks and seed always give the same
assignment, and adding a task does not change the variants of the others.

The output
----------
:func:`write_assignment` writes into a new folder:

* ``sheets/NN_<student>.md`` and ``.html`` — one sheet per student: for each task its
  number and title, the student's variant and the given data (no answers);
* ``sheets.html`` — all sheets in one file, one per printed page;
* ``key.csv`` and ``key.html`` — the teacher's answer key: for each student and task
  our answers with their units, the book's printed value beside them where the book
  prints one, and the erratum's id where the printed value is wrong;
* ``variants.csv`` — the variant table (a row per student, a column per task).

Examples
--------
>>> group = parse_group("name,id\\nІваненко Іван,KV-01\\nПетренко Ольга,KV-02\\nСидоренко Марко,KV-03\\n")
>>> a = assign_variants(group, ["1.1", "2.12"], seed=7)
>>> [a.variant(i, "2.12") for i in range(3)] == [a.variant(i, "2.12") for i in range(3)]
True
>>> len({a.variant(i, "1.1") for i in range(3)})
3
>>> parse_group("name\\n")
Traceback (most recent call last):
...
gyrolab.teach.assign.EmptyGroupError: group list: no students (only a header)
"""
from __future__ import annotations

import csv
import html
import io
import random
import re
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from gyrolab.core.formula import number_latex
from gyrolab.core.task import Given, Solution, Task
from gyrolab.core.units import superscript, unit_text
from gyrolab.course.registry import get_task
from gyrolab.present.views import printed_unit_text
from gyrolab.teach.answers import Answer, solution_answers

__all__ = [
    "Student",
    "Assignment",
    "GroupFileError",
    "EmptyGroupError",
    "NAME_HEADERS",
    "ID_HEADERS",
    "parse_group",
    "read_group",
    "assign_variants",
    "variant_column",
    "given_text",
    "sheet_markdown",
    "sheet_html",
    "KeyRow",
    "KEY_COLUMNS",
    "key_rows",
    "variants_csv",
    "key_csv",
    "key_html",
    "write_assignment",
]

#: Header names of the name column and of the ID column (compared in lower case).
NAME_HEADERS = ("name", "піб", "ім'я", "ім’я", "студент")
ID_HEADERS = ("id", "номер", "№")

COURSE_UK = "Основи теорії чутливих елементів систем орієнтації"


class GroupFileError(ValueError):
    """The group list is malformed; the message names the line and what is wrong."""


class EmptyGroupError(GroupFileError):
    """The group list has no students."""


@dataclass(frozen=True)
class Student:
    """One student of the group list: the line it came from, the name and the ID (either may be empty)."""

    line: int
    name: str = ""
    id: str = ""

    @property
    def label(self) -> str:
        """``"Іваненко Іван (KV-01)"``, or whichever of the two is known."""
        if self.name and self.id:
            return f"{self.name} ({self.id})"
        return self.name or self.id

    def slug(self) -> str:
        """A file-name part: letters, digits and ``-`` of the ID (or the name), spaces as ``_``.

        >>> Student(2, "Іваненко Іван", "").slug(), Student(3, "", "KV/01").slug()
        ('Іваненко_Іван', 'KV_01')
        """
        text = self.id or self.name
        return re.sub(r"[^\w-]+", "_", text).strip("_") or "student"


# --------------------------------------------------------------------- the group list


def _delimiter(header_line: str) -> str:
    counts = {d: header_line.count(d) for d in (",", ";", "\t")}
    best = max(counts, key=counts.get)
    return best if counts[best] else ","


def _find_column(header: list[str], names: tuple[str, ...], what: str, source: str, line: int) -> int | None:
    found = [i for i, cell in enumerate(header) if cell.strip().lower() in names]
    if len(found) > 1:
        raise GroupFileError(f"{source}, line {line}: the header has {len(found)} {what} columns; keep one")
    return found[0] if found else None


def _data_lines(text: str):
    """(line number, line) of the lines that are neither blank nor comments."""
    for number, line in enumerate(text.splitlines(), start=1):
        if line.strip() and not line.lstrip().startswith("#"):
            yield number, line


def _record(line: str, delimiter: str, source: str, number: int) -> list[str]:
    try:
        rows = list(csv.reader([line], delimiter=delimiter, strict=True))
    except csv.Error as exc:
        raise GroupFileError(f"{source}, line {number}: not a CSV row ({exc})") from None
    return [cell.strip() for cell in rows[0]] if rows else []


def parse_group(text: str, source: str = "group list") -> tuple[Student, ...]:
    """The students of a group list given as text (the format is in the module docstring).

    Parameters
    ----------
    text : str
        The CSV text.
    source : str
        Named in error messages (the file name).

    Raises
    ------
    GroupFileError
        If there is no header, no recognised column, a row of the wrong length, an empty
        name or ID, or a duplicate; the message names the line.
    EmptyGroupError
        If there are no students.

    Examples
    --------
    >>> [s.label for s in parse_group("ПІБ;Група\\nКоваль Анна;ЛА-31\\n\\nМельник Петро;ЛА-31\\n")]
    ['Коваль Анна', 'Мельник Петро']
    >>> parse_group("name,id\\nКоваль Анна,1\\nМельник Петро\\n", "group.csv")
    Traceback (most recent call last):
    ...
    gyrolab.teach.assign.GroupFileError: group.csv, line 3: 1 cell, the header has 2 (name, id)
    """
    text = text.lstrip("\ufeff")
    lines = list(_data_lines(text))
    if not lines:
        raise EmptyGroupError(f"{source}: empty file (expected a header line such as 'name,id')")
    (header_number, header_line), *rows = lines
    delimiter = _delimiter(header_line)
    header = _record(header_line, delimiter, source, header_number)
    name_col = _find_column(header, NAME_HEADERS, "name", source, header_number)
    id_col = _find_column(header, ID_HEADERS, "ID", source, header_number)
    if name_col is None and id_col is None:
        raise GroupFileError(
            f"{source}, line {header_number}: the header {header_line.strip()!r} has no name column "
            f"({', '.join(NAME_HEADERS)}) and no ID column ({', '.join(ID_HEADERS)})"
        )
    students = [_student(number, line, delimiter, header, name_col, id_col, source) for number, line in rows]
    if not students:
        raise EmptyGroupError(f"{source}: no students (only a header)")
    _check_unique(students, "id" if id_col is not None else "name", source)
    return tuple(students)


def _student(number, line, delimiter, header, name_col, id_col, source) -> Student:
    cells = _record(line, delimiter, source, number)
    if len(cells) != len(header) and not (len(cells) > len(header) and not any(cells[len(header):])):
        plural = "cell" if len(cells) == 1 else "cells"
        raise GroupFileError(
            f"{source}, line {number}: {len(cells)} {plural}, the header has {len(header)} ({', '.join(header)})"
        )
    for col, what in ((name_col, "name"), (id_col, "ID")):
        if col is not None and not cells[col]:
            raise GroupFileError(f"{source}, line {number}: empty {what} (column {header[col]!r})")
    return Student(number, cells[name_col] if name_col is not None else "", cells[id_col] if id_col is not None else "")


def _check_unique(students, field: str, source: str) -> None:
    seen: dict[str, int] = {}
    for s in students:
        key = getattr(s, field)
        if key in seen:
            what, advice = ("ID", "") if field == "id" else ("name", " (add an ID column to tell them apart)")
            raise GroupFileError(f"{source}, line {s.line}: duplicate {what} {key!r}, first on line {seen[key]}{advice}")
        seen[key] = s.line


def read_group(path) -> tuple[Student, ...]:
    """The students of the group list in the CSV file ``path`` (see :func:`parse_group`).

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    GroupFileError
        If the file is not UTF-8 text or is malformed.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as exc:
        line = path.read_bytes()[: exc.start].count(b"\n") + 1
        raise GroupFileError(f"{path}, line {line}: not UTF-8 text (save the list as CSV UTF-8)") from None
    return parse_group(text, str(path))


# --------------------------------------------------------------------- the assignment


def variant_column(variants, n: int, rng: random.Random) -> list[str]:
    """Variants for ``n`` students in list order: blocks of random permutations, no equal neighbours.

    Every full block holds each variant once, and the last, partial block at most once,
    so the counts differ by at most 1.

    >>> variant_column(["a", "b"], 5, random.Random(0)) in (list("ababa"), list("babab"))
    True
    >>> variant_column(["only"], 3, random.Random(0))
    ['only', 'only', 'only']
    """
    variants = list(variants)
    if not variants:
        raise ValueError("a task needs at least one variant")
    column: list[str] = []
    while len(column) < n:
        block = variants[:]
        rng.shuffle(block)
        if column and len(block) > 1 and block[0] == column[-1]:
            j = rng.randrange(1, len(block))
            block[0], block[j] = block[j], block[0]
        column.extend(block)
    return column[:n]


def _task_rng(seed, task_id: str) -> random.Random:
    """One generator per task: the same seed gives each task its own, reproducible sequence."""
    return random.Random(f"gyrolab-assign/{seed}/{task_id}")


@dataclass(frozen=True)
class Assignment:
    """Who does which variant: ``table[i][j]`` is the variant of student ``i`` for task ``j``."""

    students: tuple[Student, ...]
    tasks: tuple[Task, ...]
    seed: object
    table: tuple[tuple[str, ...], ...]

    def task_index(self, task_id: str) -> int:
        for j, t in enumerate(self.tasks):
            if t.id == str(task_id).strip():
                return j
        raise ValueError(f"task {task_id!r} is not in this assignment; tasks: {', '.join(t.id for t in self.tasks)}")

    def variant(self, student: int, task_id: str) -> str:
        """The variant of student number ``student`` (0-based, list order) for task ``task_id``."""
        return self.table[student][self.task_index(task_id)]

    def pairs(self, student: int):
        """(task, variant) for every task of the assignment, for one student."""
        return list(zip(self.tasks, self.table[student]))


def _resolve_tasks(tasks) -> tuple[Task, ...]:
    resolved = tuple(t if isinstance(t, Task) else get_task(t) for t in tasks)
    if not resolved:
        raise ValueError("no tasks to assign")
    ids = [t.id for t in resolved]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise ValueError(f"task {', '.join(duplicates)} is listed twice")
    return resolved


def assign_variants(students, tasks, seed) -> Assignment:
    """Give each student one variant of each task (see the module docstring for the rule).

    Parameters
    ----------
    students : sequence of Student
        The group in list order (:func:`read_group`).
    tasks : sequence of str or Task
        Task numbers (``"2.12"``) or tasks.
    seed : int or str
        The seed; the same inputs and seed give the same assignment.

    Raises
    ------
    EmptyGroupError
        If there are no students.
    ValueError
        For an unknown or repeated task.
    """
    students = tuple(students)
    if not students:
        raise EmptyGroupError("no students to assign variants to")
    resolved = _resolve_tasks(tasks)
    columns = [variant_column(t.variants, len(students), _task_rng(seed, t.id)) for t in resolved]
    table = tuple(tuple(col[i] for col in columns) for i in range(len(students)))
    return Assignment(students, resolved, seed, table)


# --------------------------------------------------------------------- solutions, once each


class _Solved:
    """Each (task, variant) solved once, with its answers."""

    def __init__(self):
        self._cache: dict[tuple[str, str], tuple[Solution, list[Answer]]] = {}

    def __call__(self, task: Task, variant: str) -> tuple[Solution, list[Answer]]:
        key = (task.id, variant)
        if key not in self._cache:
            solution = task.solve(variant)
            self._cache[key] = (solution, solution_answers(task, solution))
        return self._cache[key]


def _to_find(task: Task, answers: list[Answer]) -> list[tuple[str, str]]:
    """(caption, unit) of what a sheet names under «Знайти»: the numbers, and the words the book prints.

    The unit is the task's own (``Дж``), not the printed column's (``10²⁹ кг·м²·с⁻²``).
    """
    return [
        (_no_latex(a.label_uk), printed_unit_text(task.quantity(a.name).unit) if a.kind == "number" else "")
        for a in answers
        if a.kind == "number" or (a.kind == "text" and a.printed is not None)
    ]


def _find_text(task: Task, answers: list[Answer]) -> str:
    return "; ".join(caption + (f", {unit}" if unit else "") for caption, unit in _to_find(task, answers))


def _no_latex(text: str) -> str:
    r"""Inline LaTeX of a caption as plain text: ``$J_C = \kappa m R^2$`` → ``J_C = κ m R^2``.

    >>> _no_latex("частка в $J_C = \\kappa m R^2$, $r_{in} = kR$")
    'частка в J_C = κ m R^2, r_in = kR'
    """
    def plain(m):
        body = m.group(1).replace("\\cdot", "·")
        body = re.sub(r"\\([A-Za-z]+)\s*", lambda c: _PRETTY.get(c.group(1)) or sp.pretty(sp.Symbol(c.group(1))) + " ", body)
        return re.sub(r"[{}]", "", body).replace("  ", " ")

    return re.sub(r"\$([^$]*)\$", plain, text)


_PRETTY = {"varphi": "φ", "vartheta": "ϑ"}


def given_text(g: Given) -> str:
    """A given datum as plain text, with the book's digits and Ukrainian units: ``ρ = 769 кг·м⁻³``.

    >>> from gyrolab.core.units import Q_
    >>> given_text(Given("gamma", "гравітаційна стала", Q_(6.6738e-11, "m^3/(kg*s^2)")))
    'γ = 6.674·10⁻¹¹ м³·кг⁻¹·с⁻²'
    """
    q = g.value.to(g.display_unit) if g.display_unit else g.value
    number = re.sub(r" \\cdot 10\^\{(-?\d+)\}", lambda m: "·10" + superscript(m.group(1)), number_latex(float(q.magnitude)))
    symbol = _PRETTY.get(g.symbol) or sp.pretty(sp.Symbol(g.symbol), use_unicode=True)
    unit = unit_text(q.units)
    return f"{symbol} = {number} {unit}".rstrip()


# --------------------------------------------------------------------- sheets


def _variant_label(task: Task, variant: str) -> str:
    return task.variant_labels.get(variant, variant)


def sheet_markdown(assignment: Assignment, student: int, solved=None) -> str:
    """The sheet of student number ``student`` (0-based) in Markdown, formulas in LaTeX.

    >>> a = assign_variants(parse_group("id\\nKV-01\\n"), ["1.3"], seed=1)
    >>> print(sheet_markdown(a, 0))  # doctest: +ELLIPSIS
    # Індивідуальне завдання
    ...
    ## Задача 1.3. Суцільна куля котиться площиною
    <BLANKLINE>
    **Варіант:** суцільна куля
    <BLANKLINE>
    **Дано:**
    <BLANKLINE>
    - радіус кулі (колеса): $R = 0.05000\\ \\text{м}$
    ...
    **Знайти:** повний кінетичний момент відносно центру мас, кг·м²·с⁻¹; кінетична енергія, Дж.
    """
    solved = solved or _Solved()
    s = assignment.students[student]
    lines = ["# Індивідуальне завдання", "", f"**Студент:** {s.label}  ", f"Практикум «{COURSE_UK}»", ""]
    for task, variant in assignment.pairs(student):
        solution, answers = solved(task, variant)
        lines += [f"## Задача {task.id}. {task.title_uk}", "", f"**Варіант:** {_variant_label(task, variant)}", ""]
        if solution.given:
            lines += ["**Дано:**", ""] + [f"- {g.description_uk}: ${g.latex()}$" for g in solution.given] + [""]
        else:
            lines += ["**Дано:** умова й таблиця варіантів задачі в практикумі.", ""]
        find = _find_text(task, answers)
        if find:
            lines += [f"**Знайти:** {find}.", ""]
    return "\n".join(lines).rstrip() + "\n"


_CSS = """
body { font-family: "DejaVu Sans", Arial, sans-serif; max-width: 52em; margin: 2em auto; line-height: 1.4; }
h1 { font-size: 1.4em; } h2 { font-size: 1.15em; margin-top: 1.4em; }
table { border-collapse: collapse; } td, th { border: 1px solid #999; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }
.sheet { page-break-after: always; } .sheet:last-child { page-break-after: auto; }
.erratum { color: #a00; } code { white-space: pre-wrap; }
"""


def _page(title: str, body: str) -> str:
    return (
        '<!DOCTYPE html>\n<html lang="uk">\n<head>\n<meta charset="utf-8">\n'
        f"<title>{html.escape(title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n{body}\n</body>\n</html>\n"
    )


def _sheet_body(assignment: Assignment, student: int, solved) -> str:
    s = assignment.students[student]
    parts = [
        '<section class="sheet">',
        "<h1>Індивідуальне завдання</h1>",
        f"<p><b>Студент:</b> {html.escape(s.label)}<br>Практикум «{html.escape(COURSE_UK)}»</p>",
    ]
    for task, variant in assignment.pairs(student):
        solution, answers = solved(task, variant)
        parts.append(f"<h2>Задача {html.escape(task.id)}. {html.escape(task.title_uk)}</h2>")
        parts.append(f"<p><b>Варіант:</b> {html.escape(_variant_label(task, variant))}</p>")
        if solution.given:
            items = "".join(
                f"<li>{html.escape(_no_latex(g.description_uk))}: {html.escape(given_text(g))}</li>"
                for g in solution.given
            )
            parts.append(f"<p><b>Дано:</b></p><ul>{items}</ul>")
        else:
            parts.append("<p><b>Дано:</b> умова й таблиця варіантів задачі в практикумі.</p>")
        find = _find_text(task, answers)
        if find:
            parts.append(f"<p><b>Знайти:</b> {html.escape(find)}.</p>")
    parts.append("</section>")
    return "\n".join(parts)


def sheet_html(assignment: Assignment, student: int, solved=None) -> str:
    """The sheet of student number ``student`` (0-based) as a standalone HTML page (plain-text formulas)."""
    solved = solved or _Solved()
    return _page(f"Завдання: {assignment.students[student].label}", _sheet_body(assignment, student, solved))


# --------------------------------------------------------------------- the answer key

KEY_COLUMNS = ("no", "name", "id", "task", "variant", "variant_label", "answer", "label", "ours", "unit", "printed", "erratum")


@dataclass(frozen=True)
class KeyRow:
    """One answer of one student's variant of one task."""

    no: int
    student: Student
    task: Task
    variant: str
    answer: Answer

    def cells(self) -> tuple[str, ...]:
        a = self.answer
        return (
            str(self.no), self.student.name, self.student.id, self.task.id, self.variant, _variant_label(self.task, self.variant),
            a.name, _no_latex(a.label_uk), a.ours_text, a.unit_text, a.printed_text, a.erratum_id,
        )


def key_rows(assignment: Assignment, solved=None) -> list[KeyRow]:
    """Every answer of every student's variants, students in list order, tasks in the given order.

    >>> a = assign_variants(parse_group("id\\nKV-01\\n"), ["2.12"], seed=1)
    >>> [(r.answer.name, r.answer.printed_text) for r in key_rows(a)]  # doctest: +ELLIPSIS
    [('f', ...), ('theta_m', ...)]
    """
    solved = solved or _Solved()
    rows = []
    for i, student in enumerate(assignment.students):
        for task, variant in assignment.pairs(i):
            _, answers = solved(task, variant)
            rows += [KeyRow(i + 1, student, task, variant, a) for a in answers]
    return rows


def key_csv(rows: list[KeyRow]) -> str:
    """The key as CSV text, a row per answer (columns :data:`KEY_COLUMNS`)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(KEY_COLUMNS)
    writer.writerows(r.cells() for r in rows)
    return buffer.getvalue()


def _key_cells(r: KeyRow) -> str:
    a = r.answer
    ours = html.escape(a.ours_text) + (f" {html.escape(a.unit_text)}" if a.unit_text else "")
    if a.kind == "expression":
        ours = f"<code>{html.escape(a.ours_text)}</code>"
    printed = html.escape(a.printed_text)
    if a.erratum is not None:
        printed = f'<span class="erratum" title="{html.escape(a.erratum.cause)}">{printed} † {html.escape(a.erratum.id)}</span>'
    return f"<td>{html.escape(_no_latex(a.label_uk))}</td><td>{ours}</td><td>{printed}</td>"


def key_html(assignment: Assignment, rows: list[KeyRow]) -> str:
    """The key as an HTML page: a table per task, a block of rows per student."""
    tasks = ", ".join(t.id for t in assignment.tasks)
    parts = [
        "<h1>Ключ відповідей (для викладача)</h1>",
        f"<p>Задачі: {html.escape(tasks)}; seed: {html.escape(str(assignment.seed))}; студентів: {len(assignment.students)}. "
        "«Книга» — надрукована відповідь практикуму; † — похибка книги (ідентифікатор у переліку похибок), правильна — наша.</p>",
    ]
    for task in assignment.tasks:
        parts.append(f"<h2>Задача {html.escape(task.id)}. {html.escape(task.title_uk)}</h2>")
        parts.append("<table><thead><tr><th>№</th><th>студент</th><th>варіант</th><th>величина</th><th>наше</th><th>книга</th></tr></thead><tbody>")
        mine = [r for r in rows if r.task.id == task.id]
        for no in dict.fromkeys(r.no for r in mine):
            block = [r for r in mine if r.no == no]
            head = block[0]
            span = f' rowspan="{len(block)}"'
            parts.append(
                f"<tr><td{span}>{no}</td><td{span}>{html.escape(head.student.label)}</td>"
                f"<td{span}>{html.escape(_variant_label(task, head.variant))}</td>{_key_cells(head)}</tr>"
            )
            parts += [f"<tr>{_key_cells(r)}</tr>" for r in block[1:]]
        parts.append("</tbody></table>")
    return _page("Ключ відповідей", "\n".join(parts))


def variants_csv(assignment: Assignment) -> str:
    """The variant table: a row per student, a column per task."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(["no", "name", "id", *(t.id for t in assignment.tasks)])
    for i, s in enumerate(assignment.students):
        writer.writerow([i + 1, s.name, s.id, *assignment.table[i]])
    return buffer.getvalue()


# --------------------------------------------------------------------- writing the folder

_TOP_FILES = ("sheets.html", "key.csv", "key.html", "variants.csv")


def _prepare(out: Path, overwrite: bool) -> None:
    """Create ``out``; an existing folder is refused unless ``overwrite``, then our previous files are removed."""
    if out.exists() and not out.is_dir():
        raise NotADirectoryError(f"output {out} exists and is not a folder")
    if out.exists():
        if not overwrite:
            raise FileExistsError(f"output folder {out} already exists; choose another or overwrite it (--overwrite)")
        for name in _TOP_FILES:
            (out / name).unlink(missing_ok=True)
        sheets = out / "sheets"
        if sheets.is_dir():
            for f in sheets.iterdir():
                if f.is_file() and f.suffix in (".md", ".html"):
                    f.unlink()
    (out / "sheets").mkdir(parents=True, exist_ok=True)


def _sheet_name(assignment: Assignment, i: int) -> str:
    width = max(2, len(str(len(assignment.students))))
    return f"{i + 1:0{width}d}_{assignment.students[i].slug()}"


def write_assignment(assignment: Assignment, out, overwrite: bool = False) -> list[Path]:
    """Write the sheets, the key and the variant table into the folder ``out``.

    Parameters
    ----------
    assignment : Assignment
    out : str or Path
        A folder that does not exist yet (it is created).
    overwrite : bool
        Allow an existing folder: the files a previous run wrote there (``sheets/*.md``,
        ``sheets/*.html``, ``sheets.html``, ``key.*``, ``variants.csv``) are replaced;
        other files are left alone.

    Returns
    -------
    list of Path
        The files written.

    Raises
    ------
    FileExistsError
        If ``out`` exists and ``overwrite`` is false.
    NotADirectoryError
        If ``out`` is a file.
    """
    out = Path(out)
    _prepare(out, overwrite)
    solved = _Solved()
    written = []
    bodies = []
    for i in range(len(assignment.students)):
        name = _sheet_name(assignment, i)
        md, body = sheet_markdown(assignment, i, solved), _sheet_body(assignment, i, solved)
        bodies.append(body)
        written += [_write(out / "sheets" / f"{name}.md", md), _write(out / "sheets" / f"{name}.html", _page(name, body))]
    written.append(_write(out / "sheets.html", _page("Індивідуальні завдання", "\n".join(bodies))))
    rows = key_rows(assignment, solved)
    written.append(_write(out / "key.csv", key_csv(rows), encoding="utf-8-sig"))
    written.append(_write(out / "key.html", key_html(assignment, rows)))
    written.append(_write(out / "variants.csv", variants_csv(assignment), encoding="utf-8-sig"))
    return written


def _write(path: Path, text: str, encoding: str = "utf-8") -> Path:
    path.write_text(text, encoding=encoding)
    return path


# --------------------------------------------------------------------- benchmark



