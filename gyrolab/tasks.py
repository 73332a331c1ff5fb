"""The registry of tasks: every chapter module registers its tasks here.

Examples
--------
>>> [t.id for t in all_tasks()][:6]
['1.1', '1.2', '1.3', '1.4', '1.5', '2.1']
>>> get_task("9.9")
Traceback (most recent call last):
...
ValueError: unknown task '9.9'; known: 1.1, 1.2, 1.3, 1.4, 1.5, 2.1, 2.2, 2.3, 2.4, 2.5, 2.6, 2.7, 2.8, 2.9, 2.10, 2.11, 2.12, 2.13, 2.14, 2.15, 2.16, 3.1, 3.2, 3.3, 3.4, 3.5, 3.6, 4.1, 4.2, 4.3, 4.4, 4.5, 4.6, 4.7, 4.8, 4.9, 4.10, 4.11, 4.12, 4.13, 4.14, 4.15, 4.16, 4.17, 4.18
"""
from __future__ import annotations

from .task import Task

__all__ = ["get_task", "all_tasks"]


def _registry() -> dict[str, Task]:
    from . import chapter1, chapter2, chapter3, chapter4, point_kinematics, rotation_views

    tasks = (*chapter1.TASKS, *rotation_views.TASKS, *point_kinematics.TASKS, *chapter2.TASKS, *chapter2.STARRED_TASKS, *chapter3.TASKS, *chapter4.TASKS)
    return {t.id: t for t in tasks}


def all_tasks() -> list[Task]:
    """All tasks in the book's order."""
    return list(_registry().values())


def get_task(task_id) -> Task:
    """The task with the book's number ``task_id`` (``"1.1"``)."""
    registry = _registry()
    key = str(task_id).strip()
    if key not in registry:
        raise ValueError(f"unknown task {task_id!r}; known: {', '.join(registry)}")
    return registry[key]
