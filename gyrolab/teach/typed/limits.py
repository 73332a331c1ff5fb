"""What every reader of typed text shares: the limits of what is read, the errors, tokens and literals.

A student can type anything, on a JupyterHub node shared with others, so nothing typed is evaluated before it is
known to be small (:mod:`gyrolab.teach.typed.numbers`, :mod:`gyrolab.teach.typed.expressions`).  What is out of
proportion raises :class:`AnswerLimitError`, whose Ukrainian message names the value and the limit:

* :data:`MAX_ANSWER_LENGTH` — characters of a number with its unit, of a unit, of a word;
* :data:`MAX_NESTING` — depth of parentheses (of an expression too);
* :data:`MAX_NUMBER_DIGITS` — digits of one typed number;
* :data:`MAX_DECIMAL_EXPONENT` — ``k`` of ``10^k``: of a number, and of a unit's scale;
* :data:`MAX_POWER` — the power of a unit (and ``|p|``, ``q`` of an exponent ``p/q``).

Examples
--------
>>> check_literal("1e-400")
Traceback (most recent call last):
...
gyrolab.teach.typed.limits.AnswerLimitError: порядок числа «1e-400» поза межами (дозволено від 10⁻³⁰⁰ до 10³⁰⁰)
>>> [t.string for t in tokens_of("a*cos(b)")]
['a', '*', 'cos', '(', 'b', ')']
"""

from __future__ import annotations

import io
import re
import tokenize

from gyrolab.core.invariants import check
from gyrolab.core.notation.locale import grouped
from gyrolab.core.notation.tex import superscript
from gyrolab.core.notation.words import counted

__all__ = [
    "AnswerFormatError",
    "AnswerLimitError",
    "MAX_ANSWER_LENGTH",
    "MAX_NESTING",
    "MAX_NUMBER_DIGITS",
    "MAX_DECIMAL_EXPONENT",
    "MAX_POWER",
    "DECIMAL_RANGE",
    "too_long",
    "shorten",
    "tokens_of",
    "check_nesting",
    "check_literal",
    "check_decimal_exponent",
    "LITERAL",
    "SUPERSCRIPT",
]

#: Characters of a number with its unit (``"7,29·10^-5 Н·м"``: 15), of a unit alone, or of a word.
MAX_ANSWER_LENGTH = 200
#: Depth of parentheses, a function's own included (the answers: 2).
MAX_NESTING = 12
#: Digits of one typed number (a float printed in full has 17).
MAX_NUMBER_DIGITS = 30
#: ``k`` of ``10^k``, of a typed number and of a unit's scale: a double holds up to 10^308.
MAX_DECIMAL_EXPONENT = 300
#: Largest exponent: ``|p|`` and ``q`` of ``x^(p/q)``, the power of a unit (``м²``: 2).
MAX_POWER = 12


#: The range of a typed number, and of a unit's scale, as the messages name it: «від 10⁻³⁰⁰ до 10³⁰⁰».
DECIMAL_RANGE = f"від 10{superscript(-MAX_DECIMAL_EXPONENT)} до 10{superscript(MAX_DECIMAL_EXPONENT)}"


class AnswerFormatError(ValueError):
    """What the student typed cannot be read; the message (Ukrainian) says why."""


class AnswerLimitError(AnswerFormatError):
    """What the student typed is too long, too large or too costly to judge; the message names the limit."""


def too_long(what: str, n: int, limit: int) -> AnswerLimitError:
    """The error for a text of ``n`` characters where ``limit`` are allowed (``what``: «вираз», «запис числа»…).

    >>> print(too_long("вираз", 12000, 2000)), print(too_long("запис числа", 201, 200))
    вираз задовгий (12 000 символів, дозволено щонайбільше 2000)
    запис числа задовгий (201 символ, дозволено щонайбільше 200)
    (None, None)
    """
    return AnswerLimitError(f"{what} задовгий ({counted(n, 'символ')}, дозволено щонайбільше {grouped(str(limit))})")


def shorten(text: str, limit: int = 40) -> str:
    """``text`` for a message: at most ``limit`` characters.

    >>> shorten("9" * 5000, 8)
    '9999999…'
    """
    return text if len(text) <= limit else text[: limit - 1] + "…"


# --------------------------------------------------------------------- tokens and literals

#: Superscript digits and signs (``м²``, ``с⁻¹``, ``10⁻⁵``) as plain ones.
SUPERSCRIPT = str.maketrans("⁻⁺⁰¹²³⁴⁵⁶⁷⁸⁹", "-+0123456789")
#: A plain number as Python's tokenizer reads it: digits, a point, an exponent (no ``1_000``, ``0x1f``, ``1j``).
LITERAL = re.compile(r"(?P<mantissa>\d+\.?\d*|\.\d+)(?:[eE](?P<exponent>[-+]?\d+))?")


def check_decimal_exponent(power: str, shown: str) -> int:
    """The ``k`` of a typed ``10^k`` (a string of digits with a sign), refused beyond :data:`MAX_DECIMAL_EXPONENT`."""
    digits = power.lstrip("+-").lstrip("0")
    if len(digits) > len(str(MAX_DECIMAL_EXPONENT)) or int(digits or 0) > MAX_DECIMAL_EXPONENT:
        raise AnswerLimitError(f"порядок числа «{shorten(shown)}» поза межами (дозволено {DECIMAL_RANGE})")
    return int(power)


def check_literal(literal: str) -> None:
    """A number as written (``"0.5"``, ``"1e-5"``): at most :data:`MAX_NUMBER_DIGITS` digits and a bounded exponent."""
    m = LITERAL.fullmatch(literal)
    check(m is not None, f"{literal!r} should have been refused before as not a number")
    digits = sum(ch.isdigit() for ch in m.group("mantissa"))
    if digits > MAX_NUMBER_DIGITS:
        raise AnswerLimitError(
            f"у числі «{shorten(literal)}» забагато цифр ({digits}, дозволено щонайбільше {MAX_NUMBER_DIGITS})"
        )
    if m.group("exponent"):
        check_decimal_exponent(m.group("exponent"), literal)


def tokens_of(text: str) -> list[tokenize.TokenInfo]:
    """Python's tokens of ``text`` (what pint and the expression parser see), without the line structure."""
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(text).readline))
    except (tokenize.TokenError, IndentationError, SyntaxError):
        raise AnswerFormatError("незбалансовані дужки або незавершений вираз") from None
    skip = (tokenize.NL, tokenize.ENDMARKER, tokenize.INDENT, tokenize.DEDENT, tokenize.COMMENT)
    tokens = [t for t in tokens if t.type not in skip and not (t.type == tokenize.ERRORTOKEN and t.string.isspace())]
    while tokens and tokens[-1].type == tokenize.NEWLINE and not tokens[-1].string.strip():
        tokens.pop()
    return tokens


def _nesting(text: str) -> int:
    """The deepest nesting of parentheses in ``text`` (counted on the characters: before any tokenizer runs)."""
    depth = deepest = 0
    for ch in text:
        if ch == "(":
            depth += 1
            deepest = max(deepest, depth)
        elif ch == ")":
            depth -= 1
    return deepest


def check_nesting(text: str, where: str) -> None:
    """Refuse ``text`` if its parentheses nest deeper than :data:`MAX_NESTING` (``where``: «у виразі», «в одиниці»).

    >>> check_nesting("(" * 13 + ")" * 13, "у виразі")
    Traceback (most recent call last):
    ...
    gyrolab.teach.typed.limits.AnswerLimitError: забагато вкладених дужок у виразі (глибина 13, дозволено щонайбільше
    12)
    """
    depth = _nesting(text)
    if depth > MAX_NESTING:
        raise AnswerLimitError(
            f"забагато вкладених дужок {where} (глибина {depth}, дозволено щонайбільше {MAX_NESTING})"
        )
