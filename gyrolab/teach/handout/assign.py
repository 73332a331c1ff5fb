"""Variants for a group of students: a deterministic, balanced assignment.

For each task the students, in list order (:mod:`gyrolab.teach.formats.group`), take the variants
of a fresh random permutation of the task's variants, block after block (a block never
starts with the variant that ended the previous one).  Hence the counts of a task's
variants differ by at most 1, and two neighbours in the list never share a variant when
the task has two or more.  Each task draws from its own ``random.Random`` seeded by the
seed and the task number, so the same group, tasks and seed always give the same
assignment, and adding a task does not change the variants of the others.  The work is
linear in the group's size.

What is written for the students and the teacher is elsewhere: the sheets in
:mod:`gyrolab.teach.handout.sheets`, the personal notebooks in :mod:`gyrolab.teach.handout.personal`, the answer
key in :mod:`gyrolab.teach.handout.key`, the two folders in :mod:`gyrolab.teach.handout.folder`.
An :class:`~gyrolab.teach.typed.key.AnswerKey` is what they share: each (task, variant) pair solved once, however
many students have it.  :meth:`Assignment.record` is the teacher's record of the assignment in the format of
:mod:`gyrolab.teach.formats.practical` (what ``grade`` reads back).  An assignment is handed out for practice (with
the self-check, the default) or as a test (``mode="test"``: the personal notebooks have answer cells and no
self-check, :mod:`gyrolab.teach.handout.personal`); the variants do not depend on the mode.  With ``fresh=True``
(``assign --fresh-variants``) a task with numeric data gives each student a variant of their own, built on the
variant this rule gives them (:mod:`gyrolab.teach.handout.fresh`): :attr:`Assignment.tasks` are then the tasks with
those variants added (:func:`gyrolab.teach.typed.fresh.extend_task`), and the record keeps each one's data.

Examples
--------
>>> from gyrolab.teach.formats.group import parse_group
>>> group = parse_group("name,id\\nІваненко Іван,KV-01\\nПетренко Ольга,KV-02\\nСидоренко Марко,KV-03\\n")
>>> a = assign_variants(group, ["1.1", "2.12"], seed=7)
>>> [a.variant(i, "2.12") for i in range(3)] == [a.variant(i, "2.12") for i in range(3)]
True
>>> len({a.variant(i, "1.1") for i in range(3)})
3
>>> a.record()["students"][0] == {"number": 1, "id": "KV-01", "name": "Іваненко Іван",
...                               "variants": {"1.1": a.variant(0, "1.1"), "2.12": a.variant(0, "2.12")}}
True
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from gyrolab.core.notation.tex import plain_text
from gyrolab.core.task import Task
from gyrolab.course.registry import all_tasks
from gyrolab.teach.formats.group import EmptyGroupError, Student
from gyrolab.teach.formats.practical import FORMAT, MODES, check_assignment, seal
from gyrolab.teach.handout.fresh import drawn_variants, has_fresh
from gyrolab.teach.typed.fresh import FreshVariant, extend_task

__all__ = [
    "Assignment",
    "assign_variants",
    "find_task",
    "find_variant",
    "variant_name",
    "choices_text",
    "starred_note",
]


# --------------------------------------------------------------------- tasks and variants, as a teacher names them


def _ranges(ids) -> str:
    """Task numbers as ranges of consecutive numbers in a chapter: ``1.1–1.5, 2.1–2.16, 4.1``."""
    runs: list[list[tuple[int, int]]] = []
    for chapter, number in sorted(tuple(int(x) for x in i.split(".")) for i in ids):
        if runs and runs[-1][-1][0] == chapter and runs[-1][-1][1] == number - 1:
            runs[-1].append((chapter, number))
        else:
            runs.append([(chapter, number)])
    return ", ".join(
        f"{a}.{b}" if len(run) == 1 else f"{a}.{b}–{c}.{d}" for run in runs for (a, b), (c, d) in [(run[0], run[-1])]
    )


def starred_note() -> str:
    """Why the book's starred tasks 4.19*, 4.20* are not among the tasks (they are qualitative, without variants): a
    sentence, or ``""`` when none is missing."""
    from gyrolab.course.confirmations.chapter4 import TASK_IDS  # deferred: only an unknown task's message needs it

    known = {t.id for t in all_tasks()}
    missing = [t for t in TASK_IDS if t not in known]
    if not missing:
        return ""
    listed = " і ".join(", ".join(f"{t}*" for t in missing).rsplit(", ", 1))
    return (
        f" Задачі {listed} — якісні: їх розв’язано в розділі 4 книжки виведенням і моделюванням, варіантів і "
        "числових відповідей вони не мають."
    )


def find_task(task_id: str):
    """The task with the number ``task_id``, or a ``ValueError`` in Ukrainian naming the tasks there are.

    >>> find_task("2.12").id
    '2.12'
    >>> find_task("9.9")
    Traceback (most recent call last):
    ...
    ValueError: невідома задача «9.9»; є задачі 1.1–1.5, 2.1–2.16, 3.1–3.6, 4.1–4.18, 5.1–5.4. Задачі 4.19* і 4.20* —
    якісні: їх розв’язано в розділі 4 книжки виведенням і моделюванням, варіантів і числових відповідей вони не мають.
    """
    key = str(task_id).strip()
    for task in all_tasks():
        if task.id == key:
            return task
    shown = " ".join(str(task_id).split())[:40]
    raise ValueError(f"невідома задача «{shown}»; є задачі {_ranges(t.id for t in all_tasks())}.{starred_note()}")


def choices_text(task) -> str:
    """The variants of ``task`` as one names them to ``--variant``: ``1, 2, …`` or «Меркурій, Венера, …»."""
    return ", ".join(variant_name(task, v) for v in task.variants)


def find_variant(task, text: str) -> str:
    """The variant of ``task`` that ``text`` names (its number or its name), or a ``ValueError`` in Ukrainian.

    >>> find_variant(find_task("1.1"), "Земля"), find_variant(find_task("2.12"), " 3 ")
    ('earth', '3')
    >>> find_variant(find_task("2.12"), "99")
    Traceback (most recent call last):
    ...
    ValueError: у задачі 2.12 немає варіанта «99»; є: 1, 2, 3, 4, 5, 6, 7, 8, 9
    """
    try:
        return task.check_variant(text)
    except ValueError:
        shown = " ".join(str(text).split())[:40]
        raise ValueError(f"у задачі {task.id} немає варіанта «{shown}»; є: {choices_text(task)}") from None


def variant_name(task, variant: str) -> str:
    """A variant as ``list`` shows it and ``--variant`` takes it: its number (``7``, ``4: Земля, n = 60 000 об/хв``)
    or its name (``Меркурій``, ``єдиний варіант``), never an internal id (``mercury``) unless two variants share
    a name.

    >>> [variant_name(find_task(t), v) for t, v in (("2.12", "7"), ("1.1", "mercury"), ("2.14", "1"))]
    ['7', 'Меркурій', 'єдиний варіант']
    """
    label = task.variant_labels.get(variant, variant)
    labels = [task.variant_labels.get(v, v).casefold() for v in task.variants]
    if variant.isdigit() and label == f"варіант {variant}":
        return variant
    if variant.isdigit() or labels.count(label.casefold()) == 1:
        return plain_text(label) if variant.isdigit() else label  # a name is typed as it is written
    return variant


# --------------------------------------------------------------------- the assignment


def variant_column(variants, n: int, rng: random.Random) -> list[str]:
    """Variants for ``n`` students in list order: blocks of random permutations, no equal neighbours.

    Every full block holds each variant once, and the last, partial block at most once,
    so the counts differ by at most 1.

    >>> variant_column(["a", "b"], 5, random.Random(0)) in (list("ababa"), list("babab"))
    True
    >>> variant_column(["only"], 3, random.Random(0))
    ['only', 'only', 'only']
    """
    variants = list(variants)
    if not variants:
        raise ValueError("у задачі немає жодного варіанта")
    column: list[str] = []
    while len(column) < n:
        block = variants[:]
        rng.shuffle(block)
        if column and len(block) > 1 and block[0] == column[-1]:
            j = rng.randrange(1, len(block))
            block[0], block[j] = block[j], block[0]
        column.extend(block)
    return column[:n]


def _task_rng(seed, task_id: str) -> random.Random:
    """One generator per task: the same seed gives each task its own, reproducible sequence."""
    return random.Random(f"gyrolab-assign/{seed}/{task_id}")


@dataclass(frozen=True)
class Assignment:
    """Who does which variant: ``table[i][j]`` is the variant of student ``i`` for task ``j``."""

    students: tuple[Student, ...]
    tasks: tuple[Task, ...]
    seed: object
    table: tuple[tuple[str, ...], ...]
    group: str = ""  # the group's name in the teacher's words (the group file's name), recorded for grade
    mode: str = "practice"
    #: False: the self-check and the feedback name no slip, only the verdict (``assign --no-hints``).
    hints: bool = True
    #: ``assign --fresh-variants``: each task's fresh variants by id (:mod:`gyrolab.teach.handout.fresh`; a task
    #: whose variants are the book's only has none); None for an assignment of the book's variants.
    fresh: dict[str, dict[str, FreshVariant]] | None = None
    #: The solution and the answers each fresh variant was checked with when drawn, by (task id, variant id): what
    #: the assignment's answer key starts from (:class:`gyrolab.teach.typed.key.AnswerKey`), not solving them again.
    #: Not part of the assignment (its record, its equality): the same variants solve to the same.
    solved: dict = field(default=None, compare=False, repr=False)

    def task_index(self, task_id: str) -> int:
        for j, t in enumerate(self.tasks):
            if t.id == str(task_id).strip():
                return j
        raise ValueError(
            f"задачі «{str(task_id)[:40]}» у цьому завданні немає; є {', '.join(t.id for t in self.tasks)}"
        )

    def variant(self, student: int, task_id: str) -> str:
        """The variant of student number ``student`` (0-based, list order) for task ``task_id``."""
        return self.table[student][self.task_index(task_id)]

    def pairs(self, student: int):
        """(task, variant) for every task of the assignment, for one student."""
        return list(zip(self.tasks, self.table[student]))

    def record(self) -> dict:
        """The teacher's record of this assignment, checked (:func:`gyrolab.teach.formats.practical.check_assignment`).

        ``{"format": 1, "id": …, "seed": 7, "tasks": ["1.1", …], "students": [{"number": 1, "id": "KV-01",
        "name": "…", "variants": {"1.1": "earth", …}}, …]}``: ``number`` is the place in the group list,
        ``id`` and ``name`` are as in the list (``""`` without that column), and ``id`` of the record is
        :func:`~gyrolab.teach.formats.practical.assignment_id` (its seed and tasks), ``digest`` one of the whole record.

        Raises
        ------
        TypeError
            If the seed is neither an integer nor a string (the record is JSON).
        gyrolab.teach.formats.practical.SubmissionError
            If the record breaks its format (a name longer than the format allows, …); the message names the field.
        """
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, str)):
            raise TypeError(
                "the seed of a recorded assignment must be an integer or a string, got "
                f"{type(self.seed).__name__} {self.seed!r:.80}"
            )
        record = {
            "format": FORMAT,
            "seed": self.seed,
            "tasks": [t.id for t in self.tasks],
            "students": [
                {"number": k, "id": s.id, "name": s.name, "variants": dict(zip((t.id for t in self.tasks), row))}
                for k, (s, row) in enumerate(zip(self.students, self.table), start=1)
            ],
        }
        if self.group:
            record["group"] = self.group
        if self.mode != "practice":  # a practice record is as it was before tests existed (same id, same digest)
            record["mode"] = self.mode
        if not self.hints:  # a record with hints is as it was before the switch existed
            record["hints"] = False
        if self.fresh is not None:  # each fresh variant with its base and its data: grade solves it from here
            record["fresh"] = {
                t: {i: v.record() for i, v in variants.items()} for t, variants in self.fresh.items() if variants
            }
        return check_assignment(seal(record))


def _resolve_tasks(tasks) -> tuple[Task, ...]:
    resolved = tuple(t if isinstance(t, Task) else find_task(t) for t in tasks)
    if not resolved:
        raise ValueError("не названо жодної задачі")
    ids = [t.id for t in resolved]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise ValueError(f"задачу {', '.join(duplicates)} названо двічі")
    return resolved


def assign_variants(
    students, tasks, seed, group: str = "", mode: str = "practice", hints: bool = True, fresh: bool = False
) -> Assignment:
    """Give each student one variant of each task (see the module docstring for the rule).

    Parameters
    ----------
    students : sequence of Student
        The group in list order (:func:`gyrolab.teach.formats.group.read_group`).
    tasks : sequence of str or Task
        Task numbers (``"2.12"``) or tasks.
    seed : int or str
        The seed; the same inputs and seed give the same assignment.
    group : str
        The group's name (``assign`` takes the group file's name), kept in the record for the gradebook.
    mode : str
        ``"practice"`` (personal notebooks with the self-check) or ``"test"`` (answer cells, no self-check).
    hints : bool
        False: the self-check and the feedback say the verdict only, never the slip
        (:mod:`gyrolab.teach.typed.slips`); the gradebook's group page still counts the slips for the teacher.
    fresh : bool
        True (``assign --fresh-variants``): for every task with numeric data to draw, each student gets a variant of
        their own, «фk» for student k, built on the variant the balanced rule gives them
        (:func:`gyrolab.teach.handout.fresh.fresh_variants`); the other tasks keep the book's variants.

    Raises
    ------
    EmptyGroupError
        If there are no students.
    ValueError
        For an unknown or repeated task.
    """
    if not isinstance(hints, bool):
        raise TypeError(f"hints must be True or False, got {type(hints).__name__} {hints!r:.80}")
    if mode not in MODES:
        raise ValueError(
            f"режим «{str(mode)[:40]}» невідомий: має бути practice (з самоперевіркою) або test (контрольна)"
        )
    students = tuple(students)
    if not students:
        raise EmptyGroupError("у списку групи немає студентів")
    resolved = _resolve_tasks(tasks)
    if not isinstance(fresh, bool):
        raise TypeError(f"fresh must be True or False, got {type(fresh).__name__} {fresh!r:.80}")
    columns = [variant_column(t.variants, len(students), _task_rng(seed, t.id)) for t in resolved]
    drawn: dict[str, dict[str, FreshVariant]] | None = None
    solved = None
    if fresh:
        drawn, extended, solved = {}, [], {}
        for j, task in enumerate(resolved):
            if has_fresh(task):
                variants = []
                for variant, solution, answers in drawn_variants(task, columns[j], seed):
                    variants.append(variant)
                    solved[task.id, variant.id] = (solution, answers)
                drawn[task.id] = {v.id: v for v in variants}
                columns[j] = [v.id for v in variants]
                task = extend_task(task, variants)
            extended.append(task)
        resolved = tuple(extended)
    table = tuple(zip(*columns))
    return Assignment(students, resolved, seed, table, str(group).strip()[:80], mode, hints, drawn, solved)
