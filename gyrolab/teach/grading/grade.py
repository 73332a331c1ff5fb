"""Grading the practical: the submitted personal notebooks (and answer forms) judged against the assignment.

:func:`grade_submissions` reads a folder of submissions and returns a :class:`Gradebook`, which
:mod:`gyrolab.teach.grading.gradebook` writes out.  A submission is data, never code: a notebook is read as JSON with a
size limit (:func:`gyrolab.teach.formats.practical.read_notebook_json`), nothing in it is executed or unpickled, and
whatever it holds becomes a verdict or a :class:`Problem` — never an exception.

* **Whose it is.**  A notebook belongs to the student its ``gyrolab`` metadata name
  (:func:`~gyrolab.teach.formats.practical.notebook_identity`): number, ID and name must all be those of a student of
  the assignment record, and its assignment id the record's.  The file's name is never used.
* **What is graded.**  The answers its self-checks recorded (:func:`~gyrolab.teach.formats.practical.answer_records`)
  for the tasks of the notebook's chapter that the student was assigned, and only those recorded for the student's own
  variant; a later record of a (task, answer) supersedes an earlier one, and an entry typed blank is no answer.
  What the student typed is judged afresh by :func:`~gyrolab.teach.typed.judge.judge_answer`; the ``status`` a
  record stores is never read.  The verdict's message — the sentence the self-check showed the student (a sign
  slip, 2π, the unit, the digits, the book's misprint), never our value — goes with it to the feedback.  Each
  (task, variant) is solved once for the whole group, and each distinct typed text judged once.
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
>>> from gyrolab.teach.formats.practical import ANSWERS_MIME, seal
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
>>> s.total, s.maximum, [v.status.word for v in s.tasks[0].verdicts]
(1, 2, ['правильно', 'немає відповіді'])
"""

from __future__ import annotations

from pathlib import Path

from gyrolab.course.registry import get_task
from gyrolab.present.captions import variant_label
from gyrolab.teach.formats.practical import check_assignment, read_assignment
from gyrolab.teach.grading.duplicates import choose
from gyrolab.teach.grading.files import submitted_files
from gyrolab.teach.grading.forms import read_form
from gyrolab.teach.grading.model import AnswerGrade, Gradebook, Problems, StudentGrade, TaskGrade
from gyrolab.teach.grading.notebooks import Submission, read_notebook
from gyrolab.teach.grading.text import shown
from gyrolab.teach.handout.assign import find_task
from gyrolab.teach.typed.key import AnswerKey, name_key
from gyrolab.teach.typed.verdict import Verdict

__all__ = ["grade_submissions"]


# --------------------------------------------------------------------- grading


def _task_grade(task_id: str, variant: str, typed: dict, key: AnswerKey, problems: Problems) -> TaskGrade:
    answers = key.checkable(task_id, variant)
    verdicts = []
    known = set()
    for a in answers:
        known.add(name_key(a.name))
        entry = typed.get((task_id, name_key(a.name)))
        if entry is None:
            verdicts.append(AnswerGrade(a.name, a.caption, Verdict.MISSING))
            continue
        _, text, source = entry
        result = key.judge(task_id, variant, a, text)
        verdicts.append(
            AnswerGrade(a.name, a.caption, result.status, shown(result.message, 300), shown(text, 200), source)
        )
    unknown: dict[str, list[str]] = {}
    for (task, key_of_name), (name, _, source) in typed.items():
        if task == task_id and key_of_name not in known:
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
                raise ValueError(
                    f"у записі завдання студентові №{s['number']} дано варіант «{shown(v, 40)}» задачі {t}, а в неї є "
                    f"лише варіанти {', '.join(tasks[t].variants)}"
                )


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
    gyrolab.teach.formats.practical.SubmissionError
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
        raise NotADirectoryError(
            f"здані роботи {shown(folder, 200)} — не тека: назвіть теку, у якій лежать здані блокноти"
        )
    extra = [Path(p) for p in answers]
    for p in extra:
        if not p.is_file():
            raise FileNotFoundError(f"немає форми відповідей (CSV) {shown(p, 200)}")
    key, problems = AnswerKey(), Problems()
    subs: dict[tuple[int, int], list[Submission]] = {}
    forms: list[tuple[Path, str]] = []
    for path, source in submitted_files(folder, problems):
        suffix = path.suffix.lower()
        if suffix == ".ipynb":
            sub = read_notebook(path, source, record, problems)
            if sub is not None:
                subs.setdefault((sub.number, sub.chapter), []).append(sub)
        elif suffix == ".csv" and path.resolve() in {p.resolve() for p in extra}:
            continue  # an answer form the teacher named: read below
        elif suffix == ".csv":  # a form a student dropped among the notebooks could grade anyone: never read
            problems.add(
                source,
                "форму відповідей (.csv) серед зданих блокнотів не прочитано: форму викладача "
                "передайте окремо (--answers) — пропущено",
            )
        else:
            problems.add(source, "не блокнот (.ipynb) — пропущено")
    forms += [(p, shown(p, 200)) for p in extra]
    typed: dict[int, dict[tuple[str, str], tuple[str, str, str]]] = {}
    sources: dict[int, list[str]] = {}
    for (number, _), group in sorted(subs.items()):
        best = group[0] if len(group) == 1 else choose(group, key, record, problems)
        typed.setdefault(number, {}).update(best.answers)
        sources.setdefault(number, []).append(best.source)
    for path, source in forms:
        rows = read_form(path, source, record, key, problems)
        for number, task, name, text, where in rows:
            mine = typed.setdefault(number, {})
            before = mine.get((task, name_key(name)))
            if before is not None and before[1] != text:  # the teacher's form wins, and says so
                problems.add(
                    where, f"відповідь «{shown(name, 60)}» до задачі {task} замінює введену в {shown(before[2], 120)}"
                )
            mine[task, name_key(name)] = (name, text, where)
        for number in dict.fromkeys(r[0] for r in rows):
            sources.setdefault(number, []).append(source)
    students = []
    for s in record["students"]:
        mine = typed.get(s["number"], {})
        tasks = tuple(_task_grade(t, s["variants"][t], mine, key, problems) for t in record["tasks"])
        students.append(StudentGrade(s["number"], s["id"], s["name"], tasks, tuple(sources.get(s["number"], ()))))
    return Gradebook(record["id"], tuple(record["tasks"]), tuple(students), problems.done())
