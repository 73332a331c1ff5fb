"""The answers of a solved variant, in one list: numbers, words and symbolic expressions.

The answer key (:mod:`gyrolab.teach.handout.key`), the self-check (:mod:`gyrolab.teach.selfcheck`) and
``python -m gyrolab solve`` all need the same thing: every answer of a solution with its
name, our value, the unit it is shown in, the book's printed value (where the book prints
one) and the erratum that explains a disagreement.  :func:`solution_answers` builds that
list from the task spine only:

* each quantity of ``task.quantities`` (a number or a word); where the book prints it, the
  checker's :class:`~gyrolab.core.check.Comparison` gives the printed value, the unit and the
  erratum, and our value is formatted like the printed one;
* each sympy expression of ``Solution.symbolic``, flattened to one answer per element:
  ``dcm[1,2]`` is the element in row 1, column 2 of the matrix ``dcm`` (numbered from 1,
  like the book's a₁₂), ``velocity[3]`` the third component of a vector, ``omega[3][1]``
  the first component of entry ``3`` of a dictionary of vectors.  Angles that are
  functions of time are written as plain symbols: α(t) → ``alpha``, dα/dt →
  ``alpha_dot``, d²α/dt² → ``alpha_ddot`` (what a student may type; a reader sees α, α̇, α̈).  An entry equal
  to an earlier one (the DCM by the second method) is not repeated.

Our value as text (:attr:`Answer.ours_text`) is a number in the programmer's notation, formatted like the printed
one or to :data:`KEY_DIGITS` significant digits by the one rule of the notation
(:func:`gyrolab.core.notation.numbers.significant`: ``25776``, not ``2.578e4``), which the writers of the key and
the messages turn into a reader's (``25 776``); an expression is Unicode mathematics
(:func:`gyrolab.core.notation.expressions.expression_text`: ``α̇ cos β cos γ − β̇ sin γ``).

What a reader calls each answer is :attr:`Answer.caption` (plain text) or :attr:`Answer.caption_html`
(:mod:`gyrolab.present.captions`): the words, the symbol and the unit, never the internal name.  A quantity's
words are its label and its symbol the left-hand side of the formula that gave it; a symbolic element's words
are made from the solution's structure (the matrix and its axes, the frame a vector is projected on).

Examples
--------
>>> from gyrolab import get_task
>>> task = get_task("2.12")
>>> [(a.name, a.ours_text, a.unit_text, a.printed_text, a.erratum_id) for a in solution_answers(task, task.solve("2"))]
[('f', '1333', 'Гц', '1333', ''), ('theta_m', '8.2e-3', '″', '0.82', 'A-2.12-2-theta_m')]
>>> sym = {a.name: a.ours_text for a in solution_answers(get_task("2.2"), get_task("2.2").solve("1"))}
>>> sym["omega[3][1]"]
'α̇ cos β cos γ − β̇ sin γ'
>>> [a.caption for a in solution_answers(task, task.solve("2"))]
['частота нутації (f, Гц)', 'амплітуда нутації (ϑₘ, ″)']
>>> [a.caption for a in solution_answers(get_task("2.2"), get_task("2.2").solve("1"))][6]
'проєкція кутової швидкості ω на вісь x'
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import pint
import sympy as sp

from gyrolab.core.check import compare_solution
from gyrolab.core.errata import Erratum
from gyrolab.core.notation.expressions import expression_text
from gyrolab.core.notation.numbers import significant
from gyrolab.core.printed import PrintedNumber, PrintedText
from gyrolab.core.task import Solution, Task
from gyrolab.core.units import magnitude_in
from gyrolab.course.registry import get_task
from gyrolab.present.captions import caption, element_label, result_symbol
from gyrolab.present.views import printed_unit_text

__all__ = ["Answer", "solution_answers", "symbolic_answers", "task_of"]

#: Significant digits of our value where the book prints no answer to format it like.
KEY_DIGITS = 4


@dataclass(frozen=True)
class Answer:
    """One answer of one solved variant.

    Attributes
    ----------
    name : str
        The quantity's name (``"f"``) or the path of a symbolic element (``"dcm[1,2]"``): internal, for code
        and for what a student types; a reader sees :attr:`caption`.
    label_uk : str
        The Ukrainian words: the quantity's label (it may hold inline TeX, ``$T_c$``); for a symbolic element,
        plain words made from the solution's structure («проєкція кутової швидкості ω на вісь ξ₂»).
    kind : str
        ``"number"``, ``"text"`` (a word, e.g. a direction) or ``"expression"`` (sympy).
    ours : pint.Quantity, str or sympy.Expr
        Our result.
    unit : str
        The unit our value is shown in: the printed column's unit (may carry a scale,
        ``"1e-5 N*m"``) where the book prints the answer, else the quantity's unit;
        empty for words and expressions.
    printed : PrintedNumber, PrintedText or None
        The book's printed answer, if any.
    erratum : Erratum or None
        The erratum that explains why the printed answer disagrees with ours.
    symbol : str
        The answer's symbol in TeX (``"\\theta_{m}"``: the left-hand side of the formula that gave it), or ``""``.
    quantity_unit : str
        The task quantity's own unit (``"J"``), which the caption names; ``""`` for words and expressions.
    printed_by : str
        Who wrote :attr:`printed` (:attr:`~gyrolab.core.task.AnswerTable.source`): ``"practicum"``, or ``"gyrolab"``
        for our own tasks, whose answers the practicum never printed.
    """

    task: str
    variant: str
    name: str
    label_uk: str
    kind: str
    ours: object
    unit: str = ""
    printed: PrintedNumber | PrintedText | None = None
    erratum: Erratum | None = None
    symbol: str = ""
    quantity_unit: str = ""
    printed_by: str = "practicum"

    @property
    def from_practicum(self) -> bool:
        """Whether :attr:`printed` is the practicum's (not our own table's, chapter 5)."""
        return self.printed_by == "practicum"

    @cached_property
    def ours_text(self) -> str:
        """Our value as text: like the printed number where there is one, else to :data:`KEY_DIGITS` digits (the
        programmer's notation, for :mod:`gyrolab.core.notation.numbers`); an expression in Unicode mathematics."""
        if self.kind == "expression":
            return expression_text(self.ours)
        if self.kind == "text":
            return str(self.ours)
        value = magnitude_in(self.ours, self.unit)
        if isinstance(self.printed, PrintedNumber):
            return self.printed.format_like(value)
        return significant(value, KEY_DIGITS)

    @property
    def unit_text(self) -> str:
        """The unit in the book's Ukrainian style (``"10⁻⁵ Н·м"``)."""
        return printed_unit_text(self.unit) if self.unit else ""

    @cached_property
    def caption(self) -> str:
        """What a reader calls this answer, as plain text: words (symbol, unit) — «амплітуда нутації (ϑₘ, ″)».

        Distinct among the answers of one variant; no internal name, no TeX (:mod:`gyrolab.present.captions`)."""
        return caption(self.label_uk, self.symbol, self._caption_unit)

    @cached_property
    def caption_html(self) -> str:
        """:attr:`caption` as HTML (escaped; subscripts as ``<sub>``)."""
        return caption(self.label_uk, self.symbol, self._caption_unit, html=True)

    @property
    def _caption_unit(self) -> str:
        return printed_unit_text(self.quantity_unit) if self.kind == "number" and self.quantity_unit else ""

    @property
    def printed_text(self) -> str:
        return self.printed.text if self.printed is not None else ""

    @property
    def erratum_id(self) -> str:
        return self.erratum.id if self.erratum is not None else ""


def _quantity_answers(task: Task, solution: Solution) -> list[Answer]:
    compared = {c.quantity: c for c in compare_solution(task, solution)}
    answers = []
    for q in task.quantities:
        ours = solution.result(q.name)
        c = compared.get(q.name)
        kind = "number" if isinstance(ours, pint.Quantity) else "text"
        unit = (c.unit or "") if c is not None else q.unit
        answers.append(
            Answer(
                task.id,
                solution.variant,
                q.name,
                q.label_uk,
                kind,
                ours,
                unit if kind == "number" else "",
                c.printed if c is not None else None,
                c.erratum if c is not None and not c.agrees else None,
                symbol=result_symbol(solution, q.name) if kind == "number" else "",
                quantity_unit=q.unit if kind == "number" else "",
                printed_by=task.answers.source if task.answers is not None else "practicum",
            )
        )
    return answers


def plain_symbols(expr):
    """Angles as functions of time become plain symbols: α(t) → alpha, α̇ → alpha_dot, α̈ → alpha_ddot.

    >>> t = sp.Symbol("t"); a = sp.Function("alpha")(t)
    >>> plain_symbols(sp.sin(a) * a.diff(t) + a.diff(t, 2))
    alpha_ddot + alpha_dot*sin(alpha)
    """
    expr = sp.sympify(expr)
    derivs = {}
    for d in expr.atoms(sp.Derivative):
        if isinstance(d.expr, sp.core.function.AppliedUndef) and len(d.variables) <= 2 and len(set(d.variables)) == 1:
            derivs[d] = sp.Symbol(f"{d.expr.func.__name__}_{'d' * (len(d.variables) - 1)}dot")
    expr = expr.xreplace(derivs)
    funcs = {f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef) if len(f.args) == 1}
    return expr.xreplace(funcs)


def _flatten(path: str, chain: tuple, value, out: dict) -> None:
    """Every sympy element of ``value`` by its path, with its place (``chain``,
    as :func:`~gyrolab.present.captions.element_label` reads it) and the element."""
    if isinstance(value, sp.MatrixBase):
        rows, cols = value.shape
        for i in range(rows):
            for j in range(cols):
                if cols == 1 or rows == 1:
                    k = max(i, j) + 1
                    out[f"{path}[{k}]"] = (chain + (("component", k),), plain_symbols(value[i, j]))
                else:
                    out[f"{path}[{i + 1},{j + 1}]"] = (chain + (("cell", i + 1, j + 1),), plain_symbols(value[i, j]))
    elif isinstance(value, sp.Basic):
        out[path] = (chain, plain_symbols(value))
    elif isinstance(value, dict):
        for k, v in value.items():
            _flatten(f"{path}[{k}]", chain + (("key", k),), v, out)
    elif isinstance(value, (tuple, list)):
        symbolic = [v for v in value if _has_sympy(v)]
        if len(symbolic) == 1:
            _flatten(path, chain, symbolic[0], out)
        else:
            for k, v in enumerate(value, start=1):
                _flatten(f"{path}[{k}]", chain + (("item", k),), v, out)


def _has_sympy(value) -> bool:
    if isinstance(value, (sp.Basic, sp.MatrixBase)):
        return True
    if isinstance(value, dict):
        return any(_has_sympy(v) for v in value.values())
    if isinstance(value, (tuple, list)):
        return any(_has_sympy(v) for v in value)
    return False


def _symbolic_elements(solution: Solution) -> dict[str, tuple[tuple, sp.Expr]]:
    """Every sympy element of ``solution.symbolic`` by its path:
    its place and the element (see the module docstring)."""
    out: dict[str, tuple[tuple, sp.Expr]] = {}
    seen: list = []
    for key, value in solution.symbolic.items():
        if not _has_sympy(value):
            continue
        entry: dict[str, tuple[tuple, sp.Expr]] = {}
        _flatten(key, (key,), value, entry)
        values = [expr for _, expr in entry.values()]
        if values in seen:
            continue
        seen.append(values)
        out.update(entry)
    return out


def symbolic_answers(solution: Solution) -> dict[str, sp.Expr]:
    """Every sympy element of ``solution.symbolic`` by its path (see the module docstring).

    >>> from gyrolab import get_task
    >>> dcm = symbolic_answers(get_task("2.1").solve("1"))
    >>> len(dcm), dcm["dcm[1,2]"]
    (9, -sin(beta))
    """
    return {path: expr for path, (_, expr) in _symbolic_elements(solution).items()}


def solution_answers(task: Task, solution: Solution) -> list[Answer]:
    """All answers of a solved variant: the task's quantities, then the symbolic elements.

    A symbolic element's words come from :func:`~gyrolab.present.captions.element_label`; one it does not know is
    named by its place among the expressions («вираз 3»), never by its path.
    """
    answers = _quantity_answers(task, solution)
    for n, (name, (chain, expr)) in enumerate(_symbolic_elements(solution).items(), start=1):
        described = element_label(solution.symbolic, chain)
        words, symbol = described if described is not None else (f"вираз {n}", "")
        answers.append(Answer(task.id, solution.variant, name, words, "expression", expr, symbol=symbol))
    return answers


def task_of(task_or_id) -> Task:
    """The task itself, given it or its number (``"2.12"``; :func:`gyrolab.course.registry.get_task` checks it).

    >>> task_of("2.12") is task_of(task_of("2.12"))
    True
    """
    return task_or_id if isinstance(task_or_id, Task) else get_task(task_or_id)
