"""What ``assign`` writes: one folder, split into what goes to the students and what stays with the teacher.

``OUT/`` (through :func:`gyrolab.core.folders.output_folder`: refused inside the project's
folders, written into a staging folder, swapped in at the end, a manifest of its files):

* ``OUT/для_студентів/`` (:data:`STUDENTS_FOLDER`) — to hand out, no answers in it:
  ``NN_<student>.md`` and ``.html``, a sheet per student (:mod:`gyrolab.teach.handout.sheets`),
  ``sheets.html``, all the sheets in one file, one per printed page, and ``NN_<student>/``, the
  student's personal notebooks, ``chapterN.ipynb`` for each chapter holding one of their tasks
  (:mod:`gyrolab.teach.handout.personal`);
* ``OUT/для_викладача/`` (:data:`TEACHER_FOLDER`) — the teacher's, never to be sent:
  ``key.csv`` and ``key.html``, the answer key, ``variants.csv`` and ``variants.xlsx``, the variant table
  (:mod:`gyrolab.teach.handout.key`), and ``assignment.json``, the record of the assignment that
  ``grade`` reads back (:meth:`gyrolab.teach.handout.assign.Assignment.record`, the format of
  :mod:`gyrolab.teach.formats.practical`).

A student's notebook is one of the files ``assign`` wrote: ``--overwrite`` replaces it only if it is
unchanged; one a student has edited (in this folder) makes the run refuse and change nothing
(:mod:`gyrolab.core.folders`).  The students work on their own copies.

The CSV files follow :mod:`gyrolab.teach.formats.spreadsheet` (UTF-8 with a byte-order mark, semicolons, CR LF, no
formula runs, a task as «задача 2.12»); ``variants.xlsx`` is the variant table as a workbook whose text cells stay
text (an ID ``0123``). File and folder names carry the student's name and ID (``07_Коваль_Анна_221041``). Everything
is written in one pass over the group and each (task, variant) solved once, so the time is linear in the group's
size and the memory does not grow with it.

Examples
--------
>>> import tempfile, pathlib
>>> from gyrolab.teach.handout.assign import assign_variants
>>> from gyrolab.teach.formats.group import parse_group
>>> out = pathlib.Path(tempfile.mkdtemp()) / "ЛА-31"
>>> a = assign_variants(parse_group("name\\nКоваль Анна\\nМельник Петро\\n"), ["1.3"], seed=1)
>>> for p in sorted(write_assignment(a, out)):
...     print(p.relative_to(out))
для_викладача/assignment.json
для_викладача/key.csv
для_викладача/key.html
для_викладача/variants.csv
для_викладача/variants.xlsx
для_студентів/01_Коваль_Анна/chapter1.ipynb
для_студентів/01_Коваль_Анна.html
для_студентів/01_Коваль_Анна.md
для_студентів/02_Мельник_Петро/chapter1.ipynb
для_студентів/02_Мельник_Петро.html
для_студентів/02_Мельник_Петро.md
для_студентів/sheets.html
"""

from __future__ import annotations

import gc
import json
from contextlib import contextmanager
from pathlib import Path
from typing import Callable

from gyrolab.core.folders import output_folder
from gyrolab.teach.formats.documents import html_page_halves
from gyrolab.teach.formats.practical import ASSIGNMENT_FILE
from gyrolab.teach.formats.spreadsheet import ENCODING
from gyrolab.teach.handout.assign import Assignment
from gyrolab.teach.handout.key import key_csv, key_html, variants_csv, variants_xlsx
from gyrolab.teach.handout.personal import PersonalNotebooks, notebook_name
from gyrolab.teach.handout.sheets import Sheets
from gyrolab.teach.typed.key import AnswerKey

__all__ = ["STUDENTS_FOLDER", "TEACHER_FOLDER", "write_assignment"]

#: What goes to the students: the sheets and the personal notebooks.
STUDENTS_FOLDER = "для_студентів"
#: What stays with the teacher: the answer key, the variant table and the assignment's record.
TEACHER_FOLDER = "для_викладача"


def sheet_file_stem(assignment: Assignment, student: int) -> str:
    """``"07_Коваль_Анна_KV-07"``: the number in the list (as many digits as the group needs) and the student's
    slug (the name and the ID: :meth:`gyrolab.teach.formats.group.Student.slug`).

    The number keeps the names unique (also on a file system that ignores letter case).
    """
    width = max(2, len(str(len(assignment.students))))
    return f"{student + 1:0{width}d}_{assignment.students[student].slug()}"


@contextmanager
def _cyclic_gc_paused():
    """Python's cycle collector off for the block, as it was after.  Writing a group allocates hundreds of thousands
    of strings and dicts, none in a cycle, and each full collection walks every object of the process (the solved
    variants, sympy's caches): ~1 s of 10 for 10 000 students.  What the block frees, reference counting frees."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


def write_assignment(
    assignment: Assignment,
    out,
    overwrite: bool = False,
    progress: Callable[[int, int], None] | None = None,
    book_dir=None,
) -> list[Path]:
    """Write the sheets and the personal notebooks into ``out/для_студентів``, the key and the record into
    ``out/для_викладача``.

    Parameters
    ----------
    assignment : Assignment
    out : str or Path
        A folder that does not exist yet, or (with ``overwrite``) an earlier output of
        ``assign`` or an empty folder.  Not a folder of the project (see
        :func:`gyrolab.core.folders.check_target`).
    overwrite : bool
        Replace the files an earlier run wrote (listed in its manifest, each only if
        unchanged since); every other file in ``out`` is kept.
    progress : callable, optional
        Called as ``progress(done, total)`` after each student's sheets and notebooks (``total``
        is the group's size), for a progress line; the key follows the last sheet.
    book_dir : str or Path, optional
        Where the chapter notebooks the statements come from are (``book/`` of the checkout by
        default; see :mod:`gyrolab.teach.handout.personal`).

    Returns
    -------
    list of Path
        The files written.

    Raises
    ------
    FileExistsError
        If ``out`` exists and ``overwrite`` is false.
    gyrolab.core.folders.OutputRefused
        For a folder of the project, or an existing folder gyrolab did not write.
    NotADirectoryError
        If ``out`` is a file.
    OSError
        If a file cannot be written; ``out`` is then exactly as it was.
    ValueError
        If a personal notebook would show an answer (the leak guard), or the record breaks its
        format (:class:`gyrolab.teach.formats.practical.SubmissionError`): nothing is written.
    """
    record = assignment.record()
    key = AnswerKey(tasks=assignment.tasks, solved=assignment.solved)  # the fresh variants as drawn, not solved again
    sheets = Sheets(assignment, key)
    notebooks = PersonalNotebooks(assignment, record["id"], key, book_dir=book_dir)
    n = len(assignment.students)
    with output_folder(out, overwrite=overwrite, what="assign") as folder, _cyclic_gc_paused():
        # a refused target fails before any work
        notebooks.check_leaks()
        head, tail = html_page_halves("Індивідуальні завдання")
        with folder.open(f"{STUDENTS_FOLDER}/sheets.html") as all_sheets:
            all_sheets.write(head)
            for i in range(n):
                stem = f"{STUDENTS_FOLDER}/{sheet_file_stem(assignment, i)}"
                section = sheets.html_section(i)
                folder.write(f"{stem}.md", sheets.markdown(i))
                folder.write(f"{stem}.html", sheets.html(i, section))
                all_sheets.write(section + "\n")
                for chapter in notebooks.chapters(i):
                    folder.write(f"{stem}/{notebook_name(chapter)}", notebooks.text(i, chapter))
                if progress is not None:
                    progress(i + 1, n)
            all_sheets.write(tail)
        folder.write(f"{TEACHER_FOLDER}/key.csv", key_csv(assignment, key), encoding=ENCODING)
        folder.write(f"{TEACHER_FOLDER}/variants.csv", variants_csv(assignment), encoding=ENCODING)
        folder.write_bytes(f"{TEACHER_FOLDER}/variants.xlsx", variants_xlsx(assignment))
        folder.write(f"{TEACHER_FOLDER}/key.html", key_html(assignment, key))
        folder.write(f"{TEACHER_FOLDER}/{ASSIGNMENT_FILE}", json.dumps(record, ensure_ascii=False, indent=1) + "\n")
    return folder.written
