"""The proofs of the text errata: one explicit table, erratum id → the function that proves it.

Each chapter's manifest (:data:`~gyrolab.course.registry.CHAPTERS`; and the planet tables, the formula sheet) has the
proofs of its own errata in a ``PROOFS`` dictionary; :data:`PROOFS` here joins them, in the book's order, and refuses an
id proved twice. A proof is a function without arguments that computes its evidence and returns it as one Ukrainian
line; it raises :class:`~gyrolab.core.invariants.InvariantError` when the erratum no longer holds.  Its result is kept
on disk (:mod:`gyrolab.core.cache`): recomputed whenever gyrolab's code or data change, and always with
``GYROLAB_CACHE=off``, as in the tests.

Examples
--------
>>> print(proof("T-1.3.4"))
Земля: √(3π/(γρ)) = 84,3 хв, надрукована формула дає 149,5 хв; відношення √π
>>> proof("T-9.9")
Traceback (most recent call last):
...
ValueError: no proof of a text erratum 'T-9.9'; proved: D-sheet-moon-mass, D-moon-orbital-days, D-saturn-density,
T-1.1.3, T-1.3.2, T-1.3.4, T-1.3.4-gamma, T-1.3.5, T-2.20, T-2.10-unit, T-4.4-J2, T-4.13, T-4.21, T-sheet-GM-oscillation
"""

from __future__ import annotations

from typing import Callable

from gyrolab.course import formula_sheet, planets
from gyrolab.course.registry import CHAPTERS

__all__ = ["PROOFS", "proof"]


def _joined(*tables: dict) -> dict[str, Callable[[], str]]:
    out: dict = {}
    for table in tables:
        for erratum_id, prove in table.items():
            if erratum_id in out:
                raise ValueError(f"text erratum {erratum_id} is proved twice")
            out[erratum_id] = prove
    return out


#: Every text erratum's proof, in the book's order: the planet tables, chapters 1–4, the formula sheet.
PROOFS = _joined(planets.PROOFS, *(chapter.PROOFS for chapter in CHAPTERS), formula_sheet.PROOFS)


def proof(erratum_id: str) -> str:
    """The evidence of text erratum ``erratum_id``, computed by its proof (one Ukrainian line).

    Raises
    ------
    ValueError
        If no proof of that erratum exists (the message lists the ones that do).
    """
    if erratum_id not in PROOFS:
        raise ValueError(f"no proof of a text erratum {erratum_id!r}; proved: {', '.join(PROOFS)}")
    return PROOFS[erratum_id]()
