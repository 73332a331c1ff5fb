"""Chapter 5, «Поза практикумом» (not from the practicum): the gyrocompass that settles, the manoeuvre, the
rate-integrating gyro, coning in a strapdown unit; tasks 5.1–5.4 of our own.

The chapter template (as every chapter of :mod:`gyrolab.course`):

* :mod:`.formulas` — the page's formulas, each derived from the full models' own equations;
* :mod:`.tasks` — tasks 5.1–5.4, each made from its variant table (our tables, our answers as data);
* :mod:`.derivations` — the linear theory of the settling compass and of the floated gyro, checked by sympy.

No ``errata.py``: the page has no printed source to correct.

Examples
--------
>>> [t.id for t in TASKS], len(FORMULAS), PROOFS
(['5.1', '5.2', '5.3', '5.4'], 18, {})
"""

from __future__ import annotations

from gyrolab.course.chapter5 import formulas, tasks

__all__ = ["TASKS", "FORMULAS", "DERIVED_FORMULAS", "PROOFS"]

#: The chapter's tasks in the page's order.
TASKS = tasks.TASKS
#: The page's formulas in its order.
FORMULAS = formulas.FORMULAS
#: No formula is derived when the index is built: the derivations check the formulas of :mod:`.formulas`.
DERIVED_FORMULAS: tuple = ()
#: No printed source, so no errata.
PROOFS: dict = {}
