"""Grading the practical: the submitted personal notebooks (and answer forms) judged against the assignment.

:func:`grade_submissions` reads a folder of submissions and returns a :class:`Gradebook`, which
:mod:`gyrolab.teach.grading.gradebook` writes out.  A submission is data, never code: a notebook is read as JSON with a
size limit (:func:`gyrolab.teach.formats.practical.read_notebook_json`), nothing in it is executed or unpickled, and
whatever it holds becomes a verdict or a :class:`Problem` — never an exception.

* **What is read.**  A folder, or a zip of one — Moodle's «Download all submissions» — read in memory, bounded
  (:mod:`gyrolab.teach.grading.archive`: nothing is extracted to disk); Moodle's own files (an online text,
  ``onlinetext.html``) are left out quietly.
* **Whose it is.**  A notebook belongs to the student its ``gyrolab`` metadata name
  (:func:`~gyrolab.teach.formats.practical.notebook_identity`): number, ID and name must all be those of a student of
  the assignment record, and its assignment id the record's.  All of that is in the handed-out folder, so where the
  path names a student too (:mod:`gyrolab.teach.grading.owners`: Moodle's folder of a participant, the teacher's
  folder or file named by a student's name or ID), the path must agree: a notebook whose metadata name another
  student is a **conflict**, reported and graded for nobody until the teacher decides (``owners``: ``"FILE=ID"``
  grades it for the student its metadata name, ``"FILE=-"`` for nobody; ``"FOLDER=ID"`` says whose a folder is —
  a Moodle folder whose name is not the list's — for every file in it).  A path that names no one proves nothing,
  and the metadata alone say whose it is.
* **What is graded.**  The answers its self-checks recorded (:func:`~gyrolab.teach.formats.practical.answer_records`)
  for the tasks of the notebook's chapter that the student was assigned, and only those recorded for the student's own
  variant; a later record of a (task, answer) supersedes an earlier one, and an entry typed blank is no answer.
  What the student typed is judged afresh by :func:`~gyrolab.teach.typed.judge.judge_answer`; the ``status`` a
  record stores is never read.  The verdict's message — the sentence the self-check showed the student (a sign
  slip, 2π, the unit, the digits, the book's misprint: :mod:`gyrolab.teach.typed.slips`), never our value — goes with
  it to the feedback, without the slip's sentence where the record says ``"hints": false``; the slip's label goes to
  the gradebook for the teacher either way.  Each
  (task, variant) is solved once for the whole group, and each distinct typed text judged once.
* **Answer forms** (CSV, contract §4: ``id`` and/or ``name``, ``task``, ``quantity``, ``answer``, optional
  ``variant``; UTF-8 with or without a BOM, comma or semicolon) found in the folder or given apart: a row's answer
  supersedes a notebook's answer to the same (task, answer), and a later row an earlier one.  ``quantity`` is the
  answer's name (``f``, ``dcm[1,2]``) or its Ukrainian caption.
* **Duplicates.**  Two notebooks of the same student and chapter are never merged, and never resolved by a guess
  between owners (:mod:`~gyrolab.teach.grading.duplicates`): the one whose path names the student (or the teacher's
  decision) is graded, a copy elsewhere is reported; among notebooks in the student's own folder, the one with more
  answers of the assigned variants, then the one modified later; among notebooks whose paths name nobody, none until
  the teacher decides.  Each one not graded is reported, with the reason.
* **Problems** (a line each, in Ukrainian, naming the file): a file that is no notebook or CSV, unreadable, not
  UTF-8, not JSON, too large or nested too deeply; a notebook without gyrolab metadata, with malformed metadata,
  of another assignment, of an unknown student, of a chapter without an assigned task; a conflict of owners; a
  Moodle folder that names nobody of the list; a variant in the metadata
  or the records other than the one assigned (those answers are not graded); answers to tasks not assigned or to
  unknown quantities; a duplicate; a CSV that is no answer form, or a row naming an unknown student, task or
  quantity.  Hidden files and folders (``.ipynb_checkpoints``) are skipped unread.

Points (contract §5): 1 per ``right`` answer; a task's maximum is the number of its checkable answers for the
student's variant.  A recorded answer's ``attempts`` (the self-check's count) goes with its verdict to the gradebook.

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

from gyrolab.core.task import Task
from gyrolab.present.captions import variant_label
from gyrolab.teach.formats.group import student_label
from gyrolab.teach.formats.practical import SubmissionError, check_assignment, read_assignment
from gyrolab.teach.grading.archive import archive_entries, is_archive
from gyrolab.teach.grading.duplicates import choose
from gyrolab.teach.grading.files import Entry, folder_entries
from gyrolab.teach.grading.forms import read_form
from gyrolab.teach.grading.model import AnswerGrade, Gradebook, Problems, StudentGrade, TaskGrade
from gyrolab.teach.grading.notebooks import Submission, read_notebook
from gyrolab.teach.grading.owners import PathOwner, PathOwners, moodle_folder
from gyrolab.teach.grading.text import shown
from gyrolab.teach.handout.assign import find_task
from gyrolab.teach.typed.fresh import FreshVariant, extend_task
from gyrolab.teach.typed.key import AnswerKey, name_key, norm
from gyrolab.teach.typed.verdict import Verdict

__all__ = ["grade_submissions", "record_tasks", "NOBODY"]

#: The teacher's ``--owner FILE=-``: the file is graded for nobody.
NOBODY = "-"


# --------------------------------------------------------------------- grading


def _task_grade(
    task_id: str, variant: str, typed: dict, key: AnswerKey, problems: Problems, hints: bool = True
) -> TaskGrade:
    answers = key.checkable(task_id, variant)
    verdicts = []
    known = set()
    for a in answers:
        known.add(name_key(a.name))
        entry = typed.get((task_id, name_key(a.name)))
        if entry is None:
            verdicts.append(AnswerGrade(a.name, a.caption, Verdict.MISSING))
            continue
        _, text, source, attempts = entry
        result = key.judge(task_id, variant, a, text)
        verdicts.append(
            AnswerGrade(
                a.name,
                a.caption,
                result.status,
                shown(result.said(hints), 300),
                shown(text, 200),
                source,
                attempts,
                result.slip.label if result.slip is not None else "",
            )
        )
    unknown: dict[str, list[str]] = {}
    for (task, key_of_name), (name, _, source, _) in typed.items():
        if task == task_id and key_of_name not in known:
            unknown.setdefault(source, []).append(name)
    for source, names in unknown.items():
        listed = ", ".join(f"«{shown(n, 30)}»" for n in sorted(names)[:3]) + (" …" if len(names) > 3 else "")
        problems.add(source, f"відповіді до невідомих величин задачі {task_id} ({listed}) — пропущено")
    task = key.task(task_id)
    by_teacher = tuple(key.read_by_teacher(task_id, variant))
    return TaskGrade(task_id, task.title_uk, variant, variant_label(task, variant), tuple(verdicts), by_teacher)


def record_tasks(record: dict) -> list[Task]:
    """The tasks of a checked record, each with the record's fresh variants of it (``assign --fresh-variants``: their
    data are the teacher's record's, never a notebook's), every variant a student has checked: a variant its task does
    not have, or a fresh variant whose data its task does not accept, is a ``SubmissionError`` naming it.

    >>> record = {"tasks": ["2.12"], "fresh": {"2.12": {"ф1": {"base": "1", "data": {"n": {"value": -1.0,
    ...           "unit": "revolutions_per_minute", "shown": "rpm", "digits": 1}}}}},
    ...           "students": [{"number": 1, "variants": {"2.12": "ф1"}}]}
    >>> record_tasks(record)
    Traceback (most recent call last):
    ...
    gyrolab.teach.formats.practical.SubmissionError: у записі завдання власний варіант «ф1» задачі 2.12 має дані, яких \
задача не допускає (величину поза її межами чи невідому величину): запис пошкоджено
    """
    tasks = []
    for t in record["tasks"]:
        task = find_task(t)
        entries = record.get("fresh", {}).get(t, {})
        for v, entry in entries.items():
            fresh = FreshVariant.from_record(v, entry)
            if fresh.base not in task.variants:
                raise SubmissionError(
                    f"у записі завдання власний варіант «{v}» задачі {t} складено на варіанті "
                    f"«{shown(fresh.base, 40)}», а в задачі є лише варіанти {', '.join(task.variants)}"
                )
            try:
                extend_task(task, [fresh]).solve(v)
            except (ValueError, TypeError, KeyError, ArithmeticError, RuntimeError) as exc:  # a unit, a domain,
                # an invariant (InvariantError is a RuntimeError) of the recorded data
                raise SubmissionError(
                    f"у записі завдання власний варіант «{v}» задачі {t} має дані, яких задача не допускає (величину "
                    "поза її межами чи невідому величину): запис пошкоджено"
                ) from exc
        if entries:
            task = extend_task(task, [FreshVariant.from_record(v, e) for v, e in entries.items()])
        tasks.append(task)
    by_id = {t.id: t for t in tasks}
    for s in record["students"]:
        for t, v in s["variants"].items():
            if v not in by_id[t].variants:
                raise ValueError(
                    f"у записі завдання студентові №{s['number']} дано варіант «{shown(v, 40)}» задачі {t}, а в неї є "
                    f"лише варіанти {', '.join(by_id[t].variants)}"
                )
    return tasks


def _student_named(record: dict, text: str) -> dict | None:
    """The student of the record that the teacher's ``text`` names: by ID, else by name, else by list number."""
    wanted = norm(text)
    for field in ("id", "name"):
        found = [s for s in record["students"] if s[field] and norm(s[field]) == wanted]
        if len(found) == 1:
            return found[0]
    if wanted.lstrip("№").strip().isdigit():
        k = int(wanted.lstrip("№").strip())
        if 1 <= k <= len(record["students"]):
            return record["students"][k - 1]
    return None


def _decisions(owners, record: dict) -> dict[str, int | None]:
    """The teacher's ``--owner`` decisions, ``"FILE=ID"`` each (or a mapping FILE → ID): file as the report names
    it → the student's number, or None for ``FILE=-`` (graded for nobody)."""
    items = owners.items() if isinstance(owners, dict) else (str(o).rpartition("=")[::2] for o in owners)
    decided: dict[str, int | None] = {}
    for source, who in items:
        source, who = str(source).strip(), str(who).strip()
        if not source or not who:
            raise ValueError(
                f"рішення --owner «{shown(source, 80)}={shown(who, 40)}» має бути «ФАЙЛ=ID» (файл — як його названо в "
                "звіті; ID, ПІБ або № студента у списку) або «ФАЙЛ=-» (не оцінювати ні для кого)"
            )
        if who == NOBODY:
            decided[source] = None
            continue
        student = _student_named(record, who)
        if student is None:
            raise ValueError(
                f"рішення --owner для «{shown(source, 80)}»: у списку групи немає студента «{shown(who, 60)}» "
                "(назвіть його ID, ПІБ або № у списку)"
            )
        decided[source] = student["number"]
    return decided


def _entries(submissions, problems: Problems) -> list[Entry]:
    path = Path(submissions)
    if path.is_dir():
        return folder_entries(path, problems)
    if is_archive(path):
        return archive_entries(path, problems)
    raise NotADirectoryError(
        f"здані роботи {shown(path, 200)} — не тека й не zip-архів: назвіть теку, у якій лежать здані блокноти, або "
        "архів, який дає Moodle («Завантажити всі подання»)"
    )


def _moodle_own(entry: Entry) -> bool:
    """Whether a file is Moodle's own (an online text, a comment: any plugin's folder but the file submission's)."""
    for part in entry.parts[:-1]:
        folder = moodle_folder(part)
        if folder is not None:
            return folder[2:] != ("assignsubmission", "file")
    return False


def _who(record: dict, number: int | None) -> str:
    if number is None:
        return "когось поза списком групи"
    s = record["students"][number - 1]
    return shown(student_label(s["name"], s["id"]), 100)


def _prefixes(entry: Entry) -> list[str]:
    """The folders an entry lies in, as the report names them, the nearest first."""
    return [shown("/".join(entry.parts[:k]), 200) for k in range(len(entry.parts) - 1, 0, -1)]


def _decision(entry: Entry, decided: dict[str, int | None]) -> tuple[bool, int | None]:
    """The teacher's decision for a file: its own, else its nearest folder's (``--owner "FOLDER=ID"``)."""
    for where in [entry.source, *_prefixes(entry)]:
        if where in decided:
            return True, decided[where]
    return False, None


def _proven(sub: Submission, owner: PathOwner | None, decision, record: dict, problems: Problems) -> bool:
    """Whether ``sub`` may be graded for the student its metadata name, its proof set; a conflict is reported."""
    is_decided, number = decision
    if is_decided:
        if number is None:
            problems.add(sub.source, "за Вашим рішенням (--owner …=-) не оцінено ні для кого")
            return False
        if number != sub.number:
            problems.add(
                sub.source,
                f"за метаданими це блокнот {_who(record, sub.number)}, а рішення --owner називає "
                f"{_who(record, number)}: блокнот оцінюється лише для того, для кого його видано (або «=-») — "
                "не оцінено",
            )
            return False
        sub.proof, sub.how = 2, "за Вашим рішенням --owner"
        return True
    if owner is None:
        return True
    if owner.number != sub.number:
        ident = record["students"][sub.number - 1]
        problems.add(
            sub.source,
            f"конфлікт: за метаданими це блокнот {_who(record, sub.number)}, а {owner.how} належить "
            f"{_who(record, owner.number)} — не оцінено ні для кого, доки Ви не вирішите: --owner "
            f'"{sub.source}={shown(ident["id"] or ident["name"], 60)}" (оцінити для власника за метаданими) або '
            f'--owner "{sub.source}=-"',
        )
        return False
    sub.proof, sub.how = 1, owner.how
    return True


def grade_submissions(submissions, assignment, answers=(), owners=(), *, teams: bool = False) -> Gradebook:
    """Grade a folder or a zip of submissions against an assignment.

    Parameters
    ----------
    submissions : str or Path
        A folder, or a zip archive of one (Moodle's «Download all submissions», read in memory:
        :mod:`gyrolab.teach.grading.archive`): every ``*.ipynb`` in it is read as a personal notebook.  A ``*.csv``
        there is reported and not read (a form among the students' files could grade anyone): the teacher's forms
        come as ``answers``.  Moodle's own files (an online text) are left out quietly.
    assignment : dict, str or Path
        The assignment record (a dict), its file, or the ``assign`` output folder holding it.
    answers : iterable of str or Path
        The teacher's answer forms (CSV), read after the notebooks; an answer in a form replaces the same answer
        of a notebook, and each such replacement is reported.
    owners : iterable of str, or dict
        The teacher's decisions of whose a file is, ``"FILE=ID"`` (``FILE`` as the report names it; the student's
        ID, name or list number) or ``"FILE=-"`` (graded for nobody); ``FILE`` may be a folder, for every file in
        it (a Moodle folder whose name is not the list's); see the module docstring.
    teams : bool
        Moodle's team submissions («Подання в групах»): each Moodle folder is a team's, ``<team>_<group id>_…``,
        and holds its members' notebooks, so a Moodle folder names nobody — each notebook is graded for the student
        its metadata name, as in a flat folder (two notebooks of one student from two folders are not resolved
        automatically), and no feedback goes back to Moodle (its team folders are not the members' own).

    Returns
    -------
    Gradebook
        Every student of the assignment, in list order, and every problem met.

    Raises
    ------
    gyrolab.teach.formats.practical.SubmissionError
        If the assignment record is missing or malformed (a submission never raises).
    ValueError
        If the record names a task the course does not have, or a variant its task does not have; if a decision
        names no student of the list or no submitted file; if the archive cannot be read
        (:class:`~gyrolab.teach.grading.archive.ArchiveError`).
    NotADirectoryError
        If ``submissions`` is neither a folder nor a zip archive.
    FileNotFoundError
        If an answer form given in ``answers`` does not exist.
    """
    record = check_assignment(assignment) if isinstance(assignment, dict) else read_assignment(assignment)
    tasks = record_tasks(record)
    decided = _decisions(owners, record)
    extra = [Path(p) for p in answers]
    for p in extra:
        if not p.is_file():
            raise FileNotFoundError(f"немає форми відповідей (CSV) {shown(p, 200)}")
    key, problems = AnswerKey(tasks=tasks), Problems()
    entries = _entries(submissions, problems)
    unknown = sorted(set(decided) - {where for e in entries for where in [e.source, *_prefixes(e)]})
    if unknown:
        raise ValueError(
            f"рішення --owner називає файл «{shown(unknown[0], 200)}», а серед зданих немає ні такого файлу, ні "
            "такої теки (назвіть їх так, як їх названо у звіті)"
        )
    path_owners = PathOwners(record)
    subs: dict[tuple[int, int], list[Submission]] = {}
    forms: list[tuple[Path, str]] = []
    participants: dict[int, tuple[str, str]] = {}
    strangers: set[str] = set()
    notebooks = answered = held = 0
    extra_files = {p.resolve() for p in extra}
    for entry in entries:
        owner = path_owners.of(entry.parts)
        if teams and owner is not None and owner.participant is not None:
            owner = None  # a team's folder: it says nothing of which member a notebook is
        decision = _decision(entry, decided)
        if owner is not None and owner.participant is not None:
            number = decision[1] if decision[0] else owner.number
            if number is not None:
                participants.setdefault(number, owner.participant)
            elif not decision[0] and owner.how not in strangers and not _moodle_own(entry):
                strangers.add(owner.how)
                problems.add(
                    owner.where,
                    f"{owner.how} не називає жодного студента зі списку групи (ПІБ у Moodle і в списку різні?): "
                    "її блокноти не оцінено ні для кого; якщо це тека студента зі списку, вкажіть "
                    f'--owner "{owner.where}=ID"; якщо подання в Moodle командні (теки названо за командами), '
                    "додайте --teams",
                )
        if _moodle_own(entry):
            continue  # Moodle's online text, a comment: no submission of ours, and nothing to report
        if entry.suffix == ".ipynb":
            sub = read_notebook(entry, record, problems)
            if sub is not None:
                notebooks += 1
                if _proven(sub, owner, decision, record, problems):
                    answered += bool(sub.answers)
                    subs.setdefault((sub.number, sub.chapter), []).append(sub)
                else:
                    held += 1
        elif entry.suffix == ".csv" and entry.path is not None and entry.path.resolve() in extra_files:
            continue  # an answer form the teacher named: read below
        elif entry.suffix == ".csv":  # a form a student dropped among the notebooks could grade anyone: never read
            problems.add(
                entry.source,
                "форму відповідей (.csv) серед зданих блокнотів не прочитано: форму викладача "
                "передайте окремо (--answers) — пропущено",
            )
        elif entry.suffix == ".zip":
            problems.add(
                entry.source,
                "архів серед зданих не розпаковується: назвіть сам архів як ЗДАНІ (python -m gyrolab grade "
                "АРХІВ.zip …) — пропущено",
            )
        else:
            problems.add(entry.source, "не блокнот (.ipynb) — пропущено")
    forms += [(p, shown(p, 200)) for p in extra]
    typed: dict[int, dict[tuple[str, str], tuple[str, str, str, int | None]]] = {}
    sources: dict[int, list[str]] = {}
    for (number, _), group in sorted(subs.items()):
        best = group[0] if len(group) == 1 else choose(group, key, record, problems)
        if best is None:
            continue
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
            mine[task, name_key(name)] = (name, text, where, None)
        for number in dict.fromkeys(r[0] for r in rows):
            sources.setdefault(number, []).append(source)
    students = []
    for s in record["students"]:
        mine = typed.get(s["number"], {})
        hints = record.get("hints", True)
        tasks = tuple(_task_grade(t, s["variants"][t], mine, key, problems, hints) for t in record["tasks"])
        students.append(StudentGrade(s["number"], s["id"], s["name"], tasks, tuple(sources.get(s["number"], ()))))
    return Gradebook(
        record["id"],
        tuple(record["tasks"]),
        tuple(students),
        problems.done(),
        notebooks=notebooks,
        answered=answered,
        held=held,
        group=record.get("group", ""),
        participants=tuple((n, *p) for n, p in sorted(participants.items())),
        mode=record.get("mode", "practice"),
        hints=record.get("hints", True),
        teams=teams,
    )
