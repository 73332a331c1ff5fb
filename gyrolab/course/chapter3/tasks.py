"""The tasks of chapter 3: 3.1–3.6, composing the equations of motion; their results are symbolic (:mod:`.derivations`).

Tasks 3.1, 3.2 and 3.4 take the rotation sequences of task 2.1 (table 2.2) as their variants; 3.3 and 3.6 the one
gimbal gyroscope of task 2.5; 3.5 the formula sheet's two ways of setting the gyropendulum's angles.  A solution's
``symbolic`` holds K, Q, T (and Π), or the equations; ``labels["agree"]`` our cross-check of the methods.

Examples
--------
>>> [t.id for t in TASKS]
['3.1', '3.2', '3.3', '3.4', '3.5', '3.6']
>>> TASKS[4].variant_labels["2"]
'кути Ейлера ψ, ϑ, φ (послідовність ξ → η₁ → ξ₂), вертикаль ξ'
"""

from __future__ import annotations

from functools import partial

from gyrolab.core.task import Task, symbolic_solver
from gyrolab.course.chapter2.derivations import SEQUENCES_TABLE_2_2, former_sequence_labels, sequence_labels
from gyrolab.course.chapter3.derivations import GYROPENDULUM_VARIANTS, solve_bodies, solve_equations

__all__ = ["TASKS"]

_LABELS = sequence_labels(SEQUENCES_TABLE_2_2)  # tasks 3.1, 3.2 and 3.4 take the sequences of task 2.1
_FORMER = former_sequence_labels(SEQUENCES_TABLE_2_2)
_TWELVE = tuple(_LABELS)
_SINGLE = {"1": "кардановий підвіс задачі 2.5"}
_SINGLE_FORMER = {
    "карданів підвіс задачі 2.5": "1"
}  # the label before the review of the terms; old answer forms say it
_PENDULUM = {
    v: f"{name} (послідовність {_LABELS[str(seq)].split(': ')[1]}), вертикаль ξ"
    for v, (seq, _, name) in GYROPENDULUM_VARIANTS.items()
}

#: The chapter's tasks in the book's order.
TASKS = tuple(
    Task(
        id=task_id,
        title_uk=title_uk,
        variants=variants,
        variant_labels=labels,
        former_labels=former,
        solver=symbolic_solver(task_id, partial(solve, task_id)),
    )
    for task_id, title_uk, variants, labels, former, solve in (
        (
            "3.1",
            "Зрівноважене симетричне тіло: імпульс, кінетичний момент, енергія",
            _TWELVE,
            _LABELS,
            _FORMER,
            solve_bodies,
        ),
        ("3.2", "Тіло зі зміщеним центром мас: кінетичний момент, T і Π", _TWELVE, _LABELS, _FORMER, solve_bodies),
        ("3.3", "Гіроскоп у кардановому підвісі: кінетичні моменти і T", ("1",), _SINGLE, _SINGLE_FORMER, solve_bodies),
        (
            "3.4",
            "Рівняння зрівноваженого симетричного гіроскопа чотирма способами",
            _TWELVE,
            _LABELS,
            _FORMER,
            solve_equations,
        ),
        (
            "3.5",
            "Рівняння гіромаятника: Жильбер і закон моментів",
            tuple(GYROPENDULUM_VARIANTS),
            _PENDULUM,
            {},
            solve_equations,
        ),
        (
            "3.6",
            "Рівняння гіроскопа в кардановому підвісі трьома способами",
            ("1",),
            _SINGLE,
            _SINGLE_FORMER,
            solve_equations,
        ),
    )
)
