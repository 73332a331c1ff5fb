"""One title per task (editor's finding U19): a chapter's heading «Задача N.k. …» is the title the student's sheet,
the teacher's key and the personal notebook print, :attr:`gyrolab.core.task.Task.title_uk`."""

from __future__ import annotations

import re
from pathlib import Path

import nbformat
import pytest

from gyrolab.course.registry import get_task

BOOK = Path(__file__).resolve().parents[1] / "book"
#: A task's heading with its title after a full stop (a heading after a colon names a variant's case, not the task).
HEADING = re.compile(r"^#+ Задача (\d\.\d+)\. (.+?)\s*$", re.M)


def headings() -> list[tuple[str, str, str]]:
    out = []
    for path in sorted(BOOK.glob("chapter*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "markdown":
                out += [(path.name, task_id, title) for task_id, title in HEADING.findall(cell.source)]
    return out


def test_the_chapters_have_task_headings():
    assert {task_id for _, task_id, _ in headings()} >= {"1.1", "1.2"}


@pytest.mark.parametrize("page, task_id, title", headings())
def test_a_heading_is_the_tasks_title(page, task_id, title):
    assert title == get_task(task_id).title_uk, f"{page}: «Задача {task_id}. {title}»"
