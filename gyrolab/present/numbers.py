"""Numbers as a Ukrainian reader writes them: the decimal comma, powers of ten as ·10ⁿ, a column's scale folded in.

gyrolab computes and compares numbers in the programmer's notation (``7.935``, ``1.31e-4`` with the unit
``1e37 kg*m^2``); what a reader sees is written here.  The locale's symbols come from Babel (CLDR, locale
``uk``), not from a table of our own: the decimal comma and the minus sign.  The digits are kept exactly as
formatted (the book's printed precision), never re-rounded.

* :func:`reader_number` — ``"1.31e-4"`` → ``"1,31·10⁻⁴"``; with a column's scale, ``("7.935", 37)`` →
  ``"7,935·10³⁷"``;
* :func:`reader_quantity` — a number and its unit (``"7.935"``, ``"1e37 kg*m^2"``) → ``"7,935·10³⁷ кг·м²"``,
  the unit named as SI names it where the quantity's own unit is a named one (``Дж``, ``Н·м``, ``Гц``);
* :func:`spreadsheet_number` — the same number as a Ukrainian-locale spreadsheet reads a number from a CSV cell:
  ``"7,935E+37"`` (LibreOffice and Excel in uk-UA take the decimal comma and an E exponent; ``·10³⁷`` would be text).

Examples
--------
>>> reader_number("1.31e-4"), reader_number("7.935", 37), reader_number("-0.5"), reader_number("2618")
('1,31·10⁻⁴', '7,935·10³⁷', '-0,5', '2618')
>>> reader_quantity("2.110", "1e29 kg*m^2/s^2", "J"), reader_quantity("833", "Hz")  # a no-break space before the unit
('2,110·10²⁹\xa0Дж', '833\xa0Гц')
>>> spreadsheet_number("7.935", 37), spreadsheet_number("0.1215")
('7,935E+37', '0,1215')
"""
from __future__ import annotations

import re

from babel.numbers import get_decimal_symbol, get_minus_sign_symbol

from gyrolab.core.units import superscript, unit_text, ureg

__all__ = ["LOCALE", "reader_number", "reader_quantity", "spreadsheet_number", "split_scale", "reader_unit"]

#: The locale whose symbols every reader-facing number uses (Babel, CLDR).
LOCALE = "uk"
_DECIMAL = get_decimal_symbol(LOCALE)
_MINUS = get_minus_sign_symbol(LOCALE)
_NUMBER = re.compile(r"(?P<sign>[-+]?)(?P<mantissa>\d+(?:\.\d*)?|\.\d+)(?:[eE](?P<power>[-+]?\d+))?")
_SCALE = re.compile(r"1e(?P<power>[-+]?\d+)\s+(?P<unit>.+)")


def _parts(text: str) -> tuple[str, str, int]:
    found = _NUMBER.fullmatch(text.strip())
    if found is None:
        raise ValueError(f"not a number as gyrolab formats one: {text[:40]!r} (digits, a point, an optional e-exponent)")
    return found["sign"], found["mantissa"], int(found["power"] or 0)


def reader_number(text: str, scale: int = 0) -> str:
    """``text`` (``"7.935"``, ``"1.31e-4"``) times ``10**scale`` as a Ukrainian reader writes it: the same digits,
    the decimal comma, ``·10ⁿ`` for a power of ten (none when it is 10⁰)."""
    sign, mantissa, power = _parts(text)
    number = (_MINUS if sign == "-" else "") + mantissa.replace(".", _DECIMAL)
    power += scale
    return f"{number}·10{superscript(str(power))}" if power else number


def spreadsheet_number(text: str, scale: int = 0) -> str:
    """``text`` times ``10**scale`` as a cell a Ukrainian-locale spreadsheet reads as a number: ``7,935E+37``."""
    sign, mantissa, power = _parts(text)
    number = ("-" if sign == "-" else "") + mantissa.replace(".", ",")
    power += scale
    return f"{number}E{power:+03d}" if power else number


def split_scale(unit: str) -> tuple[int, str]:
    """A printed column's unit as its power of ten and the unit proper: ``"1e37 kg*m^2"`` → ``(37, "kg*m^2")``."""
    found = _SCALE.fullmatch(unit.strip())
    return (int(found["power"]), found["unit"]) if found else (0, unit)


def reader_quantity(text: str, unit: str, quantity_unit: str = "") -> str:
    """A number (formatted in ``unit``, which may carry a column's scale) and its unit, as a reader writes them.

    Where ``quantity_unit`` (the quantity's own unit) is the same unit as ``unit`` under another name
    (``kg*m^2/s^2`` and ``J``: a factor of exactly 1), the quantity's name is shown: «Дж», not «кг·м²·с⁻²».
    """
    scale, base = split_scale(unit)
    name = reader_unit(base, quantity_unit)
    number = reader_number(text, scale)
    return f"{number}\u00a0{name}" if name else number


def reader_unit(unit: str, quantity_unit: str = "") -> str:
    """A unit (without a scale) in Ukrainian, by the quantity's own name for it where that is the same unit.

    >>> reader_unit("kg*m^2/s^2", "J"), reader_unit("kg*m^2/s^2", "N*m"), reader_unit("1/s", "rad/s"), reader_unit("")
    ('Дж', 'Н·м', 'рад·с⁻¹', '')
    """
    shown = unit
    if quantity_unit and unit and quantity_unit != unit:
        factor = ureg.Quantity(1, unit).to(quantity_unit).magnitude
        if abs(factor - 1) < 1e-12 and ureg.Unit(unit).dimensionality == ureg.Unit(quantity_unit).dimensionality:
            shown = quantity_unit
    return unit_text(ureg.Unit(shown)) if shown else ""
