"""Chapter 1: main dynamic quantities — tasks 1.1–1.5 (practicum, sections 1.1–1.3).

The chapter template (every chapter of :mod:`gyrolab.course` has this shape):

* :mod:`.formulas` — the chapter's formulas (:class:`~gyrolab.core.formula.Formula`), the printed forms beside the
  corrected ones;
* :mod:`.tasks` — the tasks' solvers and the tasks, each made from its variant table;
* :mod:`.derivations` — the derivations of sections 1.1 and 1.3;
* :mod:`.errata` — the proofs of the chapter's text errata.

This module is the chapter's manifest: :data:`TASKS`, :data:`FORMULAS`, :data:`DERIVED_FORMULAS` and :data:`PROOFS`,
which the course's registry, formula index and errata read (:data:`gyrolab.course.registry.CHAPTERS`).

Examples
--------
>>> [t.id for t in TASKS], len(FORMULAS), sorted(PROOFS)
(['1.1', '1.2', '1.3', '1.4', '1.5'], 20, ['T-1.1.3', 'T-1.3.2', 'T-1.3.4', 'T-1.3.4-gamma', 'T-1.3.5'])
"""

from __future__ import annotations

from gyrolab.course.chapter1 import errata, formulas, tasks

__all__ = ["TASKS", "FORMULAS", "DERIVED_FORMULAS", "PROOFS"]

#: The chapter's tasks in the book's order.
TASKS = tasks.TASKS
#: The chapter's formulas in the book's order.
FORMULAS = formulas.FORMULAS
#: Functions that derive further formulas when the formula index is built: none: every formula of the chapter is written
#: out.
DERIVED_FORMULAS: tuple = ()
#: The chapter's text errata: erratum id → the function that proves it.
PROOFS = dict(errata.PROOFS)
