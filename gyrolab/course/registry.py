"""The practicum's tasks: one explicit list, built from each chapter's ``TASKS`` in the book's order.

:data:`CHAPTERS` is the list of the chapters (each a package of the one chapter template, whose ``__init__`` is its
manifest: ``TASKS``, ``FORMULAS``, ``DERIVED_FORMULAS``, ``PROOFS``); the task registry here, the formula index
(:mod:`gyrolab.course.formulas`) and the errata (:mod:`gyrolab.course.errata`) read the manifests.  A maintainer adds
a task to its chapter's ``tasks`` module (CONTRIBUTING.md); :func:`register` adds one at run time
without editing gyrolab — a teacher's own task, a draft, a test's toy task — and hands back a function that
removes it again.

Examples
--------
>>> [t.id for t in all_tasks()][:6]
['1.1', '1.2', '1.3', '1.4', '1.5', '2.1']
>>> get_task("9.9")
Traceback (most recent call last):
...
ValueError: unknown task '9.9'; known: 1.1, 1.2, 1.3, 1.4, 1.5, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 2.10, 2.11,
2.12, 2.13, 2.14, 2.15, 2.16, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 4.1, 4.2, 4.3, 4.4, 4.5, 4.6, 4.7, 4.8, 4.9, 4.10, 4.11,
4.12, 4.13, 4.14, 4.15, 4.16, 4.17, 4.18, 5.1, 5.2, 5.3, 5.4
"""

from __future__ import annotations

from typing import Callable

from gyrolab.core.task import Task
from gyrolab.course import chapter1, chapter2, chapter3, chapter4, chapter5

__all__ = ["CHAPTERS", "BOOK_TASKS", "get_task", "all_tasks", "register", "is_book_task"]

#: The chapters of the practicum, in the book's order: their manifests; chapter 5 is the page «Поза практикумом»
#: (our own tasks, not the practicum's).
CHAPTERS = (chapter1, chapter2, chapter3, chapter4, chapter5)
#: The tasks of the practicum, in the book's order.
BOOK_TASKS: tuple[Task, ...] = tuple(task for chapter in CHAPTERS for task in chapter.TASKS)

_TASKS: dict[str, Task] = {}


def _add(task: Task) -> None:
    if not isinstance(task, Task):
        raise TypeError(f"only a Task can be registered, got {type(task).__name__} {task!r}")
    if task.id in _TASKS:
        raise ValueError(f"a task {task.id} is registered already ({_TASKS[task.id].title_uk})")
    _TASKS[task.id] = task


for _task in BOOK_TASKS:
    _add(_task)
_BOOK_IDS = frozenset(_TASKS)


def register(task: Task) -> Callable[[], None]:
    """Add a task that is not the book's; returns a function that removes it again.

    The task then appears wherever the book's do: ``python -m gyrolab list`` and ``solve``, the checker,
    ``assign``, the self-check and the student edition.

    Raises
    ------
    TypeError
        If ``task`` is not a :class:`~gyrolab.core.task.Task`.
    ValueError
        If a task with its number is registered already.
    """
    _add(task)

    def unregister() -> None:
        if _TASKS.get(task.id) is task:
            del _TASKS[task.id]

    return unregister


def all_tasks() -> list[Task]:
    """All tasks in the book's order."""
    return list(_TASKS.values())


def get_task(task_id) -> Task:
    """The task with the book's number ``task_id`` (``"1.1"``).

    Raises
    ------
    TypeError
        If ``task_id`` is not a string: a number cannot tell task 2.1 from task 2.10.
    ValueError
        If no task has that number.
    """
    if not isinstance(task_id, str):
        raise TypeError(
            f"a task number must be a string such as '2.10' (a number cannot tell 2.1 from 2.10), "
            f"got {type(task_id).__name__} {task_id!r:.80}"
        )
    key = task_id.strip()
    if key not in _TASKS:
        raise ValueError(f"unknown task {task_id!r:.80}; known: {', '.join(_TASKS)}")
    return _TASKS[key]


def is_book_task(task_id) -> bool:
    """Whether ``task_id`` is the number of one of the practicum's own tasks (not one registered at run time).

    >>> is_book_task("2.5"), is_book_task("9.1")
    (True, False)
    """
    return isinstance(task_id, str) and task_id.strip() in _BOOK_IDS
