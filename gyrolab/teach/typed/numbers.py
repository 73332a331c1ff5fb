"""A number with its unit, as a student types it, read with bounded cost; and what every reader of typed text shares.

:func:`parse_student_number` reads ``"0,196 1/с"``, ``"833 Гц"``, ``"4 334,6 Н"``, ``"7,29·10^-5 Н·м"``,
``"1.31e-4″"`` or ``"10⁻⁵ Н·м"``: a decimal comma or point, spaces between thousands, e-notation,
``·10^k`` (Word's ``⋅ ∙ •`` too) or a bare power of ten; the digits typed carry the value's precision (a whole
number ending in zeros, ``2620``, is read both ways: 4 significant digits or 3).  A fraction of whole numbers
(``"1/2"``, ``"7/100 Дж"``) is an exact number; an angle in degrees, minutes and seconds (``"-4° 6′ 24″"``,
``"4°6'24''"``) is the sum of its parts, all with the sign of the first.
:func:`parse_student_unit` reads the unit: Ukrainian names (``с, хв, год, діб, м, км, кг, Н, Дж, Гц,
Вт, рад, об, °, ″``, with the prefixes ``мк, м, с, к, М, Г``) in the forms students type (``сек, хвилин, година,
днів, року, градусів``, the Russian keyboard's ``мин, ч``) and in any letter case (``гц, ГЦ, КМ``), or pint's
(``s, Hz, kN``…), joined by ``·``, ``⋅``, ``∙``, ``•``, ``*``, ``/`` or a space, with powers ``м²``, ``с^-1`` or
without the caret (``м2``, ``с-1``, ``kg m2``); ``''``, ``′′`` and ``”`` are seconds of arc, ``º`` a degree.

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
        "дні": "day",
        "днів": "day",
        "день": "day",
        "дня": "day",
        "дн": "day",
        "сут": "day",  # Russian keyboard: сутки
        "суток": "day",
        "д": "day",
        "рік": "year",
        "року": "year",
        "роки": "year",
        "років": "year",
        "р": "year",
        "об": "revolution",
        "оберт": "revolution",
        "оберти": "revolution",
        "обертів": "revolution",
        "град": "degree",
        "градус": "degree",
        "градуса": "degree",
        "градуси": "degree",
        "градусів": "degree",
        "хв": "minute",
        "хвилина": "minute",
        "хвилини": "minute",
        "хвилин": "minute",
        "мин": "minute",  # Russian keyboard
        "год": "hour",
        "година": "hour",
        "години": "hour",
        "годин": "hour",
        "ч": "hour",  # Russian keyboard: час
        "сек": "second",
        "секунда": "second",
        "секунди": "second",
        "секунд": "second",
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
#: Signs of angles, longest first: two primes or two apostrophes are seconds (as Word's ” is), one a minute; º (the
#: ordinal indicator) and ˚ (a ring) are typed for the degree sign.
_SIGNS = {
    "''": " arcsecond ",
    "′′": " arcsecond ",
    "’’": " arcsecond ",
    "°": " degree ",
    "º": " degree ",
    "˚": " degree ",
    "″": " arcsecond ",
    '"': " arcsecond ",
    "”": " arcsecond ",
    "′": " arcminute ",
    "'": " arcminute ",
    "’": " arcminute ",
}
#: Multiplication as typed, Word's dots among them (· ⋅ ∙ • ×).
_TIMES = "·⋅∙•×"


def _exact_unit_word(bare: str) -> str | None:
    if bare in _UK_UNITS:
        return _UK_UNITS[bare]
    for prefix, si in _PREFIXES.items():
        if bare.startswith(prefix) and bare[len(prefix) :] in _PREFIXABLE:
            return si + _PREFIXABLE[bare[len(prefix) :]]
    return None


#: Ukrainian unit names by their letters in any case (``гц``, ``ГЦ``, ``КМ``, ``СЕК``), for a name that is no unit
#: as typed: the prefixes a student means first (``мгц`` is МГц, not millihertz).
_CASELESS: dict[str, str] = {}
for _prefix in ("", "М", "Г", "к", "мк", "н", "с", "м"):
    for _name, _si in {**_UK_UNITS, **_PREFIXABLE}.items():
        _word = _exact_unit_word(_prefix + _name)
        if _word is not None and _word != "dimensionless" and not _name.isascii():
            _CASELESS.setdefault((_prefix + _name).casefold(), _word)


def _unit_word(word: str) -> str:
    """pint's name of a unit word a student typed: Ukrainian (any case, the forms students use) or pint's own."""
    bare = word.rstrip(".")
    found = _exact_unit_word(bare)
    if found is None and not bare.isascii():
        found = _exact_unit_word(bare.lower()) or _CASELESS.get(bare.casefold())
    if found is not None:
        return found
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
    text = typed.replace("−", "-")
    for sign, name in _SIGNS.items():
        text = text.replace(sign, name)
    text = re.sub(r"[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+", lambda m: "**" + m.group().translate(SUPERSCRIPT), text)
    text = re.sub(r"\b([^\W\d_]+)(-?\d+)(?![\d.,])", r"\1^\2", text)  # a power without ^: м2, с-1, kg m2 (not 1e-5)
    text = re.sub(  # every word a unit; the e of a scale in e-notation (``1e-5 Н·м``) stays
        r"(?P<e>(?<=\d)[eE](?=[-+]?\d))|[^\W\d_]+\.?",
        lambda m: m.group() if m.group("e") else " " + _unit_word(m.group()) + " ",
        text,
    )
    text = re.sub(f"[{_TIMES}]", "*", text).replace("^", "**")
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
    rf"|\s*[{_TIMES}*xх]\s*10\s*(?:\^|\*\*)\s*\(?(?P<caret>[-+]?\d+)\)?"
    rf"|\s*[{_TIMES}*xх]\s*10(?P<sup>[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)"
)
_NUMBER = re.compile(rf"^\s*(?P<mantissa>{_MANTISSA})(?:{_POWER})?(?P<rest>.*)$", re.DOTALL)
#: A fraction of whole numbers, ``"1/2"``, ``"7/100 Дж"``: an exact number (a unit after it, never «/2»).
_FRACTION = re.compile(r"^\s*(?P<p>[-+]?\d+)\s*/\s*(?P<q>\d+)(?![\d.,])(?P<rest>.*)$", re.DOTALL)
#: An angle in degrees, minutes and seconds, ``"-4° 6′ 24″"``, ``"4°6'24''"``: the parts are added, all with the sign
#: of the first; the last part may have decimals.
_DEG, _MIN, _SEC = "[°º˚]", "(?:′|'|’)", "(?:″|\"|”|''|′′|’’)"
_ANGLE_SIGNS = "°º˚′'’″\"”"
#: An angle's sign with a number after it: the parts of an angle, which only :data:`_DMS` reads (never multiplied).
_SPLIT_ANGLE = re.compile(rf"[{_ANGLE_SIGNS}]\s*\d")
_DMS = re.compile(
    rf"^\s*(?P<sign>[-+]?)\s*(?:(?P<d>\d+(?:[.,]\d+)?)\s*{_DEG})?\s*(?:(?P<m>\d+(?:[.,]\d+)?)\s*(?!{_SEC}){_MIN})?"
    rf"\s*(?:(?P<s>\d+(?:[.,]\d+)?)\s*{_SEC})?\s*$"
)
#: A bare power of ten, ``"10⁻⁵ Н·м"`` or ``"10^5 Гц"``: the number 1·10^k.
_TEN = re.compile(
    r"^\s*(?P<sign>[-+]?)10(?:\s*(?:\^|\*\*)\s*\(?(?P<caret>[-+]?\d+)\)?|(?P<sup>[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+))(?P<rest>.*)$",
    re.DOTALL,
)


@dataclass(frozen=True)
class StudentNumber:
    """A typed number: its digits (which carry its precision) and its unit.

    ``coarse`` is the other reading of a whole number ending in zeros (``2620`` may have 3 significant digits, as
    ``2,62·10³`` has, or 4): the judge takes the reading that agrees with ours.  ``exact`` is a fraction (``1/2``).
    """

    number: PrintedNumber
    unit: pint.Quantity
    unit_typed: str
    coarse: PrintedNumber | None = None
    exact: bool = False

    @property
    def quantity(self) -> pint.Quantity:
        return self.number.value * self.unit

    def readings(self):
        """This number, then its coarse reading (if any), each as a StudentNumber."""
        yield self
        if self.coarse is not None:
            yield StudentNumber(self.coarse, self.unit, self.unit_typed)


_ANGLE_UNITS = {3600: "degree", 60: "arcminute", 1: "arcsecond"}


def _dms(m: re.Match, text: str) -> StudentNumber | None:
    """An angle typed in degrees, minutes and seconds (two parts at least): the parts added, with the first's sign,
    as a number of its last part's unit (``-4° 6′ 24″`` is −14 784″, to 1″)."""
    parts = [(m.group(g), f) for g, f in (("d", 3600), ("m", 60), ("s", 1)) if m.group(g)]
    if len(parts) < 2:
        return None
    for k, (digits, factor) in enumerate(parts):
        if k < len(parts) - 1 and re.search("[.,]", digits):
            raise AnswerFormatError(
                f"у куті «{shorten(text.strip(), 60)}» дробовою може бути лише остання частина (градуси, хвилини, "
                "секунди)"
            )
        if k > 0 and Decimal(digits.replace(",", ".")) >= 60:
            raise AnswerFormatError(f"у куті «{shorten(text.strip(), 60)}» хвилин і секунд має бути менше 60")
    count = sum(ch.isdigit() for digits, _ in parts for ch in digits)
    if count > MAX_NUMBER_DIGITS:
        raise AnswerLimitError(
            f"у числі «{shorten(text.strip())}» забагато цифр ({count}, дозволено щонайбільше {MAX_NUMBER_DIGITS})"
        )
    last = parts[-1][1]
    total = sum(Decimal(digits.replace(",", ".")) * (factor // last) for digits, factor in parts)
    number = PrintedNumber.parse(("-" if m.group("sign") == "-" else "") + str(total))
    return StudentNumber(number, ureg.Quantity(1, _ANGLE_UNITS[last]), "°′″"[[3600, 60, 1].index(last)])


def _fraction(m: re.Match, text: str) -> StudentNumber:
    """``1/2``, ``7/100 Дж``: an exact number."""
    p, q = m.group("p"), m.group("q")
    count = sum(ch.isdigit() for ch in p + q)
    if count > MAX_NUMBER_DIGITS:
        raise AnswerLimitError(
            f"у дробі «{shorten(text.strip())}» забагато цифр ({count}, дозволено щонайбільше {MAX_NUMBER_DIGITS})"
        )
    if int(q) == 0:
        raise AnswerFormatError(f"у дробі «{shorten(text.strip(), 60)}» знаменник — нуль")
    value = int(p) / int(q)
    rest = m.group("rest").strip()
    return StudentNumber(PrintedNumber.parse(f"{value:.14e}"), parse_student_unit(rest), rest, exact=True)


def parse_student_number(text: str) -> StudentNumber:
    """Read ``"0,196 1/с"``, ``"4 334,6 Н"``, ``"7,29·10^-5 Н·м"``, ``"1.31e-4″"``, ``"10⁻⁵ Н·м"``, ``"1/2"`` or
    ``"-4° 6′ 24″"``.

    >>> s = parse_student_number("7,29·10^-5 Н·м")
    >>> s.number.text, s.number.ulp, s.quantity
    ('7.29e-5', 1e-07, <Quantity(7.29e-05, 'newton * meter')>)
    >>> parse_student_number("0,196 1/с").quantity
    <Quantity(0.196, '1 / second')>
    >>> parse_student_number("-4° 6′ 24″").quantity, parse_student_number("7/100 Дж").quantity
    (<Quantity(-14784.0, 'arcsecond')>, <Quantity(0.07, 'joule')>)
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
    m = _DMS.match(norm)
    if m:
        angle = _dms(m, text)
        if angle is not None:
            return angle
    m = _FRACTION.match(norm)
    if m:
        return _fraction(m, text)
    coarse = None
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
        whole = re.fullmatch(r"([-+]?)(\d*[1-9])(0+)", digits)
        if whole and not power:  # «2620»: 4 significant digits, or 3 as in «2,62·10³»
            sign, head, zeros = whole.groups()
            coarse = PrintedNumber.parse(f"{sign}{head[0]}.{head[1:]}e{len(head) - 1 + len(zeros)}")
    if power:
        check_decimal_exponent(power, norm[: m.start("rest")].strip())
    number = PrintedNumber.parse(digits + (f"e{power}" if power else ""))
    if not math.isfinite(number.value) or (number.value == 0) != (digits.strip("+-.,0") == ""):
        raise AnswerLimitError(
            f"число «{shorten(norm[: m.start('rest')].strip())}» поза межами (дозволено {DECIMAL_RANGE})"
        )
    rest = m.group("rest").strip()
    if _SPLIT_ANGLE.search(rest):  # «4° 6′ 24″ Гц»: parts of an angle are added, never multiplied as units
        raise AnswerFormatError(
            f"кут «{shorten(text.strip(), 60)}» не прочитано — градуси, хвилини й секунди пишіть підряд, цілими "
            "(дробовою лише останню частину) і без інших одиниць, як «12° 30′ 15″»"
        )
    return StudentNumber(number, parse_student_unit(rest), rest, coarse)
