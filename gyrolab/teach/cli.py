"""The command line: ``python -m gyrolab list | solve | formula | assign | student-edition | grade | cache``.

* ``list`` — every task with its variants;
* ``solve TASK [--variant V]`` — the worked solution of one variant as text (symbolic
  results element by element);
* ``formula NUMBER [--section S]`` or ``formula --list`` — one numbered equation of the practicum
  (``4.9``) or formula-sheet entry (``СЗГ``): the relation, its unit, domain and condition, where the
  book has it and which tasks use it; or the whole index (:mod:`gyrolab.course.formulas`);
* ``assign GROUP.csv --tasks 1.1,2.12 --seed 7 --out DIR [--overwrite]`` — variants for
  a group (:mod:`gyrolab.teach.assign`): the students' sheets in ``DIR/для_студентів`` and the
  answer key in ``DIR/для_викладача`` (:mod:`gyrolab.teach.assignment_folder`);
* ``student-edition --out DIR [--overwrite]`` — the chapter notebooks without worked
  solutions, with self-checks (:mod:`gyrolab.teach.student_edition`);
* ``grade SUBMISSIONS --assignment DIR --out DIR [--answers FORM.csv] [--overwrite]`` — the submitted personal
  notebooks (and answer forms) judged against the assignment (:mod:`gyrolab.teach.grade`): ``gradebook.csv``,
  ``gradebook.html`` and a feedback file per student in ``DIR`` (:mod:`gyrolab.teach.gradebook`); every file that
  could not be graded, and why, is a line of the report (status 0 all the same);
* ``cache [--clear]`` — where the derivation cache is and what it holds, or empty it
  (:mod:`gyrolab.core.cache`).

Exit status: 0 on success, 2 for a usage error (argparse's convention), 1 for a data
error (unknown task or variant, malformed group list, existing output folder…), with a
one-line message on stderr and no traceback.  :func:`main` returns the status instead of
exiting, so that it can be called in-process.  A reader that goes away early (``... | head``) stops the output
quietly, with status 1.  An output whose encoding cannot show Ukrainian (``PYTHONIOENCODING=ascii``, a Latin-1
terminal) gets what it cannot show as ``\\u`` escapes rather than an error half-way.

Examples
--------
>>> main(["solve", "1.3"])  # doctest: +ELLIPSIS
Задача 1.3 — суцільна куля
Дано:
...
0
>>> main(["solve", "9.9"])
1
"""
from __future__ import annotations

import argparse
import io
import os
import sys
import textwrap

import sympy as sp

from gyrolab.core import cache
from gyrolab.core.formula import NOTES
from gyrolab.core.notation.units import unit_text
from gyrolab.course import formulas as index
from gyrolab.course.registry import all_tasks, get_task
from gyrolab.core.notation.tex import plain_text
from gyrolab.present.views import SolutionView
from gyrolab.teach.answers import solution_answers

__all__ = ["main", "build_parser"]

PROG = "python -m gyrolab"


def _task_list(text: str) -> list[str]:
    """``"1.1,2.12, 2.8"`` → ``["1.1", "2.12", "2.8"]``; an empty item is a usage error."""
    items = [item.strip() for item in text.split(",")]
    if not text.strip() or any(not item for item in items):
        raise argparse.ArgumentTypeError(f"expected task numbers separated by commas, e.g. 1.1,2.12,2.8; got {text!r:.80}")
    return items


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="gyrolab: tasks of the KPI practicum on gyroscopic sensing elements — "
        "worked solutions, and variants with answer keys for a group of students.",
        epilog=f"Run '{PROG} COMMAND --help' for the options of a command.",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    commands.add_parser("list", help="list the tasks and their variants", description="List every task with its variants.")

    solve = commands.add_parser(
        "solve", help="print the worked solution of one variant",
        description="Print the worked solution of one variant of a task: given data, steps, results, "
        "and the book's printed answers beside ours.",
    )
    solve.add_argument("task", metavar="TASK", help="task number, e.g. 2.12")
    solve.add_argument("--variant", "-v", metavar="V", help="variant id or label (see 'list'); optional for a task with one variant")

    formula = commands.add_parser(
        "formula", help="look up a numbered formula of the practicum or an entry of the formula sheet",
        description="Print one numbered equation of the practicum (e.g. 4.9) or one entry of the formula sheet (by its key, "
        "e.g. СЗГ): the relation, its unit, domain and condition, where the book has it and which tasks use it; "
        "or, with --list, the whole index.",
        epilog="The practicum prints (1.4), (2.19) and (2.20) in two sections each: both are shown unless --section picks one.",
    )
    which = formula.add_mutually_exclusive_group(required=True)
    which.add_argument("number", nargs="?", metavar="NUMBER", help="equation number as printed (4.9) or formula-sheet key (СЗГ)")
    which.add_argument("--list", action="store_true", help="list every numbered equation, sheet entry and unnumbered formula")
    formula.add_argument("--section", metavar="S", help="the section, for a number the book prints twice (e.g. 2.3.1)")

    assign = commands.add_parser(
        "assign", help="assign variants to a group; write sheets and the answer key",
        description="Give each student of a group list one variant of each task (balanced, neighbours differ, "
        "reproducible with the seed) and write two folders into DIR: DIR/для_студентів, a sheet per student "
        "(HTML and Markdown, no answers) and all sheets in one printable sheets.html, to hand out; and "
        "DIR/для_викладача, the answer key (key.csv, key.html) and the variant table (variants.csv), to keep.",
        epilog="GROUP is a CSV file with a header line naming a name column (name, ПІБ, ім’я, студент) "
        "and/or an ID column (id, номер, №), separated by commas, semicolons or tabs; one student per line. "
        "DIR may not be, hold or lie inside a folder of the project (book/, gyrolab/, tests/...). Everything is "
        "written aside and moved in at the end: on an error DIR stays as it was.",
    )
    assign.add_argument("group", metavar="GROUP", help="the group list (CSV)")
    assign.add_argument("--tasks", "-t", required=True, type=_task_list, metavar="T1,T2,...", help="task numbers, comma-separated")
    assign.add_argument("--seed", "-s", required=True, type=int, help="integer seed: the same seed gives the same variants")
    assign.add_argument("--out", "-o", required=True, metavar="DIR",
                        help="output folder for для_студентів/ and для_викладача/ (must not exist unless --overwrite)")
    assign.add_argument("--overwrite", action="store_true",
                        help="replace what an earlier 'assign' wrote into DIR (the files its manifest lists, if unchanged); "
                        "your own files in DIR are kept")

    student = commands.add_parser(
        "student-edition", help="write the chapter notebooks without worked solutions, with self-checks",
        description="Write the student edition of the chapter notebooks: the cells tagged 'solution' removed, a "
        "self-check widget in their place, no outputs; refused if any answer would still show. DIR may not be, hold "
        "or lie inside a folder of the project (book/ holds the teacher's notebooks).",
    )
    student.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder (must not exist unless --overwrite)")
    student.add_argument("--overwrite", action="store_true",
                         help="replace the notebooks an earlier 'student-edition' wrote into DIR (if unchanged); "
                         "your own files in DIR are kept")

    grade = commands.add_parser(
        "grade", help="grade the submitted notebooks; write the gradebook and feedback",
        description="Grade the personal notebooks the students submitted (and answer forms): each notebook is matched "
        "to its student by its metadata, never by its file name, and every answer its self-checks recorded is judged "
        "afresh against that student's variant. Writes into DIR: gradebook.csv (a row per student, a column per task, "
        "the total; semicolons, UTF-8 with BOM, for a spreadsheet and Moodle's grade import), gradebook.html (the table "
        "and the problems) and feedback/, a file per student that says what was right and what to revisit, without "
        "the correct values. Notebooks are read as data: nothing in them is run.",
        epilog="SUBMISSIONS is a folder: every *.ipynb under it is a notebook, every *.csv an answer form (columns "
        "id and/or name, task, quantity, answer, optional variant; commas or semicolons). A file that cannot be "
        "graded (unreadable, not a notebook, another assignment, an unknown student, a duplicate...) is reported on "
        "stdout and in gradebook.html, and the rest is graded: the status is 0. DIR may not be or lie inside "
        "SUBMISSIONS or a folder of the project.",
    )
    grade.add_argument("submissions", metavar="SUBMISSIONS", help="the folder of submitted notebooks")
    grade.add_argument("--assignment", "-a", required=True, metavar="DIR",
                       help="the output folder of 'assign' (or its для_викладача/assignment.json)")
    grade.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder (must not exist unless --overwrite)")
    grade.add_argument("--answers", action="append", default=[], metavar="FORM.csv",
                       help="an answer form (CSV) kept outside SUBMISSIONS; may be given more than once")
    grade.add_argument("--overwrite", action="store_true",
                       help="replace what an earlier 'grade' wrote into DIR (if unchanged); your own files in DIR are kept")

    cache_command = commands.add_parser(
        "cache", help="show or clear the derivation cache",
        description="Show where the derivation cache is (GYROLAB_CACHE_DIR, GYROLAB_CACHE=off) and what it holds; "
        "--clear removes every stored derivation.",
    )
    cache_command.add_argument("--clear", action="store_true", help="remove every stored derivation")
    return parser


def _list(args, out) -> None:
    for task in all_tasks():
        n = len(task.variants)
        print(f"{task.id:<5} {task.title_uk} ({n} {_variants_word(n)})", file=out)
        names = [_variant_name(task, v) for v in task.variants]
        print(textwrap.fill("; ".join(names), width=100, initial_indent="      ", subsequent_indent="      "), file=out)


def _variants_word(n: int) -> str:
    """«варіант» agreeing with the number ``n``, as Ukrainian counts: 1 варіант, 3 варіанти, 9 (11, 12) варіантів.

    >>> [f"{n} {_variants_word(n)}" for n in (1, 3, 9, 11, 21, 24)]
    ['1 варіант', '3 варіанти', '9 варіантів', '11 варіантів', '21 варіант', '24 варіанти']
    """
    if n % 10 == 1 and n % 100 != 11:
        return "варіант"
    if 2 <= n % 10 <= 4 and not 12 <= n % 100 <= 14:
        return "варіанти"
    return "варіантів"


def _variant_name(task, variant: str) -> str:
    label = task.variant_labels.get(variant, variant)
    return label if label == variant or label.startswith(f"{variant}:") else f"{variant} ({label})"


def _solve(args, out) -> None:
    task = get_task(args.task)
    if args.variant is None:
        if len(task.variants) != 1:
            raise ValueError(f"task {task.id} has {len(task.variants)} variants; choose one with --variant: {', '.join(task.variants)}")
        variant = task.variants[0]
    else:
        variant = args.variant
    solution = task.solve(variant)
    print(repr(SolutionView(task, solution)), file=out)
    symbolic = [a for a in solution_answers(task, solution) if a.kind == "expression"]
    if symbolic:
        print("Символьні результати:", file=out)
        for a in symbolic:
            print(f"  {a.caption} = {a.ours_text}", file=out)


def _tasks_text(item) -> str:
    used = index.tasks_using(item)
    return ", ".join(used) if used else "жодна (у покрокових розв’язках не застосовано)"


def _where(f) -> str:
    """Where the book has a formula: ``"(4.2), §4.1.1, точна форма…"``; ``""`` for gyrolab's own helper."""
    return ", ".join(part for part in (
        f"({f.number})" if f.number else "", f"§{f.section}" if f.section else "", f"задача {f.task}" if f.task else "",
        NOTES[f.note][0] if f.note else "",
    ) if part)


def _formula_lines(f) -> list[str]:
    return [
        f"  {f.symbol} = {sp.sstr(f.expr)}",
        f"    що це: {plain_text(f.description_uk) or 'не описано'}",
        f"    одиниця: {unit_text(f.unit) or 'безрозмірна'}",
        f"    область: {index.domain_uk(f) or 'без обмежень'}",
        f"    умова: {plain_text(f.condition_uk) or 'не вказано'}",
        f"    у практикумі: {_where(f) or 'не наведено (допоміжна формула gyrolab)'}",
        f"    задачі: {_tasks_text(f)}",
    ]


def _entry_lines(entry) -> list[str]:
    title = f"«{entry.key}»" if entry.key else f"({entry.number})"
    lines = [f"{title} — {entry.description_uk}", f"  джерело: {entry.where_uk}"]
    for f in entry.formulas:
        lines += _formula_lines(f)
    if entry.implemented_by:
        lines.append(f"  реалізація й перевірка: {', '.join(entry.implemented_by)}")
    if not entry.formulas and not entry.implemented_by:
        lines.append("  реалізація: немає")
    if entry.note_uk:
        lines.append(f"  примітка: {entry.note_uk}")
    lines.append(f"  задачі: {_tasks_text(entry)}")
    return lines


def _formula(args, out) -> None:
    if args.list:
        _formula_list(out)
        return
    found = (index.formula(args.number, section=args.section),) if args.section is not None else index.entries(args.number)
    if len(found) > 1:
        times = "двічі" if len(found) == 2 else f"{len(found)} рази"
        print(f"Номер ({found[0].number}) у практикумі надруковано {times}: §{', §'.join(e.section for e in found)}.", file=out)
    for k, entry in enumerate(found):
        if k:
            print(file=out)
        print("\n".join(_entry_lines(entry)), file=out)


def _formula_list(out) -> None:
    practicum = [e for e in index.all_entries() if not e.key]
    sheet = [e for e in index.all_entries() if e.key]
    print(f"Практикум: пронумеровані рівняння (записів: {len(practicum)}, різних номерів: {len({e.number for e in practicum})})", file=out)
    for e in practicum:
        symbols = (f.symbol + (f" ({f.note})" if f.note else "") for f in e.formulas)
        what = f"формули: {', '.join(symbols)}" if e.formulas else (
            f"реалізація: {', '.join(e.implemented_by)}" if e.implemented_by else "реалізації немає")
        again = f"; номер також у §{', §'.join(e.reused_in)}" if e.reused_in else ""
        print(f"({e.number}) §{e.section} — {e.description_uk}; {what}{again}; задачі: {', '.join(index.tasks_using(e)) or '—'}", file=out)
    print(f"Опорний конспект: без номерів, за ключами ({len(sheet)})", file=out)
    for e in sheet:
        print(f"«{e.key}» — {e.description_uk}; реалізація: {', '.join(e.implemented_by)}", file=out)
    loose = index.unnumbered_formulas()
    print(f"Формули без номера рівняння ({len(loose)})", file=out)
    for f in loose:
        what = plain_text(f.description_uk) or "не описано"
        print(f"{f.symbol} = {sp.sstr(f.expr)} [{unit_text(f.unit) or 'безрозмірна'}] — {what} ({_where(f) or 'допоміжна формула gyrolab'}); "
              f"задачі: {', '.join(index.tasks_using(f)) or '—'}", file=out)


#: From this many students on, ``assign`` reports its progress on stderr (a line per quarter of the sheets).
_PROGRESS_FROM = 1000


def _progress_line(done: int, total: int) -> None:
    if done * 4 // total != (done - 1) * 4 // total:
        then = "; writing the answer key" if done == total else ""
        print(f"{PROG}: assign: {done} of {total} sheets written{then}…", file=sys.stderr, flush=True)


def _assign(args, out) -> None:
    from gyrolab.teach.assign import assign_variants  # deferred: `list` and `solve` need none of it
    from gyrolab.teach.assignment_folder import STUDENTS_FOLDER, TEACHER_FOLDER, write_assignment  # deferred: as above
    from gyrolab.teach.group import read_group  # deferred: as above

    students = read_group(args.group)
    assignment = assign_variants(students, args.tasks, args.seed)
    progress = _progress_line if len(students) >= _PROGRESS_FROM else None
    write_assignment(assignment, args.out, overwrite=args.overwrite, progress=progress)
    print(
        f"wrote {len(students)} sheets and the personal notebooks to {os.path.join(args.out, STUDENTS_FOLDER)} (to hand out) "
        f"and the answer key and the assignment record to {os.path.join(args.out, TEACHER_FOLDER)} (keep it; grade reads it) "
        f"(tasks {', '.join(t.id for t in assignment.tasks)}; seed {args.seed})",
        file=out,
    )


def _student_edition(args, out) -> None:
    from gyrolab.teach.student_edition import write_student_edition  # deferred: nbformat alone takes ~1 s to import

    written = write_student_edition(args.out, overwrite=args.overwrite)
    print(f"wrote {len(written)} student notebooks to {args.out}: {', '.join(p.name for p in written)}", file=out)


def _grade(args, out) -> None:
    from gyrolab.teach.grade import grade_submissions  # deferred: `list` and `solve` need none of it
    from gyrolab.teach.gradebook import gradebook_folder, write_files  # deferred: as above

    with gradebook_folder(args.out, args.submissions, overwrite=args.overwrite) as folder:  # refused before grading
        book = grade_submissions(args.submissions, args.assignment, args.answers)
        write_files(folder, book)
    submitted = sum(s.submitted for s in book.students)
    print(f"graded {len(book.students)} students of assignment {book.assignment} ({submitted} with answers): wrote "
          f"gradebook.csv, gradebook.html and {len(book.students)} feedback files to {_shown_path(args.out)}", file=out)
    if book.problems:
        print(f"{len(book.problems)} problem(s) reported (also in gradebook.html):", file=out)
        for p in book.problems:
            print(f"  {p.line()}", file=out)


def _cache(args, out) -> None:
    if args.clear:
        print(f"removed {cache.clear()} stored derivations from {_shown_path(cache.cache_dir())}", file=out)
        return
    info = cache.summary()
    if not info["on"]:
        print("derivation cache: off (GYROLAB_CACHE=off); every derivation is computed afresh", file=out)
        return
    print(f"derivation cache: {_shown_path(info['root'])} (this code: namespace {info['current']})", file=out)
    if not info["namespaces"]:
        print("  empty", file=out)
    for name, (count, size) in info["namespaces"].items():
        mark = "  ← this code" if name == info["current"] else ""
        print(f"  {name}: {count} entries, {size / 1024:.0f} KiB{mark}", file=out)


_COMMANDS = {"list": _list, "solve": _solve, "formula": _formula, "assign": _assign, "student-edition": _student_edition, "grade": _grade,
             "cache": _cache}


def main(argv=None) -> int:
    """Run the command line with ``argv`` (``sys.argv[1:]`` by default); returns the exit status."""
    _escape_what_it_cannot_show(sys.stdout)  # before argparse, whose --help may print Ukrainian
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2): argparse has printed the message
        return int(exc.code or 0)
    try:
        _COMMANDS[args.command](args, sys.stdout)
        sys.stdout.flush()  # here, not at exit: a reader gone before the end is a broken pipe caught below
    except BrokenPipeError:  # the reader went away (`... | head`): stop quietly, as Unix tools do
        _discard_stdout()
        return 1
    except (ValueError, OSError) as exc:
        print(f"{PROG}: error: {_one_line(exc)}", file=sys.stderr)
        try:  # an output that failed (a full disk) would fail again at exit, with a second message
            sys.stdout.flush()
        except (OSError, ValueError):
            _discard_stdout()
        return 1
    return 0


def _escape_what_it_cannot_show(stream) -> None:
    """Let ``stream`` write what its encoding cannot show (Ukrainian in ASCII, an undecodable byte of a path) as
    ``\\u`` escapes, instead of failing half-way through the output."""
    if isinstance(stream, io.TextIOWrapper) and stream.errors == "strict":
        try:
            stream.reconfigure(errors="backslashreplace")
        except (ValueError, OSError):  # closed, or a stream that cannot change: leave it
            pass


def _discard_stdout() -> None:
    """After a broken pipe or a failed write: what is still buffered for stdout goes to the null device, so that the
    exit does not fail on it."""
    try:
        fd = sys.stdout.fileno()
    except (OSError, ValueError):  # not a file (a notebook's or a test's stream): nothing is flushed at exit
        return
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, fd)
    os.close(null)


def _shown_path(path, limit: int | None = None) -> str:
    """A path as one line shows it: as it is, or quoted when it holds a line break, a tab or an undecodable byte;
    with ``limit``, at most that many characters (its start and its end)."""
    text = os.fsdecode(path) if isinstance(path, (str, bytes, os.PathLike)) else str(path)
    if not text.isprintable():
        text = repr(text)
    if limit is None or len(text) <= limit:
        return text
    return f"{text[:limit // 2]}…{text[-(limit // 2 - 1):]}"


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.strerror and exc.filename:
        return f"{_shown_path(exc.filename, limit=200)}: {exc.strerror}"
    return " ".join(str(exc).split())
