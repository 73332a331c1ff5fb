"""Units as a reader reads them: the Ukrainian names of SI (Дж, Н·м, Гц, кг·м²/с), in text and in LaTeX.

A quantity is computed in pint's units (:mod:`gyrolab.core.units`, the one registry); what a reader sees is its
unit written here: Ukrainian abbreviations, powers as superscripts, one unit below a solidus (``м/с²``, ``кг·м²/с``) or
negative powers written out (``м³·кг⁻¹·с⁻²``), the multiplication dot.  A unit that is a word — the day, «доба» — agrees
with the number before it where a number is written with it (:func:`gyrolab.core.notation.numbers.reader_quantity`: «433
доби», «27,32 доби», «5 діб»).

Examples
--------
>>> unit_text("kg*m^2/s"), unit_text("N*m"), unit_text("Hz"), unit_text("dimensionless")
('кг·м²/с', 'Н·м', 'Гц', '')
>>> unit_latex("kg*m^2/s")
'\\\\text{кг}\\\\cdot\\\\text{м}^{2}/\\\\text{с}'
"""

from __future__ import annotations

from gyrolab.core.notation.tex import superscript
from gyrolab.core.units import ureg

__all__ = ["UK_UNIT_NAMES", "UK_PREFIXES", "WORD_UNITS", "unit_name", "unit_text", "unit_latex"]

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


#: The SI prefixes' Ukrainian letters (ДСТУ 3651.0), for a prefixed unit the table above does not name (кДж, МН, мкс).
UK_PREFIXES = {"giga": "Г", "mega": "М", "kilo": "к", "centi": "с", "milli": "м", "micro": "мк", "nano": "н"}


def unit_name(name: str) -> str:
    """The Ukrainian abbreviation of one of pint's unit names, a prefixed one too: ``"kilojoule"`` → ``"кДж"``.

    >>> unit_name("joule"), unit_name("kilojoule"), unit_name("micronewton")
    ('Дж', 'кДж', 'мкН')
    >>> unit_name("furlong")
    Traceback (most recent call last):
    ...
    ValueError: no Ukrainian name for the unit 'furlong'; named: meter, kilometer, …, and their SI prefixes giga, mega,
    kilo, centi, milli, micro, nano
    """
    if name in UK_UNIT_NAMES:
        return UK_UNIT_NAMES[name]
    for prefix, base, suffix in ureg.parse_unit_name(name):
        if not suffix and prefix in UK_PREFIXES and base in UK_UNIT_NAMES:
            return UK_PREFIXES[prefix] + UK_UNIT_NAMES[base]
    raise ValueError(
        f"no Ukrainian name for the unit {name!r}; named: {', '.join(list(UK_UNIT_NAMES)[:2])}, …, "
        f"and their SI prefixes {', '.join(UK_PREFIXES)}"
    )


#: Units that are Ukrainian words, which agree with the number before them (the noun's phrase in
#: :data:`gyrolab.core.notation.words.PHRASES`): «1 доба», «433 доби», «5 діб», «27,32 доби».
WORD_UNITS = {"day": "доба"}


def _unit_parts(unit):
    u = ureg.Unit(unit) if isinstance(unit, str) else unit
    return [(str(name), int(power) if float(power).is_integer() else power) for name, power in u._units.items()]


def _split(unit) -> tuple[list, list]:
    """The unit's parts with a positive power and those with a negative one: ``(name, power)`` each."""
    parts = _unit_parts(unit)
    return [(n, p) for n, p in parts if p > 0], [(n, -p) for n, p in parts if p < 0]


def _solidus(unit) -> bool:
    """Whether the unit is written with one solidus: a numerator and exactly one unit below it (``м/с²``, ``кг·м²/с``,
    ``рад/с``) — as the book's prose writes units; with two or more below, powers are written out (``м³·кг⁻¹·с⁻²``:
    ISO 80000-1 allows no second solidus)."""
    above, below = _split(unit)
    return bool(above) and len(below) == 1


def unit_latex(unit) -> str:
    r"""LaTeX of a unit with Ukrainian abbreviations: one unit below a solidus, or negative powers written out.

    Examples
    --------
    >>> unit_latex("m/s^2"), unit_latex("kg*m^2/s"), unit_latex("m^3/(kg*s^2)")
    ('\\text{м}/\\text{с}^{2}', '\\text{кг}\\cdot\\text{м}^{2}/\\text{с}',
    '\\text{м}^{3}\\cdot\\text{кг}^{-1}\\cdot\\text{с}^{-2}')
    >>> unit_latex("dimensionless")
    ''
    """

    def tex(parts):
        return r"\cdot".join(rf"\text{{{unit_name(n)}}}" + ("" if p == 1 else f"^{{{p}}}") for n, p in parts)

    if _solidus(unit):
        above, below = _split(unit)
        return f"{tex(above)}/{tex(below)}"
    return tex(_unit_parts(unit))


def unit_text(unit) -> str:
    """Plain-text unit with Ukrainian abbreviations: one unit below a solidus (``м/с²``, ``кг·м²/с``, ``рад/с``), or
    negative powers written out where there are more below (``м³·кг⁻¹·с⁻²``) or nothing above (``с⁻¹``).

    Examples
    --------
    >>> unit_text("kg*m^2/s"), unit_text("m/s^2"), unit_text("kg/m^3"), unit_text("1/s"), unit_text("m^3/(kg*s^2)")
    ('кг·м²/с', 'м/с²', 'кг/м³', 'с⁻¹', 'м³·кг⁻¹·с⁻²')
    """

    def text(parts):
        return "·".join(unit_name(n) + ("" if p == 1 else superscript(p)) for n, p in parts)

    if _solidus(unit):
        above, below = _split(unit)
        return f"{text(above)}/{text(below)}"
    return text(_unit_parts(unit))
