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
<Verdict.RIGHT: 'right'>
>>> key.solution("2.12", "1") is key.solution("2.12", "1")
True
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from gyrolab.core.notation.tex import plain_text
from gyrolab.core.task import Solution, Task
from gyrolab.teach.typed.answers import Answer, solution_answers, task_of
from gyrolab.teach.typed.judge import (
    DEFAULT_SIGNIFICANT,
    CheckResult,
    answer_symbols,
    check_significant,
    is_checkable,
    judge_answer,
)

__all__ = ["AnswerKey", "check_answer", "checkable_answers", "find_answer", "norm", "name_key"]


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
    task: Task  # the task it was solved as (its variant's id checked against it)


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

    A task is given as a :class:`~gyrolab.core.task.Task` or its number; a variant by its id.  ``tasks`` are the
    tasks of an assignment with its fresh variants (:func:`gyrolab.teach.typed.fresh.extend_task`): a task of that
    number, given by its number or as the book's task, is asked of them, so the key answers for «ф7» too.

    >>> from gyrolab import get_task
    >>> from gyrolab.teach.typed.fresh import Datum, FreshVariant, extend_task
    >>> fresh = FreshVariant("ф2", "1", (Datum("n", 40000.0, "revolutions_per_minute", "rpm", 1),))
    >>> key = AnswerKey(tasks=[extend_task(get_task("2.12"), [fresh])])
    >>> key.task(get_task("2.12")).variants[-1], [a.ours_text for a in key.checkable("2.12", "ф2")]
    ('ф2', ['1111', '9.848e-5'])

    ``solved`` hands the key variants already solved — ``{(task id, variant): (solution, answers)}``, as drawing an
    assignment's fresh variants solves them (:attr:`gyrolab.teach.handout.assign.Assignment.solved`) — taken as they
    are instead of solving those variants again.
    """

    def __init__(self, tasks=(), solved=None):
        self._solved: dict[tuple[str, str], _Solved] = {}
        self._judged: dict[tuple[str, str, str, str, int], CheckResult] = {}
        self._tasks = {t.id: t for t in tasks}
        self._handed: dict[tuple[str, str], tuple[Solution, list[Answer]]] = dict(solved or {})

    def task(self, task) -> Task:
        """The task of that number this key answers for: the assignment's own (with its fresh variants), else the
        book's (:func:`~gyrolab.teach.typed.answers.task_of` checks the number)."""
        if isinstance(task, Task):
            own = self._tasks.get(task.id)
        else:  # a number; anything else is refused by task_of, by its type (never turned into a string here)
            own = self._tasks.get(task.strip()) if isinstance(task, str) else None
        return own if own is not None else task_of(task)

    def _variant(self, task, variant) -> _Solved:
        task = self.task(task)
        known = self._solved.get((task.id, variant)) if isinstance(variant, str) else None
        if known is not None and known.task is task:  # the id checked when it was solved: checked again, it is itself
            return known  # (and the check is a search of the task's variants, 10 000 of them with fresh variants)
        variant = task.check_variant(variant)
        memo = (task.id, variant)
        if memo not in self._solved:
            if memo in self._handed:
                solution, answers = self._handed.pop(memo)
            else:
                solution = task.solve(variant)
                answers = solution_answers(task, solution)
            checkable = [a for a in answers if is_checkable(a)]
            self._solved[memo] = _Solved(
                solution, answers, checkable, answer_symbols(checkable), _lookup(checkable), task
            )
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

    def read_by_teacher(self, task, variant: str) -> list[str]:
        """What the task asks that no typed answer checks — a procedure («матриця ортогональна»), a direction in
        words, an explanation — as the phrases the student and the feedback read: the teacher grades it from the
        student's work.  An explanation is named by the answer it explains.

        >>> AnswerKey().read_by_teacher("2.1", "1")
        ['обидва способи дають ту саму матрицю', 'матриця ортогональна']
        >>> AnswerKey().read_by_teacher("4.3", "1")[0]  # doctest: +ELLIPSIS
        'пояснення, чому так змінюється ...'
        >>> AnswerKey().read_by_teacher("1.1", "earth")
        []
        """
        solved = self._variant(task, variant)
        checkable = {id(a) for a in solved.checkable}
        captions = {a.name: a.caption for a in solved.answers}
        phrases = []
        for a in solved.answers:
            if id(a) in checkable:
                continue
            base = a.name.removesuffix("_reason")
            if base != a.name and base in captions:
                phrases.append(f"пояснення, чому так змінюється {captions[base]}")
            else:
                phrases.append(a.caption)
        return phrases

    def find(self, task, variant: str, quantity: str) -> Answer | None:
        """The checkable answer ``quantity`` names — its name (``f``, ``dcm[1, 2]``), its caption, or its words or
        symbol where they are unique — or None."""
        lookup = self._variant(task, variant).lookup
        return lookup.get(name_key(quantity)) or lookup.get(norm(quantity))

    def answer(self, task, variant, quantity: str) -> Answer:
        """The checkable answer named ``quantity`` (its name: ``f``, ``dcm[1, 2]``), or a clear error.

        Raises
        ------
        ValueError
            If there is no such answer, or it is a free-text answer the self-check cannot judge.
        TypeError
            If ``quantity`` is not a string.
        """
        task = self.task(task)
        if not isinstance(quantity, str):
            raise TypeError(
                f"the answer's name must be a string such as 'f' or 'dcm[1,2]' (checkable_answers lists them), "
                f"got {type(quantity).__name__} {quantity!r:.80}"
            )
        answers = self.answers(task, variant)
        wanted = name_key(quantity)  # «dcm[1, 2]» is dcm[1,2]
        for a in answers:
            if a.name == quantity or name_key(a.name) == wanted:
                if not is_checkable(a):
                    raise ValueError(
                        f"answer {a.name!r} of task {task.id} is free text; the self-check cannot judge it "
                        "(compare with the worked solution)"
                    )
                return a
        names = ", ".join(a.name for a in answers if is_checkable(a))
        raise ValueError(f"task {task.id} has no answer {quantity[:80]!r}; answers: {names}")

    def judge(
        self, task, variant, answer: Answer, typed: str, *, significant: int = DEFAULT_SIGNIFICANT
    ) -> CheckResult:
        """The verdict on ``typed`` for ``answer`` (:func:`~gyrolab.teach.typed.judge.judge_answer`), remembered."""
        task = self.task(task)
        variant = task.check_variant(variant)
        solved = self._variant(task, variant)
        if not isinstance(typed, str) or not isinstance(significant, int):  # the judge refuses them, with its message
            return judge_answer(answer, typed, symbols=solved.symbols, significant=significant, others=solved.answers)
        memo = (task.id, variant, answer.name, typed, significant)
        if memo not in self._judged:
            self._judged[memo] = judge_answer(
                answer, typed, symbols=solved.symbols, significant=significant, others=solved.answers
            )
        return self._judged[memo]


# --------------------------------------------------------------------- one question, one key of its own


def checkable_answers(task, variant) -> list[Answer]:
    """The answers of one variant that the self-check can judge (a caller asking again keeps an :class:`AnswerKey`).

    >>> [a.name for a in checkable_answers("2.10", "1")]
    ['direction', 'M']
    """
    return AnswerKey().checkable(task, variant)


def find_answer(task, variant, quantity: str) -> Answer:
    """The checkable answer ``quantity`` of one variant (:meth:`AnswerKey.answer`).

    >>> find_answer("2.1", "1", "dcm[4,1]")
    Traceback (most recent call last):
    ...
    ValueError: task 2.1 has no answer 'dcm[4,1]'; answers: dcm[1,1], dcm[1,2], dcm[1,3], dcm[2,1], dcm[2,2], dcm[2,3],
    dcm[3,1], dcm[3,2], dcm[3,3]
    """
    return AnswerKey().answer(task, variant, quantity)


def check_answer(task_id, variant, quantity: str, text: str, *, significant: int = DEFAULT_SIGNIFICANT) -> CheckResult:
    """Judge what a student typed for one answer of one variant.

    Parameters
    ----------
    task_id : str or Task
        The book's task number (``"2.12"``).
    variant : str or int
        The variant (id or label, as :meth:`Task.check_variant` accepts).
    quantity : str
        The answer's name: a quantity (``"f"``) or a symbolic element (``"dcm[1,2]"``);
        :func:`checkable_answers` lists them.
    text : str
        What the student typed.
    significant : int
        Significant digits required where the book prints no answer.

    Returns
    -------
    CheckResult
        Whatever the text, within a fraction of a second: what is too long or too costly
        to judge is ``unreadable``, with the limit named.

    Raises
    ------
    ValueError
        For an unknown task, variant or answer (what the student typed never raises).
    TypeError
        For a task, variant or answer name of another type than those above, or a typed answer that is no string.

    Examples
    --------
    >>> check_answer("2.13", "1", "omega_pr", "263 °/год").ok
    True
    >>> check_answer("2.13", "1", "omega_pr", "262 °/год").status
    <Verdict.BOOK_ERRATUM: 'book_erratum'>
    >>> print(check_answer("2.16", "1", "T_nut", "159 діб").message)
    Правильно (точність — 3 значущі цифри).
    >>> check_answer("2.16", "1", "T_nut", "158 діб").status, check_answer("2.16", "1", "T_nut", "0,4 р.").status
    (<Verdict.WRONG: 'wrong'>, <Verdict.IMPRECISE: 'imprecise'>)
    >>> print(check_answer("2.12", "1", "f", "833 Гц**9**9**9").message)
    Не вдалося прочитати відповідь: степінь у показнику степеня не дозволено («Гц**9**9**9»).
    """
    check_significant(significant)
    key = AnswerKey()
    answer = key.answer(task_id, variant, quantity)
    return key.judge(task_id, variant, answer, text, significant=significant)
