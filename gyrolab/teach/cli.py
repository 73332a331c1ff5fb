"""The command line: ``python -m gyrolab list | solve | assign | student-edition | cache``.

* ``list`` — every task with its variants;
* ``solve TASK [--variant V]`` — the worked solution of one variant as text (symbolic
  results element by element);
* ``assign GROUP.csv --tasks 1.1,2.12 --seed 7 --out DIR [--overwrite]`` — variants for
  a group, the students' sheets and the answer key (:mod:`gyrolab.teach.assign`);
* ``student-edition --out DIR [--overwrite]`` — the chapter notebooks without worked
  solutions, with self-checks (:mod:`gyrolab.teach.student_edition`);
* ``cache [--clear]`` — where the derivation cache is and what it holds, or empty it
  (:mod:`gyrolab.core.cache`).

Exit status: 0 on success, 2 for a usage error (argparse's convention), 1 for a data
error (unknown task or variant, malformed group list, existing output folder…), with a
one-line message on stderr and no traceback.  :func:`main` returns the status instead of
exiting, so that it can be called in-process.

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
import os
import sys
import textwrap

from gyrolab.core import cache
from gyrolab.course.registry import all_tasks, get_task
from gyrolab.present.views import SolutionView
from gyrolab.teach.answers import symbolic_answers

__all__ = ["main", "build_parser"]

PROG = "python -m gyrolab"


def _task_list(text: str) -> list[str]:
    """``"1.1,2.12, 2.8"`` → ``["1.1", "2.12", "2.8"]``; an empty item is a usage error."""
    items = [item.strip() for item in text.split(",")]
    if not text.strip() or any(not item for item in items):
        raise argparse.ArgumentTypeError(f"expected task numbers separated by commas, e.g. 1.1,2.12,2.8; got {text!r}")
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

    assign = commands.add_parser(
        "assign", help="assign variants to a group; write sheets and the answer key",
        description="Give each student of a group list one variant of each task (balanced, neighbours differ, "
        "reproducible with the seed) and write a sheet per student (HTML and Markdown) and the teacher's "
        "answer key (CSV and HTML) into a new folder.",
        epilog="GROUP is a CSV file with a header line naming a name column (name, ПІБ, ім'я, студент) "
        "and/or an ID column (id, номер, №), separated by commas, semicolons or tabs; one student per line.",
    )
    assign.add_argument("group", metavar="GROUP", help="the group list (CSV)")
    assign.add_argument("--tasks", "-t", required=True, type=_task_list, metavar="T1,T2,...", help="task numbers, comma-separated")
    assign.add_argument("--seed", "-s", required=True, type=int, help="integer seed: the same seed gives the same variants")
    assign.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder (must not exist unless --overwrite)")
    assign.add_argument("--overwrite", action="store_true", help="replace the sheets and key of an existing output folder")

    student = commands.add_parser(
        "student-edition", help="write the chapter notebooks without worked solutions, with self-checks",
        description="Write the student edition of the chapter notebooks: the cells tagged 'solution' removed, a "
        "self-check widget in their place, no outputs; refused if any answer would still show.",
    )
    student.add_argument("--out", "-o", required=True, metavar="DIR", help="output folder (must not exist unless --overwrite)")
    student.add_argument("--overwrite", action="store_true", help="replace the notebooks of an existing output folder")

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
        print(f"{task.id:<5} {task.title_uk} ({n} variant{'s' if n != 1 else ''})", file=out)
        names = [_variant_name(task, v) for v in task.variants]
        print(textwrap.fill("; ".join(names), width=100, initial_indent="      ", subsequent_indent="      "), file=out)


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
    symbolic = symbolic_answers(solution)
    if symbolic:
        print("Символьні результати:", file=out)
        for name, expr in symbolic.items():
            print(f"  {name} = {expr}", file=out)


def _assign(args, out) -> None:
    from gyrolab.teach.assign import assign_variants, read_group, write_assignment  # deferred: `list` and `solve` need none of it

    students = read_group(args.group)
    assignment = assign_variants(students, args.tasks, args.seed)
    write_assignment(assignment, args.out, overwrite=args.overwrite)
    print(
        f"wrote {len(students)} sheets and the answer key to {args.out} "
        f"(tasks {', '.join(t.id for t in assignment.tasks)}; seed {args.seed})",
        file=out,
    )


def _student_edition(args, out) -> None:
    from gyrolab.teach.student_edition import write_student_edition  # deferred: nbformat alone takes ~1 s to import

    written = write_student_edition(args.out, overwrite=args.overwrite)
    print(f"wrote {len(written)} student notebooks to {args.out}: {', '.join(p.name for p in written)}", file=out)


def _cache(args, out) -> None:
    if args.clear:
        print(f"removed {cache.clear()} stored derivations from {cache.cache_dir()}", file=out)
        return
    info = cache.summary()
    if not info["on"]:
        print("derivation cache: off (GYROLAB_CACHE=off); every derivation is computed afresh", file=out)
        return
    print(f"derivation cache: {info['root']} (this code: namespace {info['current']})", file=out)
    if not info["namespaces"]:
        print("  empty", file=out)
    for name, (count, size) in info["namespaces"].items():
        mark = "  ← this code" if name == info["current"] else ""
        print(f"  {name}: {count} entries, {size / 1024:.0f} KiB{mark}", file=out)


_COMMANDS = {"list": _list, "solve": _solve, "assign": _assign, "student-edition": _student_edition, "cache": _cache}


def main(argv=None) -> int:
    """Run the command line with ``argv`` (``sys.argv[1:]`` by default); returns the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2): argparse has printed the message
        return int(exc.code or 0)
    try:
        _COMMANDS[args.command](args, sys.stdout)
    except BrokenPipeError:  # the reader went away (`... | head`): stop quietly, as Unix tools do
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except (ValueError, OSError) as exc:
        print(f"{PROG}: error: {_one_line(exc)}", file=sys.stderr)
        return 1
    return 0


def _one_line(exc: BaseException) -> str:
    if isinstance(exc, OSError) and exc.strerror and exc.filename:
        return f"{exc.filename}: {exc.strerror}"
    return " ".join(str(exc).split())
