"""Symbolic derivations shown step by step: each step is a sentence and a sympy relation.

A :class:`Derivation` is built by gyrolab (never typed into a notebook) and
*verified* when built: a step marked ``check=True`` must simplify to an identity,
otherwise :class:`DerivationError` is raised.

Examples
--------
>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> d = Derivation("demo")
>>> d.step("розкриваємо дужки", sp.Eq((x + 1) ** 2, x**2 + 2 * x + 1), check=True)
>>> print(repr(d))
demo
  розкриваємо дужки: (x + 1)² = x² + 2x + 1 ✓

A derivation survives pickling (the derivation cache) with its relations unevaluated:

>>> import pickle
>>> d.step("і тотожність", sp.Eq(x, x, evaluate=False))
>>> pickle.loads(pickle.dumps(d)).steps[-1][1]
Eq(x, x)

A checked step whose two sides print alike is shown as its sentence and ✓ alone, never as ``x = x``:

>>> d.step("та сама формула, що й у практикумі", sp.Eq(x, x, evaluate=False), check=True)
>>> print(d._repr_markdown_().splitlines()[-1])
та сама формула, що й у практикумі ✓
>>> print(repr(d).splitlines()[-1])
  та сама формула, що й у практикумі ✓
"""

from __future__ import annotations

import sympy as sp

from gyrolab.core.notation.expressions import expression_latex, expression_text, single_brackets
from gyrolab.core.notation.tex import plain_text

__all__ = ["Derivation", "DerivationError"]


class DerivationError(AssertionError):
    """A step that claims an identity does not simplify to one."""


def _is_zero(expr) -> bool:
    if isinstance(expr, sp.MatrixBase):
        return all(e == 0 for e in expr)
    return expr == 0


def _reduce(diff):
    """Zero test: rational functions by ``cancel`` (exact and fast), anything else by ``simplify``."""
    cancel = diff.applyfunc(sp.cancel) if isinstance(diff, sp.MatrixBase) else sp.cancel(diff)
    if _is_zero(cancel):
        return cancel
    return diff.applyfunc(sp.simplify) if isinstance(diff, sp.MatrixBase) else sp.simplify(diff)


class Derivation:
    """A titled sequence of steps (text, sympy expression or relation)."""

    def __init__(self, title: str):
        self.title = title
        self.steps: list[tuple[str, object, bool]] = []

    def step(self, text: str, expr, check=False) -> None:
        """Add a step.

        ``check=True`` verifies ``expr`` itself (an ``Eq``); ``check=<Eq>`` verifies that
        relation instead (e.g. the component form behind a compact vector formula that is shown).
        """
        if isinstance(expr, (bool, sp.logic.boolalg.BooleanAtom)):
            raise TypeError(
                f"{self.title}: step {text!r} shows {expr}, not a formula: a relation of matrices (or of a symbol "
                "and a matrix) evaluates to True or False unless it is built with sp.Eq(lhs, rhs, evaluate=False)"
            )
        relation = expr if check is True else (check if check is not False else None)
        if relation is not None:
            if relation is sp.true:
                relation = None
            elif not isinstance(relation, sp.Equality):
                raise TypeError(f"step {text!r}: only an Eq can be checked, got {type(relation).__name__}")
        if relation is not None:
            diff = _reduce(relation.lhs - relation.rhs)
            if not _is_zero(diff):
                raise DerivationError(f"{self.title}: step {text!r} is not an identity; difference {diff}")
        self.steps.append((text, expr, check is not False))

    # Pickling (the derivation cache): an unevaluated Eq(a, a) would come back evaluated, as True, so each
    # relation is stored as its two sides and rebuilt unevaluated.
    def __getstate__(self):
        steps = [
            (text, ("Eq", expr.lhs, expr.rhs) if isinstance(expr, sp.Equality) else expr, check)
            for text, expr, check in self.steps
        ]
        return {"title": self.title, "steps": steps}

    def __setstate__(self, state):
        self.title = state["title"]
        self.steps = [
            (
                text,
                sp.Eq(expr[1], expr[2], evaluate=False) if isinstance(expr, tuple) and expr[:1] == ("Eq",) else expr,
                check,
            )
            for text, expr, check in state["steps"]
        ]

    def _latex(self, expr) -> str:
        if isinstance(expr, str):
            return expr
        if isinstance(expr, sp.Equality):
            return f"{expression_latex(expr.lhs)} = {expression_latex(expr.rhs)}"
        return expression_latex(expr)

    def _repr_markdown_(self) -> str:
        # the title is bold text, where a reader's browser may not typeset TeX: its symbols in Unicode
        lines = [f"**{plain_text(self.title)}**", ""]
        for text, expr, check in self.steps:
            mark = " ✓" if check else ""
            if _reads_as_tautology(expr):  # a check of what the step before reached: its sentence says what held
                lines += [f"{text}{mark}", ""]
            else:
                lines += [f"{text}{mark}", "", f"$$ {self._latex(expr)} $$", ""]
        return "\n".join(lines)

    def __repr__(self) -> str:
        """The derivation as plain text: its sentences with their TeX read, each relation in Unicode mathematics
        (:func:`~gyrolab.core.notation.expressions.expression_text`), never Python's syntax."""
        lines = [plain_text(self.title)]
        for text, expr, check in self.steps:
            flag = " ✓" if check else ""
            if _reads_as_tautology(expr):
                lines.append(f"  {plain_text(text)}{flag}")
            else:
                shown = plain_text(f"${expr}$") if isinstance(expr, str) else single_brackets(expression_text(expr))
                sentence = plain_text(text)
                lines.append(f"  {sentence}{' —' if ':' in sentence else ':'} {shown}{flag}")  # one colon a line
        return "\n".join(lines)


def _reads_as_tautology(expr) -> bool:
    """A relation whose two sides print the same (``gm = gm``): shown, it would read like a glitch.

    Such a step checks that two routes (gyrolab's formula and the book's, say) give the same expression; once
    sympy has brought both to one form there is nothing left to show but the sentence and its ✓.
    """
    return isinstance(expr, sp.Equality) and sp.latex(expr.lhs) == sp.latex(expr.rhs)
