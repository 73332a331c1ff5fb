"""Chapter 3: composing the equations of motion — tasks 3.1–3.6.

* :mod:`.quantities` — tasks 3.1–3.3: momentum, angular momentum, kinetic and potential energy of the bodies;
* :mod:`.equations` — tasks 3.4–3.6: the equations of motion, each by several methods, proved the same.

The mechanics is in :mod:`gyrolab.mechanics` (bodies on frame chains, Lagrange, Gilbert, the moment law);
this package gives each task its variants and a solver returning a :class:`~gyrolab.core.task.Solution` with
symbolic results (derived once per variant and kept on disk, :mod:`gyrolab.core.cache`).  The chapter has no
text errata of its own: what its derivations found in the formula sheet is proved in
:mod:`gyrolab.course.formula_sheet`, the erratum of (4.4) in :mod:`gyrolab.course.chapter4.errata`.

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
from gyrolab.course.chapter2.rotations import SEQUENCES_TABLE_2_2, former_sequence_labels, sequence_labels
from gyrolab.course.chapter3.equations import GYROPENDULUM_VARIANTS, solve_equations
from gyrolab.course.chapter3.quantities import solve_bodies

__all__ = ["TASKS", "PROOFS"]

#: Text errata proved by this chapter (none: see the module docstring).
PROOFS: dict = {}


def _task(task_id, title_uk, variants, labels, solver, former_labels=None) -> Task:
    # symbolic results only: Solution.symbolic holds K, Q, T (and Π), or the equations; labels["agree"] our cross-check
    return Task(id=task_id, title_uk=title_uk, variants=variants, variant_labels=labels, solver=solver, quantities=(),
                former_labels=former_labels or {})


def _tasks() -> tuple[Task, ...]:
    labels = sequence_labels(SEQUENCES_TABLE_2_2)  # tasks 3.1, 3.2 and 3.4 take the sequences of task 2.1
    former = former_sequence_labels(SEQUENCES_TABLE_2_2)
    twelve = tuple(labels)
    single = {"1": "кардановий підвіс задачі 2.5"}
    single_former = {"карданів підвіс задачі 2.5": "1"}  # the label before the review of the terms; old answer forms say it
    pendulum = {v: f"{name} (послідовність {labels[str(seq)].split(': ')[1]}), вертикаль ξ" for v, (seq, _, name) in GYROPENDULUM_VARIANTS.items()}
    return (
        _task("3.1", "Зрівноважене симетричне тіло: імпульс, кінетичний момент, енергія", twelve, labels, symbolic_solver("3.1", partial(solve_bodies, "3.1")), former),
        _task("3.2", "Тіло зі зміщеним центром мас: кінетичний момент, T і Π", twelve, labels, symbolic_solver("3.2", partial(solve_bodies, "3.2")), former),
        _task("3.3", "Гіроскоп у кардановому підвісі: кінетичні моменти і T", ("1",), single, symbolic_solver("3.3", partial(solve_bodies, "3.3")), single_former),
        _task("3.4", "Рівняння зрівноваженого симетричного гіроскопа чотирма способами", twelve, labels, symbolic_solver("3.4", partial(solve_equations, "3.4")), former),
        _task("3.5", "Рівняння гіромаятника: Жильбер і закон моментів", tuple(GYROPENDULUM_VARIANTS), pendulum, symbolic_solver("3.5", partial(solve_equations, "3.5"))),
        _task("3.6", "Рівняння гіроскопа в кардановому підвісі трьома способами", ("1",), single, symbolic_solver("3.6", partial(solve_equations, "3.6")), single_former),
    )


#: The chapter's tasks in the book's order.
TASKS = _tasks()
