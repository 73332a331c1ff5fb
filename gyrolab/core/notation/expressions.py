r"""Formulas as a reader reads them: sympy expressions in TeX for MathJax and in Unicode mathematics for plain text.

* :func:`expression_latex` — sympy's ``latex`` with the book's conventions: every symbol as the table of symbols
  writes it (:func:`~gyrolab.core.notation.symbols.symbol_names`), the Ukrainian names of functions (``\tan`` →
  tg, ``\cot`` → ctg), decimal commas.
* :func:`expression_text` — the same formula in Unicode for a line of plain text (the command line, a text
  representation, an erratum's evidence): «α̇ = −J₁a² tg β*/(2H cos β*)», never Python's or sympy's own syntax
  (``*``, ``**``, ``sqrt(…)``, ``Derivative(…)``, ``I``).  Products are written by juxtaposition (a space where two
  factors would run together into another name), powers as superscripts, square roots with √, the minus sign −,
  a function of time by its letter (δ₁ for δ₁(t)) and its time derivatives with dots (δ̇₁, δ̈₁), a number as a
  reader writes it (:mod:`~gyrolab.core.notation.numbers`).

Examples
--------
>>> import sympy as sp
>>> J1, a, beta, H = sp.symbols("J_1 a beta^* H")
>>> expression_text(sp.Eq(sp.Symbol("alpha_dot"), -J1 * a**2 * sp.tan(beta) / (2 * H * sp.cos(beta))))
'α̇ = −J₁a² tg β*/(2H cos β*)'
>>> t = sp.Symbol("t"); d1, d2 = sp.Function("delta_1")(t), sp.Function("delta_2")(t)
>>> expression_text(2 * sp.Function("H")(t) * sp.cos(d2) * d1.diff(t))
'2H δ̇₁ cos δ₂'
>>> u, c = sp.symbols("u_m c"); expression_text(H * u**2 / (4 * c)), expression_text(sp.sqrt(10) / 5)
('H uₘ²/(4c)', '√10/5')
>>> expression_latex(sp.tan(beta) * sp.Float(0.5) * sp.Symbol("omega_pr"))
'0{,}5 \\omega_{\\text{pr}} \\operatorname{tg}{\\left(\\beta^{*} \\right)}'
"""

from __future__ import annotations

import re

import sympy as sp
from sympy.printing.str import StrPrinter

from gyrolab.core.notation.numbers import latex_decimals, reader_number, significant
from gyrolab.core.notation.symbols import symbol, symbol_names
from gyrolab.core.notation.tex import superscript

__all__ = ["expression_latex", "expression_text", "single_brackets"]

#: sympy's TeX of a function → the Ukrainian name, upright.
_LATEX_FUNCTIONS = {
    r"\tan": r"\operatorname{tg}",
    r"\cot": r"\operatorname{ctg}",
    r"\operatorname{atan}": r"\operatorname{arctg}",
    r"\operatorname{acot}": r"\operatorname{arcctg}",
    r"\arctan": r"\operatorname{arctg}",
    r"\operatorname{asin}": r"\arcsin",
    r"\operatorname{acos}": r"\arccos",
    r"\log": r"\ln",  # sympy's log is the natural one
}
_LATEX_FUNCTION = re.compile("|".join(re.escape(k) + r"(?![A-Za-z])" for k in _LATEX_FUNCTIONS))
#: sympy's function → how Ukrainian mathematics writes it in text.
_TEXT_FUNCTIONS = {
    "tan": "tg",
    "cot": "ctg",
    "atan": "arctg",
    "acot": "arcctg",
    "asin": "arcsin",
    "acos": "arccos",
    "log": "ln",
}
_MINUS = "−"


def expression_latex(expr, symbol_names_: dict | None = None) -> str:
    r"""``expr`` in TeX as the book writes it (see the module docstring).

    ``symbol_names_`` overrides the spelling of some symbols (a placeholder for a substituted value).

    >>> import sympy as sp
    >>> expression_latex(sp.Symbol("alpha_dot") + sp.cot(sp.Symbol("x")))
    '\\dot{\\alpha} + \\operatorname{ctg}{\\left(x \\right)}'
    >>> expression_latex(sp.acos(sp.Symbol("x")) + sp.asin(sp.Symbol("y")) ** 2)
    '\\arccos{\\left(x \\right)} + \\arcsin^{2}{\\left(y \\right)}'
    """
    names = symbol_names(expr)
    if symbol_names_:
        names.update(symbol_names_)
    tex = sp.latex(expr, symbol_names=names)
    return latex_decimals(_LATEX_FUNCTION.sub(lambda m: _LATEX_FUNCTIONS[m.group(0)], tex))


class _UnicodePrinter(StrPrinter):
    """sympy's string printer with mathematics' notation instead of Python's."""

    def _print_Symbol(self, expr):
        return symbol(expr.name).text

    def _print_Dummy(self, expr):
        return symbol(expr.name).text

    def _print_Function(self, expr):
        name = expr.func.__name__
        if isinstance(expr, sp.core.function.AppliedUndef):  # a coordinate as a function of time: its letter
            if len(expr.args) == 1 and isinstance(expr.args[0], sp.Symbol) and expr.args[0].name == "t":
                return symbol(name).text
            return f"{symbol(name).text}({', '.join(self._print(a) for a in expr.args)})"
        shown = _TEXT_FUNCTIONS.get(name, name)
        if len(expr.args) == 1:
            argument = self._print(expr.args[0])
            if _is_atom_text(argument):
                return f"{shown} {argument}"
            return f"{shown}({argument})"
        return f"{shown}({', '.join(self._print(a) for a in expr.args)})"

    def _print_Derivative(self, expr):
        inner = expr.expr
        order = sum(n for _, n in expr.variable_count)
        variables = {v for v, _ in expr.variable_count}
        if isinstance(inner, sp.core.function.AppliedUndef) and variables == {sp.Symbol("t")} and order <= 2:
            return symbol(f"{inner.func.__name__}_{'d' * (order - 1)}dot").text
        wrt = "".join(f"∂{self._print(v)}{superscript(n) if n > 1 else ''}" for v, n in expr.variable_count)
        return f"∂{superscript(order) if order > 1 else ''}{self._print(inner)}/{wrt}"

    def _print_Limit(self, expr):
        function, variable, point, direction = expr.args
        side = {"+": "+0", "-": "−0"}.get(str(direction), "") if point.is_finite else ""
        return (
            f"lim({self._print(variable)} → {self._print(point)}{side}) {self._wrapped(function, multiplication=True)}"
        )

    def _print_Abs(self, expr):
        return f"|{self._print(expr.args[0])}|"

    def _print_ImaginaryUnit(self, expr):
        return "i"

    def _print_Pi(self, expr):
        return "π"

    def _print_Exp1(self, expr):
        return "e"

    def _print_Infinity(self, expr):
        return "∞"

    def _print_NegativeInfinity(self, expr):
        return f"{_MINUS}∞"

    def _print_Float(self, expr):
        return reader_number(significant(float(expr), 4, trim=True))

    def _print_Integer(self, expr):
        return reader_number(str(int(expr)))

    def _print_Rational(self, expr):
        return f"{self._print(sp.Integer(expr.p))}/{self._print(sp.Integer(expr.q))}"

    def _print_Equality(self, expr):
        return f"{self._print(expr.lhs)} = {self._print(expr.rhs)}"

    def _print_Relational(self, expr):
        op = {"<": "<", "<=": "≤", ">": ">", ">=": "≥", "!=": "≠"}.get(expr.rel_op, expr.rel_op)
        return f"{self._print(expr.lhs)} {op} {self._print(expr.rhs)}"

    def _print_Pow(self, expr, rational=False):
        base, exponent = expr.as_base_exp()
        if exponent == sp.Rational(1, 2):
            return f"√{self._root(base)}"
        if exponent == -sp.Rational(1, 2):
            return f"1/√{self._root(base)}"
        if (
            exponent.is_Integer
            and exponent > 1
            and isinstance(base, sp.Function)
            and not isinstance(base, sp.core.function.AppliedUndef)
            and len(base.args) == 1
        ):  # sin²β, tg²β
            head, _, argument = self._print(base).partition(" ")
            if argument and _is_atom_text(argument):
                return f"{head}{superscript(int(exponent))} {argument}"
        if exponent.is_Integer and exponent < 0:
            inverse = base if exponent == -1 else sp.Pow(base, -exponent, evaluate=False)
            return f"1/{self._wrapped(inverse, multiplication=True)}"
        shown = self._wrapped(base, power=True)
        if isinstance(base, sp.Symbol) and not _ONE_BASE.fullmatch(
            shown
        ):  # a name of several letters: (mgl)², not mgl²
            shown = f"({shown})"
        if exponent.is_Integer:
            return shown + superscript(int(exponent))
        return f"{shown}^({self._print(exponent)})"

    def _root(self, base) -> str:
        text = self._print(base)
        single = isinstance(base, (sp.Symbol, sp.Integer, sp.NumberSymbol)) or (
            isinstance(base, sp.Function) and not isinstance(base, sp.core.function.AppliedUndef)
        )
        return text if single and _is_atom_text(text) else f"({text})"

    def _wrapped(self, expr, *, power: bool = False, multiplication: bool = False) -> str:
        text = self._print(expr)
        compound = isinstance(expr, (sp.Add, sp.core.relational.Relational)) or (
            power and (isinstance(expr, (sp.Mul, sp.Pow)) or text.startswith(_MINUS) or " " in text or "/" in text)
        )
        if multiplication and (isinstance(expr, sp.Mul) or " " in text or "/" in text):
            compound = True
        if power and isinstance(expr, sp.Function) and not isinstance(expr, sp.core.function.AppliedUndef):
            compound = True
        if power and isinstance(expr, (sp.Rational, sp.Float)) and not expr.is_Integer:
            compound = True
        return f"({text})" if compound else text

    def _print_Mul(self, expr):
        coefficient, rest = expr.as_coeff_Mul()
        factors = [] if rest == 1 else list(rest.as_ordered_factors())
        sign = ""
        if coefficient < 0:
            sign, coefficient = _MINUS, -coefficient
        numerator, denominator = [], []
        if coefficient != 1:
            if isinstance(coefficient, sp.Rational) and not coefficient.is_Integer:
                if coefficient.p != 1:
                    numerator.append(sp.Integer(coefficient.p))
                denominator.append(sp.Integer(coefficient.q))
            else:
                numerator.append(coefficient)
        for factor in factors:
            base, exponent = factor.as_base_exp()
            if exponent.is_number and exponent.is_negative:
                denominator.append(sp.Pow(base, -exponent) if exponent != -1 else base)
            else:
                numerator.append(factor)
        top = self._product(numerator) if numerator else "1"
        if not denominator:
            return sign + top
        bottom = self._product(denominator)
        wrapped = bottom.startswith("(") and _closing(bottom) == len(bottom) - 1  # one parenthesised sum already
        if not wrapped and (
            len(denominator) > 1 or isinstance(denominator[0], sp.Add) or " " in bottom or "/" in bottom
        ):
            bottom = f"({bottom})"
        if len(numerator) == 1 and isinstance(numerator[0], sp.Add) and not top.startswith("("):
            top = f"({top})"
        return f"{sign}{top}/{bottom}"

    def _product(self, factors) -> str:
        """Factors juxtaposed: numbers first, then letters; a space where two would read as one name."""
        ordered = sorted(
            factors,
            key=lambda f: (
                not f.is_number,
                isinstance(f, sp.Function) and not isinstance(f, sp.core.function.AppliedUndef),
            ),
        )
        out = ""
        previous = None
        for f in ordered:
            text = self._print(f)
            if isinstance(f, sp.Add) or (f.is_number and text.startswith(_MINUS)):
                text = f"({text})"
            if previous is None:
                out = text
            else:
                out += _joint(previous, f, out, text) + text
            previous = f
        return out

    def _print_Add(self, expr, order=None):
        terms = list(expr.as_ordered_terms())
        out = ""
        for k, term in enumerate(terms):
            text = self._print(term)
            negative = text.startswith(_MINUS)
            body = text[1:] if negative else text
            if k == 0:
                out = (_MINUS if negative else "") + body
            else:
                out += f" {_MINUS} {body}" if negative else f" + {body}"
        return out

    def _print_MatrixBase(self, expr):
        if 1 in expr.shape:  # a vector, by its components
            return "(" + ", ".join(self._print(e) for e in expr) + ")"
        return "(" + "; ".join(", ".join(self._print(e) for e in expr.row(i)) for i in range(expr.rows)) + ")"

    _print_ImmutableDenseMatrix = _print_MatrixBase
    _print_MutableDenseMatrix = _print_MatrixBase


def _closing(text: str) -> int:
    """The index of the parenthesis that closes the one ``text`` opens with."""
    depth = 0
    for i, character in enumerate(text):
        depth += {"(": 1, ")": -1}.get(character, 0)
        if depth == 0:
            return i
    return -1


def _is_atom_text(text: str) -> bool:
    """Whether a printed argument reads as one term (a letter with scripts, a number), needing no parentheses."""
    return not re.search(r"[\s+/·()−-]", text)


def _joint(left, right, so_far: str, text: str) -> str:
    """What separates two factors: nothing between a number and a letter (2H) or two one-letter symbols (J₁a²), a
    space before and after a function (H cos φ) and between names that would run together (H uₘ²)."""
    function = lambda f: isinstance(f, sp.Function) and not isinstance(f, sp.core.function.AppliedUndef)  # noqa: E731
    if function(left) or function(right):
        return " "
    if isinstance(left, (sp.Integer, sp.Float, sp.Rational)) and isinstance(right, (sp.Integer, sp.Float, sp.Rational)):
        return "·"
    if isinstance(left, sp.Pow) and left.exp == sp.Rational(1, 2):  # √2 nₘ, not √2nₘ
        return " "
    if left.is_number:
        return ""
    if _single_letter(so_far.rsplit(" ", 1)[-1]) and _single_letter(text) and not _dotted(text):
        return ""
    return " "


#: A letter (Latin, Greek) with accents, numeric subscripts, superscripts and primes: a symbol that reads as one
#: letter beside another (J₁a²); a letter subscript (uₘ) is set apart by a space (H uₘ²).
_ONE_LETTER = re.compile(r"[A-Za-zΑ-Ωα-ωϑϕϵ][\u0300-\u036f]*[₀-₉⁰¹²³⁴-⁹⁺⁻*′]*")


#: A symbol on one base letter, whatever its scripts (uₘ, Jₑ′, ω₁): raised to a power, it needs no parentheses.
_ONE_BASE = re.compile(r"[A-Za-zΑ-Ωα-ωϑϕϵ][\u0300-\u036f]*[₀-₉ₐ-ₜᵢ-ᵪ⁰¹²³⁴-⁹⁺⁻*′]*")


def _single_letter(text: str) -> bool:
    return bool(_ONE_LETTER.fullmatch(text.split("·")[-1])) if text else False


def _dotted(text: str) -> bool:
    return bool(re.search(r"[\u0307\u0308]", text))


def expression_text(expr) -> str:
    """``expr`` (an expression, an ``Eq``, a matrix) in Unicode mathematics (see the module docstring).

    >>> import sympy as sp
    >>> J, Om, l, m, Je = sp.symbols("J Omega l m J_e")
    >>> (
    ...     expression_text(sp.Eq(sp.Symbol("H"), J * Om)),
    ...     expression_text(Je + l**2 * m),
    ...     expression_text(-sp.I * sp.Symbol("H") / Je),
    ... )
    ('H = JΩ', 'Jₑ + l²m', '−iH/Jₑ')
    >>> mgl = sp.Symbol("mgl"); expression_text(mgl**2 + J), expression_text(sp.Limit(mgl / J, J, sp.oo))
    ('J + (mgl)²', 'lim(J → ∞) (mgl/J)')
    """
    return _UnicodePrinter().doprint(expr)


def single_brackets(text: str) -> str:
    """A formula's text with brackets doubled around one group written once: «2/((s² + 1))» → «2/(s² + 1)»,
    «(((−H + √x)))/2» → «(−H + √x)/2».

    >>> (
    ...     single_brackets("ω = (((−H + √(H² + 4J)))/(2J), ((H)))"),
    ...     single_brackets("2/((s² + 1))"),
    ...     single_brackets("arctg(V/(Rω cos φ))"),
    ... )
    ('ω = ((−H + √(H² + 4J))/(2J), (H))', '2/(s² + 1)', 'arctg(V/(Rω cos φ))')
    """
    while True:
        closing = _matching_brackets(text)
        double = next(
            (i for i in sorted(closing) if text.startswith("((", i) and closing[i + 1] + 1 == closing[i]), None
        )
        if double is None:
            return text
        text = text[:double] + text[double + 1 : closing[double]] + text[closing[double] + 1 :]


def _matching_brackets(text: str) -> dict:
    """Where each ``(`` of ``text`` is closed: ``{index of "(": index of its ")"}`` (unbalanced ones left out)."""
    stack, closing = [], {}
    for i, character in enumerate(text):
        if character == "(":
            stack.append(i)
        elif character == ")" and stack:
            closing[stack.pop()] = i
    return closing
