"""Chapter 2: kinematics of rotation, the gyroscopic moment, precession and nutation — tasks 2.1–2.16.

* :mod:`.rotations` — tasks 2.1–2.6: the direction cosine matrix two ways, angular velocities, the gimbal
  gyroscope's chain; the practicum's printed matrices (2.19), (2.20);
* :mod:`.point` — task 2.7: a point moving in a rotating body;
* :mod:`.gyroscopes` — tasks 2.8–2.16 and the formulas (2.14)–(2.21);
* :mod:`.errata` — the chapter's text errata and their proofs.

Examples
--------
>>> [t.id for t in TASKS][:3], len(TASKS)
(['2.1', '2.2', '2.3'], 16)
>>> sorted(PROOFS)
['T-2.10-unit', 'T-2.20']
"""
from __future__ import annotations

from gyrolab.course.chapter2 import errata, gyroscopes, point, rotations

__all__ = ["TASKS", "PROOFS"]

#: The chapter's tasks in the book's order.
TASKS = (*rotations.TASKS, *point.TASKS, *gyroscopes.TASKS, *gyroscopes.STARRED_TASKS)
#: The chapter's text errata: erratum id → the function that proves it.
PROOFS = dict(errata.PROOFS)
