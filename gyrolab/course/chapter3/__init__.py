"""Chapter 3: composing the equations of motion — tasks 3.1–3.6.

The chapter template (as every chapter of :mod:`gyrolab.course`), with the parts this chapter has:

* :mod:`.tasks` — the tasks 3.1–3.6;
* :mod:`.derivations` — the bodies' quantities (3.1–3.3) and the equations of motion, each by several methods,
  proved the same (3.4–3.6).

The mechanics is in :mod:`gyrolab.mechanics` (bodies on frame chains, Lagrange, Gilbert, the moment law); the results
are symbolic, derived once per variant and kept on disk (:mod:`gyrolab.core.cache`).  The template's other two
parts are optional and this chapter has neither: no ``formulas`` module, since no task evaluates a numbered formula
(:data:`FORMULAS` is empty); no ``errata`` module, since what its derivations found in the formula sheet is proved
in :mod:`gyrolab.course.formula_sheet` and the erratum of (4.4) in :mod:`gyrolab.course.chapter4.errata`
(:data:`PROOFS` is empty).

This module is the chapter's manifest: :data:`TASKS`, :data:`FORMULAS`, :data:`DERIVED_FORMULAS` and :data:`PROOFS`.

Examples
--------
>>> [t.id for t in TASKS], FORMULAS, PROOFS
(['3.1', '3.2', '3.3', '3.4', '3.5', '3.6'], (), {})
"""

from __future__ import annotations

from gyrolab.course.chapter3 import tasks

__all__ = ["TASKS", "FORMULAS", "DERIVED_FORMULAS", "PROOFS"]

#: The chapter's tasks in the book's order.
TASKS = tasks.TASKS
#: The chapter's formulas: none (its results are symbolic derivations).
FORMULAS: tuple = ()
#: Functions that derive further formulas when the formula index is built: none.
DERIVED_FORMULAS: tuple = ()
#: The chapter's text errata: none of its own (see above).
PROOFS: dict = {}
