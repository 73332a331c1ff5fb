"""Grading the practical: the submitted personal notebooks (and answer forms) judged against the assignment.

:func:`grade_submissions` reads a folder of submissions and returns a :class:`Gradebook`, which
:mod:`gyrolab.teach.gradebook` writes out.  A submission is data, never code: a notebook is read as JSON with a size
limit (:func:`gyrolab.teach.practical.read_notebook_json`), nothing in it is executed or unpickled, and whatever it
holds becomes a verdict or a :class:`Problem` — never an exception.

* **Whose it is.**  A notebook belongs to the student its ``gyrolab`` metadata name
  (:func:`~gyrolab.teach.practical.notebook_identity`): number, ID and name must all be those of a student of the
  assignment record, and its assignment id the record's.  The file's name is never used.
* **What is graded.**  The answers its self-checks recorded (:func:`~gyrolab.teach.practical.answer_records`) for
  the tasks of the notebook's chapter that the student was assigned, and only those recorded for the student's own
  variant; a later record of a (task, answer) supersedes an earlier one, and an entry typed blank is no answer.
  What the student typed is judged afresh by :func:`~gyrolab.teach.answer_check.judge_answer`; the ``status`` a
  record stores is never read.  Each (task, variant) is solved once for the whole group, and each distinct typed
  text judged once.
* **Answer forms** (CSV, contract §4: ``id`` and/or ``name``, ``task``, ``quantity``, ``answer``, optional
  ``variant``; UTF-8 with or without a BOM, comma or semicolon) found in the folder or given apart: a row's answer
  supersedes a notebook's answer to the same (task, answer), and a later row an earlier one.  ``quantity`` is the
  answer's name (``f``, ``dcm[1,2]``) or its Ukrainian caption.
* **Duplicates.**  Two notebooks of the same student and chapter are never merged: the one with more answers of
  the assigned variants is graded; on a tie, the one modified later; on a tie again, the first by its path.  The
  other is reported, with the reason of the choice.
* **Problems** (a line each, in Ukrainian, naming the file): a file that is no notebook or CSV, unreadable, not
  UTF-8, not JSON, too large or nested too deeply; a notebook without gyrolab metadata, with malformed metadata,
  of another assignment, of an unknown student, of a chapter without an assigned task; a variant in the metadata
  or the records other than the one assigned (those answers are not graded); answers to tasks not assigned or to
  unknown quantities; a duplicate; a CSV that is no answer form, or a row naming an unknown student, task or
  quantity.  Hidden files and folders (``.ipynb_checkpoints``) are skipped unread.

Points (contract §5): 1 per ``right`` answer; a task's maximum is the number of its checkable answers for the
student's variant.

Examples
--------
>>> import json, tempfile, pathlib
>>> from gyrolab.teach.practical import ANSWERS_MIME, seal
>>> record = {"format": 1, "seed": 1, "tasks": ["2.12"],
...           "students": [{"number": 1, "id": "KV-01", "name": "Коваль Анна", "variants": {"2.12": "1"}}]}
>>> record = seal(record)
>>> nb = {"metadata": {"gyrolab": {"format": 1, "kind": "personal", "assignment": record["id"], "chapter": 2,
...       "student": {"number": 1, "id": "KV-01", "name": "Коваль Анна"}, "tasks": {"2.12": "1"}}},
...       "cells": [{"cell_type": "code", "outputs": [{"output_type": "display_data", "data": {ANSWERS_MIME:
...       {"format": 1, "task": "2.12", "variant": "1", "answers": {"f": {"typed": "833 Гц", "status": "wrong"}}}}}]}]}
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> _ = (folder / "будь-яка назва.ipynb").write_text(json.dumps(nb), encoding="utf-8")
>>> book = grade_submissions(folder, record)
>>> s = book.students[0]
>>> s.total, s.maximum, [v.status for v in s.tasks[0].verdicts]
(1, 2, ['right', 'missing'])
"""
from __future__ import annotations

import csv
import io
import os
import re
import stat
import unicodedata
from dataclasses import dataclass
from pathlib import Path

from gyrolab.core.notation.locale import grouped
from gyrolab.core.notation.tex import plain_text
from gyrolab.core.notation.words import counted
from gyrolab.course.registry import get_task
from gyrolab.teach.answer_check import (
    VERDICT_WORDS,
    CheckResult,
    answer_symbols,
    checkable_answers,
    judge_answer,
)
from gyrolab.teach.answers import Answer
from gyrolab.teach.assign import find_task
from gyrolab.teach.group import ID_HEADERS, NAME_HEADERS, student_label
from gyrolab.teach.practical import (
    MAX_NOTEBOOK_BYTES,
    MAX_TYPED,
    SubmissionError,
    answer_records,
    check_assignment,
    notebook_identity,
    read_assignment,
    read_notebook_json,
)
from gyrolab.teach.output import system_message
from gyrolab.present.captions import variant_label

__all__ = [
    "STATUSES",
    "STATUS_UK",
    "MAX_PROBLEMS_PER_FILE",
    "Problem",
    "Verdict",
    "TaskGrade",
    "StudentGrade",
    "Gradebook",
    "grade_submissions",
    "shown",
]

#: Every verdict on one answer: the self-check's statuses and ``missing`` (no answer given).
STATUSES = ("right", "imprecise", "wrong_unit", "no_unit", "book_erratum", "wrong", "unreadable", "missing")
#: The verdicts as the teacher and the student read them.
STATUS_UK = {**VERDICT_WORDS, "missing": "немає відповіді"}
#: Problems reported for one file at most; the rest are counted in one more line.
MAX_PROBLEMS_PER_FILE = 20

_FORM_COLUMNS = {
    "task": ("task", "задача"), "quantity": ("quantity", "величина"), "answer": ("answer", "відповідь"),
    "variant": ("variant", "варіант"), "id": ID_HEADERS, "name": NAME_HEADERS,
}


# --------------------------------------------------------------------- the gradebook


@dataclass(frozen=True)
class Problem:
    """A file (or a part of one) that was not graded, or not all of it: ``source`` as shown, ``reason`` in Ukrainian."""

    source: str
    reason: str

    def line(self) -> str:
        return f"{self.source}: {self.reason}"


@dataclass(frozen=True)
class Verdict:
    """One answer of a student's variant: its caption, the verdict, the check's message, what was typed, and where."""

    name: str
    caption: str
    status: str
    message: str = ""
    typed: str = ""
    source: str = ""

    @property
    def points(self) -> int:
        return 1 if self.status == "right" else 0


@dataclass(frozen=True)
class TaskGrade:
    """A student's task: the variant and a verdict per checkable answer."""

    task: str
    title: str
    variant: str
    variant_label: str
    verdicts: tuple[Verdict, ...]

    @property
    def points(self) -> int:
        return sum(v.points for v in self.verdicts)

    @property
    def maximum(self) -> int:
        return len(self.verdicts)


@dataclass(frozen=True)
class StudentGrade:
    """A student of the assignment (every one, submitted or not), with a :class:`TaskGrade` per assigned task."""

    number: int
    id: str
    name: str
    tasks: tuple[TaskGrade, ...]
    sources: tuple[str, ...]

    @property
    def label(self) -> str:
        return student_label(self.name, self.id)

    @property
    def total(self) -> int:
        return sum(t.points for t in self.tasks)

    @property
    def maximum(self) -> int:
        return sum(t.maximum for t in self.tasks)

    @property
    def submitted(self) -> bool:
        return bool(self.sources)


@dataclass(frozen=True)
class Gradebook:
    """The graded assignment: its id and tasks, every student in list order, and the problems met."""

    assignment: str
    tasks: tuple[str, ...]
    students: tuple[StudentGrade, ...]
    problems: tuple[Problem, ...]


# --------------------------------------------------------------------- shown text


def shown(text, limit: int = 80) -> str:
    """Text from a submission made safe to print and to write: control, format and unpaired surrogate characters
    as «�», at most ``limit`` characters.

    >>> shown("a\\x1b[31mb\\u202ec\\ud800"), shown("я" * 100, 5)
    ('a�[31mb�c�', 'яяяя…')
    """
    text = "".join(ch if ch.isprintable() else "�" for ch in str(text))
    return text if len(text) <= limit else text[:limit - 1] + "…"


def _norm(text: str) -> str:
    return " ".join(unicodedata.normalize("NFC", text).split()).casefold()


def _name_key(name: str) -> str:
    return re.sub(r"\s+", "", name)


# --------------------------------------------------------------------- the key


class _Key:
    """Each (task, variant) solved once; each distinct typed text of an answer judged once."""

    def __init__(self):
        self._solved: dict[tuple[str, str], tuple[list[Answer], set, dict[str, Answer]]] = {}
        self._judged: dict[tuple[str, str, str, str], CheckResult] = {}

    def answers(self, task: str, variant: str) -> tuple[list[Answer], dict[str, Answer]]:
        if (task, variant) not in self._solved:
            answers = checkable_answers(task, variant)
            lookup = {_name_key(a.name): a for a in answers}
            for a in answers:  # a form may name an answer by its caption, or by its words alone where they are unique
                lookup.setdefault(_norm(a.caption), a)
            words = [_norm(plain_text(a.label_uk)) for a in answers]
            symbols = [_norm(plain_text(f"${a.symbol}$")) if a.symbol else "" for a in answers]  # «θₘ», «ω₂»
            for a, w, sym in zip(answers, words, symbols):
                if words.count(w) == 1:
                    lookup.setdefault(w, a)
                if sym and symbols.count(sym) == 1:
                    lookup.setdefault(sym, a)
            self._solved[task, variant] = (answers, answer_symbols(answers), lookup)
        answers, _, lookup = self._solved[task, variant]
        return answers, lookup

    def find(self, task: str, variant: str, quantity: str) -> Answer | None:
        lookup = self.answers(task, variant)[1]
        return lookup.get(_name_key(quantity)) or lookup.get(_norm(quantity))

    def judge(self, task: str, variant: str, answer: Answer, typed: str) -> CheckResult:
        memo = (task, variant, answer.name, typed)
        if memo not in self._judged:
            self._judged[memo] = judge_answer(answer, typed, symbols=self._solved[task, variant][1])
        return self._judged[memo]


# --------------------------------------------------------------------- problems


class _Problems:
    """The problems of a run, at most :data:`MAX_PROBLEMS_PER_FILE` per file (then one line counts the rest)."""

    def __init__(self):
        self.items: list[Problem] = []
        self._count: dict[str, int] = {}

    def add(self, source: str, reason: str) -> None:
        n = self._count[source] = self._count.get(source, 0) + 1
        if n <= MAX_PROBLEMS_PER_FILE:
            self.items.append(Problem(source, reason))

    def done(self) -> tuple[Problem, ...]:
        more = [Problem(s, f"і ще {counted(n - MAX_PROBLEMS_PER_FILE, 'проблема')} у цьому файлі") for s, n in self._count.items()
                if n > MAX_PROBLEMS_PER_FILE]
        return tuple(self.items + more)


def _read_reason(exc: SubmissionError) -> str:
    return f"{exc} — не оцінено"


def _metadata_reason(exc: SubmissionError) -> str:
    return f"метадані gyrolab пошкоджені — {exc}; не оцінено"


# --------------------------------------------------------------------- the files


def _files(folder: Path, problems: _Problems):
    """(path, shown name) of every file under ``folder``, hidden files and folders left out, in path order; a folder
    that cannot be listed, or a link to a folder (not followed), is a problem."""
    found = []

    def unlisted(exc: OSError) -> None:
        where = shown(os.path.relpath(exc.filename, folder), 200) if exc.filename else "."
        problems.add(where, f"теку не прочитано ({system_message(exc)}) — пропущено")

    for top, dirs, names in os.walk(folder, onerror=unlisted):
        for d in dirs:
            if not d.startswith(".") and os.path.islink(os.path.join(top, d)):
                problems.add(shown(os.path.relpath(os.path.join(top, d), folder), 200), "посилання на теку — не прочитано")
        dirs[:] = sorted(d for d in dirs if not d.startswith(".") and not os.path.islink(os.path.join(top, d)))
        for name in names:
            if not name.startswith("."):
                path = Path(top, name)
                found.append((path, shown(os.path.relpath(path, folder), 200)))
    return sorted(found, key=lambda item: item[1])


def _regular_size(path: Path, source: str, problems: _Problems) -> int | None:
    """The size of a regular file within the limit, else None (and the problem reported)."""
    try:
        st = os.lstat(path)  # a link is not followed: it could point anywhere on the teacher's machine
    except OSError as exc:
        problems.add(source, f"файл не прочитано ({system_message(exc)}) — не оцінено")
        return None
    if stat.S_ISLNK(st.st_mode):
        problems.add(source, "символьне посилання, а не зданий файл — не прочитано")
        return None
    if not stat.S_ISREG(st.st_mode):
        problems.add(source, "не звичайний файл (пристрій чи канал) — пропущено")
        return None
    if st.st_size > MAX_NOTEBOOK_BYTES:
        problems.add(source, f"файл завеликий ({grouped(str(st.st_size))}\u00a0Б; читається щонайбільше {grouped(str(MAX_NOTEBOOK_BYTES))}\u00a0Б) — не оцінено")
        return None
    return st.st_size


@dataclass
class _Submission:
    """A personal notebook read: whose and which chapter, its answers by (task, answer key), and when modified."""

    source: str
    number: int
    chapter: int
    answers: dict[tuple[str, str], tuple[str, str, str]]  # (task, name key) → (name, typed, source)
    mtime: float
    counted: int = 0


def _same(a, b) -> bool:
    return isinstance(a, str) and isinstance(b, str) and _norm(a) == _norm(b)


def _record_student(record: dict, who: dict) -> dict | None:
    k = who["number"]
    students = record["students"]
    s = students[k - 1] if 1 <= k <= len(students) else None
    if s is not None and _same(s["id"], who["id"]) and _same(s["name"], who["name"]):
        return s
    return None


def _label(who: dict) -> str:
    """A submitted notebook's student, as named to the teacher, each part cut to a bounded length."""
    return student_label(shown(who.get("name", ""), 60), shown(who.get("id", ""), 40))


def _notebook(path: Path, source: str, record: dict, problems: _Problems) -> _Submission | None:
    if _regular_size(path, source, problems) is None:
        return None
    try:
        mtime = os.stat(path).st_mtime
        nb = read_notebook_json(path, what="файл")
    except OSError as exc:
        problems.add(source, f"файл не прочитано ({system_message(exc)}) — не оцінено")
        return None
    except SubmissionError as exc:
        problems.add(source, _read_reason(exc))
        return None
    try:
        identity = notebook_identity(nb)
    except SubmissionError as exc:
        problems.add(source, _metadata_reason(exc))
        return None
    if identity is None:
        problems.add(source, "блокнот без метаданих gyrolab (не персональний блокнот цього практикуму) — не оцінено")
        return None
    if identity["assignment"] != record["id"]:
        problems.add(source, f"блокнот іншого завдання ({shown(identity['assignment'], 32)}, а оцінюємо {record['id']}) — не оцінено")
        return None
    who = identity["student"]
    student = _record_student(record, who)
    if student is None:
        problems.add(source, f"невідомий студент №{shown(who['number'], 12)} «{_label(who)}»: у цьому завданні такого немає — не оцінено")
        return None
    chapter = identity["chapter"]
    assigned = {t: v for t, v in student["variants"].items() if get_task(t).chapter == chapter}
    if not assigned:
        problems.add(source, f"у розділі {shown(chapter, 12)} студентові не задано жодної задачі — не оцінено")
        return None
    for task, variant in identity["tasks"].items():
        if task in assigned and variant != assigned[task]:
            problems.add(source, f"у метаданих задача {task} має варіант «{shown(variant_label(get_task(task), variant), 40)}», "
                                 f"а студентові задано «{variant_label(get_task(task), assigned[task])}»: відповіді іншого варіанта не оцінено")
        elif task not in assigned:
            problems.add(source, f"у метаданих задача {task}, якої студентові в розділі {chapter} не задано")
    records, skipped = answer_records(nb)
    if skipped:
        problems.add(source, f"пошкоджених записів відповідей — {len(skipped)}, їх пропущено")
    answers: dict[tuple[str, str], tuple[str, str, str]] = {}
    foreign: dict[str, set[str]] = {}
    for r in records:
        task = r["task"]
        if task not in assigned:
            foreign.setdefault(task, set())
        elif r["variant"] != assigned[task]:
            foreign.setdefault(task, set()).add(r["variant"])
        else:
            for name, entry in r["answers"].items():
                if entry["typed"].strip():
                    answers[task, _name_key(name)] = (name, entry["typed"], source)
    for task, variants in sorted(foreign.items()):
        if task not in assigned:
            problems.add(source, f"відповіді до задачі {task}, якої студентові в розділі {chapter} не задано — не оцінено")
        else:
            wrong = ", ".join(f"«{shown(variant_label(get_task(task), v), 20)}»" for v in sorted(variants)[:3])
            problems.add(source, f"відповіді до задачі {task} записано для варіанта {wrong}, а студентові задано "
                                 f"«{variant_label(get_task(task), assigned[task])}» — їх не оцінено")
    return _Submission(source, student["number"], chapter, answers, mtime)


# --------------------------------------------------------------------- answer forms


def _form(path: Path, source: str, record: dict, key: _Key, problems: _Problems) -> list[tuple[int, str, str, str, str]]:
    """The answers of an answer form: (student number, task, answer name, typed, source) per usable row."""
    if _regular_size(path, source, problems) is None:
        return []
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except OSError as exc:
        problems.add(source, f"файл не прочитано ({system_message(exc)}) — не оцінено")
        return []
    except UnicodeDecodeError:
        problems.add(source, "CSV не в кодуванні UTF-8 — не прочитано (збережіть як «CSV UTF-8»)")
        return []
    header_line = next((line for line in text.splitlines() if line.strip()), "")
    delimiter = ";" if header_line.count(";") > header_line.count(",") else ","
    try:
        rows = list(csv.reader(io.StringIO(text, newline=""), delimiter=delimiter, strict=True))
    except csv.Error as exc:
        problems.add(source, "не CSV (рядки не розбираються на комірки) — не прочитано")
        return []
    rows = [(n, row) for n, row in enumerate(rows, start=1) if any(cell.strip() for cell in row)]
    if not rows:
        problems.add(source, "порожній CSV — пропущено")
        return []
    header = [cell.strip().lower() for cell in rows[0][1]]
    column = {what: next((i for i, h in enumerate(header) if h in names), None) for what, names in _FORM_COLUMNS.items()}
    if None in (column["task"], column["quantity"], column["answer"]) or (column["id"] is None and column["name"] is None):
        problems.add(source, "у CSV немає стовпців ПІБ або ID, задача, величина й відповідь, тож це не форма відповідей — пропущено")
        return []
    by_id = {_norm(s["id"]): s for s in record["students"] if s["id"]}
    by_name = {_norm(s["name"]): s for s in record["students"] if s["name"]}
    found = []
    for n, row in rows[1:]:
        where = f"рядок {n}"
        if len(row) > len(header):  # «0,082 ″» unquoted in a comma-separated form: the value split in two
            problems.add(source, f"{where}: комірок більше ({len(row)}), ніж стовпців у заголовку ({len(header)}) — "
                                 "мабуть, десяткова кома у файлі з роздільником «,»: візьміть відповідь у лапки або "
                                 "збережіть форму з роздільником «;»; не оцінено")
            continue
        cell = {what: (row[i].strip() if i is not None and i < len(row) else "") for what, i in column.items()}
        student = by_id.get(_norm(cell["id"])) if cell["id"] else by_name.get(_norm(cell["name"]))
        if student is None:
            problems.add(source, f"{where}: невідомий студент «{shown(cell['id'] or cell['name'], 60)}» — пропущено")
            continue
        task, typed = cell["task"], cell["answer"]
        if task not in student["variants"]:
            problems.add(source, f"{where}: задачі «{shown(task, 20)}» у завданні немає — пропущено")
            continue
        variant = student["variants"][task]
        if cell["variant"] and _variant_named(task, cell["variant"]) != variant:  # by its id or its label: «Нептун»
            problems.add(source, f"{where}: варіант «{shown(cell['variant'], 20)}» задачі {task}, а студентові задано "
                                 f"«{variant_label(get_task(task), variant)}» — не оцінено")
            continue
        answer = key.find(task, variant, cell["quantity"])
        if answer is None:
            problems.add(source, f"{where}: у задачі {task} немає величини «{shown(cell['quantity'], 40)}» — пропущено")
        elif len(typed) > MAX_TYPED:
            problems.add(source, f"{where}: відповідь довша за {MAX_TYPED} символів — не оцінено")
        elif typed:
            found.append((student["number"], task, answer.name, typed, f"{source}, {where}"))
    return found


def _variant_named(task: str, text: str) -> str | None:
    """The variant of ``task`` that ``text`` names, by its id or its label (``neptune``, «Нептун»), or None."""
    try:
        return get_task(task).check_variant(text)
    except (KeyError, ValueError):
        return None


# --------------------------------------------------------------------- grading


def _choose(subs: list[_Submission], key: _Key, record: dict, problems: _Problems) -> _Submission:
    """The notebook graded among a student's notebooks of one chapter (see the module docstring)."""
    for sub in subs:
        variants = record["students"][sub.number - 1]["variants"]
        sub.counted = sum(1 for (task, name) in sub.answers if key.find(task, variants[task], name) is not None)
    ranked = sorted(subs, key=lambda s: (-s.counted, -s.mtime, s.source))
    best = ranked[0]
    for other in ranked[1:]:
        if other.counted < best.counted:
            why = f"у ньому більше відповідей: {best.counted} проти {other.counted}"
        elif other.mtime < best.mtime:
            why = f"відповідей стільки ж ({best.counted}), але його змінено пізніше"
        else:
            why = f"відповідей стільки ж ({best.counted}) і час зміни той самий; обрано перший за назвою"
        problems.add(other.source, f"дублікат: ще один блокнот розділу {best.chapter} того самого студента; оцінено "
                                   f"«{best.source}» ({why}), цей — ні")
    return best


def _task_grade(task_id: str, variant: str, typed: dict, key: _Key, problems: _Problems) -> TaskGrade:
    answers, _ = key.answers(task_id, variant)
    verdicts = []
    known = set()
    for a in answers:
        known.add(_name_key(a.name))
        entry = typed.get((task_id, _name_key(a.name)))
        if entry is None:
            verdicts.append(Verdict(a.name, a.caption, "missing"))
            continue
        _, text, source = entry
        result = key.judge(task_id, variant, a, text)
        verdicts.append(Verdict(a.name, a.caption, result.status, shown(result.message, 300), shown(text, 200), source))
    unknown: dict[str, list[str]] = {}
    for (task, name_key), (name, _, source) in typed.items():
        if task == task_id and name_key not in known:
            unknown.setdefault(source, []).append(name)
    for source, names in unknown.items():
        listed = ", ".join(f"«{shown(n, 30)}»" for n in sorted(names)[:3]) + (" …" if len(names) > 3 else "")
        problems.add(source, f"відповіді до невідомих величин задачі {task_id} ({listed}) — пропущено")
    task = get_task(task_id)
    return TaskGrade(task_id, task.title_uk, variant, variant_label(task, variant), tuple(verdicts))


def _check_variants(record: dict) -> None:
    """Every task of the record is a task of the course and every variant one of its variants (else ValueError)."""
    tasks = {t: find_task(t) for t in record["tasks"]}
    for s in record["students"]:
        for t, v in s["variants"].items():
            if v not in tasks[t].variants:
                raise ValueError(f"у записі завдання студентові №{s['number']} дано варіант «{shown(v, 40)}» задачі {t}, а в неї є "
                                 f"лише варіанти {', '.join(tasks[t].variants)}")


def grade_submissions(submissions, assignment, answers=()) -> Gradebook:
    """Grade a folder of submissions against an assignment.

    Parameters
    ----------
    submissions : str or Path
        A folder: every ``*.ipynb`` under it is read as a personal notebook.  A ``*.csv`` there is reported and
        not read (a form among the students' files could grade anyone): the teacher's forms come as ``answers``.
    assignment : dict, str or Path
        The assignment record (a dict), its file, or the ``assign`` output folder holding it.
    answers : iterable of str or Path
        The teacher's answer forms (CSV), read after the notebooks; an answer in a form replaces the same answer
        of a notebook, and each such replacement is reported.

    Returns
    -------
    Gradebook
        Every student of the assignment, in list order, and every problem met.

    Raises
    ------
    gyrolab.teach.practical.SubmissionError
        If the assignment record is missing or malformed (a submission never raises).
    ValueError
        If the record names a task the course does not have, or a variant its task does not have.
    NotADirectoryError
        If ``submissions`` is not a folder.
    FileNotFoundError
        If an answer form given in ``answers`` does not exist.
    """
    record = check_assignment(assignment) if isinstance(assignment, dict) else read_assignment(assignment)
    _check_variants(record)
    folder = Path(submissions)
    if not folder.is_dir():
        raise NotADirectoryError(f"здані роботи {shown(folder, 200)} — не тека: назвіть теку, у якій лежать здані блокноти")
    extra = [Path(p) for p in answers]
    for p in extra:
        if not p.is_file():
            raise FileNotFoundError(f"немає форми відповідей (CSV) {shown(p, 200)}")
    key, problems = _Key(), _Problems()
    subs: dict[tuple[int, int], list[_Submission]] = {}
    forms: list[tuple[Path, str]] = []
    for path, source in _files(folder, problems):
        suffix = path.suffix.lower()
        if suffix == ".ipynb":
            sub = _notebook(path, source, record, problems)
            if sub is not None:
                subs.setdefault((sub.number, sub.chapter), []).append(sub)
        elif suffix == ".csv" and path.resolve() in {p.resolve() for p in extra}:
            continue  # an answer form the teacher named: read below
        elif suffix == ".csv":  # a form a student dropped among the notebooks could grade anyone: never read
            problems.add(source, "форму відповідей (.csv) серед зданих блокнотів не прочитано: форму викладача "
                                 "передайте окремо (--answers) — пропущено")
        else:
            problems.add(source, "не блокнот (.ipynb) — пропущено")
    forms += [(p, shown(p, 200)) for p in extra]
    typed: dict[int, dict[tuple[str, str], tuple[str, str, str]]] = {}
    sources: dict[int, list[str]] = {}
    for (number, _), group in sorted(subs.items()):
        best = group[0] if len(group) == 1 else _choose(group, key, record, problems)
        typed.setdefault(number, {}).update(best.answers)
        sources.setdefault(number, []).append(best.source)
    for path, source in forms:
        rows = _form(path, source, record, key, problems)
        for number, task, name, text, where in rows:
            mine = typed.setdefault(number, {})
            before = mine.get((task, _name_key(name)))
            if before is not None and before[1] != text:  # the teacher's form wins, and says so
                problems.add(where, f"відповідь «{shown(name, 60)}» до задачі {task} замінює введену в {shown(before[2], 120)}")
            mine[task, _name_key(name)] = (name, text, where)
        for number in dict.fromkeys(r[0] for r in rows):
            sources.setdefault(number, []).append(source)
    students = []
    for s in record["students"]:
        mine = typed.get(s["number"], {})
        tasks = tuple(_task_grade(t, s["variants"][t], mine, key, problems) for t in record["tasks"])
        students.append(StudentGrade(s["number"], s["id"], s["name"], tasks, tuple(sources.get(s["number"], ()))))
    return Gradebook(record["id"], tuple(record["tasks"]), tuple(students), problems.done())
