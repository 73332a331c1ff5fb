"""A number with its unit, as a student types it, read with bounded cost; and what every reader of typed text shares.

:func:`parse_student_number` reads ``"0,196 1/с"``, ``"833 Гц"``, ``"4 334,6 Н"``, ``"7,29·10^-5 Н·м"``,
``"1.31e-4″"`` or ``"10⁻⁵ Н·м"``: a decimal comma or point, spaces between thousands, e-notation,
``·10^k`` or a bare power of ten; the digits typed carry the value's precision.
:func:`parse_student_unit` reads the unit: Ukrainian names (``с, хв, год, діб, м, км, кг, Н, Дж, Гц,
Вт, рад, об, °, ″``, with the prefixes ``мк, м, с, к, М, Г``) or pint's (``s, Hz, kN``…), joined by
``·``, ``*``, ``/`` or a space, with powers ``м²``, ``с^-1``.

Bounded cost
------------
Nothing typed is evaluated before it is known to be small (the limits of :mod:`gyrolab.teach.typed.limits`):
pint's parser (which evaluates ``**`` too, with Python's integers: ``10**10**10`` would take minutes and gigabytes)
sees a unit only when it is a product of units and numbers with small integer powers, no power of a power, and a
scale within 10^±``MAX_DECIMAL_EXPONENT``.  :func:`unit_quantity` reads the book's units (trusted) too.

Examples
--------
>>> parse_student_number("0,833 кГц").quantity
<Quantity(0.833, 'kilohertz')>
>>> parse_student_number("833 Гц^10^10")
Traceback (most recent call last):
...
gyrolab.teach.typed.limits.AnswerLimitError: степінь у показнику степеня не дозволено («Гц^10^10»)

The messages are Ukrainian sentences for the student, without a colon of their own (the judge puts them after
«Не вдалося прочитати відповідь:»): what is typed is echoed in «», a power of ten as ·10ⁿ (``10⁻³⁰⁰``), the minus
sign −, a count with its noun agreeing (:func:`gyrolab.core.notation.words.counted`).
"""

from __future__ import annotations

import math
import re
import tokenize
from dataclasses import dataclass
from decimal import Decimal

import pint

from gyrolab.core.notation.locale import MINUS
from gyrolab.core.notation.units import UK_UNIT_NAMES
from gyrolab.core.printed import PrintedNumber
from gyrolab.core.units import ureg
from gyrolab.teach.typed.limits import (
    DECIMAL_RANGE,
    LITERAL,
    MAX_ANSWER_LENGTH,
    MAX_DECIMAL_EXPONENT,
    MAX_NUMBER_DIGITS,
    MAX_POWER,
    SUPERSCRIPT,
    AnswerFormatError,
    AnswerLimitError,
    check_decimal_exponent,
    check_literal,
    check_nesting,
    shorten,
    tokens_of,
    too_long,
)

__all__ = ["StudentNumber", "parse_student_number", "unit_quantity"]

# --------------------------------------------------------------------- units

#: Ukrainian unit names (the book's, from :mod:`gyrolab.core.units`) and a few more a student may type.
_UK_UNITS = {uk.rstrip("."): name for name, uk in UK_UNIT_NAMES.items() if uk.isalpha() or uk.endswith(".")}
_UK_UNITS.update(
    {
        "доба": "day",
        "доби": "day",
        "діб": "day",
        "д": "day",
        "рік": "year",
        "роки": "year",
        "років": "year",
        "р": "year",
        "об": "revolution",
        "град": "degree",
        "хв": "minute",
        "год": "hour",
        "т": "metric_ton",
        "раз": "dimensionless",
        "рази": "dimensionless",
        "разів": "dimensionless",
        "c": "second",
    }  # a Latin c typed for the Cyrillic с: the speed of light is never meant
)
#: Units that take SI prefixes, and the prefixes, in Ukrainian.
_PREFIXABLE = {
    "м": "meter",
    "с": "second",
    "г": "gram",
    "Н": "newton",
    "Дж": "joule",
    "Гц": "hertz",
    "Вт": "watt",
    "рад": "radian",
}
_PREFIXES = {"мк": "micro", "н": "nano", "м": "milli", "с": "centi", "к": "kilo", "М": "mega", "Г": "giga"}
_SIGNS = {"°": " degree ", "″": " arcsecond ", '"': " arcsecond ", "′": " arcminute ", "'": " arcminute "}


def _unit_word(word: str) -> str:
    bare = word.rstrip(".")
    if bare in _UK_UNITS:
        return _UK_UNITS[bare]
    for prefix, si in _PREFIXES.items():
        if bare.startswith(prefix) and bare[len(prefix) :] in _PREFIXABLE:
            return si + _PREFIXABLE[bare[len(prefix) :]]
    if bare.isascii():
        return bare
    raise AnswerFormatError(f"невідома одиниця «{shorten(word)}»")


class _UnitSyntax(Exception):
    """The unit's tokens do not form a product of powers of units and numbers."""


def _check_unit_text(source: str, typed: str) -> None:
    """Refuse, before pint evaluates it, a unit (already spelled in pint's names) whose evaluation is not small.

    The grammar is a product (``*``, ``/`` or juxtaposition) of factors; a factor is a unit name, a
    number or a parenthesized product, with an optional power ``** n``, ``n`` a signed integer (also in
    parentheses).  An exponent may not be a power (``10**10**10``), a powered group may hold no power,
    a unit's exponent is at most :data:`MAX_POWER`, and the scale of the unit (its numbers, raised to
    their powers) lies within 10^±:data:`MAX_DECIMAL_EXPONENT`.  Binary ``+`` and ``-`` are not part of a unit.
    """
    check_nesting(typed, "в одиниці")
    tokens = tokens_of(source)
    pos = 0
    scale = 0.0  # sum of |log10| of the numbers, times their powers: bounds the unit's magnitude

    def peek() -> str:
        return tokens[pos].string if pos < len(tokens) else ""

    def integer_exponent(limit: int) -> int:
        """``n`` of ``** n`` (a signed integer, maybe in parentheses), refused beyond ``limit`` or raised to a power."""
        nonlocal pos
        parenthesized = peek() == "("
        pos += parenthesized
        sign = ""
        if peek() in ("+", "-"):
            sign = peek()
            pos += 1
        if pos >= len(tokens) or tokens[pos].type != tokenize.NUMBER or not tokens[pos].string.isdigit():
            raise AnswerFormatError(f"показник степеня в одиниці «{shorten(typed)}» має бути цілим числом")
        digits = tokens[pos].string.lstrip("0") or "0"
        pos += 1
        if (
            peek() in ("**", "^")
            or parenthesized
            and peek() == ")"
            and pos + 1 < len(tokens)
            and tokens[pos + 1].string in ("**", "^")
        ):
            raise AnswerLimitError(f"степінь у показнику степеня не дозволено («{shorten(typed)}»)")
        if parenthesized:
            if peek() != ")":
                raise _UnitSyntax
            pos += 1
        if len(digits) > len(str(limit)) or int(digits) > limit:
            raise AnswerLimitError(
                f"показник степеня {MINUS if sign == '-' else ''}{shorten(digits, 12)} в одиниці «{shorten(typed)}» "
                f"завеликий (дозволено щонайбільше {limit})"
            )
        return int(sign + digits)

    def product() -> bool:
        """Read factors up to a ``)`` or the end; True if one of them had a power."""
        nonlocal pos, scale
        powered = False
        first = True
        while pos < len(tokens) and peek() != ")":
            if not first and peek() in ("*", "/"):
                pos += 1
            first = False
            if pos >= len(tokens):
                raise _UnitSyntax
            tok = tokens[pos]
            pos += 1
            inner_powered = False
            if tok.type == tokenize.NAME:
                size = 0.0
            elif tok.type == tokenize.NUMBER:
                if not LITERAL.fullmatch(tok.string):
                    raise _UnitSyntax
                check_literal(tok.string)
                value = Decimal(tok.string)
                size = abs(float(value.log10())) if value else 0.0
            elif tok.string == "(":
                start = scale
                inner_powered = product()
                if peek() != ")":
                    raise _UnitSyntax
                pos += 1
                size, scale = scale - start, start
            else:
                raise _UnitSyntax
            exponent = 1
            if peek() in ("**", "^"):
                pos += 1
                if inner_powered:
                    raise AnswerLimitError(f"степінь степеня в одиниці не дозволено («{shorten(typed)}»)")
                exponent = integer_exponent(MAX_DECIMAL_EXPONENT if tok.type == tokenize.NUMBER else MAX_POWER)
                powered = True
            powered |= inner_powered
            scale += size * abs(exponent)
            if scale > MAX_DECIMAL_EXPONENT:
                raise AnswerLimitError(f"множник одиниці «{shorten(typed)}» поза межами (дозволено {DECIMAL_RANGE})")
        return powered

    try:
        product()
        if pos != len(tokens):
            raise _UnitSyntax
    except _UnitSyntax:
        raise AnswerFormatError(f"не вдалося прочитати одиницю «{shorten(typed.strip(), 60)}»") from None


def parse_student_unit(text: str) -> pint.Quantity:
    """A unit as a student types it, as a pint quantity of magnitude 1 (or the unit's scale).

    >>> parse_student_unit("Н·м·с"), parse_student_unit("1/с"), parse_student_unit("°/год")
    (<Quantity(1, 'newton * meter * second')>, <Quantity(1.0, '1 / second')>, <Quantity(1.0, 'degree / hour')>)
    >>> parse_student_unit("кг·м²"), parse_student_unit("кН"), parse_student_unit("")
    (<Quantity(1, 'kilogram * meter ** 2')>, <Quantity(1, 'kilonewton')>, <Quantity(1, 'dimensionless')>)
    >>> parse_student_unit("фут")
    Traceback (most recent call last):
    ...
    gyrolab.teach.typed.limits.AnswerFormatError: невідома одиниця «фут»
    >>> parse_student_unit("Гц**10**10")
    Traceback (most recent call last):
    ...
    gyrolab.teach.typed.limits.AnswerLimitError: степінь у показнику степеня не дозволено («Гц**10**10»)
    """
    typed = text.strip()
    if len(typed) > MAX_ANSWER_LENGTH:
        raise too_long("запис одиниці", len(typed), MAX_ANSWER_LENGTH)
    if not typed:
        return ureg.Quantity(1, "dimensionless")
    text = typed
    for sign, name in _SIGNS.items():
        text = text.replace(sign, name)
    text = re.sub(r"[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+", lambda m: "**" + m.group().translate(SUPERSCRIPT), text)
    text = re.sub(r"[^\W\d_]+\.?", lambda m: " " + _unit_word(m.group()) + " ", text)
    text = re.sub(r"[·⋅×]", "*", text).replace("^", "**").replace("−", "-")
    _check_unit_text(text, typed)
    try:
        q = unit_quantity(text)
    except pint.errors.UndefinedUnitError as exc:
        raise AnswerFormatError(f"невідома одиниця «{shorten(', '.join(exc.unit_names))}»") from None
    except Exception:  # pint's expression parser raises assorted errors on malformed input
        raise AnswerFormatError(f"не вдалося прочитати одиницю «{shorten(typed, 60)}»") from None
    magnitude = q.magnitude
    if not isinstance(magnitude, (int, float)) or not math.isfinite(magnitude) or magnitude == 0:
        raise AnswerFormatError(f"не вдалося прочитати одиницю «{shorten(typed, 60)}»")
    return q


def unit_quantity(unit: str) -> pint.Quantity:
    """A unit string that may carry a scale (``"1e-5 N*m"``) as a quantity; empty = dimensionless.

    Only for the book's units and for a student's unit that :func:`_check_unit_text` has let through.
    """
    q = ureg.parse_expression(unit) if unit else 1
    return q if isinstance(q, pint.Quantity) else ureg.Quantity(q, "dimensionless")


# --------------------------------------------------------------------- numbers

_MANTISSA = r"[-+]?(?:\d{1,3}(?:[ ]\d{3})+(?!\d)|\d+)(?:[.,]\d*)?|[-+]?[.,]\d+"
_POWER = (
    r"[eEеЕ](?P<e>[-+]?\d+)"
    r"|\s*[·*×xх]\s*10\s*(?:\^|\*\*)\s*\(?(?P<caret>[-+]?\d+)\)?"
    r"|\s*[·*×xх]\s*10(?P<sup>[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)"
)
_NUMBER = re.compile(rf"^\s*(?P<mantissa>{_MANTISSA})(?:{_POWER})?(?P<rest>.*)$", re.DOTALL)
#: A bare power of ten, ``"10⁻⁵ Н·м"`` or ``"10^5 Гц"``: the number 1·10^k.
_TEN = re.compile(
    r"^\s*(?P<sign>[-+]?)10(?:\s*(?:\^|\*\*)\s*\(?(?P<caret>[-+]?\d+)\)?|(?P<sup>[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+))(?P<rest>.*)$",
    re.DOTALL,
)


@dataclass(frozen=True)
class StudentNumber:
    """A typed number: its digits (which carry its precision) and its unit."""

    number: PrintedNumber
    unit: pint.Quantity
    unit_typed: str

    @property
    def quantity(self) -> pint.Quantity:
        return self.number.value * self.unit


def parse_student_number(text: str) -> StudentNumber:
    """Read ``"0,196 1/с"``, ``"4 334,6 Н"``, ``"7,29·10^-5 Н·м"``, ``"1.31e-4″"`` or ``"10⁻⁵ Н·м"``.

    >>> s = parse_student_number("7,29·10^-5 Н·м")
    >>> s.number.text, s.number.ulp, s.quantity
    ('7.29e-5', 1e-07, <Quantity(7.29e-05, 'newton * meter')>)
    >>> parse_student_number("0,196 1/с").quantity
    <Quantity(0.196, '1 / second')>
    >>> parse_student_number("Гц")
    Traceback (most recent call last):
    ...
    gyrolab.teach.typed.limits.AnswerFormatError: на початку немає числа («Гц»)
    >>> parse_student_number("1e999999 Гц")
    Traceback (most recent call last):
    ...
    gyrolab.teach.typed.limits.AnswerLimitError: порядок числа «1e999999» поза межами (дозволено від 10⁻³⁰⁰ до 10³⁰⁰)
    """
    text = str(text)
    if len(text.strip()) > MAX_ANSWER_LENGTH:
        raise too_long("запис числа", len(text.strip()), MAX_ANSWER_LENGTH)
    norm = text.replace("\u00a0", " ").replace("\u202f", " ").replace("−", "-").strip()
    m = _TEN.match(norm)
    if m:
        digits, power = m.group("sign") + "1", m.group("caret") or m.group("sup").translate(SUPERSCRIPT)
    else:
        m = _NUMBER.match(norm)
        if not m:
            raise AnswerFormatError(f"на початку немає числа («{shorten(text.strip(), 60)}»)")
        digits = re.sub(r"^([-+]?)(?=[.,])", r"\g<1>0", m.group("mantissa").replace(" ", ""))  # «,5» is 0,5
        count = sum(ch.isdigit() for ch in digits)
        if count > MAX_NUMBER_DIGITS:
            raise AnswerLimitError(
                f"у числі «{shorten(digits)}» забагато цифр ({count}, дозволено щонайбільше {MAX_NUMBER_DIGITS})"
            )
        power = m.group("e") or m.group("caret") or (m.group("sup") or "").translate(SUPERSCRIPT)
    if power:
        check_decimal_exponent(power, norm[: m.start("rest")].strip())
    number = PrintedNumber.parse(digits + (f"e{power}" if power else ""))
    if not math.isfinite(number.value) or (number.value == 0) != (digits.strip("+-.,0") == ""):
        raise AnswerLimitError(
            f"число «{shorten(norm[: m.start('rest')].strip())}» поза межами (дозволено {DECIMAL_RANGE})"
        )
    rest = m.group("rest").strip()
    return StudentNumber(number, parse_student_unit(rest), rest)
