"""The verdict on one answer, and its Ukrainian word: the one table of verdict words.

The judge gives every typed answer one of the first seven (:class:`~gyrolab.teach.typed.judge.CheckResult`); grading
adds :attr:`Verdict.MISSING` for an answer not given.  The self-check's summary, the gradebook and the feedback read
:attr:`Verdict.word`.  A verdict is a string too (``Verdict.RIGHT == "right"``), as the recorded answers store it.

Examples
--------
>>> Verdict("book_erratum").word
'значення, надруковане в практикумі з помилкою'
>>> Verdict.RIGHT == "right", str(Verdict.MISSING), Verdict.MISSING.word
(True, 'missing', 'немає відповіді')
>>> Verdict("almost")
Traceback (most recent call last):
...
ValueError: 'almost' is not a valid Verdict
"""

from __future__ import annotations

from enum import StrEnum

__all__ = ["Verdict"]


class Verdict(StrEnum):
    """The verdict on one answer: right, or why not."""

    RIGHT = "right"
    IMPRECISE = "imprecise"  # right as far as it goes, too few digits
    WRONG_UNIT = "wrong_unit"
    NO_UNIT = "no_unit"
    BOOK_ERRATUM = "book_erratum"  # the book's wrong printed value
    WRONG = "wrong"
    UNREADABLE = "unreadable"  # too long, too costly, or not a number or an expression
    MISSING = "missing"  # no answer given (grading only)

    @property
    def word(self) -> str:
        """The verdict in a word or two, as the student (self-check summary,
        feedback) and the teacher (gradebook) read it."""
        return _WORDS[self]


#: Each verdict in a word or two: the one table of verdict words.
_WORDS = {
    Verdict.RIGHT: "правильно",
    Verdict.IMPRECISE: "округлено надто грубо",
    Verdict.WRONG_UNIT: "неправильна одиниця",
    Verdict.NO_UNIT: "без одиниці",
    Verdict.BOOK_ERRATUM: "значення, надруковане в практикумі з помилкою",
    Verdict.WRONG: "неправильно",
    Verdict.UNREADABLE: "не вдалося прочитати",
    Verdict.MISSING: "немає відповіді",
}
