"""Units as a reader reads them: the Ukrainian names of SI (Дж, Н·м, Гц, кг·м²·с⁻¹), in text and in LaTeX.

A quantity is computed in pint's units (:mod:`gyrolab.core.units`, the one registry); what a reader sees is its
unit written here: Ukrainian abbreviations, powers as superscripts (negative ones written out: ``м·с⁻²``), the
multiplication dot.  A unit that is a word — the day, «доба» — agrees with the number before it where a number is
written with it (:func:`gyrolab.core.notation.numbers.reader_quantity`: «433 доби», «27,32 доби», «5 діб»).

Examples
--------
>>> unit_text("kg*m^2/s"), unit_text("N*m"), unit_text("Hz"), unit_text("dimensionless")
('кг·м²·с⁻¹', 'Н·м', 'Гц', '')
>>> unit_latex("kg*m^2/s")
'\\\\text{кг}\\\\cdot\\\\text{м}^{2}\\\\cdot\\\\text{с}^{-1}'
"""
from __future__ import annotations

from gyrolab.core.notation.tex import superscript
from gyrolab.core.units import ureg

__all__ = ["UK_UNIT_NAMES", "WORD_UNITS", "unit_text", "unit_latex"]

#: Ukrainian abbreviations of the base and derived units used in the book.
UK_UNIT_NAMES = {
    "meter": "м",
    "kilometer": "км",
    "centimeter": "см",
    "second": "с",
    "millisecond": "мс",
    "minute": "хв",
    "hour": "год",
    "day": "діб",  # a column's unit («T, діб»); after a number it agrees (WORD_UNITS)
    "kilogram": "кг",
    "gram": "г",
    "radian": "рад",
    "degree": "°",
    "newton": "Н",
    "joule": "Дж",
    "metric_ton": "т",
    "revolutions_per_minute": "об/хв",
    "arcsecond": "″",
    "arcminute": "′",
    "hertz": "Гц",
    "year": "р.",
    "watt": "Вт",
}


#: Units that are Ukrainian words, which agree with the number before them (the noun's phrase in
#: :data:`gyrolab.core.notation.words.PHRASES`): «1 доба», «433 доби», «5 діб», «27,32 доби».
WORD_UNITS = {"day": "доба"}


def _unit_parts(unit):
    u = ureg.Unit(unit) if isinstance(unit, str) else unit
    return [(str(name), int(power) if float(power).is_integer() else power) for name, power in u._units.items()]


def unit_latex(unit) -> str:
    """LaTeX of a unit with Ukrainian abbreviations, negative powers written out.

    Examples
    --------
    >>> unit_latex("m/s^2")
    '\\\\text{м}\\\\cdot\\\\text{с}^{-2}'
    >>> unit_latex("dimensionless")
    ''
    """
    parts = []
    for name, power in _unit_parts(unit):
        text = UK_UNIT_NAMES.get(name, name)
        parts.append(rf"\text{{{text}}}" + ("" if power == 1 else f"^{{{power}}}"))
    return r"\cdot".join(parts)


def unit_text(unit) -> str:
    """Plain-text unit with Ukrainian abbreviations, e.g. ``кг·м²/с``.

    Examples
    --------
    >>> unit_text("kg*m^2/s")
    'кг·м²·с⁻¹'
    """
    parts = []
    for name, power in _unit_parts(unit):
        text = UK_UNIT_NAMES.get(name, name)
        parts.append(text + ("" if power == 1 else superscript(power)))
    return "·".join(parts)
