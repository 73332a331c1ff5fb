"""A claim of the book's prose and the computation that backs it.

A sentence that says how something moves or compares — a direction, a sign, an order of magnitude, «лише»,
what an approximation drops, which result is larger — is written only if a computation backs it: the full model,
an exact solution or a symbolic identity.  A :class:`Claim` ties the sentence's own words (as the page prints
them) to that computation; the test suite checks that the words are on the page and that the computation agrees.

Examples
--------
>>> c = Claim("demo", "chapter2", "два більше за одиницю", lambda: _demo(2, 1))
>>> c.verify()
'2 > 1'
>>> Claim("demo", "chapter2", "нуль більше за одиницю", lambda: _demo(0, 1)).verify()
Traceback (most recent call last):
...
gyrolab.core.invariants.InvariantError: claim demo («нуль більше за одиницю») does not hold: 0 ≤ 1
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from gyrolab.core.invariants import InvariantError, check

__all__ = ["Claim"]


@dataclass(frozen=True)
class Claim:
    """One sentence of a page and its check.

    Parameters
    ----------
    id : str
        A short stable name («2-impulse-apex»).
    page : str
        The notebook that prints the sentence, without ``.ipynb`` («chapter2»).
    words : str
        The sentence's own words as the page's Markdown source has them (a part that is unique on the page).
    check : callable
        Computes without arguments and returns the evidence as one line; raises
        :class:`~gyrolab.core.invariants.InvariantError` when the computation disagrees with the words.
    """

    id: str
    page: str
    words: str
    check: Callable[[], str]

    def verify(self) -> str:
        """The evidence; an :class:`~gyrolab.core.invariants.InvariantError` naming the claim if it does not hold."""
        try:
            evidence = self.check()
        except InvariantError as exc:
            raise InvariantError(f"claim {self.id} («{self.words}») does not hold: {exc}") from exc
        check(isinstance(evidence, str) and evidence, f"claim {self.id}: its check returned no evidence")
        return evidence


def _demo(a, b) -> str:
    check(a > b, f"{a} ≤ {b}")
    return f"{a} > {b}"
