"""Personal notebooks: one per student and chapter, holding that student's tasks, data, work cells and self-checks.

``assign`` writes ``для_студентів/NN_<student>/chapterN.ipynb`` for every chapter that holds one of the
student's tasks (:mod:`gyrolab.teach.handout.folder`).  A personal notebook holds, in this order:

* **the title** (markdown): the chapter, the student (name and ID as in the group list), the tasks of the
  chapter with the student's variants, and what to do — run the preparation cell, work in the empty cells,
  check the answers with the self-check, save the notebook (Ctrl+S) and hand in the ``.ipynb`` file;
* **the preparation** (code): ``from gyrolab.core.units import Q_`` and ``from gyrolab.teach.selfcheck import
  self_check``;
* for each of the student's tasks of the chapter, in the order of their numbers:

  - **the task** (markdown): its number and title, its statement as the chapter notebook words it
    (:mod:`gyrolab.teach.handout.statements`), the student's variant and the quantities to find (as on the sheet: a list
    under
    «Шукані величини»);
  - **the given data** (code), when the task has numerical data: one variable per datum, a pint quantity in
    the unit the sheet shows (``J = Q_(0.0005, "kg*m^2")``) or a plain number for a ratio, each with a
    Ukrainian comment naming the datum and giving its value as the sheet writes it (decimal comma, ·10ⁿ,
    thousands grouped, Ukrainian units: :func:`gyrolab.teach.handout.sheets.given_quantity`);
  - **«Ваш розв'язок»** (markdown) over two empty code cells, the student's own (ordinary cells: no
    metadata, no tags);
  - **the self-check** (a markdown hint, then the code cell
    ``self_check("2.12", variant="3", fixed=True, notebook="chapter2.ipynb")``), when the self-check can judge an
    answer of the task (the equations of 3.4–3.5 it cannot: the hint then says the teacher checks them).

**A test** (an assignment with ``mode="test"``, ``assign --mode test``) has notebooks that need nothing but Python
and Jupyter (a department's JupyterHub, Colab, any computer): no preparation cell and no self-check, nothing of
gyrolab imported.  The given data are plain numbers in the unit the sheet shows, named in the comment
(``J = 0.0005  # осьовий момент інерції: 5·10⁻⁴ кг·м²``); after the work cells, a hint and one **answer cell** per
quantity to find (markdown: a bold prompt, then «…» for the student to replace), with ``metadata["gyrolab"] =
{"role": "answer", "task": …, "variant": …, "answer": <the answer's name>, "prompt": <the prompt>}``.  ``grade``
reads them as text (:func:`gyrolab.teach.formats.practical.answer_cell_records`) and judges them as it judges the
self-check's records; the notebook's metadata carry ``"mode": "test"``.

No cell has an output.  Each generated cell carries ``metadata["gyrolab"] = {"role": …, "task": …, "variant": …}``
(``role``: ``title``, ``setup``, ``task``, ``given``, ``work``, ``check-hint``, ``check``; the given-data cell also
lists its data: ``"given": [{"name": "J", "symbol": "J", "value": 0.0005, "unit": "kg*m^2"}, …]``), and the
notebook's ``metadata["gyrolab"]`` says whose it is (the format of :mod:`gyrolab.teach.formats.practical`).  Cell ids
are fixed (``task-2-12``, …): the same assignment always gives the same bytes.

The statements and chapter titles are the ones the package ships (:mod:`gyrolab.teach.handout.statements`: each
marked in its chapter notebook's prose), or read from the chapter notebooks in ``book_dir``.  A task without a marked
statement has the sheet's: its title, variant and what to find.
:meth:`PersonalNotebooks.check_leaks` is the guard: every (task, variant) block of an assignment is searched for
the tasks' answers with :func:`gyrolab.teach.passes.leaks.leaks`, and ``assign`` writes nothing if one is found.

Examples
--------
>>> from gyrolab.teach.handout.assign import assign_variants
>>> from gyrolab.teach.formats.group import parse_group
>>> a = assign_variants(parse_group("name,id\\nКоваль Анна,KV-01\\n"), ["2.12", "1.3"], seed=1)
>>> books = PersonalNotebooks(a, a.record()["id"])
>>> books.chapters(0)
[1, 2]
>>> nb = books.notebook(0, 2)
>>> nb.metadata["gyrolab"]["student"], nb.metadata["gyrolab"]["tasks"] == {"2.12": a.variant(0, "2.12")}
({'number': 1, 'id': 'KV-01', 'name': 'Коваль Анна'}, True)
>>> [c.metadata.get("gyrolab", {}).get("role", "(student)") for c in nb.cells]
['title', 'setup', 'task', 'given', 'work', '(student)', '(student)', 'check-hint', 'check']
>>> print(nb.cells[3].source.splitlines()[1])
J = Q_(0.0005, "kg*m^2")  # осьовий момент інерції: 5·10⁻⁴\xa0кг·м²
>>> nb.cells[
...     -1
... ].source == f'self_check("2.12", variant="{a.variant(0, "2.12")}", fixed=True, notebook="chapter2.ipynb")'
True
"""

from __future__ import annotations

import ast
import functools
import json
import keyword
import math
import re
import unicodedata

import nbformat
import pint
import sympy as sp
from nbformat.notebooknode import NotebookNode

from gyrolab.core.invariants import check
from gyrolab.core.notation.numbers import reader_quantity
from gyrolab.core.notation.tex import plain_text
from gyrolab.core.task import Given, Solution, Task
from gyrolab.core.units import ureg
from gyrolab.mechanics.rotations import AXIS_NAMES, FRAME_NAMES, RotationSequence
from gyrolab.present.captions import variant_label, variant_phrase, variant_value
from gyrolab.present.kinematics_views import sequence_latex
from gyrolab.teach.formats.documents import COURSE_UK, markdown_escape, student_fields
from gyrolab.teach.formats.ipynb import (
    cell_text,
    cells_shape,
    fill_lines,
    fill_text,
    metadata_text,
    notebook_text,
    valid_cells,
)
from gyrolab.teach.formats.practical import ANSWER_PLACEHOLDER, FORMAT, NOTEBOOK_KEY
from gyrolab.teach.handout.assign import Assignment
from gyrolab.teach.handout.guide import student_guide
from gyrolab.teach.handout.sheets import given_quantity, to_find
from gyrolab.teach.handout.statements import read_book, shipped
from gyrolab.teach.passes.leaks import answer_string_sets, answers_strings, leaks, leaks_of, leaks_text
from gyrolab.teach.typed.fresh import is_fresh
from gyrolab.teach.typed.key import AnswerKey

__all__ = ["PersonalNotebooks", "personal_notebook", "notebook_name"]

#: The preparation cell: what the given data and the self-check need.
SETUP_SOURCE = (
    "# Підготовка: виконайте цю клітинку першою (і знову після перезапуску ядра).\n"
    "try:\n"
    '    from gyrolab.core.units import Q_  # величина з одиницею: Q_(1.5, "m")\n'
    "    from gyrolab.teach.selfcheck import self_check  # самоперевірка відповідей\n"
    "except ModuleNotFoundError as missing:\n"
    '    if not (missing.name or "").startswith("gyrolab"):\n'
    "        raise\n"
    "    raise ModuleNotFoundError(\n"
    '        "У цьому ядрі немає бібліотеки практикуму gyrolab: відкрийте свою теку командою "\n'
    '        "«python -m gyrolab lab ТЕКА» із середовища практикуму (як — у першій клітинці блокнота)."\n'
    "    ) from None"
)
_SETUP_CELL = nbformat.v4.new_code_cell(SETUP_SOURCE, id="setup", metadata={NOTEBOOK_KEY: {"role": "setup"}})
_SETUP_TEXT = cell_text(_SETUP_CELL)
#: Names the preparation cell defines: no given datum may take them.
_RESERVED = frozenset({"Q_", "self_check"})
#: The roles of a fresh block's cells that hold its data (the given data, the self-check's call): not searched for
#: leaks, since they hold nothing but the variant's data.
FRESH_DATA = ("given", "check")
_KERNELSPEC = {"display_name": "Python 3", "language": "python", "name": "python3"}


def notebook_name(chapter: int) -> str:
    """The file name of a chapter's personal notebook: ``chapter2.ipynb``.

    >>> notebook_name(2)
    'chapter2.ipynb'
    """
    if isinstance(chapter, bool) or not isinstance(chapter, int) or chapter < 1:
        raise ValueError(f"a chapter is a positive integer, got {chapter!r:.40}")
    return f"chapter{chapter}.ipynb"


# --------------------------------------------------------------------- the given data


def python_name(symbol: str) -> str:
    r"""A given datum's symbol as a Python name: ``J_e`` stays, ``\rho_{\text{Земля}}`` → ``rho_Земля``.

    >>> python_name("g_{\\text{Місяць}}"), python_name("Delta_t"), python_name("\\omega_{\\text{Земля}}")
    ('g_Місяць', 'Delta_t', 'omega_Земля')

    Raises
    ------
    InvariantError
        If nothing usable is left, or the name is a keyword or one the preparation cell defines.
    """
    text = re.sub(r"\\(?:text|mathrm)\{([^}]*)\}", r"\1", symbol)
    text = re.sub(r"\\([A-Za-z]+)", r"\1", text)
    text = re.sub(r"[{}\s]", "", text)
    name = unicodedata.normalize("NFKC", re.sub(r"\W+", "_", text).strip("_"))
    check(
        name.isidentifier() and not keyword.iskeyword(name) and name not in _RESERVED,
        f"the given datum {symbol!r} has no usable Python name (got {name!r})",
    )
    return name


def _literal(x: float) -> str:
    """The shortest Python float literal within 1e-14 of ``x`` (no conversion noise: 0.0005,
    not 0.0005000000000000001)."""
    check(math.isfinite(x), f"a given datum is not finite: {x!r}")
    for digits in range(1, 18):
        text = f"{x:.{digits}g}"
        if abs(float(text) - x) <= 1e-14 * abs(x):
            return repr(float(text))
    return repr(x)


@functools.lru_cache(maxsize=None)
def _unit(text: str) -> pint.Unit:
    """A unit's string read once: pint reads a compound one («kg*m^2») anew at each conversion, in tens of µs, and a
    notebook's data are converted to the few units their task shows them in (``q.to(_unit(s))`` is ``q.to(s)``)."""
    return ureg.Unit(text)


def _datum(g: Given) -> dict:
    """One datum as the notebook writes it: name, symbol, the literal, its unit string ("" for a plain number)."""
    unit = g.display_unit or format(g.value.units, "~C")
    q = g.value.to(_unit(unit)) if unit not in ("", "dimensionless") else g.value.to("dimensionless")
    check(
        q.magnitude is not None and not hasattr(q.magnitude, "__len__"), f"the given datum {g.symbol} is not one number"
    )
    plain = q.dimensionless and q.units == ureg.dimensionless
    magnitude = q.magnitude
    if isinstance(magnitude, int) and not isinstance(magnitude, bool):
        literal = str(magnitude)
    else:
        literal = _literal(float(magnitude))
    unit = "" if plain else unit
    if unit:
        check(_unit(unit) == q.units, f"the unit {unit!r} of {g.symbol} does not read back as {q.units}")
    return {
        "name": python_name(g.symbol),
        "symbol": g.symbol,
        "value": ast.literal_eval(literal),
        "unit": unit,
        "literal": literal,
        "caption": " ".join(plain_text(g.description_uk).split()),
        "shown": given_quantity(g),
    }


def task_suffix(task_id: str) -> str:
    """What a datum's name gets when another task of the notebook has a datum of that name: ``_4_1``.

    >>> task_suffix("4.1"), task_suffix("2.12")
    ('_4_1', '_2_12')
    """
    return "_" + task_id.replace(".", "_")


def given_data(solution: Solution) -> list[dict]:
    """The given data of a solved variant as the notebook writes them (name, symbol, the literal, the unit, the
    caption and the sheet's text), named as if the task were alone in its notebook."""
    return [_datum(g) for g in solution.given]


def shared_names(data_by_task: dict[str, list[dict]]) -> dict[str, frozenset[str]]:
    """For each task of one notebook, the names of its data that another task of the notebook gives another value or
    unit: those get the task's suffix (:func:`task_suffix`), so that running a later task's data cell can never change
    what an earlier task's work cell computes with.  A name two tasks give the same quantity (a planet's ``g``) stays.

    >>> g, J1, J2 = ({"name": n, "value": v, "unit": ""} for n, v in [("g", 9.8), ("J", 1), ("J", 2)])
    >>> shared_names({"4.1": [J1, g], "4.9": [J2, g]})
    {'4.1': frozenset({'J'}), '4.9': frozenset({'J'})}
    """
    names = [d["name"] for data in data_by_task.values() for d in data]
    if len(names) == len(set(names)):  # no name given twice (a one-task notebook, most others): nothing can clash
        return {task_id: frozenset() for task_id in data_by_task}
    values: dict[str, set] = {}
    for data in data_by_task.values():
        for d in data:
            values.setdefault(d["name"], set()).add((repr(d["value"]), d["unit"]))
    clashing = {name for name, seen in values.items() if len(seen) > 1}
    return {
        task_id: frozenset(d["name"] for d in data if d["name"] in clashing) for task_id, data in data_by_task.items()
    }


def given_words(solution: Solution) -> str | None:
    r"""What a task without numerical data is given, in words, when its solution says it: the sequence of rotations
    (the book's arrow notation and each rotation's angle and axis); None otherwise.

    >>> from gyrolab import get_task
    >>> words = given_words(get_task("2.1").solve("3"))
    >>> words[:60]
    'послідовність поворотів $S \\xrightarrow[\\xi]{\\alpha} T \\xrig'
    >>> print(words[words.index(":") :].replace(", ", ",\n"))
    : спершу на кут $\alpha$ навколо осі $\xi$,
    далі на кут $\beta$ навколо осі $\eta_1$,
    нарешті на кут $\gamma$ навколо осі $\xi_2$.
    >>> given_words(get_task("4.3").solve(get_task("4.3").variants[0])) is None
    True
    """
    sequence = (solution.symbolic or {}).get("sequence")
    if not isinstance(sequence, RotationSequence):
        return None
    names = (solution.symbolic or {}).get("names", AXIS_NAMES)
    frames = (solution.symbolic or {}).get("frames", FRAME_NAMES)
    steps = [
        f"на кут ${sp.latex(angle)}$ навколо осі ${names[k][axis - 1]}$"
        for k, (axis, angle) in enumerate(zip(sequence.axes, sequence.angles))
    ]
    return (
        f"послідовність поворотів ${sequence_latex(sequence, names, frames)}$: спершу {steps[0]}, далі {steps[1]}, "
        f"нарешті {steps[2]}."
    )


def given_cell(
    solution: Solution, shared: frozenset[str] = frozenset(), data: list[dict] | None = None
) -> tuple[str, list[dict]]:
    """The given-data cell's source and its data (``[{"name", "symbol", "value", "unit"}, …]``; ``unit`` is ``""``
    for a plain number); the names in ``shared`` get the task's suffix (:func:`shared_names`).  ``data`` are the
    solution's :func:`given_data`, when the caller has them already.

    >>> from gyrolab import get_task
    >>> source, data = given_cell(get_task("1.3").solve("solid_ball"))
    >>> print(source.splitlines()[1])
    R = Q_(0.05, "m")  # радіус кулі (колеса): 0,05\xa0м
    >>> data[-1]
    {'name': 'n', 'symbol': 'n', 'value': 1, 'unit': ''}
    >>> source, data = given_cell(get_task("1.3").solve("solid_ball"), frozenset({"R"}))
    >>> print("\\n".join(source.splitlines()[:3]))
    # Дані вашого варіанта (задача 1.3): величини з одиницями, Q_(число, "одиниця").
    # R є й в іншій задачі цього блокнота з іншим значенням, тож тут — R_1_3.
    R_1_3 = Q_(0.05, "m")  # радіус кулі (колеса): 0,05\xa0м
    """
    data = given_data(solution) if data is None else data
    unknown = shared - {d["name"] for d in data}
    check(not unknown, f"task {solution.task_id} has no given datum named {sorted(unknown)}")
    renamed = [d["name"] for d in data if d["name"] in shared]
    suffix = task_suffix(solution.task_id)
    data = [{**d, "name": d["name"] + suffix} if d["name"] in shared else d for d in data]
    names = [d["name"] for d in data]
    check(len(set(names)) == len(names), f"task {solution.task_id}: two given data have one Python name: {names}")
    label = f'Дані вашого варіанта (задача {solution.task_id}): величини з одиницями, Q_(число, "одиниця").'
    lines = [f"# {label}"]
    if renamed:
        lines.append(
            f"# {', '.join(renamed)} є й в іншій задачі цього блокнота з "
            f"{'іншим значенням' if len(renamed) == 1 else 'іншими значеннями'}, тож тут — "
            f"{', '.join(n + suffix for n in renamed)}."
        )
    for d in data:
        value = f"Q_({d['literal']}, {_python_string(d['unit'])})" if d["unit"] else d["literal"]
        lines.append(f"{d['name']} = {value}  # {d['caption']}: {d['shown']}")
    return "\n".join(lines), [{k: d[k] for k in ("name", "symbol", "value", "unit")} for d in data]


def plain_given_cell(
    solution: Solution, shared: frozenset[str] = frozenset(), data: list[dict] | None = None
) -> tuple[str, list[dict]]:
    """The given-data cell of a test's notebook: each datum a plain number in the unit the comment names (nothing to
    import), the names in ``shared`` suffixed as in :func:`given_cell` (``data``: as there).

    >>> from gyrolab import get_task
    >>> source, data = plain_given_cell(get_task("2.12").solve("3"))
    >>> print(source.splitlines()[0]); print(source.splitlines()[3])
    # Дані вашого варіанта (задача 2.12): числа в одиницях, названих у коментарі (без бібліотек).
    n = 20000.0  # частота обертання ротора: 20 000 об/хв
    """
    source, data = given_cell(solution, shared, data)
    label = (
        f"# Дані вашого варіанта (задача {solution.task_id}): числа в одиницях, названих у коментарі (без бібліотек)."
    )
    lines = [label]
    for line in source.splitlines()[1:]:
        if line.startswith("#"):
            lines.append(line)
            continue
        name, rest = line.split(" = ", 1)
        value, comment = rest.split("  # ", 1)
        datum = next(d for d in data if d["name"] == name)
        literal = re.fullmatch(r"Q_\((.*), \"[^\"]*\"\)", value)
        check(literal is not None or not datum["unit"], f"the given datum {name} has no plain literal: {value!r}")
        lines.append(f"{name} = {literal.group(1) if literal else value}  # {comment}")
    return "\n".join(lines), data


def _hint_cell(text: str, task_id: str, role: str, meta: dict) -> dict:
    """A generated markdown cell of a task's block: its id and its role from ``role``."""
    return _new_markdown(text, id=_cell_id(task_id, role), metadata={NOTEBOOK_KEY: {"role": role, **meta}})


def _answer_prompt(task_id: str, caption: str) -> str:
    """The bold prompt of an answer cell: ``**Відповідь до задачі 2.12 — частота нутації (f, Гц):**``."""
    return f"**Відповідь до задачі {task_id} — {markdown_escape(caption)}:**"


def _python_string(text: str) -> str:
    """A double-quoted Python string literal of ``text`` (what the contract's self-check cell spells)."""
    literal = json.dumps(text, ensure_ascii=False)
    check(ast.literal_eval(literal) == text, f"{text!r} has no plain string literal")
    return literal


# --------------------------------------------------------------------- the notebook


def _cell_id(task_id: str, role: str) -> str:
    return f"{role}-{task_id.replace('.', '-')}"


def _new_markdown(source: str, **fields) -> NotebookNode:
    """The cell ``nbformat.v4.new_markdown_cell`` makes, without its validation of the one cell: a task block's cells
    are validated together (:meth:`PersonalNotebooks.block`), against the same definitions."""
    cell = NotebookNode(cell_type="markdown", source=source, metadata=NotebookNode())
    cell.update(fields)
    return cell


def _new_code(source: str, **fields) -> NotebookNode:
    """The cell ``nbformat.v4.new_code_cell`` makes, validated as :func:`_new_markdown`'s."""
    cell = NotebookNode(cell_type="code", metadata=NotebookNode(), execution_count=None, source=source, outputs=[])
    cell.update(fields)
    return cell


#: The title cell's line of the variants (its holed form in a title template is :data:`_TASKS_LINE`).
_TASKS_LABEL = "**Задачі й варіанти:**"
#: The holes of the templates (strings no notebook holds: a NUL starts each).  A title template
#: (:meth:`PersonalNotebooks._title_text`) takes the student's lines at the line :data:`_FIELDS_HOLE` and the variants'
#: words at :data:`_TASKS_HOLE`, which stands in the line :data:`_TASKS_LINE`; a metadata template
#: (:meth:`PersonalNotebooks._metadata_template`) takes the student at :data:`_STUDENT_HOLE` and the variants at
#: :data:`_TASKS_HOLE`.
_FIELDS_HOLE, _TASKS_HOLE, _STUDENT_HOLE = "\x00fields\n", "\x00tasks", "\x00student"
_TASKS_LINE = f"{_TASKS_LABEL} {_TASKS_HOLE}\n"


def _roles(blocks: list[dict]) -> set:
    """The roles of a notebook's task cells (what its title's steps speak of)."""
    return {c["metadata"].get(NOTEBOOK_KEY, {}).get("role") for c in blocks}


def _variant_words(task: Task, variant: str) -> str:
    """``варіант 3``, ``варіант 3 (ξ → η1 → ξ2)``, ``єдиний варіант``, ``варіант «суцільна куля»``."""
    return variant_phrase(variant, variant_label(task, variant))


def _what_to_type(task: Task, variant: str, key: AnswerKey) -> str:
    """What the self-check of a variant takes, in words (``""`` when it can judge nothing); an example number is
    in the unit of the task's first quantity (``1,25 доби`` for a period in days), never one of the answers."""
    answers = key.checkable(task, variant)
    kinds = {a.kind for a in answers}
    units = [a.quantity_unit for a in answers if a.kind == "number" and a.quantity_unit]
    number = f"число з одиницею, напр. «{reader_quantity('1.25', units[0])}»" if units else "число, напр. «0,5»"
    words = [
        w
        for kind, w in (
            ("number", number),
            ("expression", "вираз, напр. «sin(α) cos(β)»"),
            ("text", "слово, як у відповіді практикуму"),
        )
        if kind in kinds
    ]
    return " або ".join(words)


class PersonalNotebooks:
    """The personal notebooks of an assignment; each (task, variant) block is built once.

    Parameters
    ----------
    assignment : Assignment
    assignment_id : str
        The ``id`` of the assignment's record (:meth:`Assignment.record`), written into every notebook.
    key : AnswerKey, optional
        Shared with the sheets and the key, so that each variant is solved once for all.
    statements : dict, optional
        The tasks' statements by task number; by default those of ``book_dir``, or the shipped ones.
    book_dir : str or Path, optional
        Chapter notebooks to read the statements and titles from (:func:`~gyrolab.teach.handout.statements.read_book`);
        by default the package's own (:func:`~gyrolab.teach.handout.statements.shipped`).
    """

    def __init__(
        self,
        assignment: Assignment,
        assignment_id: str,
        key: AnswerKey | None = None,
        statements: dict[str, str] | None = None,
        book_dir=None,
    ):
        if not isinstance(assignment_id, str) or not assignment_id:
            raise ValueError(f"assignment_id must be the record's id (a string), got {assignment_id!r:.40}")
        self.assignment = assignment
        self.assignment_id = assignment_id
        self.key = key or AnswerKey(tasks=assignment.tasks)
        self.book_dir = book_dir
        self._statements = statements
        self._blocks: dict[tuple[str, str], list[dict]] = {}
        self._block_texts: dict[tuple[str, str], list[str]] = {}  # the same blocks as .ipynb text (text())
        self._given: dict[tuple[str, str], list] = {}  # given_data of each (task, variant): the same for every student
        self._variant_words: dict[tuple[str, str], str] = {}  # how the title cells name each book variant
        self._metadata_templates: dict[int, str] = {}  # of each chapter: the notebooks' metadata, student left out
        self._title_templates: dict[tuple, str] = {}  # of each chapter and roles: the title cell, student left out
        self._block_roles: dict[tuple, frozenset] = {}  # the roles of each block's cells (what a title speaks of)
        self._valid_shapes: set[str] = set()  # the cells_shape of the blocks validated (formats.ipynb)
        self._book: dict | None = None
        self.hints = getattr(assignment, "hints", True)  # False: the self-check names no slip (assign --no-hints)
        self.mode = getattr(assignment, "mode", "practice")  # "test": answer cells, no self-check (module docstring)

    # ------------------------------------------------------------ what a student has

    def tasks(self, student: int, chapter: int) -> list[tuple[Task, str]]:
        """(task, variant) of the student's tasks of the chapter, in the order of their numbers."""
        pairs = [(t, v) for t, v in self.assignment.pairs(student) if t.chapter == chapter]
        return sorted(pairs, key=lambda p: tuple(int(x) for x in p[0].id.split(".")))

    def chapters(self, student: int) -> list[int]:
        """The chapters holding one of the student's tasks, in order."""
        return sorted({t.chapter for t, _ in self.assignment.pairs(student)})

    # ------------------------------------------------------------ the cells

    def block(self, task: Task, variant: str, shared: frozenset[str] = frozenset()) -> list[dict]:
        """The cells of one task for one variant (the same for every student with it), the data named ``shared``
        suffixed by the task (:func:`shared_names`); valid cells of the notebook format (checked once for the blocks
        of one shape, :func:`~gyrolab.teach.formats.ipynb.cells_shape`: a fresh variant's block differs from the
        others of its task in its texts only)."""
        key = (task.id, variant, shared)
        if key not in self._blocks:
            cells = self._build_block(task, variant, shared)
            shape = cells_shape(cells)  # a fresh block is its task's other blocks but for its texts: one shape
            if shape not in self._valid_shapes:
                valid_cells(cells)
                self._valid_shapes.add(shape)
            self._blocks[key] = cells
            self._block_roles[key] = frozenset(_roles(cells))
        return self._blocks[key]

    def _shared(self, pairs) -> dict[str, frozenset[str]]:
        """The data names of each (task, variant) of one notebook that another of its tasks gives another value."""
        return shared_names({t.id: self._given_data(t, v) for t, v in pairs})

    def _given_data(self, task: Task, variant: str) -> list[dict]:
        """:func:`given_data` of the variant, made once for its notebooks' names and its given-data cell."""
        if (task.id, variant) not in self._given:
            self._given[task.id, variant] = given_data(self.key.solution(task, variant))
        return self._given[task.id, variant]

    def _build_block(self, task: Task, variant: str, shared: frozenset[str]) -> list[dict]:
        solution, answers = self.key.solution(task, variant), self.key.answers(task, variant)
        meta = {"task": task.id, "variant": variant}
        new_md, new_code = _new_markdown, _new_code
        parts = [f"## Задача {task.id}. {task.title_uk}"]
        statement = self.statement(task)
        if statement:
            parts.append(statement)
        facts = [f"**Варіант:** {markdown_escape(variant_value(variant, variant_label(task, variant)))}"]
        facts.append(
            "**Дано:** дані вашого варіанта — у клітинці коду нижче."
            if solution.given
            else f"**Дано:** {given_words(solution) or 'умова й таблиця варіантів задачі в практикумі.'}"
        )
        if shared:
            renamed = ", ".join(f"`{n}{task_suffix(task.id)}`" for n in sorted(shared))
            facts.append(
                f"Деякі величини цієї задачі є й в іншій задачі блокнота, тож їхні змінні мають приписку задачі: "
                f"{renamed}."
            )
        parts.append("  \n".join(facts))
        find = to_find(task, answers)
        if find:
            parts.append("**Шукані величини:**\n\n" + "\n".join(f"- {markdown_escape(caption)}" for caption in find))
        cells = [
            new_md("\n\n".join(parts), id=_cell_id(task.id, "task"), metadata={NOTEBOOK_KEY: {"role": "task", **meta}})
        ]
        if solution.given:
            cell = plain_given_cell if self.mode == "test" else given_cell
            source, data = cell(solution, shared, self._given_data(task, variant))
            cells.append(
                new_code(
                    source,
                    id=_cell_id(task.id, "given"),
                    metadata={NOTEBOOK_KEY: {"role": "given", **meta, "given": data}},
                )
            )
        read = self.key.read_by_teacher(task, variant)  # a procedure or an explanation no typed answer checks
        by_teacher = f" Це викладач оцінює за вашим розв’язком: {'; '.join(read)}." if read else ""
        cells.append(
            _hint_cell(
                f"**Ваш розв’язок** (задача {task.id}). Пишіть код і пояснення в клітинках нижче; додавайте нові "
                f"клітинки, скільки потрібно (кнопка «+» або клавіша B).{by_teacher}",
                task.id,
                "work",
                meta,
            )
        )
        cells += [new_code("", id=_cell_id(task.id, f"mine{k}")) for k in (1, 2)]
        typed = _what_to_type(task, variant, self.key)
        if self.mode == "test":
            return cells + self._answer_cells(task, variant, typed)
        if typed:
            cells.append(
                _hint_cell(
                    f"**Самоперевірка задачі {task.id}.** Виконайте клітинку нижче, оберіть величину, введіть "
                    f"відповідь ({typed}) і натисніть «Перевірити». Введене зберігається в блокноті: не видаляйте цю "
                    "клітинку.",
                    task.id,
                    "check-hint",
                    meta,
                )
            )
            source = (
                f"self_check({_python_string(task.id)}, variant={_python_string(variant)}, fixed=True, "
                f"notebook={_python_string(notebook_name(task.chapter))}"
                + ("" if self.hints else ", hints=False")
                + self._fresh_argument(task, variant)
                + ")"
            )
            cells.append(
                new_code(
                    source,
                    id=_cell_id(task.id, "check"),
                    metadata={NOTEBOOK_KEY: {"role": "check", **meta}, "deletable": False},
                )
            )
        else:
            cells.append(
                _hint_cell(
                    f"**Перевірка задачі {task.id}.** Самоперевірки для цієї задачі немає: її розв’язок (рівняння) "
                    "перевіряє викладач.",
                    task.id,
                    "check-hint",
                    meta,
                )
            )
        return cells

    def _fresh_argument(self, task: Task, variant: str) -> str:
        """``, fresh={…}`` — the data of a fresh variant as its record keeps them, for the self-check to judge it in
        the student's kernel (a Python literal: JSON's strings and numbers are Python's too) — or ``""``."""
        fresh = (getattr(self.assignment, "fresh", None) or {}).get(task.id, {})
        if variant not in fresh:
            return ""
        return ", fresh=" + json.dumps(fresh[variant].record(), ensure_ascii=False)

    def _answer_cells(self, task: Task, variant: str, typed: str) -> list[dict]:
        """A test's hint and answer cells of one task (one per checkable answer), or the hint that the teacher
        checks the task's solution."""
        meta = {"task": task.id, "variant": variant}
        new_md = _new_markdown
        if not typed:
            return [
                _hint_cell(
                    f"**Відповідь до задачі {task.id}.** Її розв’язок (рівняння) перевіряє викладач: запишіть його в "
                    "клітинках вище.",
                    task.id,
                    "answer-hint",
                    meta,
                )
            ]
        cells = [
            _hint_cell(
                f"**Відповіді до задачі {task.id}.** Двічі клацніть клітинку нижче й напишіть відповідь замість "
                f"«{ANSWER_PLACEHOLDER}» ({typed}); Shift+Enter показує її. Клітинок відповідей не вилучайте й не "
                "копіюйте: викладач читає саме їх.",
                task.id,
                "answer-hint",
                meta,
            )
        ]
        for k, answer in enumerate(self.key.checkable(task, variant), start=1):
            prompt = _answer_prompt(task.id, answer.caption)
            cells.append(
                new_md(
                    f"{prompt} {ANSWER_PLACEHOLDER}",
                    id=_cell_id(task.id, f"answer{k}"),
                    metadata={
                        NOTEBOOK_KEY: {"role": "answer", **meta, "answer": answer.name, "prompt": prompt},
                        "deletable": False,
                    },
                )
            )
        return cells

    def _words(self, task: Task, variant: str) -> str:
        """:func:`_variant_words`, made once for each book variant (10 000 title cells name the same few)."""
        if is_fresh(variant):  # one student's own: asked once
            return _variant_words(task, variant)
        if (task.id, variant) not in self._variant_words:
            self._variant_words[task.id, variant] = _variant_words(task, variant)
        return self._variant_words[task.id, variant]

    def _title(self, chapter: int) -> str:
        return self._book_text()["titles"].get(str(chapter), f"Розділ {chapter}")

    def statement(self, task: Task) -> str | None:
        """The task's statement as its chapter notebook words it (None when not found; see the module docstring)."""
        if self._statements is not None:
            return self._statements.get(task.id)
        return self._book_text()["statements"].get(task.id)

    def _book_text(self) -> dict:
        """The titles and statements: of ``book_dir`` if given, else the shipped ones (read once)."""
        if self._book is None:
            self._book = shipped() if self.book_dir is None else read_book(self.book_dir)
        return self._book

    def _title_cell(self, student: int, chapter: int, pairs, blocks: list[dict]) -> dict:
        """The title cell over the notebook's task ``blocks`` (what the steps say depends on the cells they hold)."""
        return self._title_of(self._fields(student), self._tasks_words(pairs), chapter, _roles(blocks))

    def _fields(self, student: int) -> str:
        """The title's lines naming the student: «**ПІБ:** …», «**ID:** …»."""
        s = self.assignment.students[student]
        return "".join(f"**{field}:** {markdown_escape(value)}  \n" for field, value in student_fields(s.name, s.id))

    def _tasks_words(self, pairs) -> str:
        return "; ".join(f"задача {t.id} — {self._words(t, v)}" for t, v in pairs)

    def _title_text(self, student: int, chapter: int, pairs, shared) -> str:
        """:meth:`_title_cell` as ``.ipynb`` text: the cell of the chapter and the roles encoded once, with holes for
        the student's lines and the variants' (:func:`~gyrolab.teach.formats.ipynb.fill_lines`)."""
        roles = frozenset().union(*(self._block_roles[t.id, v, shared[t.id]] for t, v in pairs))
        key = (chapter, roles)
        if key not in self._title_templates:
            self._title_templates[key] = cell_text(self._title_of(_FIELDS_HOLE, _TASKS_HOLE, chapter, roles))
        holes = {_FIELDS_HOLE: self._fields(student), _TASKS_LINE: f"{_TASKS_LABEL} {self._tasks_words(pairs)}\n"}
        return fill_lines(self._title_templates[key], holes)

    def _title_of(self, fields: str, tasks: str, chapter: int, roles: set) -> dict:
        """The title cell from the student's lines ``fields``, the variants' words ``tasks`` and the roles of the
        notebook's cells."""
        name = notebook_name(chapter)
        if self.mode == "test":
            return self._test_title_cell(fields, chapter, tasks, roles)
        checks = "check" in roles
        steps = ["Виконайте клітинку підготовки нижче (Shift+Enter), далі — клітинки по черзі згори вниз."]
        if "given" in roles:
            steps.append(
                "Числові дані вашого варіанта вже записано під умовою задачі як змінні з одиницями: з ними можна "
                'одразу обчислювати, а `.to("одиниця")` переводить результат в іншу одиницю.'
            )
        steps.append(
            "Розв’язуйте в порожніх клітинках під написом «Ваш розв’язок»; додавайте свої клітинки, скільки потрібно."
        )
        if checks:
            steps.append(
                "Перевірте відповіді в клітинці самоперевірки під розв’язком: введіть відповідь і натисніть "
                "«Перевірити». Блокнот запам’ятовує введене, тож клітинку самоперевірки не видаляйте й не змінюйте."
            )
        steps.append(
            f"Збережіть блокнот (Ctrl+S) і здайте викладачеві файл `{name}`. Перейменувати блокнот чи зберегти його "
            "під іншою назвою («Зберегти як») можна: перевірені відповіді зберігаються в самому блокноті."
        )
        text = "\n\n".join(
            [
                f"# Індивідуальне завдання. {self._title(chapter)}",
                fields + f"Практикум «{COURSE_UK}»  \n{_TASKS_LABEL} {tasks}",
                "**Що зробити**\n\n" + "\n".join(f"{k}. {step}" for k, step in enumerate(steps, start=1)),
                student_guide(level=3),
            ]
        )
        return {"cell_type": "markdown", "id": "title", "metadata": {NOTEBOOK_KEY: {"role": "title"}}, "source": text}

    def _test_title_cell(self, fields: str, chapter: int, tasks: str, roles: set) -> dict:
        """The title cell of a test's notebook: no preparation, no self-check, answers in the answer cells."""
        name = notebook_name(chapter)
        steps = []
        if "given" in roles:
            steps.append(
                "Числові дані вашого варіанта записано під умовою задачі як звичайні числа; одиницю кожного названо "
                "в коментарі. Виконайте клітинку даних (Shift+Enter), щоб обчислювати з ними."
            )
        steps.append(
            "Розв’язуйте в порожніх клітинках під написом «Ваш розв’язок» (Python без додаткових бібліотек або "
            "пояснення); додавайте свої клітинки, скільки потрібно."
        )
        if "answer" in roles:
            steps.append(
                f"Запишіть кожну відповідь у її клітинку відповіді замість «{ANSWER_PLACEHOLDER}»: число з одиницею "
                "(«833 Гц», «4,7·10⁻² ″»), вираз чи слово. Самоперевірки немає: відповіді оцінює викладач."
            )
        steps.append(f"Збережіть блокнот (Ctrl+S) і здайте викладачеві файл `{name}`.")
        text = "\n\n".join(
            [
                f"# Контрольна робота. {self._title(chapter)}",
                fields + f"Практикум «{COURSE_UK}»  \n{_TASKS_LABEL} {tasks}",
                "**Що зробити**\n\n" + "\n".join(f"{k}. {step}" for k, step in enumerate(steps, start=1)),
                "Блокнот працює в будь-якому Jupyter (JupyterHub кафедри, Colab, власний комп’ютер): бібліотека "
                "практикуму для нього не потрібна.",
            ]
        )
        return {"cell_type": "markdown", "id": "title", "metadata": {NOTEBOOK_KEY: {"role": "title"}}, "source": text}

    # ------------------------------------------------------------ the notebook

    def _frame(self, student: int, chapter: int):
        """What the student's notebook of ``chapter`` is made of besides its cells: (pairs, shared names, metadata)."""
        pairs = self.tasks(student, chapter)
        if not pairs:
            raise ValueError(
                f"student {student + 1} has no task in chapter {chapter}; chapters: {self.chapters(student)}"
            )
        s = self.assignment.students[student]
        shared = self._shared(pairs)
        identity = {
            "format": FORMAT,
            "kind": "personal",
            "assignment": self.assignment_id,
            "student": {"number": student + 1, "id": s.id, "name": s.name},
            "chapter": chapter,
            "tasks": {t.id: v for t, v in pairs},
        }
        if self.mode != "practice":
            identity["mode"] = self.mode
        metadata = {"kernelspec": dict(_KERNELSPEC), "language_info": {"name": "python"}, NOTEBOOK_KEY: identity}
        return pairs, shared, metadata

    def notebook(self, student: int, chapter: int):
        """The personal notebook of student number ``student`` (0-based) for ``chapter`` (an ``nbformat`` node).

        Raises
        ------
        ValueError
            If the student has no task in that chapter.
        """
        pairs, shared, metadata = self._frame(student, chapter)
        blocks = [c for task, variant in pairs for c in self.block(task, variant, shared[task.id])]
        setup = [] if self.mode == "test" else [_SETUP_CELL]  # a test imports nothing
        cells = [self._title_cell(student, chapter, pairs, blocks), *setup, *blocks]
        return nbformat.from_dict({"nbformat": 4, "nbformat_minor": 5, "metadata": metadata, "cells": cells})

    def text(self, student: int, chapter: int) -> str:
        """The personal notebook as the ``.ipynb`` file's text, byte for byte ``nbformat.writes(self.notebook(…))``
        with a final line break.

        The task blocks are the same for every student with the variant: each is validated against the notebook
        format and encoded once (:mod:`gyrolab.teach.formats.ipynb`); so are the title cell and the metadata of each
        chapter, with holes that take the student and the variants — 10 000 notebooks are not deep-copied and encoded
        whole.  A fresh variant's block, one student's own,
        is dropped once written (10 000 of them are not all kept).
        """
        pairs, shared, metadata = self._frame(student, chapter)
        blocks = [self._block_text(task, variant, shared[task.id]) for task, variant in pairs]
        cells = [self._title_text(student, chapter, pairs, shared)]
        if self.mode != "test":
            cells.append(_SETUP_TEXT)
        for (task, variant), block in zip(pairs, blocks):
            cells.extend(block)
            if is_fresh(variant):  # one student's own: nobody else's notebook needs its block again
                self._forget(task.id, variant, shared[task.id])
        identity = metadata[NOTEBOOK_KEY]
        holes = {_STUDENT_HOLE: identity["student"], _TASKS_HOLE: identity["tasks"]}
        return notebook_text(fill_text(self._metadata_template(metadata), holes), cells) + "\n"

    def _metadata_template(self, metadata: dict) -> str:
        """The notebooks' metadata text of one chapter with holes where the student and the variants go
        (:func:`~gyrolab.teach.formats.ipynb.fill_text`): encoded once, not once per student."""
        chapter = metadata[NOTEBOOK_KEY]["chapter"]
        if chapter not in self._metadata_templates:
            holed = {**metadata[NOTEBOOK_KEY], "student": _STUDENT_HOLE, "tasks": _TASKS_HOLE}
            self._metadata_templates[chapter] = metadata_text({**metadata, NOTEBOOK_KEY: holed})
        return self._metadata_templates[chapter]

    def _forget(self, task_id: str, variant: str, shared: frozenset[str]) -> None:
        """Drop the kept cells of a fresh variant's block, as this notebook and the leak check asked for it (built
        again if asked again: the same bytes)."""
        for kept in (self._blocks, self._block_texts, self._block_roles):
            for names in (shared, frozenset()):
                kept.pop((task_id, variant, names), None)
        self._given.pop((task_id, variant), None)

    def _block_text(self, task: Task, variant: str, shared: frozenset[str]) -> list[str]:
        """:meth:`block`'s cells, encoded once."""
        key = (task.id, variant, shared)
        if key not in self._block_texts:
            self._block_texts[key] = [cell_text(c) for c in self.block(task, variant, shared)]
        return self._block_texts[key]

    def check_leaks(self) -> None:
        """Refuse (``ValueError``) if any task block of the assignment shows an answer of its task.

        Every (task, variant) block is searched once with :func:`gyrolab.teach.passes.leaks.leaks`; a given-data
        cell may hold a number that is also an answer, since it holds nothing but the variant's data (1.1: the
        pendulum whose period is the low orbit's is as long as the planet's radius; 4.2: a ratio is the factor given).
        A fresh variant's block is searched for the book's answers of its task and for its own (the self-check's
        call, which carries its data, as the given-data cell does): :meth:`_fresh_clean` first, which finds nothing
        only where that search would find nothing, and the search itself wherever it cannot tell.
        """
        for task in self.assignment.tasks:
            variants = dict.fromkeys(row[self.assignment.task_index(task.id)] for row in self.assignment.table)
            book = [v for v in variants if not is_fresh(v)]
            if book:
                self._refuse_leaks(task, book, leaks, [task.id], ("given",))
            own = [v for v in variants if is_fresh(v)]
            if own:  # a fresh block: the book's answers of its task, and its own (each block searched once)
                book_strings = answer_string_sets([task.id])
                clean: set[str] = set()  # texts of this task's fresh blocks where no book answer shows
                for v in own:
                    if not self._fresh_clean(task, v, book_strings, clean):
                        self._refuse_leaks(task, [v], self._fresh_search(book_strings, v, task), None, FRESH_DATA)

    def _variant_names(self, task: Task, variant: str) -> re.Pattern:
        """The fresh variant's name in its block — «ф417 (J = …)», the student's number and the data, markdown-escaped
        or not — which is no answer, and is not searched."""
        shown = variant_value(variant, variant_label(task, variant))  # «ф417 (J = …)»: its id and data, no answer
        return re.compile(
            "|".join(re.escape(n) for n in sorted({markdown_escape(shown), shown, variant}, key=len)[::-1])
        )

    def _fresh_clean(self, task: Task, variant: str, book_strings, clean: set[str]) -> bool:
        """True only if :meth:`_fresh_search` would find nothing in the fresh variant's block outside its data: the
        same texts (each cell's source without the variant's name; the data's cells are not looked at, and a generated
        cell has no outputs, so the outputs' search finds nothing); a book answer searched as :meth:`_fresh_search`
        searches it, once for each distinct text of the task's fresh blocks (``clean`` keeps those found without
        one: most cells are the same in every fresh block, the variant's name aside); and none of the variant's own
        answers a substring of one of them (a whole-token match is a substring first).  False sends the block to the
        search itself, which then says what it finds, as before."""
        cells = self.block(task, variant)
        if any(c.get("outputs") for c in cells):
            return False
        names = self._variant_names(task, variant)
        texts = [
            names.sub(" ", c["source"])
            for c in cells
            if c.get("metadata", {}).get(NOTEBOOK_KEY, {}).get("role") not in FRESH_DATA
        ]
        own = answers_strings(self.key.answers(task, variant), words=False)
        if any(s in t for t in texts for s in own):
            return False
        for t in texts:
            if t not in clean:
                if leaks_of(nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(t)]), *book_strings):
                    return False
                clean.add(t)
        return True

    def _fresh_search(self, book_strings, variant: str, task: Task):
        """The leak search of a fresh variant's block: the book's strings in one pattern (kept for every block of the
        task), the variant's own in another.  Its self-check's call carries its data, as the given-data cell does, and
        its name — «ф417 (J = …)», the student's number and the data — is no answer either: neither is searched."""
        answers = self.key.answers(task, variant)
        own = (answers_strings(answers, words=False), answers_strings(answers))
        names = self._variant_names(task, variant)

        def search(nb, _ids):
            for cell in nb.cells:
                cell.source = names.sub(" ", cell.source)
            return leaks_of(nb, *book_strings) + leaks_of(nb, *own)

        return search

    def _refuse_leaks(self, task: Task, variants, search, ids, data_roles) -> None:
        cells = [
            nbformat.from_dict({**c, "id": f"c{k}"})
            for k, c in enumerate(c for v in variants for c in self.block(task, v))
        ]
        found = [
            (k, s)
            for k, s in search(nbformat.v4.new_notebook(cells=cells), ids)
            if cells[k].metadata.get(NOTEBOOK_KEY, {}).get("role") not in data_roles
        ]
        if found:
            raise ValueError(f"у персональних блокнотах було б видно відповіді задачі {task.id} ({leaks_text(found)})")


def personal_notebook(assignment: Assignment, student: int, chapter: int, assignment_id: str | None = None, **kwargs):
    """One personal notebook (see :class:`PersonalNotebooks`); ``assignment_id`` is the record's by default."""
    if assignment_id is None:
        assignment_id = assignment.record()["id"]
    return PersonalNotebooks(assignment, assignment_id, **kwargs).notebook(student, chapter)
