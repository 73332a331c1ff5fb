"""The student edition: the chapter notebooks without worked solutions, with a self-check in their place.

In the source notebooks (``book/chapter*.ipynb``) every cell that shows a solution — a variant
picker, a worked solution, a comparison with the book's answers, a derivation, an errata list,
prose that quotes a result — carries the tag ``solution``.  :func:`student_notebook` drops those
cells, puts one self-check cell (:func:`gyrolab.teach.selfcheck.self_check`) where each task's solution
cells were, and clears every output, so nothing computed survives.  :func:`leaks` is the guard: it
searches a notebook's sources and outputs for any answer of the chapter's tasks (our values at the
printed precision and to three and four significant digits, with a decimal point or comma, the
book's printed strings, and the worded answers), and ``tests/test_student_edition.py`` runs it on
every student notebook and on a planted answer.

Examples
--------
>>> import nbformat
>>> nb = nbformat.v4.new_notebook(cells=[
...     nbformat.v4.new_markdown_cell("Теорія."),
...     nbformat.v4.new_code_cell('picker("2.12")', metadata={"tags": ["solution"]}),
... ])
>>> [c.source for c in student_notebook(nb).cells]
['Теорія.', 'from gyrolab.teach.selfcheck import self_check', 'self_check("2.12")']
"""
from __future__ import annotations

import math
import pathlib
import re

import nbformat

from gyrolab.core.units import magnitude_in
from gyrolab.course.registry import get_task
from gyrolab.teach.answers import solution_answers
from gyrolab.teach.output import output_folder
from gyrolab.teach.selfcheck import checkable_answers

__all__ = ["SOLUTION_TAG", "student_notebook", "tasks_in", "answer_strings", "leaks", "write_student_edition", "chapter_notebooks"]

SOLUTION_TAG = "solution"
_TASK_CALL = re.compile(r"""(?:(?:get_task|picker|self_check)\(|view\(\s*[\w.]+\s*,)\s*["'](\d+\.\d+)["']""")
_TASK_LOOP = re.compile(r"""for\s+task_id\s+in\s+\(([^)]*)\)""")
_IMPORT = "from gyrolab.teach.selfcheck import self_check"


def tasks_in(source: str) -> list[str]:
    """Task numbers a cell's code refers to, in order (``picker("4.1")``, ``for task_id in ("4.3", "4.4")``).

    >>> tasks_in('for task_id in ("4.3", "4.4"):\\n    display(SolutionView(get_task(task_id), ...))')
    ['4.3', '4.4']
    """
    found = _TASK_CALL.findall(source)
    for group in _TASK_LOOP.findall(source):
        found += re.findall(r"""["'](\d+\.\d+)["']""", group)
    return list(dict.fromkeys(found))


def _is_solution(cell) -> bool:
    return SOLUTION_TAG in cell.get("metadata", {}).get("tags", [])


def _has_checkable_answers(task_id: str) -> bool:
    """Whether the self-check can judge anything of this task (the equations of 3.4–3.5 it cannot)."""
    return bool(checkable_answers(task_id, get_task(task_id).variants[0]))


def student_notebook(nb):
    """A copy of ``nb`` without solution cells, with a self-check per task in their place, and no outputs."""
    out = nbformat.v4.new_notebook(metadata={k: v for k, v in nb.metadata.items() if k != "widgets"})
    checked: set[str] = set()
    imported = False
    for cell in nb.cells:
        if not _is_solution(cell):
            copy = nbformat.from_dict(dict(cell))
            if copy.cell_type == "code":
                copy.outputs, copy.execution_count = [], None
            copy.metadata.pop("widgets", None)
            copy.pop("attachments", None)
            out.cells.append(copy)
            continue
        new = [t for t in (tasks_in(cell.source) if cell.cell_type == "code" else []) if t not in checked and _has_checkable_answers(t)]
        if new and not imported:
            out.cells.append(nbformat.v4.new_code_cell(_IMPORT))
            imported = True
        for task_id in new:
            out.cells.append(nbformat.v4.new_code_cell(f'self_check("{task_id}")'))
            checked.add(task_id)
    return out


def _number_forms(x: float) -> set[str]:
    """How a number may appear in a notebook: 3 and 4 significant digits, fixed or scientific, point or comma."""
    if x == 0 or not math.isfinite(x):
        return set()
    forms = set()
    for digits in (3, 4):
        forms.add(f"{x:.{digits}g}")
        exp = int(math.floor(math.log10(abs(x))))
        if -4 <= exp < 6:
            forms.add(f"{x:.{max(digits - 1 - exp, 0)}f}")
        forms.add(f"{x / 10**exp:.{digits - 1}f}e{exp}")
    forms |= {f.replace(".", ",") for f in forms}
    return forms


def _is_distinctive(text: str) -> bool:
    """A string worth searching for: at least three significant digits (so "2", "0,5" or "100" — common in
    any prose and in the tasks' own data — are not), or a worded answer of some length."""
    digits = re.sub(r"[^0-9]", "", text.split("e")[0]).strip("0")
    return len(digits) >= 3 or (not any(ch.isdigit() for ch in text) and len(text) >= 12)


def answer_strings(task_ids) -> set[str]:
    """Every way an answer of these tasks could be written (see the module docstring)."""
    found: set[str] = set()
    for task_id in task_ids:
        task = get_task(task_id)
        if not task.quantities:  # symbolic results only (DCMs, equations): protected by clearing every output
            continue
        for variant in task.variants:
            for a in solution_answers(task, task.solve(variant)):
                if a.kind == "number":
                    value = magnitude_in(a.ours, a.unit) if a.unit else float(a.ours.magnitude)
                    found |= {a.ours_text, a.ours_text.replace(".", ",")} | _number_forms(value)
                elif a.kind == "text":
                    found.add(a.ours)
                if a.printed is not None:
                    found |= {a.printed.text, a.printed.text.replace(".", ",")}
    return {s for s in found if s and _is_distinctive(s)}


def _cell_texts(cell) -> list[str]:
    texts = [cell.source]
    for output in cell.get("outputs", []):
        texts.append(output.get("text", ""))
        for data in output.get("data", {}).values():
            texts.append(data if isinstance(data, str) else str(data))
    return texts


def leaks(nb, task_ids) -> list[tuple[int, str]]:
    """``(cell index, answer text)`` for every answer of ``task_ids`` found in ``nb``'s sources or outputs.

    A number counts only as a whole token (``2618`` is not found inside ``26180``).
    """
    strings = sorted(answer_strings(task_ids), key=len, reverse=True)
    found = []
    for k, cell in enumerate(nb.cells):
        text = "\n".join(_cell_texts(cell))
        for s in strings:
            if re.search(rf"(?<![\d.,]){re.escape(s)}(?![\d])", text):
                found.append((k, s))
    return found


def chapter_notebooks(book: pathlib.Path) -> list[pathlib.Path]:
    return sorted(book.glob("chapter*.ipynb"))


def write_student_edition(out_dir, book_dir=None, overwrite: bool = False) -> list[pathlib.Path]:
    """Write the student edition of every chapter notebook into ``out_dir``.

    Through :func:`gyrolab.teach.output.output_folder`: ``out_dir`` may not be, contain or lie
    inside the notebooks' folder or any other folder of the project (so ``--out book`` can no
    longer replace the teacher's notebooks); every notebook is written and checked first, and
    the folder appears (or replaces an earlier student edition) only when all passed.

    Parameters
    ----------
    out_dir : str or Path
        A new folder, or (with ``overwrite``) an earlier student edition or an empty folder.
    book_dir : str or Path, optional
        The source notebooks (``book/`` of the project by default); protected like the project.
    overwrite : bool
        Replace the notebooks an earlier run wrote (listed in its manifest, each only if
        unchanged since); other files in ``out_dir`` are kept.

    Raises
    ------
    FileExistsError
        If ``out_dir`` exists and ``overwrite`` is false.
    gyrolab.teach.output.OutputRefused
        For a folder of the project or of the notebooks, or a folder gyrolab did not write.
    ValueError
        If a student notebook would still contain an answer (the leak guard); nothing is written.
    """
    book = pathlib.Path(book_dir) if book_dir is not None else pathlib.Path(__file__).resolve().parents[2] / "book"
    sources = chapter_notebooks(book)
    if not sources:
        raise FileNotFoundError(f"no chapter notebooks (chapter*.ipynb) in {book}")
    with output_folder(out_dir, overwrite=overwrite, protect=[book], what="student-edition") as folder:
        for path in sources:
            nb = nbformat.read(path, as_version=4)
            student = student_notebook(nb)
            task_ids = [t for c in nb.cells for t in tasks_in(c.source)]
            found = leaks(student, dict.fromkeys(task_ids))
            if found:
                raise ValueError(f"{path.name}: the student edition would still show answers: {found[:5]}")
            nbformat.validate(student)
            text = nbformat.writes(student)
            folder.write(path.name, text if text.endswith("\n") else text + "\n")
    return folder.written
