"""What gyrolab raises when one of its own invariants fails (never an ``assert``: ``python -O`` removes those).

An invariant is something the code itself guarantees — a derivation whose steps must be identities, a
ratio from which every unchanged parameter must cancel, a proof of an erratum whose premises must hold.
When one fails, it is a bug in gyrolab (or a changed seed), not bad input: the caller cannot fix it, so it
is not a ``ValueError``.

Examples
--------
>>> check(1 + 1 == 2, "arithmetic")
>>> check(1 + 1 == 3, "one and one make three")
Traceback (most recent call last):
...
gyrolab.core.invariants.InvariantError: one and one make three
"""

from __future__ import annotations

__all__ = ["InvariantError", "check"]


class InvariantError(RuntimeError):
    """An invariant of gyrolab's own computation does not hold."""


def check(condition, message: str) -> None:
    """Raise :class:`InvariantError` with ``message`` unless ``condition`` is true."""
    if not condition:
        raise InvariantError(message)
