"""Chapter 2: kinematics of rotation, the gyroscopic moment, precession and nutation — tasks 2.1–2.16.

The chapter template (as every chapter of :mod:`gyrolab.course`):

* :mod:`.formulas` — the formulas (2.14)–(2.21) and those of the starred tasks; the printed matrices (2.19), (2.20);
* :mod:`.tasks` — the tasks 2.1–2.16, each made from its variant table, and the numeric solvers;
* :mod:`.derivations` — the symbolic solutions of tasks 2.1–2.7 (direction cosine matrices, angular velocities, a
  point in a rotating body) and the regression of the Moon's nodes (2.15*);
* :mod:`.errata` — the chapter's text errata and their proofs.

This module is the chapter's manifest: :data:`TASKS`, :data:`FORMULAS`, :data:`DERIVED_FORMULAS` and :data:`PROOFS`.

Examples
--------
>>> [t.id for t in TASKS][:3], len(TASKS), len(FORMULAS)
(['2.1', '2.2', '2.3'], 16, 22)
>>> sorted(PROOFS)
['T-2.10-unit', 'T-2.20']
"""

from __future__ import annotations

from gyrolab.course.chapter2 import errata, formulas, tasks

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
