"""Chapter 4: gyroscopic sensing elements — natural frequencies, drifts and errors; tasks 4.1–4.20.

* :mod:`.formulas` — the formulas (4.1)–(4.22) of section 4.1, with units, domains and conditions;
* :mod:`.derivations` — the exact gyropendulum frequencies, (4.13), and the starred tasks 4.19*, 4.20*;
* :mod:`.tasks` — tasks 4.1–4.18: the variant tables and the "how does it change" tasks as symbolic ratios;
* :mod:`.errata` — the chapter's text errata and their proofs.

Examples
--------
>>> [t.id for t in TASKS][:3], len(TASKS)
(['4.1', '4.2', '4.3'], 18)
>>> sorted(PROOFS)
['T-4.13', 'T-4.21', 'T-4.4-J2']
"""
from __future__ import annotations

from gyrolab.course.chapter4 import errata, tasks

__all__ = ["TASKS", "PROOFS"]

#: The chapter's tasks in the book's order.
TASKS = tasks.TASKS
#: The chapter's text errata: erratum id → the function that proves it.
PROOFS = dict(errata.PROOFS)
