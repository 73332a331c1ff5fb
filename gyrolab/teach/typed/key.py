"""The one answer key: each (task, variant) solved once, an answer found by its name or its caption, each typed text
judged once.

Handing out (the key, the sheets, the personal notebooks), the self-check (every press of «Перевірити») and grading
(a whole group) all ask the same questions of a variant — its solution, its answers, the answer a form or a widget
names, the verdict on what was typed — and each asks one :class:`AnswerKey`, which solves a variant the first time
it is asked and remembers every verdict.

Examples
--------
>>> key = AnswerKey()
>>> [a.name for a in key.checkable("2.12", "1")]
['f', 'theta_m']
>>> key.find("2.12", "1", "f") is key.find("2.12", "1", "частота нутації (f, Гц)")
True
>>> key.judge("2.12", "1", key.find("2.12", "1", "f"), "833 Гц").status
'right'
>>> key.solution("2.12", "1") is key.solution("2.12", "1")
True
"""
from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from gyrolab.core.notation.tex import plain_text
from gyrolab.core.task import Solution, Task
from gyrolab.course.registry import get_task
from gyrolab.teach.typed.answers import Answer, solution_answers
from gyrolab.teach.typed.judge import DEFAULT_SIGNIFICANT, CheckResult, answer_symbols, is_checkable, judge_answer

__all__ = ["AnswerKey", "task_of", "norm", "name_key"]


def task_of(task_or_id) -> Task:
    """The task itself, given it or its number (``"2.12"``; :func:`gyrolab.course.registry.get_task` checks it).

    >>> task_of("2.12") is task_of(task_of("2.12"))
    True
    """
    return task_or_id if isinstance(task_or_id, Task) else get_task(task_or_id)


def norm(text: str) -> str:
    """``text`` compared as a name: NFC, spaces collapsed, case folded.

    >>> norm("  Коваль   АННА ")
    'коваль анна'
    """
    return " ".join(unicodedata.normalize("NFC", text).split()).casefold()


def name_key(name: str) -> str:
    """An answer's name as a lookup key: without its spaces (``"dcm[1, 2]"`` is ``"dcm[1,2]"``).

    >>> name_key("dcm[1, 2]")
    'dcm[1,2]'
    """
    return re.sub(r"\s+", "", name)


@dataclass(frozen=True)
class _Solved:
    """One variant solved: its solution, every answer, the checkable ones, their symbols and the lookup by name."""

    solution: Solution
    answers: list[Answer]
    checkable: list[Answer]
    symbols: set
    lookup: dict[str, Answer]


def _lookup(answers: list[Answer]) -> dict[str, Answer]:
    """An answer by its name; by its caption; by its words or its symbol alone where they are unique."""
    lookup = {name_key(a.name): a for a in answers}
    for a in answers:
        lookup.setdefault(norm(a.caption), a)
    words = [norm(plain_text(a.label_uk)) for a in answers]
    symbols = [norm(plain_text(f"${a.symbol}$")) if a.symbol else "" for a in answers]  # «θₘ», «ω₂»
    for a, w, sym in zip(answers, words, symbols):
        if words.count(w) == 1:
            lookup.setdefault(w, a)
        if sym and symbols.count(sym) == 1:
            lookup.setdefault(sym, a)
    return lookup


class AnswerKey:
    """The answers of each (task, variant), solved once; each distinct typed text of an answer judged once.

    A task is given as a :class:`~gyrolab.core.task.Task` or its number; a variant by its id.
    """

    def __init__(self):
        self._solved: dict[tuple[str, str], _Solved] = {}
        self._judged: dict[tuple[str, str, str, str, int], CheckResult] = {}

    def _variant(self, task, variant: str) -> _Solved:
        task = task_of(task)
        memo = (task.id, variant)
        if memo not in self._solved:
            solution = task.solve(variant)
            answers = solution_answers(task, solution)
            checkable = [a for a in answers if is_checkable(a)]
            self._solved[memo] = _Solved(solution, answers, checkable, answer_symbols(checkable), _lookup(checkable))
        return self._solved[memo]

    def solution(self, task, variant: str) -> Solution:
        """The worked solution of the variant."""
        return self._variant(task, variant).solution

    def answers(self, task, variant: str) -> list[Answer]:
        """Every answer of the variant, as a student would write it (free-text ones too)."""
        return self._variant(task, variant).answers

    def checkable(self, task, variant: str) -> list[Answer]:
        """The answers of the variant that can be judged (numbers, expressions, the book's words)."""
        return self._variant(task, variant).checkable

    def find(self, task, variant: str, quantity: str) -> Answer | None:
        """The checkable answer ``quantity`` names — its name (``f``, ``dcm[1, 2]``), its caption, or its words or
        symbol where they are unique — or None."""
        lookup = self._variant(task, variant).lookup
        return lookup.get(name_key(quantity)) or lookup.get(norm(quantity))

    def judge(self, task, variant: str, answer: Answer, typed: str, *, significant: int = DEFAULT_SIGNIFICANT) -> CheckResult:
        """The verdict on ``typed`` for ``answer`` (:func:`~gyrolab.teach.typed.judge.judge_answer`), remembered."""
        solved = self._variant(task, variant)
        if not isinstance(typed, str):  # the judge refuses it, with its message
            return judge_answer(answer, typed, symbols=solved.symbols, significant=significant)
        memo = (task_of(task).id, variant, answer.name, typed, significant)
        if memo not in self._judged:
            self._judged[memo] = judge_answer(answer, typed, symbols=solved.symbols, significant=significant)
        return self._judged[memo]
