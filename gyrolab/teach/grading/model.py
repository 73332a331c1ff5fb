"""The gradebook: a verdict per answer, a grade per task and per student, and the problems met.

:mod:`gyrolab.teach.grading.grade` fills it, :mod:`gyrolab.teach.grading.gradebook` writes it out.

Examples
--------
>>> v = AnswerGrade("f", "частота f, Гц", "right")
>>> TaskGrade("2.12", "Гіроскоп", "1", "варіант 1", (v, AnswerGrade("T", "період T, с", "missing"))).points
1
>>> v.status.word
'правильно'
>>> Problems().done()
()
"""

from __future__ import annotations

from dataclasses import dataclass

from gyrolab.core.notation.words import counted
from gyrolab.teach.formats.group import student_label
from gyrolab.teach.typed.verdict import Verdict

__all__ = ["Problem", "Problems", "AnswerGrade", "TaskGrade", "StudentGrade", "Gradebook"]

#: Problems reported for one file at most; the rest are counted in one more line.
MAX_PROBLEMS_PER_FILE = 20


@dataclass(frozen=True)
class Problem:
    """A file (or a part of one) that was not graded, or not all of it: ``source`` as shown, ``reason`` in Ukrainian."""

    source: str
    reason: str

    def line(self) -> str:
        return f"{self.source}: {self.reason}"


@dataclass(frozen=True)
class AnswerGrade:
    """One answer of a student's variant: its caption, the verdict (:class:`~gyrolab.teach.typed.verdict.Verdict`:
    the judge's, or ``missing``), the check's message, what was typed, and where."""

    name: str
    caption: str
    status: Verdict
    message: str = ""
    typed: str = ""
    source: str = ""
    attempts: int | None = None  # the self-check's count of attempts; None in a notebook from before it was counted
    slip: str = ""  # the slip the judge named, the teacher's label (gyrolab.teach.typed.slips.Slip.label), or ""

    def __post_init__(self):
        object.__setattr__(self, "status", Verdict(self.status))  # a verdict of the one list, or ValueError

    @property
    def points(self) -> int:
        return 1 if self.status == "right" else 0


@dataclass(frozen=True)
class TaskGrade:
    """A student's task: the variant and a verdict per checkable answer."""

    task: str
    title: str
    variant: str
    variant_label: str
    verdicts: tuple[AnswerGrade, ...]
    #: What the task asks that no typed answer checks (a procedure, an explanation): the teacher grades it from the
    #: student's work (:meth:`gyrolab.teach.typed.key.AnswerKey.read_by_teacher`).
    by_teacher: tuple[str, ...] = ()

    @property
    def points(self) -> int:
        return sum(v.points for v in self.verdicts)

    @property
    def maximum(self) -> int:
        return len(self.verdicts)


@dataclass(frozen=True)
class StudentGrade:
    """A student of the assignment (every one, submitted or not), with a :class:`TaskGrade` per assigned task."""

    number: int
    id: str
    name: str
    tasks: tuple[TaskGrade, ...]
    sources: tuple[str, ...]

    @property
    def label(self) -> str:
        return student_label(self.name, self.id)

    @property
    def total(self) -> int:
        return sum(t.points for t in self.tasks)

    @property
    def maximum(self) -> int:
        return sum(t.maximum for t in self.tasks)

    @property
    def submitted(self) -> bool:
        """Whether the student handed in anything: at least one typed answer graded (an empty notebook is not)."""
        return any(v.typed for t in self.tasks for v in t.verdicts)


@dataclass(frozen=True)
class Gradebook:
    """The graded assignment: its id and tasks, every student in list order, and the problems met; the personal
    notebooks of the assignment read (``notebooks``), how many of them were graded for nobody (``held``: a conflict of
    owners, or the teacher's ``--owner …=-``) and how many of the others hold an answer (``answered``); the group's
    name, when the record has one; and the Moodle participants the submissions came from
    (``participants``: (student number, Moodle's full name, participant id)), to send the feedback back."""

    assignment: str
    tasks: tuple[str, ...]
    students: tuple[StudentGrade, ...]
    problems: tuple[Problem, ...]
    notebooks: int = 0
    answered: int = 0
    held: int = 0
    group: str = ""
    participants: tuple[tuple[int, str, str], ...] = ()
    #: ``"practice"`` (personal notebooks with the self-check) or ``"test"`` (answer cells, no self-check).
    mode: str = "practice"
    #: False where the teacher switched the slips' hints off (``assign --no-hints``): the feedback says verdicts only.
    hints: bool = True
    #: True for Moodle's team submissions (``grade --teams``): its folders are the teams', not the members'.
    teams: bool = False


class Problems:
    """The problems of a run, at most :data:`MAX_PROBLEMS_PER_FILE` per file (then one line counts the rest)."""

    def __init__(self):
        self.items: list[Problem] = []
        self._count: dict[str, int] = {}

    def add(self, source: str, reason: str) -> None:
        n = self._count[source] = self._count.get(source, 0) + 1
        if n <= MAX_PROBLEMS_PER_FILE:
            self.items.append(Problem(source, reason))

    def done(self) -> tuple[Problem, ...]:
        more = [
            Problem(s, f"і ще {counted(n - MAX_PROBLEMS_PER_FILE, 'проблема')} у цьому файлі")
            for s, n in self._count.items()
            if n > MAX_PROBLEMS_PER_FILE
        ]
        return tuple(self.items + more)
