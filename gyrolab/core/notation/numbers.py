r"""Numbers as a Ukrainian reader writes them: the decimal comma, powers of ten as ·10ⁿ, a column's scale folded in,
thousands grouped from five digits on.

gyrolab computes and compares numbers in the programmer's notation (``7.935``, ``1.31e-4`` with the unit
``1e37 kg*m^2``); what a reader sees is written here.  The locale's symbols come from Babel (CLDR, locale
``uk``), not from a table of our own: the decimal comma and the group separator; the minus sign is the typographic
one (:mod:`gyrolab.core.notation.locale`).  The digits are kept exactly as
formatted (the book's printed precision), never re-rounded; folding a column's scale in only moves the comma.

* :func:`reader_number` — ``"1.31e-4"`` → ``"1,31·10⁻⁴"``; with a column's scale folded in, one number in the
  standard form with the printed digits: ``("7.935", 37)`` → ``"7,935·10³⁷"``, ``("0.064", 37)`` → ``"6,4·10³⁵"``;
* :func:`reader_quantity` — a number and its unit (``"7.935"``, ``"1e37 kg*m^2"``) → ``"7,935·10³⁷ кг·м²"``,
  the unit named as SI names it where the quantity's own unit is a named one (``Дж``, ``Н·м``, ``Гц``);
* :func:`spreadsheet_number` — the same number as a Ukrainian-locale spreadsheet reads a number from a CSV cell:
  ``"7,935E+37"`` (LibreOffice and Excel in uk-UA take the decimal comma and an E exponent; ``·10³⁷`` would be text);
* :func:`significant` — a computed value with the views' four significant digits, in the programmer's notation
  (``5.787e33``), for the functions above;
* :func:`reader_latex`, :func:`reader_quantity_latex` — the same inside a formula (``$…$``): the decimal comma as
  ``{,}`` (MathJax sets a bare comma as punctuation, with a space after it), powers of ten as ``\cdot 10^{n}``,
  Ukrainian unit names in ``\text{…}``; :func:`latex_decimals` writes the decimal commas of a formula sympy typeset;
* :func:`si_quantity` — a value in SI units as a worked substitution shows it: named derived units where they are
  the convention (``Дж``, ``Н·м``, ``Н``, ``Гц``), base units otherwise.

Examples
--------
>>> reader_number("1.31e-4"), reader_number("7.935", 37), reader_number("-0.5"), reader_number("2618")
('1,31·10⁻⁴', '7,935·10³⁷', '−0,5', '2618')
>>> reader_number("25776"), reader_latex("31006")  # thousands grouped from five digits on, by a no-break space
('25\xa0776', '31\\,006')
>>> reader_quantity("2.110", "1e29 kg*m^2/s^2", "J"), reader_quantity("833", "Hz")  # a no-break space before the unit
('2,110·10²⁹\xa0Дж', '833\xa0Гц')
>>> reader_quantity("27.32", "day"), reader_quantity("433", "day"), reader_quantity("25", "day")  # the day agrees
('27,32\xa0доби', '433\xa0доби', '25\xa0діб')
>>> reader_quantity("0.48", "arcsec"), reader_quantity("90", "deg")  # an angle's sign follows its number
('0,48″', '90°')
>>> spreadsheet_number("7.935", 37), spreadsheet_number("0.1215")
('7,935E+37', '0,1215')
>>> from gyrolab.core.units import Q_
>>> reader_latex(significant(5.7867e33)), reader_quantity_latex(Q_(2.0e-5, "kg*m/s^2"), "N")
('5{,}787 \\cdot 10^{33}', '2{,}000 \\cdot 10^{-5}\\ \\text{Н}')
"""

from __future__ import annotations

import math
import re

import pint

from gyrolab.core.notation.locale import DECIMAL, GROUP, LOCALE, MINUS, grouped
from gyrolab.core.notation.tex import superscript
from gyrolab.core.notation.units import WORD_UNITS, unit_latex, unit_text
from gyrolab.core.notation.words import agreeing
from gyrolab.core.units import ureg

__all__ = [
    "LOCALE",
    "reader_number",
    "reader_quantity",
    "spreadsheet_number",
    "split_scale",
    "reader_unit",
    "significant",
    "reader_latex",
    "latex_decimals",
    "reader_text",
    "PLAIN_RANGE",
    "quantity_latex",
    "quantity_text",
    "substituted_unit",
]

#: Where a computed value is written without a power of ten: 0,01 ≤ |x| < 10⁵ (and whole numbers below 10⁵ without
#: decimals); outside it, in the standard form m·10ⁿ.  The one rule of every view, table, sheet, key and message.
PLAIN_RANGE = (1e-2, 1e5)
_NUMBER = re.compile(r"(?P<sign>[-+−]?)(?P<mantissa>\d+(?:\.\d*)?|\.\d+)(?:[eE](?P<power>[-+]?\d+))?")
_SCALE = re.compile(r"1e(?P<power>[-+]?\d+)\s+(?P<unit>.+)")
#: A decimal point between digits, as sympy typesets a float.
_LATEX_POINT = re.compile(r"(?<=\d)\.(?=\d)")
#: The SI unit with a name of its own that a substitution shows, by dimension (energy and moment: see si_quantity).
_NAMED_SI = ("N", "N/m", "W", "Pa")


def _parts(text: str, scale: int = 0) -> tuple[str, str, int]:
    """Sign, mantissa and power of ten of ``text`` times ``10**scale``.

    A column's scale folded in gives one number in the standard form, its mantissa in [1, 10) with the same significant
    digits (``"0.064"`` in a column of 10³⁷ is 6.4·10³⁵, not 0.064·10³⁷); without a scale the text's own notation is
    kept.
    """
    found = _NUMBER.fullmatch(text.strip())
    if found is None:
        raise ValueError(
            f"not a number as gyrolab formats one: {text[:40]!r} (digits, a point, an optional e-exponent)"
        )
    sign, mantissa, power = found["sign"], found["mantissa"], int(found["power"] or 0)
    if not scale:
        return sign, mantissa, power
    whole, _, fraction = mantissa.partition(".")
    digits = whole + fraction
    significant = digits.lstrip("0")
    if not significant:  # zero: no power of ten to show
        return sign, mantissa, 0
    power += scale + len(whole) - (len(digits) - len(significant)) - 1
    return sign, significant[0] + ("." + significant[1:] if len(significant) > 1 else ""), power


def reader_number(text: str, scale: int = 0) -> str:
    """``text`` (``"7.935"``, ``"1.31e-4"``) times ``10**scale`` as a Ukrainian reader writes it: the same digits,
    the decimal comma, ``·10ⁿ`` for a power of ten (none when it is 10⁰).

    >>> reader_number("0.064", 37), reader_number("7.955e-4", 33), reader_number("2440", 3), reader_number("0.0", 5)
    ('6,4·10³⁵', '7,955·10²⁹', '2,440·10⁶', '0,0')
    """
    sign, mantissa, power = _parts(text, scale)
    number = (MINUS if sign in ("-", "−") else "") + grouped(mantissa, GROUP).replace(".", DECIMAL)
    return f"{number}·10{superscript(str(power))}" if power else number


def spreadsheet_number(text: str, scale: int = 0) -> str:
    """``text`` times ``10**scale`` as a cell a Ukrainian-locale spreadsheet reads as a number: ``7,935E+37``."""
    sign, mantissa, power = _parts(text)
    number = ("-" if sign in ("-", "−") else "") + mantissa.replace(".", ",")
    power += scale
    return f"{number}E{power:+03d}" if power else number


def split_scale(unit: str) -> tuple[int, str]:
    """A printed column's unit as its power of ten and the unit proper: ``"1e37 kg*m^2"`` → ``(37, "kg*m^2")``."""
    found = _SCALE.fullmatch(unit.strip())
    return (int(found["power"]), found["unit"]) if found else (0, unit)


def reader_quantity(text: str, unit: str, quantity_unit: str = "") -> str:
    """A number (formatted in ``unit``, which may carry a column's scale) and its unit, as a reader writes them.

    Where ``quantity_unit`` (the quantity's own unit) is the same unit as ``unit`` under another name
    (``kg*m^2/s^2`` and ``J``: a factor of exactly 1), the quantity's name is shown: «Дж», not «кг·м²/с²».
    """
    scale, base = split_scale(unit)
    number = reader_number(text, scale)
    name = _word_unit(number, base) or reader_unit(base, quantity_unit)
    if not name:
        return number
    return number + ("" if name[:1] in _ANGLE_SIGNS else "\u00a0") + name  # 0,48″ and 6°, but 833 Гц


def _word_unit(number: str, unit) -> str:
    """The unit ``number`` is in, if it is a word (the day), agreeing with the number as written: «433 доби»,
    «5 діб»; else ``""``."""
    parts = list(ureg.Unit(unit)._units.items()) if unit else []
    phrase = WORD_UNITS.get(parts[0][0]) if len(parts) == 1 and parts[0][1] == 1 else None
    return agreeing(number, phrase) if phrase else ""


def reader_unit(unit: str, quantity_unit: str = "") -> str:
    """A unit (without a scale) in Ukrainian, by the quantity's own name for it where that is the same unit.

    >>> reader_unit("kg*m^2/s^2", "J"), reader_unit("kg*m^2/s^2", "N*m"), reader_unit("1/s", "rad/s"), reader_unit("")
    ('Дж', 'Н·м', 'рад/с', '')
    """
    shown = unit
    if quantity_unit and unit and quantity_unit != unit:
        factor = ureg.Quantity(1, unit).to(quantity_unit).magnitude
        if abs(factor - 1) < 1e-12 and ureg.Unit(unit).dimensionality == ureg.Unit(quantity_unit).dimensionality:
            shown = quantity_unit
    return unit_text(ureg.Unit(shown)) if shown else ""


def significant(x: float, digits: int = 4, *, trim: bool = False) -> str:
    """``x`` with ``digits`` significant digits, as every view rounds a computed value, in the programmer's notation
    that :func:`reader_number` and :func:`reader_latex` read: ``"5.787e33"``, ``"84.45"``, ``"6378"``.

    Inside :data:`PLAIN_RANGE` without a power of ten (a whole number below 10⁵ without decimals), outside it in the
    standard form; the mantissa keeps its trailing zeros, which are significant (``0.05000``), unless ``trim`` drops
    them as Python's ``g`` format does (``0.05``).

    >>> significant(5.7867e33), significant(84.449), significant(6378.0), significant(0.05), significant(-2.5e-7)
    ('5.787e33', '84.45', '6378', '0.05000', '-2.500e-7')
    >>> (
    ...     significant(99999.7),
    ...     significant(0.0099996),
    ...     significant(0.0),
    ...     significant(0.05, trim=True),
    ...     significant(2.5e-7, 3, trim=True),
    ... )
    ('1.000e5', '0.01000', '0', '0.05', '2.5e-7')
    >>> significant(float("nan"))
    Traceback (most recent call last):
    ...
    ValueError: not a finite number: nan
    """
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"not a finite number: {x!r}")
    if x == 0:
        return "0"
    if x.is_integer() and abs(x) < PLAIN_RANGE[1]:
        return str(int(x))
    power = math.floor(math.log10(abs(x)))
    if round(abs(x) / 10.0**power, digits - 1) >= 10:  # 9.99996 rounds up to 10.00: one more digit before the point
        power += 1
    low, high = PLAIN_RANGE
    if low <= round(abs(x), max(digits - 1 - power, 0)) < high:
        text, exponent = f"{x:.{max(digits - 1 - power, 0)}f}", ""
    else:
        text, exponent = f"{x / 10.0**power:.{digits - 1}f}", f"e{power}"
    if trim and "." in text:
        text = text.rstrip("0").rstrip(".")
    return text + exponent


def reader_latex(text: str, scale: int = 0) -> str:
    r""":func:`reader_number` inside a formula: ``"1.31e-4"`` → ``1{,}31 \cdot 10^{-4}`` (TeX's own minus sign).

    >>> reader_latex("1.31e-4"), reader_latex("7.935", 37), reader_latex("-0.5"), reader_latex("2618")
    ('1{,}31 \\cdot 10^{-4}', '7{,}935 \\cdot 10^{37}', '-0{,}5', '2618')
    """
    sign, mantissa, power = _parts(text, scale)
    number = ("-" if sign in ("-", "−") else "") + grouped(mantissa, r"\,").replace(".", "{" + DECIMAL + "}")
    return rf"{number} \cdot 10^{{{power}}}" if power else number


def latex_decimals(tex: str) -> str:
    r"""The LaTeX of an expression (as sympy typesets it) with its decimal points as decimal commas, ``{,}``.

    Only for what sympy typeset from an expression: a reference such as (2.19) is not a decimal.

    >>> latex_decimals(r"0.5 J \omega^{2}")
    '0{,}5 J \\omega^{2}'
    """
    return _LATEX_POINT.sub("{" + DECIMAL + "}", tex)


def reader_quantity_latex(q: pint.Quantity, unit: str | None = None, digits: int = 4) -> str:
    r"""A quantity inside a formula, as a reader writes it: ``2{,}006\ \text{с}``, four significant digits.

    >>> from gyrolab.core.units import Q_
    >>> (
    ...     reader_quantity_latex(Q_(84.449, "min")),
    ...     reader_quantity_latex(Q_(0.5714, "")),
    ...     reader_quantity_latex(Q_(433, "day")),
    ... )
    ('84{,}45\\ \\text{хв}', '0{,}5714', '433\\ \\text{доби}')
    """
    if unit is not None:
        q = q.to(unit)
    written = significant(float(q.magnitude), digits)
    unit_tex, _, spaced = _unit_parts(
        reader_number(written), q.units
    )  # angles are dimensionless but have a unit to show
    return reader_latex(written) + ((r"\ " if spaced else "") + unit_tex if unit_tex else "")


def si_quantity(q: pint.Quantity) -> pint.Quantity:
    """``q`` in SI units as a worked substitution shows it: the named unit where SI has one by convention, else base
    units.

    A moment of force (given in newton-metres) stays in Н·м and an energy in Дж, though both are kg·m²·s⁻²; a force
    is in Н, a stiffness in Н/м, a frequency given in hertz in Гц.  Everything else — a moment of inertia, an angular
    momentum (kg·m²·s⁻¹, as the book writes it), a rate (rad/s) — in base units.

    >>> from gyrolab.core.units import Q_
    >>> [
    ...     unit_text(si_quantity(Q_(v, u)).units)
    ...     for v, u in ((2, "N*m"), (3, "J"), (1, "mN"), (5, "N*m*s"), (2, "t"), (1, "Hz"))
    ... ]
    ['Н·м', 'Дж', 'Н', 'кг·м²/с', 'кг', 'Гц']
    """
    base = q.to_base_units()
    names = q.units._units  # the unit's parts by name, prefixed or not: millinewton, kilojoule
    named = lambda unit: any(name.endswith(unit) for name in names)  # noqa: E731
    dimension = q.dimensionality
    if dimension == ureg.joule.dimensionality:
        wanted = "N*m" if named("newton") and not named("joule") else "J"
    elif dimension == ureg.hertz.dimensionality and named("hertz"):
        wanted = "Hz"
    else:
        wanted = next((unit for unit in _NAMED_SI if dimension == ureg.Unit(unit).dimensionality), None)
    return base.to(wanted) if wanted else base


_G_SPEC = re.compile(r"\.(?P<digits>[1-9]\d?)g")


def reader_text(x: float, format_spec: str) -> str:
    """A computed number formatted by ``format_spec`` (``".4g"``, ``".2e"``, ``".3f"``), as a reader writes it.

    A ``g`` format follows the one rule of :data:`PLAIN_RANGE` for where a power of ten starts (Python's own would
    write 25 776 as 2.578e+04), and drops trailing zeros as ``g`` does; ``e`` and ``f`` are written as asked.

    >>> (
    ...     reader_text(1.51e-10, ".2e"),
    ...     reader_text(833.333, ".6g"),
    ...     reader_text(3.6987, ".3f"),
    ...     reader_text(2618.0, ".4g"),
    ... )
    ('1,51·10⁻¹⁰', '833,333', '3,699', '2618')
    >>> reader_text(25776.4, ".4g"), reader_text(0.0004567, ".3g"), reader_text(-1.5, "g")
    ('25\xa0776', '4,57·10⁻⁴', '−1,5')
    """
    found = _G_SPEC.fullmatch(format_spec)
    if found:
        return reader_number(significant(x, int(found["digits"]), trim=True))
    if format_spec == "g":
        return reader_number(significant(x, 6, trim=True))
    return reader_number(format(float(x), format_spec))


#: Units written without a space after the number: 6°, 23′, 1,31″ (the degree, the minute and the second of arc).
_ANGLE_SIGNS = ("°", "′", "″")


def _unit_parts(written: str, unit) -> tuple[str, str, bool]:
    """The unit of a number written for a reader (``written``, as :func:`~gyrolab.core.notation.numbers.reader_number`
    writes it): its TeX, its text, and whether a space separates it from the number.  A unit that is a word agrees
    with the number («433 доби», «5 діб»); an angle's sign follows the number without a space («6°»)."""
    parts = list(unit._units.items())
    word = WORD_UNITS.get(parts[0][0]) if len(parts) == 1 and parts[0][1] == 1 else None
    if word:
        text = agreeing(written, word)
        return rf"\text{{{text}}}", text, True
    text = unit_text(unit)
    return unit_latex(unit), text, text[:1] not in _ANGLE_SIGNS  # 6°, and 0,02°/год too


def _written(x: float, digits: int | None, trim: bool) -> str:
    """``x`` with ``digits`` significant digits (:func:`~gyrolab.core.notation.numbers.significant`; four by default).
    Digits a source gives are kept in a whole number too: a printed «2,0» is «2.0», where ``significant`` writes a
    whole number bare (as a computed 433 is «433»)."""
    text = significant(x, digits or 4, trim=trim)
    whole = len(text.lstrip("-"))
    if digits and not trim and x != 0 and text.lstrip("-").isdigit() and digits > whole:
        return f"{x:.{digits - whole}f}"
    return text


def quantity_latex(q: pint.Quantity, unit: str | None = None, digits: int | None = None, *, trim: bool = False) -> str:
    r"""A quantity inside a formula as a reader writes it: ``digits`` significant digits — the digits its source
    gives, or four for a computed value (``None``) — (``trim`` drops trailing zeros, for a value stated exactly), the
    decimal comma, the Ukrainian unit — agreeing with the number where it is a
    word, without a space where it is the sign of an angle.

    >>> from gyrolab.core.units import Q_
    >>> (
    ...     quantity_latex(Q_(0.05, "m"), digits=1),
    ...     quantity_latex(Q_(6, "deg")),
    ...     quantity_latex(Q_(27.32, "day")),
    ...     quantity_latex(Q_(0.4, ""), trim=True),
    ... )
    ('0{,}05\\ \\text{м}', '6\\text{°}', '27{,}32\\ \\text{доби}', '0{,}4')
    """
    if unit is not None:
        q = q.to(unit)
    written = _written(float(q.magnitude), digits, trim)
    tex, _, spaced = _unit_parts(reader_number(written), q.units)
    return reader_latex(written) + ((r"\ " if spaced else "") + tex if tex else "")


def quantity_text(q: pint.Quantity, unit: str | None = None, digits: int | None = None, *, trim: bool = False) -> str:
    r"""The same as plain text: ``0,05\xa0м``, ``6°``, ``27,32\xa0доби`` (a no-break space before a unit).

    >>> from gyrolab.core.units import Q_
    >>> (
    ...     quantity_text(Q_(-4.1064, "deg")),
    ...     quantity_text(Q_(433, "day")),
    ...     quantity_text(Q_(2.5e-7, "s"), digits=2),
    ...     quantity_text(Q_(2, "t"), digits=2),
    ... )
    ('−4,106°', '433\xa0доби', '2,5·10⁻⁷\xa0с', '2,0\xa0т')
    """
    if unit is not None:
        q = q.to(unit)
    written = reader_number(_written(float(q.magnitude), digits, trim))
    _, text, spaced = _unit_parts(written, q.units)
    return written + (("\u00a0" if spaced else "") + text if text else "")


def substituted_unit(q: pint.Quantity, unit: str | None = None) -> pint.Quantity:
    """``q`` as a worked substitution shows it, so that its arithmetic can be followed by hand: in ``unit`` (the
    unit the solution shows the value in) where that is a coherent SI unit — a factor of exactly 1 to the base units,
    as N·m·s and rad/s are — so that one solution writes one quantity in one unit; otherwise in SI
    (:func:`~gyrolab.core.notation.numbers.si_quantity`: km → m, min → s, об/хв → рад/с, ° → рад).

    >>> from gyrolab.core.units import Q_
    >>> [unit_text(substituted_unit(Q_(1, u), u).units) for u in ("N*m*s", "rad/s", "km", "rpm", "deg")]
    ['Н·м·с', 'рад/с', 'м', 'рад/с', 'рад']
    """
    if unit and unit not in ("", "dimensionless"):
        one = ureg.Quantity(1, unit)
        if (
            one.is_compatible_with(q.units)
            and abs(one.to_base_units().magnitude - 1) < 1e-12
            and unit_text(one.units) not in _ANGLE_SIGNS
        ):
            return q.to(unit)
    return si_quantity(q)
