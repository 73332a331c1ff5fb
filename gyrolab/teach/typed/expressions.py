"""A symbolic expression, as a student types it, read with bounded cost and compared with ours exactly.

:func:`parse_student_expression` reads an element of a DCM or a component of an angular velocity
(tasks 2.1–2.7) with a small parser of its own, from a fixed dictionary: the task's symbols and a few
functions (sin, cos, tan/tg, cot/ctg, sqrt, exp, ln, pi); no other name is accepted, and nothing is
evaluated but the arithmetic of the typed expression.  Greek letters may be typed as such (``α``,
``ψ``) or spelled (``alpha``); a time derivative is ``alpha_dot`` (or ``α̇``); ``x²`` is ``x^2``;
juxtaposition multiplies (``2cos(β)cos(γ)``), as in sympy's implicit multiplication.  A function may be written
as mathematics (and the answer key) writes it, without parentheses: ``sin β sin γ``, ``cos² β``, ``sin λt`` — its
argument is what is juxtaposed after it, up to a sign, a parenthesis or the next function.  A number may be written
with a decimal comma, as a number with its unit is (``0,5sin(β)``): no function takes two arguments, so a comma
between two digits can only be one.

:func:`compare_expressions` proves the difference of ours and the typed one identically zero
(:func:`gyrolab.mechanics.rotations.trig_zeros`; the sum too, for the sign), never by comparing
strings or values at points.  A quotient (``tan``, ``/cos(β)``) is compared by cross-multiplying; a
root, ``exp``, ``ln`` or ``π`` is compared as an unknown of its own, so such an answer is right only if
it is right whatever that unknown is.

Bounded cost
------------
The text, its tokens and the tree the parser builds are measured before sympy builds anything, and
the cost of the exact comparison (the terms and degree of the expanded expressions) is bounded before
it runs.  What is out of proportion raises :class:`~gyrolab.teach.typed.limits.AnswerLimitError`
with a Ukrainian message that names the value and the limit.  The limits are generous for every real
answer of the course (the largest has 207 characters, 87 tokens, parentheses 2 deep, powers up to 2,
19 terms and degree 7 once expanded), and tight enough that the worst accepted answer is judged in
well under a second (about 0.4 s on a shared 2-core machine; ``tests/test_selfcheck_hostile.py`` times them):

* :data:`MAX_EXPRESSION_LENGTH` — characters;
* :data:`MAX_TOKENS` — numbers, names and signs;
* ``MAX_NESTING``, ``MAX_NUMBER_DIGITS``, ``MAX_DECIMAL_EXPONENT`` (:mod:`gyrolab.teach.typed.numbers`) — depth of
  parentheses, the digits and the exponent of a typed number;
* ``MAX_POWER`` (the same module) — an exponent is a number ``p/q`` with ``|p|`` and ``q`` at most this;
* :data:`MAX_ANGLE_MULTIPLE` — ``n`` of ``sin(n·α)``, ``q`` of ``sin(p·π/q)``;
* :data:`MAX_ROOTS` — roots (``sqrt``, ``x^(p/q)``);
* :data:`MAX_ROOT_DIGITS` — digits of a number under a root;
* :data:`MAX_DEGREE` — degree of the expanded expression;
* :data:`MAX_TERMS` — terms of the expanded expression (both sides of a fraction);
* :data:`MAX_COEFFICIENT_DIGITS` — digits of the numbers the expansion can reach.

An exponent is never an expression nor a power itself (``10^10^10``, ``2**2**2**2**2``); the argument
of sin, cos, tan or cot holds no other function or root.

Examples
--------
>>> a, b = sp.symbols("alpha beta")
>>> compare_expressions(-sp.sin(b), parse_student_expression("-tg(β)·cos(β)", [a, b]))
'right'
>>> compare_expressions(-sp.sin(b), parse_student_expression("sin(β)(sin(α)² + cos(α)²)", [a, b]))
'opposite'
>>> parse_student_expression("(α+β)^50", [a, b])
Traceback (most recent call last):
...
gyrolab.teach.typed.limits.AnswerLimitError: показник степеня 50 завеликий (дозволено цілі числа від −12 до 12 і дроби
p/q з |p| і q не більше 12)
>>> compare_expressions(sp.sin(b) / 2, parse_student_expression("0,5sin(β)", [a, b]))
'right'
>>> parse_student_expression("−sin α sin β + cos² β/2", [a, b])
-sin(alpha)*sin(beta) + cos(beta)**2/2
>>> t, v = sp.symbols("t v"); parse_student_expression("at² + tv", [sp.Symbol("a"), t, v])
a*t**2 + t*v
>>> J, Je, ad = sp.symbols("J J_e alpha_dot")
>>> parse_student_expression("J (α̇ sin β)²/2 + Jₑ α̇²", [J, Je, ad, b])
J*alpha_dot**2*sin(beta)**2/2 + J_e*alpha_dot**2
"""

from __future__ import annotations

import math
import re
import tokenize
from dataclasses import dataclass

import sympy as sp

from gyrolab.core.invariants import check
from gyrolab.core.notation.expressions import expression_text
from gyrolab.core.notation.locale import MINUS, grouped
from gyrolab.core.notation.symbols import symbol
from gyrolab.core.notation.tex import superscript
from gyrolab.mechanics.rotations import trig_zeros
from gyrolab.teach.typed.limits import (
    LITERAL,
    MAX_POWER,
    SUPERSCRIPT,
    AnswerFormatError,
    AnswerLimitError,
    check_literal,
    check_nesting,
    shorten,
    tokens_of,
    too_long,
)

__all__ = ["parse_student_expression", "compare_expressions"]

#: Characters of an expression (the longest answer of the course, typed back: 207).
MAX_EXPRESSION_LENGTH = 2000
#: Numbers, names and signs of an expression (the longest answer: 87).
MAX_TOKENS = 500
#: Largest ``n`` of ``sin(n·α)`` and ``q`` of ``sin(p·π/q)``: they expand into polynomials of degree n.
MAX_ANGLE_MULTIPLE = 12
#: Roots (``sqrt``, fractional powers) in one expression: sympy merges roots of numbers, at a cost.
MAX_ROOTS = 12
#: Digits of a number under a root: sympy takes out its square (or cube…) factors.
MAX_ROOT_DIGITS = 12
#: Degree of the expression once multiplied out (a DCM element: 3; the largest of the course's answers: 7).
MAX_DEGREE = 16
#: Terms of the expression once multiplied out, sin and cos of sums expanded, both sides of a fraction (the answers: ≤
#: 19).
MAX_TERMS = 400
#: Digits of the numbers that multiplying out can reach.
MAX_COEFFICIENT_DIGITS = 1000


# --------------------------------------------------------------------- the cost of an expression


def _number_digits(q: sp.Rational) -> int:
    """Decimal digits of a rational's numerator and of its denominator (other than 1), counted without printing it.

    >>> _number_digits(sp.Integer(999999999999)), _number_digits(sp.Integer(10**12)), _number_digits(sp.Rational(1, 2))
    (12, 13, 1)
    """
    total = 0
    for k in (abs(int(q.p)), int(q.q)):
        if k != 1 or q.q == 1 and total == 0:
            d = int((max(k.bit_length(), 1) - 1) * 0.3010299956639812) + 1
            total += d + (k >= 10**d)
    return total


def _terms_of_power(terms: int, n: int) -> int:
    """Terms of a sum of ``terms`` terms raised to the ``n``-th power: the monomials of degree n in that many."""
    return math.comb(terms + n - 1, n) if terms > 1 else 1


_SATURATE = 10**30  # an estimate above every limit is kept at this, so that the integers stay small


@dataclass(frozen=True)
class _Cost:
    """Upper bounds on what judging an expression builds: it is written as a fraction N/D, multiplied out.

    Attributes
    ----------
    num, den : int
        Terms of N and of D once every product and power is multiplied out and sin, cos of sums and
        multiple angles expanded.
    deg, deg_den : int
        Total degrees of N and D (each symbol, sine, cosine or root counts 1).
    digits : int
        Decimal digits of the largest number multiplying out can reach.
    inner : int
        Terms multiplied out inside the arguments of functions and roots.
    roots : int
        Roots (fractional powers) in the expression.
    """

    num: int = 1
    den: int = 1
    deg: int = 0
    deg_den: int = 0
    digits: int = 0
    inner: int = 0
    roots: int = 0

    @property
    def terms(self) -> int:
        return self.num + self.den + self.inner


def _capped(**fields) -> _Cost:
    return _Cost(**{k: min(v, _SATURATE) for k, v in fields.items()})


_ATOM = _Cost(deg=1)


def _add_cost(a: _Cost, b: _Cost) -> _Cost:
    """``a + b`` as (n_a·d_b + n_b·d_a) / (d_a·d_b)."""
    return _capped(
        num=a.num * b.den + b.num * a.den,
        den=a.den * b.den,
        deg=max(a.deg + b.deg_den, b.deg + a.deg_den),
        deg_den=a.deg_den + b.deg_den,
        digits=a.digits + b.digits,
        inner=a.inner + b.inner,
        roots=a.roots + b.roots,
    )


def _mul_cost(a: _Cost, b: _Cost) -> _Cost:
    return _capped(
        num=a.num * b.num,
        den=a.den * b.den,
        deg=a.deg + b.deg,
        deg_den=a.deg_den + b.deg_den,
        digits=a.digits + b.digits,
        inner=a.inner + b.inner,
        roots=a.roots + b.roots,
    )


def _inverse_cost(a: _Cost) -> _Cost:
    return _Cost(num=a.den, den=a.num, deg=a.deg_den, deg_den=a.deg, digits=a.digits, inner=a.inner, roots=a.roots)


def _pow_cost(a: _Cost, n: int) -> _Cost:
    """``a**n`` for an integer ``n`` (a negative one swaps numerator and denominator)."""
    k = abs(n)
    powered = _capped(
        num=_terms_of_power(a.num, k),
        den=_terms_of_power(a.den, k),
        deg=a.deg * k,
        deg_den=a.deg_den * k,
        digits=a.digits * k,
        inner=a.inner,
        roots=a.roots,
    )
    return powered if n >= 0 else _inverse_cost(powered)


def _opaque_cost(a: _Cost, p: int = 1, root: bool = False) -> _Cost:
    """A root ``a**(p/q)``, ``exp(a)`` or ``ln(a)``: one unknown of its own; its argument is multiplied out inside."""
    return _capped(deg=1, digits=a.digits * abs(p), inner=a.num + a.den + a.inner, roots=a.roots + root)


def _has_pi(term) -> bool:
    return any(isinstance(f, type(sp.pi)) for f in sp.Mul.make_args(term))


def _trig_expansion(name: str, arg) -> tuple[int, int]:
    """Terms and degree of sin/cos(``arg``) expanded (sums split, multiple angles as polynomials),
    for arg as built and multiplied out.

    ``sin(n·x)`` becomes a polynomial of degree n in sin x, cos x with n//2 + 1 terms; a sum of k terms
    splits into 2^(k-1) products.  Refuses what that would make too large, and an argument with a
    function or root in it.
    """
    if arg.atoms(sp.Function) or any(not p.exp.is_Integer for p in arg.atoms(sp.Pow)):
        raise AnswerLimitError(
            f"в аргументі {name} не може бути інших функцій чи коренів («{name}({shorten(expression_text(arg))})»)"
        )
    terms = degree = 1
    for form in (arg, sp.expand(arg)):
        parts = sp.Add.make_args(form)
        count, deg = 2 ** (len(parts) - 1), 0
        for part in parts:
            coeff, rest = part.as_coeff_Mul(rational=True)
            n = 1
            if rest.free_symbols and coeff.is_Integer:
                n = abs(int(coeff))
            elif _has_pi(rest) and coeff.q > MAX_ANGLE_MULTIPLE:
                raise AnswerLimitError(
                    f"у куті «{shorten(expression_text(part))}» функції {name} завеликий знаменник при π "
                    f"({coeff.q}, дозволено щонайбільше {MAX_ANGLE_MULTIPLE})"
                )
            if n > MAX_ANGLE_MULTIPLE:
                raise AnswerLimitError(
                    f"кратність кута в «{name}({shorten(expression_text(arg))})» завелика ({n}, дозволено "
                    f"щонайбільше {MAX_ANGLE_MULTIPLE})"
                )
            count *= n // 2 + 1
            deg += n
        terms, degree = max(terms, count), max(degree, deg)
    return terms, degree


_TRIG = (sp.sin, sp.cos, sp.tan, sp.cot)


def _trig_cost(func, arg, a: _Cost) -> _Cost:
    terms, degree = _trig_expansion(func.__name__, arg)
    quotient = func in (sp.tan, sp.cot)  # tan = sin/cos, cot = cos/sin
    return _capped(
        num=terms,
        den=terms if quotient else 1,
        deg=degree,
        deg_den=degree if quotient else 0,
        digits=degree // 3 + 1,
        inner=a.num + a.den + a.inner,
        roots=a.roots,
    )


def _cost_of(expr) -> _Cost:
    """The :class:`_Cost` of a sympy expression (ours, or one the parser has built and sympy has rearranged)."""
    if expr.is_Rational:
        return _Cost(digits=_number_digits(expr))
    if expr.is_Add or expr.is_Mul:
        combine = _add_cost if expr.is_Add else _mul_cost
        cost = None
        for arg in expr.args:
            c = _cost_of(arg)
            cost = c if cost is None else combine(cost, c)
        return cost
    if expr.is_Pow:
        base, exponent = expr.args
        if exponent.is_Integer:
            return _pow_cost(_cost_of(base), int(exponent))
        return _opaque_cost(_cost_of(base), exponent.p if exponent.is_Rational else 1, root=True)
    if isinstance(expr, _TRIG):
        return _trig_cost(expr.func, expr.args[0], _cost_of(expr.args[0]))
    if expr.args:  # exp, ln, any other function: an unknown of its own, its arguments multiplied out inside
        costs = [_cost_of(arg) for arg in expr.args]
        cost = costs[0]
        for c in costs[1:]:
            cost = _add_cost(cost, c)
        return _opaque_cost(cost)
    return _ATOM  # a symbol, π, e, i


def _count_text(n: int) -> str:
    """A count for a message: ``12 000``, or ``понад 10⁸`` for a huge one (not written out in full)."""
    return grouped(str(n)) if n < 10**6 else f"понад 10{superscript(len(str(n)) - 1)}"


def _check_cost(cost: _Cost) -> None:
    """Refuse an expression whose exact judging would be costly (see the limits in the module docstring)."""
    degree = max(cost.deg, cost.deg_den)
    if degree > MAX_DEGREE:
        raise AnswerLimitError(
            f"вираз надто складний (після розкриття дужок степінь многочлена — {_count_text(degree)}, "
            f"дозволено щонайбільше {MAX_DEGREE})"
        )
    if cost.terms > MAX_TERMS:
        raise AnswerLimitError(
            f"вираз надто складний (після розкриття дужок доданків — {_count_text(cost.terms)}, дозволено "
            f"щонайбільше {MAX_TERMS})"
        )
    if cost.digits > MAX_COEFFICIENT_DIGITS:
        raise AnswerLimitError(
            f"числа у виразі надто великі (після розкриття дужок цифр у числі — {_count_text(cost.digits)}, "
            f"дозволено щонайбільше {grouped(str(MAX_COEFFICIENT_DIGITS))})"
        )
    if cost.roots > MAX_ROOTS:
        raise AnswerLimitError(
            f"забагато коренів і дробових степенів у виразі ({cost.roots}, дозволено щонайбільше {MAX_ROOTS})"
        )


# --------------------------------------------------------------------- reading

_FUNCTIONS = {
    "sin": sp.sin,
    "cos": sp.cos,
    "tan": sp.tan,
    "tg": sp.tan,
    "cot": sp.cot,
    "ctg": sp.cot,
    "sqrt": sp.sqrt,
    "exp": sp.exp,
    "ln": sp.log,
    "pi": sp.pi,
}
_CALLABLE = {name for name, f in _FUNCTIONS.items() if callable(f)}
_GREEK = {
    "α": "alpha",
    "β": "beta",
    "γ": "gamma",
    "δ": "delta",
    "ε": "epsilon",
    "ζ": "zeta",
    "η": "eta",
    "θ": "theta",
    "ϑ": "vartheta",
    "κ": "kappa",
    "λ": "lambda",
    "μ": "mu",
    "ν": "nu",
    "ξ": "xi",
    "π": "pi",
    "ρ": "rho",
    "σ": "sigma",
    "τ": "tau",
    "φ": "phi",
    "ϕ": "phi",
    "χ": "chi",
    "ψ": "psi",
    "ω": "omega",
    "Ω": "Omega",
}
#: Spellings that stand for each other when the task has only one of them (φ is varphi in the book's tasks).
_VARIANTS = {"phi": "varphi", "varphi": "phi", "theta": "vartheta", "vartheta": "theta", "lambda": "lam"}
_DOTS = {"\u0307": "_dot", "\u0308": "_ddot"}
_OPERATORS = {"+", "-", "*", "/", "**", "^", "(", ")"}
_UNDEFINED = (sp.zoo, sp.nan, sp.oo, -sp.oo)


def _vocabulary(symbols) -> dict[str, object]:
    """The only names a typed expression may use: the task's symbols, their spellings, and a few functions."""
    names = dict(_FUNCTIONS)
    by_name = {s.name: s for s in symbols}
    for name, sym in by_name.items():
        base, dot, suffix = name.partition("_")
        names[name] = sym
        alias = _VARIANTS.get(base)
        if alias and (alias + dot + suffix) not in by_name:
            names[alias + dot + suffix] = sym
    for name, sym in by_name.items():  # as the key writes it: J_1Y is shown «J1Y», and may be typed so
        shown = symbol(name).text
        if shown.isascii() and shown.isidentifier() and shown not in names:
            names[shown] = sym
    for name in list(names):  # `lambda` is a Python keyword: it is typed as lambda, read as lambda_
        if name.split("_")[0] == "lambda":
            names[name.replace("lambda", "lambda_", 1)] = names.pop(name)
    return names


def _spell_out(text: str) -> str:
    """Greek letters (with a dot above for a time derivative) become names, `lambda` becomes `lambda_`,
    ``x²`` is ``x**(2)``."""

    def greek(m):
        return f" {_GREEK[m.group(1)]}{_DOTS.get(m.group(2) or '', '')} "

    text = re.sub(r"([" + "".join(_GREEK) + r"])([\u0307\u0308])?", greek, text)
    text = re.sub(r"[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+", lambda m: f"**({m.group().translate(SUPERSCRIPT)})", text)
    text = re.sub(r"\blambda(?=\b|_)", "lambda_", text)
    text = re.sub(r"(?<=\d),(?=\d)", ".", text)  # a decimal comma: no function takes two arguments
    text = re.sub("[·⋅∙•×]", "*", text)  # multiplication as typed, Word's dots among them
    return text.replace("−", "-").translate(str.maketrans("", "", "\u200b"))


def _book_symbols(text: str, vocabulary) -> str:
    """The task's symbols typed as the book (and the key) writes them — ``Jₑ``, ``δ̇₁``, ``β*`` — as their names.

    Only the symbols of the task, by their text from :func:`gyrolab.core.notation.symbols.symbol`, longest first
    (``α̇`` before ``α``); a plain Greek letter is left to :func:`_spell_out`.
    """
    spelled = {}
    for value in vocabulary.values():
        if isinstance(value, sp.Symbol):
            shown = symbol(value.name).text
            if shown != value.name and not shown.isascii() and len(shown) > 1:
                spelled[shown] = value.name
    for shown in sorted(spelled, key=len, reverse=True):
        if shown in text:
            text = text.replace(shown, f" {spelled[shown]} ")  # «lambda…» becomes lambda_… in _spell_out, as typed
    return text


def _split_letters(tokens, vocabulary) -> list:
    """A name the task does not have, made of letters each of which is one of its one-letter symbols, is their
    product, as mathematics juxtaposes letters: ``at²`` is a·t² where the task has a and t (and no «at»)."""
    out = []
    for tok in tokens:
        if (
            tok.type == tokenize.NAME
            and tok.string not in vocabulary
            and len(tok.string) > 1
            and all(ch in vocabulary and ch not in _FUNCTIONS for ch in tok.string)
        ):
            row, col = tok.start
            out += [
                tokenize.TokenInfo(tokenize.NAME, ch, (row, col + k), (row, col + k + 1), tok.line)
                for k, ch in enumerate(tok.string)
            ]
        else:
            out.append(tok)
    return out


def _names_text(vocabulary) -> str:
    """The task's symbols as the book writes them: «α, β, γ, α̇» (each may be typed so, or spelled: alpha, alpha_dot)."""
    names = sorted({v.name for v in vocabulary.values() if isinstance(v, sp.Symbol)})
    return ", ".join(symbol(n).text for n in names)


def _check_tokens(tokens, vocabulary) -> None:
    """Every token is a known name, a plain number or an arithmetic sign (nothing else reaches the parser)."""
    for tok in tokens:
        if tok.type == tokenize.NEWLINE:  # a second line: the parser refuses it
            continue
        if tok.type == tokenize.NAME:
            if tok.string not in vocabulary:
                raise AnswerFormatError(
                    f"невідоме ім’я «{shorten(tok.string.replace('lambda_', 'lambda'))}»; у цій задачі є "
                    f"{_names_text(vocabulary)}"
                )
        elif tok.type == tokenize.NUMBER:
            if not LITERAL.fullmatch(tok.string):
                raise AnswerFormatError(f"незрозуміле число «{shorten(tok.string)}»")
        elif tok.type == tokenize.OP and tok.string in _OPERATORS:
            continue
        elif tok.string == ",":
            raise AnswerFormatError(
                "кома у виразі може стояти лише між цифрами числа (0,5); аргумент функції — один, у дужках"
            )
        else:
            raise AnswerFormatError(f"недозволений символ «{shorten(tok.string)}»")


class _Syntax(Exception):
    """The tokens do not form an expression."""


def _joined(tokens) -> str:
    """Tokens as typed, for a message: a space only between two names or numbers (``sin(alpha)^2``)."""
    out = []
    for tok in tokens:
        if out and tok.type in (tokenize.NAME, tokenize.NUMBER) and out[-1][0] in (tokenize.NAME, tokenize.NUMBER):
            out.append((None, " "))
        out.append((tok.type, tok.string))
    return "".join(s for _, s in out)


@dataclass(frozen=True)
class _Node:
    """A parsed piece: the sympy expression, what judging it will cost, and whether it holds a power."""

    expr: object
    cost: _Cost
    powered: bool = False


class _ExpressionParser:
    """Recursive descent over the checked tokens, with Python's precedence and sympy's implicit multiplication.

    ::

        sum     := product (("+" | "-") product)*
        product := unary (("*" | "/") unary | power)*      juxtaposition multiplies: 2cos(β)cos(γ)
        unary   := ("+" | "-") unary | power
        power   := primary [("**" | "^") unary]            the exponent: a number, without a power
        primary := NUMBER | NAME | FUNCTION "(" sum ")" | "(" sum ")"

    Each node's cost is bounded (:func:`_check_cost`) before sympy builds it, so that building is cheap.
    """

    def __init__(self, tokens, vocabulary):
        self.tokens = tokens
        self.vocabulary = vocabulary
        self.pos = 0

    def parse(self) -> _Node:
        node = self.sum()
        if self.pos != len(self.tokens):
            raise _Syntax
        return node

    def peek(self) -> str:
        return self.tokens[self.pos].string if self.pos < len(self.tokens) else ""

    def take(self):
        if self.pos >= len(self.tokens):
            raise _Syntax
        self.pos += 1
        return self.tokens[self.pos - 1]

    def starts_operand(self) -> bool:
        if self.pos >= len(self.tokens):
            return False
        tok = self.tokens[self.pos]
        return tok.type in (tokenize.NAME, tokenize.NUMBER) or tok.string == "("

    def sum(self) -> _Node:
        first = self.product()
        terms, cost, powered = [first.expr], first.cost, first.powered
        while self.peek() in ("+", "-"):
            sign = self.take().string
            node = self.product()
            cost = _add_cost(cost, node.cost)
            _check_cost(cost)
            terms.append(node.expr if sign == "+" else -node.expr)
            powered |= node.powered
        if len(terms) == 1:
            return first
        return _Node(sp.Add(*terms), cost, powered)

    def product(self) -> _Node:
        first = self.unary()
        factors, cost, powered = [first.expr], first.cost, first.powered
        while True:
            if self.peek() in ("*", "/"):
                op = self.take().string
                node = self.unary()
            elif self.starts_operand():
                op, node = "*", self.power()
            else:
                break
            cost = _mul_cost(cost, node.cost if op == "*" else _inverse_cost(node.cost))
            _check_cost(cost)
            factors.append(node.expr if op == "*" else 1 / node.expr)
            powered |= node.powered
        if len(factors) == 1:
            return first
        return _Node(sp.Mul(*factors), cost, powered)

    def unary(self) -> _Node:
        if self.peek() in ("+", "-"):
            sign = self.take().string
            node = self.unary()
            return node if sign == "+" else _Node(-node.expr, node.cost, node.powered)
        return self.power()

    def power(self) -> _Node:
        begin = self.pos
        base = self.primary()
        if self.peek() not in ("**", "^"):
            return base
        self.take()
        return self.raised(base, begin)

    def raised(self, base: _Node, begin: int) -> _Node:
        """``base`` to the power that follows (the ``**`` or ``^`` taken): a number, bounded, and what it costs."""
        start = self.pos
        exponent = self.unary()
        shown = _joined(self.tokens[start : self.pos])
        if exponent.powered:
            raise AnswerLimitError(
                f"степінь у показнику степеня не дозволено («{shorten(_joined(self.tokens[begin : self.pos]))}»; "
                "показник — число, наприклад «cos(β)^2»)"
            )
        e = exponent.expr
        if not e.is_Rational:
            raise AnswerFormatError(
                f"показник степеня має бути числом (наприклад «cos(β)^2», «x^(1/2)»), а не «{shorten(shown)}»"
            )
        if abs(e.p) > MAX_POWER or e.q > MAX_POWER:
            raise AnswerLimitError(
                f"показник степеня {shorten(shown)} завеликий (дозволено цілі числа від {MINUS}{MAX_POWER} до "
                f"{MAX_POWER} і дроби p/q з |p| і q не більше {MAX_POWER})"
            )
        if e.is_Integer:
            cost = _pow_cost(base.cost, int(e))
        else:
            if base.expr.is_Rational and _number_digits(base.expr) > MAX_ROOT_DIGITS:
                raise AnswerLimitError(
                    f"у числі під коренем забагато цифр ({_number_digits(base.expr)}, дозволено щонайбільше "
                    f"{MAX_ROOT_DIGITS})"
                )
            cost = _opaque_cost(base.cost, e.p, root=True)
        _check_cost(cost)
        return _Node(base.expr**e, cost, True)

    def bare(self, name: str, begin: int) -> _Node:
        """A function written as mathematics writes it, without parentheses — ``sin β``, ``cos² β``, ``sin λt`` (how
        the key and the book write it): its argument is the letters and numbers juxtaposed after it, up to a sign, a
        parenthesis or another function; a power written after the function's name (``cos²``) raises its value."""
        power_at = None
        if self.peek() in ("**", "^"):  # cos² β, cos^2 β, cos^(2) β: (cos β)²
            power_at = self.pos
            self.take()
            exponent_at = self.pos
            if self.peek() == "(":
                self.take()
                depth = 1
                while depth:
                    depth += {"(": 1, ")": -1}.get(self.take().string, 0)
            elif self.take().type != tokenize.NUMBER:
                raise _Syntax
            end = self.pos
        factors = []
        while (
            self.pos < len(self.tokens)
            and self.tokens[self.pos].type in (tokenize.NAME, tokenize.NUMBER)
            and self.tokens[self.pos].string not in _CALLABLE
        ):
            factors.append(self.primary())
        if not factors:
            raise _Syntax
        if self.peek() in ("**", "^"):  # sin β² is sin(β²) to one reader and (sin β)² to another
            raise AnswerFormatError(
                f"степінь після аргументу функції {name} без дужок неоднозначний: пишіть «{name}(β)^2» "
                f"або «{name}(β^2)»"
            )
        cost = factors[0].cost
        for f in factors[1:]:
            cost = _mul_cost(cost, f.cost)
            _check_cost(cost)
        value = self.apply(name, self.vocabulary[name], _Node(sp.Mul(*[f.expr for f in factors]), cost))
        if power_at is None:
            return value
        after, self.pos = self.pos, exponent_at  # read the exponent where it was written: «(2)», «2»
        node = self.raised(value, begin)
        if self.pos != end:
            raise _Syntax
        self.pos = after
        return node

    def primary(self) -> _Node:
        tok = self.take()
        if tok.type == tokenize.NUMBER:
            check_literal(tok.string)
            value = sp.Rational(tok.string)
            return _Node(value, _Cost(digits=_number_digits(value)))
        if tok.type == tokenize.NAME:
            if tok.string not in _CALLABLE:
                return _Node(self.vocabulary[tok.string], _ATOM)
            if self.peek() != "(":
                return self.bare(tok.string, self.pos - 1)
            self.take()
            arg = self.sum()
            if self.take().string != ")":
                raise _Syntax
            return self.apply(tok.string, self.vocabulary[tok.string], arg)
        if tok.string == "(":
            node = self.sum()
            if self.take().string != ")":
                raise _Syntax
            return node
        raise _Syntax

    def apply(self, name: str, func, arg: _Node) -> _Node:
        if func in _TRIG:
            cost = _trig_cost(func, arg.expr, arg.cost)
        elif func is sp.sqrt:
            if arg.expr.is_Rational and _number_digits(arg.expr) > MAX_ROOT_DIGITS:
                raise AnswerLimitError(
                    f"у числі під коренем забагато цифр ({_number_digits(arg.expr)}, дозволено щонайбільше "
                    f"{MAX_ROOT_DIGITS})"
                )
            cost = _opaque_cost(arg.cost, root=True)
        else:
            cost = _opaque_cost(arg.cost)
        _check_cost(cost)
        built = func(arg.expr)
        if func in _TRIG and not isinstance(built, _TRIG):  # sympy evaluated it: sin(π/4) = √2/2, cos(π/2 − β) = sin β
            cost = _cost_of(built)
            _check_cost(cost)
        return _Node(built, cost, arg.powered or func is sp.sqrt)


def parse_student_expression(text: str, symbols) -> sp.Expr:
    """Parse a typed expression using only ``symbols`` (sympy symbols) and sin, cos, tan, sqrt, exp, ln, pi.

    The cost of judging it is bounded first (the limits of the module docstring).

    >>> a, b = sp.symbols("alpha beta")
    >>> parse_student_expression("sin(α) · cos(β)^2", [a, b])
    sin(alpha)*cos(beta)**2
    >>> parse_student_expression("__import__('os')", [a, b])
    Traceback (most recent call last):
    ...
    gyrolab.teach.typed.limits.AnswerFormatError: невідоме ім’я «__import__»; у цій задачі є α, β
    >>> parse_student_expression("sin(α)**100000", [a, b])
    Traceback (most recent call last):
    ...
    gyrolab.teach.typed.limits.AnswerLimitError: показник степеня 100000 завеликий (дозволено цілі числа від −12 до 12 і
    дроби p/q з |p| і q не більше 12)
    """
    text = str(text)
    if len(text) > MAX_EXPRESSION_LENGTH:
        raise too_long("вираз", len(text), MAX_EXPRESSION_LENGTH)
    vocabulary = _vocabulary(symbols)
    source = _spell_out(_book_symbols(text, vocabulary)).strip()
    if not source:
        raise AnswerFormatError("введіть вираз")
    check_nesting(source, "у виразі")
    tokens = _split_letters(tokens_of(source), vocabulary)
    if len(tokens) > MAX_TOKENS:
        raise AnswerLimitError(
            f"вираз задовгий (чисел, імен і знаків у ньому — {grouped(str(len(tokens)))}, дозволено "
            f"щонайбільше {MAX_TOKENS})"
        )
    _check_tokens(tokens, vocabulary)
    if len(tokens) == 1 and tokens[0].string in _CALLABLE:
        raise AnswerFormatError(f"«{text}» — не вираз")
    try:
        expr = _ExpressionParser(tokens, vocabulary).parse().expr
    except _Syntax:
        raise AnswerFormatError(f"не вдалося прочитати вираз «{text}»") from None
    if expr.has(*_UNDEFINED):
        raise AnswerFormatError(f"вираз «{shorten(text)}» не визначений (ділення на нуль)")
    return expr


# --------------------------------------------------------------------- comparing


def _fraction(expr):
    """``expr`` as (numerator, denominator), neither with a negative power: tan = sin/cos, cot = cos/sin."""
    if expr.is_Add:
        plain, fractions = [], []
        for arg in expr.args:
            n, d = _fraction(arg)
            (plain if d == 1 else fractions).append((n, d))
        num, den = sp.Add(*[n for n, _ in plain]), sp.Integer(1)
        for n, d in fractions:
            num, den = num * d + n * den, den * d
        return num, den
    if expr.is_Mul:
        nums, dens = zip(*(_fraction(arg) for arg in expr.args))
        return sp.Mul(*nums), sp.Mul(*dens)
    if expr.is_Pow and expr.exp.is_Integer:
        n, d = _fraction(expr.base)
        k = int(expr.exp)
        return (n**k, d**k) if k >= 0 else (d**-k, n**-k)
    if isinstance(expr, sp.tan):
        return sp.sin(expr.args[0]), sp.cos(expr.args[0])
    if isinstance(expr, sp.cot):
        return sp.cos(expr.args[0]), sp.sin(expr.args[0])
    return expr, sp.Integer(1)


def _as_unknowns(expr, unknowns: dict):
    """Every root, exp, ln and irrational number of a multiplied-out ``expr`` replaced by an unknown of its own."""
    if expr.is_Rational or expr.is_Symbol:
        return expr
    if expr.is_Add or expr.is_Mul or isinstance(expr, (sp.sin, sp.cos)):
        return expr.func(*(_as_unknowns(arg, unknowns) for arg in expr.args))
    if expr.is_Pow and expr.exp.is_Integer and expr.exp >= 0:
        return _as_unknowns(expr.base, unknowns) ** expr.exp
    if expr not in unknowns:
        unknowns[expr] = sp.Dummy(f"u{len(unknowns)}")
    return unknowns[expr]


def _is_trig_polynomial(expr) -> bool:
    """Only what :func:`trig_zero` reduces in its polynomial ring: +, ×, powers ≥ 0, symbols, rationals, sin, cos."""
    if expr.is_Rational or expr.is_Symbol:
        return True
    if expr.is_Add or expr.is_Mul:
        return all(_is_trig_polynomial(arg) for arg in expr.args)
    if expr.is_Pow:
        return expr.exp.is_Integer and expr.exp >= 0 and _is_trig_polynomial(expr.base)
    return isinstance(expr, (sp.sin, sp.cos)) and _is_trig_polynomial(expr.args[0])


def _as_trig_polynomials(exprs) -> list:
    """``exprs`` (no denominators, cost already bounded) as polynomials in symbols, sines and cosines,
    for :func:`trig_zeros`.

    π and other constants, exp and ln become unknowns before anything expands (so that no sin(π/257) is
    rewritten in radicals, and no product of exponentials is merged and split again), roots after
    multiplying out (so that √3·√3 is 3 first); the same unknown in every expression.
    """
    out, unknowns = [], {}
    for expr in exprs:
        if not _is_trig_polynomial(expr):
            early = [a for a in expr.atoms() if a.is_number and not a.is_Rational]
            early += [f for f in expr.atoms(sp.Function) if not isinstance(f, (sp.sin, sp.cos))]
            for atom in sorted(early, key=sp.default_sort_key):
                unknowns.setdefault(atom, sp.Dummy(f"u{len(unknowns)}"))
            expr = expr.xreplace({a: unknowns[a] for a in early})
            if not _is_trig_polynomial(expr):  # roots: multiplied out first
                expr = _as_unknowns(sp.expand(expr), unknowns)
                if not _is_trig_polynomial(expr):
                    check(False, f"{shorten(sp.sstr(expr), 200)} should be a polynomial in symbols, sines and cosines")
        out.append(expr)
    return out


def _identically_zero(*exprs) -> list[bool]:
    """Exact, in one polynomial ring: is each of ``exprs`` zero for every value of its symbols?"""
    return trig_zeros(sp.Matrix(_as_trig_polynomials(exprs)))


def _angle_terms(exprs):
    """Every term ``c·m`` of the arguments of sin, cos, tan and cot in ``exprs``: its rational ``c`` and monomial
    ``m``."""
    for expr in exprs:
        for f in expr.atoms(*_TRIG):
            for term in sp.Add.make_args(sp.expand(f.args[0])):
                yield term.as_coeff_Mul(rational=True)


def _whole_angles(*exprs) -> tuple:
    """``exprs`` with every angle a whole multiple: where an argument of sin, cos, tan or cot has a fraction of an
    angle (``sin(β/2)`` beside ``sin β``, ``cos(λt/2)``), one symbol of that angle is written as L times a new one, L
    the least common denominator (β = 2u: sin u, sin 2u), so that the polynomial test expands the double angles.

    Exact (β ↦ 2u is one to one); the multiples that result are bounded by :data:`MAX_ANGLE_MULTIPLE`.

    >>> b = sp.Symbol("beta")
    >>> _whole_angles(-sp.sin(b), -2 * sp.sin(b / 2) * sp.cos(b / 2))
    (-sin(2*_beta), -2*sin(_beta)*cos(_beta))
    """
    denominators: dict = {}
    for c, monomial in _angle_terms(exprs):
        if c.q > 1:
            linear = sorted((x for x in monomial.free_symbols if monomial.as_powers_dict().get(x) == 1), key=str)
            if linear:
                denominators[linear[0]] = math.lcm(denominators.get(linear[0], 1), int(c.q))
    if not denominators:
        return exprs
    scaled = {x: q * sp.Dummy(x.name) for x, q in sorted(denominators.items(), key=lambda kv: kv[0].name)}
    out = tuple(expr.xreplace(scaled) for expr in exprs)
    for c, monomial in _angle_terms(out):
        if c.is_Integer and abs(c) > MAX_ANGLE_MULTIPLE and monomial.free_symbols:
            names = {s.name for s in monomial.free_symbols}
            x = next(x for x in sorted(denominators, key=str) if x.name in names)  # only scaled angles grow
            raise AnswerLimitError(
                f"кути виразу з {symbol(x.name).text} надто різні: зведені до спільної частини "
                f"{symbol(x.name).text}/{denominators[x]}, вони дають кратність {abs(c)} (дозволено щонайбільше "
                f"{MAX_ANGLE_MULTIPLE})"
            )
    _check_cost(_add_cost(*(_cost_of(e) for e in out)))
    return out


def compare_expressions(ours, typed) -> str:
    """The typed expression against ours, exactly: ``"right"``, ``"opposite"`` (right but for the sign) or ``"wrong"``.

    Parameters
    ----------
    ours : sympy.Expr
        Our answer (a polynomial in the task's symbols, their sines and cosines).
    typed : sympy.Expr
        What :func:`parse_student_expression` read.

    Raises
    ------
    AnswerLimitError
        If proving it would cost too much (ours and the typed one together, cross-multiplied).
    AnswerFormatError
        If the typed expression has a denominator that is identically zero.

    >>> b = sp.Symbol("beta")
    >>> compare_expressions(-sp.sin(b), parse_student_expression("-sin(β)/(sin(β)^2+cos(β)^2)", [b]))
    'right'
    """
    _check_cost(_add_cost(_cost_of(ours), _cost_of(typed)))
    ours, typed = _whole_angles(ours, typed)
    n_ours, d_ours = _fraction(ours)
    n_typed, d_typed = _fraction(typed)
    if not d_typed.is_number and _identically_zero(d_typed)[0]:
        raise AnswerFormatError("вираз не визначений: знаменник тотожно дорівнює нулю")
    left, right = n_ours * d_typed, n_typed * d_ours
    if ours == 0:
        return "right" if _identically_zero(left - right)[0] else "wrong"
    same, opposite = _identically_zero(left - right, left + right)  # one ring for both: cheaper than two tests
    return "right" if same else "opposite" if opposite else "wrong"
